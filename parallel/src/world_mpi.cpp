// MPI: the build with STRAPBENCH_MPI. Without a launcher in the environment no MPI call is made, and every
// function behaves as the one-rank build (world_serial.cpp).
#include <mpi.h>

#include <cstdio>
#include <cstdlib>

#include "strapbench/parallel/world.hpp"

namespace strapbench::parallel {

namespace {
bool g_active = false;  // MPI_Init_thread was called by the Session
int g_rank = 0, g_size = 1;

bool launched_by_mpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"})
    if (std::getenv(v))
      return true;
  return false;
}

template <class T>
std::vector<T> gather_as(std::span<const T> mine, bool to_all, MPI_Datatype type) {
  if (!g_active)
    return {mine.begin(), mine.end()};
  const int count = int(mine.size());
  std::vector<int> counts(static_cast<std::size_t>(g_size)), displs(static_cast<std::size_t>(g_size));
  if (to_all)
    MPI_Allgather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, MPI_COMM_WORLD);
  else
    MPI_Gather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
  std::size_t total = 0;
  for (int r = 0; r < g_size; ++r) {
    displs[std::size_t(r)] = int(total);
    total += std::size_t(counts[std::size_t(r)]);
  }
  std::vector<T> all(to_all || g_rank == 0 ? total : 0);
  if (to_all)
    MPI_Allgatherv(mine.data(), count, type, all.data(), counts.data(), displs.data(), type, MPI_COMM_WORLD);
  else
    MPI_Gatherv(mine.data(), count, type, all.data(), counts.data(), displs.data(), type, 0, MPI_COMM_WORLD);
  return all;
}
}  // namespace

Session::Session(int& argc, char**& argv) {
  if (g_active || !launched_by_mpi())
    return;
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  MPI_Comm_rank(MPI_COMM_WORLD, &g_rank);
  MPI_Comm_size(MPI_COMM_WORLD, &g_size);
  g_active = true;
}

Session::~Session() {
  if (!g_active)
    return;
  MPI_Finalize();
  g_active = false;
  g_rank = 0;
  g_size = 1;
}

int rank() {
  return g_rank;
}
int size() {
  return g_size;
}
bool built_with_mpi() {
  return true;
}

std::vector<double> gather(std::span<const double> mine, bool to_all) {
  return gather_as(mine, to_all, MPI_DOUBLE);
}
std::vector<std::uint8_t> gather(std::span<const std::uint8_t> mine, bool to_all) {
  return gather_as(mine, to_all, MPI_UINT8_T);
}

void broadcast(std::span<double> data) {
  if (g_active)
    MPI_Bcast(data.data(), int(data.size()), MPI_DOUBLE, 0, MPI_COMM_WORLD);
}

std::uint64_t sum(std::uint64_t mine) {
  std::uint64_t all = mine;
  if (g_active)
    MPI_Allreduce(&mine, &all, 1, MPI_UINT64_T, MPI_SUM, MPI_COMM_WORLD);
  return all;
}
std::uint64_t min(std::uint64_t mine) {
  std::uint64_t all = mine;
  if (g_active)
    MPI_Allreduce(&mine, &all, 1, MPI_UINT64_T, MPI_MIN, MPI_COMM_WORLD);
  return all;
}
double max(double mine) {
  double all = mine;
  if (g_active)
    MPI_Allreduce(&mine, &all, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  return all;
}

Failure first_failure(int code) {
  if (!g_active)
    return code ? Failure{0, code} : Failure{};
  // MINLOC over (rank if failed, else size; code): the lowest failing rank and its code.
  struct {
    int key, code;
  } mine{code ? g_rank : g_size, code}, first{};
  MPI_Allreduce(&mine, &first, 1, MPI_2INT, MPI_MINLOC, MPI_COMM_WORLD);
  return first.key < g_size ? Failure{first.key, first.code} : Failure{};
}

void abort(int code) {
  std::fflush(stdout);
  std::fflush(stderr);
  if (g_active && g_size > 1)
    MPI_Abort(MPI_COMM_WORLD, code);
  std::exit(code);
}

}  // namespace strapbench::parallel
