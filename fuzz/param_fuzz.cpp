// libFuzzer target of the `--param NAME=VALUE,...` parser (reference::resolve_params and parse_quantity,
// reference/src/params.cpp): the input is the option's value, resolved against every motion of the
// catalogue. An accepted list must give every parameter a finite value inside its declared range, and the
// motion must then be constructible from it (as `strapbench reference MOTION --param LIST` does).
#include <cmath>
#include <string>

#include "fuzz_support.hpp"
#include "strapbench/reference/catalogue.hpp"

using namespace strapbench;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view list = fuzz::as_text(data, size);
  for (const reference::MotionInfo& m : reference::motions()) {
    reference::ParamValues values;
    if (!fuzz::accepts([&] { values = reference::resolve_params(m.params, list, m.name); }))
      continue;
    for (const reference::ParamSpec& spec : m.params) {
      const double v = values.get(spec.name);
      if (!std::isfinite(v) || !(v >= spec.min_si && v <= spec.max_si))
        fuzz::finding("accepted a parameter outside its range");
    }
    if (!fuzz::accepts([&] { (void)m.make(values); }))
      fuzz::finding("a motion rejects parameters its own ranges accept");
  }
  return 0;
}
