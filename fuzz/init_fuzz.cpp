// libFuzzer target of the `--init STATE` parser (io::parse_nav_record, as mechanize and propagate use it):
// the input is the option's value. An accepted state must be finite with |lat| <= 90; the plausibility
// check and the conversion to a NavState follow, as in the commands.
#include <cmath>
#include <string>

#include "fuzz_support.hpp"
#include "strapbench/io/nav_file.hpp"

using namespace strapbench;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  io::NavRecord r{};
  if (!fuzz::accepts([&] { r = io::parse_nav_record(fuzz::as_text(data, size), "--init"); }))
    return 0;
  fuzz::check_nav_record(r);
  if (!fuzz::accepts([&] { io::check_plausible(r, "--init"); }))
    return 0;
  const NavState<double> s = io::to_state(r);
  const double q[] = {s.q_bn.w, s.q_bn.x, s.q_bn.y, s.q_bn.z};
  double n2 = 0;
  for (double c : q)
    n2 += c * c;
  if (!std::isfinite(n2) || std::abs(n2 - 1.0) > 1e-12)
    fuzz::finding("the initial attitude is not a unit quaternion");
  return 0;
}
