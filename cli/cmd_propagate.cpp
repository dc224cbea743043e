// strapbench propagate: many vehicles at once through one catalogue kernel, on the batch engine
// (structure of arrays, AVX-512 packs, OpenMP threads). Same kernel source as `mechanize`.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "agree.hpp"
#include "commands.hpp"
#include "memory.hpp"
#include "options.hpp"
#include "pole.hpp"
#include "strapbench/engine/catalogue_batches.hpp"
#include "strapbench/io/error.hpp"
#include "strapbench/io/imu_file.hpp"
#include "strapbench/io/nav_file.hpp"
#include "strapbench/io/record_checks.hpp"
#include "strapbench/io/text_table.hpp"
#include "strapbench/kernels/catalogue.hpp"
#include "strapbench/parallel/world.hpp"

namespace strapbench::cli {

namespace {
constexpr const char* kUsage =
    "strapbench propagate (--init STATE --n N | --init-file FILE) (--imu FILE | --imu-each PATTERN) "
    "[options]";
constexpr const char* kFooter =
    R"(Output without --out or --out-file: the final state of every vehicle, one line each in vehicle order
(navigation file columns). Vehicles whose state became NaN or infinite are listed on standard error with
the first one's epoch (the end of the block where it was found) and field (exit code 1); the others are
unaffected by them. Their --out files are not written; nor is an --out-file that would hold them.
A kernel that keeps NED (every kernel but seed-wander) is refused (exit 2) a vehicle that starts within its
pole distance (`strapbench kernels`, column pole[m]); tracks that reach the pole later are not checked here
(mechanize checks every epoch).

Under an MPI launcher (`mpirun -np R strapbench propagate ...`, build with STRAPBENCH_MPI) the ranks share
the vehicles in whole blocks of --vehicle-block; each rank reads the shared IMU file or its own vehicles'
--imu-each files and writes its own vehicles' --out files; rank 0 prints the final states and the report.
The same bytes as one process.
)";

/// propagate's command line.
struct PropagateOptions {
  InitOptions init;
  std::size_t n = 1;
  ImuOptions imu;
  std::optional<std::string> imu_each;
  std::string kernel = "seed";
  int threads = 0;
  std::string order = "vehicle";
  std::size_t block = 256;
  std::optional<std::string> out, out_file;
  std::size_t every = 1;
  NavFormatOption format;
  bool timing = false;
  std::size_t vehicle_block = 1024;
  std::optional<double> max_memory;
  GpsStartOption gps_start;
  GravityOption gravity;

