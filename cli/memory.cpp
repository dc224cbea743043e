// The memory checks of the commands (memory.hpp).
#include "memory.hpp"

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>
#include <vector>

#include "strapbench/io/error.hpp"
#include "strapbench/io/file_format.hpp"
#include "strapbench/io/text_table.hpp"

namespace strapbench::cli {

double available_memory_bytes() {
  std::FILE* f = std::fopen("/proc/meminfo", "r");
  if (!f)
    return std::numeric_limits<double>::infinity();
  char line[256];
  double kb = -1;
  while (std::fgets(line, sizeof line, f))
    if (std::sscanf(line, "MemAvailable: %lf kB", &kb) == 1)
      break;
  std::fclose(f);
  return kb > 0 ? kb * 1024.0 : std::numeric_limits<double>::infinity();
}

MemoryLimit MemoryLimit::from(std::optional<double> max_memory_gb) {
  if (!max_memory_gb)
    return {available_memory_bytes(), false};
  return {*max_memory_gb * 1e9, true};
}

void require_memory(const std::string& what, double need_bytes, const std::string& detail,
                    const MemoryLimit& limit, const std::string& hint) {
  if (need_bytes <= limit.bytes)
    return;
  char buf[200];
  std::snprintf(buf, sizeof buf, "the run needs about %.3g GB", need_bytes * 1e-9);
  std::string msg = what + ": " + buf + (detail.empty() ? "" : " (" + detail + ")");
  std::snprintf(buf, sizeof buf, ", more than the %.3g GB %s", limit.bytes * 1e-9,
                limit.asked ? "of --max-memory" : "available (MemAvailable)");
  msg += buf;
  if (!hint.empty())
    msg += "; " + hint;
  throw io::InputError(msg);
}

std::size_t count_lines(const std::string& path) {
  if (io::format_of(path) == io::FileFormat::npy) {  // binary: its size over one IMU row bounds its rows
    std::error_code ec;
    const auto bytes = std::filesystem::file_size(path, ec);
    return ec ? 0 : std::size_t(bytes / (7 * sizeof(double)));
  }
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f)
    return 0;
  std::vector<char> buf(1 << 20);
  std::size_t lines = 0, got = 0;
  char last = '\n';
  while ((got = std::fread(buf.data(), 1, buf.size(), f)) > 0) {
    for (const char* p = buf.data();
         (p = static_cast<const char*>(std::memchr(p, '\n', got - std::size_t(p - buf.data())))); ++p)
      ++lines;
    last = buf[got - 1];
  }
  std::fclose(f);
  return lines + (last != '\n');
}

}  // namespace strapbench::cli
