#include "runs.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>

#include "strapbench/engine/catalogue_batches.hpp"
#include "strapbench/io/error.hpp"
#include "strapbench/io/record_checks.hpp"
#include "strapbench/kernels/catalogue.hpp"
#include "strapbench/run/mechanize.hpp"

namespace strapbench::python {

namespace {

io::Place row(const std::string& name) {
  return [name](std::size_t i) { return name + "[" + std::to_string(i) + "]"; };
}

/// Sample j of a stream as the kernels take it: Δt from the previous time tag (from t0 for the first).
Increment<double> increment(std::span<const io::ImuRecord> s, std::size_t j, double t0) {
  return {s[j].dtheta, s[j].dvel, s[j].t - (j ? s[j - 1].t : t0)};
}

template <class K>
std::size_t run_batch(const ImuStreams& imu, std::span<const io::NavRecord> inits, std::size_t n,
                      const PropagateOptions& opt, std::span<io::NavRecord> finals, std::vector<bool>& bad,
                      Timing& timing) {
  constexpr std::size_t S = K::kSamples;
  const auto init = [&](std::size_t i) -> const io::NavRecord& { return inits[inits.size() == 1 ? 0 : i]; };
  const std::size_t epochs = imu.samples / S;
  std::vector<NavState<double>> states;
  states.reserve(n);
  for (std::size_t i = 0; i < n; ++i)
    states.push_back(io::to_state(init(i)));
  batch::VehicleBatch<K> b(states, {.threads = opt.threads});
  states = {};

  // The one transpose: each block of epochs from the streams' records into the engine's layout.
  // A shared stream's block is one pack whatever n (increment_block.hpp): sized as for one pack.
  const std::size_t chunk = opt.block ? opt.block : auto_block(imu.streams == 1 ? 1 : n, int(S));
  const auto t0 = std::chrono::steady_clock::now();
  batch::IncrementBlock in;
  for (std::size_t e0 = 0; n > 0 && e0 < epochs; e0 += chunk) {
    const std::size_t ne = std::min(chunk, epochs - e0);
    if (in.epochs() != ne)  // one block, reused: allocated at most twice; one pack for a shared stream
      in = imu.streams == 1 ? b.make_shared_increments(ne) : b.make_increments(ne);
    if (imu.streams == 1) {
      for (std::size_t k = 0; k < ne * S; ++k)
        in.set_all(k, increment(imu.stream(0), e0 * S + k, init(0).t));
    } else {
      for (std::size_t i = 0; i < n; ++i)  // each stream read in order
        for (std::size_t k = 0; k < ne * S; ++k)
          in.set(i, k, increment(imu.stream(i), e0 * S + k, init(i).t));
    }
    const auto s0 = std::chrono::steady_clock::now();
    b.run(in, opt.order);
    timing.engine += std::chrono::duration<double>(std::chrono::steady_clock::now() - s0).count();
  }
  timing.total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (std::size_t i = 0; i < n; ++i) {
    const double t = epochs ? imu.stream(i)[epochs * S - 1].t : init(i).t;
    finals[i] = io::to_record(t, b.state(i));
  }
  bad = b.nonfinite();
  return epochs * S;
}

}  // namespace

std::size_t auto_block(std::size_t vehicles, int samples_per_epoch) {
  const double bytes_per_epoch = double(batch::packs_for(vehicles) * batch::kPack) * samples_per_epoch *
                                 Increment<double>::kFields * sizeof(double);
  return std::size_t(std::clamp(double(4 << 20) / bytes_per_epoch, 8.0, 256.0));
}

std::size_t check_mechanize(std::span<const io::ImuRecord> imu, const io::NavRecord& init,
                            const std::string& kernel, const MechanizeOptions& opt) {
  io::StateBounds bounds;
  bounds.max_h = opt.max_height;
  if (!(opt.max_rate_dps > 0) || !(opt.max_accel > 0) || !(bounds.max_h > bounds.min_h))
    throw io::InputError("max_rate_dps, max_accel: must be positive; max_height: above -12000");
  io::check_max_gap(opt.max_gap, "max_gap");
  const KernelInfo& info = io::require_kernel(kernel, "kernel");
  io::check_nav_records({&init, 1}, [](std::size_t) { return std::string("init"); });
  io::check_plausible(init, "init", bounds);
  io::ImuReadOptions read;
  read.t0 = init.t;
  read.max_gap = opt.max_gap;
  read.plausible = true;
  read.max_rate_rad_s = opt.max_rate_dps * std::numbers::pi / 180.0;
  read.max_accel_mps2 = opt.max_accel;
  io::check_imu_records(imu, read, row("imu"));
  return 1 + imu.size() / std::size_t(info.samples);
}

std::size_t mechanize_into(std::span<const io::ImuRecord> imu, const io::NavRecord& init,
                           const std::string& kernel, std::span<io::NavRecord> out, std::string* nonfinite) {
  std::vector<Increment<double>> samples(imu.size());
  for (std::size_t j = 0; j < imu.size(); ++j)
    samples[j] = increment(imu, j, init.t);
  std::size_t used = 0, e = 0;
  out[e++] = init;
  with_kernel(kernel, [&]<class K>() {
    NavState<double> s = io::to_state(init);
    used = mechanize<K>(s, samples, [&](std::size_t last, const NavState<double>& st) {
      out[e++] = io::to_record(imu[last].t, st);
    });
  });
  *nonfinite = io::nonfinite_track_problem(out.first(e), io::require_kernel(kernel, "kernel").samples, "imu");
  return used;
}

void check_propagate(const ImuStreams& imu, std::span<const io::NavRecord> inits, const std::string& kernel,
                     const PropagateOptions& opt) {
  io::require_kernel(kernel, "kernel");
  io::check_max_gap(opt.max_gap, "max_gap");
  const io::Place at = inits.size() == 1 ? [](std::size_t) { return std::string("init"); } : row("init");
  io::check_nav_records(inits, at);
  for (std::size_t i = 0; i < inits.size(); ++i)
    io::check_plausible(inits[i], at(i));
  if (imu.streams == 1) {
    for (const auto& r : inits)
      if (r.t != inits[0].t)
        throw io::InputError("imu: a shared IMU stream needs every initial state at the same time");
    io::check_imu_records(imu.stream(0), {inits[0].t, opt.max_gap}, row("imu"));
  } else {
    for (std::size_t v = 0; v < imu.streams; ++v) {
      const std::string name = "imu[" + std::to_string(v) + "]";
      io::check_imu_records(imu.stream(v), {inits[inits.size() == 1 ? 0 : v].t, opt.max_gap}, row(name));
    }
  }
}

std::size_t propagate_into(const ImuStreams& imu, std::span<const io::NavRecord> inits, std::size_t n,
                           const std::string& kernel, const PropagateOptions& opt,
                           std::span<io::NavRecord> finals, std::vector<bool>& bad, Timing& timing) {
  std::size_t used = 0;
  with_kernel(kernel, [&]<class K>() { used = run_batch<K>(imu, inits, n, opt, finals, bad, timing); });
  return used;
}

}  // namespace strapbench::python
