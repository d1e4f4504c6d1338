// The Theil-Sen line through samples of a value over time: the median of the
// slopes between every two samples, and the median of the samples moved
// along that slope to one time. Robust where a least-squares line is not: a
// few misread samples (a far distance between near ones, a surface changing
// faster while it comes into view) do not tilt it. Shared by the agents'
// distance tracks (appearance_variation's surface, floor_detection's
// contact). cv::fitLine's robust modes fit perpendicular distances, which
// mix seconds with metres, so they do not serve. Pure arithmetic, any thread.
#ifndef MONOCLE_PLUGINS_COMMON_THEIL_SEN_HPP
#define MONOCLE_PLUGINS_COMMON_THEIL_SEN_HPP

#include "monocle/plugins/common/median.hpp"

#include <cstddef>
#include <optional>
#include <vector>

namespace monocle::plugins::common {

// The median slope (value per unit of time) over every two of `samples`
// whose times differ by more than a microsecond; nullopt when no two do.
// `time_of` and `value_of` read a sample; `scratch` is reused so that a track
// allocates nothing once it has held its longest window.
template <typename Samples, typename TimeOf, typename ValueOf>
[[nodiscard]] std::optional<double> theil_sen_slope(const Samples& samples, TimeOf time_of,
                                                    ValueOf value_of,
                                                    std::vector<double>& scratch) {
  scratch.clear();
  for (std::size_t i = 0; i < samples.size(); ++i) {
    for (std::size_t j = i + 1; j < samples.size(); ++j) {
      const double dt = time_of(samples[j]) - time_of(samples[i]);
      if (dt > 1e-6) scratch.push_back((value_of(samples[j]) - value_of(samples[i])) / dt);
    }
  }
  if (scratch.empty()) return std::nullopt;
  return median_of(scratch);
}

// The line's value at `time`: the median of every sample moved there along
// `slope`. `samples` must not be empty.
template <typename Samples, typename TimeOf, typename ValueOf>
[[nodiscard]] double theil_sen_value_at(const Samples& samples, double slope, double time,
                                        TimeOf time_of, ValueOf value_of,
                                        std::vector<double>& scratch) {
  scratch.clear();
  for (const auto& sample : samples) {
    scratch.push_back(value_of(sample) + (slope * (time - time_of(sample))));
  }
  return median_of(scratch);
}

}  // namespace monocle::plugins::common

#endif
