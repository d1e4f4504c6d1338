// Drawing pieces shared by the overlay video (overlay.hpp) and the
// evaluation's pictures (tools/eval plots): confidence lines and strips over
// frames, the decision banner, agents' regions and the focus of expansion.
#ifndef MONOCLE_VIEW_DRAWING_HPP
#define MONOCLE_VIEW_DRAWING_HPP

#include "monocle/view/decision_view.hpp"

#include <opencv2/core.hpp>

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace monocle {

// `slots` equal cells (frames) across `area`, left to right; confidence 0 at
// its bottom edge, 1 at its top.
struct SlotAxis {
  cv::Rect area;
  size_t slots = 1;
  // Left edge of slot `slot` (fractions allowed: slot + 0.5 is its middle).
  [[nodiscard]] int x(double slot) const;
  // Height of `confidence`, clamped to 0..1.
  [[nodiscard]] int y(double confidence) const;
};

// One agent's confidence at some slots of an axis.
struct ConfidenceSeries {
  cv::Scalar colour;
  std::vector<std::pair<size_t, double>> points;  // slot, confidence
};

// Each series as a line through the middles of its slots.
void draw_confidence_lines(cv::Mat& canvas, const SlotAxis& axis,
                           const std::vector<ConfidenceSeries>& series, int thickness = 2);

// A row of cells from `top` to `top + height`, one per slot, filled with its
// colour; slots without one are left as they are.
void draw_slot_cells(cv::Mat& canvas, const SlotAxis& axis, int top, int height,
                     const std::vector<std::optional<cv::Scalar>>& colours);

// The colour of a decision: obstacle red, clear green.
cv::Scalar decision_colour(bool obstacle);

// A black band across the top of `image`: frame number, chosen agent and its
// confidence, TTC and distance when known, and OBSTACLE / clear; `note` goes
// after the latter. `scale` 1 suits an image 240-320 pixels wide.
void draw_decision_banner(cv::Mat& image, const DecisionView& view, double scale,
                          const std::string& note = {});

// Height of the band draw_decision_banner draws at `scale`.
int decision_banner_height(double scale);

enum class AgentMarks { chosen_only, every_agent };

// Agents' regions, each in its agent's colour (the chosen one thicker), the
// focus of expansion where an agent reports one, and along the bottom edge
// the free-space boundary of the chosen agent (else the first that reports
// one): one cell per column bin, red nearer than 1 m, orange than 2 m,
// yellow than 4 m, green beyond, outlined in the agent's colour. Coordinates are frame
// pixels times `pixel_scale` (the image may be a resized frame).
void draw_agent_marks(cv::Mat& image, const DecisionView& view, AgentMarks which,
                      double pixel_scale = 1.0, double line_scale = 1.0);

}  // namespace monocle

#endif
