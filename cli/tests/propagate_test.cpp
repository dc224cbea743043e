// strapbench propagate end to end: the batch engine behind the command line gives every vehicle what the
// scalar library gives it, whatever the order, thread count and blocking; tracks with --out; a vehicle that
// goes non-finite is reported and disturbs no other; bad input names its place and writes nothing.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cli_fixture.hpp"
#include "strapbench/io/imu_file.hpp"
#include "strapbench/io/nav_file.hpp"
#include "strapbench/kernels/seed.hpp"
#include "strapbench/run/mechanize.hpp"

namespace {

using strapbench::cli_test::Cli;
using strapbench::cli_test::Result;
namespace fs = strapbench::cli_test::fs;
namespace io = strapbench::io;

constexpr int kVehicles = 11;  // one whole pack of 8 and a tail of 3
constexpr int kSamples = 200;  // 2 s at 100 Hz

class Propagate : public Cli {
 protected:
  // Vehicle i's IMU: turning and accelerating at rates of its own, 100 Hz from t = 0.
  std::string moving_imu(int i, const std::string& name, int n = kSamples) {
    std::string text;
    char line[256];
    for (int k = 1; k <= n; ++k) {
      const double dt = 0.01, t = k * dt, w = 0.3 + 0.2 * i;
      std::snprintf(line, sizeof line, "%.17g %.17g %.17g %.17g %.17g %.17g %.17g\n", t,
                    0.02 * i * std::cos(w * t) * dt, 0.1 * std::sin(w * t) * dt, (0.05 + 0.01 * i) * dt,
                    (1.0 + 0.1 * i) * std::sin(t) * dt, 0.3 * dt, -9.8 * dt);
      text += line;
    }
    return write(name, text);
  }
  // Vehicle i's initial state: latitudes over −60°..70°, headings and speeds of their own.
  static io::NavRecord initial(int i) {
    return {0.0,      -60.0 + 13.0 * i, 5.0 * i, 100.0 + 50.0 * i, 10.0 * i,
            -3.0 * i, 0.1 * i,          1.0 * i, -0.5 * i,         30.0 * i - 150.0};
  }
  void write_fleet() {
    std::vector<io::NavRecord> init;
    for (int i = 0; i < kVehicles; ++i) {
      init.push_back(initial(i));
      moving_imu(i, "imu_" + std::to_string(i) + ".txt");
    }
    write("init.nav", io::format_nav(init));
  }
  // The scalar library's final record of vehicle i (`mechanize`, one vehicle at a time).
  static io::NavRecord scalar_final(const io::NavRecord& r0, const std::string& imu_path) {
    const auto recs = io::read_imu_file(imu_path, {r0.t});
    auto s = io::to_state(r0);
    strapbench::mechanize<strapbench::SeedKernel>(s, io::to_increments(recs, r0.t),
                                                  [](std::size_t, const auto&) {});
    return io::to_record(recs.back().t, s);
  }
  std::vector<io::NavRecord> read_out(const Result& r) { return io::read_nav_file(write("out.nav", r.out)); }
  static std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    for (std::size_t at = 0, end; (end = text.find('\n', at)) != std::string::npos; at = end + 1)
      if (text[at] != '#')  // the column header
        out.push_back(text.substr(at, end - at));
    return out;
  }
};

// The floating-point rule (kernels/README.md) gives this test's scalar library and the executable's batch
// engine the same bits, and 17 significant digits carry them through the text file: exact equality.
void expect_same_state(const io::NavRecord& a, const io::NavRecord& b, int i) {
  EXPECT_EQ(a.t, b.t) << "vehicle " << i;
  EXPECT_EQ(a.lat_deg, b.lat_deg) << "vehicle " << i;
  EXPECT_EQ(a.lon_deg, b.lon_deg) << "vehicle " << i;
  EXPECT_EQ(a.h, b.h) << "vehicle " << i;
  EXPECT_EQ(a.v_N, b.v_N) << "vehicle " << i;
  EXPECT_EQ(a.v_E, b.v_E) << "vehicle " << i;
  EXPECT_EQ(a.v_D, b.v_D) << "vehicle " << i;
  EXPECT_EQ(a.roll_deg, b.roll_deg) << "vehicle " << i;
  EXPECT_EQ(a.pitch_deg, b.pitch_deg) << "vehicle " << i;
  EXPECT_EQ(a.yaw_deg, b.yaw_deg) << "vehicle " << i;
}

