// One rank: the build without MPI. Every collective is a copy.
#include <cstdlib>

#include "strapbench/parallel/world.hpp"

namespace strapbench::parallel {

Session::Session(int&, char**&) {}
Session::~Session() = default;
int rank() {
  return 0;
}
int size() {
  return 1;
}
bool built_with_mpi() {
  return false;
}
std::vector<double> gather(std::span<const double> mine, bool) {
  return {mine.begin(), mine.end()};
}
std::vector<std::uint8_t> gather(std::span<const std::uint8_t> mine, bool) {
  return {mine.begin(), mine.end()};
}
void broadcast(std::span<double>) {}
std::uint64_t sum(std::uint64_t mine) {
  return mine;
}
std::uint64_t min(std::uint64_t mine) {
  return mine;
}
double max(double mine) {
  return mine;
}
Failure first_failure(int code) {
  return code ? Failure{0, code} : Failure{};
}
void abort(int code) {
  std::exit(code);
}

}  // namespace strapbench::parallel
