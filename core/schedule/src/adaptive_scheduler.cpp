#include "monocle/schedule/adaptive_scheduler.hpp"

#include "monocle/agent/call_deadline.hpp"
#include "monocle/schedule/agent_step.hpp"
#include "monocle/schedule/execution_rate.hpp"
#include "monocle/schedule/hang_guard.hpp"
#include "monocle/schedule/scheduler_options.hpp"
#include "monocle/schedule/urgency.hpp"

#include <spdlog/spdlog.h>
#include <boost/asio/post.hpp>
#include <boost/asio/strand.hpp>
#include <boost/asio/thread_pool.hpp>
#include <opencv2/core.hpp>

#include <algorithm>
#include <cmath>
#include <condition_variable>
#include <mutex>
#include <optional>
#include <span>
#include <thread>

namespace monocle {
namespace {

using Strand = boost::asio::strand<boost::asio::thread_pool::executor_type>;
using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

// Most messages kept for a busy agent until its next frame: an agent stuck
// in a long call must not make the host's memory grow.
constexpr size_t kMaxHeldMessages = 256;

// A frame's pixels, copied into buffers reused from frame to frame (realtime
// only: the source overwrites its own buffers while a slow agent still works).
class FrameCopy {
 public:
  const monocle_frame& assign(const monocle_frame& source) {
    frame_ = source;
    frame_.gray = copy_plane(source.gray, gray_);
    // A gray run's image is the gray plane (no agent reads colour): one copy.
    frame_.image =
        source.image.data == source.gray.data ? frame_.gray : copy_plane(source.image, image_);
    frame_.small_gray = source.small_gray.data == source.gray.data
                            ? frame_.gray
                            : copy_plane(source.small_gray, small_gray_);
    // The camera and danger the host lends are copied too: the host may
    // update its own (a new frame size) while this agent still works.
    if (source.camera != nullptr) {
      camera_ = *source.camera;
      frame_.camera = &camera_;
    }
    if (source.danger != nullptr) {
      danger_ = *source.danger;
      frame_.danger = &danger_;
    }
    return frame_;
  }
  [[nodiscard]] const monocle_frame& frame() const noexcept { return frame_; }

 private:
  static monocle_image_view copy_plane(const monocle_image_view& view, cv::Mat& buffer) {
    if (view.data == nullptr || view.width <= 0 || view.height <= 0) return view;
    const int type = view.format == MONOCLE_PIXEL_BGR8 ? CV_8UC3 : CV_8UC1;
    // cv::Mat has no read-only header; the borrowed pixels are only read.
    const cv::Mat borrowed(
        view.height, view.width, type,
        const_cast<uint8_t*>(view.data),  // NOLINT(cppcoreguidelines-pro-type-const-cast): cv::Mat
                                          // cannot wrap a const C buffer; only read
        static_cast<size_t>(view.stride_bytes));
    borrowed.copyTo(buffer);  // reuses `buffer` while the size stays the same
    monocle_image_view copy = view;
    copy.data = buffer.data;
    copy.stride_bytes = static_cast<int32_t>(buffer.step[0]);
    return copy;
  }

  cv::Mat image_;
  cv::Mat gray_;
  cv::Mat small_gray_;
  monocle_camera camera_{};
  monocle_danger danger_{};
  monocle_frame frame_{};
};

// True when the host told `agent` that its result was the one taken.
bool leads(const AgentInstance& agent, std::span<const Message* const> messages) noexcept {
  return std::any_of(messages.begin(), messages.end(), [&](const Message* message) {
    return message->sender == "host" && message->concept_name == kLeaderConcept &&
           message->receiver == agent.id();
  });
}

// True when the agent's scene judgement now beats the score of the last
// decision: it may win this frame, so its answer must be fresh, not carried.
bool challenges(const AgentInstance& agent, float confidence,
                std::span<const Message* const> messages) noexcept {
  return std::any_of(messages.begin(), messages.end(), [&](const Message* message) {
    return message->sender == "host" && message->concept_name == kDecisionConcept &&
           static_cast<double>(confidence) * agent.weight() >= message->value;
  });
}

// The paper's execution rate, the urgency rule and the freshness rule. An
// agent whose last answer is calm (clear, far beyond the danger thresholds,
// the scene unchanged: urgency.hpp) lets it stand, whatever its rate or role:
// nothing it could see in the next frames would change what the robot does.
// Otherwise the agent whose answer the host took last frame, and any agent
// whose judgement of the scene could now beat it, keep their answer fresh;
// a carried result is fine for an agent nobody listens to, not for one the
// decision may rest on.
class AdaptiveRule final : public EstimationRule {
 public:
  AdaptiveRule(int min_period, int max_period) noexcept : rate_(min_period, max_period) {}

