#include "strapbench/reference/output.hpp"

#include <filesystem>

#include "strapbench/earth/wgs84.hpp"
#include "strapbench/io/error.hpp"
#include "strapbench/io/json.hpp"
#include "strapbench/io/nav_file.hpp"
#include "strapbench/io/number_text.hpp"
#include "strapbench/io/text_table.hpp"

#ifndef STRAPBENCH_VERSION
#define STRAPBENCH_VERSION "unknown"
#endif

namespace strapbench::reference {

namespace {
constexpr char kTruthEcefFile[] = "truth_ecef.txt";
constexpr const char* kTruthEcefHeader =
    "# time[s] x y z [m] v_x v_y v_z [m/s] (ECEF, WGS84; velocity relative to the Earth) q_be w x y z (body "
    "FRD "
    "to ECEF)\n";
}  // namespace

std::string truth_ecef_text(const std::vector<EcefRecord>& records) {
  return io::format_table(kTruthEcefHeader, reinterpret_cast<const double*>(records.data()), records.size(),
                          11);
}

io::Json meta_json(const MotionInfo& motion, const ParamValues& params, const GenerateOptions& opt,
                   const ReferenceData& data, const io::Json& extra_members, io::FileFormat format,
                   const io::GpsTime& gps_start) {
  io::Json parameters = io::Json::object();
  for (const auto& spec : motion.params) {
    const double v = params.get(spec.name);
    parameters[spec.name] = {{"si", v}, {"value", format_param(spec, v)}};
  }
  io::Json j = {
      {"motion", motion.name},
      {"physics", motion.physics},
      {"parameters", parameters},
      {"rate_hz", opt.rate},
      {"duration_s", opt.duration},
      {"t0_s", opt.t0},
      {"samples", data.imu.size()},
      {"quadrature",
       {{"rule", "Gauss-Legendre"}, {"nodes", data.rule.nodes}, {"subintervals", data.rule.subintervals}}}};
  const auto& gravity = wgs84::gravity_model_info(wgs84::gravity_model());
  j["earth_model"] = {{"ellipsoid", "WGS84"},    {"a_m", wgs84::kA},
                      {"f", wgs84::kF},          {"omega_e_rad_s", wgs84::kOmegaE},
                      {"gravity", gravity.name}, {"gravity_source", gravity.source}};
  j["files"] = {{"imu", "imu" + std::string(io::extension(format))},
                {"truth", "truth" + std::string(io::nav_extension(format))},
                {"truth_ecef", kTruthEcefFile}};
  const std::string header(kTruthEcefHeader);
  j["truth_ecef_columns"] = header.substr(2, header.size() - 3);  // no "# ", no \n
  if (format == io::FileFormat::kf_gins)  // the GPS time of t = 0 in truth.nav's week, seconds of week
    j["gps_start"] = {{"week", gps_start.week}, {"sow", gps_start.sow}};
  j.update(extra_members);
  j["tool"] = std::string("strapbench ") + STRAPBENCH_VERSION;
  return j;
}

void write_reference(const std::string& dir, const MotionInfo& motion, const ParamValues& params,
                     const GenerateOptions& opt, const ReferenceData& data, const ExtraOutput* extra,
                     io::FileFormat format, const io::GpsTime& gps_start) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir))
    throw io::InputError("--out: cannot create directory '" + dir + "'" + (ec ? ": " + ec.message() : ""));
  const std::filesystem::path d(dir);
  const std::string ext = io::extension(format);
  io::write_imu_file((d / ("imu" + ext)).string(), data.imu);
  io::write_nav_file((d / ("truth" + std::string(io::nav_extension(format)))).string(), data.truth, format,
                     io::GpsClock(gps_start));
  io::write_file_atomic((d / kTruthEcefFile).string(), truth_ecef_text(data.truth_ecef));
  if (extra)
    io::write_imu_file((d / (extra->file + ext)).string(), extra->imu);
  io::write_json(
      (d / "meta.json").string(),
      meta_json(motion, params, opt, data, extra ? extra->json : io::Json::object(), format, gps_start), 2);
}

}  // namespace strapbench::reference