  void add(CLI::App& app);
};

void PropagateOptions::add(CLI::App& app) {
  constexpr std::uint64_t kMost = 999999999999;  // below 10^12
  init.add(app, ", N copies (--n)", "one vehicle per line of a navigation file");
  app.add_option("--n", n, "number of vehicles with --init")
      ->type_name("N")
      ->transform(whole_number(1, kMost))
      ->capture_default_str()
      ->group("initial state");
  imu.add(app, "; one file shared by every vehicle");
  add_text(
      app, "--imu-each", imu_each,
      "one IMU file per vehicle: PATTERN with {} replaced by the vehicle index 0..N-1 (the --imu format)")
      ->type_name("PATTERN")
      ->group("IMU input");
  add_kernel(app, kernel);
  add_threads(app, threads, 0, "OpenMP threads; 0: OMP_NUM_THREADS, or every core");
  app.add_option("--order", order,
                 "vehicle: each pack of 8 runs a block of epochs with its state in registers; epoch: every "
                 "vehicle advances one epoch at a time (what an on-line filter does)")
      ->type_name("ORDER")
      ->check(CLI::Validator(
          [](std::string& text) -> std::string {
            return text == "vehicle" || text == "epoch" ? std::string() : "'vehicle' or 'epoch'";
          },
          ""))
      ->capture_default_str();
  app.add_option(
         "--block", block,
         "epochs per block in vehicle order (memory N*E*56 bytes per sample); blocks also end at every "
         "output epoch")
      ->type_name("E")
      ->transform(whole_number(1, kMost))
      ->capture_default_str();
  add_text(
      app, "--out", out,
      "write DIR/vehicle_<i>.nav for every vehicle (every --every-th epoch, the initial first), buffered "
      "(at most 2^20 records) and appended as the run goes, renamed when it ends")
      ->type_name("DIR")
      ->group("output");
  add_text(app, "--out-file", out_file,
           "one file instead: per output epoch one line per vehicle (vehicle order), written as each output "
           "epoch is reached, renamed into place when the run ends (one process only)")
      ->type_name("FILE")
      ->group("output");
  app.add_option("--every", every, "with --out or --out-file: output every K-th epoch")
      ->type_name("K")
      ->transform(whole_number(1, kMost))
      ->capture_default_str()
      ->group("output");
  format.add(app,
             "the navigation output's format (standard output, --out, --out-file): text (10 columns, the "
             "default) or kf-gins (11: GPS week, seconds of week, then the same nine)");
  app.add_flag("--timing", timing, "print the propagation rate (vehicle-steps per second) on standard error");
  app.add_option("--vehicle-block", vehicle_block,
                 "vehicles per block of the decomposition over MPI ranks (no effect on the result)")
      ->type_name("V")
      ->transform(whole_number(1, kMost))
      ->capture_default_str();
  add_max_memory(app, max_memory, "a run");
  gps_start.add(app);
  gravity.add(app);
}

struct Vehicle {
  io::NavRecord init;
  std::vector<double> times;               ///< time tag of each sample
  std::vector<Increment<double>> samples;  ///< empty when the IMU stream is shared
};

/// Refuses, before anything is allocated, a run whose memory would exceed the limit: per vehicle its initial
/// record, its state rows in the engine and a copy, a block of increments and its IMU stream (per-vehicle
/// files), plus the shared IMU stream, its block (one pack: batch/increment_block.hpp) and the --out buffer.
/// With MPI ranks, `n_total` is the run's vehicles and `mine` this rank's (the memory is this machine's).
void check_memory(std::size_t n_total, std::size_t mine, int samples, std::size_t block, double imu_samples,
                  bool shared, double buffer, const MemoryLimit& limit) {
  const std::size_t n = mine;
  const double per_sample = double(sizeof(io::ImuRecord) + sizeof(Increment<double>));
  const double fixed = double(sizeof(io::NavRecord)) +
                       2.0 * 8.0 * double(batch::field_count<NavState<double>>() + 1) +
                       (shared ? 0.0 : per_sample * imu_samples / std::max<double>(1.0, double(n)));
  const double lane_epoch = 8.0 * samples * double(batch::field_count<Increment<double>>());
  const double per_epoch = shared ? 0.0 : lane_epoch;  // per vehicle
  const double once =
      (shared ? per_sample * imu_samples + lane_epoch * double(batch::kPack * block) : 0.0) + buffer;
  const double need = once + double(n) * (fixed + per_epoch * double(block));
  char detail[200];
  std::snprintf(detail, sizeof detail, "%s%.0f B per vehicle, and %.0f B per epoch of --block %zu",
                n == n_total ? "" : ("this rank's " + std::to_string(n) + " vehicles; ").c_str(), fixed,
                per_epoch, block);
  const double fit = shared ? 0.0 : ((limit.bytes - once) / double(n) - fixed) / per_epoch;
  require_memory("--n " + std::to_string(n_total), need, detail, limit,
                 fit >= 1 ? "--block " + std::to_string(std::size_t(fit)) + " would fit"
                          : "no --block fits: fewer vehicles per run");
}

/// The first field of a record that is not finite ("" when all are), for the non-finite report.
std::string nonfinite_field(const io::NavRecord& r) {
  const double v[] = {r.lat_deg, r.lon_deg, r.h, r.v_N, r.v_E, r.v_D, r.roll_deg, r.pitch_deg, r.yaw_deg};
  const char* names[] = {"lat", "lon", "h", "vN", "vE", "vD", "roll", "pitch", "yaw"};
  for (int f = 0; f < 9; ++f)
    if (!std::isfinite(v[f])) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%s = %g", names[f], v[f]);
      return buf;
    }
  return "its history (the next update's input)";
}

