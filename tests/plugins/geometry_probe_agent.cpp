// Reports back what ABI revision 2 hands an agent with each frame (camera,
// danger, speed) and fills the typed result members revision 2 adds
// (distance, focus of expansion, free-space boundary), so a test can check
// both directions through the real host.
#include <monocle/sdk/agent_plugin.hpp>

#include <array>
#include <cmath>

namespace {

const monocle_agent_descriptor kDescriptor = {
    sizeof(monocle_agent_descriptor),
    "geometry_probe",
    "Geometry probe (test)",
    "1.0.0",
    "Echoes the frame's camera, danger and speed; reports typed distance, FOE and free space.",
    nullptr,
    0,
    0,  // reserved_r4
    0};

class GeometryProbe final : public monocle::sdk::Agent {
 public:
  GeometryProbe(const monocle::sdk::Host& /*host*/, const monocle::sdk::Params& /*params*/) {}

  float evaluate_confidence(const monocle_frame& /*frame*/) override { return 0.5F; }

  void process(const monocle_frame& frame, monocle::sdk::Result& result) override {
    result.set_confidence(0.5F);
    const monocle_camera* camera = monocle::sdk::camera_of(frame);
    result.add_value("has_camera", camera != nullptr ? 1.0 : 0.0);
    if (camera != nullptr) {
      result.add_value("height_m", camera->height_m);
      result.add_value("fx", camera->fx);
      result.add_value("fy", camera->fy);
      result.add_value("cx", camera->cx);
      result.add_value("cy", camera->cy);
    }
    if (const monocle_danger* danger = monocle::sdk::danger_of(frame); danger != nullptr) {
      result.add_value("danger_distance_m", danger->distance_m);
      result.add_value("danger_ttc_s", danger->ttc_s);
    }
    result.add_value("speed_mps", monocle::sdk::speed_of(frame));
    result.add_value("pitch_known", frame.orientation_known);
    result.add_value("pitch_deg", frame.pitch_deg);
    result.set_distance(2.5);
    result.set_focus_of_expansion(10.0F, 20.0F);
    const std::array<float, 4> free{1.0F, 2.0F, INFINITY, 3.0F};
    result.set_free_space(free.data(), free.size());
  }
};

}  // namespace

MONOCLE_AGENT_PLUGIN(GeometryProbe, kDescriptor)
