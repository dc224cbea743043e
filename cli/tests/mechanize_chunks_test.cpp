// `strapbench mechanize` reads, mechanizes and writes a chunk at a time: over a file of several chunks,
// whose boundaries fall inside an update of a 3- or 5-sample kernel, the track is the one the library
// computes over the whole file at once, bit for bit, in every output format; an error in a late chunk
// leaves no output file (nor its temporary) and an existing one as it was.
#include <cmath>
#include <span>
#include <string>
#include <vector>

#include "cli_fixture.hpp"
#include "strapbench/io/imu_file.hpp"
#include "strapbench/io/nav_file.hpp"
#include "strapbench/kernels/catalogue.hpp"
#include "strapbench/run/mechanize.hpp"

namespace strapbench::cli_test {
namespace {

constexpr const char* kInit = "0,45,10,100,3,-1,0.5,1,-2,30";

/// 20 000 samples at 100 Hz of a turning, accelerating IMU (2.2 MB of text: three 1 MiB chunks).
std::vector<io::ImuRecord> turning_imu() {
  std::vector<io::ImuRecord> out;
  for (int k = 1; k <= 20000; ++k) {
    const double t = 0.01 * k;
    out.push_back({t,
                   {2e-4 * std::sin(0.3 * t), 1e-4 * std::cos(0.2 * t), 3e-4},
                   {0.02 * std::cos(0.1 * t), 0.003, -0.0980665 + 1e-4 * std::sin(t)}});
  }
  return out;
}

/// The library's track over the whole file at once (cmd_mechanize before it streamed), as text.
std::vector<io::NavRecord> whole_file_track(const std::vector<io::ImuRecord>& records,
                                            const std::string& kernel, bool history) {
  const io::NavRecord init = io::parse_nav_record(kInit, "init");
  io::ImuWithHistory in;
  if (history)
    in = io::split_history(records, init.t, "imu");
  else
    in.samples = io::to_increments(records, init.t);
  std::vector<io::NavRecord> epochs{init};
  with_kernel(kernel, [&]<class K>() {
    NavState<double> s = io::to_state(init);
    if (history)
      s.dtheta_prev = in.previous.dtheta, s.dvel_prev = in.previous.dvel, s.dt_prev = in.previous.dt;
    mechanize<K>(s, std::span<const Increment<double>>(in.samples),
                 [&](std::size_t last, const NavState<double>& st) {
                   epochs.push_back(io::to_record(records[last + (history ? 1 : 0)].t, st));
                 });
  });
  return epochs;
}

TEST_F(Cli, ChunkedMechanizeGivesTheWholeFileTrackBitForBit) {
  auto records = turning_imu();
  io::write_imu_file(path("imu.txt"), records);
  io::write_imu_file(path("imu.npy"), records);
  ASSERT_GT(fs::file_size(path("imu.txt")), std::size_t(2) << 20);  // three chunks
  for (const char* kernel : {"quat3", "quat5", "seed"}) {
    const std::vector<io::NavRecord> expected = whole_file_track(records, kernel, false);
    const std::string text = io::format_nav(expected);
    const std::string common = std::string("mechanize --init ") + kInit + " --kernel " + kernel;
    for (const char* in : {"imu.txt", "imu.npy"}) {
      const Result t = run(common + " --imu " + path(in) + " --out " + path("nav.txt"));
      ASSERT_EQ(t.code, 0) << t.err;
      EXPECT_TRUE(slurp(path("nav.txt")) == text) << kernel << " from " << in;
      const Result o = run(common + " --imu " + path(in));  // standard output
      EXPECT_TRUE(o.out == text) << kernel << " from " << in << " to stdout";
      const Result n = run(common + " --imu " + path(in) + " --out " + path("nav.npy"));
      ASSERT_EQ(n.code, 0) << n.err;
      EXPECT_TRUE(io::format_nav(io::read_nav_file(path("nav.npy"))) == text) << kernel << " from " << in;
      // 20000 samples: quat3 leaves 2 unused, quat5 none.
      EXPECT_EQ(t.err.find("note: the last 2 sample(s)") != std::string::npos, std::string(kernel) == "quat3")
          << t.err;
    }
  }
  // KF-GINS' 11 columns, and the first record as the previous sample (--first-sample history).
  const io::GpsClock clock(io::GpsTime{2200, 0.0});
  const Result k = run(std::string("mechanize --init ") + kInit + " --kernel quat3 --imu " + path("imu.txt") +
                       " --format kf-gins --gps-start 2200,0 --out " + path("nav.nav"));
  ASSERT_EQ(k.code, 0) << k.err;
  EXPECT_TRUE(slurp(path("nav.nav")) ==
              io::format_nav(whole_file_track(records, "quat3", false), io::FileFormat::kf_gins, clock));
  records.insert(records.begin(), io::ImuRecord{0.0, {1e-4, 0, 0}, {0, 0, -0.098}});
  io::write_imu_file(path("hist.npy"), records);
  const Result h =
      run(std::string("mechanize --init ") + kInit + " --kernel quat5 --first-sample history --imu " +
          path("hist.npy") + " --out " + path("hist.txt"));
  ASSERT_EQ(h.code, 0) << h.err;
  EXPECT_TRUE(slurp(path("hist.txt")) == io::format_nav(whole_file_track(records, "quat5", true)));
}

TEST_F(Cli, AnErrorInALateChunkLeavesNoOutput) {
  const auto records = turning_imu();
  const std::string good = [&] {
    io::write_imu_file(path("good.txt"), records);
    return slurp(path("good.txt"));
  }();
  // Line 19500 (the header is line 1): past the second chunk.
  std::size_t at = 0;
  for (int l = 1; l < 19500; ++l)
    at = good.find('\n', at) + 1;
  std::string bad = good;
  bad.replace(at, good.find(' ', at) - at, "abc");
  write("bad.txt", bad);
  auto gap = records;  // a gap before the last sample: found only once the whole file is read
  gap.back().t += 5.0;
  io::write_imu_file(path("gap.txt"), gap);
  auto nan = records;
  nan[19000].dvel.x = NAN;
  io::write_imu_file(path("nan.npy"), nan);
  const std::pair<const char*, const char*> cases[] = {{"bad.txt", "bad.txt:19500: field 1 (time): 'abc'"},
                                                       {"gap.txt", "gap.txt:20001: field 1 (time): gap of"},
                                                       {"nan.npy", "nan.npy: row 19001: field 5 (dvel_x)"}};
  for (const auto& [in, message] : cases)
    for (const char* out : {"nav.txt", "nav.npy", "nav.nav"}) {
      write(out, "before\n");
      const Result r =
          run(std::string("mechanize --init ") + kInit + " --kernel quat3 --imu " + path(in) + " --out " +
              path(out) + (std::string(out) == "nav.nav" ? " --format kf-gins" : ""));
      EXPECT_EQ(r.code, 2) << in << " -> " << out;
      EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
      EXPECT_EQ(slurp(path(out)), "before\n") << in << " -> " << out;
      EXPECT_FALSE(fs::exists(path(out) + ".tmp")) << in << " -> " << out;
      fs::remove(path(out));
      const Result fresh = run(std::string("mechanize --init ") + kInit + " --imu " + path(in) + " --out " +
                               path(out) + (std::string(out) == "nav.nav" ? " --format kf-gins" : ""));
      EXPECT_EQ(fresh.code, 2);
      EXPECT_FALSE(fs::exists(path(out))) << in << " -> " << out;
      EXPECT_FALSE(fs::exists(path(out) + ".tmp")) << in << " -> " << out;
    }
  // An output that cannot be written is named after the input's own errors, as when it was written at
  // the end: the input's error first, and with good input the output's.
  const Result both = run(std::string("mechanize --init ") + kInit + " --imu " + path("bad.txt") + " --out " +
                          path("no/such/dir/nav.txt"));
  EXPECT_EQ(both.code, 2);
  EXPECT_NE(both.err.find("bad.txt:19500"), std::string::npos) << both.err;
  const Result dir = run(std::string("mechanize --init ") + kInit + " --imu " + path("good.txt") + " --out " +
                         path("no/such/dir/nav.txt"));
  EXPECT_EQ(dir.code, 2);
  EXPECT_NE(dir.err.find("nav.txt: cannot write"), std::string::npos) << dir.err;
}

}  // namespace
}  // namespace strapbench::cli_test
