// Reading whitespace- or comma-separated numeric tables with '#' comments, strictly: every field must be a
// finite number, every row must have the expected count. Shared by every text format strapbench reads.
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace strapbench::io {

/// Calls row(line_number, fields) for each data row of `path`. `names` gives the expected columns (their
/// count and the names used in messages). Throws InputError naming file, line and field.
void read_table(const std::string& path, const std::vector<std::string_view>& names,
                const std::function<void(long line, const std::vector<double>& fields)>& row);

/// Parses one finite double; `what` names it in the message.
double parse_finite(std::string_view text, const std::string& what);

/// Splits "a,b,c" (commas or spaces) into finite doubles, exactly `count` of them.
std::vector<double> parse_list(std::string_view text, std::size_t count, const std::string& what);

/// Writes `content` to `path` all at once: written to a temporary beside it, then renamed, so that a
/// failure never leaves a half-written file behind.
void write_file_atomic(const std::string& path, const std::string& content);

}  // namespace strapbench::io
