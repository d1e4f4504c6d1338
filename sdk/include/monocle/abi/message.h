/* monocle agent ABI: messages on the message space.
 *
 * Agents and the host talk through typed messages in the spirit of FIPA ACL:
 * who says it, to whom, with which intent (performative), about which
 * ontology concept, and what. All pointers are borrowed for the call that
 * carries the message; the message space copies what it keeps. */
#ifndef MONOCLE_ABI_MESSAGE_H
#define MONOCLE_ABI_MESSAGE_H

#include "version.h"

typedef enum monocle_performative {
  MONOCLE_INFORM = 1,  /* "this is true": confidences, results */
  MONOCLE_REQUEST = 2, /* "please do": ask another agent to act */
  MONOCLE_PROPOSE = 3, /* "I offer": e.g. to take over a scene */
  MONOCLE_ACCEPT = 4,
  MONOCLE_REJECT = 5,
  MONOCLE_FAILURE = 6 /* "I could not": errors, quarantine notices */
} monocle_performative;

/* Grows at its end (version.h): the receiver reads only what struct_size
 * covers. */
typedef struct monocle_message {
  uint32_t struct_size;
  const char* sender;       /* agent id or "host"; filled in by the host on post */
  const char* receiver;     /* agent id, or NULL for a broadcast */
  int32_t performative;     /* a monocle_performative */
  const char* concept_name; /* ontology concept: "confidence", "obstacle", "ttc", ... */
  const char* content;      /* free text, may be NULL */
  double value;             /* the concept's number, when it has one */
  uint64_t frame;           /* sequence of the frame the message is about */
} monocle_message;

#endif /* MONOCLE_ABI_MESSAGE_H */
