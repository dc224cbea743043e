// strapbench reference: exact reference trajectories (IMU increments and truth) of analytic motions.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "commands.hpp"
#include "memory.hpp"
#include "options.hpp"
#include "strapbench/io/error.hpp"
#include "strapbench/io/file_format.hpp"
#include "strapbench/io/json.hpp"
#include "strapbench/io/text_table.hpp"
#include "strapbench/reference/catalogue.hpp"
#include "strapbench/reference/generator.hpp"
#include "strapbench/reference/output.hpp"
#include "strapbench/sensors/corrupt_records.hpp"
#include "strapbench/sensors/grades.hpp"

namespace strapbench::cli {

namespace {
constexpr const char* kUsage = R"(strapbench reference list
       strapbench reference MOTION --out DIR [--rate HZ] [--duration S] [--param NAME=VALUE,...]
                                 [--imu-errors GRADE|FILE --seed S [--vehicle I]]
                                 [--format text|npy|kf-gins [--gps-start W,S]])";
constexpr const char* kDescription =
    R"(Writes the exact, error-free output of an ideal IMU on an analytic motion:
  DIR/imu.txt    increments per sample (the file `strapbench mechanize --imu` reads), full precision
  DIR/truth.txt  the true navigation state: the initial epoch, then one line per sample (mechanize's format;
                 `strapbench mechanize --imu DIR/imu.txt --init-file DIR/truth.txt` starts from its first line)
  DIR/truth_ecef.txt  the same epochs, pole-safe: t, ECEF x y z [m], v_x v_y v_z [m/s], q_be w x y z
                 (body to ECEF); always text (reference/README.md: the pole convention of truth.txt)
  DIR/meta.json  motion, parameters, rate, duration, quadrature, Earth model (with the --gravity model:
                 earth_model.gravity), tool version
  DIR/imu_corrupted.txt  with --imu-errors: the same increments through the IMU error model (NOTES.md §3),
                 vehicle I's draw for seed S (what `strapbench montecarlo --seed S` gives vehicle I);
                 the grade's parameters, the seed and the vehicle go into meta.json ("imu_errors"))";
constexpr const char* kFooter =
    R"(Exit codes: 0 written; 1 the motion's values went non-finite (its parameters overflow the arithmetic: the
first sample and field named, nothing written); 2 bad input.
)";

/// reference's command line.
struct ReferenceOptions {
  std::optional<std::string> motion;  ///< a motion's name, or `list`
  std::optional<std::string> out;
  double rate = 1000;
  std::optional<double> duration;
  std::string params;
  std::optional<std::string> imu_errors;
  std::optional<std::uint64_t> seed;
  std::uint64_t vehicle = 0;
  std::optional<double> max_memory;
  std::string format = "text";
  GpsStartOption gps_start;
  GravityOption gravity;

  void add(CLI::App& app) {
    add_text(app, "MOTION", motion, "a motion of `strapbench reference list`, or `list`: the motions")
        ->group("motion");
    add_text(app, "--out", out, "the reference's directory")->type_name("DIR");
    add_number(app, "--rate", rate, "sample rate, 1 to 1e6 Hz")->type_name("HZ");
    add_number(app, "--duration", duration, "seconds (default: the motion's own, see `reference list`)")
        ->type_name("S");
    app.add_option(
           "--param", params,
           "motion parameters with units, e.g. alpha=1deg,omega=2Hz (deg, rad, Hz, rad/s, deg/s, rpm, m, "
           "km, m/s, km/h, kn, g, m/s2, s, min, ...; a bare number is SI)")
        ->type_name("LIST");
    add_text(app, "--imu-errors", imu_errors,
             "a grade (consumer-mems, industrial-mems, tactical, navigation, ideal) or a parameter file of "
             "`name = value` lines (sensors/README.md)")
        ->type_name("G");
    app.add_option_function<std::uint64_t>(
           "--seed", [this](const std::uint64_t& s) { seed = s; },
           "the random generator's seed, 0 to 2^64-1 (required with --imu-errors)")
        ->type_name("S")
        ->transform(whole_number(0));
    app.add_option("--vehicle", vehicle, "which vehicle's draw")
        ->type_name("I")
        ->transform(whole_number(0))
        ->capture_default_str();
    add_max_memory(app, max_memory, "a run");
    app.add_option(
           "--format", format,
           "text (imu.txt, truth.txt, imu_corrupted.txt) or npy (imu.npy, truth.npy, imu_corrupted.npy: "
           "NumPy's binary format, rows x 7 and rows x 10 float64, which numpy.load reads and mechanize, "
           "propagate take as they are; io/README.md) or kf-gins (imu.txt, imu_corrupted.txt as text, and "
           "truth.nav in KF-GINS' 11 columns: GPS week, seconds of week, then the nine; the week and "
           "seconds of t = 0 from --gps-start W,S, and in meta.json as \"gps_start\")")
        ->type_name("F")
        ->check(io_check("--format", [](const std::string& f,
                                        const std::string& what) { io::parse_file_format(f, what); }))
        ->capture_default_str()
        ->group("output");
    gps_start.add(app, "0,0; only with --format kf-gins");
    gravity.add(app);
  }
};

