/* monocle agent ABI: declared parameters.
 *
 * An agent declares every parameter it accepts, so the host can validate the
 * ontology YAML before creating the agent, apply and log defaults, and print
 * a schema (`monocle plugins`). Values arrive at create() already validated
 * and complete: one value per declared parameter, in declaration order. */
#ifndef MONOCLE_ABI_PARAMS_H
#define MONOCLE_ABI_PARAMS_H

#include "version.h"

typedef enum monocle_param_type {
  MONOCLE_PARAM_BOOL = 1,   /* number is 0 or 1 */
  MONOCLE_PARAM_INT = 2,    /* number holds an integer in [min, max] */
  MONOCLE_PARAM_DOUBLE = 3, /* number in [min, max] */
  MONOCLE_PARAM_CHOICE = 4  /* text is one of `choices` */
} monocle_param_type;

/* A parameter declaration. All strings are static for the plugin's lifetime.
 * Frozen: no struct_size, declared in arrays (the array's stride is its
 * size), so it never grows; a later revision adds per-parameter facts to
 * monocle_agent_descriptor instead (e.g. a parallel array). */
typedef struct monocle_param_decl {
  const char* key;       /* [a-z0-9_]+, unique within the agent */
  int32_t type;          /* a monocle_param_type */
  double default_number; /* BOOL, INT, DOUBLE */
  double min;            /* INT, DOUBLE: inclusive range */
  double max;
  const char* default_text;   /* CHOICE */
  const char* const* choices; /* CHOICE: NULL-terminated list */
  const char* unit;           /* "s", "px", "bits", ... or NULL */
  const char* help;           /* one sentence shown to users */
} monocle_param_decl;

/* A validated value handed to create(). Borrowed for the create() call.
 * Frozen like monocle_param_decl: passed as an array, so it never grows. */
typedef struct monocle_param_value {
  const char* key;
  int32_t type;
  double number;    /* BOOL, INT, DOUBLE */
  const char* text; /* CHOICE */
} monocle_param_value;

#endif /* MONOCLE_ABI_PARAMS_H */
