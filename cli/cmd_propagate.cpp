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
#include "loaded_batch.hpp"
#include "memory.hpp"
#include "options.hpp"
#include "pole.hpp"
#include "strapbench/engine/catalogue_batches.hpp"
#include "strapbench/io/atomic_file.hpp"
#include "strapbench/io/error.hpp"
#include "strapbench/io/imu_file.hpp"
#include "strapbench/io/nav_file.hpp"
#include "strapbench/io/record_checks.hpp"
#include "strapbench/io/text_table.hpp"
#include "strapbench/io/track_files.hpp"
#include "strapbench/kernels/catalogue.hpp"
#include "strapbench/parallel/world.hpp"
#include "strapbench/validate/kernel_table.hpp"
#include "strapbench/validate/plugin.hpp"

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

With --plugin FILE.so --kernel NAME, a plugin's kernel: each vehicle through the plugin's own run (its
scalar driver, as `mechanize --plugin`), the vehicles over the threads; no batch engine, so a lane-generic
plugin gives the built-in kernel's numbers bit for bit at the scalar path's speed.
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
  PluginOption plugins;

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
  add_kernel(app, kernel, true);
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
  plugins.add(app, false);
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

std::string expand(const std::string& pattern, std::size_t i) {
  const auto at = pattern.find("{}");
  if (at == std::string::npos)
    throw io::InputError("--imu-each: the pattern needs a {} for the vehicle index");
  return pattern.substr(0, at) + std::to_string(i) + pattern.substr(at + 2);
}

/// What propagate runs on this rank, read and checked on every rank before any work.
struct PropagateInputs {
  std::size_t n_total = 0;           ///< the run's vehicles
  parallel::Range mine;              ///< this rank's
  bool shared = false;               ///< one IMU stream for every vehicle
  std::vector<io::NavRecord> inits;  // this rank's
  std::vector<std::vector<io::ImuRecord>> imu;
  std::vector<std::vector<Increment<double>>> incs;
  std::vector<Increment<double>> previous;  ///< --first-sample history: per stream
  io::FileFormat format = io::FileFormat::text;
  io::GpsClock clock;
  batch::Order order = batch::Order::vehicle_major;

  /// The IMU stream of vehicle i (of this rank).
  const std::vector<io::ImuRecord>& imu_of(std::size_t i) const { return imu[shared ? 0 : i]; }
};

/// The epochs every rank's vehicles run (the shortest stream's), with a note when samples are left over.
std::size_t usable_epochs(const PropagateInputs& in, std::size_t S) {
  std::size_t local_samples = std::numeric_limits<std::uint64_t>::max();
  for (const auto& v : in.incs)
    local_samples = std::min(local_samples, v.size());
  const std::size_t samples = parallel::min(local_samples);  // over every rank's streams
  std::uint64_t uneven = 0;
  for (const auto& v : in.incs)
    uneven += v.size() != samples;
  const std::size_t epochs = samples / S;
  if ((samples % S != 0 || parallel::sum(uneven) != 0) && parallel::root())
    std::fprintf(stderr, "strapbench propagate: note: %zu sample(s) per vehicle used (%zu epochs of %zu)\n",
                 epochs * S, epochs, S);
  return epochs;
}

std::vector<NavState<double>> initial_states(const PropagateInputs& in) {
  std::vector<NavState<double>> states;
  states.reserve(in.inits.size());
  for (std::size_t i = 0; i < in.inits.size(); ++i) {
    NavState<double> s = io::to_state(in.inits[i]);
    if (!in.previous.empty()) {  // --first-sample history: each stream's first record, the previous sample
      const Increment<double>& p = in.previous[in.shared ? 0 : i];
      s.dtheta_prev = p.dtheta, s.dvel_prev = p.dvel, s.dt_prev = p.dt;
    }
    states.push_back(s);
  }
  return states;
}

