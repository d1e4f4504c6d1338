// A plugin whose function table has no process() or last_error().
#include <monocle/agent_abi.h>

namespace {
const monocle_agent_descriptor kDescriptor = {sizeof(monocle_agent_descriptor),
                                              "missing_functions",
                                              "Missing functions",
                                              "0.0.1",
                                              "Incomplete table.",
                                              nullptr,
                                              0,
                                              0,  // reserved_r4
                                              0};
monocle_status create(const monocle_host* /*host*/, const monocle_param_value* /*params*/,
                      uint32_t /*param_count*/, monocle_agent** out) noexcept {
  *out = nullptr;
  return MONOCLE_ERROR;
}
void destroy(monocle_agent* /*self*/) noexcept {}
monocle_status evaluate(monocle_agent* /*self*/, const monocle_frame* /*frame*/,
                        float* confidence) noexcept {
  *confidence = 0.0F;
  return MONOCLE_OK;
}
const monocle_agent_api kApi = {sizeof(monocle_agent_api),
                                MONOCLE_ABI_VERSION,
                                &kDescriptor,
                                &create,
                                &destroy,
                                &evaluate,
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
