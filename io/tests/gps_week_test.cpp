// KF-GINS' 11-column navigation layout (GPS week, seconds of week, then strapbench's nine state columns):
// written and read back bit for bit, the week rolled over at 604800 s, detected by its column count, and
// every malformed file refused at its line and field.
#include <bit>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "scratch_dir.hpp"
#include "strapbench/io/file_format.hpp"
#include "strapbench/io/gps_time.hpp"
#include "strapbench/io/nav_file.hpp"

namespace strapbench::io::test {
namespace {

using GpsWeek = ScratchDir;

constexpr double kWeek = 604800.0;

void expect_same_bits(const std::vector<NavRecord>& a, const std::vector<NavRecord>& b) {
  ASSERT_EQ(a.size(), b.size());
  const auto* x = reinterpret_cast<const double*>(a.data());
  const auto* y = reinterpret_cast<const double*>(b.data());
  for (std::size_t i = 0; i < a.size() * kNavColumns; ++i)
    ASSERT_EQ(std::bit_cast<std::uint64_t>(x[i]), std::bit_cast<std::uint64_t>(y[i]))
        << "record " << i / kNavColumns << ", column " << i % kNavColumns << ": " << x[i] << " vs " << y[i];
}

/// Records at awkward times from 0 across three week ends, with awkward state values.
std::vector<NavRecord> awkward_track() {
  const double times[] = {0.0,
                          0.1,
                          1.0 / 3.0,
                          345600.30000000004,
                          std::nextafter(kWeek, 0.0),  // the last double of the first week
                          kWeek,
                          kWeek + 0.1,
                          2 * kWeek + 1e-9,
                          3 * kWeek + M_PI,
                          3 * kWeek + 604799.99999999};
  const double values[] = {0.1, -0.0, DBL_MIN, 5e-324, 1e22, -M_E, 2.0 / 3.0, 1e-300, 123456.789};
  std::vector<NavRecord> out;
  for (std::size_t k = 0; k < std::size(times); ++k) {
    NavRecord r;
    double* f = reinterpret_cast<double*>(&r);
    f[0] = times[k];
    for (std::size_t c = 1; c < kNavColumns; ++c)
      f[c] = values[(k + c) % std::size(values)];
    r.lat_deg = std::fmod(r.lat_deg, 90.0);
    out.push_back(r);
  }
  return out;
}

TEST_F(GpsWeek, NativeRecordsWrittenAsElevenColumnsReadBackBitForBit) {
  const std::vector<NavRecord> recs = awkward_track();
  const GpsClock start(GpsTime{2200, 0.0});
  write_nav_file(path("track.nav"), recs, FileFormat::kf_gins, start);
  EXPECT_EQ(nav_format_of(path("track.nav")), FileFormat::kf_gins);
  // Read with the same start, and with none (the first record's week, 2200, becomes it): every bit back.
  GpsClock same(GpsTime{2200, 0.0}), unset;
  expect_same_bits(read_nav_file(path("track.nav"), same), recs);
  expect_same_bits(read_nav_file(path("track.nav"), unset, FileFormat::kf_gins), recs);
  ASSERT_TRUE(unset.start().has_value());
  EXPECT_EQ(unset.start()->week, 2200);
  EXPECT_EQ(unset.start()->sow, 0.0);
  const std::vector<NavRecord> first = {read_first_nav_record(path("track.nav"))};
  expect_same_bits(first, {recs[0]});
  // The file is the in-memory text, written again from what was read: the same bytes.
  const std::string text = slurp(path("track.nav"));
  EXPECT_EQ(text, format_nav(recs, FileFormat::kf_gins, start));
  write_nav_file(path("again.nav"), read_nav_file(path("track.nav")), FileFormat::kf_gins, start);
  EXPECT_EQ(slurp(path("again.nav")), text);
  // Shortest text: the week as a whole number, the seconds without 17-digit tails.
  EXPECT_NE(text.find("\n2200 0.1 "), std::string::npos) << text;
}

TEST_F(GpsWeek, TheWeekRollsOverWhenTheSecondsPassTheWeeksEnd) {
  // Closed forms: the start 2200 + 604000 s; t = 800 s is the next week's first second, and so on.
  const GpsClock clock(GpsTime{2200, 604000.0});
  const struct {
    double t;
    long week;
    double sow;
  } cases[] = {{0.0, 2200, 604000.0},         {799.5, 2200, 604799.5},    {800.0, 2201, 0.0},
               {1000.5, 2201, 200.5},         {kWeek + 800.0, 2202, 0.0}, {-604000.0, 2200, 0.0},
               {-604000.5, 2199, kWeek - 0.5}};
  for (const auto& c : cases) {
    const GpsTime g = clock.to_gps(c.t, "t");
    EXPECT_EQ(g.week, c.week) << c.t;
    EXPECT_EQ(g.sow, c.sow) << c.t;
  }
  // In a file: one line per record, the week column counting up through the rollover.
  std::vector<NavRecord> recs;
  for (const double t : {799.0, 800.0, 801.0})
    recs.push_back({t, 30, 114, 20, 1, 2, 3, 0, 0, 90});
  const std::string text = format_nav(recs, FileFormat::kf_gins, clock);
  EXPECT_NE(text.find("\n2200 604799 30 114 20 1 2 3 0 0 90\n2201 0 30 "), std::string::npos) << text;
  EXPECT_NE(text.find("\n2201 1 30 "), std::string::npos) << text;
  // And read: a hand-written file across the end of week 2200, with no start given: t from week 2200's.
  const auto p = write("cross.nav",
                       "# week sow ...\n2200 604799.5 30 114 20 0 0 0 0 0 0\n"
                       "2201 0.5 30 114 20 0 0 0 0 0 0\n2203 7 30 114 20 0 0 0 0 0 0\n");
  const auto back = read_nav_file(p);
  ASSERT_EQ(back.size(), 3u);
  EXPECT_EQ(back[0].t, 604799.5);
  EXPECT_EQ(back[1].t, kWeek + 0.5);
  EXPECT_EQ(back[2].t, 3 * kWeek + 7);
  // A start of one's own: t = (week − 2201)·604800 + sow − 100.
  GpsClock own(GpsTime{2201, 100.0});
  EXPECT_EQ(read_nav_file(p, own)[0].t, -kWeek + 604799.5 - 100.0);
}

TEST_F(GpsWeek, TheLayoutIsTakenFromTheColumnCountOrForced) {
  const auto ten = write("ten.txt", "# c\n\n1 45 7 100 0 0 0 0 0 0\n");
  const auto eleven = write("eleven.txt", "# c\n\n2200 1 45 7 100 0 0 0 0 0 0\n");
  EXPECT_EQ(nav_format_of(ten), FileFormat::text);
  EXPECT_EQ(nav_format_of(eleven), FileFormat::kf_gins);
  EXPECT_EQ(read_nav_file(ten)[0].lat_deg, read_nav_file(eleven)[0].lat_deg);
  EXPECT_EQ(read_first_nav_record(eleven).t, 1.0);
  GpsClock clock;
  // Forced: a file in the other layout is refused at its line, with the count.
  EXPECT_EQ(error_of([&] { read_nav_file(ten, clock, FileFormat::kf_gins); }),
            ten + ":3: expected 11 columns, got 10");
  EXPECT_EQ(error_of([&] { read_first_nav_record(eleven, clock, FileFormat::text); }),
            eleven + ":3: expected 10 columns, got 11");
  EXPECT_EQ(error_of([&] { read_nav_file(ten, clock, FileFormat::npy); }),
            ten + ": read as npy, but the name does not end in .npy");
  // Neither count: both layouts named.
  const auto twelve = write("twelve.txt", "2200 1 45 7 100 0 0 0 0 0 0 0\n");
  EXPECT_EQ(error_of([&] { read_nav_file(twelve); }),
            twelve +
                ":1: expected 10 columns (strapbench: time, lat, lon, h, v_N, v_E, v_D, roll, pitch, "
                "yaw) or 11 (KF-GINS: GPS week, seconds of week, then the same nine), got 12");
  // The first line decides; a later line of the other count is that line's error.
  const auto mixed = write("mixed.txt", "2200 1 45 7 100 0 0 0 0 0 0\n2 45 7 100 0 0 0 0 0 0\n");
  EXPECT_EQ(error_of([&] { read_nav_file(mixed); }), mixed + ":2: expected 11 columns, got 10");
}

TEST_F(GpsWeek, MalformedWeeksAndSecondsAreNamedAtTheirLineAndField) {
  const struct {
    const char* text;
    const char* message;  // after "path:"
  } cases[] = {
      {"2200 1 45 7 100 0 0 0 0 0 0\n2201 1 45 7 100 0 0 0 0 0 0\n2200 5 45 7 100 0 0 0 0 0 0\n",
       "3: field 1 (week): 2200 decreases (line 2 has week 2201)"},
      {"2200.5 1 45 7 100 0 0 0 0 0 0\n", "1: field 1 (week): 2200.5 is not a whole number >= 0"},
      {"-1 1 45 7 100 0 0 0 0 0 0\n", "1: field 1 (week): -1 is not a whole number >= 0"},
      {"2200 604800 45 7 100 0 0 0 0 0 0\n",
       "1: field 2 (sow): 604800 s is outside [0, 604800): past the end of a week its number rolls over"},
      {"2200 -0.5 45 7 100 0 0 0 0 0 0\n",
       "1: field 2 (sow): -0.5 s is outside [0, 604800): past the end of a week its number rolls over"},
      {"2200 1 95 7 100 0 0 0 0 0 0\n", "1: field 3 (lat): outside [-90, 90] deg"},
      {"2200 1 45 7 100 0 0 0 0 nan 0\n", "1: field 10 (pitch): 'nan' is not finite"},
      {"2200 1 45 7 100 0 0 0 0 0 0\n2200 2 45 7 100 0 0 0 0 0\n", "2: expected 11 columns, got 10"},
  };
  for (const auto& c : cases) {
    const auto p = write("bad.nav", c.text);
    EXPECT_EQ(error_of([&] { read_nav_file(p); }), p + ":" + c.message) << c.text;
  }
  // Equal weeks and times are data (many vehicles at one epoch: propagate --init-file).
  const auto fleet = write("fleet.nav", "2200 1 45 7 100 0 0 0 0 0 0\n2200 1 46 7 100 0 0 0 0 0 0\n");
  EXPECT_EQ(read_nav_file(fleet).size(), 2u);
}

TEST_F(GpsWeek, WritingBeforeWeekZeroIsRefusedAndLeavesNothing) {
  const std::vector<NavRecord> recs = {{-1.0, 45, 7, 100, 0, 0, 0, 0, 0, 0}};
  EXPECT_EQ(error_of([&] { write_nav_file(path("neg.nav"), recs, FileFormat::kf_gins, GpsClock()); }),
            path("neg.nav") + ": t = -1 s lies before GPS week 0 (--gps-start 0,0)");
  EXPECT_FALSE(fs::exists(path("neg.nav")));
  EXPECT_FALSE(fs::exists(path("neg.nav.tmp")));
  // Format against name: .npy is NumPy's, the text formats are not.
  EXPECT_NE(error_of([&] {
              write_nav_file(path("x.npy"), recs, FileFormat::kf_gins, GpsClock());
            }).find("ends in .npy"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              write_nav_file(path("x.txt"), recs, FileFormat::npy, GpsClock());
            }).find("must end in .npy"),
            std::string::npos);
}

TEST_F(GpsWeek, TheStartOptionIsAWholeWeekAndSecondsWithinIt) {
  const GpsTime g = parse_gps_time("2200,345600.5", "--gps-start");
  EXPECT_EQ(g.week, 2200);
  EXPECT_EQ(g.sow, 345600.5);
  EXPECT_EQ(error_of([] { parse_gps_time("2200.5,0", "--gps-start"); }),
            "--gps-start: the week must be a whole number >= 0, not 2200.5,0");
  EXPECT_EQ(error_of([] { parse_gps_time("2200,604800", "--gps-start"); }),
            "--gps-start: the seconds of week must lie in [0, 604800), not 2200,604800");
  EXPECT_EQ(error_of([] { parse_gps_time("2200", "--gps-start"); }), "--gps-start: expected 2 values, got 1");
}

}  // namespace
}  // namespace strapbench::io::test
