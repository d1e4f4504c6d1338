// Links (without -z defs) but needs a symbol nobody provides: dlopen with
// immediate binding must refuse it and name the symbol.
#include <monocle/agent_abi.h>

extern "C" int monocle_symbol_that_does_not_exist(int);

MONOCLE_EXTERN_C MONOCLE_EXPORT monocle_status
monocle_agent_entry_v1(uint32_t host_min_abi, uint32_t /*host_max_abi*/,
                       const monocle_agent_api** out_api) MONOCLE_NOEXCEPT {
  *out_api = nullptr;
  return monocle_symbol_that_does_not_exist(static_cast<int>(host_min_abi)) == 0 ? MONOCLE_OK
                                                                                 : MONOCLE_ERROR;
}
