#include "strapbench/io/npy.hpp"

#include <sys/stat.h>

#include <bit>
#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <memory>
#include <vector>

#include "strapbench/io/error.hpp"

namespace strapbench::io {

static_assert(std::endian::native == std::endian::little,
              "the .npy reader and writer copy float64 bytes as they are: a little-endian host is assumed");

namespace {

constexpr char kMagic[] = "\x93NUMPY";
constexpr std::size_t kMagicLen = 6;
/// The bytes the header is looked for in: 64 hold any shape this writer gives, numpy's may need more.
constexpr std::size_t kHeadBytes = 4096;

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw InputError(where(path, 0, what));
}

/// The Python dict literal of a .npy header, read strictly enough for what numpy.save writes.
struct HeaderDict {
  std::string descr;
  bool has_descr = false, has_order = false, has_shape = false, fortran = false;
  std::vector<std::size_t> shape;
};

class DictReader {
 public:
  DictReader(std::string_view s, const std::string& path) : s_(s), path_(path) {}
  HeaderDict read() {
    HeaderDict d;
    expect('{');
    for (;;) {
      skip();
      if (peek() == '}')
        break;
      const std::string key = quoted();
      expect(':');
      skip();
      if (key == "descr") {
        d.descr = quoted(), d.has_descr = true;
      } else if (key == "fortran_order") {
        if (word("True"))
          d.fortran = true;
        else if (!word("False"))
          bad("fortran_order is neither True nor False");
        d.has_order = true;
      } else if (key == "shape") {
        d.shape = tuple(), d.has_shape = true;
      } else {
        bad("unknown key '" + key + "'");
      }
      skip();
      if (peek() == ',')
        ++i_;
    }
    return d;
  }

 private:
  [[noreturn]] void bad(const std::string& what) { fail(path_, "not a .npy header: " + what); }
  void skip() {
    while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\t'))
      ++i_;
  }
  char peek() {
    skip();
    return i_ < s_.size() ? s_[i_] : '\0';
  }
  void expect(char c) {
    if (peek() != c)
      bad(std::string("expected '") + c + "'");
    ++i_;
  }
  bool word(std::string_view w) {
    if (s_.substr(i_, w.size()) != w)
      return false;
    i_ += w.size();
    return true;
  }
  std::string quoted() {
    const char q = peek();
    if (q != '\'' && q != '"')
      bad("expected a quoted key or string");
    const std::size_t close = s_.find(q, i_ + 1);
    if (close == std::string_view::npos)
      bad("unterminated string");
    std::string out(s_.substr(i_ + 1, close - i_ - 1));
    i_ = close + 1;
    return out;
  }
  std::vector<std::size_t> tuple() {
    expect('(');
    std::vector<std::size_t> out;
    for (;;) {
      if (peek() == ')')
        break;
      std::size_t v = 0;
      const auto [ptr, ec] = std::from_chars(s_.data() + i_, s_.data() + s_.size(), v);
      if (ec != std::errc())
        bad("shape: expected a whole number");
      i_ = std::size_t(ptr - s_.data());
      out.push_back(v);
      if (peek() == ',')
        ++i_;
      else if (peek() != ')')
        bad("shape: expected ',' or ')'");
    }
    ++i_;
    return out;
  }
  std::string_view s_;
  const std::string& path_;
  std::size_t i_ = 0;
};

}  // namespace

std::string npy_header(std::size_t rows, std::size_t cols) {
  std::string dict = "{'descr': '<f8', 'fortran_order': False, 'shape': (" + std::to_string(rows) + ", " +
                     std::to_string(cols) + "), }";
  const std::size_t unpadded = kMagicLen + 2 + 2 + dict.size() + 1;
  dict.append((64 - unpadded % 64) % 64, ' ');
  dict += '\n';
  std::string h(kMagic, kMagicLen);
  h += char(1), h += char(0);
  h += char(dict.size() & 0xff), h += char(dict.size() >> 8);
  return h + dict;
}