/// The outputs of the output epochs: --out's per-vehicle tracks or --out-file's lines, one per vehicle in
/// vehicle order at each output epoch, written as each is reached; in place at the end, or not at all.
class Outputs {
 public:
  Outputs(const PropagateOptions& opts, const PropagateInputs& in) : format_(in.format), clock_(in.clock) {
    const std::size_t n = in.inits.size();
    if (opts.out) {
      tracks_.emplace(*opts.out, in.mine.first, n, format_, clock_);
      for (std::size_t i = 0; i < n; ++i)
        tracks_->add(i, in.inits[i]);
    }
    if (opts.out_file) {
      file_.emplace(*opts.out_file);
      epoch(n, [&](std::size_t i) { return in.inits[i]; });
    }
  }
  /// The records of an output epoch, `rec(i)` vehicle i's.
  template <class Rec>
  void epoch(std::size_t n, Rec&& rec) {
    if (tracks_)
      for (std::size_t i = 0; i < n; ++i)
        tracks_->add(i, rec(i));
    if (!file_)
      return;
    std::vector<io::NavRecord> recs(n);
    for (std::size_t i = 0; i < n; ++i)
      recs[i] = rec(i);
    std::string text = io::format_nav(recs, format_, clock_);
    if (file_started_ && !text.empty() && text[0] == '#')
      text.erase(0, text.find('\n') + 1);  // the column header once, at the top
    file_->write(text.data(), text.size());
    file_started_ = file_started_ || !text.empty();
  }
  /// The finite vehicles' tracks into place, the others' removed; the --out-file into place unless any
  /// vehicle of the run went non-finite (`bad_found`).
  void finish(const std::vector<bool>& bad_mine, bool bad_found) {
    if (tracks_)
      tracks_->finish(bad_mine);
    if (file_ && !bad_found)
      file_->commit();
  }

 private:
  io::FileFormat format_;
  const io::GpsClock& clock_;
  std::optional<io::TrackFiles> tracks_;
  std::optional<io::AtomicFile> file_;
  bool file_started_ = false;
};

/// The first vehicle found non-finite: at the end of the block where the engine's record shows it.
struct FirstBad {
  bool found = false;
  std::size_t epoch = 0, vehicle = 0;
  std::string what;
};

/// Fills `block` with epochs e0 … e0 + ne − 1 of every stream.
void fill_block(batch::IncrementBlock& block, const PropagateInputs& in, std::size_t e0, std::size_t ne,
                std::size_t S) {
  for (std::size_t k = 0; k < ne * S; ++k) {
    if (in.shared) {
      block.set_all(k, in.incs[0][e0 * S + k]);
    } else {
      for (std::size_t i = 0; i < in.inits.size(); ++i)
        block.set(i, k, in.incs[i][e0 * S + k]);
    }
  }
}

void print_timing(const PropagateOptions& opts, const PropagateInputs& in, std::size_t epochs, int threads,
                  double busy, double total) {
  const std::string where = parallel::size() > 1 ? std::to_string(parallel::size()) + " rank(s) x " +
                                                       std::to_string(threads) + " thread(s)"
                                                 : std::to_string(threads) + " thread(s)";
  std::fprintf(stderr,
               "strapbench propagate: %s, %zu vehicles x %zu epochs on %s, %s order: %.3g vehicle-steps/s "
               "in the engine (%.3g s), %.3g s with filling the blocks%s\n",
               opts.kernel.c_str(), in.n_total, epochs, where.c_str(),
               in.order == batch::Order::vehicle_major ? "vehicle" : "epoch",
               double(in.n_total) * double(epochs) / busy, busy, total,
               (opts.out || opts.out_file) ? " and writing" : "");
}

/// Without --out or --out-file: every rank's final states to rank 0, printed there in vehicle order.
template <class B>
void print_finals(const PropagateInputs& in, const B& b, std::size_t S, std::size_t epochs) {
  constexpr std::size_t kRecord = sizeof(io::NavRecord) / sizeof(double);
  static_assert(sizeof(io::NavRecord) == kRecord * sizeof(double), "a record is its doubles");
  const std::size_t n = in.inits.size();
  std::vector<double> mine(n * kRecord);
  for (std::size_t i = 0; i < n; ++i) {
    const double t = epochs ? in.imu_of(i)[epochs * S - 1].t : in.inits[i].t;
    const io::NavRecord r = io::to_record(t, b.state(i));
    std::memcpy(mine.data() + i * kRecord, &r, sizeof r);
  }
  const std::vector<double> all = parallel::gather(mine, false);  // vehicle order: rank order
  std::vector<io::NavRecord> finals(all.size() / kRecord);
  if (!finals.empty())
    std::memcpy(finals.data(), all.data(), finals.size() * sizeof(io::NavRecord));
  if (parallel::root())
    std::fputs(io::format_nav(finals, in.format, in.clock).c_str(), stdout);
}

