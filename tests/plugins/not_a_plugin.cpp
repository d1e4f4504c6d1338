// A shared library that is not a monocle plugin: no entry point.
#include <monocle/agent_abi.h>

MONOCLE_EXTERN_C MONOCLE_EXPORT int monocle_agent_entry_v1_misspelt(void) MONOCLE_NOEXCEPT {
  return 0;
}
