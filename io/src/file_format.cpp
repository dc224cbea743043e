#include "strapbench/io/file_format.hpp"

#include "strapbench/io/error.hpp"

namespace strapbench::io {

FileFormat parse_file_format(const std::string& text, const std::string& what) {
  if (text == "text")
    return FileFormat::text;
  if (text == "npy")
    return FileFormat::npy;
  throw InputError(what + ": '" + text + "' is neither 'text' nor 'npy'");
}

}  // namespace strapbench::io
