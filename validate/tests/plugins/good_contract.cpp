// good.cpp built with contraction on (CMakeLists.txt sets -ffp-contract=fast on this file, after the
// targets' -ffp-contract=off): the loader must refuse it.
#include "good.cpp"  // NOLINT(bugprone-suspicious-include)
