// io/imu_text/{parse,format}: std::from_chars / std::to_chars over a buffer in memory; .../read_file and
// .../write_file the same through a file (the page cache: what a re-read costs), .../stream_file the read a
// chunk at a time (io::ImuStream); io/imu_npy/... the binary
// format; io/raw/... one fread or fwrite of the very bytes of those files, the floor the others compare to.
// Counters: MB/s of file bytes, samples/s (600 000 samples: 10 min at 1 kHz, the size issue 19 names).
#include "io_bench.hpp"

#include <unistd.h>

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "strapbench/io/imu_file.hpp"
#include "strapbench/io/imu_stream.hpp"

namespace strapbench::bench {
namespace {

constexpr std::size_t kSamples = 600000;
constexpr double kRate = 1000.0;

/// A 1 kHz IMU on a coning, accelerating motion: numbers of every magnitude an IMU file holds.
struct Data {
  std::vector<io::ImuRecord> records;
  std::string text;
  std::string dir, text_path, npy_path, raw_path;
  std::size_t npy_bytes = 0;
  Data() {
    records.reserve(kSamples);
    const double dt = 1.0 / kRate;
    for (std::size_t k = 1; k <= kSamples; ++k) {
      const double t = double(k) * dt;
      records.push_back({t,
                         {1e-3 * std::sin(2.1 * t) * dt, 1e-3 * std::cos(2.1 * t) * dt, 7.292115e-5 * dt},
                         {0.3 * std::cos(0.7 * t) * dt, 0.01 * std::sin(t) * dt, -9.80665 * dt}});
    }
    text = io::format_imu(records);
    dir = (std::filesystem::temp_directory_path() / ("strapbench_io_bench_" + std::to_string(::getpid())))
              .string();
    std::filesystem::create_directories(dir);
    text_path = dir + "/imu.txt", npy_path = dir + "/imu.npy", raw_path = dir + "/raw.bin";
    io::write_imu_file(text_path, records);
    io::write_imu_file(npy_path, records);
    npy_bytes = std::filesystem::file_size(npy_path);
  }
  ~Data() { std::filesystem::remove_all(dir); }
};

Data& data() {
  static Data d;
  return d;
}

void set_rates(benchmark::State& st, std::size_t bytes) {
  st.counters["MB/s"] =
      benchmark::Counter(double(bytes) * 1e-6, benchmark::Counter::kIsIterationInvariantRate);
  st.counters["samples/s"] =
      benchmark::Counter(double(kSamples), benchmark::Counter::kIsIterationInvariantRate);
  st.counters["bytes"] = double(bytes);
}

io::ImuReadOptions options() {
  io::ImuReadOptions o;
  o.t0 = 0.0;
  return o;
}

void bm_parse_text(benchmark::State& st) {
  Data& d = data();
  for (auto _ : st) {
    auto r = io::parse_imu_text(d.text, "mem", options());
    benchmark::DoNotOptimize(r.data());
  }
  set_rates(st, d.text.size());
}

void bm_format_text(benchmark::State& st) {
  Data& d = data();
  for (auto _ : st) {
    std::string s = io::format_imu(d.records);
    benchmark::DoNotOptimize(s.data());
  }
  set_rates(st, d.text.size());
}

void bm_read_file(benchmark::State& st, bool npy) {
  Data& d = data();
  for (auto _ : st) {
    auto r = io::read_imu_file(npy ? d.npy_path : d.text_path, options());
    benchmark::DoNotOptimize(r.data());
  }
  set_rates(st, npy ? d.npy_bytes : d.text.size());
}

void bm_write_file(benchmark::State& st, bool npy) {
  Data& d = data();
  const std::string p = d.dir + (npy ? "/out.npy" : "/out.txt");
  for (auto _ : st)
    io::write_imu_file(p, d.records);
  set_rates(st, npy ? d.npy_bytes : d.text.size());
}

/// The same file read a chunk at a time through io::ImuStream (what `mechanize` does): the same checks,
/// one reused buffer.
void bm_stream_file(benchmark::State& st, bool npy) {
  Data& d = data();
  for (auto _ : st) {
    io::ImuStream s(npy ? d.npy_path : d.text_path, options());
    std::size_t n = 0;
    for (std::span<const io::ImuRecord> r; !(r = s.next()).empty();)
      n += r.size();
    if (n != kSamples)
      st.SkipWithError("wrong record count");
    benchmark::DoNotOptimize(n);
  }
  set_rates(st, npy ? d.npy_bytes : d.text.size());
}

/// One fread of a file of `bytes` into a buffer allocated once (the floor for reading those bytes).
void bm_fread(benchmark::State& st, bool npy) {
  Data& d = data();
  const std::string& p = npy ? d.npy_path : d.text_path;
  const std::size_t bytes = npy ? d.npy_bytes : d.text.size();
  std::vector<char> buf(bytes + 1);
  for (auto _ : st) {
    std::FILE* f = std::fopen(p.c_str(), "rb");
    const std::size_t got = std::fread(buf.data(), 1, buf.size(), f);
    std::fclose(f);
    if (got != bytes)
      st.SkipWithError("short read");
    benchmark::DoNotOptimize(buf.data());
  }
  set_rates(st, bytes);
}

/// One fwrite of the same bytes (the text, or the .npy's size of the records) to a fresh file.
void bm_fwrite(benchmark::State& st, bool npy) {
  Data& d = data();
  const char* bytes = npy ? reinterpret_cast<const char*>(d.records.data()) : d.text.data();
  const std::size_t n = npy ? kSamples * sizeof(io::ImuRecord) : d.text.size();  // .npy: its data block
  for (auto _ : st) {
    std::FILE* f = std::fopen(d.raw_path.c_str(), "wb");
    const std::size_t put = std::fwrite(bytes, 1, n, f);
    std::fclose(f);
    if (put != n)
      st.SkipWithError("short write");
  }
  set_rates(st, n);
}

template <class F>
void add(const std::string& name, F&& f) {
  benchmark::RegisterBenchmark(name.c_str(), std::forward<F>(f))
      ->UseRealTime()
      ->Unit(benchmark::kMillisecond);
}

}  // namespace

void register_io_benchmarks() {
  add("io/imu_text/parse", bm_parse_text);
  add("io/imu_text/format", bm_format_text);
  for (const bool npy : {false, true}) {
    const std::string kind = npy ? "imu_npy" : "imu_text";
    add("io/" + kind + "/read_file", [npy](benchmark::State& st) { bm_read_file(st, npy); });
    add("io/" + kind + "/stream_file", [npy](benchmark::State& st) { bm_stream_file(st, npy); });
    add("io/" + kind + "/write_file", [npy](benchmark::State& st) { bm_write_file(st, npy); });
    add("io/raw/fread_" + kind + "_bytes", [npy](benchmark::State& st) { bm_fread(st, npy); });
    add("io/raw/fwrite_" + kind + "_bytes", [npy](benchmark::State& st) { bm_fwrite(st, npy); });
  }
}

}  // namespace strapbench::bench
