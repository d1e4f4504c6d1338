// Agent parameters for tests that drive an agent class directly: one value
// per declared parameter (the descriptor's defaults), some overridden.
#ifndef MONOCLE_TESTS_DEFAULT_PARAMS_HPP
#define MONOCLE_TESTS_DEFAULT_PARAMS_HPP

#include <monocle/agent_abi.h>
#include <monocle/sdk/agent_plugin.hpp>

#include <list>
#include <string>
#include <vector>

namespace monocle::test {

// Owns the strings its values point at, so it is movable but not copyable
// (a copy would point into the original's strings).
class DefaultParams {
 public:
  explicit DefaultParams(const monocle_agent_descriptor& descriptor);
  DefaultParams(const DefaultParams&) = delete;
  DefaultParams& operator=(const DefaultParams&) = delete;
  DefaultParams(DefaultParams&&) = default;
  DefaultParams& operator=(DefaultParams&&) = default;
  ~DefaultParams() = default;

  // Overrides a declared numeric (or bool) parameter; throws for an unknown key.
  DefaultParams& set(const std::string& key, double value);
  // Overrides a declared choice parameter; throws for an unknown key.
  DefaultParams& set_text(const std::string& key, const std::string& value);
  [[nodiscard]] sdk::Params params() const;
  // The values as the host passes them to an agent's create().
  [[nodiscard]] const std::vector<monocle_param_value>& values() const noexcept { return values_; }

 private:
  monocle_param_value& slot(const std::string& key);

  std::vector<monocle_param_value> values_;
  std::list<std::string> texts_;  // stable addresses for value.text
};

}  // namespace monocle::test

#endif
