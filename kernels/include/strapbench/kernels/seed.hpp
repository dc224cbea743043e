// Kernel `seed`: the strapdown step of the course notes, exactly as NOTES.md restates it (with its errata).
//   attitude: one-plus-previous coning, exact quaternion of ϕ, ζ at t_{k−1} (as the notes say);
//   velocity: rotation + one-plus-previous sculling, [I − ½ζ×] with ζ at the extrapolated mid-point,
//             gravity/Coriolis at the extrapolated mid-point;
//   position: mid-point update in the order h, φ, λ.
// Coning and sculling errors are fourth order in the sample interval; the Earth terms are second order.
#pragma once

#include <span>

#include "strapbench/attitude/coning.hpp"
#include "strapbench/attitude/quaternion_update.hpp"
#include "strapbench/kernels/kernel_info.hpp"
#include "strapbench/kernels/validity.hpp"
#include "strapbench/nav/extrapolate.hpp"
#include "strapbench/nav/increment.hpp"
#include "strapbench/nav/state.hpp"
#include "strapbench/position/midpoint.hpp"
#include "strapbench/velocity/navigation_frame.hpp"
#include "strapbench/velocity/sculling.hpp"

namespace strapbench {

struct SeedKernel {
  static constexpr int kSamples = 1;  ///< raw IMU samples consumed per navigation update
  static constexpr KernelInfo kInfo{
      .name = "seed",
      .description =
          "the course notes' step: 1+prev coning & sculling, mid-point gravity/Coriolis, mid-point position",
      .source = "NOTES.md sections 4-6 (course notes on strapdown INS, with errata)",
      .coning_order = 4,
      .sculling_order = 4,
      .samples = kSamples,
      .max_phi = validity::kRotationHalf};

  template <class T>
  static void step(NavState<T>& s, std::span<const Increment<T>, kSamples> in) {
    const Increment<T>& m = in[0];
    const T dt = m.dt;

    // Earth terms at t_{k−1} (attitude's ζ, as in the notes) and at the extrapolated t_{k−1/2}.
    const LocalEarth<T> e_prev = local_earth(s.lat, s.h, s.v_n);
    const T ratio = half_interval_ratio(dt, s.dt_prev);
    const T lat_mid = extrapolate_mid(s.lat_prev, s.lat, ratio);
    const T h_mid = extrapolate_mid(s.h_prev, s.h, ratio);
    const Vec3<T> v_mid = extrapolate_mid(s.v_n_prev, s.v_n, ratio);
    const LocalEarth<T> e_mid = local_earth(lat_mid, h_mid, v_mid);

    // Velocity first: it needs C_bn at t_{k−1}.
    const Vec3<T> dvel_b = sculling::one_plus_previous(s.dtheta_prev, s.dvel_prev, m.dtheta, m.dvel);
    const Vec3<T> zeta_mid = e_mid.w_in_n() * dt;
    const Vec3<T> dvel_f = velocity::rotate_to_current_n(rotate(s.q_bn, dvel_b), zeta_mid);
    const Vec3<T> v_new = s.v_n + dvel_f + velocity::gravity_coriolis(e_mid, v_mid, dt);

    const Vec3<T> phi = coning::one_plus_previous(s.dtheta_prev, m.dtheta);
    const Quat<T> q_new = attitude::quaternion_exact(s.q_bn, phi, e_prev.w_in_n() * dt);

    const auto p = position::midpoint<T>({s.lat, s.lon, s.h}, s.v_n, v_new, dt, e_mid.radii.R_M);

    s.push_history(m.dtheta, m.dvel, s.v_n, dt);
    s.q_bn = q_new;
    s.v_n = v_new;
    s.lat = p.lat;
    s.lon = p.lon;
    s.h = p.h;
  }
};

}  // namespace strapbench
