// Numbers as text: the shortest decimal that reads back to the same double (std::to_chars, round trip
// exact), rows of them, and tables written a chunk at a time.
#pragma once

#include <charconv>
#include <cstddef>
#include <string>
#include <string_view>

#include "strapbench/io/atomic_file.hpp"

namespace strapbench::io {

/// Longest text of one double from format_shortest ("-2.2250738585072014e-308" is 24).
constexpr std::size_t kMaxDoubleChars = 32;

/// Writes the shortest round-trip text of x at p (at most kMaxDoubleChars); returns the end.
inline char* format_shortest(char* p, double x) {
  return std::to_chars(p, p + kMaxDoubleChars, x).ptr;
}

/// Formats rows [first, last) of row-major `data` (`cols` numbers a row, separated by spaces, each row
/// ended by '\n') into `buf`, which has room for (last − first)·cols·(kMaxDoubleChars + 1) bytes; returns
/// the bytes written.
std::size_t format_rows(char* buf, const double* data, std::size_t first, std::size_t last, std::size_t cols);

/// `header` (a comment line with its '\n'), then `rows` lines of `cols` numbers separated by spaces, from
/// row-major `data`.
std::string format_table(std::string_view header, const double* data, std::size_t rows, std::size_t cols);

/// The same text written to `out` in chunks of about 1 MiB, one fwrite each (no whole-file string).
void write_table(AtomicFile& out, std::string_view header, const double* data, std::size_t rows,
                 std::size_t cols);

}  // namespace strapbench::io
