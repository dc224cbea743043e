#include "strapbench/io/file_format.hpp"

#include "strapbench/io/error.hpp"

namespace strapbench::io {

FileFormat parse_file_format(const std::string& text, const std::string& what) {
  if (text == "text")
    return FileFormat::text;
  if (text == "npy")
    return FileFormat::npy;
  if (text == "kf-gins")
    return FileFormat::kf_gins;
  throw InputError(what + ": '" + text + "' is none of text, npy, kf-gins");
}

std::optional<FileFormat> parse_read_format(const std::string& text, const std::string& what) {
  if (text == "auto")
    return std::nullopt;
  if (text != "text" && text != "npy" && text != "kf-gins")
    throw InputError(what + ": '" + text + "' is none of auto, text, npy, kf-gins");
  return parse_file_format(text, what);
}

const char* format_name(FileFormat f) {
  switch (f) {
    case FileFormat::npy:
      return "npy";
    case FileFormat::kf_gins:
      return "kf-gins";
    case FileFormat::text:
      break;
  }
  return "text";
}

void check_format_path(FileFormat f, const std::string& path, const std::string& what) {
  const bool npy_name = format_of(path) == FileFormat::npy;
  if (f == FileFormat::npy && !npy_name)
    throw InputError(what + ": --format npy writes NumPy's format, and its file name must end in .npy ('" +
                     path + "')");
  if (f != FileFormat::npy && npy_name)
    throw InputError(what + ": '" + path + "' ends in .npy, which readers take as NumPy's format; --format " +
                     format_name(f) + " is text");
}

}  // namespace strapbench::io
