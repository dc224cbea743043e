// good.cpp built with -ffast-math (set on this file in CMakeLists.txt): the loader must refuse it.
#include "good.cpp"  // NOLINT(bugprone-suspicious-include)
