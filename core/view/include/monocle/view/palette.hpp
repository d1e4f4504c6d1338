// The colours and lettering every picture of a run shares: the overlay video,
// the evaluation's confidence plots and contact sheets.
#ifndef MONOCLE_VIEW_PALETTE_HPP
#define MONOCLE_VIEW_PALETTE_HPP

#include <opencv2/core.hpp>

#include <cstddef>
#include <string>

namespace monocle {

// BGR.
inline const cv::Scalar kInkBlack(0, 0, 0);
inline const cv::Scalar kInkWhite(255, 255, 255);
inline const cv::Scalar kGridGrey(220, 220, 220);
inline const cv::Scalar kObstacleRed(40, 40, 220);
inline const cv::Scalar kClearGreen(60, 170, 60);
inline const cv::Scalar kUnknownGray(160, 160, 160);
inline const cv::Scalar kNearOrange(0, 140, 255);
inline const cv::Scalar kMiddleYellow(0, 220, 255);

// The colour an agent gets in every picture, by its position in the ontology.
cv::Scalar agent_colour(size_t index);

// Anti-aliased Hershey simplex text with its baseline at `at`.
void put_text(cv::Mat& canvas, const std::string& text, cv::Point at, double scale = 0.42,
              const cv::Scalar& colour = kInkBlack, int thickness = 1);

}  // namespace monocle

#endif
