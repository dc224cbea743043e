// A motion behind a virtual interface: the generator, the CLI and the tests handle any motion by name.
// One virtual call per evaluation is negligible next to the jets it runs.
#pragma once

#include <memory>

#include "strapbench/reference/kinematics.hpp"

namespace strapbench::reference {

class Trajectory {
 public:
  virtual ~Trajectory() = default;
  /// Exact state and sensor values at time t [s].
  virtual Kinematics at(Real t) const = 0;
  virtual Spectrum spectrum() const = 0;
};

template <class M>
class TrajectoryOf final : public Trajectory {
 public:
  explicit TrajectoryOf(M m) : m_(std::move(m)) {}
  Kinematics at(Real t) const override { return kinematics(m_, t); }
  Spectrum spectrum() const override { return m_.spectrum(); }
  const M& motion() const { return m_; }

 private:
  M m_;
};

template <class M>
std::unique_ptr<Trajectory> make_trajectory(M m) {
  return std::make_unique<TrajectoryOf<M>>(std::move(m));
}

}  // namespace strapbench::reference
