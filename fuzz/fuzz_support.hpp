// What every fuzz target shares: a rejection is an io::InputError (the readers' one error type, a clear
// message for the user); anything else escaping a reader, or a broken round trip, is a finding and aborts,
// so that libFuzzer records the input.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string_view>

#include <cmath>

#include "strapbench/io/error.hpp"
#include "strapbench/io/nav_file.hpp"

namespace strapbench::fuzz {

inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

[[noreturn]] inline void finding(const char* what) {
  std::fprintf(stderr, "fuzz finding: %s\n", what);
  std::abort();
}

/// Runs `read`; true when it returned, false when it rejected the input with an io::InputError (whose
/// message must not be empty). Any other exception is a finding.
template <class Read>
bool accepts(Read&& read) {
  try {
    read();
    return true;
  } catch (const io::InputError& e) {
    if (e.what()[0] == '\0')
      finding("an InputError without a message");
    return false;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz finding: %s escaped the reader (not an InputError)\n", e.what());
    std::abort();
  }
}

/// Records of doubles compared bit for bit (a round trip must give back the same bits, -0.0 included).
template <class Record>
bool same_bits(const Record* a, const Record* b, std::size_t n) {
  return n == 0 || std::memcmp(a, b, n * sizeof(Record)) == 0;
}

/// What any accepted navigation record must be: finite in every field, |lat| <= 90.
inline void check_nav_record(const io::NavRecord& r) {
  const double* f = &r.t;
  for (std::size_t c = 0; c < io::kNavColumns; ++c)
    if (!std::isfinite(f[c]))
      finding("accepted a non-finite field");
  if (!(std::abs(r.lat_deg) <= 90.0))
    finding("accepted |lat| > 90");
}

}  // namespace strapbench::fuzz
