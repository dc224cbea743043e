// The IMU error model of NOTES.md §3, applied to increments, over the lane type.
//
//   gyro           ω̃ = ω + b_ω + S_ω·ω + N_ω·ω + ε_ω
//   accelerometer  f̃ = f + b_f + S_1·f + S_2·f² + N·f + δg + ε_f      (f² element-wise)
//
// On the increments of one sample (Δθ = ∫ω dt, Δv = ∫f dt over an interval Δt), per vehicle:
//   Δθ̃ = Δθ + M_ω Δθ + (b_ω + β_ω) Δt + σ_ARW √Δt n,      M_ω = S_ω + N_ω  (diagonal + off-diagonal)
//   Δṽ = Δv + M_f Δv + S_2 (Δv ⊙ Δv)/Δt + (b_f + β_f + δg) Δt + σ_VRW √Δt n
// - b: turn-on bias, a random constant drawn per vehicle; β: bias instability, a first-order Gauss–Markov
//   process, updated every kGaussMarkovEvery samples with its exact discretization over that span T,
//   β ← e^{−T/τ} β + σ_β √(1 − e^{−2T/τ}) n, and held in between (T = 8Δt: 0.08 s at 100 Hz against τ of
//   minutes; one draw per 8 samples instead of per sample halves the generator's work).
// - white noise ε as angle / velocity random walk: the increment's noise has variance N²Δt, so the
//   integrated error's statistics do not depend on the sample rate.
// - S_2 f² over the interval with f taken as its mean Δv/Δt (exact for constant f).
// - δg: a constant per vehicle in body axes (a gravity anomaly for a vehicle that does not turn; presets: 0).
// - quantization: Δθ and Δv rounded to whole LSBs with the residual carried to the next sample, so the
//   sum of the output increments never lags the sum of the input by more than an LSB.
// All random numbers from Philox keyed (seed, vehicle, sample) (philox.hpp): vehicle i's errors are the
// same in any pack, lane, order, N and thread count. The sample interval is the same for every vehicle
// (`ImuErrorCoefficients` are built once per rate).
#pragma once

#include <cmath>
#include <cstdint>

#include "strapbench/lane/mat3.hpp"
#include "strapbench/nav/increment.hpp"
#include "strapbench/sensors/normal.hpp"

