// What a picture shows of one frame's decision: the decision, and per agent
// its confidence, its region and what else can be drawn. Built from a
// FrameRecord for the overlay video; the evaluation builds it from the
// decision lines it read back.
#ifndef MONOCLE_VIEW_DECISION_VIEW_HPP
#define MONOCLE_VIEW_DECISION_VIEW_HPP

#include "monocle/decide/decision.hpp"

#include <opencv2/core.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace monocle {

struct AgentView {
  std::string id;
  double confidence = 0.0;  // the confidence the arbiter used on this frame
  bool ran = false;         // a fresh result this frame (else carried, or none)
  std::optional<bool> obstacle;
  std::optional<cv::Rect> region;                 // frame pixels
  std::optional<cv::Point2d> focus_of_expansion;  // frame pixels
  // The free-space boundary, metres per column bin left to right
  // (+infinity: free as far as the agent can tell); empty when not reported.
  std::vector<float> free_space_m;
};

struct DecisionView {
  uint64_t frame = 0;
  double t = 0.0;
  bool known = true;  // false: the decision was "unknown" (no agent had an estimate)
  bool obstacle = false;
  std::optional<std::string> agent;  // whose result was taken
  double confidence = 0.0;
  std::optional<double> ttc_s;       // finite time to contact of the chosen result
  std::optional<double> distance_m;  // distance to the obstacle, when the chosen result has one
  std::vector<AgentView> agents;     // in ontology order: agent_colour(i) is agents[i]'s
};

// The named values an agent reports that pictures use.
inline constexpr const char* kFocusOfExpansionX = "foe_x";
inline constexpr const char* kFocusOfExpansionY = "foe_y";

// The view of one frame: the decision's typed distance, each result's typed
// focus of expansion (else its foe_x/foe_y values) and free-space boundary.
DecisionView decision_view_of(const FrameRecord& record);

}  // namespace monocle

#endif
