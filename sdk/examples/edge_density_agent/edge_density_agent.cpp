// Example agent: the share of strong edges in the central region. Few edges
// up close means a featureless surface fills the view. It shows the whole
// SDK surface: declared parameters, a cheap confidence check kept apart from
// the full estimate, diagnostics, a region, and logging through the host.
#include <monocle/sdk/agent_plugin.hpp>
#include <monocle/sdk/opencv.hpp>

#include <opencv2/imgproc.hpp>

namespace {

const monocle_param_decl kParams[] = {
    monocle::sdk::double_param("edge_share_below", 0.02, 0.0, 1.0, nullptr,
                               "central edge-pixel share under which the view counts as blocked"),
    monocle::sdk::int_param("canny_low", 40, 1, 255, "gray level", "lower Canny threshold"),
};

const monocle_agent_descriptor kDescriptor = {
    sizeof(monocle_agent_descriptor),
    "edge_density",
    "Edge density (SDK example)",
    "0.1.0",
    "Reports an obstacle when the central region has almost no edges.",
    kParams,
    2,
    0,   // reserved_r4
    0};  // reads: the gray plane only (add MONOCLE_READS_COLOUR to be given colour)

class EdgeDensityAgent final : public monocle::sdk::Agent {
 public:
  EdgeDensityAgent(const monocle::sdk::Host& host, const monocle::sdk::Params& params)
      : host_(host),
        edge_share_below_(params.number("edge_share_below")),
        canny_low_(params.number("canny_low")) {
    host_.info("edge_density ready");
  }

  float evaluate_confidence(const monocle_frame& /*frame*/) override { return 0.5F; }

  void process(const monocle_frame& frame, monocle::sdk::Result& result) override {
    const cv::Mat gray = monocle::sdk::gray_of(frame);
    const cv::Rect centre(gray.cols / 4, gray.rows / 4, gray.cols / 2, gray.rows / 2);
    cv::Canny(gray(centre), edges_, canny_low_, canny_low_ * 3.0);
    const double share =
        static_cast<double>(cv::countNonZero(edges_)) / static_cast<double>(edges_.total());
    result.set_obstacle(share < edge_share_below_);
    result.set_confidence(0.5F);
    result.set_region(centre.x, centre.y, centre.width, centre.height);
    result.add_value("edge_share", share);
  }

 private:
  monocle::sdk::Host host_;
  double edge_share_below_;
  double canny_low_;
  cv::Mat edges_;  // reused between frames
};

}  // namespace

MONOCLE_AGENT_PLUGIN(EdgeDensityAgent, kDescriptor)