namespace strapbench::sensors {

/// The parameters of one IMU grade, in the units of data sheets; every random quantity is a 1σ per axis.
struct ImuErrorSpec {
  double gyro_bias_deg_h = 0;              ///< turn-on bias b_ω [deg/h]
  double gyro_bias_instability_deg_h = 0;  ///< Gauss–Markov σ_β of the gyro bias [deg/h]
  double gyro_bias_tau_s = 0;              ///< its correlation time τ [s] (0: no bias instability)
  double gyro_arw_deg_rt_h = 0;            ///< angle random walk [deg/√h]
  double gyro_scale_ppm = 0;               ///< scale-factor error, diagonal of S_ω [ppm]
  double gyro_misalign_arcsec = 0;         ///< cross-coupling, each off-diagonal element of N_ω [arcsec]
  double accel_bias_ug = 0;                ///< turn-on bias b_f [µg]
  double accel_bias_instability_ug = 0;    ///< Gauss–Markov σ_β of the accelerometer bias [µg]
  double accel_bias_tau_s = 0;             ///< its correlation time [s]
  double accel_vrw_ug_rt_hz = 0;           ///< velocity random walk [µg/√Hz]
  double accel_scale_ppm = 0;              ///< linear scale-factor error S_1 [ppm]
  double accel_nonlinearity_ug_g2 = 0;     ///< second-order scale factor S_2 [µg/g²]
  double accel_misalign_arcsec = 0;        ///< cross-coupling N [arcsec]
  double gravity_anomaly_ug = 0;           ///< δg, constant in body axes [µg]
  double dtheta_lsb_urad = 0;              ///< quantum of Δθ [µrad] (0: not quantized)
  double dvel_lsb_mm_s = 0;                ///< quantum of Δv [mm/s] (0: not quantized)
};

/// The same in SI (rad, s, m): what the model and the error-state model use.
struct ImuErrorSi {
  double gyro_bias, gyro_gm_sigma, gyro_gm_tau, gyro_arw, gyro_scale,
      gyro_misalign;  ///< rad/s, rad/s, s, rad/√s, -, rad
  double accel_bias, accel_gm_sigma, accel_gm_tau, accel_vrw, accel_scale, accel_nonlin,
      accel_misalign;                            ///< m/s², m/s², s, m/s/√s, -, s²/m, rad
  double gravity_anomaly, dtheta_lsb, dvel_lsb;  ///< m/s², rad, m/s
};

/// Standard gravity for µg and g: 9.80665 m/s² (CGPM 1901).
inline constexpr double kStandardGravity = 9.80665;

inline ImuErrorSi to_si(const ImuErrorSpec& p) {
  constexpr double deg = 3.141592653589793 / 180.0, arcsec = deg / 3600.0, ug = 1e-6 * kStandardGravity;
  return {p.gyro_bias_deg_h * deg / 3600.0,
          p.gyro_bias_instability_deg_h * deg / 3600.0,
          p.gyro_bias_tau_s,
          p.gyro_arw_deg_rt_h * deg / 60.0,  // deg/√h = (π/180) rad / √(3600 s)
          p.gyro_scale_ppm * 1e-6,
          p.gyro_misalign_arcsec * arcsec,
          p.accel_bias_ug * ug,
          p.accel_bias_instability_ug * ug,
          p.accel_bias_tau_s,
          p.accel_vrw_ug_rt_hz * ug,  // µg/√Hz = µg·√s: (m/s²)·√s = m/s/√s
          p.accel_scale_ppm * 1e-6,
          p.accel_nonlinearity_ug_g2 * ug / (kStandardGravity * kStandardGravity),
          p.accel_misalign_arcsec * arcsec,
          p.gravity_anomaly_ug * ug,
          p.dtheta_lsb_urad * 1e-6,
          p.dvel_lsb_mm_s * 1e-3};
}

/// Samples per Gauss–Markov update (the process is held in between).
inline constexpr std::uint32_t kGaussMarkovEvery = 8;

/// What the model needs per sample interval Δt, computed once per rate (scalar: the same for every lane).
struct ImuErrorCoefficients {
  ImuErrorSi si;
  double dt;                          ///< [s]
  double arw_sigma, vrw_sigma;        ///< N √Δt [rad], [m/s]
  double gyro_gm_phi, gyro_gm_drive;  ///< e^{−T/τ}, σ √(1 − e^{−2T/τ}), T = kGaussMarkovEvery·Δt
  double accel_gm_phi, accel_gm_drive;
  bool gauss_markov;  ///< any bias instability at all (otherwise its draws are skipped, for every lane)
  bool white_noise;   ///< any ARW or VRW at all (likewise)

  ImuErrorCoefficients(const ImuErrorSpec& spec, double dt_s) : si(to_si(spec)), dt(dt_s) {
    arw_sigma = si.gyro_arw * std::sqrt(dt);
    vrw_sigma = si.accel_vrw * std::sqrt(dt);
    // e^{−x} in long double (x87, no per-CPU variants), rounded once: the same on every machine.
    const auto gm = [&](double sigma, double tau, double& phi, double& drive) {
      if (!(tau > 0.0) || !(sigma > 0.0)) {
        phi = 0.0, drive = 0.0;
        return;
      }
      const long double e = std::exp(-static_cast<long double>(dt) * kGaussMarkovEvery / tau);
      phi = double(e);
      drive = double(sigma * std::sqrt(1.0L - e * e));
    };
    gm(si.gyro_gm_sigma, si.gyro_gm_tau, gyro_gm_phi, gyro_gm_drive);
    gm(si.accel_gm_sigma, si.accel_gm_tau, accel_gm_phi, accel_gm_drive);
    gauss_markov = gyro_gm_drive > 0.0 || accel_gm_drive > 0.0;
    white_noise = arw_sigma > 0.0 || vrw_sigma > 0.0;
  }
};

/// One vehicle's sensor errors per lane: the constants drawn at the start, and the processes' states.
template <class T>
struct ImuErrorState {
  Vec3<T> b_g;         ///< gyro turn-on bias [rad/s]
  Vec3<T> b_a;         ///< accelerometer turn-on bias [m/s²]
  Mat3<T> M_g;         ///< S_ω + N_ω [-]
  Mat3<T> M_a;         ///< S_1 + N [-]
  Vec3<T> s2_a;        ///< S_2 [s²/m]
  Vec3<T> dg_b;        ///< δg in body axes [m/s²]
  Vec3<T> gm_g;        ///< gyro Gauss–Markov bias β_ω [rad/s]
  Vec3<T> gm_a;        ///< accelerometer Gauss–Markov bias β_f [m/s²]
  Vec3<T> res_dtheta;  ///< quantization residual carried to the next sample [rad]
  Vec3<T> res_dvel;    ///< [m/s]