/// `reference list` takes no option: InputError naming the first one given.
void refuse_options_of_list(const CLI::App& app) {
  for (const CLI::Option* o : app.get_options())
    if (o->count() > 0 && !o->get_positional() && o != app.get_help_ptr())
      throw io::InputError(o->get_name() + ": not with `reference list`");
}

int list() {
  for (const auto& m : reference::motions()) {
    std::printf("%s  (default duration %g s)\n  %s\n", m.name.c_str(), m.default_duration, m.physics.c_str());
    for (const auto& p : m.params)
      std::printf("    %-12s %-14s %s\n", p.name.c_str(), reference::format_param(p, p.default_si).c_str(),
                  p.doc.c_str());
  }
  return 0;
}
/// "went non-finite at <what> sample k (t = …): field = value" for the first such increment, "" if none.
std::string first_nonfinite(const std::vector<io::ImuRecord>& imu, const char* what) {
  const char* names[] = {"dtheta_x", "dtheta_y", "dtheta_z", "dvel_x", "dvel_y", "dvel_z"};
  char buf[200];
  for (std::size_t k = 0; k < imu.size(); ++k) {
    const io::ImuRecord& m = imu[k];
    const double w[] = {m.dtheta.x, m.dtheta.y, m.dtheta.z, m.dvel.x, m.dvel.y, m.dvel.z};
    for (int f = 0; f < 6; ++f)
      if (!std::isfinite(w[f])) {
        std::snprintf(buf, sizeof buf, "went non-finite at %s sample %zu (line %zu, t = %.17g s): %s = %g",
                      what, k + 1, k + 2, m.t, names[f], w[f]);
        return buf;
      }
  }
  return "";
}

/// The same for the truth's epochs.
std::string first_nonfinite(const std::vector<io::NavRecord>& truth) {
  const char* names[] = {"lat", "lon", "h", "vN", "vE", "vD", "roll", "pitch", "yaw"};
  char buf[200];
  for (std::size_t k = 0; k < truth.size(); ++k) {
    const io::NavRecord& r = truth[k];
    const double v[] = {r.lat_deg, r.lon_deg, r.h, r.v_N, r.v_E, r.v_D, r.roll_deg, r.pitch_deg, r.yaw_deg};
    for (int f = 0; f < 9; ++f)
      if (!std::isfinite(v[f])) {
        std::snprintf(buf, sizeof buf, "went non-finite at truth epoch %zu (t = %.17g s): %s = %g", k, r.t,
                      names[f], v[f]);
        return buf;
      }
  }
  return "";
}

/// The same for the ECEF truth's epochs.
std::string first_nonfinite(const std::vector<reference::EcefRecord>& truth) {
  const char* names[] = {"x", "y", "z", "vx", "vy", "vz", "qw", "qx", "qy", "qz"};
  char buf[200];
  for (std::size_t k = 0; k < truth.size(); ++k) {
    const reference::EcefRecord& r = truth[k];
    const double v[] = {r.r_e.x, r.r_e.y, r.r_e.z, r.v_e.x, r.v_e.y, r.v_e.z, r.qw, r.qx, r.qy, r.qz};
    for (int f = 0; f < 10; ++f)
      if (!std::isfinite(v[f])) {
        std::snprintf(buf, sizeof buf, "went non-finite at ECEF truth epoch %zu (t = %.17g s): %s = %g", k,
                      r.t, names[f], v[f]);
        return buf;
      }
  }
  return "";
}
}  // namespace

