#include "write_rows.hpp"

#include "strapbench/io/atomic_file.hpp"
#include "strapbench/io/file_format.hpp"
#include "strapbench/io/npy.hpp"
#include "strapbench/io/number_text.hpp"

namespace strapbench::io::detail {

void write_rows(const std::string& path, std::string_view header, const double* data, std::size_t rows,
                std::size_t cols) {
  AtomicFile out(path);
  if (format_of(path) == FileFormat::npy)
    write_npy(out, data, rows, cols);
  else
    write_table(out, header, data, rows, cols);
  out.commit();
}

}  // namespace strapbench::io::detail