  template <class F>
  void for_each_field(F&& f) {
    for (Vec3<T>* v : {&b_g, &b_a})
      f(v->x), f(v->y), f(v->z);
    for (Mat3<T>* m : {&M_g, &M_a})
      for (auto& row : m->m)
        for (T& c : row)
          f(c);
    for (Vec3<T>* v : {&s2_a, &dg_b, &gm_g, &gm_a, &res_dtheta, &res_dvel})
      f(v->x), f(v->y), f(v->z);
  }
  static constexpr int kFields = 48;
};

/// Philox counters: per-sample draws use sample = k (the sample's index from 0), the constants drawn once
/// use this reserved sample number.
inline constexpr std::uint32_t kConstantsSample = 0xFFFFFFFFu;

/// Draws one vehicle's constants per lane (vehicle = its index, per lane) and starts its Gauss–Markov
/// biases in their stationary distribution; residuals zero.
template <class T>
inline ImuErrorState<T> draw_imu_errors(const ImuErrorSi& si, std::uint64_t seed,
                                        const IntLanesOf<T>& vehicle) {
  std::array<T, 36> z;
  for (std::uint32_t b = 0; b < 9; ++b) {
    const auto w = normals4<T>(seed, kConstantsSample, b, vehicle);
    for (int i = 0; i < 4; ++i)
      z[4 * b + i] = w[i];
  }
  const auto vec = [&](int at, double s) {
    return Vec3<T>{T(s) * z[at], T(s) * z[at + 1], T(s) * z[at + 2]};
  };
  // M = diag(scale) + off-diagonal cross-coupling.
  const auto mat = [&](int at, double scale, double cross) {
    Mat3<T> m;
    int k = at + 3;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c)
        m.m[r][c] = r == c ? T(scale) * z[at + r] : T(cross) * z[k++];
    return m;
  };
  ImuErrorState<T> e;
  e.b_g = vec(0, si.gyro_bias);
  e.b_a = vec(3, si.accel_bias);
  e.M_g = mat(6, si.gyro_scale, si.gyro_misalign);     // z[6..14]
  e.M_a = mat(15, si.accel_scale, si.accel_misalign);  // z[15..23]
  e.s2_a = vec(24, si.accel_nonlin);
  e.dg_b = vec(27, si.gravity_anomaly);
  e.gm_g = vec(30, si.gyro_gm_tau > 0.0 ? si.gyro_gm_sigma : 0.0);
  e.gm_a = vec(33, si.accel_gm_tau > 0.0 ? si.accel_gm_sigma : 0.0);
  e.res_dtheta = Vec3<T>::zero();
  e.res_dvel = Vec3<T>::zero();
  return e;
}

namespace detail {
/// x rounded to a whole multiple of q (round half to even), |x/q| < 2^51: by adding and removing 1.5·2^52.
template <class T>
inline T round_to_quantum(const T& x, double q) {
  const T n = (x * T(1.0 / q) + T(6755399441055744.0)) - T(6755399441055744.0);
  return n * T(q);
}
}  // namespace detail

/// The six white-noise normals of sample k (gyro x, y, z, accelerometer x, y, z), one vehicle per lane.
/// Block (k, stream 0) gives four; block (k with its last bit cleared, stream 1) gives four for the two
/// samples of a pair, the even sample's first two, the odd one's last two, so that a loop over pairs of
/// samples
/// (`corrupt_pair`) transforms three blocks per two samples instead of four. The values are a function of
/// (seed, vehicle, k) only, whichever of the two computes them.
template <class T>
struct WhiteNoise {
  std::array<T, 6> n;
};
template <class T>
inline WhiteNoise<T> white_noise_of(const std::array<T, 4>& own, const std::array<T, 4>& shared, bool odd) {
  const int at = odd ? 2 : 0;
  return {{own[0], own[1], own[2], own[3], shared[std::size_t(at)], shared[std::size_t(at) + 1]}};
}

