/* Compile-only check: the agent ABI is valid C11 with -Wall -Wextra -pedantic. */
#include <monocle/agent_abi.h>

static monocle_status entry_shape(uint32_t lo, uint32_t hi, const monocle_agent_api** out) {
  (void)lo;
  (void)hi;
  *out = 0;
  return MONOCLE_ERROR_ABI_MISMATCH;
}

/* The typedef must match what plugins export. */
monocle_agent_entry_fn monocle_abi_c_check_entry = entry_shape;

_Static_assert(sizeof(monocle_named_value) >= MONOCLE_VALUE_NAME_SIZE,
               "named value holds its name");
