// Large buffers without a page fault per 4 KiB. Touching fresh memory costs a fault per page, and on a
// virtual machine each is dear: 100 MB first touched cost 0.39 s of CPU on the 2-core AMD EPYC (Zen 5)
// VM, 0.01-0.19 s with transparent huge pages (io/README.md). Files of 10^8 bytes are what io/ reads.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace strapbench::io {

/// Asks the kernel for transparent huge pages over the whole 2 MiB pages inside [p, p + bytes); a hint,
/// without effect where THP is off or the range is small.
void advise_huge_pages(void* p, std::size_t bytes);

/// v.reserve(n), with huge pages advised over the new storage before anything touches it.
template <class T>
void reserve_large(std::vector<T>& v, std::size_t n) {
  if (n <= v.capacity())
    return;
  v.reserve(n);
  advise_huge_pages(v.data(), v.capacity() * sizeof(T));
}

/// An uninitialized byte buffer (anonymous memory, huge pages advised).
class ByteBuffer {
 public:
  ByteBuffer() = default;
  explicit ByteBuffer(std::size_t bytes);
  ByteBuffer(ByteBuffer&& o) noexcept : p_(o.p_), cap_(o.cap_), size_(o.size_) { o.p_ = nullptr, o.cap_ = 0; }
  ByteBuffer& operator=(ByteBuffer&& o) noexcept;
  ~ByteBuffer();
  char* data() { return p_; }
  const char* data() const { return p_; }
  std::size_t size() const { return size_; }
  std::size_t capacity() const { return cap_; }
  void set_size(std::size_t n) { size_ = n; }
  /// Grows to at least `bytes` of capacity, keeping the contents.
  void grow(std::size_t bytes);

 private:
  char* p_ = nullptr;
  std::size_t cap_ = 0, size_ = 0;
};

/// The whole file in one read (more reads only for a pipe, whose size is not known). Throws InputError
/// "path: cannot open: ..." or "path: read error: ...".
ByteBuffer read_whole_file(const std::string& path);

}  // namespace strapbench::io
