// Scoring of an outside mechanization's records (record_score.hpp).
#include "strapbench/validate/record_score.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "strapbench/io/number_text.hpp"
#include "strapbench/validate/errors.hpp"

namespace strapbench::validate {

namespace {

std::string shortest(double x) {
  char buf[io::kMaxDoubleChars];
  return std::string(buf, io::format_shortest(buf, x));
}

/// Marks `acc`'s run not finite at t (its statistics +inf, its history kept up to there) and says why.
NavMetrics fail_at(NavAccumulator& acc, double t, double run_seconds, const std::string& problem) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  NavErrors e;
  e.att_rad = e.vel_mps = e.horiz_m = e.vert_m = e.heading_rad = kNaN;
  acc.add(t, e);
  NavMetrics m = acc.finish(run_seconds);
  m.problem = problem;
  return m;
}

}  // namespace

/// The metrics of a failed run: not finite from t on (every statistic +inf, as a diverged run's).
NavMetrics failed_run(double t, const std::string& problem) {
  NavAccumulator acc(1, 0);
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  NavErrors e;
  e.att_rad = e.vel_mps = e.horiz_m = e.vert_m = e.heading_rad = kNaN;
  acc.add(t, e);
  NavMetrics m = acc.finish(0);
  m.updates = 0;
  m.problem = problem;
  return m;
}

/// The records' epochs against the reference's, update by update (N samples each): a first record at the
/// initial epoch is skipped; a record more than a thousandth of an update away from the epoch it stands
/// for is a skipped, repeated or out-of-order epoch. `unread`: why the records stop early (the output's
/// first unreadable line), the run's problem at the first epoch they do not reach.
NavMetrics score_records(const std::vector<io::NavRecord>& recs, const Reference& ref, std::size_t N,
                         int series_points, const std::string& unread) {
  const std::size_t updates = ref.samples.size() / N;
  if (updates == 0)
    return failed_run(ref.t[0], "the reference is shorter than one update");
  const double tol = 1e-3 * (ref.t[N] - ref.t[0]);
  auto near = [&](double a, double b) { return std::abs(a - b) <= tol; };
  std::size_t i = (!recs.empty() && near(recs[0].t, ref.t[0])) ? 1 : 0;
  const std::size_t first = i;
  NavAccumulator acc(long(updates), series_points);
  for (std::size_t k = 1; k <= updates; ++k, ++i) {
    const double te = ref.t[k * N];
    auto fail = [&](const std::string& why) { return fail_at(acc, te, te - ref.t[0], why); };
    if (i >= recs.size())
      return fail(!unread.empty() ? unread
                                  : "wrote " + std::to_string(i - first) + " of " + std::to_string(updates) +
                                        " epochs: none at t = " + shortest(te) + " s and after");
    const double tr = recs[i].t;
    const std::string at = "its record " + std::to_string(i + 1) + " (t = " + shortest(tr) + " s)";
    if (!near(tr, te)) {
      if (k > 1 && near(tr, ref.t[(k - 1) * N]))
        return fail(at + " repeats the epoch before");
      if (tr > te)
        return fail("skipped the epoch at t = " + shortest(te) + " s: " + at + " comes next");
      return fail(at + " is out of order or between updates (expected t = " + shortest(te) + " s)");
    }
    acc.add(te, nav_error(ref.truth[k * N], io::to_state(recs[i])));
  }
  const double end = ref.t[updates * N];
  if (!unread.empty() || i < recs.size())
    return fail_at(acc, end, end - ref.t[0],
                   !unread.empty()
                       ? unread
                       : "wrote more epochs than its " + std::to_string(updates) + " updates: its record " +
                             std::to_string(i + 1) + " (t = " + shortest(recs[i].t) + " s) is past the last");
  return acc.finish(end - ref.t[0]);
}

double best_ns_per_update(const Reference& ref, std::size_t N, int repeats,
                          const std::function<double()>& run_seconds) {
  double best = std::numeric_limits<double>::quiet_NaN();
  const double updates = double(ref.samples.size() / N);
  for (int i = 0; i < repeats; ++i) {
    const double seconds = run_seconds();
    if (std::isnan(seconds))
      return std::numeric_limits<double>::quiet_NaN();
    const double ns = seconds * 1e9 / std::max(1.0, updates);
    best = std::isnan(best) ? ns : std::min(best, ns);
  }
  return best;
}

}  // namespace strapbench::validate
