#include "strapbench/io/atomic_file.hpp"

#include <cerrno>
#include <cstring>

#include "strapbench/io/error.hpp"

namespace strapbench::io {

AtomicFile::AtomicFile(const std::string& path) : path_(path), tmp_(path + ".tmp") {
  f_ = std::fopen(tmp_.c_str(), "wb");
  if (!f_)
    throw InputError(where(path_, 0, std::string("cannot write: ") + std::strerror(errno)));
}

AtomicFile::~AtomicFile() {
  if (f_) {
    std::fclose(f_);
    std::remove(tmp_.c_str());
  }
}

void AtomicFile::write(const char* data, std::size_t bytes) {
  if (bytes > 0 && std::fwrite(data, 1, bytes, f_) != bytes)
    throw InputError(where(path_, 0, std::string("write failed: ") + std::strerror(errno)));
}

void AtomicFile::commit() {
  std::FILE* f = f_;
  f_ = nullptr;
  if (std::fclose(f) != 0) {
    const std::string err = std::strerror(errno);
    std::remove(tmp_.c_str());
    throw InputError(where(path_, 0, "write failed: " + err));
  }
  if (std::rename(tmp_.c_str(), path_.c_str()) != 0) {
    const std::string err = std::strerror(errno);
    std::remove(tmp_.c_str());
    throw InputError(where(path_, 0, "cannot replace: " + err));
  }
}

void AtomicFile::append_temporary(const std::string& path, std::string_view text, bool fresh) {
  const std::string tmp = path + ".tmp";
  std::FILE* f = std::fopen(tmp.c_str(), fresh ? "wb" : "ab");
  if (!f)
    throw InputError(where(path, 0, std::string("cannot write: ") + std::strerror(errno)));
  const bool written = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  if (!(std::fclose(f) == 0 && written))
    throw InputError(where(path, 0, std::string("write failed: ") + std::strerror(errno)));
}

void AtomicFile::commit_temporary(const std::string& path) {
  const std::string tmp = path + ".tmp";
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string err = std::strerror(errno);
    std::remove(tmp.c_str());
    throw InputError(where(path, 0, "cannot replace: " + err));
  }
}

bool AtomicFile::discard_temporary(const std::string& path) {
  return std::remove((path + ".tmp").c_str()) == 0;
}

}  // namespace strapbench::io
