// A file that appears complete or not at all: written to `path.tmp` beside it, renamed over `path` on
// commit(), removed if never committed (an error on the way leaves nothing half-written).
#pragma once

#include <cstddef>
#include <cstdio>
#include <string>

namespace strapbench::io {

class AtomicFile {
 public:
  /// Throws InputError "path: cannot write: ..." if the temporary cannot be created.
  explicit AtomicFile(const std::string& path);
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  ~AtomicFile();
  /// One fwrite; throws InputError "path: write failed" on a short write.
  void write(const char* data, std::size_t bytes);
  /// Flushes, closes and renames over the path; throws InputError on failure (nothing left behind).
  void commit();
  const std::string& path() const { return path_; }

 private:
  std::string path_, tmp_;
  std::FILE* f_ = nullptr;
};

}  // namespace strapbench::io
