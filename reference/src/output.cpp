#include "strapbench/reference/output.hpp"

#include <cstdio>
#include <filesystem>

#include "strapbench/earth/wgs84.hpp"
#include "strapbench/io/error.hpp"
#include "strapbench/io/nav_file.hpp"
#include "strapbench/io/number_text.hpp"
#include "strapbench/io/text_table.hpp"

#ifndef STRAPBENCH_VERSION
#define STRAPBENCH_VERSION "unknown"
#endif

namespace strapbench::reference {

namespace {
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\')
      out += '\\';
    out += c;
  }
  return out + "\"";
}
std::string num(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}
constexpr const char* kTruthEcefFile = "truth_ecef.txt";
constexpr const char* kTruthEcefHeader =
    "# time[s] x y z [m] v_x v_y v_z [m/s] (ECEF, WGS84; velocity relative to the Earth) q_be w x y z (body "
    "FRD "
    "to ECEF)\n";
}  // namespace

std::string truth_ecef_text(const std::vector<EcefRecord>& records) {
  return io::format_table(kTruthEcefHeader, reinterpret_cast<const double*>(records.data()), records.size(),
                          11);
}

std::string meta_json(const MotionInfo& motion, const ParamValues& params, const GenerateOptions& opt,
                      const ReferenceData& data, const std::string& extra_member, io::FileFormat format,
                      const io::GpsTime& gps_start) {
  std::string j = "{\n";
  j += "  \"motion\": " + quoted(motion.name) + ",\n";
  j += "  \"physics\": " + quoted(motion.physics) + ",\n";
  j += "  \"parameters\": {";
  bool first = true;
  for (const auto& spec : motion.params) {
    const double v = params.get(spec.name);
    j += std::string(first ? "\n" : ",\n") + "    " + quoted(spec.name) + ": {\"si\": " + num(v) +
         ", \"value\": " + quoted(format_param(spec, v)) + "}";
    first = false;
  }
  j += "\n  },\n";
  j += "  \"rate_hz\": " + num(opt.rate) + ",\n";
  j += "  \"duration_s\": " + num(opt.duration) + ",\n";
  j += "  \"t0_s\": " + num(opt.t0) + ",\n";
  j += "  \"samples\": " + std::to_string(data.imu.size()) + ",\n";
  j += "  \"quadrature\": {\"rule\": \"Gauss-Legendre\", \"nodes\": " + std::to_string(data.rule.nodes) +
       ", \"subintervals\": " + std::to_string(data.rule.subintervals) + "},\n";
  const auto& gravity = wgs84::gravity_model_info(wgs84::gravity_model());
  j += "  \"earth_model\": {\"ellipsoid\": \"WGS84\", \"a_m\": " + num(wgs84::kA) +
       ", \"f\": " + num(wgs84::kF) + ", \"omega_e_rad_s\": " + num(wgs84::kOmegaE) +
       ", \"gravity\": " + quoted(std::string(gravity.name)) +
       ", \"gravity_source\": " + quoted(std::string(gravity.source)) + "},\n";
  const std::string ext = io::extension(format);
  j += "  \"files\": {\"imu\": \"imu" + ext + "\", \"truth\": \"truth" + io::nav_extension(format) +
       "\", \"truth_ecef\": \"" + std::string(kTruthEcefFile) + "\"},\n";
  const std::string header(kTruthEcefHeader);
  j += "  \"truth_ecef_columns\": " + quoted(header.substr(2, header.size() - 3)) + ",\n";  // no "# ", no \\n
  if (format == io::FileFormat::kf_gins)  // the GPS time of t = 0 in truth.nav's week, seconds of week
    j += "  \"gps_start\": {\"week\": " + std::to_string(gps_start.week) +
         ", \"sow\": " + num(gps_start.sow) + "},\n";
  if (!extra_member.empty())
    j += "  " + extra_member + ",\n";
  j += "  \"tool\": " + quoted(std::string("strapbench ") + STRAPBENCH_VERSION) + "\n";
  return j + "}\n";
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
  io::write_file_atomic((d / "meta.json").string(),
                        meta_json(motion, params, opt, data, extra ? extra->json : "", format, gps_start));
}

}  // namespace strapbench::reference
