// How soon an agent's answer could change what the robot does, and so
// whether its last result may stand for this frame without being recomputed
// (docs/scheduling.md, "Urgency"). A clear answer whose time to contact and
// distance are far beyond the danger rule's thresholds cannot turn into an
// obstacle within a few frames; an obstacle answer, an answer near the
// thresholds, an answer with nothing to judge it by, or one the agent's own
// cheap check says the scene has moved away from, must be fresh.
// Pure arithmetic on one report: any thread.
#ifndef MONOCLE_SCHEDULE_URGENCY_HPP
#define MONOCLE_SCHEDULE_URGENCY_HPP

#include "monocle/agent/agent_report.hpp"

#include <monocle/agent_abi.h>

namespace monocle {

struct UrgencyRule {
  // A carried TTC or distance must be at least this many times its danger
  // threshold: half-way to danger is already too near to look away.
  double margin = 2.0;
  // Of the time left before the answer could cross a threshold, at most this
  // share may pass before it is recomputed: a TTC of 8 s against a 2 s rule
  // leaves 6 s, so the answer may stand for 1.5 s.
  double slack_share = 0.25;
  // A change of the agent's scene judgement (gate confidence) this large
  // since its result means the scene changed (a cut, a turn, a new texture).
  float scene_change = 0.15F;
  // However calm, an answer stands at most this long (4 frames at 15 fps):
  // what the agent cannot see coming (a person stepping in from the side)
  // is then seen within a third of a second. On the tune side of the
  // generated suite a 10-frame bound (the shipped period.max) lost recall
  // (F1 0.804 against 0.836 with this one, all-threads 0.805).
  double max_age_s = 0.3;
};

enum class CarryVerdict {
  fresh,          // the result was computed on this frame
  calm,           // clear and far from danger: it may stand this frame
  no_result,      // nothing to carry
  obstacle,       // the answer is an obstacle: danger is near by definition
  no_measure,     // neither a TTC nor a distance the danger rule judges
  near_danger,    // within `margin` of a threshold, or too little time left
  scene_changed,  // the agent's scene judgement moved since the result
  too_old,        // older than max_age_s, or as old as the agent's longest period
};

// Whether `report`'s result may decide `frame` although it is `report.age()`
// frames old. `max_age` is the agent's longest period: a result as old as
// that is recomputed whatever else holds.
[[nodiscard]] CarryVerdict judge_carry(const AgentFrameReport& report, const monocle_frame& frame,
                                       int max_age, const UrgencyRule& rule = {}) noexcept;

// The verdict as the decision line's `why.carried` states it (static text).
[[nodiscard]] const char* carry_verdict_text(CarryVerdict verdict) noexcept;

}  // namespace monocle

#endif
