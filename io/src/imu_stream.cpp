#include "strapbench/io/imu_stream.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstring>

#include "strapbench/io/error.hpp"
#include "strapbench/io/file_format.hpp"
#include "strapbench/io/large_buffer.hpp"
#include "strapbench/io/npy.hpp"
#include "text_rows.hpp"

namespace strapbench::io {

namespace {

constexpr std::array<std::string_view, kImuColumns> kImuNames = {"time",   "dtheta_x", "dtheta_y", "dtheta_z",
                                                                 "dvel_x", "dvel_y",   "dvel_z"};

/// Reads up to `bytes` at `offset` (pread; -1: the current position), retrying short reads; returns the
/// bytes read, fewer only at the end of the file.
std::size_t read_fully(int fd, char* p, std::size_t bytes, off_t offset, const std::string& path) {
  std::size_t n = 0;
  while (n < bytes) {
    const ssize_t got =
        offset < 0 ? ::read(fd, p + n, bytes - n) : ::pread(fd, p + n, bytes - n, offset + off_t(n));
    if (got < 0 && errno == EINTR)
      continue;
    if (got < 0)
      throw InputError(where(path, 0, std::string("read error: ") + std::strerror(errno)));
    if (got == 0)
      break;
    n += std::size_t(got);
  }
  return n;
}

}  // namespace

// opt_ precedes checks_ in the class (checks_ keeps a reference to it).
ImuStream::ImuStream(const std::string& path, const ImuReadOptions& opt, std::size_t chunk_bytes)
    : path_(path), opt_(opt), checks_(opt_), chunk_bytes_(std::max<std::size_t>(chunk_bytes, 1)) {
  fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd_ < 0)
    throw InputError(where(path, 0, std::string("cannot open: ") + std::strerror(errno)));
  npy_ = format_of(path) == FileFormat::npy;
  if (!npy_) {
    buf_.resize(chunk_bytes_);
    // About 150 bytes a line at full precision: room for the tags without copies as they grow (a guess).
    struct stat st {};
    const std::size_t guess = fstat(fd_, &st) == 0 && S_ISREG(st.st_mode) ? std::size_t(st.st_size) / 128 : 0;
    reserve_large(times_, guess + 16);
    reserve_large(lines_, guess + 16);
    return;
  }
  // As read_npy: the header, a regular file, its size exactly the shape's.
  try {
    std::string head(4096, '\0');
    head.resize(read_fully(fd_, head.data(), head.size(), 0, path));
    const NpyShape shape = parse_npy_header(head, path, kImuColumns, npy_offset_);
    struct stat st {};
    if (fstat(fd_, &st) != 0 || !S_ISREG(st.st_mode))
      throw InputError(where(path, 0, "not a regular file"));
    npy_rows_ = npy_rows_to_read(shape, std::size_t(st.st_size) - npy_offset_, kImuColumns, 0, path);
    reserve_large(times_, npy_rows_);
  } catch (...) {
    ::close(fd_);
    throw;
  }
}

ImuStream::~ImuStream() {
  if (fd_ >= 0)
    ::close(fd_);
}

std::span<const ImuRecord> ImuStream::next() {
  records_.clear();
  while (records_.empty() && !done_) {
    if (npy_)
      next_npy();
    else
      next_text();
  }
  return records_;
}

void ImuStream::next_text() {
  if (eof_) {
    finish();
    return;
  }
  if (have_ == buf_.size())  // a line longer than the buffer
    buf_.resize(2 * buf_.size());
  have_ += read_fully(fd_, buf_.data() + have_, buf_.size() - have_, -1, path_);
  eof_ = have_ < buf_.size();
  // Whole lines only, but for the file's last, which may lack its '\n'.
  std::size_t end = have_;
  if (!eof_) {
    const char* p = buf_.data();
    std::size_t k = have_;
    while (k > 0 && p[k - 1] != '\n')
      --k;
    end = k;
  }
  if (end == 0 && !eof_)
    return;
  detail::for_each_row_in(
      std::string_view(buf_.data(), end), path_, kImuNames,
      [&](long line, const double* f) {
        ImuRecord r;
        std::memcpy(&r, f, sizeof r);
        records_.push_back(r);
        times_.push_back(r.t);
        lines_.push_back(line);
        if (const auto problem = checks_(r))
          throw InputError(where(path_, lines_[problem->index], problem->reason));
      },
      line_);
  std::memmove(buf_.data(), buf_.data() + end, have_ - end);
  have_ -= end;
}

void ImuStream::next_npy() {
  if (npy_next_ == npy_rows_) {
    finish();
    return;
  }
  const std::size_t rows =
      std::min(npy_rows_ - npy_next_, std::max<std::size_t>(1, chunk_bytes_ / sizeof(ImuRecord)));
  records_.resize(rows);
  const std::size_t bytes = rows * sizeof(ImuRecord);
  if (read_fully(fd_, reinterpret_cast<char*>(records_.data()), bytes,
                 off_t(npy_offset_ + npy_next_ * sizeof(ImuRecord)), path_) != bytes)
    throw InputError(where(path_, 0, "read error: the file ended before the rows its shape announces"));
  // As check_imu_records: each record's fields finite, then its sample checks, at "file: row R" (from 1).
  const auto place = [&](std::size_t i) { return path_ + ": row " + std::to_string(i + 1); };
  for (std::size_t i = 0; i < rows; ++i) {
    const ImuRecord& r = records_[i];
    if (const std::string why = imu_nonfinite_problem(r); !why.empty())
      throw InputError(place(npy_next_ + i) + ": " + why);
    times_.push_back(r.t);
    if (const auto problem = checks_(r))
      throw InputError(place(problem->index) + ": " + problem->reason);
  }
  npy_next_ += rows;
}

void ImuStream::finish() {
  done_ = true;
  if (times_.empty())
    detail::throw_no_rows(path_);
  if (const auto gap = imu_gap_problem(std::span<const double>(times_), opt_.max_gap))
    throw InputError(npy_ ? path_ + ": row " + std::to_string(gap->index + 1) + ": " + gap->reason
                          : where(path_, lines_[gap->index], gap->reason));
}

}  // namespace strapbench::io
