// The schedules' names as the ontology, `monocle run --schedule`, `monocle
// eval --modes` and libmonocle's Options spell them: one table for all.
#ifndef MONOCLE_ONTOLOGY_SCHEDULE_NAMES_HPP
#define MONOCLE_ONTOLOGY_SCHEDULE_NAMES_HPP

#include "monocle/ontology/ontology.hpp"

#include <array>
#include <optional>
#include <string_view>

namespace monocle {

// Every name, in the order error messages list them.
inline constexpr std::array<std::string_view, 3> kScheduleNames{"adaptive", "all-threads",
                                                                "sequential"};

// "unknown" for a value outside the enum.
[[nodiscard]] const char* schedule_name(ScheduleKind kind) noexcept;
// None for a name that is not a schedule's.
[[nodiscard]] std::optional<ScheduleKind> schedule_from_name(std::string_view name) noexcept;

}  // namespace monocle

#endif
