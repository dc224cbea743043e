// io::NavWriterThread (mechanize's file output) and io::TrackFiles (propagate --out): records in order,
// errors surfacing at commit, and files whole or absent.
#include <atomic>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "scratch_dir.hpp"
#include "strapbench/io/error.hpp"
#include "strapbench/io/nav_file.hpp"
#include "strapbench/io/nav_writer_thread.hpp"
#include "strapbench/io/track_files.hpp"

namespace strapbench::io {
namespace {

namespace fs = std::filesystem;
class WritersTest : public test::ScratchDir {
 protected:
  const GpsClock clock_{};  // the writers keep a reference to it
};

/// An epoch at time t, its latitude t · 1e-6 rad (so that a record's place in the file shows).
NavParts epoch(double t) {
  return {t, Quat<double>{1, 0, 0, 0}, Vec3<double>{1, 2, 3}, t * 1e-6, 0.5, 10.0};
}
NavRecord first_record() {
  return to_record(epoch(0.0));
}

/// Hands `chunks` chunks of `per` epochs (times 1, 2, ...) to the writer.
void feed(NavWriterThread& w, int chunks, int per) {
  std::vector<NavParts> c;
  double t = 1;
  for (int k = 0; k < chunks; ++k) {
    for (int i = 0; i < per; ++i)
      c.push_back(epoch(t++));
    w.add(c);
    EXPECT_TRUE(c.empty());
  }
}

TEST_F(WritersTest, NavWriterThreadWritesAndChecksEveryEpochInOrder) {
  const std::string p = path("nav.txt");
  std::vector<double> seen;  // the check runs on the writer's thread, before each chunk is written
  {
    NavWriterThread w(p, FileFormat::text, clock_, 0, first_record(), [&](std::span<const NavRecord> r) {
      for (const NavRecord& x : r)
        seen.push_back(x.t);
    });
    feed(w, 50, 37);
    EXPECT_FALSE(fs::exists(p));  // in place only on commit
    w.commit();
  }
  const std::vector<NavRecord> back = read_nav_file(p);
  ASSERT_EQ(back.size(), 1u + 50u * 37u);
  ASSERT_EQ(seen.size(), back.size());
  for (std::size_t i = 0; i < back.size(); ++i) {
    EXPECT_EQ(back[i].t, double(i)) << i;
    EXPECT_EQ(seen[i], double(i)) << i;
    EXPECT_EQ(back[i].lat_deg, to_record(epoch(double(i))).lat_deg) << i;
  }
  EXPECT_FALSE(fs::exists(p + ".tmp"));
}

TEST_F(WritersTest, NavWriterThreadRethrowsTheChecksErrorAndLeavesNoFile) {
  const std::string p = path("nav.txt");
  {
    NavWriterThread w(p, FileFormat::text, clock_, 0, first_record(), [](std::span<const NavRecord> r) {
      for (const NavRecord& x : r)
        if (x.t == 100)
          throw std::runtime_error("epoch 100 refused");
    });
    feed(w, 20, 10);
    try {
      w.commit();
      ADD_FAILURE() << "commit did not throw";
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "epoch 100 refused");
    }
  }
  EXPECT_FALSE(fs::exists(p));
  EXPECT_FALSE(fs::exists(p + ".tmp"));
}

TEST_F(WritersTest, NavWriterThreadKeepsAnOpenErrorForCommitAndStillChecks) {
  const std::string p = path("no_such_dir/nav.txt");
  std::atomic<int> checked = 0;
  NavWriterThread w(p, FileFormat::text, clock_, 0, first_record(),
                    [&](std::span<const NavRecord> r) { checked += int(r.size()); });
  feed(w, 3, 4);
  w.wait();
  EXPECT_EQ(checked, 13);
  EXPECT_NE(error_of([&] { w.commit(); }).find("nav.txt: cannot write"), std::string::npos);
}

TEST_F(WritersTest, NavWriterThreadNeverCommittedLeavesNothing) {
  const std::string p = path("nav.npy");
  {
    NavWriterThread w(p, FileFormat::npy, clock_, 1 + 8, first_record(), {});
    feed(w, 2, 4);
    w.wait();
    EXPECT_TRUE(fs::exists(p + ".tmp"));
  }
  EXPECT_FALSE(fs::exists(p));
  EXPECT_FALSE(fs::exists(p + ".tmp"));
}

TEST_F(WritersTest, TrackFilesAppendInOrderAndPlaceOnlyTheGoodTracks) {
  {
    TrackFiles tracks(dir_.string(), 7, 3, FileFormat::text, GpsClock{});
    for (int round = 0; round < 3; ++round) {  // three flushes: the first creates, the next append
      for (std::size_t i = 0; i < 3; ++i)
        for (int k = 0; k < 4; ++k)
          tracks.add(i, to_record(epoch(double(round * 4 + k))));
      if (round < 2)
        tracks.flush();
    }
    EXPECT_FALSE(fs::exists(tracks.path(0)));
    tracks.finish({false, true, false});
  }
  for (std::size_t v : {7u, 9u}) {
    const std::string p = path("vehicle_" + std::to_string(v) + ".nav");
    const std::vector<NavRecord> back = read_nav_file(p);
    ASSERT_EQ(back.size(), 12u) << p;
    for (std::size_t i = 0; i < back.size(); ++i)
      EXPECT_EQ(back[i].t, double(i)) << p;
    EXPECT_FALSE(fs::exists(p + ".tmp"));
  }
  EXPECT_FALSE(fs::exists(path("vehicle_8.nav")));
  EXPECT_FALSE(fs::exists(path("vehicle_8.nav.tmp")));
}

TEST_F(WritersTest, TrackFilesNotFinishedLeaveNothing) {
  {
    TrackFiles tracks(dir_.string(), 0, 2, FileFormat::text, GpsClock{});
    tracks.add(0, first_record());
    tracks.add(1, first_record());
    tracks.flush();
    EXPECT_TRUE(fs::exists(tracks.path(1) + ".tmp"));
  }
  EXPECT_TRUE(fs::is_empty(dir_));
}

TEST_F(WritersTest, TrackFilesNameTheFileThatCannotBeWritten) {
  TrackFiles tracks(path("no_such_dir"), 0, 1, FileFormat::text, GpsClock{});
  tracks.add(0, first_record());
  EXPECT_NE(error_of([&] { tracks.flush(); }).find("no_such_dir/vehicle_0.nav: cannot write"),
            std::string::npos);
}

}  // namespace
}  // namespace strapbench::io
