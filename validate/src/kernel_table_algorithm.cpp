// Per-update algorithm errors of every catalogue kernel (algorithm_errors.hpp), instantiated once here.
#include <type_traits>

#include "strapbench/kernels/catalogue.hpp"
#include "strapbench/validate/kernel_table.hpp"

namespace strapbench::validate::detail {

namespace {

template <class S>
struct RotationExact : std::false_type {};  // sculling::PolynomialTaylor integrates ∫Rf itself
template <template <class> class S>
struct RotationExact<S<rotation::Exact>> : std::true_type {};
template <int N>
struct RotationExact<sculling::MultiSample<N, rotation::Exact>> : std::true_type {};
template <int N, bool R>
struct RotationExact<sculling::SecondOrder<N, R>> : std::true_type {};  // the closed form on the totals
template <int N, int M>
struct RotationExact<sculling::PolynomialTaylor<N, M>> : std::true_type {};
template <int M, int K, int I>
struct RotationExact<sculling::ChebyshevPicard<M, K, I>> : std::true_type {};  // ∫Rf as well

}  // namespace

std::vector<AlgFn> algorithm_functions() {
  std::vector<AlgFn> f;
  for_each_kernel([&]<class K>() { f.push_back(&algorithm_errors<K>); });
  return f;
}

std::vector<bool> rotation_exact_flags() {
  std::vector<bool> f;
  for_each_kernel([&]<class K>() {
    f.push_back(RotationExact<typename PartsOf<K>::velocity_type::sculling_type>::value);
  });
  return f;
}

}  // namespace strapbench::validate::detail
