#include "monocle/decide/arbiter.hpp"

#include "monocle/decide/fused_arbiter.hpp"
#include "monocle/decide/ranking_arbiter.hpp"

namespace monocle {

bool takes_part(const AgentFrameReport& report) noexcept {
  return report.has_result && !report.quarantined &&
         report.confidence() >= kLeastEstimateConfidence;
}

std::unique_ptr<Arbiter> make_arbiter(const HostSettings& host,
                                      const std::optional<ConfidenceCalibration>& calibration) {
  switch (host.arbiter) {
    case ArbiterKind::calibrated:
      return std::make_unique<CalibratedArbiter>(host.hysteresis,
                                                 calibration.value_or(ConfidenceCalibration{}));
    case ArbiterKind::fused:
      return std::make_unique<FusedArbiter>(host.hysteresis, calibration);
    case ArbiterKind::most_confident:
      break;
  }
  return std::make_unique<MostConfidentArbiter>(host.hysteresis);
}

}  // namespace monocle
