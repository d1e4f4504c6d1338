#include "descriptor.hpp"

#include <monocle/plugins/common/descriptor.hpp>
#include <monocle/sdk/agent_plugin.hpp>

#include <array>

namespace monocle::agents::appearance_distance {
namespace {

using sdk::bool_param;
using sdk::choice_param;
using sdk::double_param;
using sdk::int_param;

// A choice, not free text: the host validates choices, and a misspelt
// teacher would otherwise silently teach nothing.
constexpr std::array<const char*, 6> kTeacherChoices{
    "optical_flow,floor_detection,appearance_variation",
    "optical_flow,floor_detection",
    "optical_flow",
    "floor_detection",
    "any",
    nullptr};

constexpr std::array kParams{
    bool_param(keys::kLearn, true,
               "Learn from the teachers; off, only answer with what was learnt before (a loaded "
               "state), which then stays as it is."),
    // appearance_variation teaches too by default: measured on the generated
    // suite, its confident distances are the most accurate labels of the
    // three (docs/agents-appearance-distance.md).
    choice_param(keys::kTeachers, "optical_flow,floor_detection,appearance_variation",
                 kTeacherChoices.data(),
                 "Agents whose distances are learnt from (\"any\": every agent but this one)."),
    double_param(keys::kTeacherConfidence, 0.6, 0.0, 1.0, nullptr,
                 "Least confidence of a teacher's answer for its distance to be learnt."),
    int_param(keys::kMinSamples, 30, 1, 100000, "samples",
              "Teacher samples learnt before the agent says anything (confidence 0 until then)."),
    int_param(keys::kMemory, 2000, 8, 100000, "exemplars",
              "Exemplars kept; once full, a new sample replaces its nearest exemplar."),
    int_param(keys::kNeighbours, 8, 1, 64, "exemplars",
              "Nearest exemplars whose log-distances are averaged (inverse-distance weights)."),
    int_param(keys::kHoldOutEvery, 3, 2, 100, "samples",
              "Every this many-th teacher sample is predicted before it is learnt: the held-out "
              "error the confidence comes from."),
    int_param(keys::kErrorWindow, 40, 3, 10000, "samples",
              "Held-out relative errors the running median is taken over."),
    double_param(keys::kZeroConfidenceError, 0.6, 0.05, 10.0, nullptr,
                 "Median held-out relative error at which the confidence falls to 0."),
    // Below the teachers' usual 0.6-0.95, so it answers where they are
    // unsure instead of overruling them: at 0.8 it won the decision with a
    // wrong "clear" on plain walls (docs/results.md).
    double_param(keys::kMostSure, 0.5, 0.0, 1.0, nullptr,
                 "Confidence with no held-out error at all (the model is never certain)."),
    int_param(keys::kWorkingWidth, 64, 16, 640, "px",
              "Width the frame is area-averaged down to before its features are computed."),
    double_param(keys::kRegionWidth, 0.9, 0.1, 1.0, nullptr,
                 "Width of the central region ahead described, share of the frame."),
    int_param(keys::kGridColumns, 4, 1, 16, "cells", "Columns of the feature grid."),
    int_param(keys::kGridRows, 6, 1, 16, "cells", "Rows of the feature grid."),
    double_param(keys::kMaxDistance, 10.0, 0.5, 1000.0, "m",
                 "Teacher distances beyond this are not learnt (too far to matter, too noisy)."),
};

constexpr monocle_agent_descriptor kDescriptor = plugins::common::make_descriptor(
    "appearance_distance", "Appearance distance (self-supervised)", "1.0.0",
    "Learns online, while the robot moves, the distance ahead from the appearance of the region "
    "ahead (per-cell gray mean, contrast, gradient energy and saturation on a coarse grid), taught "
    "by the distances other agents report on the message space (de Croon et al. 2021; Ho et al. "
    "2015): k nearest neighbours over a bounded exemplar memory, its confidence from its own "
    "error on held-out teacher samples. Says nothing until it has learnt enough; keeps what it "
    "learnt across runs in the host's state folder.",
    kParams, MONOCLE_READS_COLOUR);

}  // namespace

const monocle_agent_descriptor& appearance_distance_descriptor() noexcept {
  return kDescriptor;
}

}  // namespace monocle::agents::appearance_distance
