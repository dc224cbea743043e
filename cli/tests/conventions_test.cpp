// Conventions of other tools, switchable per run (issue 17): the normal-gravity model (--gravity) reaches
// the reference generator and the kernels alike, and a kernel run with another model than its data's
// drifts vertically at exactly the models' difference.
#include <cmath>
#include <sstream>
#include <vector>

#include "cli_fixture.hpp"
#include "strapbench/earth/wgs84.hpp"
#include "strapbench/io/json.hpp"

namespace strapbench::cli_test {
namespace {

/// Column `col` (0-based) of the last line of a navigation text.
double last_field(const std::string& text, int col) {
  std::istringstream in(text);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty() && line[0] != '#')
      last = line;
  std::istringstream fields(last);
  double v = NAN;
  for (int i = 0; i <= col; ++i)
    fields >> v;
  return v;
}

TEST_F(Cli, GravityModelReachesReferenceAndKernelAlike) {
  const double lat = 45.0 * M_PI / 180.0, h = 1300.0, t = 10.0;
  const std::string motion = "stationary --rate 100 --duration 10 --param lat=45deg,h=1300m";
  ASSERT_EQ(run("reference " + motion + " --out " + path("wgs")).code, 0);
  ASSERT_EQ(run("reference " + motion + " --gravity somigliana-free-air --out " + path("pyins")).code, 0);
  EXPECT_NE(slurp(path("wgs/meta.json")).find("\"gravity\": \"wgs84\""), std::string::npos);
  EXPECT_NE(slurp(path("pyins/meta.json")).find("\"gravity\": \"somigliana-free-air\""), std::string::npos);

  const auto mech = [&](const std::string& dir, const std::string& gravity) {
    const Result r = run("mechanize --imu " + path(dir + "/imu.txt") + " --init-file " +
                         path(dir + "/truth.txt") + (gravity.empty() ? "" : " --gravity " + gravity));
    EXPECT_EQ(r.code, 0) << r.err;
    return last_field(r.out, 6);  // v_D [m/s]
  };
  // The same model on both sides: at rest to rounding.
  EXPECT_LT(std::abs(mech("wgs", "")), 1e-9);
  EXPECT_LT(std::abs(mech("pyins", "somigliana-free-air")), 1e-9);
  // WGS84 data through pyins' model: the accelerometers read −γ_WGS84, the kernel adds γ_pyins, so v_D
  // grows at their difference, 1.26e-5 m/s² here (the vertical channel's feedback is 1e-9 of it in 10 s).
  const double s = std::sin(lat);
  const double dgamma =
      wgs84::gravity_somigliana_free_air_from_sin(s, h) - wgs84::gravity_wgs84_from_sin(s, h);
  const double vD = mech("wgs", "somigliana-free-air");
  std::printf("  v_D after %.0f s: %.6e m/s, (gamma_pyins - gamma_wgs84) t = %.6e m/s\n", t, vD, dgamma * t);
  EXPECT_NEAR(vD, dgamma * t, 0.01 * std::abs(dgamma * t));
  EXPECT_NEAR(mech("pyins", ""), -dgamma * t, 0.01 * std::abs(dgamma * t));
  // And GRS80's series: 1.4e-6 m/s² above WGS84 at the equator, 1.35e-6 at 45° and 1300 m.
  EXPECT_GT(std::abs(mech("wgs", "grs80-series")), 1e-7);

  const Result bad = run("mechanize --imu " + path("wgs/imu.txt") + " --init-file " + path("wgs/truth.txt") +
                         " --gravity WGS-84");
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(
      bad.err.find(
          "--gravity: unknown model 'WGS-84' (known: wgs84, grs80-series, kf-gins, somigliana-free-air)"),
      std::string::npos)
      << bad.err;
  EXPECT_EQ(bad.out, "");
}

/// The numbers of the last line of a navigation text.
std::vector<double> last_record(const std::string& text) {
  std::vector<double> v;
  for (int c = 0; c < 10; ++c)
    v.push_back(last_field(text, c));
  return v;
}

// A KF-GINS-style file: its first record lies at t0 and is the previous sample of the first update. With
// `--first-sample history` its increments enter the seed's one-plus-previous terms, by the notes' forms
// (NOTES.md: coning (1/12) Δθ_{k−1} × Δθ_k, sculling (1/12)(Δθ_{k−1} × Δv_k + Δv_{k−1} × Δθ_k)); against the
// same update without history (the file cut by hand), the first epoch differs by exactly those terms.
TEST_F(Cli, FirstSampleHistorySeedsTheOnePlusPreviousTerms) {
  const double a = 2e-3, b = 1e-3, c = 0.02, d = 0.01, dt = 0.01, g = 9.8;
  std::ostringstream with, without;
  with.precision(17);
  without.precision(17);
  with << "0 " << a << " 0 0 0 0 " << d << "\n";  // at t0: Δθ_0 = (a, 0, 0), Δv_0 = (0, 0, d)
  for (std::ostringstream* f : {&with, &without})
    *f << dt << " 0 " << b << " 0 " << c << " 0 " << -g * dt
       << "\n";  // Δθ_1 = (0, b, 0), Δv_1 = (c, 0, −g dt)
  const std::string init = " --init 0,45,7,0,0,0,0,0,0,0";
  const Result h = run("mechanize --first-sample history --imu " + write("with.txt", with.str()) + init);
  const Result n = run("mechanize --imu " + write("without.txt", without.str()) + init);
  ASSERT_EQ(h.code, 0) << h.err;
  ASSERT_EQ(n.code, 0) << n.err;
  const auto rh = last_record(h.out), rn = last_record(n.out);
  EXPECT_EQ(rh[0], dt);  // the epoch of the first update: t_1, not the history record's t0
  // Coning: Δθ_0 × Δθ_1 / 12 = (0, 0, ab/12), a turn about down: the yaw, level and at rest.
  const double dyaw = (rh[9] - rn[9]) * M_PI / 180.0;
  EXPECT_NEAR(dyaw, a * b / 12.0, 1e-3 * a * b / 12.0) << dyaw;
  // Sculling: (Δθ_0 × Δv_1 + Δv_0 × Δθ_1)/12 = (−db, a g dt, 0)/12 in body axes, here north-east-down.
  EXPECT_NEAR(rh[4] - rn[4], -d * b / 12.0, 1e-3 * d * b / 12.0);
  EXPECT_NEAR(rh[5] - rn[5], a * g * dt / 12.0, 1e-3 * a * g * dt / 12.0);
  std::printf(
      "  history - none: yaw %.6e rad (ab/12 = %.6e), vN %.6e (-db/12 = %.6e), vE %.6e (agdt/12 = %.6e)\n",
      dyaw, a * b / 12, rh[4] - rn[4], -d * b / 12, rh[5] - rn[5], a * g * dt / 12);

  // Without the option, such a file is refused with the way out named; with it, a file that does not
  // start at t0 is refused.
  const Result plain = run("mechanize --imu " + path("with.txt") + init);
  EXPECT_EQ(plain.code, 2);
  EXPECT_NE(plain.err.find("with.txt:1: field 1 (time)"), std::string::npos) << plain.err;
  EXPECT_NE(plain.err.find("needs --first-sample history"), std::string::npos) << plain.err;
  const Result late = run("mechanize --first-sample history --imu " + path("without.txt") + init);
  EXPECT_EQ(late.code, 2);
  EXPECT_NE(late.err.find("without.txt:1: field 1 (time): 0.01 is not the initial state's time 0"),
            std::string::npos)
      << late.err;
  const Result only =
      run("mechanize --first-sample history --imu " + write("one.txt", "0 0 0 0 0 0 0\n") + init);
  EXPECT_EQ(only.code, 2);
  EXPECT_NE(only.err.find("no sample after it"), std::string::npos) << only.err;
  EXPECT_EQ(run("mechanize --first-sample previous --imu " + path("with.txt") + init).code, 2);
}

// `compare` in two commands from a reference: a kernel's output against the truth it was made from.
TEST_F(Cli, CompareAKernelsOutputWithTheTruthAsTableAndJson) {
  ASSERT_EQ(run("reference coning --rate 100 --duration 2 --out " + path("ref")).code, 0);
  const Result m = run("mechanize --imu " + path("ref/imu.txt") + " --init-file " + path("ref/truth.txt") +
                       " --kernel seed-coning-none --out " + path("nav.txt"));
  ASSERT_EQ(m.code, 0) << m.err;
  const Result c = run("compare " + path("nav.txt") + " " + path("ref/truth.txt") + " --out " + path("cmp") +
                       " --no-plot");
  ASSERT_EQ(c.code, 0) << c.err;
  // One epoch per sample: every one at a truth epoch's time.
  EXPECT_NE(c.out.find("201 epochs compared (201 at a truth epoch's time, 0 interpolated), 0 outside"),
            std::string::npos)
      << c.out;
  const std::string json = slurp(path("cmp/compare.json"));
  EXPECT_NE(json.find("\"att_rad\": {\"max_abs\": "), std::string::npos);
  // Uncompensated coning drifts: the attitude error is not zero; the truth against itself is.
  const Result self = run("compare " + path("ref/truth.txt") + " " + path("ref/truth.txt"));
  ASSERT_EQ(self.code, 0);
  EXPECT_NE(self.out.find("north_m        0.000000e+00"), std::string::npos) << self.out;
  EXPECT_EQ(c.out.find("att_rad        0.000000e+00"), std::string::npos) << c.out;
  const Result bad = run("compare " + path("nav.txt"));
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("give two files: NAV TRUTH"), std::string::npos);
}

