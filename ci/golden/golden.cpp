// strapbench_golden: the reproducibility check. A few seconds of three reference motions at two rates go
// through every catalogue kernel; the generated increments and truth, and every kernel's states at every
// navigation epoch, and 11 Monte Carlo vehicles with each grade's sensor errors drawn on the fly (the
// generator, the normals and the error model), are hashed and compared with ci/golden/hashes.txt. The
// floating-point rule (kernels/README.md) makes the bits the same in every build: -march=native (AVX-512,
// 8 lanes), x86-64-v3 (AVX2, 4 lanes), x86-64-v2 (SSE, 2 lanes, software fma), GCC or Clang, -O3 or the
// sanitizers' -O1.
//
// Within one build it also checks that the batch engine (both orders, one and two threads, a pack and a
// tail) ends every vehicle in the scalar driver's bits.
//
//   strapbench_golden --check ci/golden/hashes.txt    exit 0 all equal, 1 a difference, 2 bad file
//   strapbench_golden --update ci/golden/hashes.txt   rewrites the file (a commit that changes results)
//   strapbench_golden                                 prints the hashes
#include <cinttypes>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "strapbench/engine/catalogue_batches.hpp"
#include "strapbench/io/error.hpp"
#include "strapbench/io/imu_file.hpp"
#include "strapbench/io/nav_file.hpp"
#include "strapbench/kernels/catalogue.hpp"
#include "strapbench/montecarlo/driver.hpp"
#include "strapbench/reference/catalogue.hpp"
#include "strapbench/reference/generator.hpp"
#include "strapbench/run/mechanize.hpp"
#include "strapbench/sensors/grades.hpp"

namespace strapbench {
namespace {

/// FNV-1a, 64 bits, over the bytes of the doubles it is fed: any bit that differs changes the hash.
class Hash {
 public:
  /// Every NaN counts as one value: its sign and payload are not specified by IEEE 754 for arithmetic
  /// results and differ between scalar and vector instructions.
  void add(double x) {
    if (x != x)
      x = std::numeric_limits<double>::quiet_NaN();
    unsigned char b[sizeof x];
    std::memcpy(b, &x, sizeof x);
    for (unsigned char c : b)
      h_ = (h_ ^ c) * 0x100000001b3ull;
  }
  void add(NavState<double> s) {
    s.for_each_field([&](double& x) { add(x); });
  }
  std::string hex() const {
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016" PRIx64, h_);
    return buf;
  }

