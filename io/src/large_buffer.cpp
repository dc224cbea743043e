#include "strapbench/io/large_buffer.hpp"

#include <sys/mman.h>
#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <new>
#include <utility>

#include "strapbench/io/error.hpp"

namespace strapbench::io {

namespace {
constexpr std::size_t kHuge = std::size_t(2) << 20;
}

void advise_huge_pages(void* p, std::size_t bytes) {
#ifdef MADV_HUGEPAGE
  const auto first = (reinterpret_cast<std::uintptr_t>(p) + kHuge - 1) & ~(kHuge - 1);
  const auto last = (reinterpret_cast<std::uintptr_t>(p) + bytes) & ~(kHuge - 1);
  if (last > first)
    (void)madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
#else
  (void)p, (void)bytes;
#endif
}

ByteBuffer::ByteBuffer(std::size_t bytes) {
  grow(bytes);
}

ByteBuffer& ByteBuffer::operator=(ByteBuffer&& o) noexcept {
  std::swap(p_, o.p_);
  std::swap(cap_, o.cap_);
  std::swap(size_, o.size_);
  return *this;
}

ByteBuffer::~ByteBuffer() {
  if (p_)
    munmap(p_, cap_);
}

void ByteBuffer::grow(std::size_t bytes) {
  if (bytes <= cap_)
    return;
  const std::size_t cap = (std::max(bytes, 2 * cap_) + kHuge - 1) & ~(kHuge - 1);
  void* q = mmap(nullptr, cap, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (q == MAP_FAILED)
    throw std::bad_alloc();
  advise_huge_pages(q, cap);
  if (p_) {
    std::memcpy(q, p_, size_);
    munmap(p_, cap_);
  }
  p_ = static_cast<char*>(q);
  cap_ = cap;
}

ByteBuffer read_whole_file(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f)
    throw InputError(where(path, 0, std::string("cannot open: ") + std::strerror(errno)));
  struct stat st {};
  const bool regular = fstat(fileno(f), &st) == 0 && S_ISREG(st.st_mode);
  ByteBuffer buf(regular ? std::size_t(st.st_size) + 1 : kHuge);
  std::size_t n = 0;
  for (;;) {
    if (n == buf.capacity()) {
      buf.set_size(n);
      buf.grow(2 * n);
    }
    const std::size_t got = std::fread(buf.data() + n, 1, buf.capacity() - n, f);
    n += got;
    if (got == 0)
      break;
  }
  const bool failed = std::ferror(f);
  const int err = errno;
  std::fclose(f);
  if (failed)
    throw InputError(where(path, 0, std::string("read error: ") + std::strerror(err)));
  buf.set_size(n);
  return buf;
}

}  // namespace strapbench::io
