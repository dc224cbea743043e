// Which format a file is in: `.npy` (NumPy's binary format, io/README.md) by its extension, text otherwise;
// a navigation text file in strapbench's 10 columns (time first) or KF-GINS' 11 (GPS week, seconds of
// week first; gps_time.hpp), told apart by the column count of its first data line.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace strapbench::io {

/// text: strapbench's text (navigation: 10 columns); npy: NumPy's binary (the same columns); kf_gins: the
/// 11-column navigation text of KF-GINS (an IMU file in this format is text: the 7 columns are the same).
enum class FileFormat { text, npy, kf_gins };

/// `.npy` (exactly, lower case) is NumPy's format; every other name is text.
inline FileFormat format_of(std::string_view path) {
  return path.size() >= 4 && path.substr(path.size() - 4) == ".npy" ? FileFormat::npy : FileFormat::text;
}

/// Parses "text", "npy" or "kf-gins" (the CLI's --format); `what` names the option in the message.
FileFormat parse_file_format(const std::string& text, const std::string& what);
/// The same, or "auto" (nullopt): a reader's format, detected from the file (nav_file.hpp).
std::optional<FileFormat> parse_read_format(const std::string& text, const std::string& what);

/// "text", "npy", "kf-gins".
const char* format_name(FileFormat f);

/// The extension of an IMU file: ".txt" or ".npy".
inline const char* extension(FileFormat f) {
  return f == FileFormat::npy ? ".npy" : ".txt";
}
/// The extension of a navigation file: ".txt", ".npy", or ".nav" for kf_gins (KF-GINS' name).
inline const char* nav_extension(FileFormat f) {
  return f == FileFormat::kf_gins ? ".nav" : extension(f);
}

/// A writer's format against the path it writes: InputError naming `what` when they disagree (npy needs a
/// `.npy` name and text formats another: readers take the format from the name).
void check_format_path(FileFormat f, const std::string& path, const std::string& what);

}  // namespace strapbench::io
