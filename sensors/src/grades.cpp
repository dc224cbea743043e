#include "strapbench/sensors/grades.hpp"

#include <fstream>
#include <sstream>

#include "strapbench/io/error.hpp"
#include "strapbench/io/json.hpp"
#include "strapbench/io/text_table.hpp"

namespace strapbench::sensors {

const std::vector<SpecField>& spec_fields() {
  using S = ImuErrorSpec;
  static const std::vector<SpecField> f = {
      {"gyro_bias_deg_h", &S::gyro_bias_deg_h},
      {"gyro_bias_instability_deg_h", &S::gyro_bias_instability_deg_h},
      {"gyro_bias_tau_s", &S::gyro_bias_tau_s},
      {"gyro_arw_deg_rt_h", &S::gyro_arw_deg_rt_h},
      {"gyro_scale_ppm", &S::gyro_scale_ppm},
      {"gyro_misalign_arcsec", &S::gyro_misalign_arcsec},
      {"accel_bias_ug", &S::accel_bias_ug},
      {"accel_bias_instability_ug", &S::accel_bias_instability_ug},
      {"accel_bias_tau_s", &S::accel_bias_tau_s},
      {"accel_vrw_ug_rt_hz", &S::accel_vrw_ug_rt_hz},
      {"accel_scale_ppm", &S::accel_scale_ppm},
      {"accel_nonlinearity_ug_g2", &S::accel_nonlinearity_ug_g2},
      {"accel_misalign_arcsec", &S::accel_misalign_arcsec},
      {"gravity_anomaly_ug", &S::gravity_anomaly_ug},
      {"dtheta_lsb_urad", &S::dtheta_lsb_urad},
      {"dvel_lsb_mm_s", &S::dvel_lsb_mm_s},
  };
  return f;
}

const std::vector<ImuGrade>& imu_grades() {
  // Representative 1σ values of each class after factory calibration, not one data sheet's guarantees.
  static const std::vector<ImuGrade> g = {
      {"consumer-mems",
       "smartphone / wearable 6-axis MEMS (Bosch BMI160, InvenSense MPU-6500 class): 0.007 deg/s/rtHz gyro "
       "noise, 180 ug/rtHz accelerometer noise, percent-level scale factors",
       {.gyro_bias_deg_h = 360.0,
        .gyro_bias_instability_deg_h = 20.0,
        .gyro_bias_tau_s = 100.0,
        .gyro_arw_deg_rt_h = 0.42,
        .gyro_scale_ppm = 10000.0,
        .gyro_misalign_arcsec = 1800.0,
        .accel_bias_ug = 40000.0,
        .accel_bias_instability_ug = 200.0,
        .accel_bias_tau_s = 100.0,
        .accel_vrw_ug_rt_hz = 180.0,
        .accel_scale_ppm = 5000.0,
        .accel_nonlinearity_ug_g2 = 1000.0,
        .accel_misalign_arcsec = 1800.0}},
      {"industrial-mems",
       "industrial / automotive MEMS IMU (Analog Devices ADIS1646x, Xsens MTi-600 class): ~1 deg/h bias "
       "instability, 0.2 deg/rth ARW, 14 ug/rtHz",
       {.gyro_bias_deg_h = 10.0,
        .gyro_bias_instability_deg_h = 1.0,
        .gyro_bias_tau_s = 300.0,
        .gyro_arw_deg_rt_h = 0.2,
        .gyro_scale_ppm = 500.0,
        .gyro_misalign_arcsec = 100.0,
        .accel_bias_ug = 500.0,
        .accel_bias_instability_ug = 10.0,
        .accel_bias_tau_s = 300.0,
        .accel_vrw_ug_rt_hz = 14.0,
        .accel_scale_ppm = 500.0,
        .accel_nonlinearity_ug_g2 = 100.0,
        .accel_misalign_arcsec = 100.0}},
      {"tactical",
       "tactical-grade RLG/FOG IMU (Honeywell HG1700, KVH 1750 class): 1 deg/h bias, 0.125 deg/rth ARW, 1 mg "
       "accelerometer bias, 100-300 ppm scale factors",
       {.gyro_bias_deg_h = 1.0,
        .gyro_bias_instability_deg_h = 0.1,
        .gyro_bias_tau_s = 300.0,
        .gyro_arw_deg_rt_h = 0.125,
        .gyro_scale_ppm = 150.0,
        .gyro_misalign_arcsec = 50.0,
        .accel_bias_ug = 1000.0,
        .accel_bias_instability_ug = 50.0,
        .accel_bias_tau_s = 300.0,
        .accel_vrw_ug_rt_hz = 50.0,
        .accel_scale_ppm = 300.0,
        .accel_nonlinearity_ug_g2 = 20.0,
        .accel_misalign_arcsec = 50.0}},
      {"navigation",
       "navigation-grade RLG INS (Honeywell HG9900, iXblue/Safran nav-grade class): 0.003 deg/h bias, "
       "0.002 deg/rth ARW, 25 ug accelerometer bias, 5 ppm gyro scale factor",
       {.gyro_bias_deg_h = 0.003,
        .gyro_bias_instability_deg_h = 0.001,
        .gyro_bias_tau_s = 3600.0,
        .gyro_arw_deg_rt_h = 0.002,
        .gyro_scale_ppm = 5.0,
        .gyro_misalign_arcsec = 2.0,
        .accel_bias_ug = 25.0,
        .accel_bias_instability_ug = 5.0,
        .accel_bias_tau_s = 3600.0,
        .accel_vrw_ug_rt_hz = 5.0,
        .accel_scale_ppm = 100.0,
        .accel_nonlinearity_ug_g2 = 5.0,
        .accel_misalign_arcsec = 5.0}},
      {"ideal", "no sensor errors at all (the exact increments)", {}},
  };
  return g;
}

const ImuGrade* find_imu_grade(const std::string& name) {
  for (const auto& g : imu_grades())
    if (g.name == name)
      return &g;
  return nullptr;
}

ImuGrade load_imu_grade(const std::string& name_or_file, const std::string& what) {
  if (const ImuGrade* g = find_imu_grade(name_or_file))
    return *g;
  std::ifstream in(name_or_file);
  if (!in) {
    std::string names;
    for (const auto& g : imu_grades())
      names += (names.empty() ? "" : ", ") + g.name;
    throw io::InputError(what + ": '" + name_or_file + "' is neither a grade (" + names +
                         ") nor a readable parameter file");
  }
  ImuGrade g{name_or_file, "parameter file " + name_or_file, {}};
  std::string line;
  long no = 0;
  bool seen_field = false;
  while (std::getline(in, line)) {
    ++no;
    const auto hash = line.find('#');
    if (hash != std::string::npos)
      line.resize(hash);
    const auto eq = line.find('=');
    const auto trim = [](const std::string& s) {
      const auto a = s.find_first_not_of(" \t\r"), b = s.find_last_not_of(" \t\r");
      return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
    };
    if (trim(line).empty())
      continue;
    if (eq == std::string::npos)
      throw io::InputError(io::where(name_or_file, no, "expected `name = value`"));
    const std::string key = trim(line.substr(0, eq)), value = trim(line.substr(eq + 1));
    if (key == "base") {
      const ImuGrade* b = find_imu_grade(value);
      if (!b || seen_field)
        throw io::InputError(
            io::where(name_or_file, no,
                      b ? "`base` must come before the fields" : "unknown base grade '" + value + "'"));
      g.spec = b->spec;
      g.device_class = "parameter file " + name_or_file + " on " + b->name;
      continue;
    }
    bool found = false;
    for (const auto& f : spec_fields()) {
      if (key != f.name)
        continue;
      const double v = io::parse_finite(value, io::where(name_or_file, no, key));
      if (v < 0.0)
        throw io::InputError(io::where(name_or_file, no, key + ": must be >= 0 (a 1-sigma value)"));
      g.spec.*f.member = v;
      found = seen_field = true;
    }
    if (!found)
      throw io::InputError(io::where(name_or_file, no, "unknown parameter '" + key + "'"));
  }
  return g;
}

io::Json imu_grade_json(const ImuGrade& g) {
  io::Json j = {{"name", g.name}, {"device_class", g.device_class}};
  for (const auto& f : spec_fields())
    j[f.name] = g.spec.*f.member;
  return j;
}

}  // namespace strapbench::sensors
