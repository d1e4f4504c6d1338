#include "monocle/ontology/ontology.hpp"

#include <algorithm>

namespace monocle {

const char* arbiter_name(ArbiterKind kind) noexcept {
  switch (kind) {
    case ArbiterKind::calibrated:
      return "calibrated";
    case ArbiterKind::fused:
      return "fused";
    case ArbiterKind::most_confident:
      break;
  }
  return "most_confident";
}

CameraSettings intrinsics_at_size(CameraSettings camera, int width, int height) noexcept {
  if (!camera.fx.has_value() || !camera.image_width.has_value() ||
      !camera.image_height.has_value()) {
    return camera;
  }
  const double scale_x = static_cast<double>(width) / *camera.image_width;
  const double scale_y = static_cast<double>(height) / *camera.image_height;
  camera.fy = camera.fy.value_or(*camera.fx) * scale_y;
  camera.fx = *camera.fx * scale_x;
  if (camera.cx.has_value()) camera.cx = *camera.cx * scale_x;
  if (camera.cy.has_value()) camera.cy = *camera.cy * scale_y;
  camera.image_width.reset();
  camera.image_height.reset();
  return camera;
}

std::vector<const AgentSettings*> Ontology::enabled_agents() const {
  std::vector<const AgentSettings*> enabled;
  for (const AgentSettings& agent : agents) {
    if (agent.enabled) enabled.push_back(&agent);
  }
  return enabled;
}

const AgentSettings* Ontology::find_agent(std::string_view id) const {
  const auto found = std::find_if(agents.begin(), agents.end(),
                                  [&](const AgentSettings& agent) { return agent.id == id; });
  return found != agents.end() ? &*found : nullptr;
}

}  // namespace monocle
