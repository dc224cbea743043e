// strapbench_bench end to end (not timed): it registers every catalogue kernel, scalar and batched, over the
// sizes, orders and thread counts bench/README.md lists, with the baselines beside them; its JSON carries the
// counters and the operation census; and Google Benchmark's own compare.py reads that JSON.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "strapbench/kernels/catalogue.hpp"

namespace {

namespace fs = std::filesystem;

struct Result {
  int code;
  std::string out;
};

Result run(const std::string& cmd) {
  const fs::path out = fs::temp_directory_path() / ("strapbench_bench_test_" + std::to_string(::getpid()));
  const int status = std::system((cmd + " >" + out.string() + " 2>&1").c_str());
  std::ifstream in(out);
  std::stringstream ss;
  ss << in.rdbuf();
  fs::remove(out);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, ss.str()};
}

const std::string kBench = std::string("OMP_WAIT_POLICY=passive ") + STRAPBENCH_BENCH_EXE;
// A few fast benchmarks of every kind: scalar, both orders, both thread counts, a limit.
const std::string kSmall =
    " '--benchmark_filter=^(scalar/seed/N:1|batch/seed/(epoch|vehicle)/N:7/threads:(1|2)|limit/fma/"
    "threads:1)/"
    "real_time$' --benchmark_min_time=0.001";

TEST(BenchRegistry, EveryKernelScalarAndBatchedOverSizesOrdersAndThreads) {
  const Result r = run(kBench + " --benchmark_filter=. --benchmark_list_tests");
  ASSERT_EQ(r.code, 0) << r.out;
  std::set<std::string> names;
  std::istringstream lines(r.out);
  for (std::string line; std::getline(lines, line);)
    names.insert(line);
  const auto expect = [&](const std::string& name) {
    EXPECT_TRUE(names.count(name + "/real_time")) << name << " is not registered";
  };
  int kernels = 0;
  strapbench::for_each_kernel([&]<class K>() {
    ++kernels;
    const std::string k(K::kInfo.name);
    for (const char* n : {"1", "64", "4096", "65536", "1000000"})
      expect("scalar/" + k + "/N:" + n);
    for (const char* order : {"epoch", "vehicle"})
      for (const char* n : {"1", "7", "64", "512", "4096", "32768", "262144", "1000000"})
        for (const char* t : {"1", "2"})
          expect("batch/" + k + "/" + order + "/N:" + n + "/threads:" + t);
  });
  EXPECT_GT(kernels, 20);
  for (const char* base :
       {"eigen/seed/N:4096", "eigen/seed/N:1000000", "limit/fma/threads:1", "limit/fma/threads:2",
        "limit/triad/threads:1", "limit/triad/threads:2", "omp/fork_join/threads:2"})
    expect(base);
}

TEST(BenchJson, CarriesTheCountersAndTheCensus) {
  const Result r = run(kBench + kSmall + " --benchmark_format=json");
  ASSERT_EQ(r.code, 0) << r.out;
  for (const char* name :
       {"scalar/seed/N:1", "batch/seed/epoch/N:7/threads:1", "batch/seed/epoch/N:7/threads:2",
        "batch/seed/vehicle/N:7/threads:1", "batch/seed/vehicle/N:7/threads:2"}) {
    const auto at = r.out.find(std::string("\"name\": \"") + name + "/real_time\"");
    ASSERT_NE(at, std::string::npos) << name;
    const std::string entry = r.out.substr(at, r.out.find('}', at) - at);
    for (const char* counter : {"\"vsteps/s\"", "\"ns/vstep\"", "\"flops/vstep\"", "\"GFLOP/s\"",
                                "\"frac_fma_peak\"", "\"frac_triad_bw\"", "\"B/vstep\""})
      EXPECT_NE(entry.find(counter), std::string::npos) << name << " lacks " << counter;
    // flops/vstep is the census of the context's "ops/seed".
    std::smatch flops, census;
    ASSERT_TRUE(std::regex_search(entry, flops, std::regex("\"flops/vstep\": ([0-9.e+]+)"))) << entry;
    ASSERT_TRUE(std::regex_search(r.out, census, std::regex("\"ops/seed\": \"([0-9]+) flops"))) << r.out;
    EXPECT_EQ(std::stod(flops[1]), std::stod(census[1])) << name;
  }
  for (const char* context : {"\"fma_peak_GFLOPs_threads1\"", "\"triad_GBs_threads2\"", "\"ops/taylor4\""})
    EXPECT_NE(r.out.find(context), std::string::npos) << context;
}

TEST(BenchJson, GoogleBenchmarksCompareToolReadsIt) {
  const std::string compare = STRAPBENCH_GBENCH_COMPARE, python = STRAPBENCH_SYSTEM_PYTHON3;
  ASSERT_FALSE(compare.empty() || python.empty())
      << "Google Benchmark's compare.py (Debian: libbenchmark-tools, with python3-scipy) was not found at "
         "configure time; scripts/setup.sh installs both";
  const fs::path dir = fs::temp_directory_path() / ("strapbench_compare_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string a = (dir / "a.json").string(), b = (dir / "b.json").string();
  ASSERT_EQ(run(kBench + kSmall + " --benchmark_out_format=json --benchmark_out=" + a).code, 0);
  ASSERT_EQ(run(kBench + kSmall + " --benchmark_format=json --benchmark_out=" + b).code, 0);
  const Result r = run(python + " " + compare + " benchmarks " + a + " " + b);
  fs::remove_all(dir);
  ASSERT_EQ(r.code, 0) << r.out;
  for (const char* name : {"scalar/seed/N:1/real_time", "batch/seed/vehicle/N:7/threads:2/real_time",
                           "limit/fma/threads:1/real_time", "OVERALL_GEOMEAN"})
    EXPECT_NE(r.out.find(name), std::string::npos) << name << " missing from compare.py's table:\n" << r.out;
}

}  // namespace
