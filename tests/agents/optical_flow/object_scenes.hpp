// Synthetic scenes with independently moving objects, for the per-object time
// to contact: textured boxes that approach the (static) camera along their own
// line of sight, each at its own speed, pasted over a background that stands
// still or expands slowly about the image centre (a far wall approached).
#ifndef MONOCLE_TESTS_AGENTS_OPTICAL_FLOW_OBJECT_SCENES_HPP
#define MONOCLE_TESTS_AGENTS_OPTICAL_FLOW_OBJECT_SCENES_HPP

#include <flow_scenes.hpp>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

namespace monocle::test {

struct ApproachingBox {
  cv::Point2d centre_px;     // where it is seen at t = 0
  cv::Size2d start_size_px;  // its image size at t = 0
  double start_distance_m = 3.0;
  double speed_m_s = 1.0;  // towards the camera
  std::uint64_t seed = 1;
  // The point it expands about (its focus of expansion): its own centre when
  // it comes straight at the camera; elsewhere when it passes beside it.
  std::optional<cv::Point2d> expansion_centre_px;

  [[nodiscard]] cv::Point2d focus() const { return expansion_centre_px.value_or(centre_px); }
  [[nodiscard]] cv::Point2d centre_at(double t) const {
    return focus() + (centre_px - focus()) * magnification_at(t);
  }

  [[nodiscard]] double distance_at(double t) const { return start_distance_m - speed_m_s * t; }
  [[nodiscard]] double ttc_at(double t) const { return distance_at(t) / speed_m_s; }
  [[nodiscard]] double magnification_at(double t) const {
    return start_distance_m / distance_at(t);
  }
  // Its image box at time t.
  [[nodiscard]] cv::Rect box_at(double t) const {
    const double m = magnification_at(t);
    const cv::Size2d size(start_size_px.width * m, start_size_px.height * m);
    const cv::Point2d centre = centre_at(t);
    return {cv::Point(static_cast<int>(std::lround(centre.x - size.width / 2)),
                      static_cast<int>(std::lround(centre.y - size.height / 2))),
            cv::Size(static_cast<int>(std::lround(size.width)),
                     static_cast<int>(std::lround(size.height)))};
  }
};

struct ObjectScene {
  cv::Size frame_size{640, 360};
  double fps = 30.0;
  int frames = 25;
  // Time to contact of the background at t = 0; infinite: it stands still.
  double background_ttc_s = std::numeric_limits<double>::infinity();
  std::uint64_t background_seed = 101;
  std::vector<ApproachingBox> boxes;
};

inline cv::Mat magnified_about(const cv::Mat& texture, cv::Size frame_size, double magnification,
                               cv::Point2d texture_anchor, cv::Point2d image_anchor) {
  cv::Mat transform = cv::getRotationMatrix2D(cv::Point2f(texture_anchor), 0.0, magnification);
  transform.at<double>(0, 2) += image_anchor.x - texture_anchor.x;
  transform.at<double>(1, 2) += image_anchor.y - texture_anchor.y;
  cv::Mat frame;
  cv::warpAffine(texture, frame, transform, frame_size, cv::INTER_LINEAR, cv::BORDER_REFLECT_101);
  return frame;
}

// SceneFrame::true_ttc_s is the soonest box's TTC.
inline std::vector<SceneFrame> object_sequence(const ObjectScene& scene) {
  const cv::Size background_size(scene.frame_size.width + 200, scene.frame_size.height + 200);
  const cv::Mat background = natural_texture(background_size, scene.background_seed);
  const cv::Point2d image_centre(scene.frame_size.width * 0.5, scene.frame_size.height * 0.5);
  const cv::Point2d background_centre(background_size.width * 0.5, background_size.height * 0.5);
  std::vector<cv::Mat> box_textures;
  for (const ApproachingBox& box : scene.boxes) {
    box_textures.push_back(natural_texture(cv::Size(static_cast<int>(box.start_size_px.width) + 2,
                                                    static_cast<int>(box.start_size_px.height) + 2),
                                           box.seed));
  }
  std::vector<SceneFrame> frames;
  for (int k = 0; k < scene.frames; ++k) {
    const double t = k / scene.fps;
    const double background_m = std::isfinite(scene.background_ttc_s)
                                    ? scene.background_ttc_s / (scene.background_ttc_s - t)
                                    : 1.0;
    cv::Mat image = magnified_about(background, scene.frame_size, background_m, background_centre,
                                    image_centre);
    double soonest = std::numeric_limits<double>::infinity();
    // Nearer boxes are drawn last, over farther ones.
    std::vector<std::size_t> order(scene.boxes.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return scene.boxes[a].distance_at(t) > scene.boxes[b].distance_at(t);
    });
    for (const std::size_t i : order) {
      const ApproachingBox& box = scene.boxes[i];
      const cv::Mat& texture = box_textures[i];
      const cv::Point2d texture_centre(texture.cols * 0.5, texture.rows * 0.5);
      const cv::Mat layer = magnified_about(texture, scene.frame_size, box.magnification_at(t),
                                            texture_centre, box.centre_at(t));
      const cv::Rect inside = box.box_at(t) & cv::Rect(cv::Point(0, 0), scene.frame_size);
      layer(inside).copyTo(image(inside));
      soonest = std::min(soonest, box.ttc_at(t));
    }
    frames.push_back({image, t, soonest});
  }
  return frames;
}

inline double overlap_share(const cv::Rect& reported, const cv::Rect& truth) {
  const double common = (reported & truth).area();
  return truth.area() > 0 ? common / truth.area() : 0.0;
}

}  // namespace monocle::test

#endif
