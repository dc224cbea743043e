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

#include <array>
#include <cassert>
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
  // M = diag(scale) + off-diagonal cross-coupling. The scale factors are rounded to the grid of 1 + S (a
  // change of at most 2^-53, ~1e-12 of a tactical S), so that I + M holds them exactly (`ErrorTerms`).
  const auto mat = [&](int at, double scale, double cross) {
    Mat3<T> m;
    int k = at + 3;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c)
        m.m[r][c] = r == c ? (T(1.0) + T(scale) * z[at + r]) - T(1.0) : T(cross) * z[k++];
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
/// samples of a pair, the even sample's first two, the odd one's last two, so that a run of samples
/// transforms three blocks per two samples instead of four (`NoiseChunk`). The values are a function of
/// (seed, vehicle, k) only, whichever pairing computes them.
template <class T>
struct WhiteNoise {
  std::array<T, 6> n;
};

/// Every normal that samples k0 … k0 + n − 1 (n ≤ MaxSamples) of one key's vehicles draw: the white noise
/// of each sample, in pairs where two samples share their block (an even sample and the next one in the
/// run), and the Gauss–Markov drive of the samples k ≡ 0 (mod kGaussMarkovEvery), blocks (k, 2) and
/// (k, 3). All the run's Philox blocks are computed first and then all their transforms: independent work
/// that the core overlaps, where drawing inside each sample's update waited on each block's long chain of
/// dependent rounds and transform. The same values as sample by sample (`corrupt`).
template <class T, std::size_t MaxSamples>
class NoiseChunk {
  using U = IntLanesOf<T>;

 public:
  void draw(const VehicleKey<U>& key, const ImuErrorCoefficients& c, std::uint32_t k0, std::size_t n) {
    assert(n <= MaxSamples && "draw: more samples than the chunk holds");
    k0_ = k0;
    white_ = c.white_noise;  // the grade: the same for every lane
    std::size_t b = 0;
    if (white_) {
      for (std::size_t j = 0; j < n;) {
        const std::uint32_t k = k0 + std::uint32_t(j);
        own_[j] = std::uint8_t(b);
        words_[b++] = key.block_low_words(k, 0);
        if (k % 2 == 0 && j + 1 < n) {
          own_[j + 1] = std::uint8_t(b);
          words_[b++] = key.block_low_words(k + 1, 0);
          shared_[j] = shared_[j + 1] = std::uint8_t(b);
          words_[b++] = key.block_low_words(k, 1);
          j += 2;
        } else {
          shared_[j] = std::uint8_t(b);
          words_[b++] = key.block_low_words(k & ~1u, 1);
          j += 1;
        }
      }
    }
    gm_first_ = b;
    if (c.gauss_markov)
      for (std::size_t j = first_gauss_markov(); j < n; j += kGaussMarkovEvery) {
        const std::uint32_t k = k0 + std::uint32_t(j);
        words_[b++] = key.block_low_words(k, 2);
        words_[b++] = key.block_low_words(k, 3);
      }
    for (std::size_t i = 0; i < b; ++i)
      normals_[i] = normals4<T>(words_[i]);
  }

  /// The sample number of the run's sample j.
  std::uint32_t sample(std::size_t j) const { return k0_ + std::uint32_t(j); }
  /// Sample j's white noise (zero for a grade without ARW and VRW).
  WhiteNoise<T> white(std::size_t j) const {
    if (!white_)
      return {{T(0.0), T(0.0), T(0.0), T(0.0), T(0.0), T(0.0)}};
    const std::array<T, 4>& own = normals_[own_[j]];
    const std::array<T, 4>& shared = normals_[shared_[j]];
    const std::size_t at = sample(j) % 2 == 0 ? 0 : 2;
    return {{own[0], own[1], own[2], own[3], shared[at], shared[at + 1]}};
  }
  /// The Gauss–Markov drive's blocks (k, 2) and (k, 3) of sample j, k = sample(j) ≡ 0 (mod
  /// kGaussMarkovEvery), of a grade with bias instability.
  std::array<std::array<T, 4>, 2> gauss_markov(std::size_t j) const {
    const std::size_t i = gm_first_ + 2 * ((j - first_gauss_markov()) / kGaussMarkovEvery);
    return {normals_[i], normals_[i + 1]};
  }

