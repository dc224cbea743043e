// Attitude algorithm: the DCM C_bn itself, C_bn(k) = C_{n(k−1)}^{n(k)} C_bn(k−1) C_{b(k)}^{b(k−1)}
// (Titterton & Weston, 2nd ed., 2004; Savage, JGCD 21(1), 1998), with the body matrix from
// the exponential policy E applied to the coning policy's ϕ, the navigation-frame matrix the exact Rodrigues
// matrix of −ζ (ζ ≈ 1e-6 rad per update: never worth truncating), and a re-orthonormalization every
// `Period` updates (0: never). q_bn is written from C_bn every update (Shepperd), for whoever reads it.
//
// The period is counted per lane in NavState::dcm_phase and applied by select, so the orthonormalization
// is computed every update whenever Period > 1: here the period is an accuracy parameter, not a saving.
#pragma once

#include <cstddef>
#include <span>

#include "strapbench/attitude/coning.hpp"
#include "strapbench/attitude/dcm_exponential.hpp"
#include "strapbench/convert/attitude.hpp"
#include "strapbench/nav/epoch.hpp"

namespace strapbench::attitude {

template <class Coning, class E = dcm::Rodrigues, int Period = 1, Epoch Z = Epoch::previous>
struct Dcm {
  static_assert(Period >= 0, "re-orthonormalization period in updates: 0 (never) or positive");
  static constexpr Epoch kZeta = Z;
  static constexpr int kConingOrder = Coning::kOrder;
  static constexpr int kPeriod = Period;

  template <class T>
  static Vec3<T> to_nav(const NavState<T>& s, const Vec3<T>& v_b) {
    return s.C_bn * v_b;
  }

  template <class T, std::size_t N>
  static void update(NavState<T>& s, std::span<const Increment<T>, N> in, const Vec3<T>& zeta) {
    const Vec3<T> phi = Coning::rotation_vector(s, in);
    Mat3<T> C = dcm::Rodrigues::matrix(-zeta) * (s.C_bn * E::matrix(phi));
    if constexpr (Period == 1) {
      C = dcm::orthonormalized(C);
    } else if constexpr (Period > 1) {
      const T phase = s.dcm_phase + T(1.0);
      const auto due = phase >= T(double(Period));
      C = select(due, dcm::orthonormalized(C), C);
      s.dcm_phase = select(due, T(0.0), phase);
    }
    s.C_bn = C;
    s.q_bn = normalized(quat_from_dcm(C));
  }
};

}  // namespace strapbench::attitude
