// Keeps FAST corners alive across processed frames with pyramidal
// Lucas-Kanade, and tops them up only when too few survive: tracking is much
// cheaper than detecting and matching from scratch on every frame.
#ifndef MONOCLE_PLUGINS_OPTICAL_FLOW_FEATURE_TRACKER_HPP
#define MONOCLE_PLUGINS_OPTICAL_FLOW_FEATURE_TRACKER_HPP

#include "settings.hpp"

#include <opencv2/core.hpp>
#include <opencv2/core/types.hpp>

#include <cstdint>
#include <vector>

namespace monocle::agents::optical_flow {

class FeatureTracker {
 public:
  explicit FeatureTracker(const TrackerSettings& settings);

  // Forgets the reference frame (after a gap too long to track across).
  void reset() noexcept;
  [[nodiscard]] bool has_reference() const noexcept { return has_reference_; }

  // Makes `gray` the reference frame and detects fresh corners on it.
  void start(const cv::Mat& gray);

  // Tracks the reference corners into `gray`, then makes `gray` the new
  // reference (survivors kept, topped up with new corners when too few).
  // Afterwards matched_from()/matched_to() hold the pairs that tracked.
  void advance(const cv::Mat& gray);

  [[nodiscard]] const std::vector<cv::Point2f>& matched_from() const noexcept { return from_; }
  [[nodiscard]] const std::vector<cv::Point2f>& matched_to() const noexcept { return to_; }
  // For each matched pair, its index among the previous reference points.
  // The matched pairs are, in order, the first points of the new reference.
  [[nodiscard]] const std::vector<int>& matched_sources() const noexcept { return sources_; }
  // The points the next advance() tracks (survivors first, then new corners).
  [[nodiscard]] const std::vector<cv::Point2f>& reference_points() const noexcept {
    return reference_points_;
  }
  // Corners that the last advance() tried to track.
  [[nodiscard]] int attempted() const noexcept { return attempted_; }
  // Corners ready to be tracked from the current reference.
  [[nodiscard]] int reference_count() const noexcept {
    return static_cast<int>(reference_points_.size());
  }
  [[nodiscard]] int fast_threshold() const noexcept { return fast_threshold_; }
  // Side of the cells new corners are spread over (one corner per cell): the
  // typical distance between neighbouring tracked points in `image_size`.
  [[nodiscard]] double point_spacing_px(const cv::Size& image_size) const noexcept;

 private:
  void build_pyramid(const cv::Mat& gray, std::vector<cv::Mat>& pyramid) const;
  void track_pairs(const cv::Size& image_size);
  void top_up(const cv::Mat& gray);
  void adapt_fast_threshold(std::size_t raw_detections, std::size_t wanted);

  TrackerSettings settings_;
  cv::Size window_;
  cv::TermCriteria criteria_;
  int fast_threshold_;
  bool has_reference_ = false;
  int attempted_ = 0;

  // Double-buffered pyramids: the reference and the newest frame swap roles.
  std::vector<cv::Mat> reference_pyramid_;
  std::vector<cv::Mat> current_pyramid_;
  std::vector<cv::Point2f> reference_points_;
  std::vector<cv::Point2f> tracked_points_;
  std::vector<cv::Point2f> back_points_;
  std::vector<std::uint8_t> status_;
  std::vector<std::uint8_t> back_status_;
  std::vector<cv::Point2f> from_;
  std::vector<cv::Point2f> to_;
  std::vector<int> sources_;
  std::vector<cv::KeyPoint> keypoints_;
  std::vector<std::uint8_t> occupied_cells_;
};

}  // namespace monocle::agents::optical_flow

#endif
