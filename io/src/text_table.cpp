#include "strapbench/io/text_table.hpp"

#include <charconv>
#include <cmath>

#include "strapbench/io/atomic_file.hpp"
#include "strapbench/io/error.hpp"
#include "strapbench/io/large_buffer.hpp"
#include "text_rows.hpp"

namespace strapbench::io {

std::string where(const std::string& path, long line, const std::string& what) {
  return line > 0 ? path + ":" + std::to_string(line) + ": " + what : path + ": " + what;
}

namespace {

std::vector<std::string_view> split(std::string_view s) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && detail::is_sep(s[i]))
      ++i;
    std::size_t j = i;
    while (j < s.size() && !detail::is_sep(s[j]))
      ++j;
    if (j > i)
      out.push_back(s.substr(i, j - i));
    i = j;
  }
  return out;
}

}  // namespace

namespace detail {

bool parse_line(std::string_view s, const std::string& path, long n, std::span<const std::string_view> names,
                double* values) {
  if (const auto hash = s.find('#'); hash != std::string_view::npos)
    s = s.substr(0, hash);
  const auto fields = split(s);
  if (fields.empty())
    return false;
  if (fields.size() != names.size())
    throw InputError(
        where(path, n,
              "expected " + std::to_string(names.size()) + " columns, got " + std::to_string(fields.size())));
  for (std::size_t i = 0; i < fields.size(); ++i)
    values[i] = parse_finite(
        fields[i], where(path, n, "field " + std::to_string(i + 1) + " (" + std::string(names[i]) + ")"));
  return true;
}

void throw_no_rows(const std::string& path) {
  throw InputError(where(path, 0, "no data rows"));
}

}  // namespace detail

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
  const ByteBuffer text = read_whole_file(path);
  std::vector<double> values(names.size());
  detail::for_each_row(std::string_view(text.data(), text.size()), path, names,
                       [&](long line, const double* v) {
                         values.assign(v, v + names.size());
                         row(line, values);
                       });
}

void write_file_atomic(const std::string& path, const std::string& content) {
  AtomicFile out(path);
  out.write(content.data(), content.size());
  out.commit();
}

}  // namespace strapbench::io
