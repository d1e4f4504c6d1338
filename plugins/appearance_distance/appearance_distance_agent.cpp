#include "appearance_distance_agent.hpp"

#include "learned_state.hpp"

#include <monocle/plugins/common/danger_rule.hpp>

#include <exception>
#include <string>
#include <variant>

namespace monocle::agents::appearance_distance {
namespace {

constexpr const char* kSelfId = "appearance_distance";
// Frames whose features wait for their labels. Labels for frame N arrive
// before frame N+1's calls, so two would do; a few more cover a host that
// delivers later.
constexpr size_t kHistoryFrames = 8;

}  // namespace

AppearanceDistanceAgent::AppearanceDistanceAgent(const sdk::Host& host, const sdk::Params& params)
    : host_(host),
      settings_(read_settings(params)),
      features_(settings_.features),
      history_(kHistoryFrames),
      model_(features_.dimension(), settings_.neighbours, settings_.memory_size),
      held_out_(static_cast<size_t>(settings_.error_window)),
      inbox_(kSelfId, settings_.teachers, settings_.teacher_confidence, settings_.max_distance_m) {
  if (const std::optional<std::filesystem::path> folder = host_.state_dir(); folder.has_value()) {
    state_file_ = *folder / kStateFileName;
    load_state();
  }
}

AppearanceDistanceAgent::~AppearanceDistanceAgent() {
  try {
    save_state();
  } catch (const std::exception& error) {
    host_.warn(std::string("learned state not saved: ") + error.what());
  } catch (...) {
    host_.warn("learned state not saved: unknown error");
  }
}

void AppearanceDistanceAgent::load_state() {
  if (!state_file_.has_value() || !std::filesystem::exists(*state_file_)) return;
  auto loaded = load_learned_state(*state_file_, features_.signature(), features_.dimension());
  if (const std::string* why = std::get_if<std::string>(&loaded)) {
    // Kept aside, not overwritten at the end: it may be another version's
    // or another configuration's work, worth more than a fresh start.
    std::filesystem::path aside = *state_file_;
    aside += ".rejected";
    std::error_code error;
    std::filesystem::rename(*state_file_, aside, error);
    host_.warn(
        "learned state " + state_file_->string() + " " + *why + "; starting fresh" +
        (error ? std::string() : " (the file is kept as " + aside.filename().string() + ")"));
    return;
  }
  auto& state = std::get<LearnedState>(loaded);
  model_.restore(std::move(state.model));
  held_out_.restore(state.held_out_errors, state.held_out_nearest);
  host_.info("learned state " + state_file_->string() + ": " + std::to_string(model_.size()) +
             " exemplars from " + std::to_string(model_.samples()) + " samples");
}

void AppearanceDistanceAgent::save_state() const {
  // Not learning, it has nothing new to keep, and must not overwrite a state
  // another run is learning into.
  if (!state_file_.has_value() || !settings_.learn) return;
  save_learned_state(*state_file_, LearnedState{features_.signature(), model_.snapshot(),
                                                held_out_.errors(), held_out_.nearest()});
}

const Features* AppearanceDistanceAgent::features_of(const monocle_frame& frame) {
  if (const Features* kept = history_.find(frame.sequence)) return kept;
  if (!features_.compute(frame, scratch_)) return nullptr;
  history_.keep(frame.sequence, scratch_);  // scratch_ gets the dropped frame's buffer
  return history_.find(frame.sequence);
}

void AppearanceDistanceAgent::learn_labels_before(uint64_t frame) {
  for (const TeacherLabel& label : inbox_.labels_before(frame)) {
    const Features* features = history_.find(label.frame);
    if (features == nullptr) {
      ++without_features_;
      continue;
    }
    ++accepted_;
    // Predicted before it is learnt: an honest check on unseen data. Only
    // with enough exemplars for a full neighbourhood, or the first checks
    // would judge a model that no longer exists.
    if (accepted_ % static_cast<uint64_t>(settings_.hold_out_every) == 0 &&
        model_.size() >= static_cast<size_t>(settings_.neighbours)) {
      if (const auto prediction = model_.predict(*features); prediction.has_value()) {
        held_out_.add(prediction->distance_m, label.distance_m, prediction->nearest);
      }
    }
    model_.learn(*features, label.distance_m);
  }
}

double AppearanceDistanceAgent::confidence() const {
  if (model_.size() < static_cast<size_t>(settings_.min_samples)) return 0.0;
  const std::optional<double> error = held_out_.median();
  if (!error.has_value()) return 0.0;
  return confidence_of_error(*error, settings_.most_sure, settings_.zero_confidence_error);
}

void AppearanceDistanceAgent::on_message(const monocle_message& message) {
  if (settings_.learn) inbox_.take(message);
}

float AppearanceDistanceAgent::evaluate_confidence(const monocle_frame& frame) {
  // Every frame: its features wait for the teachers' labels, whether or not
  // this agent's own estimation runs on it.
  learn_labels_before(frame.sequence);
  if (features_of(frame) == nullptr) return 0.0F;
  return static_cast<float>(confidence());
}

void AppearanceDistanceAgent::process(const monocle_frame& frame, sdk::Result& result) {
  learn_labels_before(frame.sequence);
  const Features* features = features_of(frame);
  const double confidence_now = features != nullptr ? confidence() : 0.0;
  result.add_value("samples", static_cast<double>(model_.samples()));
  result.add_value("exemplars", static_cast<double>(model_.size()));
  result.add_value("held_out_checks", static_cast<double>(held_out_.count()));
  result.add_value("held_out_median_error", held_out_.median().value_or(-1.0));
  if (confidence_now <= 0.0) {
    // Says nothing: not yet taught enough, or no usable frame.
    result.set_confidence(0.0F);
    return;
  }
  const std::optional<Prediction> prediction = model_.predict(*features);
  if (!prediction.has_value()) {
    result.set_confidence(0.0F);
    return;
  }
  // Earned on the looks it was checked on; a look farther from every
  // exemplar than those were is one it has not been taught.
  const double familiar =
      familiarity(prediction->nearest, held_out_.median_nearest().value_or(prediction->nearest));
  result.set_confidence(static_cast<float>(confidence_now * familiar));
  result.set_distance(prediction->distance_m);
  result.set_obstacle(plugins::common::is_dangerous(plugins::common::danger_rule_of(frame),
                                                    prediction->distance_m, std::nullopt));
  const cv::Rect region = features_.region_in_frame();
  result.set_region(region.x, region.y, region.width, region.height);
  result.add_value("nearest_exemplar", prediction->nearest);
  result.add_value("familiarity", familiar);
}

}  // namespace monocle::agents::appearance_distance
