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

/* Status crosses the ABI as a fixed-width integer. */
_Static_assert(sizeof(monocle_status) == sizeof(int32_t), "monocle_status is an int32_t");
_Static_assert(MONOCLE_ERROR_FATAL == 5, "status values keep their numbers");

/* The revision-1 sizes never exceed the structs that grow past them. */
_Static_assert(MONOCLE_FRAME_SIZE_V1 <= sizeof(monocle_frame), "frame");
_Static_assert(MONOCLE_RESULT_SIZE_V1 <= sizeof(monocle_result), "result");
_Static_assert(MONOCLE_MESSAGE_SIZE_V1 <= sizeof(monocle_message), "message");
_Static_assert(MONOCLE_HOST_SIZE_V1 <= sizeof(monocle_host), "host");
_Static_assert(MONOCLE_AGENT_DESCRIPTOR_SIZE_V1 <= sizeof(monocle_agent_descriptor), "descriptor");
_Static_assert(MONOCLE_AGENT_API_SIZE_V1 <= sizeof(monocle_agent_api), "function table");

#if UINTPTR_MAX == 0xFFFFFFFFFFFFFFFFu
/* Revision 1 as published, on LP64 targets: these numbers never change. */
_Static_assert(MONOCLE_FRAME_SIZE_V1 == 84, "revision-1 monocle_frame");
_Static_assert(MONOCLE_RESULT_SIZE_V1 == 688, "revision-1 monocle_result");
_Static_assert(MONOCLE_MESSAGE_SIZE_V1 == 64, "revision-1 monocle_message");
_Static_assert(MONOCLE_HOST_SIZE_V1 == 40, "revision-1 monocle_host");
_Static_assert(MONOCLE_AGENT_DESCRIPTOR_SIZE_V1 == 52, "revision-1 monocle_agent_descriptor");
_Static_assert(MONOCLE_AGENT_API_SIZE_V1 == 64, "revision-1 monocle_agent_api");
/* Revision 3's host service starts at revision 1's end (no tail padding). */
_Static_assert(offsetof(monocle_host, state_dir) == MONOCLE_HOST_SIZE_V1, "revision-3 state_dir");
#endif

/* MONOCLE_STRUCT_HAS is usable from C. */
int monocle_abi_c_check_has_now_ns(const monocle_host* host) {
  return MONOCLE_STRUCT_HAS(host, monocle_host, now_ns);
}
