// A decision's TTC and distance as of the frame it decides. A result carried
// from an earlier frame measured them then: the robot has closed in since, so
// its TTC is shorter by the time passed and its distance by what it covered.
// Left as measured, a carried "TTC 5 s" stands for 5 s however long it is
// carried. Pure arithmetic on one decision: any thread.
#ifndef MONOCLE_DECIDE_MEASURE_AGE_HPP
#define MONOCLE_DECIDE_MEASURE_AGE_HPP

#include "monocle/decide/decision.hpp"

#include <monocle/agent_abi.h>

#include <optional>

namespace monocle {

// The closing speed `result` implies: its distance over its TTC, when both
// are there, finite and positive; else none.
[[nodiscard]] std::optional<double> closing_speed_of(const monocle_result& result) noexcept;

// Brings `decision`'s ttc_s and distance_m from the times they were measured
// (ttc_measured_t, distance_measured_t) to `now_s`:
// - a TTC counts down one second a second, down to 0 (contact); a negative
//   TTC (moving apart) and one measured at `now_s` or later stay;
// - a distance shrinks by the forward speed `speed_mps` (odometry or
//   --speed; 0 or less: stopped or reversing, it stays) times the time
//   passed, else by the closing speed its own result implied
//   (distance_closing_mps), down to 0; with neither it stays.
void bring_measures_to(Decision& decision, double now_s, std::optional<double> speed_mps) noexcept;

}  // namespace monocle

#endif
