// A file that appears complete or not at all: written to `path.tmp` beside it, renamed over `path` on
// commit(), removed if never committed (an error on the way leaves nothing half-written).
#pragma once

#include <cstddef>
#include <cstdio>
#include <string>
#include <string_view>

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

  // The same convention for many files written in pieces without a descriptor each (propagate's tracks,
  // one per vehicle): the owner calls discard_temporary for each file it does not commit.
  /// Appends `text` to the temporary of `path` (`fresh`: creates it anew); InputError "path: cannot write:
  /// ..." or "path: write failed: ...".
  static void append_temporary(const std::string& path, std::string_view text, bool fresh);
  /// Renames the temporary of `path` over it; InputError "path: cannot replace: ...".
  static void commit_temporary(const std::string& path);
  /// Removes the temporary of `path`; false when there was none to remove.
  static bool discard_temporary(const std::string& path);

 private:
  std::string path_, tmp_;
  std::FILE* f_ = nullptr;
};

}  // namespace strapbench::io
