// Reading an agent's diagnostic values (monocle_result::values) in tests.
#ifndef MONOCLE_TESTS_RESULT_VALUES_HPP
#define MONOCLE_TESTS_RESULT_VALUES_HPP

#include <monocle/agent_abi.h>

#include <optional>
#include <string_view>

namespace monocle::test {

// The value the agent reported under `name`, or nullopt when it reported none.
inline std::optional<double> find_value(const monocle_result& result, std::string_view name) {
  for (uint32_t i = 0; i < result.value_count && i < MONOCLE_MAX_VALUES; ++i) {
    if (name == result.values[i].name) return result.values[i].value;
  }
  return std::nullopt;
}

}  // namespace monocle::test

#endif