NpyShape parse_npy_header(std::string_view b, const std::string& path, std::size_t cols,
                          std::size_t& data_offset) {
  if (b.size() < kMagicLen + 2 || b.substr(0, kMagicLen) != std::string_view(kMagic, kMagicLen))
    fail(path, "not a .npy file (no \\x93NUMPY magic at its start)");
  const auto major = static_cast<unsigned char>(b[6]);
  if (major < 1 || major > 3)
    fail(path, ".npy format version " + std::to_string(major) + " is not 1, 2 or 3");
  const std::size_t len_bytes = major == 1 ? 2 : 4;
  if (b.size() < 8 + len_bytes)
    fail(path, "truncated .npy header");
  std::size_t len = 0;
  for (std::size_t k = 0; k < len_bytes; ++k)
    len |= std::size_t(static_cast<unsigned char>(b[8 + k])) << (8 * k);
  data_offset = 8 + len_bytes + len;
  if (b.size() < data_offset)
    fail(path, "truncated .npy header (" + std::to_string(len) + " bytes announced)");
  const HeaderDict d = DictReader(b.substr(8 + len_bytes, len), path).read();
  if (!d.has_descr || !d.has_order || !d.has_shape)
    fail(path, "not a .npy header: 'descr', 'fortran_order' and 'shape' are required");
  if (d.descr != "<f8")
    fail(path, "dtype '" + d.descr + "' is not '<f8' (little-endian float64; numpy: a.astype('<f8'))");
  if (d.fortran)
    fail(path, "fortran_order is True: C order (row by row) is required (numpy: np.ascontiguousarray(a))");
  if (d.shape.size() != 2)
    fail(path, "shape has " + std::to_string(d.shape.size()) + " dimension(s), not 2 (rows, " +
                   std::to_string(cols) + ")");
  if (d.shape[1] != cols)
    fail(path, "expected " + std::to_string(cols) + " columns, got " + std::to_string(d.shape[1]));
  return {d.shape[0], d.shape[1]};
}

std::size_t npy_rows_to_read(const NpyShape& shape, std::size_t have, std::size_t cols, std::size_t max_rows,
                             const std::string& path) {
  if (shape.rows > (std::size_t(-1) / 8) / cols)
    fail(path, "shape too large");
  const std::size_t want = shape.rows * cols * sizeof(double);
  const std::size_t rows = max_rows > 0 && max_rows < shape.rows ? max_rows : shape.rows;
  if (have < want)
    fail(path, "truncated: the shape (" + std::to_string(shape.rows) + ", " + std::to_string(cols) +
                   ") needs " + std::to_string(want) + " bytes of data, the file has " +
                   std::to_string(have));
  if (have > want && rows == shape.rows)
    fail(path, std::to_string(have - want) + " bytes after the data its shape (" +
                   std::to_string(shape.rows) + ", " + std::to_string(cols) + ") announces");
  return rows;
}

std::size_t read_npy(const std::string& path, std::size_t cols,
                     const std::function<double*(std::size_t)>& storage, std::size_t max_rows) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!f)
    fail(path, std::string("cannot open: ") + std::strerror(errno));
  std::string head(kHeadBytes, '\0');
  head.resize(std::fread(head.data(), 1, head.size(), f.get()));
  std::size_t offset = 0;
  const NpyShape shape = parse_npy_header(head, path, cols, offset);
  struct stat st {};
  if (fstat(fileno(f.get()), &st) != 0 || !S_ISREG(st.st_mode))
    fail(path, "not a regular file");
  const std::size_t rows = npy_rows_to_read(shape, std::size_t(st.st_size) - offset, cols, max_rows, path);
  const std::size_t read_bytes = rows * cols * sizeof(double);
  double* out = storage(rows);
  if (read_bytes == 0)
    return 0;
  if (std::fseek(f.get(), long(offset), SEEK_SET) != 0 ||
      std::fread(out, 1, read_bytes, f.get()) != read_bytes)
    fail(path, std::string("read error: ") + std::strerror(errno));
  return rows;
}

std::size_t parse_npy(std::string_view bytes, const std::string& path, std::size_t cols,
                      const std::function<double*(std::size_t)>& storage, std::size_t max_rows) {
  std::size_t offset = 0;
  const NpyShape shape = parse_npy_header(bytes.substr(0, kHeadBytes), path, cols, offset);
  const std::size_t rows = npy_rows_to_read(shape, bytes.size() - offset, cols, max_rows, path);
  double* out = storage(rows);
  if (rows > 0)
    std::memcpy(out, bytes.data() + offset, rows * cols * sizeof(double));
  return rows;
}

void write_npy(AtomicFile& out, const double* data, std::size_t rows, std::size_t cols) {
  const std::string h = npy_header(rows, cols);
  out.write(h.data(), h.size());
  out.write(reinterpret_cast<const char*>(data), rows * cols * sizeof(double));
}

}  // namespace strapbench::io
