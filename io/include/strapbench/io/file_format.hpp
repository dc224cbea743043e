// Which format a file is in: `.npy` (NumPy's binary format, io/README.md) by its extension, text otherwise.
#pragma once

#include <string>
#include <string_view>

namespace strapbench::io {

enum class FileFormat { text, npy };

/// `.npy` (exactly, lower case) is NumPy's format; every other name is text.
inline FileFormat format_of(std::string_view path) {
  return path.size() >= 4 && path.substr(path.size() - 4) == ".npy" ? FileFormat::npy : FileFormat::text;
}

/// Parses "text" or "npy" (the CLI's --format); `what` names the option in the message.
FileFormat parse_file_format(const std::string& text, const std::string& what);

/// ".txt" or ".npy".
inline const char* extension(FileFormat f) {
  return f == FileFormat::npy ? ".npy" : ".txt";
}

}  // namespace strapbench::io
