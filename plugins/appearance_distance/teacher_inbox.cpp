#include "teacher_inbox.hpp"

#include <algorithm>
#include <cmath>
#include <string_view>
#include <utility>

namespace monocle::agents::appearance_distance {
namespace {

constexpr std::string_view kDistanceConcept = "distance";
constexpr std::string_view kObstacleConcept = "obstacle";
// Half labels kept at most: a teacher whose other half never comes (a
// distance without its confidence) must not grow the inbox without bound.
constexpr size_t kMostPending = 256;

}  // namespace

TeacherInbox::TeacherInbox(std::string self_id, std::vector<std::string> teachers,
                           double min_confidence, double max_distance_m)
    : self_id_(std::move(self_id)),
      teachers_(std::move(teachers)),
      min_confidence_(min_confidence),
      max_distance_m_(max_distance_m) {}

bool TeacherInbox::is_teacher(const std::string& sender) const {
  if (sender.empty() || sender == self_id_ || sender == "host") return false;
  return teachers_.empty() ||
         std::find(teachers_.begin(), teachers_.end(), sender) != teachers_.end();
}

void TeacherInbox::take(const monocle_message& message) {
  if (message.performative != MONOCLE_INFORM || message.sender == nullptr ||
      message.concept_name == nullptr || message.receiver != nullptr) {
    return;
  }
  const std::string_view concept_name = message.concept_name;
  const bool distance = concept_name == kDistanceConcept;
  if (!distance && concept_name != kObstacleConcept) return;
  const std::string sender = message.sender;
  if (!is_teacher(sender) || !std::isfinite(message.value)) return;
  auto half = std::find_if(pending_.begin(), pending_.end(), [&](const Half& h) {
    return h.frame == message.frame && h.teacher == sender;
  });
  if (half == pending_.end()) {
    if (pending_.size() >= kMostPending) pending_.erase(pending_.begin());
    pending_.push_back(Half{sender, message.frame, std::nullopt, std::nullopt});
    half = std::prev(pending_.end());
  }
  if (distance) {
    half->distance_m = message.value;
  } else {
    half->confidence = message.value;
  }
}

std::vector<TeacherLabel> TeacherInbox::labels_before(uint64_t frame) {
  std::vector<TeacherLabel> labels;
  for (const Half& half : pending_) {
    if (half.frame >= frame || !half.distance_m || !half.confidence) continue;
    if (*half.confidence < min_confidence_) continue;
    if (!(*half.distance_m > 0.0) || *half.distance_m > max_distance_m_) continue;
    auto same_frame = std::find_if(labels.begin(), labels.end(),
                                   [&](const TeacherLabel& l) { return l.frame == half.frame; });
    const TeacherLabel label{half.teacher, half.frame, *half.distance_m, *half.confidence};
    if (same_frame == labels.end()) {
      labels.push_back(label);
    } else if (label.confidence > same_frame->confidence) {
      *same_frame = label;
    }
  }
  std::erase_if(pending_, [frame](const Half& half) { return half.frame < frame; });
  std::sort(labels.begin(), labels.end(),
            [](const TeacherLabel& a, const TeacherLabel& b) { return a.frame < b.frame; });
  return labels;
}

}  // namespace monocle::agents::appearance_distance
