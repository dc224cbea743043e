// NumPy's .npy format, version 1.0, for one C-order matrix of little-endian float64 (io/README.md):
//   "\x93NUMPY" 0x01 0x00, header length (uint16 LE), the header
//   "{'descr': '<f8', 'fortran_order': False, 'shape': (rows, cols), }" padded with spaces and ended by
//   '\n' so that the data start at a multiple of 64 bytes, then rows × cols doubles, row by row.
// `numpy.load(path)` returns the matrix; files from `numpy.save` (versions 1.0, 2.0, 3.0) read back.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <string_view>

#include "strapbench/io/atomic_file.hpp"

namespace strapbench::io {

struct NpyShape {
  std::size_t rows = 0, cols = 0;
};

/// The header bytes (magic to '\n') of a rows × cols float64 matrix; its size is a multiple of 64.
std::string npy_header(std::size_t rows, std::size_t cols);

/// Checks a header at the start of `bytes`: the magic, a version 1-3, descr '<f8', fortran_order False,
/// a 2-D shape of `cols` columns. Returns the shape and sets `data_offset`; InputError "path: ..." else.
NpyShape parse_npy_header(std::string_view bytes, const std::string& path, std::size_t cols,
                          std::size_t& data_offset);

/// The rows to read of a file whose data after the header hold `have` bytes: the rows its shape announces,
/// whose bytes must be exactly `have`, unless only the first `max_rows` (> 0) are wanted (the data may then
/// be longer). InputError "path: truncated: ..." or "path: N bytes after the data ..." else.
std::size_t npy_rows_to_read(const NpyShape& shape, std::size_t have, std::size_t cols, std::size_t max_rows,
                             const std::string& path);

/// Reads a matrix of `cols` columns: checks the header, calls `storage(rows)` for room for rows × cols
/// doubles and reads the data into it in one read; a file shorter or longer than its shape is an error.
/// `max_rows` > 0 reads only the first rows (the data may then be longer). Returns the rows read.
std::size_t read_npy(const std::string& path, std::size_t cols,
                     const std::function<double*(std::size_t)>& storage, std::size_t max_rows = 0);
/// The same of a whole file's bytes in memory; `path` names it in messages.
std::size_t parse_npy(std::string_view bytes, const std::string& path, std::size_t cols,
                      const std::function<double*(std::size_t)>& storage, std::size_t max_rows = 0);

/// Writes rows × cols doubles (row-major) as .npy.
void write_npy(AtomicFile& out, const double* data, std::size_t rows, std::size_t cols);

}  // namespace strapbench::io
