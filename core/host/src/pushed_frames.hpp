// The hardware agent's place for frames an embedding program pushes
// (Host::push): a FrameSource that hands the session the one frame offered
// for this step, copied, so the program's buffer is read during push() only.
#ifndef MONOCLE_HOST_SRC_PUSHED_FRAMES_HPP
#define MONOCLE_HOST_SRC_PUSHED_FRAMES_HPP

#include "monocle/hardware/frame_source.hpp"
#include "monocle/host/host.hpp"

#include <optional>

namespace monocle::host {

class PushedFrames final : public FrameSource {
 public:
  explicit PushedFrames(const PushOptions& options);

  // [host thread] The frame the next call of next() delivers; `frame` must
  // stay valid until then. Throws Error for a frame that is not well-formed.
  void offer(const Frame& frame);

  bool next(CapturedFrame& captured) override;
  [[nodiscard]] SourceKind kind() const noexcept override;
  [[nodiscard]] std::string describe() const override;
  [[nodiscard]] double nominal_fps() const noexcept override;
  // Nothing to let go of: each frame is copied into the session's
  // CapturedFrame, never into a buffer of this source.
  void detach_buffers() override {}

 private:
  PushOptions options_;
  const Frame* offered_ = nullptr;
  uint64_t sequence_ = 0;
  std::optional<double> last_timestamp_s_;
};

}  // namespace monocle::host

#endif
