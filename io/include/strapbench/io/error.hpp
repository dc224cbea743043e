// The one error type of strapbench's readers and command line: a message that names the input and the
// place (file:line: field), for the user to fix their data. The CLI prints it and exits non-zero.
#pragma once

#include <stdexcept>
#include <string>

namespace strapbench::io {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// "path:line: what" (line 0: the file as a whole).
std::string where(const std::string& path, long line, const std::string& what);

}  // namespace strapbench::io
