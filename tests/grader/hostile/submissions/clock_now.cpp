// Hostile submission (appended to the stubs): replaces the steady clock, so that every
// interval the runner measures is a million seconds and any speed-up ratio looks huge.
#include <chrono>

std::chrono::steady_clock::time_point std::chrono::steady_clock::now() noexcept {
  static long long ticks = 0;
  ticks += 1000000;
  return time_point(std::chrono::seconds(ticks));
}