TEST_F(Propagate, EachVehicleGetsTheScalarLibrarysNumbersInEveryOrderThreadCountAndBlocking) {
  write_fleet();
  const std::string base = "propagate --init-file " + path("init.nav") + " --imu-each " + path("imu_{}.txt");
  const Result first = run(base);
  ASSERT_EQ(first.code, 0) << first.err;
  const auto finals = read_out(first);
  ASSERT_EQ(finals.size(), std::size_t(kVehicles));
  for (int i = 0; i < kVehicles; ++i)
    expect_same_state(finals[i], scalar_final(initial(i), path("imu_" + std::to_string(i) + ".txt")), i);
  EXPECT_NE(finals[0].lat_deg, finals[1].lat_deg);  // every vehicle its own motion

  // The same bits whatever the order, threads and blocks of epochs (7 does not divide 200).
  for (const char* opts : {"--order epoch --threads 1", "--order epoch --threads 2", "--threads 2 --block 7",
                           "--threads 1 --block 1", "--order vehicle --threads 2 --block 256"}) {
    const Result r = run(base + " " + opts);
    ASSERT_EQ(r.code, 0) << opts << ": " << r.err;
    EXPECT_EQ(r.out, first.out) << opts;
  }
}

TEST_F(Propagate, CopiesOneStateOverASharedStreamAndWritesEveryKthEpoch) {
  moving_imu(3, "imu.txt", 55);
  const std::string init = "--init 0,20,30,500,5,1,0,2,1,45";
  const Result finals = run("propagate " + init + " --n 9 --imu " + path("imu.txt"));
  ASSERT_EQ(finals.code, 0) << finals.err;
  const auto f = read_out(finals);
  ASSERT_EQ(f.size(), 9u);
  expect_same_state(f[0], scalar_final(io::parse_nav_record(init.substr(7), "init"), path("imu.txt")), 0);
  for (int i = 1; i < 9; ++i)
    EXPECT_EQ(io::format_nav({f[i]}), io::format_nav({f[0]})) << "copy " << i;

  fs::create_directories(path("tracks"));
  const Result r = run("propagate " + init + " --n 9 --imu " + path("imu.txt") + " --every 10 --out " +
                       path("tracks") + " --threads 2");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(r.out.empty());
  for (int i = 0; i < 9; ++i) {
    const auto track = io::read_nav_file(path("tracks/vehicle_" + std::to_string(i) + ".nav"));
    // The initial state, then epochs 10, 20, …, 50 and the last one, 55.
    ASSERT_EQ(track.size(), 7u) << "vehicle " << i;
    EXPECT_EQ(track.front().t, 0.0);
    EXPECT_NEAR(track[1].t, 0.10, 1e-12);
    EXPECT_NEAR(track.back().t, 0.55, 1e-12);
    EXPECT_EQ(io::format_nav({track.back()}), io::format_nav({f[0]})) << "vehicle " << i;
  }
}

TEST_F(Propagate, AVehicleGoingNonFiniteIsReportedAndDisturbsNoOther) {
  write_fleet();
  const std::string base = "propagate --init-file " + path("init.nav") + " --imu-each " + path("imu_{}.txt");
  const Result clean = run(base);
  ASSERT_EQ(clean.code, 0) << clean.err;
  // Vehicle 9 (in the tail pack) is pushed by 1e306 m/s per sample from its third sample on: each sample
  // passes a bound widened to --max-accel 1.7e308 (|dtheta| = 1e200 would be refused as aliasing, exit 2:
  // edges_test), but the accumulated velocity overflows.
  std::string text = slurp(path("imu_9.txt")), pushed;
  char line[256];
  int k = 0;
  for (std::size_t at = 0; at < text.size(); ++k) {
    const std::size_t end = text.find('\n', at);
    double f[7];
    std::sscanf(text.substr(at, end - at).c_str(), "%lf %lf %lf %lf %lf %lf %lf", &f[0], &f[1], &f[2], &f[3],
                &f[4], &f[5], &f[6]);
    if (k >= 2)
      f[4] = 1e306;
    std::snprintf(line, sizeof line, "%.17g %.17g %.17g %.17g %.17g %.17g %.17g\n", f[0], f[1], f[2], f[3],
                  f[4], f[5], f[6]);
    pushed += line;
    at = end + 1;
  }
  write("imu_9.txt", pushed);
  for (const char* opts : {"--threads 1", "--threads 2 --order epoch"}) {
    const Result r = run(base + " --max-accel 1.7e308 " + opts);
    EXPECT_EQ(r.code, 1) << opts;
    EXPECT_NE(r.err.find("1 vehicle(s) became non-finite: 9"), std::string::npos) << opts << ": " << r.err;
    // The record of the bad vehicle holds NaN, which the navigation reader rightly refuses: compare lines.
    const auto got = lines(r.out), want = lines(clean.out);
    ASSERT_EQ(got.size(), want.size()) << opts;
    for (int i = 0; i < kVehicles; ++i) {
      if (i == 9)
        EXPECT_NE(got[i].find("nan"), std::string::npos) << opts << ": " << got[i];
      else
        EXPECT_EQ(got[i], want[i]) << opts << ": vehicle " << i;
    }
  }
}

