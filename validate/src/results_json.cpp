// results.json and cost.json (io::json_text: numbers that read back to the same double, non-finite ones null
// with their reason) and the CSV tables (17 significant digits): every number of the matrix and its analysis.
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <numbers>
#include <string>

#include "strapbench/io/json.hpp"
#include "strapbench/validate/kernel_table.hpp"
#include "strapbench/validate/report_files.hpp"

namespace strapbench::validate {

namespace {

constexpr double kArcsecPerRad = 180.0 * 3600.0 / std::numbers::pi;

std::string num(double x) {  // a CSV number: 17 significant digits ("null" when not finite)
  if (!std::isfinite(x))
    return "null";
  char b[32];
  std::snprintf(b, sizeof b, "%.17g", x);
  return b;
}

/// A CSV text field (the notes hold commas): quoted and escaped as a JSON string.
std::string quoted(const std::string& s) {
  std::string t = io::json_text(io::Json(s));
  t.pop_back();  // its newline
  return t;
}

/// A CSV row's first fields: the kernel's name and the case's id.
std::string csv_head(const MatrixResults& m, int kernel, int case_index) {
  return std::string(kernel_table()[std::size_t(kernel)].info->name) + "," +
         m.spec.cases[std::size_t(case_index)].id + ",";
}

/// Numbers as CSV fields, each followed by its comma.
std::string csv_numbers(std::initializer_list<double> xs) {
  std::string o;
  for (const double x : xs)
    o.append(num(x)).append(",");
  return o;
}

/// A closed-form row's last fields (coning and sculling alike), and the line's end.
std::string csv_form_tail(const std::string& limit, bool flagged, const std::string& note) {
  return quoted(limit) + "," + (flagged ? "1" : "0") + "," + quoted(note) + "\n";
}

io::Json stats(const ErrorStats& s, double scale = 1.0) {
  return {{"max", s.max * scale}, {"rms", s.rms * scale}, {"final", s.final * scale}};
}

io::Json fit_json(const OrderFit& f) {
  return {{"order", f.order},
          {"log_coef", f.log_coef},
          {"points", f.points},
          {"floor_reached", f.floor_reached},
          {"ok", f.ok}};
}

/// A closed-form row, coning or sculling: kernel, case and rate, the form's own members, then limit,
/// flagged and note.
template <class Row>
io::Json form_json(const Row& r, const io::Json& own) {
  io::Json j = {{"kernel", r.kernel}, {"case", r.case_index}, {"imu_rate", r.imu_rate}};
  j.update(own);
  j.update(io::Json{{"limit", to_string(r.limit)}, {"flagged", r.flagged}, {"note", r.note}});
  return j;
}

io::Json kernel_json(int index) {
  const KernelEntry& e = kernel_table()[std::size_t(index)];
  io::Json j = {{"index", index},
                {"name", e.info->name},
                {"kind", kind_name(e.kind)},
                {"samples", e.info->samples},
                {"coning_order", e.info->coning_order},
                {"sculling_order", e.info->sculling_order},
                {"rotation_exact", e.rotation_exact},
                {"flops_per_update", e.census.flops},
                {"transcendentals_per_update", e.census.transcendentals},
                {"description", e.info->description},
                {"source", e.info->source}};
  if (!e.origin.empty())
    j["origin"] = e.origin;
  if (!e.has_census) {
    for (const char* key : {"flops_per_update", "transcendentals_per_update"}) {
      j[key] = nullptr;
      j[std::string(key) + "_null_reason"] =
          e.kind == KernelKind::program  ? "not counted: an external program"
          : e.kind == KernelKind::python ? "not counted: a Python function"
                                         : "not counted: a scalar-only kernel has no lane-generic step";
    }
  }
  return j;
}

io::Json case_json(const MotionCase& mc) {
  return {{"id", mc.id},
          {"motion", mc.motion},
          {"params", mc.params},
          {"what", mc.what},
          {"duration", mc.duration},
          {"t0", mc.t0},
          {"algorithm", mc.algorithm},
          {"coning", mc.coning},
          {"sculling", mc.sculling}};
}

io::Json algorithm_json(const AlgorithmErrors& g) {
  return {{"has_coning", g.has_coning},
          {"coning_drift_radps", g.coning_drift_radps},
          {"coning_rms_rad", g.coning_rms_rad},
          {"att_update_drift_radps", g.att_update_drift_radps},
          {"att_update_rms_rad", g.att_update_rms_rad},
          {"dv_drift_mps2", g.dv_drift_mps2},
          {"dv_drift_down_mps2", g.dv_drift_down_mps2},
          {"dv_rms_mps", g.dv_rms_mps},
          {"phi_mean_rad", g.phi_mean_rad},
          {"dv_mean_mps", g.dv_mean_mps},
          {"first_att_rad", g.first_att_rad},
          {"first_dv_mps", g.first_dv_mps},
          {"updates", g.updates}};
}

io::Json run_json(const RunResult& r) {
  const NavMetrics& n = r.nav;
  io::Json j = {{"kernel", r.kernel},
                {"case", r.case_index},
                {"imu_rate", r.imu_rate},
                {"nav_rate", r.nav_rate},
                {"imu_view", r.imu_view},
                {"nav_view", r.nav_view},
                {"updates", n.updates},
                {"finite", n.finite},
                {"flops_per_second", r.flops_per_second},
                {"att_rad", stats(n.att_rad)},
                {"att_arcsec", stats(n.att_rad, kArcsecPerRad)},
                {"heading_rad", stats(n.heading_rad)},
                {"vel_mps", stats(n.vel_mps)},
                {"horiz_m", stats(n.horiz_m)},
                {"vert_m", stats(n.vert_m)},
                {"drift",
                 {{"att_deg_h", n.att_drift_deg_h},
                  {"heading_deg_h", n.heading_drift_deg_h},
                  {"vel_mps_h", n.vel_drift_mps_h},
                  {"horiz_m_h", n.horiz_drift_m_h}}}};
  if (!n.problem.empty())
    j["problem"] = n.problem;  // an external kernel's failed run (program_kernel.hpp)
  if (r.has_algorithm)
    j["algorithm"] = algorithm_json(r.algorithm);
  if (!n.series.empty()) {
    io::Json series = io::Json::array();
    for (const SeriesPoint& p : n.series)
      series.push_back({p.t, p.att_rad, p.vel_mps, p.pos_m});
    j["series"] = std::move(series);
  }
  return j;
}

}  // namespace

std::string results_json(const MatrixResults& m, const Analysis& a, const std::string& build) {
  using io::Json;
  Json kernels = Json::array(), cases = Json::array(), runs = Json::array(), orders = Json::array();
  for (const int k : m.kernels)
    kernels.push_back(kernel_json(k));
  for (const MotionCase& mc : m.spec.cases)
    cases.push_back(case_json(mc));
  for (const RunResult& r : m.runs)
    runs.push_back(run_json(r));
  for (const OrderRow& r : a.orders)
    orders.push_back({{"kernel", r.kernel},
                      {"case", r.case_index},
                      {"metric", to_string(r.metric)},
                      {"declared", r.declared},
                      {"fit", fit_json(r.fit)},
                      {"flagged", r.flagged},
                      {"note", r.note}});
  Json closed = Json::array(), sculling = Json::array(), pareto = Json::array(), recs = Json::array();
  for (const ClosedFormRow& r : a.closed_forms)
    closed.push_back(form_json(r, {{"alpha_rad", r.alpha_rad},
                                   {"omega_radps", r.omega_radps},
                                   {"omega_T", r.omega_T},
                                   {"form", r.form},
                                   {"theory_radps", r.theory_radps},
                                   {"measured_radps", r.measured_radps},
                                   {"ratio", r.ratio}}));
  for (const ScullingFormRow& r : a.sculling_forms)
    sculling.push_back(form_json(r, {{"theta0_rad", r.theta0_rad},
                                     {"accel_mps2", r.accel_mps2},
                                     {"gamma_mps2", r.gamma_mps2},
                                     {"omega_radps", r.omega_radps},
                                     {"omega_T", r.omega_T},
                                     {"form", r.form},
                                     {"theory_mps2", r.theory_mps2},
                                     {"measured_mps2", r.measured_mps2},
                                     {"ratio", r.ratio},
                                     {"next_rel", r.next_rel}}));
  for (std::size_t c = 0; c < a.pareto_att.size(); ++c)
    pareto.push_back({{"case", c}, {"att", a.pareto_att[c]}, {"vel", a.pareto_vel[c]}});
  for (const Recommendation& r : a.recommendations)
    recs.push_back({{"case", r.case_index},
                    {"need", r.need},
                    {"att_rad", r.att_rad},
                    {"vel_mps", r.vel_mps},
                    {"run", r.run}});
  const Json j = {{"format", "strapbench-report-1"},
                  {"preset", m.spec.preset},
                  {"build", build},
                  {"rates", m.spec.rates},
                  {"nav_rates", m.spec.nav_rates},
                  {"kernels", kernels},
                  {"cases", cases},
                  {"runs", runs},
                  {"orders", orders},
                  {"closed_forms", closed},
                  {"sculling_forms", sculling},
                  {"pareto", pareto},
                  {"recommendations", recs},
                  {"unexplained", a.unexplained}};
  return io::json_text(j, 2);
}

std::string runs_csv(const MatrixResults& m) {
  std::string o =
      "kernel,case,imu_rate_hz,nav_rate_hz,imu_view,nav_view,updates,flops_per_s,att_max_rad,att_rms_rad,"
      "att_final_rad,att_max_arcsec,heading_max_rad,heading_rms_rad,vel_max_mps,vel_rms_mps,vel_final_mps,"
      "horiz_max_m,horiz_rms_m,vert_max_m,vert_rms_m,att_drift_deg_h,heading_drift_deg_h,vel_drift_mps_h,"
      "horiz_drift_m_h,coning_drift_radps,coning_rms_rad,att_update_drift_radps,att_update_rms_rad,"
      "dv_drift_mps2,dv_rms_mps\n";
  for (const RunResult& r : m.runs) {
    const NavMetrics& n = r.nav;
    const AlgorithmErrors& g = r.algorithm;
    const bool al = r.has_algorithm, co = al && g.has_coning;
    auto opt = [](bool have, double x) { return have ? num(x) : std::string(); };
    o += csv_head(m, r.kernel, r.case_index) + num(r.imu_rate) + "," + num(r.nav_rate) + "," +
         (r.imu_view ? "1" : "0") + "," + (r.nav_view ? "1" : "0") + "," + std::to_string(n.updates) + "," +
         num(r.flops_per_second) + "," + num(n.att_rad.max) + "," + num(n.att_rad.rms) + "," +
         num(n.att_rad.final) + "," + num(n.att_rad.max * kArcsecPerRad) + "," + num(n.heading_rad.max) +
         "," + num(n.heading_rad.rms) + "," + num(n.vel_mps.max) + "," + num(n.vel_mps.rms) + "," +
         num(n.vel_mps.final) + "," + num(n.horiz_m.max) + "," + num(n.horiz_m.rms) + "," +
         num(n.vert_m.max) + "," + num(n.vert_m.rms) + "," + num(n.att_drift_deg_h) + "," +
         num(n.heading_drift_deg_h) + "," + num(n.vel_drift_mps_h) + "," + num(n.horiz_drift_m_h) + "," +
         opt(co, g.coning_drift_radps) + "," + opt(co, g.coning_rms_rad) + "," +
         opt(al, g.att_update_drift_radps) + "," + opt(al, g.att_update_rms_rad) + "," +
         opt(al, g.dv_drift_mps2) + "," + opt(al, g.dv_rms_mps) + "\n";
  }
  return o;
}

std::string orders_csv(const MatrixResults& m, const Analysis& a) {
  std::string o = "kernel,case,metric,declared,fitted,points,floor_reached,flagged,note\n";
  for (const OrderRow& r : a.orders)
    o += csv_head(m, r.kernel, r.case_index) + to_string(r.metric) + "," +
         (r.declared >= 0 ? std::to_string(r.declared) : "") + "," +
         (r.fit.points >= 2 ? num(r.fit.order) : "") + "," + std::to_string(r.fit.points) + "," +
         (r.fit.floor_reached ? "1" : "0") + "," + (r.flagged ? "1" : "0") + "," + quoted(r.note) + "\n";
  return o;
}

std::string closed_forms_csv(const MatrixResults& m, const Analysis& a) {
  std::string o =
      "kernel,case,imu_rate_hz,alpha_rad,omega_radps,omega_T,form,theory_radps,measured_radps,ratio,limit,"
      "flagged,note\n";
  for (const ClosedFormRow& r : a.closed_forms)
    o += csv_head(m, r.kernel, r.case_index) +
         csv_numbers({r.imu_rate, r.alpha_rad, r.omega_radps, r.omega_T}) + quoted(r.form) + "," +
         csv_numbers({r.theory_radps, r.measured_radps, r.ratio}) +
         csv_form_tail(to_string(r.limit), r.flagged, r.note);
  return o;
}

std::string sculling_forms_csv(const MatrixResults& m, const Analysis& a) {
  std::string o =
      "kernel,case,imu_rate_hz,theta0_rad,accel_mps2,gamma_mps2,omega_radps,omega_T,form,theory_mps2,"
      "measured_mps2,ratio,next_rel,limit,flagged,note\n";
  for (const ScullingFormRow& r : a.sculling_forms)
    o += csv_head(m, r.kernel, r.case_index) +
         csv_numbers({r.imu_rate, r.theta0_rad, r.accel_mps2, r.gamma_mps2, r.omega_radps, r.omega_T}) +
         quoted(r.form) + "," + csv_numbers({r.theory_mps2, r.measured_mps2, r.ratio, r.next_rel}) +
         csv_form_tail(to_string(r.limit), r.flagged, r.note);
  return o;
}

std::string cost_json(const MatrixResults& m, const Timing& t) {
  using io::Json;
  const auto& table = kernel_table();
  auto at = [](const std::vector<double>& v, int k) { return k < int(v.size()) ? v[k] : 0.0; };
  Json j = {{"note", "timings: machine- and load-dependent, not deterministic"},
            {"machine", t.machine},
            {"in_process", t.how},
            {"matrix_seconds", t.matrix_seconds},
            {"reference_seconds", t.reference_seconds}};
  if (t.have_bench_json)
    j["bench_json"] = {{"file", t.bench.path}, {"machine", t.bench.machine}};
  Json kernels = Json::array();
  for (const int k : m.kernels) {
    const double ns = at(t.scalar_ns_per_update, k), nb = at(t.batch_ns_per_update, k);
    Json e = {{"name", table[k].info->name},
              {"scalar_ns_per_update", ns},
              {"scalar_ns_per_sample", ns / table[k].info->samples},
              {"batch_ns_per_update", nb},
              {"flops_per_update", table[k].census.flops}};
    const bool program = table[k].kind == KernelKind::program, python = table[k].kind == KernelKind::python;
    const char* what = program  ? "an external program"
                       : python ? "a Python function"
                                : "a scalar-only kernel";
    if (!table[k].has_census) {
      e["flops_per_update"] = nullptr;
      e["flops_per_update_null_reason"] = program || python
                                              ? std::string("not counted: ") + what
                                              : "not counted: a scalar-only kernel has no lane-generic step";
    }
    if (!table[k].time_batch_ns) {
      e["batch_ns_per_update"] = nullptr;
      e["batch_ns_per_update_null_reason"] = std::string("no batch engine: ") + what;
    }
    if (program)
      e["scalar_time"] =
          "process CPU time of the program (user + system, wait4), its startup and file reading and writing "
          "included, per navigation update; best of the runs; not comparable with in-process timings";
    if (python)
      e["scalar_time"] =
          "wall time of the Python call (the arrays handed in and read back included), per navigation "
          "update; "
          "best of the runs; not comparable with compiled timings";
    if (t.have_bench_json) {
      const BenchTime& s = t.bench.scalar[k];
      const BenchTime& b = t.bench.batch[k];
      e["bench_json"] = {{"scalar_ns_per_update", s.ns_per_vstep},
                         {"scalar_benchmark", s.benchmark},
                         {"batch_ns_per_update", b.ns_per_vstep},
                         {"batch_benchmark", b.benchmark}};
    }
    kernels.push_back(std::move(e));
  }
  j["kernels"] = std::move(kernels);
  return io::json_text(j, 2);
}

}  // namespace strapbench::validate
