// Many navigation tracks at once, one file each (propagate --out: DIR/vehicle_<i>.nav): buffered in memory
// up to a bound and appended to each file's temporary (io::AtomicFile's convention) when the buffer is full,
// so that memory stays bounded whatever the epochs and no descriptor is held per file; renamed into place at
// the end, or removed.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "strapbench/io/file_format.hpp"
#include "strapbench/io/gps_time.hpp"
#include "strapbench/io/nav_file.hpp"

namespace strapbench::io {

class TrackFiles {
 public:
  static constexpr std::size_t kBufferRecords = std::size_t(1) << 20;  ///< records held, at most (80 MB)
  /// Tracks `first` … `first + n − 1`, in `dir` (which must exist).
  TrackFiles(std::string dir, std::size_t first, std::size_t n, FileFormat format, const GpsClock& clock);
  TrackFiles(const TrackFiles&) = delete;
  TrackFiles& operator=(const TrackFiles&) = delete;
  /// Removes every temporary unless finish() ran: an error on the way leaves no file.
  ~TrackFiles();
  /// The next record of track i (0 … n − 1); appends every track's buffer when it is full.
  void add(std::size_t i, const NavRecord& r);
  /// Appends every track's buffered records to its temporary; InputError "path: cannot write: ...".
  void flush();
  /// Renames the tracks into place but those with bad[i], whose temporaries are removed; InputError
  /// "path: cannot replace: ...".
  void finish(const std::vector<bool>& bad);
  /// The file of track i.
  std::string path(std::size_t i) const;

 private:
  std::string dir_;
  std::size_t first_;
  std::vector<std::vector<NavRecord>> buf_;
  FileFormat format_;
  GpsClock clock_;
  std::size_t held_ = 0;
  bool started_ = false;  ///< a temporary may exist
  bool flushed_ = false;  ///< every track has its temporary: appends from here on
  bool finished_ = false;
};

}  // namespace strapbench::io
