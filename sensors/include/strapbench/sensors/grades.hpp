// IMU grades: the presets (consumer MEMS ... navigation), parameter files, and their JSON.
#pragma once

#include <string>
#include <vector>

#include "strapbench/io/json_fwd.hpp"
#include "strapbench/sensors/imu_error.hpp"

namespace strapbench::sensors {

struct ImuGrade {
  std::string name;          ///< preset name, or the file's path
  std::string device_class;  ///< the class of device the numbers are modelled on
  ImuErrorSpec spec;
};

/// consumer-mems, industrial-mems, tactical, navigation (and `ideal`, every error zero).
const std::vector<ImuGrade>& imu_grades();
/// nullptr if unknown.
const ImuGrade* find_imu_grade(const std::string& name);

/// A preset name, or a parameter file: lines `name = value` with the ImuErrorSpec field names (units in
/// the names: deg/h, deg/√h, ppm, µg, µg/g², µg/√Hz, arcsec, µrad, mm/s), `#` comments, and optionally a
/// first line `base = PRESET` to start from a preset instead of zero. Throws io::InputError naming
/// file:line (or the option `what`).
ImuGrade load_imu_grade(const std::string& name_or_file, const std::string& what = "--imu-errors");

/// Name, device_class, then every field as `"name": value`: a JSON object (io::json_text writes it).
io::Json imu_grade_json(const ImuGrade& g);

/// The fields by name, for files and JSON (one list, so the two cannot disagree).
struct SpecField {
  const char* name;
  double ImuErrorSpec::*member;
};
const std::vector<SpecField>& spec_fields();

}  // namespace strapbench::sensors
