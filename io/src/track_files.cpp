#include "strapbench/io/track_files.hpp"

#include "strapbench/io/atomic_file.hpp"
#include "strapbench/io/error.hpp"

namespace strapbench::io {

TrackFiles::TrackFiles(std::string dir, std::size_t first, std::size_t n, FileFormat format,
                       const GpsClock& clock)
    : dir_(std::move(dir)), first_(first), buf_(n), format_(format), clock_(clock) {}

TrackFiles::~TrackFiles() {
  if (started_ && !finished_)
    for (std::size_t i = 0; i < buf_.size(); ++i)
      AtomicFile::discard_temporary(path(i));
}

std::string TrackFiles::path(std::size_t i) const {
  return dir_ + "/vehicle_" + std::to_string(first_ + i) + ".nav";
}

void TrackFiles::add(std::size_t i, const NavRecord& r) {
  buf_[i].push_back(r);
  if (++held_ >= kBufferRecords)
    flush();
}

void TrackFiles::flush() {
  for (std::size_t i = 0; i < buf_.size(); ++i) {
    if (buf_[i].empty())
      continue;
    started_ = true;  // from here on a temporary may exist
    AtomicFile::append_temporary(path(i), format_nav(buf_[i], format_, clock_), !flushed_);
    buf_[i].clear();
    buf_[i].shrink_to_fit();
  }
  held_ = 0;
  flushed_ = true;
}

void TrackFiles::finish(const std::vector<bool>& bad) {
  flush();
  for (std::size_t i = 0; i < buf_.size(); ++i) {
    if (!bad[i])
      AtomicFile::commit_temporary(path(i));
    else if (!AtomicFile::discard_temporary(path(i)))
      throw InputError(where(path(i), 0, "cannot replace"));
  }
  finished_ = true;
}

}  // namespace strapbench::io