  [[nodiscard]] bool due(const AgentInstance& agent, const monocle_frame& frame,
                         const AgentFrameReport& report,
                         std::span<const Message* const> messages) override {
    const bool scheduled = rate_.observe(report.gate_confidence);
    const bool moved = scene_moved(report);
    if (judge_carry(report, frame, agent.max_period()) == CarryVerdict::calm) return false;
    return scheduled || moved || leads(agent, messages) ||
           challenges(agent, report.gate_confidence, messages);
  }
  void estimated() noexcept override {
    rate_.ran();
    baseline_.reset();
  }
  [[nodiscard]] int period() const noexcept override { return rate_.period(); }

 private:
  // The agent's cheap check moved by the urgency rule's scene change since
  // the first check after its last estimation: the scene it judged is gone
  // (a cut, a turn, something in view), so its result is stale whatever
  // its period says. Measured from that first check, not from the one the
  // result was computed under: an agent whose check carries its last
  // estimate's quality moves it on the next frame by its own doing.
  [[nodiscard]] bool scene_moved(const AgentFrameReport& report) noexcept {
    if (!report.evaluated || !report.has_result) return false;
    if (!baseline_.has_value()) {
      baseline_ = report.gate_confidence;
      return false;
    }
    return std::fabs(report.gate_confidence - *baseline_) >= UrgencyRule{}.scene_change;
  }

  ExecutionRate rate_;
  std::optional<float> baseline_;  // [agent strand] first check after the last estimation
};

// Everything the scheduler keeps for one agent.
struct Lane {
  Lane(AgentInstance& instance, boost::asio::thread_pool& pool)
      : agent(instance),
        strand(boost::asio::make_strand(pool)),
        rule(instance.min_period(), instance.max_period()) {
    work.period = rule.period();
  }

  AgentInstance& agent;
  Strand strand;          // serialises every call into the agent
  AdaptiveRule rule;      // [agent strand]
  AgentFrameReport work;  // [agent strand while busy, host-main otherwise]

  // Realtime only: what the agent works on, owned so it outlives the frame.
  FrameCopy frame;                                   // [as work]
  std::vector<Message> held;                         // [as work] messages handed over
  std::vector<const Message*> held_order;            // [as work] views of `held`
  std::vector<Message> waiting;                      // [host-main] arrived since the last hand-over
  bool busy = false;                                 // [State::mutex] a frame is in its hands
  std::chrono::steady_clock::time_point busy_since;  // [State::mutex] when it got it
  uint64_t busy_frame = 0;                           // [State::mutex] the frame it got
  bool fresh = false;  // [State::mutex] `work` is finished, not yet reported
  int in_flight = 0;   // [State::mutex] frames handed over, not finished

  // The hang guard (hang_guard.hpp): how long this frame's work may take,
  // judged from when a pool thread took it up (a lane queued behind others
  // is not late).
  CallDeadline deadline_rule{CallDeadline::kInProcessFloor};  // [State::mutex]
  milliseconds deadline{CallDeadline::kCeiling};              // [State::mutex]
  bool started = false;                                       // [State::mutex]
  Clock::time_point started_at;                               // [State::mutex]
  bool abandoned = false;  // [State::mutex] its call overran and was left running
};

// One agent's part of one frame, on its strand.
void run_step(Lane& lane, const monocle_frame& frame,
              std::span<const Message* const> messages) noexcept {
  run_agent_step(lane.agent, frame, messages, lane.rule, lane.work);
}

void hold_messages_for(Lane& lane, std::span<const Message* const> ordered) {
  for (const Message* message : ordered) {
    if (lane.waiting.size() >= kMaxHeldMessages) break;
    if (is_for(lane.agent, *message)) lane.waiting.push_back(*message);
  }
}

}  // namespace

struct AdaptiveScheduler::State {
  State(const std::vector<std::unique_ptr<AgentInstance>>& agents, int threads,
        const SchedulerOptions& scheduler_options)
      : options(scheduler_options),
        pool(static_cast<size_t>(
            std::clamp(threads, 1, std::max(1, static_cast<int>(agents.size()))))) {
    for (const auto& agent : agents) lanes.push_back(std::make_unique<Lane>(*agent, pool));
    dispatched.resize(lanes.size(), false);
  }

