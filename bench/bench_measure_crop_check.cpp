// Checks a clip bench_measure --keep left: its first frame is the centre of
// the source's first frame with the kept clip's aspect ratio, scaled (square
// pixels), not the whole frame stretched; and, given the cameras, the kept
// camera's field of view is the crop's. Exit 0 when both hold.
//
//   bench_measure_crop_check SOURCE_VIDEO KEPT_VIDEO [SOURCE_CAMERA KEPT_CAMERA]
//
// The crop is worked out here again, on its own, so a mistake in
// bench_measure's is not checked against itself.
#include <monocle/ontology/ontology_parse.hpp>

#include <fmt/format.h>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <cmath>
#include <exception>
#include <numbers>
#include <string>

namespace {

cv::Mat first_grey_frame(const std::string& video) {
  cv::VideoCapture capture(video);
  cv::Mat frame;
  if (!capture.isOpened() || !capture.read(frame) || frame.empty()) {
    throw std::runtime_error("cannot read a frame of " + video);
  }
  cv::Mat grey;
  if (frame.channels() == 1) {
    grey = frame;
  } else {
    cv::cvtColor(frame, grey, cv::COLOR_BGR2GRAY);
  }
  return grey;
}

// Mean absolute difference of two grey frames of one size, in grey levels.
double difference(const cv::Mat& a, const cv::Mat& b) {
  cv::Mat diff;
  cv::absdiff(a, b, diff);
  return cv::mean(diff)[0];
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3 && argc != 5) {
    fmt::print(stderr,
               "usage: bench_measure_crop_check SOURCE_VIDEO KEPT_VIDEO [SOURCE_CAMERA "
               "KEPT_CAMERA]\n");
    return 2;
  }
  try {
    const cv::Mat source = first_grey_frame(argv[1]);
    const cv::Mat kept = first_grey_frame(argv[2]);
    const double source_aspect = static_cast<double>(source.cols) / source.rows;
    const double kept_aspect = static_cast<double>(kept.cols) / kept.rows;
    // The largest centred rectangle of the kept clip's aspect ratio.
    double crop_width = source.cols;
    double crop_height = source.rows;
    if (source_aspect > kept_aspect) {
      crop_width = source.rows * kept_aspect;
    } else {
      crop_height = source.cols / kept_aspect;
    }
    const cv::Rect crop(static_cast<int>(std::lround((source.cols - crop_width) / 2.0)),
                        static_cast<int>(std::lround((source.rows - crop_height) / 2.0)),
                        static_cast<int>(std::lround(crop_width)),
                        static_cast<int>(std::lround(crop_height)));
    cv::Mat cropped;
    cv::Mat stretched;
    cv::resize(source(crop), cropped, kept.size(), 0, 0, cv::INTER_AREA);
    cv::resize(source, stretched, kept.size(), 0, 0, cv::INTER_AREA);
    const double to_crop = difference(kept, cropped);
    const double to_stretch = difference(kept, stretched);
    fmt::print(
        "{}: {}x{} from {}x{}: mean difference {:.2f} to the centre crop, {:.2f} to the "
        "stretch\n",
        argv[2], kept.cols, kept.rows, source.cols, source.rows, to_crop, to_stretch);
    // MJPG and the interpolation leave a few grey levels; a stretch of 4:3
    // to 16:9 or 1:1 moves edges by tens of pixels, far more than that.
    bool good = to_crop < 6.0 && to_crop < 0.5 * to_stretch;
    if (!good) fmt::print("the kept frame is not the source's centre crop scaled\n");
    if (argc == 5) {
      const monocle::CameraFile given = monocle::load_camera_file(argv[3], "the first camera");
      const monocle::CameraFile adjusted = monocle::load_camera_file(argv[4], "the second camera");
      if (!given.camera || !adjusted.camera || !given.camera->hfov_deg ||
          !adjusted.camera->hfov_deg) {
        throw std::runtime_error("both cameras need a camera section with hfov_deg");
      }
      const double half = *given.camera->hfov_deg * std::numbers::pi / 360.0;
      const double expected =
          std::atan(std::tan(half) * crop.width / source.cols) * 360.0 / std::numbers::pi;
      fmt::print("hfov {} -> {} (the crop's {:.4f})\n", *given.camera->hfov_deg,
                 *adjusted.camera->hfov_deg, expected);
      if (std::abs(*adjusted.camera->hfov_deg - expected) > 0.05) {
        fmt::print("the kept camera's field of view is not the crop's\n");
        good = false;
      }
      const bool same_rule =
          given.danger.has_value() == adjusted.danger.has_value() &&
          (!given.danger || (given.danger->distance_m == adjusted.danger->distance_m &&
                             given.danger->ttc_s == adjusted.danger->ttc_s));
      if (!same_rule || given.camera->height_m != adjusted.camera->height_m) {
        fmt::print("the kept camera lost the height or the danger rule of the clip's\n");
        good = false;
      }
    }
    return good ? 0 : 1;
  } catch (const std::exception& error) {
    fmt::print(stderr, "bench_measure_crop_check: {}\n", error.what());
    return 1;
  }
}
