// Reports what ABI revision 4 hands an agent with each frame: whether the
// image is in colour, whether the host derived the small gray image, its
// factor and size, and whether its pixels are the SDK's reduction of the
// frame's gray plane (largest difference, gray levels). Built twice: as
// frame_probe, which declares MONOCLE_READS_SMALL_GRAY, and, with
// FRAME_PROBE_READS=0, as frame_probe_gray, which reads only the gray plane.
#include <monocle/sdk/agent_plugin.hpp>
#include <monocle/sdk/opencv.hpp>
#include <monocle/sdk/small_gray.hpp>

#include <opencv2/core.hpp>

#ifndef FRAME_PROBE_READS
#define FRAME_PROBE_READS MONOCLE_READS_SMALL_GRAY
#endif

namespace {

constexpr uint32_t kReads = FRAME_PROBE_READS;

const monocle_agent_descriptor kDescriptor = {
    sizeof(monocle_agent_descriptor),
    kReads != 0 ? "frame_probe" : "frame_probe_gray",
    "Frame probe (test)",
    "1.0.0",
    "Echoes what the host derived for this frame: colour, small gray image, factor.",
    nullptr,
    0,
    0,
    kReads};

class FrameProbe final : public monocle::sdk::Agent {
 public:
  FrameProbe(const monocle::sdk::Host& /*host*/, const monocle::sdk::Params& /*params*/) {}

  float evaluate_confidence(const monocle_frame& /*frame*/) override { return 0.5F; }

  void process(const monocle_frame& frame, monocle::sdk::Result& result) override {
    result.set_confidence(0.5F);
    result.add_value("image_colour", frame.image.format == MONOCLE_PIXEL_BGR8 ? 1.0 : 0.0);
    result.add_value("image_width", frame.image.width);
    const cv::Mat small = monocle::sdk::small_gray_of(frame);
    const int factor = monocle::sdk::small_factor_of(frame);
    result.add_value("has_small_gray", small.empty() ? 0.0 : 1.0);
    result.add_value("small_factor", factor);
    if (small.empty()) return;
    result.add_value("small_width", small.cols);
    result.add_value("small_height", small.rows);
    monocle::sdk::reduce_by(monocle::sdk::gray_of(frame), factor, own_);
    const double difference =
        own_.size() == small.size() ? cv::norm(own_, small, cv::NORM_INF) : 255.0;
    result.add_value("small_gray_difference", difference);
  }

 private:
  cv::Mat own_;
};

}  // namespace

MONOCLE_AGENT_PLUGIN(FrameProbe, kDescriptor)
