/* monocle agent ABI: status codes.
 *
 * Nothing is thrown across the ABI. Every call that can fail returns a
 * monocle_status; the human-readable reason is available from the agent's
 * last_error() (see agent.h) or, before an agent exists, is logged through
 * the host's log service (see host.h). */
#ifndef MONOCLE_ABI_STATUS_H
#define MONOCLE_ABI_STATUS_H

#include "version.h"

typedef enum monocle_status {
  MONOCLE_OK = 0,
  /* The call failed for this frame only; the host skips this agent's result
   * for the frame and carries on. Repeated failures quarantine the agent. */
  MONOCLE_ERROR = 1,
  /* An argument broke the contract (NULL pointer, wrong struct_size, ...). */
  MONOCLE_ERROR_INVALID_ARGUMENT = 2,
  /* The plugin cannot speak any ABI revision in the host's offered range. */
  MONOCLE_ERROR_ABI_MISMATCH = 3,
  /* The pixel format or another input is not supported by this agent. */
  MONOCLE_ERROR_UNSUPPORTED = 4,
  /* The agent cannot go on: the host quarantines it for the rest of the run. */
  MONOCLE_ERROR_FATAL = 5
} monocle_status;

#endif /* MONOCLE_ABI_STATUS_H */
