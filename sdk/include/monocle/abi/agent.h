/* monocle agent ABI: the agent's function table.
 *
 * Threads and lifetimes, for every function below:
 *   [host-main]  called on the host's main thread, never concurrently with
 *                any other call into the same agent instance.
 *   [agent]      called on one of the host's worker threads. The host promises
 *                that one agent instance is never called from two threads at
 *                once, but successive calls may come from different threads.
 * Different agent instances may be called concurrently, so a plugin must not
 * keep mutable global state without its own locking.
 *
 * The per-frame protocol, for each frame the agent is scheduled on:
 *   1. evaluate_confidence(frame)  cheap: judges how well the scene suits the
 *                                  agent (the paper's IsConfidentEnough()).
 *   2. process(frame)              expensive: the full estimation. The host
 *                                  may skip it on frames where the agent's
 *                                  execution rate says so.
 * evaluate_confidence() is called on every frame the host delivers, so the
 * agent can keep per-frame state (e.g. previous image) up to date there if it
 * needs to. */
#ifndef MONOCLE_ABI_AGENT_H
#define MONOCLE_ABI_AGENT_H

#include "host.h"
#include "image.h"
#include "params.h"
#include "result.h"

/* Opaque agent instance, owned by the plugin, created and destroyed through
 * the table below. */
typedef struct monocle_agent monocle_agent;

/* Static facts about the agent a plugin provides. Every pointer is static
 * for the plugin's lifetime. Grows at its end (version.h): the host copies
 * what struct_size covers at load and takes the rest as zero. */
typedef struct monocle_agent_descriptor {
  uint32_t struct_size;
  const char* id;          /* [a-z0-9_]+, unique among loaded plugins */
  const char* name;        /* human-readable */
  const char* version;     /* the agent's own version, "1.2.0" */
  const char* description; /* one paragraph */
  const monocle_param_decl* params;
  uint32_t param_count;
  /* Revision 4. The explicit padding keeps `reads` off revision 3's tail
   * padding (version.h); leave it 0. */
  uint32_t reserved_r4;
  /* The frame members this agent reads beyond `gray` (monocle_frame_reads
   * flags, OR-ed), so the host derives only what some agent reads: without
   * MONOCLE_READS_COLOUR, `image` may be GRAY8. Read by the host only from a
   * plugin that answered revision 4 or later; an older plugin is taken to
   * read colour and nothing derived. */
  uint32_t reads;
} monocle_agent_descriptor;

/* What an agent reads of a frame (monocle_agent_descriptor.reads). `gray`,
 * the orientation, camera, danger and speed are always given. */
typedef enum monocle_frame_reads {
  MONOCLE_READS_COLOUR = 1u << 0,    /* `image` as captured in colour (BGR8) */
  MONOCLE_READS_SMALL_GRAY = 1u << 1 /* `small_gray` (image.h) */
} monocle_frame_reads;

/* Grows at its end (version.h): a new function goes last and is optional;
 * the host copies what struct_size covers at load and takes the rest as NULL. */
typedef struct monocle_agent_api {
  uint32_t struct_size; /* sizeof(monocle_agent_api) as the plugin compiled it */
  uint32_t abi_version; /* the revision chosen by the plugin's entry point */
  const monocle_agent_descriptor* descriptor;

  /* [host-main] Creates an instance. `host` stays valid until destroy().
   * `params` holds one validated value per declared parameter, in
   * declaration order, borrowed for this call. On failure returns a non-OK
   * status, leaves *out NULL and explains why through host->log. */
  monocle_status (*create)(const monocle_host* host, const monocle_param_value* params,
                           uint32_t param_count, monocle_agent** out);

  /* [host-main] Destroys an instance created by create(). NULL is a no-op. */
  void (*destroy)(monocle_agent* self);

  /* [agent] Cheap scene judgement: writes 0..1 to *confidence. Must be much
   * cheaper than process(); the host calls it on every frame. */
  monocle_status (*evaluate_confidence)(monocle_agent* self, const monocle_frame* frame,
                                        float* confidence);

  /* [agent] Full estimation on `frame`. `result` is zero-filled by the host
   * with struct_size set; the agent writes only the members it covers. */
  monocle_status (*process)(monocle_agent* self, const monocle_frame* frame,
                            monocle_result* result);

  /* [agent] Optional (may be NULL). Delivers a message another agent or the
   * host posted to this agent or to everyone, before the next frame's calls.
   * Lets agents negotiate (e.g. back off when another is far more sure). */
  monocle_status (*on_message)(monocle_agent* self, const monocle_message* message);

  /* [agent or host-main] Text for the last non-OK status this instance
   * returned. Owned by the agent; valid until the next call into it. Never
   * NULL (empty string when there is nothing to say). */
  const char* (*last_error)(const monocle_agent* self);
} monocle_agent_api;

#endif /* MONOCLE_ABI_AGENT_H */
