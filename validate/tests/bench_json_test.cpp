// The reader of strapbench_bench's Google Benchmark JSON (bench_json.hpp): which benchmark each kernel's
// times come from (median aggregate before iterations, vehicle-major and one thread before the others, N
// nearest 4096), and an error naming the file and the field for every malformed input.
#include <gtest/gtest.h>

#include <string>

#include "kernel_index.hpp"
#include "strapbench/io/error.hpp"
#include "strapbench/validate/bench_json.hpp"
#include "strapbench/validate/kernel_table.hpp"

namespace strapbench::validate {
namespace {

using test::kernel_index;

// One benchmark entry as Google Benchmark 1.7 writes it (counters as top-level fields).
std::string entry(const std::string& name, double ns, const std::string& type = "iteration",
                  const std::string& aggregate = "") {
  std::string run = name;
  if (!aggregate.empty())
    run = name.substr(0, name.rfind('_'));
  return "{\"name\": \"" + name + "\", \"family_index\": 3, \"run_name\": \"" + run + "\", \"run_type\": \"" +
         type + "\"," + (aggregate.empty() ? "" : " \"aggregate_name\": \"" + aggregate + "\",") +
         " \"repetitions\": 3, \"iterations\": 120, \"real_time\": 1.5e+03, \"cpu_time\": 1.49e+03,"
         " \"time_unit\": \"us\", \"flops/vstep\": 614, \"ns/vstep\": " +
         std::to_string(ns) + ", \"vsteps/s\": 1.0e+07, \"threads\": 1}";
}

std::string file(const std::string& entries) {
  return "{\n  \"context\": {\"date\": \"2026-12-15T13:00:00+00:00\", \"host_name\": \"vm1\", \"num_cpus\": "
         "2,"
         " \"mhz_per_cpu\": 2600, \"library_build_type\": \"release\"},\n  \"benchmarks\": [\n" +
         entries + "\n  ]\n}\n";
}

TEST(BenchJson, TakesTheMedianAndThePreferredBenchmarkOfEachKernel) {
  const std::string text =
      file(entry("limit/fma/threads:1/real_time", 0.5) + ",\n" + entry("scalar/seed/N:4096/real_time", 80.0) +
           ",\n" + entry("scalar/seed/N:4096/real_time", 76.0) + ",\n" +
           entry("scalar/seed/N:4096/real_time", 90.0) + ",\n" +
           entry("scalar/seed/N:4096/real_time_mean", 82.0, "aggregate", "mean") + ",\n" +
           entry("scalar/seed/N:4096/real_time_median", 79.0, "aggregate", "median") + ",\n" +
           entry("scalar/seed/N:64/real_time", 70.0) + ",\n" +
           entry("batch/seed/epoch/N:4096/threads:1/real_time", 20.0) + ",\n" +
           entry("batch/seed/vehicle/N:4096/threads:2/real_time", 6.0) + ",\n" +
           entry("batch/seed/vehicle/N:65536/threads:1/real_time", 13.0) + ",\n" +
           entry("batch/seed/vehicle/N:512/threads:1/real_time", 11.5) + ",\n" +
           entry("scalar/quat4/N:1/real_time", 140.0) + ",\n" + entry("scalar/quat4/N:1/real_time", 150.0) +
           ",\n" + entry("scalar/quat4/N:1/real_time", 145.0) + ",\n" +
           entry("eigen/seed/N:4096/real_time", 300.0));
  const BenchJson b = parse_bench_json(text, "b.json");
  const int seed = kernel_index("seed"), quat4 = kernel_index("quat4"), dcm = kernel_index("dcm4-exact");
  // The median aggregate, not the mean nor an iteration; N = 4096 before N = 64.
  EXPECT_EQ(b.scalar[seed].benchmark, "scalar/seed/N:4096/real_time");
  EXPECT_DOUBLE_EQ(b.scalar[seed].ns_per_vstep, 79.0);
  // Vehicle-major and one thread first, then the N nearest 4096 (512 is 3 octaves off, 65536 four).
  EXPECT_EQ(b.batch[seed].benchmark, "batch/seed/vehicle/N:512/threads:1/real_time");
  EXPECT_DOUBLE_EQ(b.batch[seed].ns_per_vstep, 11.5);
  // Repetitions without aggregates: their median.
  EXPECT_DOUBLE_EQ(b.scalar[quat4].ns_per_vstep, 145.0);
  EXPECT_EQ(b.batch[quat4].benchmark, "");
  EXPECT_EQ(b.scalar[dcm].ns_per_vstep, 0.0);
  EXPECT_EQ(b.machine, "host vm1, 2 CPUs at 2600 MHz, 2026-12-15T13:00:00+00:00");
}

TEST(BenchJson, EachBadInputNamesTheFileAndTheField) {
  const struct {
    std::string text, message;
  } bad[] = {
      {"{\"benchmarks\": [", "b.json:1:17: not JSON: syntax error while parsing value - unexpected end of input"},
      {"{\"benchmarks\": []}\n,", "b.json:2:1: not JSON: syntax error while parsing value - unexpected ','; "
                                "expected end of input"},
      {"[1, 2]", "b.json: benchmarks: missing or not an array"},
      {"{\"benchmarks\": [{\"name\": \"\\u12zz\"}]}",
       "b.json:1:31: not JSON: syntax error while parsing value - invalid string: '\\u' must be followed by 4 hex "
       "digits"},
      {file(entry("scalar/nosuch/N:4096/real_time", 1.0)),
       "b.json: benchmarks[0].name: unknown kernel 'nosuch' in 'scalar/nosuch/N:4096/real_time'"},
      {file(entry("BM_memcpy/32k", 1.0)),
       "b.json: benchmarks[0].name: 'BM_memcpy/32k' is not a strapbench_bench"},
      {file(entry("batch/seed/sideways/N:64/threads:1/real_time", 1.0)),
       "b.json: benchmarks[0].name: 'batch/seed/sideways/N:64/threads:1/real_time' is not of the form"},
      {file(entry("limit/fma/threads:1/real_time", 1.0) + ", " + entry("scalar/seed/N:64/real_time", -3.0)),
       "b.json: benchmarks[1].ns/vstep: missing, not a number or not positive in "
       "'scalar/seed/N:64/real_time'"},
      {file(entry("limit/fma/threads:1/real_time", 1.0)), "b.json: benchmarks: no scalar/ or batch/ kernel"},
  };
  for (const auto& c : bad) {
    try {
      parse_bench_json(c.text, "b.json");
      ADD_FAILURE() << "accepted: " << c.message;
    } catch (const io::InputError& e) {
      EXPECT_EQ(std::string(e.what()).rfind(c.message, 0), 0u) << e.what();
    }
  }
  EXPECT_THROW(read_bench_json("/nonexistent/b.json"), io::InputError);
}

TEST(BenchJson, ReadsStringsNumbersAndLiteralsOfTheWholeGrammar) {
  // Escapes, exponents, nested containers and literals in fields the reader skips must not trip it.
  const std::string text =
      "{\"context\": {\"host_name\": \"a\\\"b\\\\c\\u00e9\", \"caches\": [{\"size\": 3.2e+04, \"x\": null,"
      " \"y\": true, \"z\": false}]}, \"benchmarks\": [" +
      entry("scalar/seed/N:1/real_time", 2.5e2) + "]}";
  const BenchJson b = parse_bench_json(text, "b.json");
  EXPECT_DOUBLE_EQ(b.scalar[kernel_index("seed")].ns_per_vstep, 250.0);
  EXPECT_EQ(b.machine, "host a\"b\\c\xc3\xa9");
}

TEST(BenchJson, CpuModelIsNamed) {
  EXPECT_FALSE(cpu_model().empty());
}

}  // namespace
}  // namespace strapbench::validate