/// Gathers the non-finite vehicles to rank 0 and lists them there with the run's earliest; their count.
std::uint64_t report_nonfinite(const PropagateOptions& opts, const PropagateInputs& in,
                               const std::vector<bool>& bad_mine, const FirstBad& first_bad) {
  const std::size_t n = in.inits.size();
  std::vector<std::uint8_t> flags(n);
  for (std::size_t i = 0; i < n; ++i)
    flags[i] = bad_mine[i];
  const std::vector<std::uint8_t> bad = parallel::gather(flags, false);
  const std::uint64_t count = parallel::sum(std::uint64_t(std::count(flags.begin(), flags.end(), 1)));
  // Each rank's first non-finite vehicle (epoch, global index), to rank 0: the run's earliest is named.
  const double first_mine[2] = {first_bad.found ? double(first_bad.epoch) : -1.0,
                                double(in.mine.first + first_bad.vehicle)};
  const std::vector<double> firsts = parallel::gather(first_mine, false);
  std::size_t pick = firsts.size();
  for (std::size_t r = 0; r + 1 < firsts.size(); r += 2)
    if (firsts[r] >= 0 && (pick == firsts.size() || firsts[r] < firsts[pick]))
      pick = r;
  if (!count || !parallel::root())
    return count;
  std::string list;
  std::size_t listed = 0;
  for (std::size_t i = 0; i < bad.size() && listed < 20; ++i)
    if (bad[i])
      list += (listed++ ? ", " : "") + std::to_string(i);
  std::string where;
  if (pick < firsts.size()) {
    const std::size_t e = std::size_t(firsts[pick]), v = std::size_t(firsts[pick + 1]);
    where = e == 0 ? "; vehicle " + std::to_string(v) + " from its initial state (" + first_bad.what + ")"
                   : "; the first, vehicle " + std::to_string(v) + ", found at the end of epoch " +
                         std::to_string(e) + (firsts.size() == 2 ? " (" + first_bad.what + ")" : "");
  }
  std::fprintf(stderr, "strapbench propagate: %llu vehicle(s) became non-finite: %s%s%s%s\n",
               (unsigned long long)count, list.c_str(), count > 20 ? ", ..." : "", where.c_str(),
               opts.out        ? "; their --out files not written"
               : opts.out_file ? "; --out-file not written"
                               : "");
  return count;
}

/// This rank's vehicles, `in.mine` of the run, through `b` (batch::VehicleBatch<K> of a catalogue kernel,
/// or LoadedBatch of a plugin's) of S samples per update; per-vehicle files written here (or one
/// --out-file, one process), the final states and the non-finite vehicles gathered to rank 0 in vehicle
/// order. Output is streamed: per output epoch (--out-file) or per buffer (--out). Collective.
template <class B>
int propagate(B& b, std::size_t S, const PropagateOptions& opts, const PropagateInputs& in) {
  const std::size_t n = in.inits.size();
  const std::size_t epochs = usable_epochs(in, S);
  const bool tracks = opts.out || opts.out_file;
  Outputs outputs(opts, in);
  // Blocks end at every output epoch and hold at most --block epochs: the memory is that of one block.
  const std::size_t chunk = std::max<std::size_t>(1, opts.block);
  const std::size_t stride = tracks ? opts.every : epochs;
  FirstBad first_bad;
  std::size_t known_bad = b.nonfinite_count();
  auto find_bad = [&](std::size_t e0, auto&& record_of) {
    const auto flags = b.nonfinite();
    first_bad = {true, e0, std::size_t(std::find(flags.begin(), flags.end(), true) - flags.begin()), ""};
    first_bad.what = nonfinite_field(record_of(first_bad.vehicle));
  };
  if (known_bad > 0)
    find_bad(0, [&](std::size_t i) { return in.inits[i]; });
  const auto t0 = std::chrono::steady_clock::now();
  double busy = 0.0;
  batch::IncrementBlock block;
  for (std::size_t e0 = 0; n > 0 && e0 < epochs;) {
    const std::size_t next_output = std::min(epochs, (e0 / stride + 1) * stride);
    const std::size_t ne = std::min(chunk, next_output - e0);
    if (block.epochs() != ne)  // one block, reused: allocated at most three times; one pack if shared
      block = in.shared ? b.make_shared_increments(ne) : b.make_increments(ne);
    fill_block(block, in, e0, ne, S);
    const auto s0 = std::chrono::steady_clock::now();
    b.run(block, in.order);
    busy += std::chrono::duration<double>(std::chrono::steady_clock::now() - s0).count();
    e0 += ne;
    const std::size_t last = e0 * S - 1;  // the sample that closes this block
    auto rec = [&](std::size_t i) { return io::to_record(in.imu_of(i)[last].t, b.state(i)); };
    if (!first_bad.found && b.nonfinite_count() > known_bad)
      find_bad(e0, rec);
    if (tracks && (e0 % opts.every == 0 || e0 == epochs))
      outputs.epoch(n, rec);
  }
  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  busy = parallel::max(busy);  // the slowest rank's
  const double total_max = parallel::max(total);
  if (opts.timing && parallel::root())
    print_timing(opts, in, epochs, b.thread_count(), busy, total_max);
  const std::vector<bool> bad_mine = b.nonfinite();
  outputs.finish(bad_mine, first_bad.found);
  if (!tracks)
    print_finals(in, b, S, epochs);
  return report_nonfinite(opts, in, bad_mine, first_bad) ? 1 : 0;
}