int cmd_reference(int argc, char** argv, int first) {
  auto app = make_app(kUsage, kFooter);
  app->description(kDescription);
  ReferenceOptions opts;
  opts.add(*app);
  if (!parse(*app, argc, argv, first))
    return print_help(*app);
  if (!opts.motion)
    throw io::InputError("give one motion name or `list` (see strapbench reference --help)");
  if (*opts.motion == "list") {
    refuse_options_of_list(*app);
    return list();
  }
  if (!opts.out)
    throw io::InputError("missing option --out");
  const std::string& out = *opts.out;
  const std::string& params = opts.params;
  const auto& imu_errors = opts.imu_errors;
  opts.gravity.apply();
  const MemoryLimit limit = MemoryLimit::from(opts.max_memory);
  const io::FileFormat format = io::parse_file_format(opts.format, "--format");
  if (opts.gps_start.text && format != io::FileFormat::kf_gins)
    throw io::InputError("--gps-start: only with --format kf-gins");
  const io::GpsTime gps_start = opts.gps_start.time();
  const bool vehicle_given = app->count("--vehicle") > 0;
  if (!imu_errors && (opts.seed || vehicle_given))
    throw io::InputError(std::string(opts.seed ? "--seed" : "--vehicle") + ": only with --imu-errors");
  if (imu_errors && !opts.seed)
    throw io::InputError("--seed: required with --imu-errors (the draw is a function of the seed)");
  std::optional<sensors::ImuGrade> grade;
  std::uint64_t seed = 0, vehicle = 0;
  if (imu_errors) {
    grade = sensors::load_imu_grade(*imu_errors, "--imu-errors");
    seed = *opts.seed;
    vehicle = opts.vehicle;
  }
  const std::vector<std::string> pos = {*opts.motion};

  reference::ParamValues resolved;
  const auto trajectory = reference::make_motion(pos[0], params, &resolved);
  const reference::MotionInfo& motion = *reference::find_motion(pos[0]);
  reference::GenerateOptions opt;
  opt.rate = opts.rate;
  opt.duration = opts.duration.value_or(motion.default_duration);
  const long count = reference::sample_count(opt.rate, opt.duration);  // range checks before any work
  // Per sample: the IMU and truth records and their text (~170 and ~250 B), the ECEF truth's record and
  // text (~140 B: 134 B a line for transpolar), and the corrupted copy.
  const double per_sample =
      double(sizeof(io::ImuRecord) + sizeof(io::NavRecord) + sizeof(reference::EcefRecord)) + 560.0 +
      (grade ? double(sizeof(io::ImuRecord)) + 170.0 : 0.0);
  char what[100];
  std::snprintf(what, sizeof what, "--rate %g --duration %g", opt.rate, opt.duration);
  require_memory(what, double(count) * per_sample,
                 std::to_string(count) + " samples, " + std::to_string(int(per_sample)) + " B each", limit,
                 "a shorter --duration or a lower --rate");

  const reference::ReferenceData data = reference::generate(*trajectory, opt);
  std::string bad = first_nonfinite(data.imu, "IMU");
  if (bad.empty())
    bad = first_nonfinite(data.truth);
  if (bad.empty())
    bad = first_nonfinite(data.truth_ecef);
  if (!bad.empty()) {
    std::fprintf(stderr, "strapbench reference: error: %s %s; nothing written\n", motion.name.c_str(),
                 bad.c_str());
    return 1;
  }
  if (grade) {
    if (data.imu.size() >= sensors::kConstantsSample)
      throw io::InputError("--imu-errors: at most 2^32 - 1 samples");
    reference::ExtraOutput extra;
    extra.file = "imu_corrupted";
    extra.imu = sensors::corrupt_records(data.imu, opt.t0, 1.0 / opt.rate, grade->spec, seed, vehicle);
    if (const std::string e = first_nonfinite(extra.imu, "the corrupted IMU's"); !e.empty()) {
      std::fprintf(stderr,
                   "strapbench reference: error: --imu-errors %s: vehicle %llu's draw %s; nothing written\n",
                   imu_errors->c_str(), (unsigned long long)vehicle, e.c_str());
      return 1;
    }
    extra.json["imu_errors"] = {
        {"file", "imu_corrupted" + std::string(io::extension(format))},
        {"seed", seed},
        {"vehicle", vehicle},
        {"model",
         "NOTES.md section 3, sensors/imu_error.hpp; Philox4x32-7 keyed (seed, sample, stream, vehicle)"},
        {"grade", sensors::imu_grade_json(*grade)}};
    reference::write_reference(out, motion, resolved, opt, data, &extra, format, gps_start);
  } else {
    reference::write_reference(out, motion, resolved, opt, data, nullptr, format, gps_start);
  }
  std::fprintf(
      stderr, "strapbench reference: %s, %zu samples at %g Hz (Gauss-Legendre %d x %d per sample) -> %s\n",
      motion.name.c_str(), data.imu.size(), opt.rate, data.rule.nodes, data.rule.subintervals, out.c_str());
  return 0;
}

}  // namespace strapbench::cli
