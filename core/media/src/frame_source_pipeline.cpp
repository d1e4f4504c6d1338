// Frames from a GStreamer pipeline ending in appsink, timed by the steady
// clock like every live source. Run through GstreamerPipeline, which reads
// the pipeline's bus, so an element that fails mid-stream is an input
// failure naming it, not a clean end.
#include "gstreamer_pipeline.hpp"
#include "source_detail.hpp"

namespace monocle::detail {
namespace {

class PipelineSource final : public FrameSource {
 public:
  PipelineSource(const std::string& description, const std::atomic<bool>* stop, bool latest_wins)
      : stream_("GStreamer pipeline '" + description + "'"),
        pipeline_(description, stop, latest_wins) {}

  bool next(CapturedFrame& frame) override {
    if (stream_.ended()) return false;
    std::string why;
    GstreamerPipeline::Arrival arrival;
    switch (pipeline_.pull(decoded_, why, arrival)) {
      case GstreamerPipeline::Pulled::end_of_stream:
        // A pipeline may end on purpose (num-buffers, a file played out);
        // one that ends before its first frame delivered nothing at all.
        return stream_.delivered() == 0 ? stream_.fail("delivered no frame") : stream_.end();
      case GstreamerPipeline::Pulled::error:
        return stream_.fail("GStreamer error after " + std::to_string(stream_.delivered()) +
                            " frames from " + why);
      case GstreamerPipeline::Pulled::frame:
        break;
    }
    if (!planes_.assign(decoded_, frame, why)) return stream_.fail(why);
    // Numbered among all the buffers that reached appsink: a dropped
    // buffer's number is missing from the stream.
    stream_.stamp(frame, arrival.at, arrival.sequence);
    return true;
  }

  [[nodiscard]] SourceKind kind() const noexcept override { return SourceKind::pipeline_or_url; }

  [[nodiscard]] std::string describe() const override {
    const std::string size = decoded_.empty() ? "size not known yet" : size_text(decoded_);
    return stream_.label() + " (" + size + ", " + fps_text(nominal_fps()) + ", GStreamer" +
           (pipeline_.drops() ? ", latest frame wins" : "") + ")";
  }

  [[nodiscard]] double nominal_fps() const noexcept override { return pipeline_.fps(); }
  [[nodiscard]] std::optional<std::string> failure() const override { return stream_.failure(); }
  [[nodiscard]] uint64_t dropped_frames() const override { return pipeline_.dropped(); }
  void detach_buffers() override {
    decoded_.release();
    planes_.detach();
  }

 private:
  LiveStream stream_;
  GstreamerPipeline pipeline_;
  cv::Mat decoded_;  // the pipeline's buffers are copied into this one
  FramePlanes planes_;
};

}  // namespace

std::unique_ptr<FrameSource> open_pipeline_source(const std::string& description,
                                                  const std::atomic<bool>* stop, bool latest_wins) {
  return std::make_unique<PipelineSource>(description, stop, latest_wins);
}

}  // namespace monocle::detail
