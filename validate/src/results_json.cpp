// results.json and the CSV tables: every number of the matrix and its analysis, at 17 significant digits.
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "strapbench/validate/kernel_table.hpp"
#include "strapbench/validate/report_files.hpp"

namespace strapbench::validate {

namespace {

constexpr double kArcsecPerRad = 180.0 * 3600.0 / std::numbers::pi;

std::string num(double x) {
  if (!std::isfinite(x))
    return "null";  // JSON has no NaN or Inf; the tests require every number finite
  char b[32];
  std::snprintf(b, sizeof b, "%.17g", x);
  return b;
}

std::string str(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\')
      o += '\\', o += c;
    else if (static_cast<unsigned char>(c) < 0x20)
      o += ' ';
    else
      o += c;
  }
  return o + "\"";
}

std::string boolean(bool b) {
  return b ? "true" : "false";
}

std::string stats(const ErrorStats& s, double scale = 1.0) {
  return "{\"max\": " + num(s.max * scale) + ", \"rms\": " + num(s.rms * scale) +
         ", \"final\": " + num(s.final * scale) + "}";
}

std::string fit_json(const OrderFit& f) {
  return "{\"order\": " + num(f.order) + ", \"log_coef\": " + num(f.log_coef) +
         ", \"points\": " + std::to_string(f.points) + ", \"floor_reached\": " + boolean(f.floor_reached) +
         ", \"ok\": " + boolean(f.ok) + "}";
}

}  // namespace

