#include "strapbench/validate/bench_json.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "strapbench/io/error.hpp"
#include "strapbench/validate/kernel_table.hpp"

namespace strapbench::validate {

namespace {

using nlohmann::json;

/// The document, or io::InputError "path:line:col: not JSON: what" (nlohmann's byte offset turned into a
/// line and column of the text).
json parse_document(const std::string& text, const std::string& path) {
  try {
    return json::parse(text);
  } catch (const json::parse_error& e) {
    long line = 1, col = 1;
    const std::size_t at = e.byte == 0 ? 0 : std::min<std::size_t>(e.byte - 1, text.size());
    for (std::size_t k = 0; k < at; ++k)
      text[k] == '\n' ? (++line, col = 1) : ++col;
    std::string what = e.what();
    const std::size_t colon = what.find(": ", what.find("parse error"));
    what = colon == std::string::npos ? what : what.substr(colon + 2);
    throw io::InputError(path + ":" + std::to_string(line) + ":" + std::to_string(col) +
                         ": not JSON: " + what);
  }
}

/// The member `key` of object `o`, or nullptr.
const json* member(const json& o, const char* key) {
  if (!o.is_object())
    return nullptr;
  const auto it = o.find(key);
  return it == o.end() ? nullptr : &*it;
}

// One kernel benchmark: scalar/K/N:n or batch/K/{vehicle,epoch}/N:n/threads:t, then /real_time.
struct Parsed {
  bool batch = false, vehicle = true;
  std::string kernel;
  long n = 0;
  int threads = 1;
};

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> parts;
  std::stringstream in(s);
  for (std::string p; std::getline(in, p, '/');)
    parts.push_back(p);
  return parts;
}

bool number_after(const std::string& part, const char* prefix, long& out) {
  const std::size_t n = std::char_traits<char>::length(prefix);
  if (part.compare(0, n, prefix) != 0 || part.size() == n)
    return false;
  char* end = nullptr;
  out = std::strtol(part.c_str() + n, &end, 10);
  return *end == '\0' && out > 0;
}

/// Rank for the choice between benchmarks of one kernel: lower is preferred.
double rank(const Parsed& p) {
  return (p.vehicle ? 0 : 1e6) + (p.threads == 1 ? 0 : 1e3) + std::abs(std::log2(double(p.n) / 4096.0)) +
         (p.n < 4096 ? 0 : 1e-3);
}

io::InputError field_error(const std::string& path, const std::string& f, const std::string& what) {
  return io::InputError(path + ": " + f + ": " + what);
}

/// Per kernel benchmark (its run_name): the median aggregate if the file has one, else every iteration's
/// value (their median is taken).
struct Values {
  Parsed p;
  std::vector<double> iterations;
  double median = 0;
  bool has_median = false;
};

/// The kernel benchmark a name (run_name) parts read as, or nullopt for strapbench_bench's own ones;
/// io::InputError at `at` when it is neither.
std::optional<Parsed> parse_name(std::vector<std::string> parts, const std::string& name,
                                 const std::string& at, const std::map<std::string, int>& kernel_index,
                                 const std::string& path) {
  if (!parts.empty() && parts.back() == "real_time")
    parts.pop_back();
  const std::string family = parts.empty() ? "" : parts[0];
  if (family == "limit" || family == "omp" || family == "eigen")
    return std::nullopt;  // strapbench_bench's own, not a kernel's time
  if (family != "scalar" && family != "batch")
    throw field_error(path, at + ".name",
                      "'" + name +
                          "' is not a strapbench_bench benchmark (scalar/K/N:n, "
                          "batch/K/{vehicle,epoch}/N:n/threads:t, eigen/, limit/, omp/)");
  Parsed p;
  p.batch = family == "batch";
  const std::size_t want = p.batch ? 5 : 3;
  long threads = 1;
  const bool shaped = parts.size() == want && number_after(parts[p.batch ? 3 : 2], "N:", p.n) &&
                      (!p.batch || ((parts[2] == "vehicle" || parts[2] == "epoch") &&
                                    number_after(parts[4], "threads:", threads)));
  if (!shaped)
    throw field_error(path, at + ".name",
                      "'" + name + "' is not of the form " +
                          (p.batch ? "batch/K/{vehicle,epoch}/N:n/threads:t" : "scalar/K/N:n"));
  p.kernel = parts[1];
  p.vehicle = !p.batch || parts[2] == "vehicle";
  p.threads = int(threads);
  if (!kernel_index.count(p.kernel))
    throw field_error(path, at + ".name",
                      "unknown kernel '" + p.kernel + "' in '" + name + "' (see strapbench kernels)");
  return p;
}

/// Adds benchmark `i` of the file to `runs` when it is a kernel's timed run (iteration or median).
void read_benchmark(const json& b, std::size_t i, const std::map<std::string, int>& kernel_index,
                    const std::string& path, std::map<std::string, Values>& runs) {
  const std::string at = "benchmarks[" + std::to_string(i) + "]";
  if (!b.is_object())
    throw field_error(path, at, "not an object");
  const json* name_field = member(b, "name");
  if (!name_field || !name_field->is_string())
    throw field_error(path, at + ".name", "missing or not a string");
  const std::string name = name_field->get<std::string>();
  const json* run_name = member(b, "run_name");
  const std::string base = run_name && run_name->is_string() ? run_name->get<std::string>() : name;
  const std::optional<Parsed> p = parse_name(split(base), name, at, kernel_index, path);
  if (!p)
    return;
  const json* err = member(b, "error_occurred");
  if (err && err->is_boolean() && err->get<bool>())
    return;  // a skipped benchmark (SkipWithError) has no time
  const json* type = member(b, "run_type");
  const bool aggregate = type && type->is_string() && type->get<std::string>() == "aggregate";
  const json* agg = member(b, "aggregate_name");
  if (aggregate && !(agg && agg->is_string() && agg->get<std::string>() == "median"))
    return;  // mean, stddev, cv: the median is the one taken
  const json* ns_field = member(b, "ns/vstep");
  const double ns = ns_field && ns_field->is_number() ? ns_field->get<double>() : 0.0;
  if (!(std::isfinite(ns) && ns > 0))
    throw field_error(path, at + ".ns/vstep",
                      "missing, not a number or not positive in '" + name +
                          "' (strapbench_bench sets it on every kernel benchmark)");
  Values& v = runs[base];
  v.p = *p;
  if (aggregate)
    v.median = ns, v.has_median = true;
  else
    v.iterations.push_back(ns);
}

/// Per kernel, the scalar and the batched benchmark of the best rank, each with its median.
void choose_runs(std::map<std::string, Values>& runs, const std::map<std::string, int>& kernel_index,
                 BenchJson& out) {
  const std::size_t n = kernel_table().size();
  out.scalar.resize(n);
  out.batch.resize(n);
  std::vector<double> best_rank_s(n, 1e300), best_rank_b(n, 1e300);
  for (auto& [base, v] : runs) {
    double ns = v.median;
    if (!v.has_median) {
      std::sort(v.iterations.begin(), v.iterations.end());
      const std::size_t m = v.iterations.size();
      ns = m % 2 ? v.iterations[m / 2] : 0.5 * (v.iterations[m / 2 - 1] + v.iterations[m / 2]);
    }
    const int k = kernel_index.at(v.p.kernel);
    const double r = rank(v.p);
    auto& best = v.p.batch ? best_rank_b[k] : best_rank_s[k];
    if (r < best) {
      best = r;
      (v.p.batch ? out.batch : out.scalar)[k] = {base, ns};
    }
  }
}

/// The machine of the file's `context`: host, CPUs, clock and date, as far as given.
std::string machine_of(const json& doc) {
  const json* ctx = member(doc, "context");
  auto text_of = [&](const char* key) {
    const json* j = ctx ? member(*ctx, key) : nullptr;
    if (j && j->is_string())
      return j->get<std::string>();
    if (j && j->is_number()) {
      std::ostringstream o;
      o << j->get<double>();
      return o.str();
    }
    return std::string();
  };
  const std::string host = text_of("host_name"), cpus = text_of("num_cpus"), mhz = text_of("mhz_per_cpu"),
                    date = text_of("date");
  return (host.empty() ? "unknown host" : "host " + host) +
         (cpus.empty() ? std::string() : ", " + cpus + " CPUs") +
         (mhz.empty() ? std::string() : " at " + mhz + " MHz") + (date.empty() ? std::string() : ", " + date);
}

}  // namespace

