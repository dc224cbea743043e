// A gate's run after its measurement, the same for `strapbench gate` (cli/cmd_gate.cpp) and the Python
// module's gate_accuracy(): --update's merge into the baseline file, the verdict against it (printed, and
// as JSON), and the accuracy gate from its options to its exit code.
#pragma once

#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "strapbench/gates/baseline.hpp"

namespace strapbench::gates {

/// The kernels of `list` (all when empty), each checked against `known`: io::InputError naming `flag`.
std::vector<std::string> checked_subset(const std::vector<std::string>& list,
                                        const std::vector<std::string>& known,
                                        const std::string& flag = "--kernels");

/// --update: the rows measured replace the file's rows of the kernels in `replaced` (all of them when
/// empty), except the rows `kept` says this run did not measure (the work gate's instruction rows under
/// --census-only). `made_by` is written into the file. Returns 0.
int update_baseline(const std::string& gate, const std::string& path, std::vector<Row> rows,
                    const std::vector<std::string>& replaced, const std::string& made_by,
                    const std::function<bool(const Row&)>& kept = {});

/// The verdict of `rows` (of the kernels `ran`, among `known`) against `base`, printed to `to` and written
/// to `json` when it is not empty. Returns the exit code: 0 pass, 1 regression.
int judge(const std::string& gate, const Baseline& base, const std::vector<Row>& rows,
          const std::vector<std::string>& ran, const std::vector<std::string>& known, double relative,
          const std::string& json, std::FILE* to = stdout);

struct AccuracyJob {
  std::string baseline = "ci/baselines/accuracy.json";
  bool update = false;
  std::string json;                  ///< also the outcome as JSON, when not empty
  std::vector<std::string> kernels;  ///< only these; none: the whole table, or the loaded kernels alone
  bool loaded_only = false;          ///< no `kernels` given: the loaded kernels (their own baseline)
  std::string made_by;               ///< written into an updated baseline
  std::string kernels_flag = "--kernels";
};

/// The accuracy gate over validate::kernel_table(): 0 pass, 1 regression; io::InputError (exit 2) for a bad
/// baseline or kernel name before anything runs.
int run_accuracy_gate(const AccuracyJob& job, const std::function<void(const std::string&)>& progress,
                      std::FILE* to = stdout);

}  // namespace strapbench::gates
