// A stand-in for libhwy's timer calibration, preloaded (LD_PRELOAD) under
// valgrind by scripts/dev/bench-engine.sh --instructions: libhwy, loaded with
// the video encoder, times itself with rdtscp, which valgrind does not decode
// on some CPUs, and elevsim_bench would stop at start-up. No engine step calls it.
#include <cstdint>

namespace hwy {
namespace platform {
uint64_t TimerResolution() { return 1; }
}  // namespace platform
}  // namespace hwy
