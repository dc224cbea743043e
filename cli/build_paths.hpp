// What cli/CMakeLists.txt tells the commands about the build (its type, the scripts they run and the
// Python that runs them), with the value each takes when a build does not say.
#pragma once

#ifndef STRAPBENCH_BUILD_TYPE
#define STRAPBENCH_BUILD_TYPE "unknown"
#endif
#ifndef STRAPBENCH_SYSTEM_PYTHON3
#define STRAPBENCH_SYSTEM_PYTHON3 "/usr/bin/python3"
#endif
#ifndef STRAPBENCH_PLOT_SCRIPT
#define STRAPBENCH_PLOT_SCRIPT ""
#endif
#ifndef STRAPBENCH_SPEED_GATE_SCRIPT
#define STRAPBENCH_SPEED_GATE_SCRIPT ""
#endif
#ifndef STRAPBENCH_MONTECARLO_PLOT_SCRIPT
#define STRAPBENCH_MONTECARLO_PLOT_SCRIPT ""
#endif
