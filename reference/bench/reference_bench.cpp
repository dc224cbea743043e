// Speed of the reference generator: 10 minutes at 1 kHz of each motion (one iteration each: seconds), and
// the cost of one exact evaluation (pose → jets → ω_ib^b, f^b).
#include <benchmark/benchmark.h>

#include "strapbench/reference/catalogue.hpp"
#include "strapbench/reference/generator.hpp"

namespace {

using namespace strapbench::reference;

void BM_Generate10MinAt1kHz(benchmark::State& state, const std::string& name) {
  const auto tr = make_motion(name, "", nullptr);
  GenerateOptions opt;
  opt.rate = 1000.0;
  opt.duration = 600.0;
  long samples = 0;
  for (auto _ : state) {
    const ReferenceData d = generate(*tr, opt);
    samples = static_cast<long>(d.imu.size());
    benchmark::DoNotOptimize(d.imu.data());
  }
  state.counters["samples"] = static_cast<double>(samples);
  state.counters["nodes"] =
      choose_rule(tr->spectrum(), 1e-3).nodes * choose_rule(tr->spectrum(), 1e-3).subintervals;
}

void BM_Evaluate(benchmark::State& state, const std::string& name) {
  const auto tr = make_motion(name, "", nullptr);
  Real t = 1.0L;
  for (auto _ : state) {
    benchmark::DoNotOptimize(tr->at(t));
    t += 1e-3L;
  }
}

int register_all() {
  for (const auto& m : motions()) {
    benchmark::RegisterBenchmark(("Generate10MinAt1kHz/" + m.name).c_str(), BM_Generate10MinAt1kHz, m.name)
        ->Unit(benchmark::kSecond)
        ->Iterations(1)
        ->UseRealTime();
    benchmark::RegisterBenchmark(("Evaluate/" + m.name).c_str(), BM_Evaluate, m.name)
        ->Unit(benchmark::kNanosecond);
  }
  return 0;
}
const int kRegistered = register_all();

}  // namespace

BENCHMARK_MAIN();