  void run_replay_frame(const monocle_frame& frame, std::vector<AgentFrameReport>& reports);
  void run_realtime_frame(const monocle_frame& frame, std::vector<AgentFrameReport>& reports);
  // [host-main] Replays: the full estimation of one lane's agent again on
  // the frame just run, waited for like a frame's work.
  bool refresh_replay(size_t index, const monocle_frame& frame, AgentFrameReport& report);
  // [pool thread] One lane's work on one frame, timed for the hang guard.
  void work(Lane& lane, const monocle_frame& frame,
            std::span<const Message* const> messages) noexcept;
  // [pool thread] `step` as a lane's work, timed for the hang guard.
  template <typename Step>
  void timed(Lane& lane, const Step& step) noexcept;
  // [host-main, mutex held] `lane` takes work: busy, its deadline set, counted in flight.
  // Not const: it changes the scheduler's state (the lane, the count in
  // flight) under the lock, which const would deny.
  void hand_over_locked(Lane& lane) noexcept {  // NOLINT(readability-make-member-function-const)
    lane.busy = true;
    lane.started = false;
    lane.deadline = lane.deadline_rule.deadline(period_s());
    ++lane.in_flight;
  }
  // [host-main] Queues `job` on the lane's strand. If it cannot be queued (out
  // of memory), runs it here: nothing else runs this agent while the host
  // waits for it.
  template <typename Job>
  static void post_or_run(Lane& lane, const Job& job) noexcept {
    try {
      boost::asio::post(lane.strand, job);
    } catch (...) {
      job();
    }
  }
  void finish(Lane& lane) noexcept;
  // [host-main, mutex held] Quarantines the lane's agent and leaves its call
  // running; a spare thread joins the pool in place of the one it holds.
  void abandon(Lane& lane, const char* why, Clock::time_point now, uint64_t frame);
  // [host-main] Waits until every lane handed work has finished it, or is
  // abandoned past its deadline; or, with `stop_grace`, until the stop was
  // asked for and the grace is over (then what still runs is abandoned).
  void wait_for_work(uint64_t frame, bool abandon_at_stop);
  // [mutex held] Abandoned lanes whose call has not come back.
  [[nodiscard]] uint64_t abandoned_running_locked() const noexcept {
    return static_cast<uint64_t>(std::count_if(lanes.begin(), lanes.end(), [](const auto& lane) {
      return lane->abandoned && lane->busy;
    }));
  }
  [[nodiscard]] bool stopping() const noexcept {
    return options.stop != nullptr && options.stop->load();
  }
  [[nodiscard]] std::optional<double> period_s() const noexcept {
    return std::chrono::duration<double>(options.frame_budget).count();
  }

