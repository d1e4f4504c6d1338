// A sloppy plugin: ignores the offered range and answers revision 99.
#include <monocle/agent_abi.h>

namespace {
const monocle_agent_descriptor kDescriptor = {sizeof(monocle_agent_descriptor),
                                              "abi_99",
                                              "ABI 99",
                                              "0.0.1",
                                              "Answers the wrong ABI.",
                                              nullptr,
                                              0,
                                              0,  // reserved_r4
                                              0};
const monocle_agent_api kApi = {sizeof(monocle_agent_api),
                                99,
                                &kDescriptor,
                                nullptr,
                                nullptr,
                                nullptr,
                                nullptr,
                                nullptr,
                                nullptr};
}  // namespace

MONOCLE_EXTERN_C MONOCLE_EXPORT monocle_status
monocle_agent_entry_v1(uint32_t /*host_min_abi*/, uint32_t /*host_max_abi*/,
                       const monocle_agent_api** out_api) MONOCLE_NOEXCEPT {
  *out_api = &kApi;
  return MONOCLE_OK;
}
