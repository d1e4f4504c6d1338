// Live --imu and --odometry for a run: starts the receivers the addresses
// name (inputs/), points the frame source at their latest values, and
// counts, frame by frame, how often each was unknown for the summary.
#ifndef MONOCLE_RUN_LIVE_INPUTS_HPP
#define MONOCLE_RUN_LIVE_INPUTS_HPP

#include "monocle/decide/decision.hpp"
#include "monocle/hardware/frame_source.hpp"
#include "monocle/inputs/latest_value.hpp"
#include "monocle/inputs/live_input_address.hpp"
#include "monocle/inputs/live_receiver.hpp"
#include "monocle/output/run_summary.hpp"

#include <memory>
#include <optional>

namespace monocle {

struct LiveInputOptions {
  std::optional<LiveInputAddress> imu;       // --imu mqtt://... or udp://...
  std::optional<LiveInputAddress> odometry;  // --odometry mqtt://... or udp://...
};

class LiveInputs {
 public:
  // Starts receiving and sets source.imu_feed / odometry_feed. Throws
  // InputError naming the flag when a UDP port cannot be listened on; an
  // MQTT broker that is away is no error (the input is unknown meanwhile).
  LiveInputs(const LiveInputOptions& options, SourceOptions& source);

  // One decided frame: an input that was unknown on it is counted.
  void count(const FrameRecord& record);
  // The accounts of the live inputs, into the summary.
  void fill(RunSummary& summary) const;

 private:
  template <class T>
  struct Input {
    std::string address;
    std::shared_ptr<LatestValue<T>> value;
    std::unique_ptr<LiveReceiver> receiver;  // declared last: stops first
    uint64_t unknown_frames = 0;
  };
  template <class T>
  static std::optional<Input<T>> start(const std::optional<LiveInputAddress>& address,
                                       const char* flag);
  template <class T>
  static std::optional<LiveInputAccount> account(const std::optional<Input<T>>& input);

  std::optional<Input<Orientation>> imu_;
  std::optional<Input<double>> odometry_;
};

}  // namespace monocle

#endif
