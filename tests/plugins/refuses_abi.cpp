// A plugin built for a future ABI revision: refuses the host's whole range.
#include <monocle/agent_abi.h>

MONOCLE_EXTERN_C MONOCLE_EXPORT monocle_status
monocle_agent_entry_v1(uint32_t host_min_abi, uint32_t host_max_abi,
                       const monocle_agent_api** out_api) MONOCLE_NOEXCEPT {
  constexpr uint32_t kOnlyRevision = 99;
  *out_api = nullptr;
  if (kOnlyRevision < host_min_abi || kOnlyRevision > host_max_abi)
    return MONOCLE_ERROR_ABI_MISMATCH;
  return MONOCLE_ERROR;
}
