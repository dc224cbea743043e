// A gate's run after its measurement (run.hpp).
#include "strapbench/gates/run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <set>

#include "strapbench/gates/accuracy.hpp"
#include "strapbench/gates/compare.hpp"
#include "strapbench/io/text_table.hpp"
#include "strapbench/io/error.hpp"
#include "strapbench/validate/kernel_table.hpp"

namespace strapbench::gates {

std::vector<std::string> checked_subset(const std::vector<std::string>& list,
                                        const std::vector<std::string>& known, const std::string& flag) {
  for (const std::string& k : list)
    if (std::find(known.begin(), known.end(), k) == known.end())
      throw io::InputError(flag + ": no kernel named '" + k + "' (strapbench kernels lists them)");
  return list;
}

int update_baseline(const std::string& gate, const std::string& path, std::vector<Row> rows,
                    const std::vector<std::string>& replaced, const std::string& made_by,
                    const std::function<bool(const Row&)>& kept) {
  long diverged = 0;
  for (const Row& r : rows)
    diverged += !std::isfinite(r.value);
  if (diverged > 0)
    std::fprintf(stderr, "gate %s: %ld rows not finite (kernels that diverge there), kept as null\n",
                 gate.c_str(), diverged);
  if ((!replaced.empty() || kept) && std::filesystem::exists(path)) {
    const Baseline old = read_baseline(path, gate);
    const std::set<std::string> by_name(replaced.begin(), replaced.end());
    std::vector<Row> merged;
    for (const Row& r : old.rows)
      if ((!replaced.empty() && !by_name.count(r.kernel)) || (kept && kept(r)))
        merged.push_back(r);
    merged.insert(merged.end(), rows.begin(), rows.end());
    rows = std::move(merged);
  }
  write_baseline(path, {gate, made_by, rows});
  std::fprintf(stderr, "gate %s: wrote %zu rows to %s\n", gate.c_str(), rows.size(), path.c_str());
  return 0;
}

int judge(const std::string& gate, const Baseline& base, const std::vector<Row>& rows,
          const std::vector<std::string>& ran, const std::vector<std::string>& known, double relative,
          const std::string& json, std::FILE* to) {
  const Outcome o = compare(base, rows, ran, known, relative);
  print_outcome(to, gate, o);
  if (!json.empty())
    io::write_file_atomic(json, outcome_json(gate, o));
  return o.exit_code();
}

int run_accuracy_gate(const AccuracyJob& job, const std::function<void(const std::string&)>& progress,
                      std::FILE* to) {
  const auto& table = validate::kernel_table();
  std::vector<std::string> known;
  for (const auto& k : table)
    known.emplace_back(k.info->name);
  std::vector<std::string> subset = checked_subset(job.kernels, known, job.kernels_flag);
  if (subset.empty() && job.loaded_only)
    for (const auto& k : table)
      if (k.kind != validate::KernelKind::catalogue)
        subset.emplace_back(k.info->name);
  Baseline base;
  if (!job.update)
    base = read_baseline(job.baseline, "accuracy");  // a bad baseline fails before any work
  std::vector<validate::KernelEntry> chosen;
  for (const auto& k : table)
    if (subset.empty() || std::find(subset.begin(), subset.end(), std::string(k.info->name)) != subset.end())
      chosen.push_back(k);
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<Row> rows = measure_accuracy(chosen, progress);
  std::fprintf(stderr, "gate accuracy: %zu kernels, %zu rows in %.1f s\n", chosen.size(), rows.size(),
               std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  if (job.update)
    return update_baseline("accuracy", job.baseline, rows, subset, job.made_by);
  std::vector<std::string> ran;
  for (const auto& k : chosen)
    ran.emplace_back(k.info->name);
  return judge("accuracy", base, rows, ran, known, kAccuracyRelative, job.json, to);
}

}  // namespace strapbench::gates
