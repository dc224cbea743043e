// strapbench mechanize: one catalogue kernel, scalar path, over an IMU file from an initial state.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "commands.hpp"
#include "memory.hpp"
#include "options.hpp"
#include "pole.hpp"
#include "strapbench/io/error.hpp"
#include "strapbench/io/file_format.hpp"
#include "strapbench/io/imu_file.hpp"
#include "strapbench/io/imu_stream.hpp"
#include "strapbench/io/nav_file.hpp"
#include "strapbench/io/nav_writer_thread.hpp"
#include "strapbench/io/record_checks.hpp"
#include "strapbench/io/text_table.hpp"
#include "strapbench/kernels/catalogue.hpp"
#include "strapbench/run/mechanize.hpp"
#include "strapbench/validate/kernel_table.hpp"
#include "strapbench/validate/plugin.hpp"

namespace strapbench::cli {

namespace {
constexpr const char* kUsage = "strapbench mechanize --imu FILE (--init STATE | --init-file FILE) [options]";
constexpr const char* kFooter =
    R"(A warning (once, with the count and the first time) when updates rotate by more than the kernel's max|phi|
(`strapbench kernels`): its algorithms no longer hold to their declared orders there.

A kernel that keeps NED (every kernel but seed-wander) is refused a start within its pole distance
(`strapbench kernels`, column pole[m]; exit 2) and stops with exit 1 when its track comes within it, naming
the epoch; nothing is written.

Exit codes: 0 done; 1 the navigation went non-finite or came too close to the pole for the kernel (the first
epoch named, nothing written); 2 bad input.

Output: one line per navigation epoch, the initial one first: time [s] (kf-gins: GPS week, seconds of
week [s]), lat, lon [deg], h [m], v_N, v_E, v_D [m/s], roll, pitch, yaw [deg], each the shortest text that
reads back bit for bit.
)";

/// mechanize's command line.
struct MechanizeOptions {
  ImuOptions imu;
  InitOptions init;
  std::string kernel = "seed";
  std::optional<std::string> out;
  NavFormatOption format;
  std::optional<double> max_memory;
  GpsStartOption gps_start;
  GravityOption gravity;
  PluginOption plugins;

  void add(CLI::App& app) {
    imu.add(app, "");
    app.get_option("--imu")->required();
    init.add(app, "", "initial state from the first line of a navigation file (e.g. a reference truth file)");
    init.add_max_height(app);
    add_kernel(app, kernel, true);
    add_text(app, "--out", out,
             "output navigation file (default: standard output), written only when complete; a FILE.npy is "
             "written as NumPy's rows x 10 float64")
        ->type_name("FILE")
        ->group("output");
    format.add(
        app,
        "the output's format: text (10 columns, the default), npy (FILE.npy only; the default for it) or "
        "kf-gins (11 columns: GPS week, seconds of week, then the same nine, as KF-GINS writes its "
        "navigation results; the times through --gps-start)");
    add_max_memory(app, max_memory, "an input");
    gps_start.add(app);
    gravity.add(app);
    plugins.add(app, false);
  }
};

/// The updates whose rotation |ϕ| ≈ |ΣΔθ| over their samples exceeds the kernel's bound, one at a time;
/// one warning for them all at the end.
class ValidityCount {
 public:
  explicit ValidityCount(const KernelInfo& info) : info_(info) {}
  /// An update over `samples` (its N increments) ending at time t.
  void operator()(std::span<const Increment<double>> samples, double t) {
    Vec3<double> phi = Vec3<double>::zero();
    for (const auto& x : samples)
      phi = phi + x.dtheta;
    const double x = std::sqrt(norm2(phi));
    if (x > info_.max_phi) {
      if (count_++ == 0)
        first_t_ = t;
      largest_ = std::max(largest_, x);
    }
  }
  void warn(std::size_t updates) const {
    if (count_)
      std::fprintf(
          stderr,
          "strapbench mechanize: warning: %zu of %zu update(s) rotate by more than %s's max|phi| = %g "
          "rad (its algorithms' validity, `strapbench kernels`), the first at t = %.17g s, the largest "
          "%.3g rad; the result is computed, its declared error orders do not hold there\n",
          count_, updates, std::string(info_.name).c_str(), info_.max_phi, first_t_, largest_);
  }