std::string results_json(const MatrixResults& m, const Analysis& a, const std::string& build) {
  const auto& table = kernel_table();
  std::string o = "{\n\"format\": \"strapbench-report-1\",\n\"preset\": " + str(m.spec.preset) +
                  ",\n\"build\": " + str(build) + ",\n";
  auto list = [](const std::vector<double>& v) {
    std::string s = "[";
    for (std::size_t i = 0; i < v.size(); ++i)
      s += (i ? ", " : "") + num(v[i]);
    return s + "]";
  };
  o += "\"rates\": " + list(m.spec.rates) + ",\n\"nav_rates\": " + list(m.spec.nav_rates) + ",\n";
  o += "\"kernels\": [\n";
  for (std::size_t i = 0; i < m.kernels.size(); ++i) {
    const KernelEntry& e = table[m.kernels[i]];
    o += "  {\"index\": " + std::to_string(m.kernels[i]) + ", \"name\": " + str(std::string(e.info->name)) +
         ", \"samples\": " + std::to_string(e.info->samples) +
         ", \"coning_order\": " + std::to_string(e.info->coning_order) +
         ", \"sculling_order\": " + std::to_string(e.info->sculling_order) +
         ", \"rotation_exact\": " + boolean(e.rotation_exact) +
         ", \"flops_per_update\": " + std::to_string(e.census.flops) +
         ", \"transcendentals_per_update\": " + std::to_string(e.census.transcendentals) +
         ", \"description\": " + str(std::string(e.info->description)) +
         ", \"source\": " + str(std::string(e.info->source)) + "}" +
         (i + 1 < m.kernels.size() ? ",\n" : "\n");
  }
  o += "],\n\"cases\": [\n";
  for (std::size_t c = 0; c < m.spec.cases.size(); ++c) {
    const MotionCase& mc = m.spec.cases[c];
    o += "  {\"id\": " + str(mc.id) + ", \"motion\": " + str(mc.motion) + ", \"params\": " + str(mc.params) +
         ", \"what\": " + str(mc.what) + ", \"duration\": " + num(mc.duration) + ", \"t0\": " + num(mc.t0) +
         ", \"algorithm\": " + boolean(mc.algorithm) + ", \"coning\": " + boolean(mc.coning) +
         ", \"sculling\": " + boolean(mc.sculling) + "}" + (c + 1 < m.spec.cases.size() ? ",\n" : "\n");
  }
  o += "],\n\"runs\": [\n";
  for (std::size_t i = 0; i < m.runs.size(); ++i) {
    const RunResult& r = m.runs[i];
    const NavMetrics& n = r.nav;
    o += "  {\"kernel\": " + std::to_string(r.kernel) + ", \"case\": " + std::to_string(r.case_index) +
         ", \"imu_rate\": " + num(r.imu_rate) + ", \"nav_rate\": " + num(r.nav_rate) +
         ", \"imu_view\": " + boolean(r.imu_view) + ", \"nav_view\": " + boolean(r.nav_view) +
         ", \"updates\": " + std::to_string(n.updates) + ", \"finite\": " + boolean(n.finite) +
         ", \"flops_per_second\": " + num(r.flops_per_second) + ",\n   \"att_rad\": " + stats(n.att_rad) +
         ", \"att_arcsec\": " + stats(n.att_rad, kArcsecPerRad) +
         ", \"heading_rad\": " + stats(n.heading_rad) + ",\n   \"vel_mps\": " + stats(n.vel_mps) +
         ", \"horiz_m\": " + stats(n.horiz_m) + ", \"vert_m\": " + stats(n.vert_m) +
         ",\n   \"drift\": {\"att_deg_h\": " + num(n.att_drift_deg_h) +
         ", \"heading_deg_h\": " + num(n.heading_drift_deg_h) + ", \"vel_mps_h\": " + num(n.vel_drift_mps_h) +
         ", \"horiz_m_h\": " + num(n.horiz_drift_m_h) + "}";
    if (r.has_algorithm) {
      const AlgorithmErrors& g = r.algorithm;
      o += ",\n   \"algorithm\": {\"has_coning\": " + boolean(g.has_coning) +
           ", \"coning_drift_radps\": " + num(g.coning_drift_radps) +
           ", \"coning_rms_rad\": " + num(g.coning_rms_rad) +
           ", \"att_update_drift_radps\": " + num(g.att_update_drift_radps) +
           ", \"att_update_rms_rad\": " + num(g.att_update_rms_rad) +
           ", \"dv_drift_mps2\": " + num(g.dv_drift_mps2) +
           ", \"dv_drift_down_mps2\": " + num(g.dv_drift_down_mps2) +
           ", \"dv_rms_mps\": " + num(g.dv_rms_mps) + ", \"phi_mean_rad\": " + num(g.phi_mean_rad) +
           ", \"dv_mean_mps\": " + num(g.dv_mean_mps) + ", \"first_att_rad\": " + num(g.first_att_rad) +
           ", \"first_dv_mps\": " + num(g.first_dv_mps) + ", \"updates\": " + std::to_string(g.updates) + "}";
    }
    if (!n.series.empty()) {
      o += ",\n   \"series\": [";
      for (std::size_t j = 0; j < n.series.size(); ++j) {
        const SeriesPoint& p = n.series[j];
        o += (j ? ", [" : "[") + num(p.t) + ", " + num(p.att_rad) + ", " + num(p.vel_mps) + ", " +
             num(p.pos_m) + "]";
      }
      o += "]";
    }
    o += std::string("}") + (i + 1 < m.runs.size() ? ",\n" : "\n");
  }
  o += "],\n\"orders\": [\n";
  for (std::size_t i = 0; i < a.orders.size(); ++i) {
    const OrderRow& r = a.orders[i];
    o += "  {\"kernel\": " + std::to_string(r.kernel) + ", \"case\": " + std::to_string(r.case_index) +
         ", \"metric\": " + str(r.metric) + ", \"declared\": " + std::to_string(r.declared) +
         ", \"fit\": " + fit_json(r.fit) + ", \"flagged\": " + boolean(r.flagged) +
         ", \"note\": " + str(r.note) + "}" + (i + 1 < a.orders.size() ? ",\n" : "\n");
  }
  o += "],\n\"closed_forms\": [\n";
  for (std::size_t i = 0; i < a.closed_forms.size(); ++i) {
    const ClosedFormRow& r = a.closed_forms[i];
    o += "  {\"kernel\": " + std::to_string(r.kernel) + ", \"case\": " + std::to_string(r.case_index) +
         ", \"imu_rate\": " + num(r.imu_rate) + ", \"alpha_rad\": " + num(r.alpha_rad) +
         ", \"omega_radps\": " + num(r.omega_radps) + ", \"omega_T\": " + num(r.omega_T) +
         ", \"form\": " + str(r.form) + ", \"theory_radps\": " + num(r.theory_radps) +
         ", \"measured_radps\": " + num(r.measured_radps) + ", \"ratio\": " + num(r.ratio) +
         ", \"limit\": " + str(r.limit) + ", \"flagged\": " + boolean(r.flagged) +
         ", \"note\": " + str(r.note) + "}" + (i + 1 < a.closed_forms.size() ? ",\n" : "\n");
  }
  o += "],\n\"sculling_forms\": [\n";
  for (std::size_t i = 0; i < a.sculling_forms.size(); ++i) {
    const ScullingFormRow& r = a.sculling_forms[i];
    o += "  {\"kernel\": " + std::to_string(r.kernel) + ", \"case\": " + std::to_string(r.case_index) +
         ", \"imu_rate\": " + num(r.imu_rate) + ", \"theta0_rad\": " + num(r.theta0_rad) +
         ", \"accel_mps2\": " + num(r.accel_mps2) + ", \"gamma_mps2\": " + num(r.gamma_mps2) +
         ", \"omega_radps\": " + num(r.omega_radps) + ", \"omega_T\": " + num(r.omega_T) +
         ", \"form\": " + str(r.form) + ", \"theory_mps2\": " + num(r.theory_mps2) +
         ", \"measured_mps2\": " + num(r.measured_mps2) + ", \"ratio\": " + num(r.ratio) +
         ", \"next_rel\": " + num(r.next_rel) + ", \"limit\": " + str(r.limit) +
         ", \"flagged\": " + boolean(r.flagged) + ", \"note\": " + str(r.note) + "}" +
         (i + 1 < a.sculling_forms.size() ? ",\n" : "\n");
  }
  auto ints = [](const std::vector<int>& v) {
    std::string s = "[";
    for (std::size_t i = 0; i < v.size(); ++i)
      s += (i ? ", " : "") + std::to_string(v[i]);
    return s + "]";
  };
  o += "],\n\"pareto\": [\n";
  for (std::size_t c = 0; c < a.pareto_att.size(); ++c)
    o += "  {\"case\": " + std::to_string(c) + ", \"att\": " + ints(a.pareto_att[c]) +
         ", \"vel\": " + ints(a.pareto_vel[c]) + "}" + (c + 1 < a.pareto_att.size() ? ",\n" : "\n");
  o += "],\n\"recommendations\": [\n";
  for (std::size_t i = 0; i < a.recommendations.size(); ++i) {
    const Recommendation& r = a.recommendations[i];
    o += "  {\"case\": " + std::to_string(r.case_index) + ", \"need\": " + str(r.need) +
         ", \"att_rad\": " + num(r.att_rad) + ", \"vel_mps\": " + num(r.vel_mps) +
         ", \"run\": " + std::to_string(r.run) + "}" + (i + 1 < a.recommendations.size() ? ",\n" : "\n");
  }
  o += "],\n\"unexplained\": " + std::to_string(a.unexplained) + "\n}\n";
  return o;
}