 private:
  std::size_t first_gauss_markov() const {
    return (kGaussMarkovEvery - k0_ % kGaussMarkovEvery) % kGaussMarkovEvery;
  }
  // Pairs take three blocks per two samples; a run has at most two unpaired samples (its first, odd, and its
  // last), two blocks each; the Gauss–Markov updates two blocks each.
  static constexpr std::size_t kMaxBlocks =
      3 * (MaxSamples / 2) + 4 + 2 * (MaxSamples / kGaussMarkovEvery + 1);
  static_assert(kMaxBlocks < 256, "block indices are stored as uint8_t");
  std::uint32_t k0_ = 0;
  bool white_ = false;
  std::size_t gm_first_ = 0;
  std::array<std::uint8_t, MaxSamples> own_{}, shared_{};
  std::array<PhiloxBlock<U>, kMaxBlocks> words_;
  std::array<std::array<T, 4>, kMaxBlocks> normals_;
};

/// One vehicle's deterministic error terms per lane in the form the per-sample update uses: I + M (exact:
/// the drawn scale factors lie on the grid of 1 + S, `draw_imu_errors`), S₂/Δt and the biases times Δt, a
/// function of its ImuErrorState and the coefficients only. They change only with the Gauss–Markov biases,
/// so a loop over samples computes them once and refreshes the biases after each update (`refresh_biases`).
template <class T>
struct ErrorTerms {
  Mat3<T> A_g;        ///< I + M_ω [-]
  Mat3<T> A_a;        ///< I + M_f [-]
  Vec3<T> s2_dt;      ///< S₂/Δt [s/m]
  Vec3<T> bias_dt_g;  ///< (b_ω + β_ω)Δt [rad]
  Vec3<T> bias_dt_a;  ///< (b_f + β_f + δg)Δt [m/s]
};
template <class T>
inline void refresh_biases(ErrorTerms<T>& t, const ImuErrorState<T>& e, const ImuErrorCoefficients& c) {
  const T dt(c.dt);
  t.bias_dt_g = dt * (e.b_g + e.gm_g);
  t.bias_dt_a = dt * (e.b_a + e.gm_a + e.dg_b);
}
template <class T>
inline ErrorTerms<T> error_terms(const ImuErrorState<T>& e, const ImuErrorCoefficients& c) {
  ErrorTerms<T> t;
  t.A_g = e.M_g;
  t.A_a = e.M_a;
  for (int i = 0; i < 3; ++i) {
    t.A_g.m[i][i] = T(1.0) + e.M_g.m[i][i];  // exact
    t.A_a.m[i][i] = T(1.0) + e.M_a.m[i][i];
  }
  t.s2_dt = e.s2_a * T(1.0 / c.dt);
  refresh_biases(t, e, c);
  return t;
}

namespace detail {
/// Row r of A·v + c, fused with the diagonal's product last: A_rr·v_r + (A_rs·v_s + (A_rt·v_t + c)).
template <class T>
inline T row_times_plus(const Mat3<T>& A, int r, const Vec3<T>& v, const T& c) {
  const T* x[3] = {&v.x, &v.y, &v.z};
  const int s = (r + 1) % 3, u = (r + 2) % 3;
  return mul_add(A.m[r][r], *x[r], mul_add(A.m[r][s], *x[s], mul_add(A.m[r][u], *x[u], c)));
}
}  // namespace detail