/// The refusals of option combinations, before any file is read.
void check_options(const PropagateOptions& opts, const CLI::App& app, io::FileFormat format) {
  if (opts.out && opts.out_file)
    throw io::InputError("give at most one of --out, --out-file");
  if (opts.out_file)
    io::check_format_path(format, *opts.out_file, "--out-file");
  if (opts.out_file && parallel::size() > 1)
    throw io::InputError("--out-file: one process only (under mpirun use --out DIR)");
  opts.init.check();
  if (opts.imu.imu.has_value() == opts.imu_each.has_value())
    throw io::InputError("give exactly one of --imu, --imu-each");
  if (app.count("--n") && !opts.init.init)
    throw io::InputError("--n: only with --init (--init-file gives one vehicle per line)");
  if (opts.out && !std::filesystem::is_directory(*opts.out))
    throw io::InputError("--out: '" + *opts.out + "' is not a directory");
}

/// Memory before anything in proportion to the run is allocated (check_memory), for `imu_samples` IMU
/// samples in all.
void check_run_memory(const PropagateOptions& opts, const PropagateInputs& in, double imu_samples,
                      const MemoryLimit& limit) {
  const bool tracks = opts.out || opts.out_file;
  const std::size_t block_used = tracks ? std::min(opts.block, opts.every) : opts.block;
  const double buffer = opts.out ? double(io::TrackFiles::kBufferRecords) * (sizeof(io::NavRecord) + 250.0)
                        : opts.out_file ? double(in.mine.size()) * (sizeof(io::NavRecord) + 250.0)
                                        : 0.0;
  check_memory(in.n_total, in.mine.size(), validate::loaded_kernel(opts.kernel).info->samples, block_used,
               imu_samples, in.shared, buffer, limit);
}

/// --init: --n copies of one state, this rank's share of them (the state's time returned); the memory checked
/// first (the IMU streams' lines counted, the first vehicle's file for every one of --n copies).
double init_copies(const PropagateOptions& opts, PropagateInputs& in, const MemoryLimit& limit) {
  in.n_total = opts.n;
  in.mine = parallel::owned(in.n_total, opts.vehicle_block, parallel::rank(), parallel::size());
  check_run_memory(opts, in,
                   in.shared
                       ? double(count_lines(*opts.imu.imu))
                       : double(count_lines(expand(*opts.imu_each, in.mine.first))) * double(in.mine.size()),
                   limit);
  const io::NavRecord init = io::parse_nav_record(*opts.init.init, "--init");
  io::check_plausible(init, "--init");
  check_start_off_pole(init, *validate::loaded_kernel(opts.kernel).info, "--init");
  in.inits.assign(in.mine.size(), init);
  return init.t;
}

/// --init-file: one vehicle per line, this rank's share of them, each checked (the first one's time
/// returned); the memory checked when the
/// IMU stream is shared (else by the caller, every vehicle's file counted).
double init_file(const PropagateOptions& opts, PropagateInputs& in, const MemoryLimit& limit) {
  const std::string& path = *opts.init.init_file;
  std::vector<io::NavRecord> all = io::read_nav_file(path, in.clock, opts.init.read_format());
  if (all.empty())
    throw io::InputError(io::where(path, 0, "no initial state in the file"));
  for (std::size_t i = 0; i < all.size(); ++i) {
    const std::string where = io::where(path, 0, "vehicle " + std::to_string(i));
    io::check_plausible(all[i], where);
    check_start_off_pole(all[i], *validate::loaded_kernel(opts.kernel).info, where);
  }
  in.n_total = all.size();
  in.mine = parallel::owned(in.n_total, opts.vehicle_block, parallel::rank(), parallel::size());
  in.inits.assign(all.begin() + std::ptrdiff_t(in.mine.first), all.begin() + std::ptrdiff_t(in.mine.last));
  if (in.shared)
    check_run_memory(opts, in, double(count_lines(*opts.imu.imu)), limit);
  if (opts.imu.imu)
    for (const auto& r : all)
      if (r.t != all[0].t)
        throw io::InputError("--imu: a shared IMU file needs every initial state at the same time");
  return all[0].t;
}