 private:
  const KernelInfo& info_;
  std::size_t count_ = 0;
  double first_t_ = 0, largest_ = 0;
};

/// The epochs after the kernel: each converted to its record, checked (the pole scan, the first non-finite
/// epoch) and written. To a file, by a thread of its own as they come (io::NavWriterThread), whose errors are
/// kept until the input is read and checked so that they are reported in the order of a run that writes at
/// the end; to standard output and to a .npy file whose row count is not known in advance, in memory,
/// written at the end.
class Track {
 public:
  Track(const io::NavRecord& init, const KernelInfo& info, const std::string& imu_path,
        const std::optional<std::string>& out, io::FileFormat format, const io::GpsClock& clock,
        std::optional<std::size_t> rows)
      : info_(info), source_(imu_path), pole_(info, imu_path), out_(out), format_(format), clock_(clock) {
    if (!out || (format == io::FileFormat::npy && !rows)) {
      records_.push_back(init);
      check(records_);
    } else {
      writer_.emplace(*out, format, clock, rows.value_or(0), init,
                      [this](std::span<const io::NavRecord> records) { check(records); });
    }
  }

  /// Takes the next epochs (`epochs` is left empty, with room for the next chunk's).
  void add(std::vector<io::NavParts>& epochs) {
    if (writer_) {
      writer_->add(epochs);
      return;
    }
    const std::size_t first = records_.size();
    for (const io::NavParts& e : epochs)
      records_.push_back(io::to_record(e));
    check(std::span(records_).subspan(first));
    epochs.clear();
  }
  /// Waits for the epochs to be checked and written (the file not yet in place); then the first problem of
  /// the track, as mechanize reports it (exit 1), or empty.
  std::string problem() {
    if (writer_)
      writer_->wait();
    return !pole_.problem().empty() ? pole_.problem() : nonfinite_;
  }
  /// The file into place, or the epochs written: InputError as write_nav_file's.
  void finish() {
    if (writer_)
      writer_->commit();
    else if (out_)
      io::write_nav_file(*out_, records_, format_, clock_);
    else
      std::fputs(io::format_nav(records_, format_, clock_).c_str(), stdout);
  }

 private:
  /// The checks of records, in order (on the writer's thread when there is one).
  void check(std::span<const io::NavRecord> records) {
    for (const io::NavRecord& e : records) {
      pole_(epoch_, e);
      if (nonfinite_.empty())
        nonfinite_ = io::nonfinite_epoch_problem(e, epoch_, info_.samples, source_);
      ++epoch_;
    }
  }

  // The writer's thread's alone until it is joined: the checks.
  const KernelInfo& info_;
  std::string source_;
  PoleTrackScan pole_;
  std::string nonfinite_;
  std::size_t epoch_ = 0;
  std::optional<std::string> out_;
  io::FileFormat format_;
  const io::GpsClock& clock_;
  std::vector<io::NavRecord> records_;         ///< in memory: every epoch's
  std::optional<io::NavWriterThread> writer_;  // last: joined before the checks' state goes
};

/// Memory before reading: the file is read a chunk at a time (io::ImuStream), so per sample only its time
/// and line (the gap check) and, where the epochs are kept until the end (standard output, a .npy file
/// from text), its share of an output record and text (~250 B).
void check_imu_memory(const std::string& imu_path, bool kept, const KernelInfo& info,
                      const MemoryLimit& limit) {
  const double lines = double(count_lines(imu_path));
  const double per_sample =
      2.0 * sizeof(double) + (kept ? (double(sizeof(io::NavRecord)) + 250.0) / info.samples : 0.0);
  require_memory("--imu " + imu_path, 3.0 * double(io::ImuStream::kChunkBytes) + lines * per_sample,
                 std::to_string(std::size_t(lines)) + " samples, " + std::to_string(int(per_sample)) +
                     " B each, and the buffers",
                 limit, "split the file");
}

/// The samples read after the history record (if any) and those the updates used.
struct SamplesUsed {
  std::size_t read = 0, used = 0;
};

/// A kernel of N samples per update, `run(s, samples, on_epoch)` (the scalar driver or a plugin's run),
/// over the stream from `init`, chunk by chunk: each chunk's epochs to the track, each update's rotation
/// to the validity count.
template <class Run>
SamplesUsed mechanize_stream(std::size_t N, Run&& run, io::ImuStream& imu, const io::NavRecord& init,
                             bool history, Track& track, ValidityCount& validity) {
  // Room for a chunk's samples and epochs from the start: the buffers are reused, never regrown.
  constexpr std::size_t kChunkSamples = io::ImuStream::kChunkBytes / sizeof(io::ImuRecord) + 64;
  NavState<double> s = io::to_state(init);
  std::vector<Increment<double>> samples;  // a chunk's, after the previous chunk's unused tail
  std::vector<double> times;               // their records' times
  std::vector<io::NavParts> chunk;
  samples.reserve(kChunkSamples), times.reserve(kChunkSamples), chunk.reserve(kChunkSamples);
  bool history_pending = history, history_dt_pending = history;
  double t_prev = init.t, t_history = init.t;
  SamplesUsed n;
  for (std::span<const io::ImuRecord> records; !(records = imu.next()).empty();) {
    for (const io::ImuRecord& r : records) {
      if (history_pending) {  // the record at t0: the previous sample of the first update
        s.dtheta_prev = r.dtheta, s.dvel_prev = r.dvel, t_history = r.t;
        history_pending = false;
        continue;
      }
      if (history_dt_pending) {  // its interval: the first one, its own began before the file
        s.dt_prev = r.t - t_history;
        history_dt_pending = false;
      }
      samples.push_back({r.dtheta, r.dvel, r.t - t_prev});
      times.push_back(r.t);
      t_prev = r.t;
    }
    const std::size_t used = run(s, samples, [&](std::size_t last, const NavState<double>& st) {
      validity(std::span(samples).subspan(last + 1 - N, N), times[last]);
      chunk.push_back(io::nav_parts(times[last], st));
    });
    n.used += used;
    track.add(chunk);
    samples.erase(samples.begin(), samples.begin() + std::ptrdiff_t(used));
    times.erase(times.begin(), times.begin() + std::ptrdiff_t(used));
  }
  n.read = n.used + samples.size();
  return n;
}

}  // namespace

