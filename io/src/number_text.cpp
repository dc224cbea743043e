#include "strapbench/io/number_text.hpp"

#include "strapbench/io/large_buffer.hpp"

#include <algorithm>
#include <vector>

namespace strapbench::io {

namespace {

/// s.reserve(n) with huge pages advised over the new storage (a 100 MB text is first touched here).
void reserve_large(std::string& s, std::size_t n) {
  s.reserve(n);
  advise_huge_pages(s.data(), s.capacity());
}

}  // namespace

std::size_t format_rows(char* buf, const double* data, std::size_t first, std::size_t last,
                        std::size_t cols) {
  char* p = buf;
  for (std::size_t r = first; r < last; ++r) {
    const double* row = data + r * cols;
    for (std::size_t c = 0; c < cols; ++c) {
      p = format_shortest(p, row[c]);
      *p++ = c + 1 < cols ? ' ' : '\n';
    }
  }
  return std::size_t(p - buf);
}

std::string format_table(std::string_view header, const double* data, std::size_t rows, std::size_t cols) {
  std::string s;
  reserve_large(s, header.size() + rows * cols * 24);  // 22 characters a number is typical
  s = header;
  const std::size_t kChunk = 4096;
  std::vector<char> buf(kChunk * cols * (kMaxDoubleChars + 1));
  for (std::size_t r = 0; r < rows; r += kChunk) {
    const std::size_t last = std::min(rows, r + kChunk);
    s.append(buf.data(), format_rows(buf.data(), data, r, last, cols));
  }
  return s;
}

void write_table(AtomicFile& out, std::string_view header, const double* data, std::size_t rows,
                 std::size_t cols) {
  out.write(header.data(), header.size());
  // Rows per chunk: about 1 MiB of text at the typical 22 characters per number, never past the buffer.
  const std::size_t chunk = std::max<std::size_t>(1, (std::size_t(1) << 20) / (22 * cols));
  std::vector<char> buf(chunk * cols * (kMaxDoubleChars + 1));
  for (std::size_t r = 0; r < rows; r += chunk) {
    const std::size_t last = std::min(rows, r + chunk);
    out.write(buf.data(), format_rows(buf.data(), data, r, last, cols));
  }
}

}  // namespace strapbench::io