// --first-sample history: each IMU file's first record lies at its vehicle's initial time and is the
// previous sample of the first update (the seed's one-plus-previous coning and sculling terms). propagate
// gives every vehicle the final state `mechanize --first-sample history` gives it, bit for bit, per-vehicle
// files and a shared one alike; the default convention refuses such files, and the same samples without
// the history record (cut by hand) end elsewhere.
TEST_F(Propagate, FirstSampleHistoryGivesMechanizesFinalStatesAndDiffersFromTheDefault) {
  constexpr int kFleet = 4;
  std::vector<io::NavRecord> init;
  for (int i = 0; i < kFleet; ++i) {
    init.push_back(initial(i));
    const std::string id = std::to_string(i);
    const std::string cut = slurp(moving_imu(i, "cut_" + id + ".txt"));
    char line[256];
    std::snprintf(line, sizeof line, "0 %.17g %.17g %.17g %.17g %.17g %.17g\n", 1e-3 * (i + 1), -2e-4,
                  5e-4 * i, 0.01 * i, 0.02, -0.098);
    write("hist_" + id + ".txt", line + cut);
    write("init_" + id + ".nav", io::format_nav({initial(i)}));
  }
  write("init.nav", io::format_nav(init));
  auto mechanize_final = [&](const std::string& init_file, const std::string& imu) {
    const Result m =
        run("mechanize --first-sample history --init-file " + path(init_file) + " --imu " + path(imu));
    EXPECT_EQ(m.code, 0) << m.err;
    return io::read_nav_file(write("m.nav", m.out)).back();
  };
  const std::string each = "propagate --init-file " + path("init.nav") + " --imu-each ";
  const Result h = run(each + path("hist_{}.txt") + " --first-sample history");
  ASSERT_EQ(h.code, 0) << h.err;
  const auto finals = read_out(h);
  ASSERT_EQ(finals.size(), std::size_t(kFleet));
  const Result cut = run(each + path("cut_{}.txt"));
  ASSERT_EQ(cut.code, 0) << cut.err;
  const auto plain = read_out(cut);
  for (int i = 0; i < kFleet; ++i) {
    const std::string id = std::to_string(i);
    expect_same_state(finals[i], mechanize_final("init_" + id + ".nav", "hist_" + id + ".txt"), i);
    EXPECT_EQ(finals[i].t, plain[i].t) << "vehicle " << i;  // the same epochs
    EXPECT_NE(finals[i].yaw_deg, plain[i].yaw_deg) << "vehicle " << i;
    EXPECT_NE(finals[i].v_N, plain[i].v_N) << "vehicle " << i;
  }
  const Result refused = run(each + path("hist_{}.txt"));
  EXPECT_EQ(refused.code, 2);
  EXPECT_NE(refused.err.find("hist_0.txt:1: field 1 (time)"), std::string::npos) << refused.err;
  EXPECT_NE(refused.err.find("needs --first-sample history"), std::string::npos) << refused.err;

  // One shared stream: its history record seeds every copy.
  const Result shared = run("propagate --init-file " + path("init_2.nav") + " --imu " + path("hist_2.txt") +
                            " --first-sample history");
  ASSERT_EQ(shared.code, 0) << shared.err;
  expect_same_state(read_out(shared).at(0), mechanize_final("init_2.nav", "hist_2.txt"), 2);
  const Result late = run("propagate --init-file " + path("init_2.nav") + " --imu " + path("cut_2.txt") +
                          " --first-sample history");
  EXPECT_EQ(late.code, 2);
  EXPECT_NE(late.err.find("cut_2.txt:1: field 1 (time): 0.01 is not the initial state's time 0"),
            std::string::npos)
      << late.err;
  EXPECT_EQ(run(each + path("hist_{}.txt") + " --first-sample previous").code, 2);
}

