#include "strapbench/gates/compare.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <tuple>

#include "strapbench/io/error.hpp"
#include "strapbench/io/json.hpp"

namespace strapbench::gates {

namespace {

using Key = std::tuple<std::string, std::string, std::string>;
Key key_of(const Row& r) {
  return {r.kernel, r.item, r.metric};
}

const char* change_name(Change c) {
  switch (c) {
    case Change::regression:
      return "REGRESSION";
    case Change::improvement:
      return "improved";
    case Change::row_gone:
      return "ROW GONE";
    case Change::row_new:
      return "new row";
  }
  return "?";
}

int change_rank(Change c) {
  switch (c) {
    case Change::regression:
      return 0;
    case Change::row_gone:
      return 1;
    case Change::improvement:
      return 2;
    case Change::row_new:
      return 3;
  }
  return 4;
}

}  // namespace

int Outcome::exit_code() const {
  return count(Change::regression) + count(Change::row_gone) + long(gone_kernels.size()) > 0 ? 1 : 0;
}

long Outcome::count(Change c) const {
  return long(std::count_if(moved.begin(), moved.end(), [c](const Moved& m) { return m.change == c; }));
}

Outcome compare(const Baseline& base, const std::vector<Row>& now,
                const std::vector<std::string>& kernels_run, const std::vector<std::string>& catalogue,
                double relative) {
  Outcome o;
  o.relative = relative;
  const std::set<std::string> ran(kernels_run.begin(), kernels_run.end());
  const std::set<std::string> exists(catalogue.begin(), catalogue.end());
  std::map<Key, const Row*> now_rows;
  for (const Row& r : now)
    now_rows[key_of(r)] = &r;
  std::set<std::string> base_kernels;
  std::set<Key> seen;
  const double nan = std::nan("");
  for (const Row& b : base.rows) {
    base_kernels.insert(b.kernel);
    if (!exists.count(b.kernel))
      continue;  // the kernel is gone: one line for it below, not one per row
    if (!ran.count(b.kernel))
      continue;  // not asked for in this run
    const auto it = now_rows.find(key_of(b));
    if (it == now_rows.end()) {
      o.moved.push_back({Change::row_gone, b, Row{}, nan});
      continue;
    }
    seen.insert(key_of(b));
    const Row& n = *it->second;
    ++o.compared;
    const double ratio = b.value != 0 ? n.value / b.value : nan;
    const double floor = std::max(b.floor, n.floor);
    if (!std::isfinite(b.value)) {  // diverged in the baseline: still diverging is no change
      if (std::isfinite(n.value))
        o.moved.push_back({Change::improvement, b, n, ratio});
    } else if (!std::isfinite(n.value) || n.value > b.value * (1 + relative) + floor)
      o.moved.push_back({Change::regression, b, n, ratio});
    else if (n.value < b.value * (1 - relative) - floor)
      o.moved.push_back({Change::improvement, b, n, ratio});
  }
  for (const std::string& k : base_kernels)
    if (!exists.count(k))
      o.gone_kernels.push_back(k);
  std::set<std::string> new_kernels;
  for (const Row& n : now) {
    if (!base_kernels.count(n.kernel)) {
      new_kernels.insert(n.kernel);
      continue;
    }
    if (!seen.count(key_of(n)))
      o.moved.push_back({Change::row_new, Row{}, n, nan});
  }
  o.new_kernels.assign(new_kernels.begin(), new_kernels.end());
  std::stable_sort(o.moved.begin(), o.moved.end(), [](const Moved& a, const Moved& b) {
    return change_rank(a.change) < change_rank(b.change);
  });
  return o;
}

void print_outcome(std::FILE* to, const std::string& gate, const Outcome& o, std::size_t max_rows) {
  if (!o.moved.empty()) {
    std::fprintf(to, "%-22s %-28s %-22s %12s %12s %10s  %s\n", "kernel", "item", "metric", "baseline", "now",
                 "ratio", "verdict");
    std::size_t shown = 0;
    for (const Moved& m : o.moved) {
      if (shown++ == max_rows) {
        std::fprintf(to, "… and %zu more (all in the JSON)\n", o.moved.size() - max_rows);
        break;
      }
      const Row& r = m.change == Change::row_new ? m.now : m.base;
      auto num = [](const Row& x, bool present) {
        char b[32];
        if (present)
          std::snprintf(b, sizeof b, "%.4e", x.value);
        else
          std::snprintf(b, sizeof b, "-");
        return std::string(b);
      };
      std::fprintf(to, "%-22s %-28s %-22s %12s %12s %10.4g  %s\n", r.kernel.c_str(), r.item.c_str(),
                   r.metric.c_str(), num(m.base, m.change != Change::row_new).c_str(),
                   num(m.now, m.change != Change::row_gone).c_str(), m.ratio, change_name(m.change));
    }
  }
  for (const std::string& k : o.gone_kernels)
    std::fprintf(to, "kernel gone since the baseline: %s (FAIL)\n", k.c_str());
  for (const std::string& k : o.new_kernels)
    std::fprintf(to, "kernel new since the baseline: %s (not gated until --update adds it)\n", k.c_str());
  std::fprintf(to,
               "gate %s: %s — %ld rows compared (relative tolerance %.3g, plus each row's floor): %ld "
               "regressions, %ld rows gone, %zu kernels gone, %ld improved, %ld new rows, %zu new kernels\n",
               gate.c_str(), o.exit_code() == 0 ? "PASS" : "FAIL", o.compared, o.relative,
               o.count(Change::regression), o.count(Change::row_gone), o.gone_kernels.size(),
               o.count(Change::improvement), o.count(Change::row_new), o.new_kernels.size());
}

std::string outcome_json(const std::string& gate, const Outcome& o) {
  using io::Json;
  auto row_json = [](const Row& r) {
    return Json{
        {"kernel", r.kernel}, {"item", r.item}, {"metric", r.metric}, {"value", r.value}, {"floor", r.floor}};
  };
  Json moved = Json::array();
  for (const Moved& m : o.moved) {
    Json e{{"change", change_name(m.change)}};
    if (m.change != Change::row_new)
      e["baseline"] = row_json(m.base);
    if (m.change != Change::row_gone)  // a diverged row: only its value, null with the reason
      e["now"] = std::isfinite(m.now.value) ? row_json(m.now) : Json{{"value", m.now.value}};
    e["ratio"] = m.ratio;
    moved.push_back(e);
  }
  const Json j{{"gate", gate},
               {"status", o.exit_code() == 0 ? "pass" : "fail"},
               {"exit_code", o.exit_code()},
               {"relative_tolerance", o.relative},
               {"compared", o.compared},
               {"regressions", o.count(Change::regression)},
               {"rows_gone", o.count(Change::row_gone)},
               {"improvements", o.count(Change::improvement)},
               {"rows_new", o.count(Change::row_new)},
               {"kernels_gone", o.gone_kernels},
               {"kernels_new", o.new_kernels},
               {"moved", moved}};
  return io::json_text(j, 2);
}

}  // namespace strapbench::gates