/// --out: every vehicle's track, buffered and appended to DIR/vehicle_<i>.nav.tmp when the buffer holds
/// kBufferRecords records, so that memory stays bounded whatever the epochs; renamed when the run ends.
class TrackWriter {
 public:
  static constexpr std::size_t kBufferRecords = std::size_t(1) << 20;  // 80 MB of records
  TrackWriter(std::string dir, std::size_t first, std::size_t n, io::FileFormat format,
              const io::GpsClock& clock)
      : dir_(std::move(dir)), first_(first), buf_(n), format_(format), clock_(clock) {}
  void add(std::size_t i, const io::NavRecord& r) {
    buf_[i].push_back(r);
    if (++held_ >= kBufferRecords)
      flush();
  }
  void flush() {
    for (std::size_t i = 0; i < buf_.size(); ++i) {
      if (buf_[i].empty())
        continue;
      const std::string tmp = path(i) + ".tmp";
      std::FILE* f = std::fopen(tmp.c_str(), started_ ? "ab" : "wb");
      const std::string text = io::format_nav(buf_[i], format_, clock_);
      if (!f || std::fwrite(text.data(), 1, text.size(), f) != text.size() || std::fclose(f) != 0)
        throw io::InputError(io::where(path(i), 0, "cannot write"));
      buf_[i].clear();
      buf_[i].shrink_to_fit();
    }
    held_ = 0;
    started_ = true;
  }
  /// Renames the finite vehicles' files into place; removes the others' (nothing half-done).
  void finish(const std::vector<bool>& bad) {
    flush();
    for (std::size_t i = 0; i < buf_.size(); ++i) {
      const std::string tmp = path(i) + ".tmp";
      if (bad[i] ? std::remove(tmp.c_str()) != 0 : std::rename(tmp.c_str(), path(i).c_str()) != 0)
        throw io::InputError(io::where(path(i), 0, "cannot replace"));
    }
  }

 private:
  std::string path(std::size_t i) const { return dir_ + "/vehicle_" + std::to_string(first_ + i) + ".nav"; }
  std::string dir_;
  std::size_t first_;
  std::vector<std::vector<io::NavRecord>> buf_;
  io::FileFormat format_;
  io::GpsClock clock_;
  std::size_t held_ = 0;
  bool started_ = false;
};

std::string expand(const std::string& pattern, std::size_t i) {
  const auto at = pattern.find("{}");
  if (at == std::string::npos)
    throw io::InputError("--imu-each: the pattern needs a {} for the vehicle index");
  return pattern.substr(0, at) + std::to_string(i) + pattern.substr(at + 2);
}

