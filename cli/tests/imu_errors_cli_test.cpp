// `strapbench reference --imu-errors` and `strapbench montecarlo` from the outside: deterministic per seed,
// the exact files untouched, the parameters in meta.json, and bad options named with exit code 2 and no
// output.
#include <algorithm>

#include "cli_fixture.hpp"

#include "strapbench/io/imu_file.hpp"

namespace strapbench::cli_test {
namespace {

TEST_F(Cli, ReferenceImuErrorsAreDeterministicPerSeedAndLeaveTheExactFiles) {
  const std::string a = path("a"), b = path("b"), c = path("c"), plain = path("plain");
  const std::string common = "reference cruise --rate 100 --duration 5 --imu-errors tactical ";
  ASSERT_EQ(run(common + "--seed 11 --out " + a).code, 0);
  ASSERT_EQ(run(common + "--seed 11 --out " + b).code, 0);
  ASSERT_EQ(run(common + "--seed 12 --out " + c).code, 0);
  ASSERT_EQ(run("reference cruise --rate 100 --duration 5 --out " + plain).code, 0);
  EXPECT_EQ(slurp(a + "/imu_corrupted.txt"), slurp(b + "/imu_corrupted.txt"));
  EXPECT_NE(slurp(a + "/imu_corrupted.txt"), slurp(c + "/imu_corrupted.txt"));
  EXPECT_EQ(slurp(a + "/imu.txt"), slurp(plain + "/imu.txt"));
  EXPECT_EQ(slurp(a + "/truth.txt"), slurp(plain + "/truth.txt"));
  const std::string meta = slurp(a + "/meta.json");
  EXPECT_NE(meta.find("\"imu_errors\""), std::string::npos);
  EXPECT_NE(meta.find("\"gyro_arw_deg_rt_h\": 0.125"), std::string::npos);
  EXPECT_NE(meta.find("\"seed\": 11"), std::string::npos);
  // The corrupted stream differs from the exact one by about the grade's errors: the mean Δv_z error over
  // 5 s is within 5σ of the 1 mg bias draw (z-bias plus 300 ppm of g at most 1.3 mg at 5σ of each).
  const auto exact = io::read_imu_file(a + "/imu.txt", {0.0}),
             bad = io::read_imu_file(a + "/imu_corrupted.txt", {0.0});
  ASSERT_EQ(exact.size(), bad.size());
  double sum = 0;
  for (std::size_t k = 0; k < exact.size(); ++k)
    sum += bad[k].dvel.z - exact[k].dvel.z;
  const double mean_ug = sum / 5.0 / 9.80665e-6;
  std::printf("[ measured ] mean accelerometer z error over 5 s: %.1f ug\n", mean_ug);
  EXPECT_GT(std::abs(mean_ug), 1.0);
  EXPECT_LT(std::abs(mean_ug), 5.0 * (1000.0 + 300e-6 * 1e6));
}

TEST_F(Cli, ReferenceImuErrorsFromAParameterFile) {
  const std::string f =
      write("grade.txt", "base = navigation\n# only the accelerometer bias differs\naccel_bias_ug = 100\n");
  ASSERT_EQ(
      run("reference stationary --rate 100 --duration 1 --imu-errors " + f + " --seed 3 --out " + path("o"))
          .code,
      0);
  EXPECT_NE(slurp(path("o") + "/meta.json").find("\"accel_bias_ug\": 100"), std::string::npos);
}

TEST_F(Cli, ReferenceImuErrorsBadOptionsAreNamedAndWriteNothing) {
  const std::string o = path("never");
  const std::string bad_file = write("bad.txt", "gyro_arw_deg_rt_h = 0.1\nwhat = 3\n");
  const std::pair<const char*, const char*> cases[] = {
      {"--imu-errors nonsense --seed 1", "--imu-errors"},
      {"--imu-errors tactical", "--seed"},
      {"--imu-errors tactical --seed -3", "--seed"},
      {"--imu-errors tactical --seed 1x", "--seed"},
      {"--seed 4", "--seed"},
  };
  for (const auto& [args, name] : cases) {
    const Result r = run(std::string("reference cruise --duration 1 ") + args + " --out " + o);
    EXPECT_EQ(r.code, 2) << args;
    EXPECT_NE(r.err.find(name), std::string::npos) << args << ": " << r.err;
    EXPECT_FALSE(fs::exists(o)) << args;
  }
  const Result r = run("reference cruise --duration 1 --imu-errors " + bad_file + " --seed 1 --out " + o);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("bad.txt:2"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(o));
}

TEST_F(Cli, MonteCarloWritesItsFilesAndIsDeterministic) {
  // 40 vehicles in blocks of 16, 16 and 8: per-block sums, summed in block order
  const std::string args =
      "montecarlo cruise --imu-errors tactical --n 40 --vehicle-block 16 --duration 20 --every 5 --seed 9 ";
  const Result a = run(args + "--out " + path("a"));
  ASSERT_EQ(a.code, 0) << a.err;
  // the plot, unless /usr/bin/python3 lacks matplotlib (then stderr says so)
  EXPECT_TRUE(fs::exists(path("a") + "/plot_montecarlo.png") || a.err.find("no plot") != std::string::npos)
      << a.err;
  const Result b = run(args + "--no-plot --threads 2 --out " + path("b"));
  ASSERT_EQ(b.code, 0) << b.err;
  EXPECT_NE(a.err.find("100.0%"), std::string::npos) << "progress on stderr";
  EXPECT_NE(a.out.find("Test: sigma_MC/sqrt(P)"), std::string::npos);
  const std::string ja = slurp(path("a") + "/montecarlo.json"), jb = slurp(path("b") + "/montecarlo.json");
  // The statistics are the same bits on 1 and 2 threads; only the timings, the thread count and the CPU
  // differ.
  const auto epochs = [](const std::string& j) { return j.substr(j.find("\"epochs\"")); };
  EXPECT_EQ(epochs(ja), epochs(jb));
  const std::string sa = slurp(path("a") + "/statistics.txt");
  EXPECT_EQ(sa, slurp(path("b") + "/statistics.txt")) << "every double, 17 digits";
  EXPECT_EQ(std::count(sa.begin(), sa.end(), '\n'), 1 + 5) << "a header and t = 0, 5, ..., 20 s";
  EXPECT_NE(ja.find("\"gyro_arw_deg_rt_h\": 0.125"), std::string::npos);
  EXPECT_TRUE(fs::exists(path("a") + "/summary.txt"));
}

TEST_F(Cli, MonteCarloBadOptionsAreNamedAndWriteNothing) {
  const std::string o = path("never");
  const std::pair<const char*, const char*> cases[] = {
      {"cruise --imu-errors nonsense", "--imu-errors"},
      {"cruise", "--imu-errors"},
      {"nowhere --imu-errors tactical", "unknown motion"},
      {"cruise --imu-errors tactical --kernel nope", "--kernel"},
      {"cruise --imu-errors tactical --n 1", "--n"},
      {"cruise --imu-errors tactical --n 1.5", "--n"},
      {"cruise --imu-errors tactical --seed x", "--seed"},
      {"cruise --imu-errors tactical --every 0", "--every"},
      {"cruise --imu-errors tactical --param speed=fast", "speed"},
      {"cruise --imu-errors tactical --bogus 3", "--bogus"},
  };
  for (const auto& [args, name] : cases) {
    const Result r = run(std::string("montecarlo ") + args + " --duration 5 --out " + o);
    EXPECT_EQ(r.code, 2) << args;
    EXPECT_NE(r.err.find(name), std::string::npos) << args << ": " << r.err;
    EXPECT_FALSE(fs::exists(o)) << args;
  }
}

}  // namespace
}  // namespace strapbench::cli_test
