// The paper's confidence cue for optical flow: how much gradient the scene
// has. Measured cheaply on a downscaled copy so it can run on every frame.
#ifndef MONOCLE_PLUGINS_OPTICAL_FLOW_TEXTURE_METER_HPP
#define MONOCLE_PLUGINS_OPTICAL_FLOW_TEXTURE_METER_HPP

#include "settings.hpp"

#include <monocle/agent_abi.h>
#include <monocle/plugins/common/working_image.hpp>

#include <opencv2/core.hpp>

namespace monocle::agents::optical_flow {

class TextureMeter {
 public:
  explicit TextureMeter(const TextureSettings& settings)
      : settings_(settings), small_(settings.analysis_width_px, 0.0) {}

  // Share (0..1) of downscaled pixels whose L1 gradient |dI/dx|+|dI/dy|, in
  // gray levels per downscaled pixel, exceeds the threshold. A share rather
  // than a mean magnitude: a few strong edges on a plain wall give a high
  // mean but still nothing to track across most of the image. The
  // downscaled image is the host's small gray one when its factor is ours.
  double textured_share(const monocle_frame& frame);

 private:
  TextureSettings settings_;
  // Reused across frames: fresh memory is expensive on the target machines.
  plugins::common::WorkingImage small_;
  cv::Mat dx_;
  cv::Mat dy_;
  cv::Mat abs_dx_;
  cv::Mat abs_dy_;
  cv::Mat magnitude_;
  cv::Mat textured_;
};

}  // namespace monocle::agents::optical_flow

#endif
