#include "monocle/schedule/urgency.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace monocle {
namespace {

constexpr double kUnbounded = std::numeric_limits<double>::infinity();

// Seconds the result may stand on account of one measure: infinite when
// the measure puts danger out of reach (moving away, free as far as seen),
// negative when it is already too near. `value` is the result's measure,
// `threshold` the danger rule's, `closing_speed` how fast the measure falls
// (1 s per s for a TTC, the speed for a distance; 0 when unknown).
double standing_time(double value, double threshold, double closing_speed, double elapsed_s,
                     const UrgencyRule& rule) noexcept {
  if (std::isnan(value)) return -1.0;
  if (value == kUnbounded) return kUnbounded;
  if (value < rule.margin * threshold) return -1.0;
  if (!(closing_speed > 0.0)) return kUnbounded;  // only the age bound applies
  const double now = value - closing_speed * elapsed_s;
  if (now < rule.margin * threshold) return -1.0;
  return rule.slack_share * (value - threshold) / closing_speed;
}

}  // namespace

CarryVerdict judge_carry(const AgentFrameReport& report, const monocle_frame& frame, int max_age,
                         const UrgencyRule& rule) noexcept {
  if (!report.has_result) return CarryVerdict::no_result;
  if (report.result_frame == frame.sequence) return CarryVerdict::fresh;
  const monocle_result& result = report.result;
  if (result.obstacle != 0) return CarryVerdict::obstacle;
  if (report.age(frame.sequence) >= static_cast<uint64_t>(std::max(1, max_age))) {
    return CarryVerdict::too_old;
  }
  if (report.evaluated &&
      std::fabs(report.gate_confidence - report.result_gate_confidence) >= rule.scene_change) {
    return CarryVerdict::scene_changed;
  }
  const double elapsed_s = std::max(0.0, frame.timestamp_s - report.result_t);
  if (elapsed_s > rule.max_age_s) return CarryVerdict::too_old;
  const monocle_danger danger =
      frame.danger != nullptr ? *frame.danger : monocle_danger{sizeof(monocle_danger), 0.0, 0.0};
  bool judged = false;
  double allowed_s = kUnbounded;
  if (result.has_ttc != 0 && danger.ttc_s > 0.0 && !std::isnan(result.ttc_s)) {
    // A negative TTC is an object moving away: never soon. (The cast keeps
    // clang-tidy 14 from calling this ternary of two doubles narrowing.)
    const double ttc = result.ttc_s < 0.0 ? kUnbounded : static_cast<double>(result.ttc_s);
    allowed_s = std::min(allowed_s, standing_time(ttc, danger.ttc_s, 1.0, elapsed_s, rule));
    judged = true;
  }
  if (result.has_distance != 0 && danger.distance_m > 0.0 && !std::isnan(result.distance_m)) {
    const double speed = frame.speed_known != 0 ? std::fabs(frame.speed_mps) : 0.0;
    allowed_s = std::min(
        allowed_s, standing_time(result.distance_m, danger.distance_m, speed, elapsed_s, rule));
    judged = true;
  }
  if (!judged) return CarryVerdict::no_measure;
  if (allowed_s < 0.0 || elapsed_s > allowed_s) return CarryVerdict::near_danger;
  return CarryVerdict::calm;
}

const char* carry_verdict_text(CarryVerdict verdict) noexcept {
  switch (verdict) {
    case CarryVerdict::fresh:
      return "fresh";
    case CarryVerdict::calm:
      return "calm";
    case CarryVerdict::no_result:
      return "no result";
    case CarryVerdict::obstacle:
      return "obstacle";
    case CarryVerdict::no_measure:
      return "no measure";
    case CarryVerdict::near_danger:
      return "near danger";
    case CarryVerdict::scene_changed:
      return "scene changed";
    case CarryVerdict::too_old:
      return "too old";
  }
  return "unknown";
}

}  // namespace monocle
