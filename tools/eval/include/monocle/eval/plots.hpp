// Pictures of a run, drawn with OpenCV: each agent's confidence over time
// (the paper's figures 8-13) and a contact sheet of decided frames. The
// drawing pieces (colours, confidence lines and strips, the decision banner,
// regions) are the overlay video's, from core/view.
#ifndef MONOCLE_EVAL_PLOTS_HPP
#define MONOCLE_EVAL_PLOTS_HPP

#include "monocle/eval/calibration.hpp"
#include "monocle/eval/labels.hpp"
#include "monocle/eval/trace.hpp"
#include "monocle/hardware/frame_source.hpp"

#include <opencv2/core.hpp>

#include <string>
#include <vector>

namespace monocle {

// White canvas: one line per agent (confidence 0..1 against frame), the
// ground-truth obstacle frames shaded, and strips below for the chosen
// agent, the system's obstacle answer and the truth.
cv::Mat draw_confidence_plot(const std::string& title, const std::vector<FrameTrace>& trace,
                             const std::vector<FrameLabel>& labels,
                             const std::vector<std::string>& agent_ids);

// About `count` frames spread over the clip, each with the decision banner
// (frame, agent, confidence, TTC, obstacle yes/no, truth) and the chosen
// agent's region in its colour (`agent_ids` in ontology order, as for the
// plot). Reads the source again; throws InputError if it cannot be opened.
cv::Mat draw_contact_sheet(const SourceOptions& source, const std::vector<FrameTrace>& trace,
                           const std::vector<FrameLabel>& labels,
                           const std::vector<std::string>& agent_ids, int count = 12);

// The reliability diagram of one agent's confidence: per confidence bin, the
// share of its answers that were right against their mean confidence (a
// calibrated agent lies on the diagonal), with each bin's count below.
cv::Mat draw_reliability_diagram(const std::string& title, const CalibrationMetrics& calibration,
                                 const cv::Scalar& colour);

}  // namespace monocle

#endif
