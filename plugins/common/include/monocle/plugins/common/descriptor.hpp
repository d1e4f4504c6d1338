// The skeleton every shipped agent's descriptor shares: struct size, identity
// and the declared parameters, counted from the array itself.
#ifndef MONOCLE_PLUGINS_COMMON_DESCRIPTOR_HPP
#define MONOCLE_PLUGINS_COMMON_DESCRIPTOR_HPP

#include <monocle/agent_abi.h>

#include <array>
#include <cstddef>
#include <cstdint>

namespace monocle::plugins::common {

// `params` must have static storage (a namespace-scope constexpr array): the
// descriptor points into it.
template <std::size_t N>
[[nodiscard]] constexpr monocle_agent_descriptor make_descriptor(
    const char* id, const char* name, const char* version, const char* description,
    const std::array<monocle_param_decl, N>& params, uint32_t reads) noexcept {
  return monocle_agent_descriptor{
      sizeof(monocle_agent_descriptor), id, name, version, description, params.data(),
      static_cast<uint32_t>(N),         0,  reads};
}
// A temporary array would leave the descriptor dangling.
template <std::size_t N>
void make_descriptor(const char*, const char*, const char*, const char*,
                     const std::array<monocle_param_decl, N>&&, uint32_t) = delete;

}  // namespace monocle::plugins::common

#endif
