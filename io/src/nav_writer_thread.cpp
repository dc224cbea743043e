#include "strapbench/io/nav_writer_thread.hpp"

namespace strapbench::io {

NavWriterThread::NavWriterThread(const std::string& path, FileFormat format, const GpsClock& clock,
                                 std::size_t rows, const NavRecord& first, Check check)
    : check_(std::move(check)) {
  try {
    writer_.emplace(path, format, clock, rows);
  } catch (...) {
    error_ = std::current_exception();
  }
  take(std::span(&first, 1));
  thread_ = std::thread([this] { drain(); });
}

NavWriterThread::~NavWriterThread() {
  wait();
}

void NavWriterThread::add(std::vector<NavParts>& epochs) {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return queue_.size() < kQueued; });
  queue_.push_back(std::move(epochs));
  epochs.clear();
  if (!free_.empty()) {
    epochs = std::move(free_.back());
    free_.pop_back();
  }
  changed_.notify_all();
}

void NavWriterThread::wait() {
  if (!thread_.joinable())
    return;
  {
    std::lock_guard lock(mutex_);
    closed_ = true;
  }
  changed_.notify_all();
  thread_.join();
}

void NavWriterThread::commit() {
  wait();
  if (error_)
    std::rethrow_exception(error_);
  writer_->commit();
}

/// The check of the records, then their writing; after an error in either, the file is no longer
/// written (and after the check's, nothing more is checked).
void NavWriterThread::take(std::span<const NavRecord> records) {
  try {
    if (!check_failed_ && check_)
      check_(records);
  } catch (...) {
    check_failed_ = true;
    if (!error_)
      error_ = std::current_exception();
  }
  if (error_)
    return;
  try {
    writer_->write(records);
  } catch (...) {
    error_ = std::current_exception();
  }
}

/// The writing thread: the queue's chunks in order, until wait().
void NavWriterThread::drain() {
  std::vector<NavParts> chunk;
  for (;;) {
    {
      std::unique_lock lock(mutex_);
      if (chunk.capacity() > 0) {
        chunk.clear();
        free_.push_back(std::move(chunk));
        chunk = {};
      }
      changed_.wait(lock, [&] { return !queue_.empty() || closed_; });
      if (queue_.empty())
        return;
      chunk = std::move(queue_.front());
      queue_.pop_front();
      changed_.notify_all();
    }
    records_.clear();
    for (const NavParts& e : chunk)
      records_.push_back(to_record(e));
    take(records_);
  }
}

}  // namespace strapbench::io