std::string runs_csv(const MatrixResults& m) {
  const auto& table = kernel_table();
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
    o += std::string(table[r.kernel].info->name) + "," + m.spec.cases[r.case_index].id + "," +
         num(r.imu_rate) + "," + num(r.nav_rate) + "," + (r.imu_view ? "1" : "0") + "," +
         (r.nav_view ? "1" : "0") + "," + std::to_string(n.updates) + "," + num(r.flops_per_second) + "," +
         num(n.att_rad.max) + "," + num(n.att_rad.rms) + "," + num(n.att_rad.final) + "," +
         num(n.att_rad.max * kArcsecPerRad) + "," + num(n.heading_rad.max) + "," + num(n.heading_rad.rms) +
         "," + num(n.vel_mps.max) + "," + num(n.vel_mps.rms) + "," + num(n.vel_mps.final) + "," +
         num(n.horiz_m.max) + "," + num(n.horiz_m.rms) + "," + num(n.vert_m.max) + "," + num(n.vert_m.rms) +
         "," + num(n.att_drift_deg_h) + "," + num(n.heading_drift_deg_h) + "," + num(n.vel_drift_mps_h) +
         "," + num(n.horiz_drift_m_h) + "," + opt(co, g.coning_drift_radps) + "," +
         opt(co, g.coning_rms_rad) + "," + opt(al, g.att_update_drift_radps) + "," +
         opt(al, g.att_update_rms_rad) + "," + opt(al, g.dv_drift_mps2) + "," + opt(al, g.dv_rms_mps) + "\n";
  }
  return o;
}