// A truth value of 1e308: the velocity error's square overflows, so its RMS is +inf; compare.json stays
// JSON, with null and the reason in place of the number (the table prints inf).
TEST_F(Cli, CompareWithAnOverflowingErrorWritesNullWithItsReason) {
  const std::string nav = write("n.txt", "0 30 10 100 1 0 0 0 0 0\n1 30 10 100 1 0 0 0 0 0\n");
  const std::string truth = write("t.txt", "0 30 10 100 1e308 0 0 0 0 0\n1 30 10 100 1e308 0 0 0 0 0\n");
  const Result c = run("compare " + nav + " " + truth + " --out " + path("big") + " --no-plot");
  ASSERT_EQ(c.code, 0) << c.err;
  EXPECT_NE(c.out.find("inf"), std::string::npos) << c.out;
  const io::Json j = io::Json::parse(slurp(path("big/compare.json")));  // throws if it is not JSON
  const io::Json& v_n = j["summary"]["vN_mps"];
  EXPECT_EQ(v_n["max_abs"].get<double>(), 1e308) << v_n;
  EXPECT_TRUE(v_n["rms"].is_null()) << v_n;
  EXPECT_EQ(v_n["rms_null_reason"], "non-finite (inf)") << v_n;
  EXPECT_EQ(std::fabs(j["series"]["vN_mps"][0].get<double>()), 1e308) << j["series"];
}

}  // namespace
}  // namespace strapbench::cli_test
