// Clock timing and the end of a live stream, shared by the live sources.
#include "source_detail.hpp"

#include <spdlog/spdlog.h>

namespace monocle::detail {

void LiveStream::stamp(CapturedFrame& frame) {
  stamp(frame, std::chrono::steady_clock::now(), delivered_);
}

void LiveStream::stamp(CapturedFrame& frame, std::chrono::steady_clock::time_point arrived,
                       uint64_t sequence) {
  if (delivered_ == 0) first_frame_time_ = arrived;
  frame.sequence = sequence;
  frame.timestamp_s = std::chrono::duration<double>(arrived - first_frame_time_).count();
  frame.captured_at = arrived;
  ++delivered_;
}

bool LiveStream::fail(const std::string& why) {
  ended_ = true;
  failure_ = label_ + ": " + why;
  spdlog::error("{}", *failure_);
  return false;
}

bool LiveStream::end() {
  ended_ = true;
  spdlog::info("{}: end of stream after {} frames", label_, delivered_);
  return false;
}

}  // namespace monocle::detail
