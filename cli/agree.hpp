// Bad input over many ranks: every rank checks before any work, then the ranks agree, so that all of them
// stop together (exit code 2 on every rank) and the error is reported once.
#pragma once

#include <exception>
#include <stdexcept>
#include <string>

#include "options.hpp"
#include "strapbench/io/error.hpp"
#include "strapbench/parallel/world.hpp"

namespace strapbench::cli {

/// Thrown on every rank when the ranks agreed that one failed; `report`: this rank is the lowest failing
/// one, the one that prints the message (main.cpp).
struct AgreedFailure : std::runtime_error {
  AgreedFailure(int c, bool r, const std::string& what) : std::runtime_error(what), code(c), report(r) {}
  int code;  ///< 2 bad input, 3 internal error
  bool report;
};

/// Runs `check` (parsing, validation, reading inputs) on every rank, then agrees: returns on every rank if
/// none threw, else throws AgreedFailure on every rank. Collective.
template <class F>
void agree(F&& check) {
  int code = 0;
  std::string what;
  try {
    check();
  } catch (const io::InputError& e) {
    code = 2, what = e.what();
  } catch (const std::exception& e) {
    code = 3, what = e.what();
  }
  const parallel::Failure first = parallel::first_failure(code);
  if (first.rank >= 0)
    throw AgreedFailure(first.code, first.rank == parallel::rank(), what);
}

/// parse() on every rank, agreed: false (after rank 0 alone printed the help) when --help was given: the
/// command exits 0. Collective.
inline bool parse_agreed(CLI::App& app, int argc, char** argv, int first) {
  bool run = false;
  agree([&] { run = parse(app, argc, argv, first); });
  if (!run && parallel::root())
    print_help(app);
  return run;
}

}  // namespace strapbench::cli