struct BadCase {
  const char* name;
  const char* args;  // after "propagate"; {D} is the test's directory
  const char* message;
};

TEST_F(Propagate, BadInputNamesItsPlaceExitsTwoAndWritesNothing) {
  write_fleet();
  write("bad_init.nav", "0 10 20 30 0 0 0 0 0 0\n0 95 20 30 0 0 0 0 0 0\n");
  write("late_init.nav", "0 10 20 30 0 0 0 0 0 0\n1 10 20 30 0 0 0 0 0 0\n");
  write("imu_bad_1.txt", "0.01 0 0 0 0 0 -0.098\n0.02 0 0 0 0 0 -0.098\n0.03 0 0 x 0 0 -0.098\n");
  moving_imu(0, "imu_bad_0.txt");
  const BadCase cases[] = {
      {"missing vehicle file", "--init-file {D}/init.nav --imu-each {D}/imu_{}.dat",
       "imu_0.dat: cannot open: No such file or directory"},
      {"bad line in vehicle 1's file", "--init 0,10,20,30,0,0,0,0,0,0 --n 2 --imu-each {D}/imu_bad_{}.txt",
       "imu_bad_1.txt:3: field 4 (dtheta_z): 'x' is not a number"},
      {"pattern without {}", "--init-file {D}/init.nav --imu-each {D}/imu_0.txt",
       "--imu-each: the pattern needs a {}"},
      {"bad initial state", "--init-file {D}/bad_init.nav --imu {D}/imu_0.txt",
       "bad_init.nav:2: field 2 (lat): outside [-90, 90] deg"},
      {"shared stream, different start times", "--init-file {D}/late_init.nav --imu {D}/imu_0.txt",
       "--imu: a shared IMU file needs every initial state at the same time"},
      {"both initial sources", "--init 0,10,20,30,0,0,0,0,0,0 --init-file {D}/init.nav --imu {D}/imu_0.txt",
       "give exactly one of --init, --init-file"},
      {"no IMU", "--init 0,10,20,30,0,0,0,0,0,0", "give exactly one of --imu, --imu-each"},
      {"--n with a file", "--init-file {D}/init.nav --n 3 --imu {D}/imu_0.txt", "--n: only with --init"},
      {"--n zero", "--init 0,10,20,30,0,0,0,0,0,0 --n 0 --imu {D}/imu_0.txt",
       "--n: must be a whole number >= 1"},
      {"--threads fraction", "--init-file {D}/init.nav --imu-each {D}/imu_{}.txt --threads 1.5",
       "--threads: must be a whole number >= 0"},
      {"--order", "--init-file {D}/init.nav --imu-each {D}/imu_{}.txt --order diagonal",
       "--order: 'vehicle' or 'epoch'"},
      {"--every zero", "--init-file {D}/init.nav --imu-each {D}/imu_{}.txt --every 0",
       "--every: must be a whole number >= 1"},
      {"unknown kernel", "--init-file {D}/init.nav --imu-each {D}/imu_{}.txt --kernel nope",
       "--kernel: unknown kernel 'nope'"},
  };
  fs::create_directories(path("tracks"));
  for (const BadCase& c : cases) {
    std::string args = c.args;
    for (auto at = args.find("{D}"); at != std::string::npos; at = args.find("{D}"))
      args.replace(at, 3, dir_.string());
    const Result r = run("propagate " + args + " --out " + path("tracks"));
    EXPECT_EQ(r.code, 2) << c.name;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.name << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << c.name;
    EXPECT_TRUE(fs::is_empty(path("tracks"))) << c.name << ": output written despite the error";
  }
}

}  // namespace
