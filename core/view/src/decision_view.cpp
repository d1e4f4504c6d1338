#include "monocle/view/decision_view.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace monocle {
namespace {

std::optional<double> named_value(const monocle_result& result, const char* name) {
  for (uint32_t i = 0; i < result.value_count && i < MONOCLE_MAX_VALUES; ++i) {
    if (std::strncmp(result.values[i].name, name, MONOCLE_VALUE_NAME_SIZE) == 0) {
      const double value = result.values[i].value;
      return std::isfinite(value) ? std::optional<double>(value) : std::nullopt;
    }
  }
  return std::nullopt;
}

}  // namespace

DecisionView decision_view_of(const FrameRecord& record) {
  const Decision& decision = record.decision;
  DecisionView view;
  view.frame = record.frame;
  view.t = record.t;
  view.known = decision.known;
  view.obstacle = decision.obstacle;
  view.distance_m = decision.distance_m;
  view.agent = decision.agent;
  view.confidence = decision.confidence;
  view.ttc_s = decision.ttc_s;
  for (const AgentFrameReport& report : record.agents) {
    AgentView agent;
    agent.id = report.agent_id;
    agent.confidence = report.confidence();
    agent.ran = report.ran;
    if (report.has_result) {
      const monocle_result& result = report.result;
      agent.obstacle = result.obstacle != 0;
      if (result.has_region != 0 && result.region.width > 0 && result.region.height > 0) {
        agent.region =
            cv::Rect(result.region.x, result.region.y, result.region.width, result.region.height);
      }
      if (result.has_foe != 0 && std::isfinite(result.foe_x) && std::isfinite(result.foe_y)) {
        agent.focus_of_expansion = cv::Point2d(result.foe_x, result.foe_y);
      } else {
        const std::optional<double> foe_x = named_value(result, kFocusOfExpansionX);
        const std::optional<double> foe_y = named_value(result, kFocusOfExpansionY);
        if (foe_x && foe_y) agent.focus_of_expansion = cv::Point2d(*foe_x, *foe_y);
      }
      const uint32_t bins =
          std::min<uint32_t>(result.free_space_count, MONOCLE_MAX_FREE_SPACE_BINS);
      agent.free_space_m.assign(result.free_space_m, result.free_space_m + bins);
    }
    view.agents.push_back(std::move(agent));
  }
  return view;
}

}  // namespace monocle
