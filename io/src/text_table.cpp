#include "strapbench/io/text_table.hpp"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

#include "strapbench/io/error.hpp"

namespace strapbench::io {

std::string where(const std::string& path, long line, const std::string& what) {
  return line > 0 ? path + ":" + std::to_string(line) + ": " + what : path + ": " + what;
}

namespace {

bool is_sep(char c) {
  return c == ' ' || c == '\t' || c == ',' || c == '\r';
}

std::vector<std::string_view> split(std::string_view s) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && is_sep(s[i]))
      ++i;
    std::size_t j = i;
    while (j < s.size() && !is_sep(s[j]))
      ++j;
    if (j > i)
      out.push_back(s.substr(i, j - i));
    i = j;
  }
  return out;
}

}  // namespace

double parse_finite(std::string_view text, const std::string& what) {
  double v = 0.0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, v);
  if (ec == std::errc::result_out_of_range)
    throw InputError(what + ": '" + std::string(text) + "' is out of range");
  if (ec != std::errc() || ptr != end)
    throw InputError(what + ": '" + std::string(text) + "' is not a number");
  if (!std::isfinite(v))
    throw InputError(what + ": '" + std::string(text) + "' is not finite");
  return v;
}

std::vector<double> parse_list(std::string_view text, std::size_t count, const std::string& what) {
  const auto fields = split(text);
  if (fields.size() != count)
    throw InputError(what + ": expected " + std::to_string(count) + " values, got " +
                     std::to_string(fields.size()));
  std::vector<double> out;
  for (std::size_t i = 0; i < count; ++i)
    out.push_back(parse_finite(fields[i], what + ": value " + std::to_string(i + 1)));
  return out;
}

void read_table(const std::string& path, const std::vector<std::string_view>& names,
                const std::function<void(long, const std::vector<double>&)>& row) {
  std::ifstream in(path);
  if (!in)
    throw InputError(where(path, 0, std::string("cannot open: ") + std::strerror(errno)));
  std::string line;
  std::vector<double> values(names.size());
  long n = 0, rows = 0;
  while (std::getline(in, line)) {
    ++n;
    std::string_view s(line);
    if (const auto hash = s.find('#'); hash != std::string_view::npos)
      s = s.substr(0, hash);
    const auto fields = split(s);
    if (fields.empty())
      continue;
    if (fields.size() != names.size())
      throw InputError(where(
          path, n,
          "expected " + std::to_string(names.size()) + " columns, got " + std::to_string(fields.size())));
    for (std::size_t i = 0; i < fields.size(); ++i)
      values[i] = parse_finite(
          fields[i], where(path, n, "field " + std::to_string(i + 1) + " (" + std::string(names[i]) + ")"));
    row(n, values);
    ++rows;
  }
  if (in.bad())
    throw InputError(where(path, n, "read error"));
  if (rows == 0)
    throw InputError(where(path, 0, "no data rows"));
}

void write_file_atomic(const std::string& path, const std::string& content) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out)
      throw InputError(where(path, 0, std::string("cannot write: ") + std::strerror(errno)));
    out << content;
    out.flush();
    if (!out) {
      std::remove(tmp.c_str());
      throw InputError(where(path, 0, "write failed"));
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string err = std::strerror(errno);
    std::remove(tmp.c_str());
    throw InputError(where(path, 0, "cannot replace: " + err));
  }
}

}  // namespace strapbench::io
