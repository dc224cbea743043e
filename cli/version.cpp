// strapbench --version: what a bug report needs to say about the build.
#include <cstdio>

#include "commands.hpp"
#include "strapbench/batch/soa.hpp"

namespace strapbench::cli {

int print_version() {
  // -march decides which xsimd architecture the batch lane type is: a native build on AVX-512 runs 8 doubles
  // per pack, an x86-64-v3 build 4, a default build 2 (SSE2).
  std::printf("strapbench %s (%s build, -march=%s, SIMD %s: %zu doubles per pack, %s)\n", STRAPBENCH_VERSION,
              STRAPBENCH_BUILD_TYPE, *STRAPBENCH_MARCH ? STRAPBENCH_MARCH : "(compiler default)",
              xsimd::default_arch::name(), batch::kPack,
#if defined(__clang__)
              "clang " __clang_version__
#elif defined(__GNUC__)
              "gcc " __VERSION__
#else
              "unknown compiler"
#endif
  );
  return 0;
}

}  // namespace strapbench::cli
