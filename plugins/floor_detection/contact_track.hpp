// The distance ahead over time: a robust (Theil-Sen) line through the last
// measured distances gives the closing speed, hence a time to contact
// (distance / closing speed), and carries the distance on while the contact
// point is out of view (an obstacle nearer than the image's bottom row).
#ifndef MONOCLE_FLOOR_DETECTION_CONTACT_TRACK_HPP
#define MONOCLE_FLOOR_DETECTION_CONTACT_TRACK_HPP

#include <monocle/plugins/common/sliding_window.hpp>

#include <optional>
#include <vector>

namespace monocle::agents::floor_detection {

class ContactTrack {
 public:
  // `window_s`: how far back measurements count; `max_jump`: a distance
  // that differs from the line by more than this share starts a new track
  // (another obstacle became the nearest).
  ContactTrack(double window_s, double max_jump);

  void add(double time_s, double distance_m);
  void clear() noexcept { samples_.clear(); }

  // Closing speed (m/s, positive = nearing) of the current track, when it
  // holds enough samples over enough time.
  [[nodiscard]] std::optional<double> closing_speed() const;
  // The track's distance carried to `time_s` at its closing speed, never
  // below 0; nullopt without a track.
  [[nodiscard]] std::optional<double> carried_to(double time_s) const;

 private:
  struct Sample {
    double time_s;
    double distance_m;
  };
  struct Line {
    double at_last;  // fitted distance at the last sample's time
    double slope;    // m/s
  };
  [[nodiscard]] std::optional<Line> fit() const;

  double window_s_;
  double max_jump_;
  plugins::common::SlidingWindow<Sample> samples_;  // no allocation once warm
  mutable std::vector<double> scratch_;             // fit()'s pair slopes, kept for its capacity
};

}  // namespace monocle::agents::floor_detection

#endif
