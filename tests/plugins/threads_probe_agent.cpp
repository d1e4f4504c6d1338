// Reports OpenCV's thread count in the process it runs in (cv::getNumThreads
// as a result value), for the isolation test that checks the runner applies
// host.opencv_threads as the host does in its own process.
#include <monocle/sdk/agent_plugin.hpp>

#include <opencv2/core/utility.hpp>

namespace {

const monocle_agent_descriptor kDescriptor = {
    sizeof(monocle_agent_descriptor),
    "threads_probe",
    "OpenCV threads probe (test)",
    "1.0.0",
    "Reports cv::getNumThreads() of the process it runs in.",
    nullptr,
    0,
    0,  // reserved_r4
    0};

class ThreadsProbe final : public monocle::sdk::Agent {
 public:
  ThreadsProbe(const monocle::sdk::Host& /*host*/, const monocle::sdk::Params& /*params*/) {}

  float evaluate_confidence(const monocle_frame& /*frame*/) override { return 0.5F; }

  void process(const monocle_frame& /*frame*/, monocle::sdk::Result& result) override {
    result.set_confidence(0.5F);
    result.add_value("opencv_threads", cv::getNumThreads());
  }
};

}  // namespace

MONOCLE_AGENT_PLUGIN(ThreadsProbe, kDescriptor)
