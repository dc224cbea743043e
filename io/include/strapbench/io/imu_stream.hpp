// An IMU file read a chunk at a time: the records of read_imu_file with every one of its checks and
// messages, in a buffer of about `chunk_bytes` that is reused, so that a run over a long file keeps only
// the time tags (and, from text, the line numbers) of its samples: the gap check needs the whole file's
// median interval.
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "strapbench/io/imu_file.hpp"
#include "strapbench/io/record_checks.hpp"

namespace strapbench::io {

class ImuStream {
 public:
  /// About 1 MiB of text (7 000 samples) or 18 700 .npy rows a chunk.
  static constexpr std::size_t kChunkBytes = std::size_t(1) << 20;
  /// Opens `path` (text, or .npy by its extension), checking a .npy file's header and size; InputError
  /// "path: cannot open: ..." and read_imu_file's other messages.
  ImuStream(const std::string& path, const ImuReadOptions& opt, std::size_t chunk_bytes = kChunkBytes);
  ImuStream(const ImuStream&) = delete;
  ImuStream& operator=(const ImuStream&) = delete;
  ~ImuStream();

  /// The next records in file order, each checked as read_imu_file checks it (InputError at the first
  /// problem, with its message); valid until the next call. Empty at the end of the file, after the
  /// checks of the file as a whole: some data, and no gap (read_imu_file's messages).
  std::span<const ImuRecord> next();
  /// The rows of a .npy file (from its header), before any is read; nullopt for text.
  std::optional<std::size_t> rows() const {
    return npy_ ? std::optional<std::size_t>(npy_rows_) : std::nullopt;
  }

 private:
  void next_text();
  void next_npy();
  void finish();

  std::string path_;
  ImuReadOptions opt_;
  ImuSampleChecks checks_;  ///< over opt_, declared before it
  int fd_ = -1;
  bool npy_ = false, done_ = false, eof_ = false;
  std::size_t chunk_bytes_;
  std::vector<ImuRecord> records_;
  std::vector<double> times_;  ///< every record's time so far, for the gap check
  std::vector<long> lines_;    ///< text: every record's line
  // text
  std::vector<char> buf_;
  std::size_t have_ = 0;  ///< bytes in buf_ not yet parsed (from its start)
  long line_ = 0;
  // .npy
  std::size_t npy_rows_ = 0, npy_next_ = 0, npy_offset_ = 0;
};

}  // namespace strapbench::io
