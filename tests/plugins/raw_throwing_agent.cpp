// A plugin written against the raw C ABI, without the SDK (which catches
// every exception and keeps numbers in range), for what only the host can
// contain: with how=throw its process() lets a C++ exception escape from
// frame 2 (the host must make it a failed call that says what was thrown);
// with how=bad_numbers it answers confidences of NaN, +Inf and -1 in turn
// and results with a NaN confidence, a negative distance and a NaN focus of
// expansion (the host must not let any of them decide).
#include <monocle/agent_abi.h>

#include <cstring>
#include <limits>
#include <stdexcept>

namespace {

struct RawAgent {
  bool bad_numbers = false;
};

constexpr const char* kHow[] = {"throw", "bad_numbers", nullptr};
const monocle_param_decl kParams[] = {
    {"how", MONOCLE_PARAM_CHOICE, 0.0, 0.0, 0.0, "throw", kHow, nullptr,
     "throw: an exception escapes process(); bad_numbers: NaN, infinite, negative answers"}};

const monocle_agent_descriptor kDescriptor = {sizeof(monocle_agent_descriptor),
                                              "test_raw_throwing",
                                              "Test agent (raw ABI, throws)",
                                              "1.0.0",
                                              "Misbehaves across the raw C ABI. For tests.",
                                              kParams,
                                              1,
                                              0,  // reserved_r4
                                              0};

monocle_status create(const monocle_host* /*host*/, const monocle_param_value* params,
                      uint32_t count, monocle_agent** out) {
  auto* agent = new RawAgent;  // NOLINT: the C ABI's owning handle, freed by destroy()
  agent->bad_numbers =
      count == 1 && params[0].text != nullptr && std::strcmp(params[0].text, "bad_numbers") == 0;
  *out = reinterpret_cast<monocle_agent*>(agent);  // NOLINT: the C ABI's opaque handle
  return MONOCLE_OK;
}
void destroy(monocle_agent* self) {
  delete reinterpret_cast<RawAgent*>(self);  // NOLINT: the C ABI's owning handle
}
const RawAgent& agent_of(const monocle_agent* self) {
  return *reinterpret_cast<const RawAgent*>(self);  // NOLINT: the C ABI's opaque handle
}
monocle_status evaluate(monocle_agent* self, const monocle_frame* frame, float* confidence) {
  *confidence = 0.5F;
  if (agent_of(self).bad_numbers && frame->sequence % 2 == 0) {
    constexpr float kBad[] = {std::numeric_limits<float>::quiet_NaN(),
                              std::numeric_limits<float>::infinity(), -1.0F};
    *confidence = kBad[(frame->sequence / 2) % 3];
  }
  return MONOCLE_OK;
}
monocle_status process(monocle_agent* self, const monocle_frame* frame, monocle_result* result) {
  if (!agent_of(self).bad_numbers) {
    if (frame->sequence >= 2) throw std::runtime_error("raw plugin threw across the C ABI");
    return MONOCLE_OK;
  }
  result->obstacle = 1;
  result->confidence = std::numeric_limits<float>::quiet_NaN();
  result->has_distance = 1;
  result->distance_m = -3.0;
  result->has_ttc = 1;
  result->ttc_s = std::numeric_limits<double>::quiet_NaN();
  result->has_foe = 1;
  result->foe_x = std::numeric_limits<float>::quiet_NaN();
  result->foe_y = 10.0F;
  return MONOCLE_OK;
}
const char* last_error(const monocle_agent* /*self*/) {
  return "";
}

const monocle_agent_api kApi = {sizeof(monocle_agent_api),
                                MONOCLE_ABI_VERSION,
                                &kDescriptor,
                                &create,
                                &destroy,
                                &evaluate,
                                &process,
                                nullptr,
                                &last_error};

}  // namespace

MONOCLE_EXTERN_C MONOCLE_EXPORT monocle_status
monocle_agent_entry_v1(uint32_t /*host_min_abi*/, uint32_t /*host_max_abi*/,
                       const monocle_agent_api** out_api) MONOCLE_NOEXCEPT {
  *out_api = &kApi;
  return MONOCLE_OK;
}
