// What a run may allocate: the machine's available memory (or --max-memory), and the check every command
// makes before it allocates in proportion to its input (issue 19).
#pragma once

#include <cstddef>
#include <optional>
#include <string>

namespace strapbench::cli {

/// MemAvailable of /proc/meminfo [bytes]; infinity when it cannot be read (then nothing is refused).
double available_memory_bytes();

/// The limit [bytes]: `--max-memory GB` when given, else MemAvailable.
struct MemoryLimit {
  double bytes;
  bool asked;  ///< from --max-memory
  /// `max_memory_gb`: --max-memory, positive (its check, options.hpp), or nullopt.
  static MemoryLimit from(std::optional<double> max_memory_gb);
};

/// Throws io::InputError "`what`: the run needs about X GB (`detail`), more than the Y GB available
/// (MemAvailable) | of --max-memory; `hint`" when need > limit.
void require_memory(const std::string& what, double need_bytes, const std::string& detail,
                    const MemoryLimit& limit, const std::string& hint);

/// Lines in a file, counted in 1 MiB reads (no parsing, nothing kept): a reader's record count bound, so
/// that its memory is known before it allocates. 0 when the file cannot be opened (the reader names that).
/// A `.npy` IMU file has no lines: its size over one 7-double row bounds its rows instead.
std::size_t count_lines(const std::string& path);

}  // namespace strapbench::cli
