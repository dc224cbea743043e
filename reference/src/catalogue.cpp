#include "strapbench/reference/catalogue.hpp"

#include "strapbench/io/error.hpp"
#include "strapbench/reference/motions/coning.hpp"
#include "strapbench/reference/motions/cruise.hpp"
#include "strapbench/reference/motions/drive.hpp"
#include "strapbench/reference/motions/flight.hpp"
#include "strapbench/reference/motions/high_dynamics.hpp"
#include "strapbench/reference/motions/polar.hpp"
#include "strapbench/reference/motions/sculling.hpp"
#include "strapbench/reference/motions/stationary.hpp"

namespace strapbench::reference {

namespace {
template <class M>
MotionInfo describe() {
  return {M::kName, M::kPhysics, M::kDefaultDuration, M::params(),
          [](const ParamValues& p) { return make_trajectory(M(p)); }};
}
}  // namespace

const std::vector<MotionInfo>& motions() {
  using namespace motion;
  static const std::vector<MotionInfo> list = {
      describe<Stationary>(), describe<Cruise>(),   describe<Coning>(),    describe<Sculling>(),
      describe<SpinCone>(),   describe<Drive>(),    describe<Flight>(),    describe<HighDynamics>(),
      describe<Transpolar>(), describe<PoleRest>(), describe<PoleCircle>()};
  return list;
}

const MotionInfo* find_motion(const std::string& name) {
  for (const auto& m : motions())
    if (m.name == name)
      return &m;
  return nullptr;
}

std::unique_ptr<Trajectory> make_motion(const std::string& name, const std::string& params,
                                        ParamValues* resolved) {
  const MotionInfo* m = find_motion(name);
  if (!m) {
    std::string names;
    for (const auto& x : motions())
      names += (names.empty() ? "" : ", ") + x.name;
    throw io::InputError("unknown motion '" + name + "' (motions: " + names + ")");
  }
  ParamValues p = resolve_params(m->params, params, name);
  auto tr = m->make(p);
  if (resolved)
    *resolved = std::move(p);
  return tr;
}

}  // namespace strapbench::reference
