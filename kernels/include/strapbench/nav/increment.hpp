// One IMU sample as the kernels consume it: the increments over (t_{k−1}, t_k] and that interval's length.
#pragma once

#include "strapbench/lane/vec3.hpp"

namespace strapbench {

template <class T>
struct Increment {
  Vec3<T> dtheta;  ///< Δθ_k = ∫ ω_ib^b dt [rad], body axes forward-right-down
  Vec3<T> dvel;    ///< Δv_k = ∫ f^b dt [m/s]
  T dt;            ///< t_k − t_{k−1} [s], from the samples' own time tags

  /// Calls f(T&) on every lane value, in a fixed order (the batch engine's structure-of-arrays layout).
  template <class F>
  void for_each_field(F&& f) {
    f(dtheta.x), f(dtheta.y), f(dtheta.z), f(dvel.x), f(dvel.y), f(dvel.z), f(dt);
  }
  static constexpr int kFields = 7;
};

}  // namespace strapbench
