// libFuzzer target of the navigation file readers (io/src/nav_file.cpp), one binary per format (FUZZ_FORMAT
// names a row of kFormats; fuzz/CMakeLists.txt lists the formats): the input is a whole file, read as
// `read_nav_file` reads it and as `read_first_nav_record` (--init-file) does. An accepted file must give
// finite records with |lat| <= 90, its first record must be what the first-record reader gives, and it must
// read back bit for bit from what the writer makes of it.
#include <cmath>
#include <string>

#include "fuzz_support.hpp"
#include "strapbench/io/nav_file.hpp"
#include "strapbench/io/npy.hpp"

namespace {

using namespace strapbench;
using Records = std::vector<io::NavRecord>;

struct NavFormat {
  std::string_view name;
  /// Every record of the file, or (first_only) only the first, as the file readers read it.
  Records (*read)(std::string_view bytes, bool first_only);
  /// The writer's bytes of the records, or nullptr when the format does not round-trip bit for bit.
  std::string (*write)(const Records& r);
};

Records read_text(std::string_view b, bool first_only) {
  return first_only ? Records{io::parse_first_nav_record(b, "nav.txt")} : io::parse_nav_text(b, "nav.txt");
}
std::string write_text(const Records& r) {
  return io::format_nav(r);
}
// KF-GINS' 11 columns through a fresh clock each way (its start: the first record's week at 0 s when
// reading, week 0 when writing), so the round trip checks t -> (week, seconds of week) -> t, exact for the
// t >= 0 a read gives (gps_time.hpp). The first record is the whole-file parser's (read_first_nav_record
// runs the same parser over the first data line only).
Records read_kf_gins(std::string_view b, bool first_only) {
  io::GpsClock clock;
  Records all = io::parse_nav_text(b, "nav.nav", clock, io::FileFormat::kf_gins);
  if (first_only)
    all.resize(1);
  return all;
}
std::string write_kf_gins(const Records& r) {
  return io::format_nav(r, io::FileFormat::kf_gins, io::GpsClock{});
}
Records read_npy(std::string_view b, bool first_only) {
  return io::parse_nav_npy(b, "nav.npy", first_only ? 1 : 0);
}
std::string write_npy(const Records& r) {
  return io::npy_header(r.size(), io::kNavColumns) +
         std::string(reinterpret_cast<const char*>(r.data()), r.size() * sizeof(io::NavRecord));
}

// One row per navigation format.
constexpr NavFormat kFormats[] = {
    {"text", &read_text, &write_text},
    {"npy", &read_npy, &write_npy},
    {"kf-gins", &read_kf_gins, &write_kf_gins},
};

constexpr const NavFormat& format_named(std::string_view name) {
  for (const NavFormat& f : kFormats)
    if (f.name == name)
      return f;
  throw "FUZZ_FORMAT names no row of kFormats";
}
constexpr const NavFormat& kFormat = format_named(FUZZ_FORMAT);

void check_fields(const Records& records) {
  if (records.empty())
    fuzz::finding("accepted a file without records");
  for (const io::NavRecord& r : records)
    fuzz::check_nav_record(r);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes = fuzz::as_text(data, size);
  Records all, first;
  const bool all_ok = fuzz::accepts([&] { all = kFormat.read(bytes, false); });
  const bool first_ok = fuzz::accepts([&] { first = kFormat.read(bytes, true); });
  if (first_ok) {
    check_fields(first);
    if (first.size() != 1)
      fuzz::finding("the first-record reader gave more than one record");
    // What --init-file does with it: a plausible state gives a finite NavState.
    if (fuzz::accepts([&] { io::check_plausible(first.front(), "init"); })) {
      const NavState<double> s = io::to_state(first.front());
      if (!std::isfinite(s.q_bn.w) || !std::isfinite(s.q_bn.x) || !std::isfinite(s.q_bn.y) ||
          !std::isfinite(s.q_bn.z) || !std::isfinite(s.lat) || !std::isfinite(s.h))
        fuzz::finding("a non-finite state from a plausible record");
    }
  }
  if (!all_ok)
    return 0;
  check_fields(all);
  if (!first_ok || !fuzz::same_bits(&first.front(), &all.front(), 1))
    fuzz::finding("the first-record reader disagrees with the whole-file reader");
  if (kFormat.write) {
    const std::string again = kFormat.write(all);
    Records back;
    if (!fuzz::accepts([&] { back = kFormat.read(again, false); }))
      fuzz::finding("the writer's file of accepted records is rejected");
    if (back.size() != all.size() || !fuzz::same_bits(back.data(), all.data(), all.size()))
      fuzz::finding("the round trip through the writer changed the records");
  }
  return 0;
}
