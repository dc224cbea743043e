// The one writer of a file of numeric rows (private to io/): the IMU and navigation writers call it.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace strapbench::io::detail {

/// Writes `rows` × `cols` row-major doubles to `path` atomically (nothing half-written): as .npy by the
/// path's extension (file_format.hpp), otherwise text, the comment line `header` (with its '\n') first.
void write_rows(const std::string& path, std::string_view header, const double* data, std::size_t rows,
                std::size_t cols);

}  // namespace strapbench::io::detail