namespace detail {
/// Sample k's errors on the exact increment, with its white-noise normals given; advances e's processes.
template <class T>
inline Increment<T> apply_errors(const Increment<T>& exact, ImuErrorState<T>& e,
                                 const ImuErrorCoefficients& c, const WhiteNoise<T>& w, std::uint64_t seed,
                                 std::uint32_t k, const IntLanesOf<T>& vehicle) {
  const T dt(c.dt);
  Increment<T> out;
  const Vec3<T> rate_bias = e.b_g + e.gm_g;
  out.dtheta = exact.dtheta + e.M_g * exact.dtheta +
               mul_add(dt, rate_bias, T(c.arw_sigma) * Vec3<T>{w.n[0], w.n[1], w.n[2]});
  const Vec3<T> dv = exact.dvel;
  const Vec3<T> dv2{dv.x * dv.x, dv.y * dv.y, dv.z * dv.z};
  const T inv_dt(1.0 / c.dt);
  const Vec3<T> nonlin{e.s2_a.x * dv2.x * inv_dt, e.s2_a.y * dv2.y * inv_dt, e.s2_a.z * dv2.z * inv_dt};
  const Vec3<T> force_bias = e.b_a + e.gm_a + e.dg_b;
  out.dvel =
      dv + e.M_a * dv + nonlin + mul_add(dt, force_bias, T(c.vrw_sigma) * Vec3<T>{w.n[3], w.n[4], w.n[5]});
  out.dt = exact.dt;
  // The Gauss–Markov update on every kGaussMarkovEvery-th sample: six normals from blocks (k, 2) and (k, 3).
  // Whether it runs depends on the grade and the sample number only: the same for every lane.
  if (c.gauss_markov && k % kGaussMarkovEvery == 0) {
    const auto g0 = normals4<T>(seed, k, 2, vehicle), g1 = normals4<T>(seed, k, 3, vehicle);
    e.gm_g = mul_add(T(c.gyro_gm_phi), e.gm_g, T(c.gyro_gm_drive) * Vec3<T>{g0[0], g0[1], g0[2]});
    e.gm_a = mul_add(T(c.accel_gm_phi), e.gm_a, T(c.accel_gm_drive) * Vec3<T>{g0[3], g1[0], g1[1]});
  }
  if (c.si.dtheta_lsb > 0.0) {
    const Vec3<T> want = out.dtheta + e.res_dtheta;
    out.dtheta = {round_to_quantum(want.x, c.si.dtheta_lsb), round_to_quantum(want.y, c.si.dtheta_lsb),
                  round_to_quantum(want.z, c.si.dtheta_lsb)};
    e.res_dtheta = want - out.dtheta;
  }
  if (c.si.dvel_lsb > 0.0) {
    const Vec3<T> want = out.dvel + e.res_dvel;
    out.dvel = {round_to_quantum(want.x, c.si.dvel_lsb), round_to_quantum(want.y, c.si.dvel_lsb),
                round_to_quantum(want.z, c.si.dvel_lsb)};
    e.res_dvel = want - out.dvel;
  }
  return out;
}
}  // namespace detail

/// Sample k of one vehicle per lane: the exact increment in, the corrupted one out; advances e's processes.
template <class T>
inline Increment<T> corrupt(const Increment<T>& exact, ImuErrorState<T>& e, const ImuErrorCoefficients& c,
                            std::uint64_t seed, std::uint32_t k, const IntLanesOf<T>& vehicle) {
  WhiteNoise<T> w{};
  if (c.white_noise)  // the grade: the same for every lane
    w = white_noise_of<T>(normals4<T>(seed, k, 0, vehicle), normals4<T>(seed, k & ~1u, 1, vehicle),
                          (k & 1u) != 0);
  return detail::apply_errors(exact, e, c, w, seed, k, vehicle);
}

/// Samples k and k + 1 (k even): the same as two calls of `corrupt`, with the pair's shared block transformed
/// once.
template <class T>
inline std::array<Increment<T>, 2> corrupt_pair(const Increment<T>& exact0, const Increment<T>& exact1,
                                                ImuErrorState<T>& e, const ImuErrorCoefficients& c,
                                                std::uint64_t seed, std::uint32_t k,
                                                const IntLanesOf<T>& vehicle) {
  WhiteNoise<T> w0{}, w1{};
  if (c.white_noise) {
    const auto shared = normals4<T>(seed, k, 1, vehicle);
    w0 = white_noise_of<T>(normals4<T>(seed, k, 0, vehicle), shared, false);
    w1 = white_noise_of<T>(normals4<T>(seed, k + 1, 0, vehicle), shared, true);
  }
  const Increment<T> out0 = detail::apply_errors(exact0, e, c, w0, seed, k, vehicle);
  return {out0, detail::apply_errors(exact1, e, c, w1, seed, k + 1, vehicle)};
}

}  // namespace strapbench::sensors
