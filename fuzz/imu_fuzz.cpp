// libFuzzer target of the IMU file readers (io/src/imu_file.cpp): the input is a whole file, text or .npy
// (FUZZ_FORMAT, one binary each), read under every combination of the options that change the checks
// (plausibility bounds, --first-sample history). An accepted file must give finite records with strictly
// increasing time, turn into increments, and read back bit for bit from what the writer makes of it.
#include <cmath>
#include <numbers>
#include <string>

#include "fuzz_support.hpp"
#include "strapbench/io/imu_file.hpp"
#include "strapbench/io/npy.hpp"

namespace {

using namespace strapbench;

std::vector<io::ImuRecord> read(std::string_view bytes, const io::ImuReadOptions& opt) {
  if constexpr (std::string_view(FUZZ_FORMAT) == "npy")
    return io::parse_imu_npy(bytes, "imu.npy", opt);
  else
    return io::parse_imu_text(bytes, "imu.txt", opt);
}

/// What the writer makes of the records, in the same format.
std::string write(const std::vector<io::ImuRecord>& r) {
  if constexpr (std::string_view(FUZZ_FORMAT) == "npy")
    return io::npy_header(r.size(), io::kImuColumns) +
           std::string(reinterpret_cast<const char*>(r.data()), r.size() * sizeof(io::ImuRecord));
  else
    return io::format_imu(r);
}

void check(const std::vector<io::ImuRecord>& records, const io::ImuReadOptions& opt) {
  if (records.empty())
    fuzz::finding("accepted a file without records");
  double t_prev = opt.t0;
  for (std::size_t i = 0; i < records.size(); ++i) {
    const double* f = &records[i].t;
    for (std::size_t c = 0; c < io::kImuColumns; ++c)
      if (!std::isfinite(f[c]))
        fuzz::finding("accepted a non-finite field");
    const bool history = opt.first_is_history && i == 0;
    if (history ? records[i].t != opt.t0 : !(records[i].t > t_prev))
      fuzz::finding("accepted a time that does not increase");
    t_prev = records[i].t;
  }
  const std::string again = write(records);
  std::vector<io::ImuRecord> back;
  if (!fuzz::accepts([&] { back = read(again, opt); }))
    fuzz::finding("the writer's file of accepted records is rejected");
  if (back.size() != records.size() || !fuzz::same_bits(back.data(), records.data(), records.size()))
    fuzz::finding("the round trip through the writer changed the records");
  if (opt.first_is_history)
    fuzz::accepts([&] { (void)io::split_history(records, opt.t0, "imu"); });
  else
    (void)io::to_increments(records, opt.t0);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes = fuzz::as_text(data, size);
  for (int variant = 0; variant < 4; ++variant) {
    io::ImuReadOptions opt{.t0 = 0.0};
    opt.plausible = variant & 1;
    // the CLI's defaults (--max-rate-dps, --max-accel)
    opt.max_rate_rad_s = 10000.0 * std::numbers::pi / 180.0;
    opt.max_accel_mps2 = 2000.0;
    opt.first_is_history = variant & 2;
    std::vector<io::ImuRecord> records;
    if (fuzz::accepts([&] { records = read(bytes, opt); }))
      check(records, opt);
  }
  return 0;
}