/// One shared stream (its first interval starts at the first vehicle's time), read by every rank, or one
/// stream per vehicle, read by the rank that owns it. With --first-sample history each stream's first record
/// (at its t0) becomes its vehicles' previous sample, and the stream and its time tags start after it
/// (io::split_history, as in mechanize).
void read_streams(const PropagateOptions& opts, PropagateInputs& in, double t0) {
  io::ImuReadOptions read = opts.imu.read_options();
  const bool history = opts.imu.history();
  auto add_stream = [&](const std::string& path, double t_init) {
    read.t0 = t_init;
    in.imu.push_back(io::read_imu_file(path, read));
    if (!history) {
      in.incs.push_back(io::to_increments(in.imu.back(), t_init));
      return;
    }
    io::ImuWithHistory split = io::split_history(in.imu.back(), t_init, path);
    in.imu.back().erase(in.imu.back().begin());
    in.incs.push_back(std::move(split.samples));
    in.previous.push_back(split.previous);
  };
  if (opts.imu.imu) {
    add_stream(*opts.imu.imu, t0);
  } else {
    for (std::size_t i = 0; i < in.inits.size(); ++i)
      add_stream(expand(*opts.imu_each, in.mine.first + i), in.inits[i].t);
  }
}

/// Every input of this rank (each reads the shared IMU file, or its own vehicles' files), checked.
PropagateInputs read_inputs(PropagateOptions& opts, const CLI::App& app) {
  PropagateInputs in;
  in.format = opts.format.resolve(std::nullopt, "propagate's output", false);
  in.clock = opts.gps_start.clock();
  opts.gravity.apply();
  validate::load_plugins(opts.plugins.files);
  validate::loaded_kernel(opts.kernel);  // a name the catalogue or a plugin has
  const MemoryLimit limit = MemoryLimit::from(opts.max_memory);
  check_options(opts, app, in.format);
  in.shared = opts.imu.imu.has_value();
  // The run's first vehicle's time.
  const double t0 = opts.init.init ? init_copies(opts, in, limit) : init_file(opts, in, limit);
  if (opts.imu_each && opts.init.init_file) {  // exact: every vehicle's file counted
    double imu_samples = 0;
    for (std::size_t i = 0; i < in.inits.size(); ++i)
      imu_samples += double(count_lines(expand(*opts.imu_each, in.mine.first + i)));
    check_run_memory(opts, in, imu_samples, limit);
  }
  read_streams(opts, in, t0);
  if (in.format == io::FileFormat::kf_gins)  // every output time is at or after its vehicle's initial one
    for (const io::NavRecord& r : in.inits)
      in.clock.to_gps(r.t, "--format kf-gins: an initial state");
  in.order = opts.order == "epoch" ? batch::Order::epoch_major : batch::Order::vehicle_major;
  return in;
}
}  // namespace

int cmd_propagate(int argc, char** argv, int first) {
  auto app = make_app(kUsage, kFooter);
  PropagateOptions opts;
  opts.add(*app);
  if (!parse_agreed(*app, argc, argv, first))
    return 0;
  // Every input on every rank before any work; then the ranks agree.
  PropagateInputs in;
  agree([&] { in = read_inputs(opts, *app); });
  const validate::KernelEntry& entry = validate::loaded_kernel(opts.kernel);
  if (entry.kind != validate::KernelKind::catalogue) {  // a plugin's: each vehicle through its run
    LoadedBatch b(entry, initial_states(in), opts.threads);
    return propagate(b, std::size_t(entry.info->samples), opts, in);
  }
  int rc = 0;
  with_kernel(opts.kernel, [&]<class K>() {
    batch::VehicleBatch<K> b(initial_states(in), {.threads = opts.threads});
    rc = propagate(b, K::kSamples, opts, in);
  });
  return rc;
}

}  // namespace strapbench::cli
