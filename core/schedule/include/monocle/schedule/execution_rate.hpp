// How often an agent runs its full estimation, derived from how suited it
// says it is to the current scene (the paper's "execution rate"): confident
// agents every min_period frames, unsuited ones every max_period frames.
// Pure arithmetic, no threads: the adaptive scheduler keeps one
// ExecutionRate per agent and touches it only from that agent's strand.
#ifndef MONOCLE_SCHEDULE_EXECUTION_RATE_HPP
#define MONOCLE_SCHEDULE_EXECUTION_RATE_HPP

namespace monocle {

// The period a confidence maps to, with no history:
// round(max - c * (max - min)), c clamped to 0..1 (NaN counts as 0).
[[nodiscard]] int period_for_confidence(double confidence, int min_period, int max_period) noexcept;

struct ExecutionRateTuning {
  // Weight of the newest confidence in the running average: 0.5 follows a
  // step change to within an eighth in three frames, yet one odd frame moves
  // the average only halfway.
  double smoothing = 0.5;
  // How far (in frames) the smoothed ideal period must move from the current
  // one before the period changes: stops a confidence sitting on a rounding
  // boundary from flipping the period every frame.
  double hysteresis_frames = 0.25;
};

class ExecutionRate {
 public:
  ExecutionRate(int min_period, int max_period, ExecutionRateTuning tuning = {}) noexcept;

  // Takes this frame's confidence and says whether the full estimation is due:
  // always on the first frame (there is no result yet), then once at least
  // `period()` frames have passed since the last estimation. A rise in
  // confidence can make an estimation due at once.
  [[nodiscard]] bool observe(float confidence) noexcept;
  // Records that the estimation ran (successfully or not) this frame.
  void ran() noexcept;

  [[nodiscard]] int period() const noexcept { return period_; }

 private:
  int min_period_;
  int max_period_;
  ExecutionRateTuning tuning_;
  bool seen_any_ = false;
  bool ever_ran_ = false;
  double smoothed_ = 0.0;
  int period_;
  int frames_since_run_ = 0;
};

}  // namespace monocle

#endif
