// A small but real agent built against the frozen revision-1 headers in
// tests/abi/v1/include only: it stands for every plugin already shipped, so
// the tests can check that the current host (and a host whose structs have
// grown) still loads and runs it. Dark frame = obstacle, with a confidence, a
// time to contact, a region and diagnostics; it posts its reading, counts the
// messages it receives and logs through the host.
#include <monocle/sdk/agent_plugin.hpp>

// MONOCLE_STRUCT_HAS arrived after revision 1: seeing it means this file was
// compiled against the current sdk/include instead of the frozen copy.
#ifdef MONOCLE_STRUCT_HAS
#error "frozen_v1_agent.cpp must be built against tests/abi/v1/include only"
#endif

#include <cstdint>
#include <string>

namespace {

const monocle_param_decl kParams[] = {
    monocle::sdk::double_param("dark_below", 100.0, 0.0, 255.0, "gray level",
                               "mean gray level under which the frame counts as an obstacle"),
    monocle::sdk::double_param("ttc_s", 2.5, 0.0, 100.0, "s",
                               "time to contact reported with an obstacle"),
    monocle::sdk::bool_param("post_messages", true, "post the mean gray level as a message"),
};

const monocle_agent_descriptor kDescriptor = {
    sizeof(monocle_agent_descriptor),
    "frozen_v1",
    "Frozen revision-1 fixture",
    "1.0.0",
    "Dark frame = obstacle; built against the frozen revision-1 ABI headers. For tests.",
    kParams,
    sizeof(kParams) / sizeof(kParams[0])};

double mean_gray(const monocle_image_view& gray) {
  if (gray.data == nullptr || gray.width <= 0 || gray.height <= 0) return 0.0;
  uint64_t sum = 0;
  for (int32_t y = 0; y < gray.height; ++y) {
    const uint8_t* row = gray.data + static_cast<std::ptrdiff_t>(y) * gray.stride_bytes;
    for (int32_t x = 0; x < gray.width; ++x) sum += row[x];
  }
  return static_cast<double>(sum) /
         (static_cast<double>(gray.width) * static_cast<double>(gray.height));
}

class FrozenV1Agent final : public monocle::sdk::Agent {
 public:
  FrozenV1Agent(const monocle::sdk::Host& host, const monocle::sdk::Params& params)
      : host_(host),
        dark_below_(params.number("dark_below")),
        ttc_s_(params.number("ttc_s")),
        post_(params.flag("post_messages")) {
    host_.info("frozen_v1 ready");
  }
  FrozenV1Agent(const FrozenV1Agent&) = delete;
  FrozenV1Agent& operator=(const FrozenV1Agent&) = delete;
  FrozenV1Agent(FrozenV1Agent&&) = delete;
  FrozenV1Agent& operator=(FrozenV1Agent&&) = delete;
  ~FrozenV1Agent() override { host_.info("frozen_v1 destroyed"); }

  float evaluate_confidence(const monocle_frame& frame) override {
    return frame.gray.data != nullptr ? 0.6F : 0.0F;
  }

  void process(const monocle_frame& frame, monocle::sdk::Result& result) override {
    const double mean = mean_gray(frame.gray);
    const bool obstacle = mean < dark_below_;
    result.set_obstacle(obstacle);
    result.set_confidence(0.75F);
    result.set_ttc(obstacle ? ttc_s_ : INFINITY);
    result.set_region(frame.gray.width / 4, frame.gray.height / 4, frame.gray.width / 2,
                      frame.gray.height / 2);
    result.add_value("mean_gray", mean);
    result.add_value("messages_seen", static_cast<double>(messages_seen_));
    if (post_) host_.post(MONOCLE_INFORM, "mean_gray", mean, frame.sequence);
    host_.debug("frame " + std::to_string(frame.sequence) + ": mean gray " + std::to_string(mean));
  }

  void on_message(const monocle_message& /*message*/) override { ++messages_seen_; }

 private:
  monocle::sdk::Host host_;
  double dark_below_;
  double ttc_s_;
  bool post_;
  uint64_t messages_seen_ = 0;
};

}  // namespace

MONOCLE_AGENT_PLUGIN(FrozenV1Agent, kDescriptor)
