// A plugin whose function table (BELOW_V1_TABLE) or descriptor
// (BELOW_V1_DESCRIPTOR) declares a struct_size below the revision-1 size:
// every entry is there, but the size says the last revision-1 member is not.
// Built against the frozen revision-1 headers; the host must refuse it.
#include <monocle/agent_abi.h>

#include <cstddef>

namespace {

#if defined(BELOW_V1_DESCRIPTOR)
constexpr uint32_t kDescriptorSize = offsetof(monocle_agent_descriptor, param_count);
#else
constexpr uint32_t kDescriptorSize = sizeof(monocle_agent_descriptor);
#endif
#if defined(BELOW_V1_TABLE)
constexpr uint32_t kApiSize = offsetof(monocle_agent_api, last_error);
#else
constexpr uint32_t kApiSize = sizeof(monocle_agent_api);
#endif

const monocle_agent_descriptor kDescriptor = {
    kDescriptorSize, "below_v1", "Below revision 1", "0.0.1", "Too small a struct.", nullptr, 0};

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
monocle_status process(monocle_agent* /*self*/, const monocle_frame* /*frame*/,
                       monocle_result* /*result*/) noexcept {
  return MONOCLE_OK;
}
const char* last_error(const monocle_agent* /*self*/) noexcept {
  return "";
}

const monocle_agent_api kApi = {kApiSize,   MONOCLE_ABI_VERSION, &kDescriptor, &create,
                                &destroy,   &evaluate,           &process,     nullptr,
                                &last_error};

}  // namespace

MONOCLE_EXTERN_C MONOCLE_EXPORT monocle_status
monocle_agent_entry_v1(uint32_t /*host_min_abi*/, uint32_t /*host_max_abi*/,
                       const monocle_agent_api** out_api) MONOCLE_NOEXCEPT {
  *out_api = &kApi;
  return MONOCLE_OK;
}
