// The chunked reader and writer against the whole-file ones: ImuStream gives read_imu_file's records and
// refusals (the same messages) at any chunk size, its chunk boundaries falling anywhere in a line, and
// NavWriter fed in pieces writes write_nav_file's bytes, or nothing when it is never committed.
#include <bit>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "scratch_dir.hpp"
#include "strapbench/io/imu_file.hpp"
#include "strapbench/io/imu_stream.hpp"
#include "strapbench/io/nav_file.hpp"

namespace strapbench::io::test {
namespace {

using Stream = ScratchDir;

/// n samples at 100 Hz of a slowly turning IMU, with values that need all 17 digits.
std::vector<ImuRecord> turning(std::size_t n) {
  std::vector<ImuRecord> out;
  for (std::size_t k = 1; k <= n; ++k) {
    const double t = 0.01 * double(k);
    out.push_back(
        {t, {1e-4 * std::sin(t), 2e-4 * std::cos(3 * t), -1e-5 / 3}, {0.1 * std::cos(t), 0.01, -0.0980665}});
  }
  return out;
}

/// Every record of the stream, read with chunks of `chunk` bytes.
std::vector<ImuRecord> read_all(const std::string& path, const ImuReadOptions& opt, std::size_t chunk) {
  ImuStream s(path, opt, chunk);
  std::vector<ImuRecord> out;
  for (std::span<const ImuRecord> r; !(r = s.next()).empty();)
    out.insert(out.end(), r.begin(), r.end());
  return out;
}

void expect_same_bits(const std::vector<ImuRecord>& a, const std::vector<ImuRecord>& b, std::size_t chunk) {
  ASSERT_EQ(a.size(), b.size()) << "chunk " << chunk;
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = 0; j < kImuColumns; ++j)
      ASSERT_EQ(std::bit_cast<std::uint64_t>((&a[i].t)[j]), std::bit_cast<std::uint64_t>((&b[i].t)[j]))
          << "chunk " << chunk << " record " << i << " field " << j;
}

TEST_F(Stream, AnyChunkSizeGivesTheWholeFilesRecords) {
  const auto records = turning(500);
  // Comments, blank lines, commas and a last line without '\n' in the text.
  std::string text = "# header\n\n" + format_imu(records);
  text.insert(text.find('\n', 4000) + 1, "# a comment in the middle\n \t\n");
  text.pop_back();
  const std::string txt = write("imu.txt", text);
  write_imu_file(path("imu.npy"), records);
  const ImuReadOptions opt{0.0};
  const auto whole = read_imu_file(txt, opt);
  ASSERT_EQ(whole.size(), records.size());
  for (const std::size_t chunk :
       {std::size_t(1), std::size_t(7), std::size_t(100), std::size_t(4096), std::size_t(1) << 20}) {
    expect_same_bits(read_all(txt, opt, chunk), whole, chunk);
    expect_same_bits(read_all(path("imu.npy"), opt, chunk), whole, chunk);
  }
  ImuStream n(path("imu.npy"), opt);
  EXPECT_EQ(n.rows(), std::optional<std::size_t>(500));
  EXPECT_EQ(ImuStream(txt, opt).rows(), std::nullopt);
}

TEST_F(Stream, RefusalsInALateChunkAreTheWholeFileReadersMessages) {
  const auto records = turning(3000);
  const std::string good = format_imu(records);
  ImuReadOptions opt{0.0};
  opt.plausible = true, opt.max_rate_rad_s = 1.0, opt.max_accel_mps2 = 100.0;
  const auto line_start = [&](const std::string& s, int line) {  // of line `line` (from 1)
    std::size_t at = 0;
    for (int l = 1; l < line; ++l)
      at = s.find('\n', at) + 1;
    return at;
  };
  std::vector<std::pair<std::string, std::string>> cases;  // file name, text
  {
    std::string s = good;  // a bad field on line 2900
    const std::size_t at = line_start(s, 2900);
    s.replace(at, s.find(' ', at) - at, "2.9x");
    cases.emplace_back("field.txt", s);
  }
  {
    std::string s = good;  // time that does not increase on line 2950
    const std::size_t at = line_start(s, 2950);
    s.replace(at, s.find(' ', at) - at, "1");
    cases.emplace_back("time.txt", s);
  }
  {
    std::vector<ImuRecord> r = records;  // a gap: the last 10 samples 1 s later
    for (std::size_t k = r.size() - 10; k < r.size(); ++k)
      r[k].t += 1.0;
    cases.emplace_back("gap.txt", format_imu(r));
    write_imu_file(path("gap.npy"), r);
    r = records;
    r[2990].dvel.y = 1e6;  // implausible
    write_imu_file(path("accel.npy"), r);
    cases.emplace_back("accel.txt", format_imu(r));
  }
  cases.emplace_back("comments.txt", "# nothing\n\n# but comments\n");
  for (const auto& [name, text] : cases) {
    const std::string p = write(name, text);
    const std::string whole = error_of([&] { read_imu_file(p, opt); });
    EXPECT_NE(whole, "") << name;
    for (const std::size_t chunk : {std::size_t(64), std::size_t(1) << 20})
      EXPECT_EQ(error_of([&] { read_all(p, opt, chunk); }), whole) << name << " chunk " << chunk;
  }
  for (const char* name : {"gap.npy", "accel.npy"}) {
    const std::string whole = error_of([&] { read_imu_file(path(name), opt); });
    EXPECT_NE(whole.find(": row "), std::string::npos) << whole;
    EXPECT_EQ(error_of([&] { read_all(path(name), opt, 1000); }), whole) << name;
  }
  // A NaN in a .npy row, and a file shorter than its shape (at construction, before any row).
  std::vector<ImuRecord> r = records;
  r[2500].dtheta.z = NAN;
  write_imu_file(path("nan.npy"), r);
  EXPECT_EQ(error_of([&] { read_all(path("nan.npy"), opt, 1000); }),
            error_of([&] { read_imu_file(path("nan.npy"), opt); }));
  const std::string bytes = slurp(path("nan.npy"));
  write("short.npy", bytes.substr(0, bytes.size() - 8));
  EXPECT_EQ(error_of([&] { ImuStream s(path("short.npy"), opt); }),
            error_of([&] { read_imu_file(path("short.npy"), opt); }));
  EXPECT_EQ(error_of([&] { ImuStream s(path("none.txt"), opt); }),
            error_of([&] { read_imu_file(path("none.txt"), opt); }));
}

TEST_F(Stream, HistoryFirstRecordIsCheckedAsTheWholeFileReaderChecksIt) {
  auto records = turning(50);
  ImuReadOptions opt{0.01};
  opt.first_is_history = true;
  const std::string p = write("h.txt", format_imu(records));
  expect_same_bits(read_all(p, opt, 10), read_imu_file(p, opt), 10);
  opt.t0 = 0.0;  // the first record no longer lies at t0
  EXPECT_EQ(error_of([&] { read_all(p, opt, 10); }), error_of([&] { read_imu_file(p, opt); }));
}

std::vector<NavRecord> track(std::size_t n) {
  std::vector<NavRecord> out;
  for (std::size_t k = 0; k < n; ++k) {
    const double t = 0.1 * double(k);
    out.push_back({t, 45 + 1e-6 * t / 3, 10.0 - t / 7, 100 + t, 1.0 / 3, -0.1, 0.0, 1.5, -2.25, 359.0 - t});
  }
  return out;
}

TEST_F(Stream, NavWriterInPiecesWritesTheWholeFileWritersBytes) {
  const auto epochs = track(1000);
  const GpsClock clock(GpsTime{2200, 0.0});
  const std::pair<const char*, FileFormat> formats[] = {
      {"n.txt", FileFormat::text}, {"n.npy", FileFormat::npy}, {"n.nav", FileFormat::kf_gins}};
  for (const auto& [name, format] : formats) {
    write_nav_file(path(std::string("whole_") + name), epochs, format, clock);
    {
      NavWriter w(path(name), format, clock, epochs.size());
      std::span<const NavRecord> rest(epochs);
      for (std::size_t n = 1; !rest.empty(); n = n * 3 + 1) {  // pieces of 1, 4, 13, ... epochs
        const std::size_t take = std::min(n, rest.size());
        w.write(rest.first(take));
        rest = rest.subspan(take);
        EXPECT_FALSE(fs::exists(path(name))) << name << ": visible before commit";
      }
      w.commit();
    }
    EXPECT_EQ(slurp(path(name)), slurp(path(std::string("whole_") + name))) << name;
    EXPECT_FALSE(fs::exists(path(name) + ".tmp"));
    {  // never committed: neither the file nor its temporary
      NavWriter w(path(std::string("gone_") + name), format, clock, epochs.size());
      w.write(epochs);
    }
    EXPECT_FALSE(fs::exists(path(std::string("gone_") + name)));
    EXPECT_FALSE(fs::exists(path(std::string("gone_") + name) + ".tmp"));
  }
  EXPECT_THROW(NavWriter(path("x.txt"), FileFormat::npy, clock, 1), InputError);  // npy to a text name
}

}  // namespace
}  // namespace strapbench::io::test
