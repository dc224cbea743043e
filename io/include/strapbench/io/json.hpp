// The JSON strapbench writes: nlohmann::ordered_json (members in the order they are set), laid out by one
// function for every file (json_text), so that escaping, numbers and non-finite values have one source.
//
// Numbers: nlohmann's shortest text that reads back as the same double (0.1, not 0.10000000000000001);
// a double holding an integer below 2^53 in magnitude as that integer (100, not 100.0: the text %.17g
// gave). Non-finite numbers: JSON has no NaN or infinity, so each is written null, and the object that
// holds it gets a member "<key>_null_reason" right after it: "non-finite (nan)", "(inf)" or "(-inf)"; for
// an array holding any (nested arrays too), "non-finite (nan) at [3], 2 of 40 values" names the first.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "strapbench/io/json_fwd.hpp"

namespace strapbench::io {

/// Suffix of the member that says why a number is null.
inline constexpr const char* kNullReasonSuffix = "_null_reason";

/// "non-finite (nan)", "non-finite (inf)" or "non-finite (-inf)".
std::string null_reason(double x);

/// The text of j, ending in a newline. The top-level container, and those nested less than `expand` deep
/// that hold a container, have one member a line (indented two spaces a level); every other container is
/// on one line, `{"a": 1, "b": [2, 3]}`. Strings: nlohmann's escapes (\", \\, \n, \u0001; invalid UTF-8
/// replaced by U+FFFD). Numbers and nulls: the header's comment.
std::string json_text(const Json& j, int expand = 1);

/// json_text(j, expand) written to path atomically (write_file_atomic).
void write_json(const std::string& path, const Json& j, int expand = 1);

}  // namespace strapbench::io
