// appearance_distance: the agent that is taught by the others. While the
// robot moves, the teachers (optical_flow, floor_detection) say how far the
// obstacle ahead is; this agent pairs each confident distance with the
// appearance of the frame it was about (appearance_features.hpp) and learns
// the mapping online (exemplar_model.hpp), so that it can answer where the
// teachers cannot: standing still in front of a box (no flow), a plain wall
// whose foot the floor agent does not see. Self-supervised learning after de
// Croon et al. 2021 (Nature Machine Intelligence) and Ho et al. 2015.
//
// It says nothing (confidence 0, no distance) until it has learnt
// min_samples teacher samples and checked itself on held-out ones; then its
// confidence is a falling line of its median held-out relative error
// (held_out_error.hpp). With a state folder from the host (ABI revision 3)
// it loads what it learnt at creation and saves it at destruction.
// Method, parameters and formulas: docs/agents/appearance_distance.md.
#ifndef MONOCLE_APPEARANCE_DISTANCE_AGENT_HPP
#define MONOCLE_APPEARANCE_DISTANCE_AGENT_HPP

#include "appearance_features.hpp"
#include "exemplar_model.hpp"
#include "feature_history.hpp"
#include "held_out_error.hpp"
#include "settings.hpp"
#include "teacher_inbox.hpp"

#include <monocle/sdk/agent_plugin.hpp>

#include <cstdint>
#include <filesystem>
#include <optional>

namespace monocle::agents::appearance_distance {

class AppearanceDistanceAgent final : public sdk::Agent {
 public:
  AppearanceDistanceAgent(const sdk::Host& host, const sdk::Params& params);
  // Saves what was learnt when the host gave a state folder; a failure is a
  // logged warning (the run's answers are already out).
  ~AppearanceDistanceAgent() override;
  AppearanceDistanceAgent(const AppearanceDistanceAgent&) = delete;
  AppearanceDistanceAgent& operator=(const AppearanceDistanceAgent&) = delete;
  AppearanceDistanceAgent(AppearanceDistanceAgent&&) = delete;
  AppearanceDistanceAgent& operator=(AppearanceDistanceAgent&&) = delete;

  float evaluate_confidence(const monocle_frame& frame) override;
  void process(const monocle_frame& frame, sdk::Result& result) override;
  void on_message(const monocle_message& message) override;

  // The confidence the model has earned so far (0 before min_samples).
  [[nodiscard]] double confidence() const;
  [[nodiscard]] const ExemplarModel& model() const noexcept { return model_; }
  [[nodiscard]] const HeldOutError& held_out() const noexcept { return held_out_; }
  // Where the state is kept, empty without a state folder.
  [[nodiscard]] const std::optional<std::filesystem::path>& state_file() const noexcept {
    return state_file_;
  }

 private:
  // Learns the labels of frames before `frame` (their messages have all
  // arrived), predicting every hold_out_every-th before learning it.
  void learn_labels_before(uint64_t frame);
  // The features of `frame`, computed once per frame and kept for its labels.
  const Features* features_of(const monocle_frame& frame);
  void load_state();
  void save_state() const;

  sdk::Host host_;
  Settings settings_;
  AppearanceFeatures features_;
  FeatureHistory history_;
  Features scratch_;  // the next frame's features are computed into it
  ExemplarModel model_;
  HeldOutError held_out_;
  TeacherInbox inbox_;
  uint64_t accepted_ = 0;          // teacher samples taken, held out or not
  uint64_t without_features_ = 0;  // labels about frames no longer (or never) kept
  std::optional<std::filesystem::path> state_file_;
};

}  // namespace monocle::agents::appearance_distance

#endif
