// An agent for the scheduler tests: its confidence follows a step pattern
// set by parameters, it can be made slow, it notices being entered from
// two threads at once (which the host's strands must never allow): the
// second caller fails fatally, so the host quarantines it and says why, and
// it reports which thread ran its estimation (thread_tag()).
#include <monocle/sdk/agent_plugin.hpp>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <thread>

namespace {

// The calling thread's id as a number below 2^52, so a double holds it
// exactly; a test computes the same of its own thread to compare.
uint64_t thread_tag() {
  return std::hash<std::thread::id>{}(std::this_thread::get_id()) % (uint64_t{1} << 52U);
}

const monocle_param_decl kParams[] = {
    monocle::sdk::double_param("confidence", 0.9, 0.0, 1.0, nullptr,
                               "confidence before switch_frame"),
    monocle::sdk::double_param("confidence_after", 0.9, 0.0, 1.0, nullptr,
                               "confidence from switch_frame on"),
    monocle::sdk::int_param("switch_frame", 0, 0, 1000000, "frame",
                            "first frame of confidence_after; 0 = never switch"),
    monocle::sdk::int_param("process_sleep_ms", 0, 0, 10000, "ms", "time process() sleeps"),
    monocle::sdk::int_param("check_sleep_ms", 0, 0, 1000, "ms",
                            "time evaluate_confidence() sleeps (widens the re-entry window)"),
};

const monocle_agent_descriptor kDescriptor = {
    sizeof(monocle_agent_descriptor),
    "scheduling_probe",
    "Scheduling probe",
    "1.0.0",
    "Steerable confidence, optional slowness, re-entry detection. For scheduler tests.",
    kParams,
    sizeof(kParams) / sizeof(kParams[0]),
    0,  // reserved_r4
    0};

class SchedulingProbe final : public monocle::sdk::Agent {
 public:
  SchedulingProbe(const monocle::sdk::Host& /*host*/, const monocle::sdk::Params& params)
      : before_(static_cast<float>(params.number("confidence"))),
        after_(static_cast<float>(params.number("confidence_after"))),
        switch_frame_(static_cast<uint64_t>(params.integer("switch_frame"))),
        process_sleep_(params.integer("process_sleep_ms")),
        check_sleep_(params.integer("check_sleep_ms")) {}

  float evaluate_confidence(const monocle_frame& frame) override {
    const EntryGuard guard(inside_);
    std::this_thread::sleep_for(check_sleep_);
    return confidence_on(frame.sequence);
  }

  void process(const monocle_frame& frame, monocle::sdk::Result& result) override {
    const EntryGuard guard(inside_);
    std::this_thread::sleep_for(process_sleep_);
    ++process_calls_;
    const float confidence = confidence_on(frame.sequence);
    result.set_obstacle(confidence > 0.5F);
    result.set_confidence(confidence);
    result.add_value("process_calls", static_cast<double>(process_calls_));
    result.add_value("frame", static_cast<double>(frame.sequence));
    // Which thread called: a hash small enough to survive a double exactly.
    result.add_value("thread", static_cast<double>(thread_tag()));
  }

 private:
  // Marks the agent as inside a call; a second caller while it is inside
  // means two threads called one agent at once.
  class EntryGuard {
   public:
    explicit EntryGuard(std::atomic<bool>& inside) : inside_(inside) {
      // Throwing here skips the destructor: the first caller stays inside.
      if (inside_.exchange(true))
        throw monocle::sdk::FatalError("entered concurrently from two threads");
    }
    EntryGuard(const EntryGuard&) = delete;
    EntryGuard& operator=(const EntryGuard&) = delete;
    EntryGuard(EntryGuard&&) = delete;
    EntryGuard& operator=(EntryGuard&&) = delete;
    ~EntryGuard() { inside_.store(false); }

   private:
    std::atomic<bool>& inside_;
  };

  [[nodiscard]] float confidence_on(uint64_t frame) const noexcept {
    return (switch_frame_ != 0 && frame >= switch_frame_) ? after_ : before_;
  }

  float before_;
  float after_;
  uint64_t switch_frame_;
  std::chrono::milliseconds process_sleep_;
  std::chrono::milliseconds check_sleep_;
  std::atomic<bool> inside_ = false;
  uint64_t process_calls_ = 0;
};

}  // namespace

MONOCLE_AGENT_PLUGIN(SchedulingProbe, kDescriptor)
