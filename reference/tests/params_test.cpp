// Parameters with units, the motion catalogue, and the errors a user sees.
#include <gtest/gtest.h>

#include <cmath>

#include "strapbench/io/error.hpp"
#include "strapbench/reference/catalogue.hpp"
#include "strapbench/reference/generator.hpp"

namespace strapbench::reference {
namespace {

TEST(ReferenceParams, UnitsConvertToSi) {
  EXPECT_DOUBLE_EQ(parse_quantity("1deg", Quantity::kAngle, "x"), M_PI / 180);
  EXPECT_DOUBLE_EQ(parse_quantity(" 0.5 rad", Quantity::kAngle, "x"), 0.5);
  EXPECT_DOUBLE_EQ(parse_quantity("2Hz", Quantity::kAngularRate, "x"), 4 * M_PI);
  EXPECT_DOUBLE_EQ(parse_quantity("90deg/s", Quantity::kAngularRate, "x"), M_PI / 2);
  EXPECT_DOUBLE_EQ(parse_quantity("3rad/s", Quantity::kAngularRate, "x"), 3);
  EXPECT_DOUBLE_EQ(parse_quantity("60rpm", Quantity::kAngularRate, "x"), 2 * M_PI);
  EXPECT_DOUBLE_EQ(parse_quantity("1.5km", Quantity::kLength, "x"), 1500);
  EXPECT_DOUBLE_EQ(parse_quantity("36km/h", Quantity::kSpeed, "x"), 10);
  EXPECT_DOUBLE_EQ(parse_quantity("2g", Quantity::kAcceleration, "x"), 2 * 9.80665);
  EXPECT_DOUBLE_EQ(parse_quantity("1e-3m/s2", Quantity::kAcceleration, "x"), 1e-3);
  EXPECT_DOUBLE_EQ(parse_quantity("2min", Quantity::kTime, "x"), 120);
  EXPECT_DOUBLE_EQ(parse_quantity("-7", Quantity::kLength, "x"), -7);
  EXPECT_THROW(parse_quantity("2parsec", Quantity::kLength, "x"), io::InputError);
  EXPECT_THROW(parse_quantity("2Hz", Quantity::kLength, "x"), io::InputError);  // right unit, wrong quantity
  EXPECT_THROW(parse_quantity("deg", Quantity::kAngle, "x"), io::InputError);
}

TEST(ReferenceParams, CatalogueHasEveryMotionWithDocumentedParameters) {
  for (const char* name : {"stationary", "cruise", "coning", "sculling", "spin-cone", "drive", "flight",
                           "high-dynamics", "transpolar", "pole-rest", "pole-circle"}) {
    const MotionInfo* m = find_motion(name);
    ASSERT_NE(m, nullptr) << name;
    EXPECT_FALSE(m->physics.empty());
    EXPECT_GT(m->default_duration, 0);
    for (const auto& p : m->params) {
      EXPECT_FALSE(p.doc.empty()) << name << " " << p.name;
      EXPECT_GE(p.default_si, p.min_si) << name << " " << p.name;
      EXPECT_LE(p.default_si, p.max_si) << name << " " << p.name;
    }
    EXPECT_NE(make_motion(name, "", nullptr), nullptr);
  }
}

TEST(ReferenceParams, OverridesAndErrors) {
  ParamValues p;
  make_motion("coning", "alpha=2deg, omega=0.5Hz", &p);
  EXPECT_DOUBLE_EQ(p.get("alpha"), 2 * M_PI / 180);
  EXPECT_DOUBLE_EQ(p.get("omega"), M_PI);
  EXPECT_DOUBLE_EQ(p.get("lat"), M_PI / 4);  // default kept
  auto message = [](auto&& f) {
    try {
      f();
    } catch (const io::InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  struct Bad {
    const char *motion, *params, *says;
  };
  for (const Bad& c :
       {Bad{"nosuch", "", "unknown motion 'nosuch'"}, Bad{"coning", "beta=1deg", "no parameter 'beta'"},
        Bad{"coning", "alpha=1m", "unknown unit 'm'"}, Bad{"coning", "alpha", "not name=value"},
        Bad{"coning", "alpha=1deg,alpha=2deg", "twice"}, Bad{"stationary", "lat=95deg", "outside"},
        Bad{"stationary", "lat=89.5deg", "outside"}, Bad{"pole-rest", "pole=2", "outside"}})
    EXPECT_NE(message([&] { make_motion(c.motion, c.params, nullptr); }).find(c.says), std::string::npos)
        << c.motion << " " << c.params;
  EXPECT_THROW(sample_count(0.5, 10), io::InputError);
  EXPECT_THROW(sample_count(2e6, 10), io::InputError);
  EXPECT_THROW(sample_count(100, 0), io::InputError);
  EXPECT_THROW(sample_count(100, 0.001), io::InputError);  // shorter than one sample
  EXPECT_THROW(sample_count(1e6, 1e3), io::InputError);    // too many samples for one file
  EXPECT_EQ(sample_count(1000, 600), 600000);
  EXPECT_EQ(sample_count(3, 0.7), 2);
}

}  // namespace
}  // namespace strapbench::reference
