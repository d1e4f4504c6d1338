#include "monocle/run/live_inputs.hpp"

#include "monocle/base/diagnostics.hpp"

#include <fmt/format.h>

#include <unistd.h>

#include <stdexcept>

namespace monocle {

template <class T>
std::optional<LiveInputs::Input<T>> LiveInputs::start(
    const std::optional<LiveInputAddress>& address, const char* flag) {
  if (!address.has_value()) return std::nullopt;
  Input<T> input;
  input.address = address->text();
  const std::string name = fmt::format("--{} {}", flag, input.address);
  input.value = std::make_shared<LatestValue<T>>(name);
  try {
    input.receiver = start_receiver(
        *address, name, fmt::format("monocle-{}-{}", ::getpid(), flag),
        [value = input.value](std::string_view payload, SteadyClock::time_point received_at) {
          value->offer(payload, received_at);
        });
  } catch (const std::runtime_error& error) {
    throw InputError({Diagnostic{std::string("--") + flag,
                                 {},
                                 fmt::format("{}: {}; pick another port, or a host of this "
                                             "machine",
                                             input.address, error.what())}});
  }
  return input;
}

template <class T>
std::optional<LiveInputAccount> LiveInputs::account(const std::optional<Input<T>>& input) {
  if (!input.has_value()) return std::nullopt;
  return LiveInputAccount{input->address, input->value->received(), input->value->malformed(),
                          input->value->out_of_order(), input->unknown_frames};
}

LiveInputs::LiveInputs(const LiveInputOptions& options, SourceOptions& source)
    : imu_(start<Orientation>(options.imu, "imu")),
      odometry_(start<double>(options.odometry, "odometry")) {
  if (imu_.has_value()) {
    source.imu_feed = imu_->value;
    source.imu.reset();
  }
  if (odometry_.has_value()) {
    source.odometry_feed = odometry_->value;
    source.odometry.reset();
  }
}

void LiveInputs::count(const FrameRecord& record) {
  if (imu_.has_value() && !record.imu_input.age_s.has_value()) ++imu_->unknown_frames;
  if (odometry_.has_value() && !record.odometry_input.age_s.has_value()) {
    ++odometry_->unknown_frames;
  }
}

void LiveInputs::fill(RunSummary& summary) const {
  summary.imu_input = account(imu_);
  summary.odometry_input = account(odometry_);
}

}  // namespace monocle
