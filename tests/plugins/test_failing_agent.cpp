// An agent whose calls fail on purpose, to prove that a faulty agent is
// contained: by a status, by a C++ exception caught in the SDK, or fatally.
#include <monocle/sdk/agent_plugin.hpp>

#include <stdexcept>

namespace {

constexpr const char* kHow[] = {"throw", "fatal", "every_third", nullptr};

const monocle_param_decl kParams[] = {
    monocle::sdk::choice_param("how", "throw", kHow,
                               "throw: process() always throws; fatal: asks for quarantine on "
                               "frame 2; every_third: fails on every third frame only"),
};

const monocle_agent_descriptor kDescriptor = {sizeof(monocle_agent_descriptor),
                                              "test_failing",
                                              "Test agent (failing)",
                                              "1.0.0",
                                              "Fails in process() on purpose. For tests.",
                                              kParams,
                                              1,
                                              0,  // reserved_r4
                                              0};

class TestFailingAgent final : public monocle::sdk::Agent {
 public:
  TestFailingAgent(const monocle::sdk::Host& /*host*/, const monocle::sdk::Params& params)
      : how_(params.text("how")) {}

  float evaluate_confidence(const monocle_frame& /*frame*/) override { return 0.99F; }

  void process(const monocle_frame& frame, monocle::sdk::Result& result) override {
    if (how_ == "throw")
      throw std::runtime_error("deliberate failure in frame " + std::to_string(frame.sequence));
    if (how_ == "fatal" && frame.sequence >= 2)
      throw monocle::sdk::FatalError("deliberate fatal failure");
    if (how_ == "every_third" && frame.sequence % 3 == 2)
      throw std::runtime_error("every third frame");
    result.set_obstacle(true);
    result.set_confidence(0.99F);
  }

 private:
  std::string how_;
};

}  // namespace

MONOCLE_AGENT_PLUGIN(TestFailingAgent, kDescriptor)
