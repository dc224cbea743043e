// Writing a reference run: DIR/imu.txt, DIR/truth.txt (io's writers; imu.npy, truth.npy as NumPy's
// format), DIR/truth_ecef.txt (always text) and DIR/meta.json, each atomically.
#pragma once

#include <string>

#include "strapbench/io/file_format.hpp"
#include "strapbench/io/gps_time.hpp"
#include "strapbench/io/imu_file.hpp"
#include "strapbench/io/json.hpp"
#include "strapbench/reference/catalogue.hpp"
#include "strapbench/reference/generator.hpp"

namespace strapbench::reference {

/// The metadata of a run as JSON: motion, parameters (SI and as shown), rate, duration, quadrature, Earth
/// model, tool version; `extra_members` (an object) inserted before "tool". io::json_text(meta, 2) writes it.
io::Json meta_json(const MotionInfo& motion, const ParamValues& params, const GenerateOptions& opt,
                   const ReferenceData& data, const io::Json& extra_members = io::Json::object(),
                   io::FileFormat format = io::FileFormat::text, const io::GpsTime& gps_start = {});

/// truth_ecef.txt's text: a '#' header naming the 11 columns, then one row per epoch (t, r_e, v_e, q_be) in
/// io's number format (the shortest text that reads back to the same double: ≤ 17 significant digits).
std::string truth_ecef_text(const std::vector<EcefRecord>& records);

/// Files written beside the exact ones (e.g. the increments through an IMU error model) and what
/// meta.json says of them: `json`, an object whose members are inserted before "tool".
struct ExtraOutput {
  std::string file;  ///< name inside the directory, without its extension (the run's format gives it)
  std::vector<io::ImuRecord> imu;
  io::Json json = io::Json::object();
};

/// Creates `dir` if needed and writes the four files (and `extra`, if given), as text or .npy, or with
/// kf_gins the truth as truth.nav in KF-GINS' 11 columns (its times from `gps_start`, the GPS time of
/// t = 0; the IMU files stay text); meta.json last, so that its presence means the run is complete.
void write_reference(const std::string& dir, const MotionInfo& motion, const ParamValues& params,
                     const GenerateOptions& opt, const ReferenceData& data,
                     const ExtraOutput* extra = nullptr, io::FileFormat format = io::FileFormat::text,
                     const io::GpsTime& gps_start = {});

}  // namespace strapbench::reference
