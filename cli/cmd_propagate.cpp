// strapbench propagate: many vehicles at once through one catalogue kernel, on the batch engine
// (structure of arrays, AVX-512 packs, OpenMP threads). Same kernel source as `mechanize`.
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "agree.hpp"
#include "args.hpp"
#include "commands.hpp"
#include "strapbench/batch/vehicle_batch.hpp"
#include "strapbench/io/error.hpp"
#include "strapbench/io/imu_file.hpp"
#include "strapbench/io/nav_file.hpp"
#include "strapbench/io/record_checks.hpp"
#include "strapbench/io/text_table.hpp"
#include "strapbench/kernels/catalogue.hpp"
#include "strapbench/parallel/world.hpp"

namespace strapbench::cli {

namespace {
constexpr const char* kHelp =
    R"(usage: strapbench propagate (--init STATE --n N | --init-file FILE) (--imu FILE | --imu-each PATTERN) [options]

  --init STATE       initial state "t,lat,lon,h,vN,vE,vD,roll,pitch,yaw" [s, deg, deg, m, m/s, deg], N copies
  --n N              number of vehicles with --init (default 1)
  --init-file FILE   one vehicle per line of a navigation file (the same 10 columns)
  --imu FILE         one IMU increment file shared by every vehicle
  --imu-each PATTERN one IMU file per vehicle: PATTERN with {} replaced by the vehicle index 0..N-1
  --kernel NAME      catalogue kernel (default: seed; `strapbench kernels` lists them)
  --threads T        OpenMP threads; 0 (the default): OMP_NUM_THREADS, or every core
  --order ORDER      vehicle (default): each pack of 8 runs a block of epochs with its state in registers;
                     epoch: every vehicle advances one epoch at a time (what an on-line filter does)
  --block E          epochs per block in vehicle order without --out (default 256; memory N*E*56 bytes)
  --out DIR          write DIR/vehicle_<i>.nav for every vehicle (every --every-th epoch, the initial first)
  --every K          with --out: output every K-th epoch (default 1); vehicle order runs K epochs per block
  --max-gap X        reject IMU intervals longer than X times the median interval (default 5)
  --timing           print the propagation rate (vehicle-steps per second) on standard error
  --vehicle-block V  vehicles per block of the decomposition over MPI ranks (default 1024; no effect on
                     the result)
  --max-memory GB    refuse a run whose estimated memory exceeds this (default: the machine's MemAvailable)

Output without --out: the final state of every vehicle, one line each in vehicle order (navigation file
columns). Vehicles whose state became NaN or infinite are listed on standard error (exit code 1); the
others are unaffected by them.

Under an MPI launcher (`mpirun -np R strapbench propagate ...`, build with STRAPBENCH_MPI) the ranks share
the vehicles in whole blocks of --vehicle-block; each rank reads the shared IMU file or its own vehicles'
--imu-each files and writes its own vehicles' --out files; rank 0 prints the final states and the report.
The same bytes as one process.
)";

struct Vehicle {
  io::NavRecord init;
  std::vector<double> times;               ///< time tag of each sample
  std::vector<Increment<double>> samples;  ///< empty when the IMU stream is shared
};

/// MemAvailable of /proc/meminfo [bytes]; infinity when it cannot be read (then nothing is refused).
double available_memory_bytes() {
  std::FILE* f = std::fopen("/proc/meminfo", "r");
  if (!f)
    return std::numeric_limits<double>::infinity();
  char line[256];
  double kb = -1;
  while (std::fgets(line, sizeof line, f))
    if (std::sscanf(line, "MemAvailable: %lf kB", &kb) == 1)
      break;
  std::fclose(f);
  return kb > 0 ? kb * 1024.0 : std::numeric_limits<double>::infinity();
}

/// Refuses, before anything is allocated, a run of n vehicles whose memory would exceed `limit` bytes:
/// per vehicle its initial record, its state rows in the engine and a copy, and a block of increments.
/// With MPI ranks, `n` is the run's vehicles and `mine` this rank's (the memory is this machine's).
void check_memory(std::size_t n_total, std::size_t mine, int samples, std::size_t block, double limit,
                  bool asked) {
  const std::size_t n = mine;
  const double fixed =
      double(sizeof(io::NavRecord)) + 2.0 * 8.0 * double(batch::field_count<NavState<double>>() + 1);
  const double per_epoch = 8.0 * samples * double(batch::field_count<Increment<double>>());
  const double need = double(n) * (fixed + per_epoch * double(block));
  if (need <= limit)
    return;
  char buf[400];
  const double fit = (limit / double(n) - fixed) / per_epoch;
  std::snprintf(
      buf, sizeof buf,
      "--n %zu: the run needs about %.3g GB%s (%.0f B per vehicle, and %.0f B per epoch of --block %zu), "
      "more than the %.3g GB %s; %s",
      n_total, need * 1e-9,
      n == n_total ? "" : (" for this rank's " + std::to_string(n) + " vehicles").c_str(), fixed, per_epoch,
      block, limit * 1e-9, asked ? "of --max-memory" : "available (MemAvailable)",
      fit >= 1 ? ("--block " + std::to_string(std::size_t(fit)) + " would fit").c_str()
               : "no --block fits: fewer vehicles per run");
  throw io::InputError(buf);
}

std::string expand(const std::string& pattern, std::size_t i) {
  const auto at = pattern.find("{}");
  if (at == std::string::npos)
    throw io::InputError("--imu-each: the pattern needs a {} for the vehicle index");
  return pattern.substr(0, at) + std::to_string(i) + pattern.substr(at + 2);
}

/// This rank's vehicles, `first` … `first + inits.size() − 1` of the run, through kernel K; per-vehicle files
/// written here, the final states and the non-finite vehicles gathered to rank 0 in vehicle order.
/// Collective.
template <class K>
int propagate(std::size_t n_total, std::size_t first, const std::vector<io::NavRecord>& inits,
              const std::vector<std::vector<io::ImuRecord>>& imu,
              const std::vector<std::vector<Increment<double>>>& incs, bool shared, batch::Order order,
              int threads, std::size_t block, const std::optional<std::string>& out, std::size_t every,
              bool timing, const std::string& kernel) {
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
  for (const auto& r : inits)
    states.push_back(io::to_state(r));
  batch::VehicleBatch<K> b(states, {.threads = threads});

  std::vector<std::vector<io::NavRecord>> tracks(out ? n : 0);
  for (std::size_t i = 0; out && i < n; ++i)
    tracks[i].push_back(inits[i]);
  const std::size_t chunk = out ? every : std::max<std::size_t>(1, block);
  const auto t0 = std::chrono::steady_clock::now();
  double busy = 0.0;
  batch::IncrementBlock in;
  for (std::size_t e0 = 0; n > 0 && e0 < epochs; e0 += chunk) {
    const std::size_t ne = std::min(chunk, epochs - e0);
    if (in.epochs() != ne)
      in = b.make_increments(ne);  // one block, reused: allocated at most twice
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
    if (out) {
      const std::size_t last = (e0 + ne) * S - 1;  // the sample that closes this output epoch
      for (std::size_t i = 0; i < n; ++i)
        tracks[i].push_back(io::to_record(imu[shared ? 0 : i][last].t, b.state(i)));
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
                 "in the engine (%.3g s), %.3g s with filling the blocks\n",
                 kernel.c_str(), n_total, epochs, where.c_str(),
                 order == batch::Order::vehicle_major ? "vehicle" : "epoch",
                 double(n_total) * double(epochs) / busy, busy, total_max);
  }

  if (out) {
    for (std::size_t i = 0; i < n; ++i)
      io::write_file_atomic(*out + "/vehicle_" + std::to_string(first + i) + ".nav",
                            io::format_nav(tracks[i]));
  } else {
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
      std::fputs(io::format_nav(finals).c_str(), stdout);
  }
  const std::vector<bool> bad_mine = b.nonfinite();
  std::vector<std::uint8_t> flags(n);
  for (std::size_t i = 0; i < n; ++i)
    flags[i] = bad_mine[i];
  const std::vector<std::uint8_t> bad = parallel::gather(flags, false);
  const std::uint64_t count = parallel::sum(std::uint64_t(std::count(flags.begin(), flags.end(), 1)));
  if (count && parallel::root()) {
    std::string list;
    std::size_t listed = 0;
    for (std::size_t i = 0; i < bad.size() && listed < 20; ++i)
      if (bad[i])
        list += (listed++ ? ", " : "") + std::to_string(i);
    std::fprintf(stderr, "strapbench propagate: %llu vehicle(s) became non-finite: %s%s\n",
                 (unsigned long long)count, list.c_str(), count > 20 ? ", ..." : "");
  }
  return count ? 1 : 0;
}
}  // namespace

int cmd_propagate(int argc, char** argv, int first) {
  std::optional<Args> parsed;
  agree([&] { parsed.emplace(argc, argv, first, std::vector<std::string>{"help", "timing"}); });
  Args& args = *parsed;
  if (args.flag("help")) {
    if (parallel::root())
      std::fputs(kHelp, stdout);
    return 0;
  }
  std::string kernel;
  std::optional<std::string> out;
  batch::Order order = batch::Order::vehicle_major;
  int threads = 0;
  std::size_t block = 0, every = 0, n_total = 0;
  bool timing = false, shared = false;
  parallel::Range mine;
  std::vector<io::NavRecord> inits;  // this rank's
  std::vector<std::vector<io::ImuRecord>> imu;
  std::vector<std::vector<Increment<double>>> incs;
  // Every option and input on every rank (each reads the shared IMU file, or its own vehicles' files)
  // before any work; then the ranks agree.
  agree([&] {
    kernel = args.get_or("kernel", "seed");
    const auto init_text = args.get("init");
    const auto init_file = args.get("init-file");
    const auto n_text = args.get("n");
    const auto imu_shared = args.get("imu");
    const auto imu_each = args.get("imu-each");
    out = args.get("out");
    const std::string order_text = args.get_or("order", "vehicle");
    const double threads_d = io::parse_finite(args.get_or("threads", "0"), "--threads");
    const double block_d = io::parse_finite(args.get_or("block", "256"), "--block");
    const double every_d = io::parse_finite(args.get_or("every", "1"), "--every");
    const double vblock_d = io::parse_finite(args.get_or("vehicle-block", "1024"), "--vehicle-block");
    const double max_gap = io::parse_finite(args.get_or("max-gap", "5"), "--max-gap");
    timing = args.flag("timing");
    const auto max_memory_text = args.get("max-memory");
    args.finish();

    if (init_text.has_value() == init_file.has_value())
      throw io::InputError("give exactly one of --init, --init-file");
    if (imu_shared.has_value() == imu_each.has_value())
      throw io::InputError("give exactly one of --imu, --imu-each");
    if (n_text && !init_text)
      throw io::InputError("--n: only with --init (--init-file gives one vehicle per line)");
    io::require_kernel(kernel, "--kernel");
    if (order_text != "vehicle" && order_text != "epoch")
      throw io::InputError("--order: 'vehicle' or 'epoch'");
    auto whole = [](double x, double lo, const char* what) {
      if (!(x >= lo && x == double(long(x)) && x < 1e12))
        throw io::InputError(std::string(what) + ": must be a whole number >= " + std::to_string(long(lo)));
      return std::size_t(x);
    };
    threads = int(whole(threads_d, 0, "--threads"));
    block = whole(block_d, 1, "--block"), every = whole(every_d, 1, "--every");
    const std::size_t vehicle_block = whole(vblock_d, 1, "--vehicle-block");
    io::check_max_gap(max_gap, "--max-gap");
    if (out && !std::filesystem::is_directory(*out))
      throw io::InputError("--out: '" + *out + "' is not a directory");

    double t0 = 0.0;  // the run's first vehicle's time
    if (init_text) {
      n_total = whole(io::parse_finite(n_text.value_or("1"), "--n"), 1, "--n");
      mine = parallel::owned(n_total, vehicle_block, parallel::rank(), parallel::size());
      const double limit = max_memory_text ? io::parse_finite(*max_memory_text, "--max-memory") * 1e9
                                           : available_memory_bytes();
      check_memory(n_total, mine.size(), find_kernel_info(kernel)->samples, block, limit,
                   max_memory_text.has_value());
      const io::NavRecord init = io::parse_nav_record(*init_text, "--init");
      io::check_plausible(init, "--init");
      inits.assign(mine.size(), init);
      t0 = init.t;
    } else {
      std::vector<io::NavRecord> all = io::read_nav_file(*init_file);
      if (all.empty())
        throw io::InputError(io::where(*init_file, 0, "no initial state in the file"));
      for (std::size_t i = 0; i < all.size(); ++i)
        io::check_plausible(all[i], io::where(*init_file, 0, "vehicle " + std::to_string(i)));
      n_total = all.size();
      t0 = all[0].t;
      mine = parallel::owned(n_total, vehicle_block, parallel::rank(), parallel::size());
      inits.assign(all.begin() + std::ptrdiff_t(mine.first), all.begin() + std::ptrdiff_t(mine.last));
      if (imu_shared)
        for (const auto& r : all)
          if (r.t != all[0].t)
            throw io::InputError("--imu: a shared IMU file needs every initial state at the same time");
    }
    // One shared stream (its first interval starts at the first vehicle's time), read by every rank, or
    // one stream per vehicle, read by the rank that owns it.
    shared = imu_shared.has_value();
    if (imu_shared) {
      imu.push_back(io::read_imu_file(*imu_shared, {t0, max_gap}));
      incs.push_back(io::to_increments(imu[0], t0));
    } else {
      for (std::size_t i = 0; i < inits.size(); ++i) {
        const std::string path = expand(*imu_each, mine.first + i);
        imu.push_back(io::read_imu_file(path, {inits[i].t, max_gap}));
        incs.push_back(io::to_increments(imu.back(), inits[i].t));
      }
    }
    order = order_text == "epoch" ? batch::Order::epoch_major : batch::Order::vehicle_major;
  });
  int rc = 0;
  with_kernel(kernel, [&]<class K>() {
    rc = propagate<K>(n_total, mine.first, inits, imu, incs, shared, order, threads, block, out, every,
                      timing, kernel);
  });
  return rc;
}

}  // namespace strapbench::cli
