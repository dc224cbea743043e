// The motions by name: their documentation, parameters and a factory. One entry per motion (catalogue.cpp).
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "strapbench/reference/params.hpp"
#include "strapbench/reference/trajectory.hpp"

namespace strapbench::reference {

struct MotionInfo {
  std::string name;
  std::string physics;      ///< one line
  double default_duration;  ///< [s]
  std::vector<ParamSpec> params;
  std::function<std::unique_ptr<Trajectory>(const ParamValues&)> make;
};

const std::vector<MotionInfo>& motions();
/// nullptr if unknown.
const MotionInfo* find_motion(const std::string& name);
/// Throws io::InputError for an unknown motion or parameter (`params`: "name=value,...").
std::unique_ptr<Trajectory> make_motion(const std::string& name, const std::string& params,
                                        ParamValues* resolved);

}  // namespace strapbench::reference
