// The table reader's loop over text in memory (private to io/). Each line is first parsed on a fast path:
// std::from_chars straight from the buffer, fields split by blanks or commas. Any line it does not accept
// as a plain data row (a comment, a blank line, a bad field, a wrong count) goes to parse_line, the
// strict reader that names the error: so every message is the one parse_line gives, and a line the fast
// path takes is one parse_line would take with the same values (both read each field with from_chars).
#pragma once

#include <charconv>
#include <cmath>
#include <cstring>
#include <span>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

namespace strapbench::io::detail {

inline bool is_sep(char c) {
  return c == ' ' || c == '\t' || c == ',' || c == '\r';
}

/// The strict reader of one line: false for a line without data (blank or comment), true with `out`
/// filled, or InputError naming path:line and the field.
bool parse_line(std::string_view line, const std::string& path, long line_no,
                std::span<const std::string_view> names, double* out);

/// "path: no data rows".
[[noreturn]] void throw_no_rows(const std::string& path);

/// Calls row(line_no, fields) for every data row of `text`, a piece of a file of whole lines (the last may
/// lack its '\n') whose lines before it number `line` (advanced past the piece); names.size() fields each.
/// Returns the rows; a piece without any is not an error.
template <class Row>
std::size_t for_each_row_in(std::string_view text, const std::string& path,
                            std::span<const std::string_view> names, Row&& row, long& line) {
  constexpr std::size_t kMaxCols = 16;
  const std::size_t cols = names.size();
  double small[kMaxCols];
  std::vector<double> big(cols > kMaxCols ? cols : 0);
  double* const v = cols > kMaxCols ? big.data() : small;
  const char* p = text.data();
  const char* const end = p + text.size();
  std::size_t rows = 0;
  while (p < end) {
    ++line;
    const char* eol = static_cast<const char*>(std::memchr(p, '\n', std::size_t(end - p)));
    if (!eol)
      eol = end;
    const char* q = p;
    std::size_t n = 0;
    bool plain = true;
    while (plain) {
      while (q < eol && is_sep(*q))
        ++q;
      if (q == eol)
        break;
      if (n == cols) {
        plain = false;
        break;
      }
      const auto [ptr, ec] = std::from_chars(q, eol, v[n]);
      if (ec != std::errc() || (ptr != eol && !is_sep(*ptr)) || !std::isfinite(v[n]))
        plain = false;
      ++n;
      q = ptr;
    }
    if (plain && n == cols) {
      row(line, static_cast<const double*>(v));
      ++rows;
    } else if (!(plain && n == 0) &&
               parse_line(std::string_view(p, std::size_t(eol - p)), path, line, names, v)) {
      row(line, static_cast<const double*>(v));
      ++rows;
    }
    p = eol + 1;
  }
  return rows;
}

/// Calls row(line_no, fields) for every data row of the whole text `text`. Returns the rows; none is an
/// InputError ("path: no data rows").
template <class Row>
std::size_t for_each_row(std::string_view text, const std::string& path,
                         std::span<const std::string_view> names, Row&& row) {
  long line = 0;
  const std::size_t rows = for_each_row_in(text, path, names, std::forward<Row>(row), line);
  if (rows == 0)
    throw_no_rows(path);
  return rows;
}

}  // namespace strapbench::io::detail
