// A kernel as a composition: one attitude, one velocity and one position algorithm over updates of N raw
// samples (navigation rate = IMU rate / N). A catalogue entry derives from Composed<...> and adds its kInfo.
//
// Order inside one update (t_{k−1} → t_k, Δt = Σ dt of the N samples):
//   1. Earth terms at t_{k−1};
//   2. velocity, which needs C_bn(k−1), and its mid-point Earth terms (policy-dependent);
//   3. attitude, with ζ = ω_in^n Δt at t_{k−1} or at that mid-point;
//   4. position, from v_{k−1}, v_k and the same Earth terms;
//   5. the history (previous sample, previous epoch) for the next update.
#pragma once

#include <cstddef>
#include <span>

#include "strapbench/earth/local_terms.hpp"
#include "strapbench/nav/epoch.hpp"
#include "strapbench/nav/increment.hpp"
#include "strapbench/nav/state.hpp"
#include "strapbench/position/midpoint.hpp"

namespace strapbench {

template <int N, class Attitude, class Velocity, class Position>
struct Composed {
  static_assert(N >= 1, "a navigation update takes at least one sample");
  static constexpr int kSamples = N;
  using attitude_type = Attitude;
  using velocity_type = Velocity;
  using position_type = Position;

  template <class T>
  static void step(NavState<T>& s, std::span<const Increment<T>, kSamples> in) {
    T dt = in[0].dt;
    for (int i = 1; i < N; ++i)
      dt += in[i].dt;

    const LocalEarth<T> e_prev = local_earth(s.lat, s.h, s.v_n);
    const auto vel =
        Velocity::update(s, in, dt, e_prev, [&](const Vec3<T>& v_b) { return Attitude::to_nav(s, v_b); });
    const LocalEarth<T>& e_zeta = Attitude::kZeta == Epoch::previous ? e_prev : vel.mid;
    Attitude::update(s, in, e_zeta.w_in_n() * dt);
    const position::Geodetic<T> p = Position::update(s, vel.v_n, dt, e_prev, vel.mid);

    s.push_history(in[N - 1].dtheta, in[N - 1].dvel, s.v_n, dt);
    s.v_n = vel.v_n;
    s.lat = p.lat;
    s.lon = p.lon;
    s.h = p.h;
  }
};

}  // namespace strapbench
