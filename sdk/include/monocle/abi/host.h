/* monocle agent ABI: services the host offers an agent.
 *
 * The host hands each agent instance its own monocle_host at create(). It
 * stays valid until destroy() returns. A plugin must not link any host
 * internals (spdlog, yaml-cpp, Boost): it talks to the host only through
 * this table. Every service is safe to call from the thread the host is
 * calling the agent on, and never calls back into the agent synchronously. */
#ifndef MONOCLE_ABI_HOST_H
#define MONOCLE_ABI_HOST_H

#include "message.h"
#include "status.h"

typedef enum monocle_log_level {
  MONOCLE_LOG_TRACE = 0,
  MONOCLE_LOG_DEBUG = 1,
  MONOCLE_LOG_INFO = 2,
  MONOCLE_LOG_WARN = 3,
  MONOCLE_LOG_ERROR = 4
} monocle_log_level;

typedef struct monocle_host monocle_host;

/* Grows at its end (version.h): a new service goes last, and an agent checks
 * MONOCLE_STRUCT_HAS(host, monocle_host, service) before calling it. */
struct monocle_host {
  uint32_t struct_size;
  uint32_t abi_version; /* the revision negotiated with this plugin */
  void* host_data;      /* host-private; agents must not touch it */

  /* [any agent call] Writes one line to the host log, tagged with the
   * agent's id. `message` is borrowed for the call. Never fails. */
  void (*log)(const monocle_host* self, int32_t level, const char* message);

  /* [any agent call] Posts a message to the message space. The host sets the
   * sender. Returns MONOCLE_OK, or MONOCLE_ERROR_INVALID_ARGUMENT when the
   * message is malformed. Delivery to other agents happens later, through
   * their on_message(), never from inside this call. */
  monocle_status (*post_message)(const monocle_host* self, const monocle_message* message);

  /* [any agent call] Monotonic clock in nanoseconds. In a replay of a file
   * this is still the wall clock: agents must use frame timestamps, not this
   * clock, for anything that changes their results. */
  int64_t (*now_ns)(const monocle_host* self);

  /* Revision 3. [host-main or any agent call] A folder, created by the host,
   * where this agent instance may keep state across runs: DIR/<agent id>/
   * of the run's --learned-state DIR, as an absolute path. The string is
   * owned by the host and valid until destroy() returns; the folder is the
   * agent's alone (two instances never share one). NULL when the run keeps
   * no state. Never fails. Why a service and not a parameter: the folder is
   * the run's choice, not the ontology's, and an agent that learns nothing
   * need not declare anything. */
  const char* (*state_dir)(const monocle_host* self);
};

#endif /* MONOCLE_ABI_HOST_H */
