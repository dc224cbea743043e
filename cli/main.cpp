// strapbench: one executable, one subcommand per job.
#include <cstdio>
#include <cstring>
#include <exception>
#include <optional>
#include <string_view>

#include "agree.hpp"
#include "commands.hpp"
#include "strapbench/io/error.hpp"
#include "strapbench/parallel/world.hpp"

namespace {

struct Command {
  const char* name;
  const char* help;
  int (*run)(int, char**, int);
  bool ranks = false;  ///< runs over MPI ranks when started by mpirun (parallel/world.hpp)
};

// One line per subcommand.
constexpr Command kCommands[] = {
    {"report",
     "the main job: every kernel x motion x rate against exact references; report, JSON, CSV, plots",
     strapbench::cli::cmd_report},
    {"mechanize", "run a kernel over an IMU increment file from an initial state",
     strapbench::cli::cmd_mechanize},
    {"kernels", "print the kernel catalogue", strapbench::cli::cmd_kernels},
    {"propagate", "many vehicles at once on the batch engine (SIMD packs, threads)",
     strapbench::cli::cmd_propagate, true},
    {"reference", "exact IMU increments and truth of analytic motions", strapbench::cli::cmd_reference},
    {"gate", "regression gates for CI: accuracy, work (instruction counts), speed (U test)",
     strapbench::cli::cmd_gate},
    {"compare", "errors of a navigation file against a truth file: table, JSON, plot",
     strapbench::cli::cmd_compare},
    {"montecarlo", "N vehicles with their own IMU errors against the error-state model's covariance",
     strapbench::cli::cmd_montecarlo, true},
};

int usage(std::FILE* to) {
  std::fprintf(to,
               "usage: strapbench COMMAND [options]   (strapbench COMMAND --help for its options)\n"
               "       strapbench --version\n\n");
  for (const auto& c : kCommands)
    std::fprintf(to, "  %-12s %s\n", c.name, c.help);
  return to == stdout ? 0 : 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2)
    return usage(stderr);
  const std::string_view name = argv[1];
  if (name == "--help" || name == "-h" || name == "help")
    return usage(stdout);
  if (name == "--version")
    return strapbench::cli::print_version();
  for (const auto& c : kCommands) {
    if (name != c.name)
      continue;
    namespace parallel = strapbench::parallel;
    std::optional<parallel::Session> ranks;
    if (c.ranks)
      ranks.emplace(argc, argv);
    // A failure on one rank alone, after the ranks agreed on the input, ends the whole job: the others
    // would wait for it forever.
    const auto fail = [&](int code, const char* kind, const char* what) {
      if (parallel::size() > 1) {
        std::fprintf(stderr, "strapbench %s: rank %d of %d: %s: %s; aborting the job\n", c.name,
                     parallel::rank(), parallel::size(), kind, what);
        parallel::abort(code);
      }
      std::fprintf(stderr, "strapbench %s: %s: %s\n", c.name, kind, what);
      return code;
    };
    try {
      return c.run(argc, argv, 2);
    } catch (const strapbench::cli::AgreedFailure& e) {  // every rank is here: leave together
      if (e.report)
        std::fprintf(stderr, "strapbench %s: %s: %s\n", c.name, e.code == 2 ? "error" : "internal error",
                     e.what());
      return e.code;
    } catch (const strapbench::io::InputError& e) {
      return fail(2, "error", e.what());
    } catch (const std::exception& e) {
      return fail(3, "internal error", e.what());
    }
  }
  std::fprintf(stderr, "strapbench: unknown command '%s'\n\n", argv[1]);
  return usage(stderr);
}