std::string orders_csv(const MatrixResults& m, const Analysis& a) {
  const auto& table = kernel_table();
  std::string o = "kernel,case,metric,declared,fitted,points,floor_reached,flagged,note\n";
  for (const OrderRow& r : a.orders)
    o += std::string(table[r.kernel].info->name) + "," + m.spec.cases[r.case_index].id + "," + r.metric +
         "," + (r.declared >= 0 ? std::to_string(r.declared) : "") + "," +
         (r.fit.points >= 2 ? num(r.fit.order) : "") + "," + std::to_string(r.fit.points) + "," +
         (r.fit.floor_reached ? "1" : "0") + "," + (r.flagged ? "1" : "0") + "," + str(r.note) + "\n";
  return o;
}

std::string closed_forms_csv(const MatrixResults& m, const Analysis& a) {
  const auto& table = kernel_table();
  std::string o =
      "kernel,case,imu_rate_hz,alpha_rad,omega_radps,omega_T,form,theory_radps,measured_radps,ratio,limit,"
      "flagged,note\n";
  for (const ClosedFormRow& r : a.closed_forms)
    o += std::string(table[r.kernel].info->name) + "," + m.spec.cases[r.case_index].id + "," +
         num(r.imu_rate) + "," + num(r.alpha_rad) + "," + num(r.omega_radps) + "," + num(r.omega_T) + "," +
         str(r.form) + "," + num(r.theory_radps) + "," + num(r.measured_radps) + "," + num(r.ratio) + "," +
         str(r.limit) + "," + (r.flagged ? "1" : "0") + "," + str(r.note) + "\n";
  return o;
}

std::string sculling_forms_csv(const MatrixResults& m, const Analysis& a) {
  const auto& table = kernel_table();
  std::string o =
      "kernel,case,imu_rate_hz,theta0_rad,accel_mps2,gamma_mps2,omega_radps,omega_T,form,theory_mps2,"
      "measured_mps2,ratio,next_rel,limit,flagged,note\n";
  for (const ScullingFormRow& r : a.sculling_forms)
    o += std::string(table[r.kernel].info->name) + "," + m.spec.cases[r.case_index].id + "," +
         num(r.imu_rate) + "," + num(r.theta0_rad) + "," + num(r.accel_mps2) + "," + num(r.gamma_mps2) + "," +
         num(r.omega_radps) + "," + num(r.omega_T) + "," + str(r.form) + "," + num(r.theory_mps2) + "," +
         num(r.measured_mps2) + "," + num(r.ratio) + "," + num(r.next_rel) + "," + str(r.limit) + "," +
         (r.flagged ? "1" : "0") + "," + str(r.note) + "\n";
  return o;
}

std::string cost_json(const MatrixResults& m, const Timing& t) {
  const auto& table = kernel_table();
  auto at = [](const std::vector<double>& v, int k) { return k < int(v.size()) ? v[k] : 0.0; };
  std::string o = "{\n\"note\": \"timings: machine- and load-dependent, not deterministic\",\n\"machine\": " +
                  str(t.machine) + ",\n\"in_process\": " + str(t.how) +
                  ",\n\"matrix_seconds\": " + num(t.matrix_seconds) +
                  ",\n\"reference_seconds\": " + num(t.reference_seconds);
  if (t.have_bench_json)
    o +=
        ",\n\"bench_json\": {\"file\": " + str(t.bench.path) + ", \"machine\": " + str(t.bench.machine) + "}";
  o += ",\n\"kernels\": [\n";
  for (std::size_t i = 0; i < m.kernels.size(); ++i) {
    const int k = m.kernels[i];
    const double ns = at(t.scalar_ns_per_update, k), nb = at(t.batch_ns_per_update, k);
    o += "  {\"name\": " + str(std::string(table[k].info->name)) + ", \"scalar_ns_per_update\": " + num(ns) +
         ", \"scalar_ns_per_sample\": " + num(ns / table[k].info->samples) +
         ", \"batch_ns_per_update\": " + num(nb) +
         ", \"flops_per_update\": " + std::to_string(table[k].census.flops);
    if (t.have_bench_json) {
      const BenchTime& s = t.bench.scalar[k];
      const BenchTime& b = t.bench.batch[k];
      o += ", \"bench_json\": {\"scalar_ns_per_update\": " + num(s.ns_per_vstep) +
           ", \"scalar_benchmark\": " + str(s.benchmark) +
           ", \"batch_ns_per_update\": " + num(b.ns_per_vstep) +
           ", \"batch_benchmark\": " + str(b.benchmark) + "}";
    }
    o += std::string("}") + (i + 1 < m.kernels.size() ? ",\n" : "\n");
  }
  return o + "]\n}\n";
}

}  // namespace strapbench::validate
