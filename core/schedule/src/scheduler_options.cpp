#include "monocle/schedule/scheduler_options.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace monocle {

std::chrono::microseconds frame_budget_for(double fps) noexcept {
  const double rate = (std::isfinite(fps) && fps > 0.0) ? fps : 30.0;
  return std::chrono::microseconds(static_cast<int64_t>(std::llround(1e6 / rate)));
}

std::chrono::milliseconds watchdog_for(std::chrono::microseconds frame_budget) noexcept {
  const auto thirty_frames =
      std::chrono::duration_cast<std::chrono::milliseconds>(frame_budget * 30);
  return std::max(std::chrono::milliseconds(1000), thirty_frames);
}

}  // namespace monocle
