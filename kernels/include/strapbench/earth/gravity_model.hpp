// Which normal-gravity model the Earth model uses: a process-wide choice, made once per run (`--gravity` on
// the commands that compute), before any kernel or reference generator runs, and read by both.
//
// Why process-wide and not a template parameter: every catalogue kernel and the reference generator would
// be instantiated once per model (3× the kernels' compile time and code) for a choice that is a
// convention of the user's other tool, not an algorithm. The branch on it is uniform across lanes (every
// lane of every pack takes the same model) and predicted; the default's arithmetic is unchanged to the bit.
#pragma once

#include <optional>
#include <string_view>

namespace strapbench::wgs84 {

enum class GravityModel {
  /// WGS84 normal gravity: Somigliana's closed form on the ellipsoid (NIMA TR8350.2, 3rd ed., eq. 4-1) with
  /// the standard's second-order expansion in height (eq. 4-3). The default.
  wgs84,
  /// The GRS80 series of Moritz (Bull. Géod. 54(3), 1980, "Geodetic Reference System 1980") cut after
  /// sin⁴φ, with linear-plus-quadratic height terms:
  /// γ = 9.7803267715 (1 + 0.0052790414 s² + 0.0000232718 s⁴) + (4.3977311e-9 s² − 3.0876910891e-6) h
  ///     + 7.211e-13 h²,  s = sin φ.
  /// Not KF-GINS's (kf_gins below): 1.55e-7 m/s² below it at 45° on the ellipsoid, 1.24e-6 at the poles.
  grs80_series,
  /// KF-GINS's normal gravity (i2Nav-WHU/KF-GINS, src/common/earth.h, Earth::gravity, commit a2bafb7):
  /// Moritz's GRS80 series to sin⁸φ and its own height terms,
  /// γ = 9.7803267715 (1 + 0.0052790414 s² + 0.0000232718 s⁴ + 0.0000001262 s⁶ + 0.0000000007 s⁸)
  ///     − (3.0877e-6 − 4.3e-9 s²) h + 0.72e-12 h²,  s = sin φ.
  kf_gins,
  /// Somigliana on the ellipsoid (eq. 4-1) times (1 − 2h/a): the first-order free-air reduction over a
  /// sphere of radius a, as pyins (earth.gravity) writes it.
  somigliana_free_air,
};

namespace detail {
// constinit: constant-initialized, so reading it costs a load, never an initialization guard.
inline constinit GravityModel g_gravity_model = GravityModel::wgs84;
}  // namespace detail

inline GravityModel gravity_model() {
  return detail::g_gravity_model;
}
/// Not while kernels or the reference generator run (the setting is read without synchronization).
inline void set_gravity_model(GravityModel m) {
  detail::g_gravity_model = m;
}

struct GravityModelInfo {
  GravityModel model;
  std::string_view name;    ///< the `--gravity` value
  std::string_view source;  ///< one line, for --help and meta.json
};
inline constexpr GravityModelInfo kGravityModels[] = {
    {GravityModel::wgs84, "wgs84",
     "WGS84 normal gravity, NIMA TR8350.2 eq. 4-1 x eq. 4-3 (second order in h), earth/wgs84.hpp"},
    {GravityModel::grs80_series, "grs80-series",
     "GRS80 series cut after sin^4 (Moritz 1980) with linear+quadratic height terms"},
    {GravityModel::kf_gins, "kf-gins",
     "KF-GINS earth.h (i2Nav-WHU/KF-GINS a2bafb7): GRS80 series to sin^8, -(3.0877e-6 - 4.3e-9 s^2) h + "
     "0.72e-12 h^2"},
    {GravityModel::somigliana_free_air, "somigliana-free-air",
     "Somigliana (TR8350.2 eq. 4-1) x (1 - 2h/a), as in pyins"},
};

inline std::optional<GravityModel> find_gravity_model(std::string_view name) {
  for (const auto& m : kGravityModels)
    if (m.name == name)
      return m.model;
  return std::nullopt;
}
inline const GravityModelInfo& gravity_model_info(GravityModel model) {
  for (const auto& m : kGravityModels)
    if (m.model == model)
      return m;
  return kGravityModels[0];
}

}  // namespace strapbench::wgs84