int cmd_mechanize(int argc, char** argv, int first) {
  auto app = make_app(kUsage, kFooter);
  MechanizeOptions opts;
  opts.add(*app);
  if (!parse(*app, argc, argv, first))
    return print_help(*app);
  const std::string& imu_path = *opts.imu.imu;
  const auto& init_text = opts.init.init;
  const auto& out = opts.out;
  const bool history = opts.imu.history();
  const auto init_format = opts.init.read_format();
  const io::FileFormat out_format = opts.format.resolve(out, "--out");
  io::GpsClock clock = opts.gps_start.clock();
  opts.gravity.apply();
  const MemoryLimit limit = MemoryLimit::from(opts.max_memory);
  opts.init.check();
  validate::load_plugins(opts.plugins.files);
  const validate::KernelEntry& entry = validate::loaded_kernel(opts.kernel);
  const KernelInfo& info = *entry.info;

  const io::NavRecord init = init_text ? io::parse_nav_record(*init_text, "--init")
                                       : io::read_first_nav_record(*opts.init.init_file, clock, init_format);
  io::check_plausible(init, init_text ? "--init" : *opts.init.init_file + ":1", opts.init.bounds);
  check_start_off_pole(init, info, init_text ? "--init" : *opts.init.init_file + ":1");
  if (out_format == io::FileFormat::kf_gins)  // later epochs only go forward from it
    clock.to_gps(init.t, "--format kf-gins: the initial state");
  io::ImuReadOptions read = opts.imu.read_options();
  read.t0 = init.t;
  const bool npy_in = io::format_of(imu_path) == io::FileFormat::npy;
  check_imu_memory(imu_path, !out || (out_format == io::FileFormat::npy && !npy_in), info, limit);
  io::ImuStream imu(imu_path, read);
  const std::size_t N = std::size_t(info.samples);
  const std::size_t skipped = history ? 1 : 0;  // records before the first sample
  // The epochs a .npy IMU file gives when it is read through: its header states them.
  const std::optional<std::size_t> epochs =
      imu.rows() ? std::optional<std::size_t>(1 + (std::max(*imu.rows(), skipped) - skipped) / N)
                 : std::nullopt;
  Track track(init, info, imu_path, out, out_format, clock, epochs);
  ValidityCount validity(info);
  SamplesUsed n;
  if (entry.run) {  // a plugin's kernel, through its ABI
    n = mechanize_stream(
        N,
        [&](NavState<double>& s, auto samples, auto&& f) {
          return entry.run(s, samples, validate::EpochFn(f));
        },
        imu, init, history, track, validity);
  } else {
    with_kernel(opts.kernel, [&]<class K>() {
      n = mechanize_stream(
          N, [](NavState<double>& s, auto samples, auto&& f) { return mechanize<K>(s, samples, f); }, imu,
          init, history, track, validity);
    });
  }
  if (history && n.read == 0)
    throw io::InputError(imu_path + ": only the history record at t0; no sample after it to mechanize");
  validity.warn(n.used / N);
  if (n.used < n.read)
    std::fprintf(stderr,
                 "strapbench mechanize: note: the last %zu sample(s) of %s do not fill a %s update; unused\n",
                 n.read - n.used, imu_path.c_str(), opts.kernel.c_str());
  // A NED kernel near the pole, or checked inputs that still take a kernel where its arithmetic overflows:
  // say where, write nothing.
  if (const std::string why = track.problem(); !why.empty()) {
    std::fprintf(stderr, "strapbench mechanize: error: %s\n", why.c_str());
    return 1;
  }
  track.finish();
  return 0;
}

}  // namespace strapbench::cli
