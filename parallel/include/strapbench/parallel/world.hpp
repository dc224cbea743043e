// The ranks of one job: MPI when the process was started by an MPI launcher and the build has MPI
// (STRAPBENCH_MPI), one rank otherwise. Everything a command needs from MPI is here, so that the commands
// have one code path: with one rank every call below is a copy or a no-op.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace strapbench::parallel {

/// Starts MPI if the environment shows an MPI launcher (OMPI_COMM_WORLD_SIZE, PMI_SIZE or PMIX_RANK) and
/// the build has MPI; finalizes it when destroyed. Without a launcher no MPI call is made at all.
///
/// Invariant: at most one Session at a time, created by the main thread (MPI_THREAD_FUNNELED: OpenMP
/// threads never call MPI).
class Session {
 public:
  Session(int& argc, char**& argv);
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;
};

/// This process's rank, 0..size()-1 (0 without a Session).
int rank();
/// The number of ranks (1 without a Session).
int size();
inline bool root() {
  return rank() == 0;
}
/// True when this build was made with MPI (whether or not this run uses it).
bool built_with_mpi();

/// A half-open range of vehicle indices.
struct Range {
  std::size_t first = 0, last = 0;
  std::size_t size() const { return last - first; }
};

/// The vehicles rank r of R owns: n vehicles in blocks of `block` (the last block may be short), and
/// blocks ⌊b·r/R⌋ … ⌊b·(r+1)/R⌋ − 1 for rank r, b the number of blocks. Contiguous and in rank order, so
/// that rank order is block order and vehicle order.
Range owned(std::size_t n, std::size_t block, int r, int ranks);

/// Every rank's `mine`, concatenated in rank order: on every rank when `to_all`, else on rank 0 only (the
/// others get an empty vector). Collective.
std::vector<double> gather(std::span<const double> mine, bool to_all);
std::vector<std::uint8_t> gather(std::span<const std::uint8_t> mine, bool to_all);

/// Rank 0's `data` on every rank (same size on every rank). Collective.
void broadcast(std::span<double> data);

/// Reductions over the ranks, on every rank. Collective. Integers and the maximum are exact in any order.
std::uint64_t sum(std::uint64_t mine);
std::uint64_t min(std::uint64_t mine);
double max(double mine);

/// The lowest rank whose `code` is not 0, and its code; {-1, 0} when every rank's code is 0. Collective.
struct Failure {
  int rank = -1, code = 0;
};
Failure first_failure(int code);

/// Ends the whole job with exit code `code`: MPI_Abort with more than one rank, std::exit otherwise.
[[noreturn]] void abort(int code);

}  // namespace strapbench::parallel
