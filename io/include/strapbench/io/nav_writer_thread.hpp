// Navigation epochs written to a file by a thread of their own as they come (converting and formatting
// cost about what reading and mechanizing do): chunk by chunk, in order, each chunk converted to records,
// handed to a check and written through NavWriter, so that the file is whole (commit) or absent
// (io::AtomicFile). At most kQueued chunks wait; a converted chunk's storage comes back to the caller for
// its next chunk (fresh memory costs a page fault per 4 KiB).
#pragma once

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <optional>
#include <span>
#include <string>
#include <thread>
#include <vector>

#include "strapbench/io/nav_file.hpp"

namespace strapbench::io {

class NavWriterThread {
 public:
  /// Called on the writing thread with each chunk's records, in order, before they are written.
  using Check = std::function<void(std::span<const NavRecord>)>;
  static constexpr std::size_t kQueued = 2;  ///< chunks waiting, at most

  /// The file at `path` as NavWriter(path, format, clock, rows), its first record `first` checked and
  /// written before the thread starts (`clock` is kept by reference). An error opening the file is kept for
  /// commit(), as a write's: the chunks
  /// are still checked.
  NavWriterThread(const std::string& path, FileFormat format, const GpsClock& clock, std::size_t rows,
                  const NavRecord& first, Check check);
  NavWriterThread(const NavWriterThread&) = delete;
  NavWriterThread& operator=(const NavWriterThread&) = delete;
  /// Joins the thread; the file is removed unless committed.
  ~NavWriterThread();

  /// Hands over the next epochs (`epochs` is left empty, with a converted chunk's storage when there is
  /// one); waits while kQueued chunks wait.
  void add(std::vector<NavParts>& epochs);
  /// Waits until every chunk is checked and written (the file not yet in place).
  void wait();
  /// After wait(): the first error (opening or writing the file, or thrown by the check) rethrown, else the
  /// file renamed into place (NavWriter::commit).
  void commit();

 private:
  void take(std::span<const NavRecord> records);
  void drain();

  // The thread's alone until it is joined: the check, the writer, the records, the first error.
  Check check_;
  std::optional<NavWriter> writer_;
  std::vector<NavRecord> records_;  ///< the chunk being written
  std::exception_ptr error_;
  bool check_failed_ = false;
  // Shared, under mutex_.
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<std::vector<NavParts>> queue_;
  std::vector<std::vector<NavParts>> free_;  ///< converted chunks' storage, for the next
  bool closed_ = false;
  std::thread thread_;
};

}  // namespace strapbench::io