/// Sample j of `noise`'s run: the exact increment in, the corrupted one out, from e and its terms t; then e's
/// processes advanced (the quantization residuals; on every kGaussMarkovEvery-th sample the Gauss–Markov
/// biases, and t's biases with them). Per axis, fused from the right,
///   Δθ̃ = (I + M_ω)Δθ + ((b_ω + β_ω)Δt + σ_ARW√Δt·n),
///   Δṽ = (I + M_f)Δv + ((S₂/Δt·Δv)·Δv + ((b_f + β_f + δg)Δt + σ_VRW√Δt·n)):
/// the diagonal's product (1 + S)Δθ is exact inside its fused operation and the roundings before it are at
/// the error's magnitude, so each component is rounded once at the increment's (within ½ ulp of the exact
/// model value, up to ~1e-4 ulp).
template <class T, std::size_t M>
inline Increment<T> corrupt_sample(const Increment<T>& exact, ImuErrorState<T>& e, ErrorTerms<T>& t,
                                   const ImuErrorCoefficients& c, const NoiseChunk<T, M>& noise,
                                   std::size_t j) {
  const WhiteNoise<T> w = noise.white(j);
  const T arw(c.arw_sigma), vrw(c.vrw_sigma);
  const Vec3<T>& dth = exact.dtheta;
  const Vec3<T>& dv = exact.dvel;
  using detail::row_times_plus;
  Increment<T> out;
  out.dtheta = {row_times_plus(t.A_g, 0, dth, mul_add(arw, w.n[0], t.bias_dt_g.x)),
                row_times_plus(t.A_g, 1, dth, mul_add(arw, w.n[1], t.bias_dt_g.y)),
                row_times_plus(t.A_g, 2, dth, mul_add(arw, w.n[2], t.bias_dt_g.z))};
  out.dvel = {
      row_times_plus(t.A_a, 0, dv, mul_add(t.s2_dt.x * dv.x, dv.x, mul_add(vrw, w.n[3], t.bias_dt_a.x))),
      row_times_plus(t.A_a, 1, dv, mul_add(t.s2_dt.y * dv.y, dv.y, mul_add(vrw, w.n[4], t.bias_dt_a.y))),
      row_times_plus(t.A_a, 2, dv, mul_add(t.s2_dt.z * dv.z, dv.z, mul_add(vrw, w.n[5], t.bias_dt_a.z)))};
  out.dt = exact.dt;
  if (c.si.dtheta_lsb > 0.0) {
    const Vec3<T> want = out.dtheta + e.res_dtheta;
    out.dtheta = {detail::round_to_quantum(want.x, c.si.dtheta_lsb),
                  detail::round_to_quantum(want.y, c.si.dtheta_lsb),
                  detail::round_to_quantum(want.z, c.si.dtheta_lsb)};
    e.res_dtheta = want - out.dtheta;
  }
  if (c.si.dvel_lsb > 0.0) {
    const Vec3<T> want = out.dvel + e.res_dvel;
    out.dvel = {detail::round_to_quantum(want.x, c.si.dvel_lsb),
                detail::round_to_quantum(want.y, c.si.dvel_lsb),
                detail::round_to_quantum(want.z, c.si.dvel_lsb)};
    e.res_dvel = want - out.dvel;
  }
  // The Gauss–Markov update after the sample that used the held value. Whether it runs depends on the grade
  // and the sample number only: the same for every lane.
  if (c.gauss_markov && noise.sample(j) % kGaussMarkovEvery == 0) {
    const auto [g0, g1] = noise.gauss_markov(j);
    e.gm_g = mul_add(T(c.gyro_gm_phi), e.gm_g, T(c.gyro_gm_drive) * Vec3<T>{g0[0], g0[1], g0[2]});
    e.gm_a = mul_add(T(c.accel_gm_phi), e.gm_a, T(c.accel_gm_drive) * Vec3<T>{g0[3], g1[0], g1[1]});
    refresh_biases(t, e, c);
  }
  return out;
}

/// Sample k of one vehicle per lane: the exact increment in, the corrupted one out; advances e's processes.
/// (A loop over samples keeps one ErrorTerms and draws runs of samples with NoiseChunk instead: the same
/// values.)
template <class T>
inline Increment<T> corrupt(const Increment<T>& exact, ImuErrorState<T>& e, const ImuErrorCoefficients& c,
                            std::uint64_t seed, std::uint32_t k, const IntLanesOf<T>& vehicle) {
  NoiseChunk<T, 1> noise;
  noise.draw(VehicleKey<IntLanesOf<T>>(seed, vehicle), c, k, 1);
  ErrorTerms<T> t = error_terms(e, c);
  return corrupt_sample(exact, e, t, c, noise, 0);
}

}  // namespace strapbench::sensors
