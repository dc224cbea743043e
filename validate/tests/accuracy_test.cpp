// The validation path end to end, in memory: reference increments → kernel → errors against truth. Checks
// that the metrics see what theory says: the seed's coning error falls with the IMU rate (fourth-order
// coning over a short run), and a higher-order kernel beats the seed on coning.
#include <gtest/gtest.h>

#include "strapbench/io/imu_file.hpp"
#include "strapbench/kernels/catalogue.hpp"
#include "strapbench/reference/catalogue.hpp"
#include "strapbench/reference/generator.hpp"
#include "strapbench/validate/errors.hpp"

namespace strapbench::validate {
namespace {

NavErrors coning_errors(const std::string& kernel, double rate) {
  const auto motion = reference::make_motion("coning", "alpha=2deg,omega=5Hz", nullptr);
  const auto ref = reference::generate(*motion, {.rate = rate, .duration = 10.0});
  const auto samples = io::to_increments(ref.imu, ref.truth.front().t);
  NavErrors e;
  EXPECT_TRUE(with_kernel(kernel, [&]<class K>() { e = max_errors<K>(samples, ref.truth); }));
  return e;
}

TEST(Accuracy, SeedConingErrorFallsWithRate) {
  const NavErrors slow = coning_errors("seed", 100.0), fast = coning_errors("seed", 200.0);
  // The drift rate is α²Ω(Ωh)⁴/60: halving h divides the attitude error by ≈ 16 (2⁴), where it is well
  // above the ζ and rounding floors.
  EXPECT_GT(slow.att_rad, 1e-7);
  EXPECT_GT(slow.att_rad / fast.att_rad, 12.0);
  EXPECT_LT(slow.att_rad / fast.att_rad, 20.0);
}

TEST(Accuracy, FourSampleConingBeatsTheSeed) {
  EXPECT_LT(coning_errors("quat4", 200.0).att_rad, 0.1 * coning_errors("seed", 200.0).att_rad);
}

}  // namespace
}  // namespace strapbench::validate
