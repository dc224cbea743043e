// The command lines of the subcommands (cli/options.hpp): whatever is not an option of the command, is given
// twice or is a long option with one dash is refused with one line naming it and exit 2, before any work;
// --help answers on standard output with the usage first; the defaults --help shows are the ones used.
#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cli_fixture.hpp"

namespace {

using strapbench::cli_test::Cli;
using strapbench::cli_test::Result;
namespace fs = strapbench::cli_test::fs;

/// One command line that must be refused: its arguments after "strapbench" and the message after
/// "strapbench COMMAND: error: ".
struct Refused {
  std::string args, message;
};

class Options : public Cli {
 protected:
  /// `c` exits 2 with exactly one line, "strapbench COMMAND: error: MESSAGE", and writes nothing.
  void expect_refused(const Refused& c) {
    const Result r = run(c.args);
    const std::string command = c.args.substr(0, c.args.find(' '));
    EXPECT_EQ(r.code, 2) << c.args;
    EXPECT_EQ(r.err, "strapbench " + command + ": error: " + c.message + "\n") << c.args;
    EXPECT_EQ(r.out, "") << c.args;
    EXPECT_FALSE(fs::exists(path("o"))) << c.args << ": output written despite the error";
  }
  /// The arguments of a mechanize, a propagate, a reference, a montecarlo and a compare run that would
  /// otherwise go ahead (the refusal comes first, so the files need not exist).
  std::string mechanize() {
    return "mechanize --imu " + path("imu.txt") + " " + init_ + " --out " + path("o");
  }
  std::string propagate() { return "propagate --imu " + path("imu.txt") + " " + init_ + " --n 2"; }
  std::string reference() { return "reference flight --duration 1 --out " + path("o"); }
  std::string montecarlo() {
    return "montecarlo cruise --imu-errors tactical --n 16 --duration 2 --no-plot --out " + path("o");
  }
  std::string compare() { return "compare " + path("a.txt") + " " + path("b.txt") + " --out " + path("o"); }
};

TEST_F(Options, UnknownOptionsAreNamed) {
  for (const Refused& c : {Refused{mechanize() + " --frobnicate 3", "unknown option --frobnicate"},
                           Refused{propagate() + " --frobnicate=3", "unknown option --frobnicate"},
                           Refused{reference() + " --no-such", "unknown option --no-such"},
                           Refused{montecarlo() + " --no-such", "unknown option --no-such"},
                           Refused{compare() + " --no-such", "unknown option --no-such"},
                           Refused{"kernels --names --no-such", "unknown option --no-such"},
                           Refused{"report --out " + path("o") + " --no-such", "unknown option --no-such"},
                           Refused{"gate accuracy --no-such x", "unknown option --no-such"}})
    expect_refused(c);
}

TEST_F(Options, StrayWordsAreNamed) {
  for (const Refused& c :
       {Refused{"kernels extra", "unexpected argument 'extra'"},
        Refused{"mechanize extra --imu " + path("imu.txt") + " " + init_ + " --out " + path("o"),
                "unexpected argument 'extra'"},
        Refused{mechanize() + " extra", "unexpected argument 'extra'"},
        Refused{propagate() + " extra", "unexpected argument 'extra'"},
        Refused{reference() + " extra", "unexpected argument 'extra'"},
        Refused{montecarlo() + " extra", "unexpected argument 'extra'"},
        Refused{compare() + " c.txt", "unexpected argument 'c.txt'"},
        Refused{"report extra --out " + path("o"), "unexpected argument 'extra'"},
        Refused{"gate accuracy extra", "unexpected argument 'extra'"}})
    expect_refused(c);
}

TEST_F(Options, LongOptionsWithOneDashAreRefused) {
  for (const Refused& c :
       {Refused{mechanize() + " -kernel quat4",
                "unknown option -kernel (long options take two dashes: --kernel)"},
        Refused{propagate() + " -threads 2",
                "unknown option -threads (long options take two dashes: --threads)"},
        Refused{reference() + " -rate 100", "unknown option -rate (long options take two dashes: --rate)"},
        Refused{"kernels -names", "unknown option -names (long options take two dashes: --names)"},
        Refused{montecarlo() + " -seed 3", "unknown option -seed (long options take two dashes: --seed)"}})
    expect_refused(c);
}

TEST_F(Options, RepeatedOptionsAreRefused) {
  for (const Refused& c :
       {Refused{mechanize() + " --kernel seed --kernel quat4", "option --kernel given twice"},
        Refused{propagate() + " --timing --timing", "option --timing given twice"},
        Refused{reference() + " --rate 100 --rate=200", "option --rate given twice"},
        Refused{"kernels --names --names", "option --names given twice"},
        Refused{montecarlo() + " --seed 3 --seed 3", "option --seed given twice"}})
    expect_refused(c);
}

TEST_F(Options, BadValuesNameTheirOption) {
  for (const Refused& c : {Refused{mechanize() + " --max-gap abc", "--max-gap: 'abc' is not a number"},
                           Refused{mechanize() + " --max-gap inf", "--max-gap: 'inf' is not finite"},
                           Refused{mechanize() + " --max-gap 1", "--max-gap: must be greater than 1"},
                           Refused{mechanize() + " --max-rate-dps -5", "--max-rate-dps: must be positive"},
                           Refused{mechanize() + " --first-sample previous",
                                   "--first-sample: must be interval or history, not 'previous'"},
                           Refused{propagate() + " --block 010x",
                                   "--block: must be a whole number >= 1 and <= 999999999999, not '010x'"},
                           Refused{reference() + " --seed 0x10 --imu-errors tactical",
                                   "--seed: must be a whole number >= 0, not '0x10'"},
                           Refused{"mechanize " + init_ + " --imu", "option --imu needs a value"},
                           Refused{"mechanize " + init_, "missing option --imu"}})
    expect_refused(c);
}

TEST_F(Options, EveryHelpStartsWithItsUsage) {
  for (const std::string name : {"report", "mechanize", "kernels", "propagate", "reference", "compare",
                                 "montecarlo", "gate", "gate accuracy", "gate work"}) {
    const Result r = run(name + " --help");
    EXPECT_EQ(r.code, 0) << name << ": " << r.err;
    EXPECT_EQ(r.out.rfind("usage: strapbench " + name, 0), 0u) << name << ":\n" << r.out;
    EXPECT_EQ(run(name + " -h").out, r.out) << name;
  }
}

/// The default --help of `command` shows for `option`, or "" when it shows none: the "(default X)" of the
/// option's entry, across the entry's line breaks.
std::string shown_default(const std::string& help, const std::string& option) {
  const std::size_t at = help.find("\n  " + option + " ");
  if (at == std::string::npos)
    return "";
  const std::size_t end = std::min(help.find("\n  -", at + 1), help.find("\n\n", at + 1));
  std::istringstream words(help.substr(at, end - at));
  std::string entry, word;
  while (words >> word)
    entry += " " + word;
  const std::size_t d = entry.rfind("(default ");
  return d == std::string::npos ? "" : entry.substr(d + 9, entry.find(')', d) - d - 9);
}

/// A resting IMU at 45° whose `gap`-th interval is `ratio` times the others (0.01 s), and whose `fast`-th
/// sample turns at `rate_dps` deg/s about x.
std::string imu_text(int n, int gap, double ratio, int fast = 0, double rate_dps = 0) {
  const double g = 9.806, we = 7.292115e-5;
  std::ostringstream s;
  s.precision(17);
  double t = 0;
  for (int k = 1; k <= n; ++k) {
    const double dt = k == gap ? 0.01 * ratio : 0.01;
    t += dt;
    const double x = k == fast ? rate_dps * M_PI / 180 * dt : we * std::cos(M_PI / 4) * dt;
    s << t << " " << x << " 0 " << -we * std::sin(M_PI / 4) * dt << " 0 0 " << -g * dt << "\n";
  }
  return s.str();
}

/// The lines of a text that are not comments.
std::size_t data_lines(const std::string& text) {
  std::istringstream in(text);
  std::size_t n = 0;
  for (std::string line; std::getline(in, line);)
    n += !line.empty() && line[0] != '#';
  return n;
}

TEST_F(Options, MechanizeUsesTheDefaultsItsHelpShows) {
  const std::string help = run("mechanize --help").out;
  const std::string base = "mechanize " + init_ + " --imu ";
  // --max-gap: a gap just above the shown default is refused, one just below it is read.
  const double gap = std::stod(shown_default(help, "--max-gap"));
  const Result wide = run(base + write("wide.txt", imu_text(20, 12, gap + 0.5)));
  EXPECT_EQ(wide.code, 2) << wide.err;
  EXPECT_NE(wide.err.find("wide.txt:12: field 1 (time): gap of"), std::string::npos) << wide.err;
  EXPECT_EQ(run(base + write("narrow.txt", imu_text(20, 12, gap - 0.5))).code, 0);
  // --max-rate-dps: the same about the shown bound.
  const double rate = std::stod(shown_default(help, "--max-rate-dps"));
  const Result fast = run(base + write("fast.txt", imu_text(20, 0, 1, 7, 1.05 * rate)));
  EXPECT_EQ(fast.code, 2) << fast.err;
  EXPECT_NE(fast.err.find("exceeds the bound of " + shown_default(help, "--max-rate-dps") + " deg/s"),
            std::string::npos)
      << fast.err;
  EXPECT_EQ(run(base + write("slow.txt", imu_text(20, 0, 1, 7, 0.95 * rate))).code, 0);
  // --kernel: the shown kernel's output, which another kernel's is not.
  const std::string imu = resting_imu(20);
  const std::string kernel = shown_default(help, "--kernel");
  ASSERT_EQ(kernel, "seed");
  const Result plain = run(base + imu);
  ASSERT_EQ(plain.code, 0) << plain.err;
  EXPECT_EQ(run(base + imu + " --kernel " + kernel).out, plain.out);
  EXPECT_NE(run(base + imu + " --kernel quat2").out, plain.out);
}

TEST_F(Options, OtherCommandsUseTheDefaultsTheirHelpShows) {
  // reference --rate: the samples of 0.01 s at the shown rate.
  const double rate = std::stod(shown_default(run("reference --help").out, "--rate"));
  ASSERT_EQ(run("reference stationary --duration 0.01 --out " + path("ref")).code, 0);
  EXPECT_EQ(data_lines(slurp(path("ref/imu.txt"))), std::size_t(std::lround(rate * 0.01)));
  // propagate --n: one final state per vehicle.
  const std::string n = shown_default(run("propagate --help").out, "--n");
  const Result p = run("propagate " + init_ + " --imu " + resting_imu(10));
  ASSERT_EQ(p.code, 0) << p.err;
  EXPECT_EQ(data_lines(p.out), std::stoul(n)) << p.out;
  // montecarlo --seed: the shown seed's draws, which the next seed's are not.
  const std::string seed = shown_default(run("montecarlo --help").out, "--seed");
  const std::string mc = "montecarlo cruise --imu-errors tactical --n 16 --duration 2 --no-plot --out ";
  ASSERT_EQ(run(mc + path("mc1")).code, 0);
  ASSERT_EQ(run(mc + path("mc2") + " --seed " + seed).code, 0);
  ASSERT_EQ(run(mc + path("mc3") + " --seed " + std::to_string(std::stoull(seed) + 1)).code, 0);
  const std::string statistics = slurp(path("mc1/statistics.txt"));
  ASSERT_FALSE(statistics.empty());
  EXPECT_EQ(slurp(path("mc2/statistics.txt")), statistics);
  EXPECT_NE(slurp(path("mc3/statistics.txt")), statistics);
}

}  // namespace