BenchJson parse_bench_json(const std::string& text, const std::string& path) {
  const json doc = parse_document(text, path);
  const json* benchmarks = member(doc, "benchmarks");
  if (!benchmarks || !benchmarks->is_array())
    throw field_error(path, "benchmarks",
                      "missing or not an array (not Google Benchmark JSON: write it with "
                      "strapbench_bench --benchmark_format=json or --benchmark_out=FILE)");
  const auto& table = kernel_table();
  std::map<std::string, int> kernel_index;
  for (std::size_t k = 0; k < table.size(); ++k)
    kernel_index[std::string(table[k].info->name)] = int(k);
  std::map<std::string, Values> runs;
  for (std::size_t i = 0; i < benchmarks->size(); ++i)
    read_benchmark((*benchmarks)[i], i, kernel_index, path, runs);
  if (runs.empty())
    throw field_error(path, "benchmarks", "no scalar/ or batch/ kernel benchmark with a time in it");
  BenchJson out;
  out.path = path;
  choose_runs(runs, kernel_index, out);
  out.machine = machine_of(doc);
  return out;
}

BenchJson read_bench_json(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw io::InputError("--bench-json " + path + ": cannot open the file");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_bench_json(text.str(), path);
}

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  std::string name, family, model;
  auto value = [](const std::string& line) {
    const std::size_t colon = line.find(':');
    std::string v = colon == std::string::npos ? "" : line.substr(colon + 1);
    v.erase(0, std::min(v.size(), v.find_first_not_of(" \t")));
    return v;
  };
  for (std::string line; std::getline(in, line) && line.find_first_not_of(" \t") != std::string::npos;) {
    if (line.rfind("model name", 0) == 0)
      name = value(line);
    else if (line.rfind("cpu family", 0) == 0)
      family = value(line);
    else if (line.rfind("model", 0) == 0 && line.find(':') != std::string::npos &&
             line.substr(0, line.find(':')).find_first_not_of("model \t") == std::string::npos)
      model = value(line);
  }
  if (name.empty())
    return "unknown CPU";
  // A VM may name only the line ("AMD EPYC"): family and model tell the generation (family 26 is Zen 5).
  return family.empty() ? name : name + " (family " + family + ", model " + model + ")";
}

}  // namespace strapbench::validate