  SchedulerOptions options;
  boost::asio::thread_pool pool;
  std::vector<std::unique_ptr<Lane>> lanes;  // after `pool`: strands go before it
  std::vector<const Message*> ordered;       // [host-main] this frame's messages, in delivery order
  RetiredStorage<std::vector<const Message*>>
      retired_orders;            // [host-main] read by abandoned calls
  std::vector<bool> dispatched;  // [host-main] realtime: handed this frame
  mutable std::mutex mutex;
  std::condition_variable finished;
  AdaptiveSchedulerStats stats;  // [mutex]
  uint64_t last_frame = 0;       // [host-main] for the messages of a late abandonment
};

void AdaptiveScheduler::State::run_replay_frame(const monocle_frame& frame,
                                                std::vector<AgentFrameReport>& reports) {
  const std::span<const Message* const> messages(ordered);
  std::vector<Lane*> handed;
  {
    const std::lock_guard lock(mutex);
    for (const auto& lane : lanes) {
      if (lane->abandoned) continue;
      hand_over_locked(*lane);
      handed.push_back(lane.get());
    }
  }
  for (Lane* target : handed) {
    post_or_run(*target,
                [this, target, &frame, messages]() noexcept { work(*target, frame, messages); });
  }
  // Replays wait for every agent: the same input gives the same decisions.
  wait_for_work(frame.sequence, false);
  const std::lock_guard lock(mutex);
  for (size_t i = 0; i < lanes.size(); ++i) {
    Lane& lane = *lanes[i];
    if (lane.busy || lane.abandoned) {
      carry_forward(lane.agent, reports[i]);  // stuck, or cut short by a stop
    } else {
      reports[i] = lane.work;
    }
    lane.fresh = false;
  }
  ++stats.frames;
  stats.max_pending_per_agent = std::max(stats.max_pending_per_agent, lanes.empty() ? 0 : 1);
}

template <typename Step>
void AdaptiveScheduler::State::timed(Lane& lane, const Step& step) noexcept {
  {
    const std::lock_guard lock(mutex);
    lane.started = true;
    lane.started_at = Clock::now();
  }
  step();
  finish(lane);
}

void AdaptiveScheduler::State::work(Lane& lane, const monocle_frame& frame,
                                    std::span<const Message* const> messages) noexcept {
  timed(lane, [&]() noexcept { run_step(lane, frame, messages); });
}

bool AdaptiveScheduler::State::refresh_replay(size_t index, const monocle_frame& frame,
                                              AgentFrameReport& report) {
  Lane& lane = *lanes.at(index);
  {
    const std::lock_guard lock(mutex);
    if (lane.busy || lane.abandoned || lane.agent.quarantined()) return false;
    hand_over_locked(lane);
  }
  post_or_run(lane, [this, &lane, &frame]() noexcept {
    timed(lane, [&]() noexcept { refresh_agent_step(lane.agent, frame, lane.rule, lane.work); });
  });
  wait_for_work(frame.sequence, false);
  const std::lock_guard lock(mutex);
  lane.fresh = false;
  if (lane.busy || lane.abandoned) return false;
  report = lane.work;
  return report.ran;
}

void AdaptiveScheduler::State::abandon(Lane& lane, const char* why, Clock::time_point now,
                                       uint64_t frame) {
  lane.abandoned = true;
  // Replays hand every lane a view of `ordered`: the call keeps reading it.
  retired_orders.retire(ordered);
  const auto running = std::chrono::duration_cast<milliseconds>(now - lane.started_at);
  abandon_call(lane.agent, why, running, lane.deadline, frame);
  try {
    // The stuck call keeps its pool thread; give the pool another so the
    // other agents are not left queued behind it.
    std::thread([this] { pool.attach(); }).detach();
  } catch (...) {
    spdlog::error("adaptive schedule: no spare thread after abandoning '{}'", lane.agent.id());
  }
}

void AdaptiveScheduler::State::wait_for_work(uint64_t frame, bool abandon_at_stop) {
  std::unique_lock lock(mutex);
  std::optional<Clock::time_point> stop_seen;
  for (;;) {
    const auto now = Clock::now();
    if (!stop_seen.has_value() && stopping()) stop_seen = now;
    const bool grace_over =
        abandon_at_stop && stop_seen.has_value() && now - *stop_seen > kStopGrace;
    bool waiting = false;
    for (const auto& lane : lanes) {
      if (!lane->busy || lane->abandoned) continue;
      if (lane->started && now - lane->started_at > lane->deadline) {
        abandon(*lane, "hang", now, frame);
      } else if (grace_over) {
        if (!lane->started) lane->started_at = now;
        abandon(*lane, "interrupted", now, frame);
      } else {
        waiting = true;
      }
    }
    if (!waiting) return;
    // A stop ends a replay's wait at once: the frame is not decided, and
    // what still runs is settled when the session ends.
    if (stop_seen.has_value() && !abandon_at_stop) return;
    finished.wait_for(lock, kStopPoll);
  }
}

void AdaptiveScheduler::State::finish(Lane& lane) noexcept {
  {
    const std::lock_guard lock(mutex);
    if (lane.started && !lane.abandoned) {
      lane.deadline_rule.record(
          std::chrono::duration<double, std::milli>(Clock::now() - lane.started_at).count());
    }
    lane.started = false;
    lane.busy = false;
    lane.fresh = true;
    --lane.in_flight;
  }
  finished.notify_all();
}

void AdaptiveScheduler::State::run_realtime_frame(const monocle_frame& frame,
                                                  std::vector<AgentFrameReport>& reports) {
  const auto deadline = std::chrono::steady_clock::now() + options.frame_budget;
  for (const auto& lane : lanes) hold_messages_for(*lane, ordered);

  // Latest frame wins: an agent still busy with an older frame (or holding
  // a finished one not yet reported) skips this one; nothing ever queues.
  std::unique_lock lock(mutex);
  ++stats.frames;
  for (size_t i = 0; i < lanes.size(); ++i) {
    Lane& lane = *lanes[i];
    dispatched[i] = false;
    if (lane.busy) {
      ++stats.busy_skips;
      const auto busy_for = std::chrono::steady_clock::now() - lane.busy_since;
      if (options.watchdog.count() > 0 && busy_for > options.watchdog && !lane.abandoned) {
        // The call cannot be interrupted in-process; what the watchdog can do
        // is stop scheduling the agent so the others carry on.
        lane.deadline = options.watchdog;
        if (!lane.started) lane.started_at = lane.busy_since;
        abandon(lane, "watchdog", std::chrono::steady_clock::now(), frame.sequence);
      }
      carry_forward(lane.agent, reports[i]);
      continue;
    }
    if (lane.abandoned) {
      carry_forward(lane.agent, reports[i]);
      continue;
    }
    if (lane.fresh) {  // finished after the last frame's deadline: late, but news
      reports[i] = lane.work;
      lane.fresh = false;
      ++stats.busy_skips;
      continue;
    }
    if (lane.agent.quarantined()) {
      carry_forward(lane.agent, reports[i]);
      continue;
    }
    hand_over_locked(lane);
    lane.busy_since = std::chrono::steady_clock::now();
    lane.busy_frame = frame.sequence;
    stats.max_pending_per_agent = std::max(stats.max_pending_per_agent, lane.in_flight);
    dispatched[i] = true;
  }
  lock.unlock();

  for (size_t i = 0; i < lanes.size(); ++i) {
    if (!dispatched[i]) continue;
    Lane& lane = *lanes[i];
    // The lane is busy and not yet posted: the host owns its buffers.
    lane.frame.assign(frame);
    lane.held.swap(lane.waiting);
    lane.waiting.clear();
    lane.held_order.clear();
    for (const Message& message : lane.held) lane.held_order.push_back(&message);
    post_or_run(lane,
                [this, &lane]() noexcept { work(lane, lane.frame.frame(), lane.held_order); });
  }

  lock.lock();
  finished.wait_until(lock, deadline, [&] {
    for (size_t i = 0; i < lanes.size(); ++i) {
      if (dispatched[i] && lanes[i]->busy) return false;
    }
    return true;
  });
  for (size_t i = 0; i < lanes.size(); ++i) {
    if (!dispatched[i]) continue;
    Lane& lane = *lanes[i];
    if (lane.fresh) {
      reports[i] = lane.work;
      lane.fresh = false;
    } else {
      carry_forward(lane.agent, reports[i]);  // still working: reported when it finishes
    }
  }
}

AdaptiveScheduler::AdaptiveScheduler(const std::vector<std::unique_ptr<AgentInstance>>& agents,
                                     int threads, const SchedulerOptions& options)
    : state_(std::make_unique<State>(agents, threads, options)) {}

AdaptiveScheduler::~AdaptiveScheduler() {
  settle();
  if (abandoned_calls() == 0) {
    // Handlers in flight use the lanes and the agents: they have finished.
    state_->pool.join();
    return;
  }
  // A call abandoned in one of the pool's threads may still return and
  // touch the lanes and the pool: they are kept, on purpose, for the rest
  // of the process (hang_guard.hpp).
  (void)state_.release();  // NOLINT(bugprone-unused-return-value): kept alive on purpose
}

void AdaptiveScheduler::settle() noexcept {
  try {
    State& state = *state_;
    state.wait_for_work(state.last_frame, true);
    std::unique_lock lock(state.mutex);
    state.finished.wait_for(lock, kAbandonedGrace,
                            [&] { return state.abandoned_running_locked() == 0; });
  } catch (...) {
    spdlog::error("adaptive schedule: could not wait for the agents' work to end");
  }
}

uint64_t AdaptiveScheduler::abandoned_calls() const noexcept {
  const std::lock_guard lock(state_->mutex);
  return state_->abandoned_running_locked();
}

uint64_t AdaptiveScheduler::abandonments() const noexcept {
  const std::lock_guard lock(state_->mutex);
  return static_cast<uint64_t>(std::count_if(state_->lanes.begin(), state_->lanes.end(),
                                             [](const auto& lane) { return lane->abandoned; }));
}

void AdaptiveScheduler::run_frame(const monocle_frame& frame, const std::vector<Message>& messages,
                                  std::vector<AgentFrameReport>& reports) {
  State& state = *state_;
  reports.resize(state.lanes.size());
  order_for_delivery(messages, state.ordered);
  state.last_frame = frame.sequence;
  if (state.options.realtime) {
    state.run_realtime_frame(frame, reports);
  } else {
    state.run_replay_frame(frame, reports);
  }
}

bool AdaptiveScheduler::refresh(size_t index, const monocle_frame& frame,
                                std::vector<AgentFrameReport>& reports) {
  State& state = *state_;
  // Live sources: the frame's time is spent; the result stands (latest frame wins).
  if (state.options.realtime || index >= reports.size()) return false;
  return state.refresh_replay(index, frame, reports[index]);
}

const char* AdaptiveScheduler::name() const noexcept {
  return "adaptive";
}

AdaptiveSchedulerStats AdaptiveScheduler::stats() const {
  const std::lock_guard lock(state_->mutex);
  return state_->stats;
}

}  // namespace monocle