 private:
  std::uint64_t h_ = 0xcbf29ce484222325ull;
};

/// A state's lane values in for_each_field's order.
std::vector<double> fields(NavState<double> s) {
  std::vector<double> v;
  s.for_each_field([&](double& x) { v.push_back(x); });
  return v;
}

struct Case {
  std::string name;  ///< motion@rate
  std::vector<Increment<double>> samples;
  io::NavRecord initial;
};

/// Short, dynamic pieces of three motions, each 2000 samples (20 s at 100 Hz, 5 s at 400 Hz): enough for
/// every kernel's history and polynomial terms to matter, small enough for the slowest build (SSE's
/// software fma) to run in seconds.
std::vector<Case> make_cases(std::map<std::string, std::string>& lines) {
  std::vector<Case> cases;
  for (const char* motion : {"coning", "flight", "high-dynamics"}) {
    for (const double rate : {100.0, 400.0}) {
      const auto tr = reference::make_motion(motion, "", nullptr);
      const auto data = reference::generate(*tr, {.rate = rate, .duration = 2000.0 / rate});
      Case c{std::string(motion) + "@" + std::to_string(int(rate)) + "Hz",
             io::to_increments(data.imu, data.truth.front().t), data.truth.front()};
      Hash h;
      for (const io::ImuRecord& r : data.imu)
        for (double x : {r.t, r.dtheta.x, r.dtheta.y, r.dtheta.z, r.dvel.x, r.dvel.y, r.dvel.z})
          h.add(x);
      for (const io::NavRecord& r : data.truth)
        for (double x :
             {r.t, r.lat_deg, r.lon_deg, r.h, r.v_N, r.v_E, r.v_D, r.roll_deg, r.pitch_deg, r.yaw_deg})
          h.add(x);
      lines["reference " + c.name] = h.hex();
      cases.push_back(std::move(c));
    }
  }
  return cases;
}

/// The Monte Carlo's bits: 11 vehicles (a pack and a tail on every lane width) of `seed` with each preset
/// grade's errors drawn on the fly (Philox, float Box–Muller, the error model) over one case, advanced in
/// one call from an even sample and in uneven calls from odd ones (the paired and the sample-by-sample
/// noise paths): every vehicle's navigation and error state at the end, hashed. Equal calls must agree.
int hash_montecarlo(const Case& c, std::map<std::string, std::string>& lines) {
  const std::size_t n = 11;
  int differ = 0;
  for (const sensors::ImuGrade& g : sensors::imu_grades()) {
    const auto run = [&](std::initializer_list<std::size_t> cuts) {
      montecarlo::MonteCarloBatch<SeedKernel> mc(n, io::to_state(c.initial), g.spec, c.samples.front().dt, 15,
                                                 1);
      std::size_t at = 0;
      for (std::size_t cut : cuts) {
        mc.advance(std::span<const Increment<double>>(c.samples.data() + at, cut - at), std::uint32_t(at));
        at = cut;
      }
      Hash h;
      for (std::size_t i = 0; i < n; ++i) {
        h.add(mc.state(i));
        sensors::ImuErrorState<double> e = mc.errors(i);
        e.for_each_field([&](double& x) { h.add(x); });
      }
      return h.hex();
    };
    const std::size_t all = c.samples.size();
    const std::string one = run({all}), split = run({1, 8, 9, 10, all / 2 + 1, all});
    differ += one != split;
    lines["montecarlo seed " + g.name + " " + c.name] = one;
  }
  return differ;
}

/// The scalar driver's hash of every epoch's whole state, and the batch engine against its final states.
/// Returns the number of batch runs that differ from the scalar.
template <class K>
int hash_kernel(const std::vector<Case>& cases, std::map<std::string, std::string>& lines) {
  constexpr std::size_t N = K::kSamples;
  std::vector<NavState<double>> finals;
  std::size_t epochs = SIZE_MAX;
  for (const Case& c : cases) {
    NavState<double> s = io::to_state(c.initial);
    Hash h;
    const std::size_t used =
        mechanize<K>(s, c.samples, [&](std::size_t, const NavState<double>& st) { h.add(st); });
    lines[std::string("kernel ") + std::string(K::kInfo.name) + " " + c.name] = h.hex();
    finals.push_back(s);
    epochs = std::min(epochs, used / N);
  }
  // A pack and a tail on every lane width (11 vehicles: 8 + 3, 4 + 4 + 3, 5 × 2 + 1), each vehicle a case.
  const std::size_t n = 11;
  std::vector<NavState<double>> init;
  for (std::size_t i = 0; i < n; ++i)
    init.push_back(io::to_state(cases[i % cases.size()].initial));
  // Every case has the same sample count, so the scalar final state is the state after `epochs` epochs.
  int differ = 0;
  struct Mode {
    const char* name;
    batch::Order order;
    int threads;
  };
  for (const Mode m : {Mode{"vehicle-major, 1 thread", batch::Order::vehicle_major, 1},
                       Mode{"vehicle-major, 2 threads", batch::Order::vehicle_major, 2},
                       Mode{"epoch-major, 2 threads", batch::Order::epoch_major, 2}}) {
    batch::VehicleBatch<K> b(init, {.threads = m.threads});
    batch::IncrementBlock in = b.make_increments(epochs);
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t k = 0; k < epochs * N; ++k)
        in.set(i, k, cases[i % cases.size()].samples[k]);
    b.run(in, m.order);
    for (std::size_t i = 0; i < n; ++i) {
      const std::vector<double> vb = fields(b.state(i)), vs = fields(finals[i % cases.size()]);
      std::size_t f = 0;
      while (f < vb.size() &&
             (std::memcmp(&vb[f], &vs[f], sizeof(double)) == 0 || (vb[f] != vb[f] && vs[f] != vs[f])))
        ++f;
      if (f < vb.size()) {
        std::fprintf(
            stderr,
            "golden: %.*s, %s, vehicle %zu (%s): batch state differs from the scalar driver's, first in "
            "field %zu: %.17g vs %.17g\n",
            int(K::kInfo.name.size()), K::kInfo.name.data(), m.name, i, cases[i % cases.size()].name.c_str(),
            f, vb[f], vs[f]);
        ++differ;
      }
    }
  }
  return differ;
}

std::map<std::string, std::string> read_golden(const std::string& path) {
  std::ifstream f(path);
  if (!f)
    throw io::InputError(path + ": cannot open the golden file");
  std::map<std::string, std::string> out;
  std::string line;
  for (int no = 1; std::getline(f, line); ++no) {
    if (line.empty() || line[0] == '#')
      continue;
    const auto last = line.rfind(' ');
    if (last == std::string::npos || line.size() - last - 1 != 16)
      throw io::InputError(path + ":" + std::to_string(no) + ": expected '<what> <16 hex digits>'");
    out[line.substr(0, last)] = line.substr(last + 1);
  }
  return out;
}

void write_golden(const std::string& path, const std::map<std::string, std::string>& lines) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp);
    f << "# strapbench golden hashes (FNV-1a 64 of the doubles' bytes): the reference increments and truth,\n"
         "# every kernel's whole state at every epoch (scalar driver), and the Monte Carlo's vehicles with "
         "each\n"
         "# grade's sensor errors. Every build must reproduce them.\n"
         "# Regenerate, in the commit that changes results on purpose: strapbench_golden --update <this "
         "file>\n";
    for (const auto& [what, hash] : lines)
      f << what << ' ' << hash << '\n';
    if (!f)
      throw io::InputError(tmp + ": cannot write");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
    throw io::InputError(path + ": cannot replace");
}

