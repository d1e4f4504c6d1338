#include "monocle/ontology/schedule_names.hpp"

namespace monocle {

const char* schedule_name(ScheduleKind kind) noexcept {
  switch (kind) {
    case ScheduleKind::adaptive:
      return "adaptive";
    case ScheduleKind::all_threads:
      return "all-threads";
    case ScheduleKind::sequential:
      return "sequential";
  }
  return "unknown";
}

std::optional<ScheduleKind> schedule_from_name(std::string_view name) noexcept {
  for (const ScheduleKind kind :
       {ScheduleKind::adaptive, ScheduleKind::all_threads, ScheduleKind::sequential}) {
    if (name == schedule_name(kind)) return kind;
  }
  return std::nullopt;
}

}  // namespace monocle
