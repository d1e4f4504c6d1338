#include "settings.hpp"

#include "descriptor.hpp"

#include <sstream>

namespace monocle::agents::appearance_distance {
namespace {

std::vector<std::string> teacher_list(const std::string& text) {
  std::vector<std::string> teachers;
  if (text == "any") return teachers;
  std::istringstream stream(text);
  for (std::string id; std::getline(stream, id, ',');) {
    if (!id.empty()) teachers.push_back(id);
  }
  return teachers;
}

}  // namespace

Settings read_settings(const sdk::Params& params) {
  return Settings{
      .learn = params.flag(keys::kLearn),
      .teachers = teacher_list(params.text(keys::kTeachers)),
      .teacher_confidence = params.number(keys::kTeacherConfidence),
      .min_samples = params.integer(keys::kMinSamples),
      .memory_size = params.integer(keys::kMemory),
      .neighbours = params.integer(keys::kNeighbours),
      .hold_out_every = params.integer(keys::kHoldOutEvery),
      .error_window = params.integer(keys::kErrorWindow),
      .zero_confidence_error = params.number(keys::kZeroConfidenceError),
      .most_sure = params.number(keys::kMostSure),
      .max_distance_m = params.number(keys::kMaxDistance),
      .features =
          {
              .working_width = params.integer(keys::kWorkingWidth),
              .region_width_share = params.number(keys::kRegionWidth),
              .grid_columns = params.integer(keys::kGridColumns),
              .grid_rows = params.integer(keys::kGridRows),
          },
  };
}

}  // namespace monocle::agents::appearance_distance