/// This rank's vehicles, `first` … `first + inits.size() − 1` of the run, through kernel K; per-vehicle files
/// written here (or one --out-file, one process), the final states and the non-finite vehicles gathered to
/// rank 0 in vehicle order. Output is streamed: per output epoch (--out-file) or per buffer (--out).
/// Collective.
template <class K>
int propagate(std::size_t n_total, std::size_t first, const std::vector<io::NavRecord>& inits,
              const std::vector<std::vector<io::ImuRecord>>& imu,
              const std::vector<std::vector<Increment<double>>>& incs,
              const std::vector<Increment<double>>& previous, bool shared, batch::Order order, int threads,
              std::size_t block, const std::optional<std::string>& out,
              const std::optional<std::string>& out_file, std::size_t every, bool timing,
              const std::string& kernel, io::FileFormat format, const io::GpsClock& clock) {
  constexpr std::size_t S = K::kSamples;
  const std::size_t n = inits.size();
  std::size_t local_samples = std::numeric_limits<std::uint64_t>::max();
  for (const auto& v : incs)
    local_samples = std::min(local_samples, v.size());
  const std::size_t samples = parallel::min(local_samples);  // over every rank's streams
  std::uint64_t uneven = 0;
  for (const auto& v : incs)
    uneven += v.size() != samples;
  const std::size_t epochs = samples / S;
  if ((samples % S != 0 || parallel::sum(uneven) != 0) && parallel::root())
    std::fprintf(stderr, "strapbench propagate: note: %zu sample(s) per vehicle used (%zu epochs of %zu)\n",
                 epochs * S, epochs, S);

  std::vector<NavState<double>> states;
  states.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    NavState<double> s = io::to_state(inits[i]);
    if (!previous.empty()) {  // --first-sample history: each stream's first record, the previous sample
      const Increment<double>& p = previous[shared ? 0 : i];
      s.dtheta_prev = p.dtheta, s.dvel_prev = p.dvel, s.dt_prev = p.dt;
    }
    states.push_back(s);
  }
  batch::VehicleBatch<K> b(states, {.threads = threads});

  const bool tracks = out || out_file;
  std::optional<TrackWriter> writer;
  if (out) {
    writer.emplace(*out, first, n, format, clock);
    for (std::size_t i = 0; i < n; ++i)
      writer->add(i, inits[i]);
  }
  std::FILE* stream = nullptr;
  const std::string stream_tmp = out_file ? *out_file + ".tmp" : "";
  auto write_epoch = [&](auto&& time_of) {  // --out-file: one line per vehicle, vehicle order
    std::vector<io::NavRecord> recs(n);
    for (std::size_t i = 0; i < n; ++i)
      recs[i] = time_of(i);
    std::string text = io::format_nav(recs, format, clock);
    if (std::ftell(stream) > 0 && !text.empty() && text[0] == '#')
      text.erase(0, text.find('\n') + 1);  // the column header once, at the top
    if (std::fwrite(text.data(), 1, text.size(), stream) != text.size())
      throw io::InputError(io::where(*out_file, 0, "write failed"));
  };
  if (out_file) {
    stream = std::fopen(stream_tmp.c_str(), "wb");
    if (!stream)
      throw io::InputError(io::where(*out_file, 0, "cannot write"));
    write_epoch([&](std::size_t i) { return inits[i]; });
  }
  // Blocks end at every output epoch and hold at most --block epochs: the memory is that of one block.
  const std::size_t chunk = std::max<std::size_t>(1, block);
  const std::size_t stride = tracks ? every : epochs;
  // The first vehicle found non-finite: at the end of the block where the engine's record shows it.
  std::size_t known_bad = b.nonfinite_count(), bad_epoch = 0, bad_vehicle = 0;
  std::string bad_what;
  bool bad_found = known_bad > 0;
  if (bad_found) {
    const auto flags = b.nonfinite();
    bad_vehicle = std::size_t(std::find(flags.begin(), flags.end(), true) - flags.begin());
    bad_what = nonfinite_field(inits[bad_vehicle]);
  }
  const auto t0 = std::chrono::steady_clock::now();
  double busy = 0.0;
  batch::IncrementBlock in;
  for (std::size_t e0 = 0; n > 0 && e0 < epochs;) {
    const std::size_t next_output = std::min(epochs, (e0 / stride + 1) * stride);
    const std::size_t ne = std::min(chunk, next_output - e0);
    if (in.epochs() != ne)  // one block, reused: allocated at most three times; one pack for a shared stream
      in = shared ? b.make_shared_increments(ne) : b.make_increments(ne);
    for (std::size_t k = 0; k < ne * S; ++k) {
      if (shared) {
        in.set_all(k, incs[0][e0 * S + k]);
      } else {
        for (std::size_t i = 0; i < n; ++i)
          in.set(i, k, incs[i][e0 * S + k]);
      }
    }
    const auto s0 = std::chrono::steady_clock::now();
    b.run(in, order);
    busy += std::chrono::duration<double>(std::chrono::steady_clock::now() - s0).count();
    e0 += ne;
    const std::size_t last = e0 * S - 1;  // the sample that closes this block
    if (!bad_found && b.nonfinite_count() > known_bad) {
      const auto flags = b.nonfinite();
      bad_found = true;
      bad_epoch = e0;
      bad_vehicle = std::size_t(std::find(flags.begin(), flags.end(), true) - flags.begin());
      bad_what = nonfinite_field(io::to_record(imu[shared ? 0 : bad_vehicle][last].t, b.state(bad_vehicle)));
    }
    if (tracks && (e0 % every == 0 || e0 == epochs)) {
      auto rec = [&](std::size_t i) { return io::to_record(imu[shared ? 0 : i][last].t, b.state(i)); };
      if (writer)
        for (std::size_t i = 0; i < n; ++i)
          writer->add(i, rec(i));
      if (stream)
        write_epoch(rec);
    }
  }
  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  busy = parallel::max(busy);  // the slowest rank's
  const double total_max = parallel::max(total);
  if (timing && parallel::root()) {
    const std::string where = parallel::size() > 1 ? std::to_string(parallel::size()) + " rank(s) x " +
                                                         std::to_string(b.thread_count()) + " thread(s)"
                                                   : std::to_string(b.thread_count()) + " thread(s)";
    std::fprintf(stderr,
                 "strapbench propagate: %s, %zu vehicles x %zu epochs on %s, %s order: %.3g vehicle-steps/s "
                 "in the engine (%.3g s), %.3g s with filling the blocks%s\n",
                 kernel.c_str(), n_total, epochs, where.c_str(),
                 order == batch::Order::vehicle_major ? "vehicle" : "epoch",
                 double(n_total) * double(epochs) / busy, busy, total_max, tracks ? " and writing" : "");
  }

  const std::vector<bool> bad_mine = b.nonfinite();
  if (writer)
    writer->finish(bad_mine);
  if (stream) {
    const bool ok = std::fclose(stream) == 0;
    if (!ok || bad_found ? std::remove(stream_tmp.c_str()) != 0 || !ok
                         : std::rename(stream_tmp.c_str(), out_file->c_str()) != 0)
      throw io::InputError(io::where(*out_file, 0, "cannot write"));
  }
  if (!tracks) {
    constexpr std::size_t kRecord = sizeof(io::NavRecord) / sizeof(double);
    static_assert(sizeof(io::NavRecord) == kRecord * sizeof(double), "a record is its doubles");
    std::vector<double> mine(n * kRecord);
    for (std::size_t i = 0; i < n; ++i) {
      const double t = epochs ? imu[shared ? 0 : i][epochs * S - 1].t : inits[i].t;
      const io::NavRecord r = io::to_record(t, b.state(i));
      std::memcpy(mine.data() + i * kRecord, &r, sizeof r);
    }
    const std::vector<double> all = parallel::gather(mine, false);  // vehicle order: rank order
    std::vector<io::NavRecord> finals(all.size() / kRecord);
    if (!finals.empty())
      std::memcpy(finals.data(), all.data(), finals.size() * sizeof(io::NavRecord));
    if (parallel::root())
      std::fputs(io::format_nav(finals, format, clock).c_str(), stdout);
  }
  std::vector<std::uint8_t> flags(n);
  for (std::size_t i = 0; i < n; ++i)
    flags[i] = bad_mine[i];
  const std::vector<std::uint8_t> bad = parallel::gather(flags, false);
  const std::uint64_t count = parallel::sum(std::uint64_t(std::count(flags.begin(), flags.end(), 1)));
  // Each rank's first non-finite vehicle (epoch, global index), to rank 0: the run's earliest is named.
  const double first_mine[2] = {bad_found ? double(bad_epoch) : -1.0, double(first + bad_vehicle)};
  const std::vector<double> firsts = parallel::gather(first_mine, false);
  std::size_t pick = firsts.size();
  for (std::size_t r = 0; r + 1 < firsts.size(); r += 2)
    if (firsts[r] >= 0 && (pick == firsts.size() || firsts[r] < firsts[pick]))
      pick = r;
  if (count && parallel::root()) {
    std::string list;
    std::size_t listed = 0;
    for (std::size_t i = 0; i < bad.size() && listed < 20; ++i)
      if (bad[i])
        list += (listed++ ? ", " : "") + std::to_string(i);
    std::string where;
    if (pick < firsts.size()) {
      const std::size_t e = std::size_t(firsts[pick]), v = std::size_t(firsts[pick + 1]);
      where = e == 0 ? "; vehicle " + std::to_string(v) + " from its initial state (" + bad_what + ")"
                     : "; the first, vehicle " + std::to_string(v) + ", found at the end of epoch " +
                           std::to_string(e) + (firsts.size() == 2 ? " (" + bad_what + ")" : "");
    }
    std::fprintf(stderr, "strapbench propagate: %llu vehicle(s) became non-finite: %s%s%s%s\n",
                 (unsigned long long)count, list.c_str(), count > 20 ? ", ..." : "", where.c_str(),
                 out        ? "; their --out files not written"
                 : out_file ? "; --out-file not written"
                            : "");
  }
  return count ? 1 : 0;
}
}  // namespace

