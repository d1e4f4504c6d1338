// A small, well-behaved agent for the ABI and end-to-end tests: reports an
// obstacle when the frame's mean gray level is below a threshold, with a
// confidence that the tests can steer through parameters.
#include <monocle/sdk/agent_plugin.hpp>
#include <monocle/sdk/opencv.hpp>

#include <opencv2/core.hpp>

namespace {

constexpr const char* kModes[] = {"constant", "alternating", "ramp", nullptr};

const monocle_param_decl kParams[] = {
    monocle::sdk::double_param("dark_below", 100.0, 0.0, 255.0, "gray level",
                               "mean gray level under which the frame counts as an obstacle"),
    monocle::sdk::double_param("confidence", 0.8, 0.0, 1.0, nullptr,
                               "confidence reported in constant mode"),
    monocle::sdk::choice_param("mode", "constant", kModes,
                               "how confidence changes: constant, alternating (0.9/0.1), ramp"),
    monocle::sdk::int_param("ramp_frames", 10, 1, 1000, "frames", "frames for the ramp to reach 1"),
    monocle::sdk::bool_param("post_messages", true, "post the result to the message space"),
};

const monocle_agent_descriptor kDescriptor = {
    sizeof(monocle_agent_descriptor),
    "test_good",
    "Test agent (good)",
    "1.0.0",
    "Dark frame = obstacle; confidence steered by parameters. For tests.",
    kParams,
    sizeof(kParams) / sizeof(kParams[0]),
    0,  // reserved_r4
    0};

class TestGoodAgent final : public monocle::sdk::Agent {
 public:
  TestGoodAgent(const monocle::sdk::Host& host, const monocle::sdk::Params& params)
      : host_(host),
        dark_below_(params.number("dark_below")),
        confidence_(static_cast<float>(params.number("confidence"))),
        mode_(params.text("mode")),
        ramp_frames_(params.integer("ramp_frames")),
        post_(params.flag("post_messages")) {
    host_.debug("created, mode " + mode_);
  }

  float evaluate_confidence(const monocle_frame& frame) override {
    if (mode_ == "alternating") return frame.sequence % 2 == 0 ? 0.9F : 0.1F;
    if (mode_ == "ramp") {
      return std::min(1.0F, static_cast<float>(frame.sequence) / static_cast<float>(ramp_frames_));
    }
    return confidence_;
  }

  void process(const monocle_frame& frame, monocle::sdk::Result& result) override {
    const double mean = cv::mean(monocle::sdk::gray_of(frame))[0];
    result.set_obstacle(mean < dark_below_);
    result.set_confidence(evaluate_confidence(frame));
    result.set_ttc(mean < dark_below_ ? 1.5 : INFINITY);
    result.set_region(0, 0, frame.gray.width, frame.gray.height);
    result.add_value("mean_gray", mean);
    if (post_) host_.post(MONOCLE_INFORM, "mean_gray", mean, frame.sequence);
  }

 private:
  monocle::sdk::Host host_;
  double dark_below_;
  float confidence_;
  std::string mode_;
  int ramp_frames_;
  bool post_;
};

}  // namespace

MONOCLE_AGENT_PLUGIN(TestGoodAgent, kDescriptor)