int run(int argc, char** argv) {
  std::string mode, path;
  if (argc == 3 && (std::strcmp(argv[1], "--check") == 0 || std::strcmp(argv[1], "--update") == 0)) {
    mode = argv[1];
    path = argv[2];
  } else if (argc != 1) {
    std::fprintf(stderr, "usage: strapbench_golden [--check FILE | --update FILE]\n");
    return 2;
  }
  std::map<std::string, std::string> lines;
  const std::vector<Case> cases = make_cases(lines);
  int differ = 0;
  for_each_kernel([&]<class K>() { differ += hash_kernel<K>(cases, lines); });
  for (const Case& c : cases)
    if (c.name == "flight@100Hz")
      differ += hash_montecarlo(c, lines);
  std::printf("golden: %zu hashes (%zu cases, %d kernels), built for %zu lanes per pack\n", lines.size(),
              cases.size(), Catalogue::size, kLanes<Batch>);
  if (mode == "--update") {
    if (differ)
      return std::fprintf(stderr, "golden: not updated: the batch engine differs from the scalar driver\n"),
             1;
    write_golden(path, lines);
    std::printf("golden: wrote %s\n", path.c_str());
    return 0;
  }
  if (mode.empty()) {
    for (const auto& [what, hash] : lines)
      std::printf("%s %s\n", what.c_str(), hash.c_str());
    return differ ? 1 : 0;
  }
  const std::map<std::string, std::string> golden = read_golden(path);
  int mismatches = 0;
  for (const auto& [what, hash] : lines) {
    const auto it = golden.find(what);
    if (it == golden.end()) {
      std::fprintf(stderr, "golden: %s: not in %s (a new kernel or case: run --update)\n", what.c_str(),
                   path.c_str());
      ++mismatches;
    } else if (it->second != hash) {
      std::fprintf(stderr, "golden: %s: %s here, %s in %s\n", what.c_str(), hash.c_str(), it->second.c_str(),
                   path.c_str());
      ++mismatches;
    }
  }
  for (const auto& [what, hash] : golden)
    if (!lines.count(what)) {
      std::fprintf(stderr, "golden: %s: in %s but not computed (a kernel or case gone)\n", what.c_str(),
                   path.c_str());
      ++mismatches;
    }
  std::printf("golden: %zu of %zu hashes equal %s; %d batch runs differ from the scalar\n",
              lines.size() - std::min<std::size_t>(lines.size(), mismatches), lines.size(), path.c_str(),
              differ);
  return mismatches || differ ? 1 : 0;
}

}  // namespace
}  // namespace strapbench

int main(int argc, char** argv) {
  try {
    return strapbench::run(argc, argv);
  } catch (const strapbench::io::InputError& e) {
    std::fprintf(stderr, "strapbench_golden: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "strapbench_golden: internal error: %s\n", e.what());
    return 3;
  }
}