int cmd_propagate(int argc, char** argv, int first) {
  auto app = make_app(kUsage, kFooter);
  PropagateOptions opts;
  opts.add(*app);
  bool run = false;
  agree([&] { run = parse(*app, argc, argv, first); });
  if (!run)
    return parallel::root() ? print_help(*app) : 0;
  const std::string& kernel = opts.kernel;
  const std::optional<std::string>& out = opts.out;
  const std::optional<std::string>& out_file = opts.out_file;
  batch::Order order = batch::Order::vehicle_major;
  const int threads = opts.threads;
  const std::size_t block = opts.block, every = opts.every;
  std::size_t n_total = 0;
  const bool timing = opts.timing;
  bool shared = false;
  parallel::Range mine;
  std::vector<io::NavRecord> inits;  // this rank's
  std::vector<std::vector<io::ImuRecord>> imu;
  std::vector<std::vector<Increment<double>>> incs;
  std::vector<Increment<double>> previous;  // --first-sample history: per stream
  io::FileFormat format = io::FileFormat::text;
  io::GpsClock clock;
  // Every input on every rank (each reads the shared IMU file, or its own vehicles' files) before any work;
  // then the ranks agree.
  agree([&] {
    const auto& init_text = opts.init.init;
    const auto& init_file = opts.init.init_file;
    const auto& imu_shared = opts.imu.imu;
    const auto& imu_each = opts.imu_each;
    const auto init_format = opts.init.read_format();
    format = opts.format.resolve(std::nullopt, "propagate's output", false);
    clock = opts.gps_start.clock();
    opts.gravity.apply();
    const MemoryLimit limit = MemoryLimit::from(opts.max_memory);
    if (out && out_file)
      throw io::InputError("give at most one of --out, --out-file");
    if (out_file)
      io::check_format_path(format, *out_file, "--out-file");
    const bool history = opts.imu.history();
    if (out_file && parallel::size() > 1)
      throw io::InputError("--out-file: one process only (under mpirun use --out DIR)");
    io::ImuReadOptions read = opts.imu.read_options();
    opts.init.check();
    if (imu_shared.has_value() == imu_each.has_value())
      throw io::InputError("give exactly one of --imu, --imu-each");
    if (app->count("--n") && !init_text)
      throw io::InputError("--n: only with --init (--init-file gives one vehicle per line)");
    const std::size_t vehicle_block = opts.vehicle_block;
    if (out && !std::filesystem::is_directory(*out))
      throw io::InputError("--out: '" + *out + "' is not a directory");

    // Memory before anything in proportion to the run is allocated: the IMU streams' lines counted (the
    // first vehicle's file for every one of --n copies), the engine's rows and blocks, the output buffers.
    shared = imu_shared.has_value();
    const std::size_t block_used = (out || out_file) ? std::min(block, every) : block;
    auto memory_check = [&](double imu_samples) {
      const double buffer = out        ? double(TrackWriter::kBufferRecords) * (sizeof(io::NavRecord) + 250.0)
                            : out_file ? double(mine.size()) * (sizeof(io::NavRecord) + 250.0)
                                       : 0.0;
      check_memory(n_total, mine.size(), find_kernel_info(kernel)->samples, block_used, imu_samples, shared,
                   buffer, limit);
    };
    double t0 = 0.0;  // the run's first vehicle's time
    if (init_text) {
      n_total = opts.n;
      mine = parallel::owned(n_total, vehicle_block, parallel::rank(), parallel::size());
      memory_check(shared ? double(count_lines(*imu_shared))
                          : double(count_lines(expand(*imu_each, mine.first))) * double(mine.size()));
      const io::NavRecord init = io::parse_nav_record(*init_text, "--init");
      io::check_plausible(init, "--init");
      check_start_off_pole(init, *find_kernel_info(kernel), "--init");
      inits.assign(mine.size(), init);
      t0 = init.t;
    } else {
      std::vector<io::NavRecord> all = io::read_nav_file(*init_file, clock, init_format);
      if (all.empty())
        throw io::InputError(io::where(*init_file, 0, "no initial state in the file"));
      for (std::size_t i = 0; i < all.size(); ++i) {
        const std::string where = io::where(*init_file, 0, "vehicle " + std::to_string(i));
        io::check_plausible(all[i], where);
        check_start_off_pole(all[i], *find_kernel_info(kernel), where);
      }
      n_total = all.size();
      t0 = all[0].t;
      mine = parallel::owned(n_total, vehicle_block, parallel::rank(), parallel::size());
      inits.assign(all.begin() + std::ptrdiff_t(mine.first), all.begin() + std::ptrdiff_t(mine.last));
      if (shared)
        memory_check(double(count_lines(*imu_shared)));
      if (imu_shared)
        for (const auto& r : all)
          if (r.t != all[0].t)
            throw io::InputError("--imu: a shared IMU file needs every initial state at the same time");
    }
    if (imu_each && init_file) {  // exact: every vehicle's file counted
      double imu_samples = 0;
      for (std::size_t i = 0; i < inits.size(); ++i)
        imu_samples += double(count_lines(expand(*imu_each, mine.first + i)));
      memory_check(imu_samples);
    }
    // One shared stream (its first interval starts at the first vehicle's time), read by every rank, or
    // one stream per vehicle, read by the rank that owns it.
    // With --first-sample history each stream's first record (at its t0) becomes its vehicles' previous
    // sample, and the stream and its time tags start after it (io::split_history, as in mechanize).
    auto add_stream = [&](const std::string& path, double t_init) {
      read.t0 = t_init;
      imu.push_back(io::read_imu_file(path, read));
      if (!history) {
        incs.push_back(io::to_increments(imu.back(), t_init));
        return;
      }
      io::ImuWithHistory split = io::split_history(imu.back(), t_init, path);
      imu.back().erase(imu.back().begin());
      incs.push_back(std::move(split.samples));
      previous.push_back(split.previous);
    };
    if (imu_shared) {
      add_stream(*imu_shared, t0);
    } else {
      for (std::size_t i = 0; i < inits.size(); ++i)
        add_stream(expand(*imu_each, mine.first + i), inits[i].t);
    }
    if (format == io::FileFormat::kf_gins)  // every output time is at or after its vehicle's initial one
      for (const io::NavRecord& r : inits)
        clock.to_gps(r.t, "--format kf-gins: an initial state");
    order = opts.order == "epoch" ? batch::Order::epoch_major : batch::Order::vehicle_major;
  });
  int rc = 0;
  with_kernel(kernel, [&]<class K>() {
    rc = propagate<K>(n_total, mine.first, inits, imu, incs, previous, shared, order, threads, block, out,
                      out_file, every, timing, kernel, format, clock);
  });
  return rc;
}

}  // namespace strapbench::cli
