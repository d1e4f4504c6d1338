#include "default_params.hpp"

#include <stdexcept>

namespace monocle::test {

DefaultParams::DefaultParams(const monocle_agent_descriptor& descriptor) {
  for (uint32_t i = 0; i < descriptor.param_count; ++i) {
    const monocle_param_decl& decl = descriptor.params[i];
    values_.push_back({decl.key, decl.type, decl.default_number, decl.default_text});
  }
}

monocle_param_value& DefaultParams::slot(const std::string& key) {
  for (monocle_param_value& value : values_) {
    if (key == value.key) return value;
  }
  throw std::invalid_argument("no declared parameter: " + key);
}

DefaultParams& DefaultParams::set(const std::string& key, double value) {
  slot(key).number = value;
  return *this;
}

DefaultParams& DefaultParams::set_text(const std::string& key, const std::string& value) {
  monocle_param_value& target = slot(key);
  target.text = texts_.emplace_back(value).c_str();
  return *this;
}

sdk::Params DefaultParams::params() const {
  return {values_.data(), static_cast<uint32_t>(values_.size())};
}

}  // namespace monocle::test
