/* monocle agent ABI: what an agent reports for one processed frame.
 *
 * The host owns the result struct and zero-fills it (setting struct_size)
 * before each process() call; the agent fills in what it knows. No pointer in
 * a result outlives the call: names are copied into fixed arrays. */
#ifndef MONOCLE_ABI_RESULT_H
#define MONOCLE_ABI_RESULT_H

#include "version.h"

#define MONOCLE_MAX_VALUES 16
#define MONOCLE_VALUE_NAME_SIZE 32
#define MONOCLE_MAX_FREE_SPACE_BINS 32

/* A free-form diagnostic number ("entropy", "tracked", "foe_x", ...).
 * Frozen: no struct_size, an array in monocle_result, so it never grows. */
typedef struct monocle_named_value {
  char name[MONOCLE_VALUE_NAME_SIZE]; /* NUL-terminated, truncated if longer */
  double value;
} monocle_named_value;

/* An axis-aligned rectangle in pixels of the frame. Frozen: no struct_size,
 * embedded in monocle_result, so it never grows. */
typedef struct monocle_rect {
  int32_t x;
  int32_t y;
  int32_t width;
  int32_t height;
} monocle_rect;

/* Grows at its end (version.h): the agent writes only what the host's
 * struct_size covers, and leaves struct_size as the host set it. */
typedef struct monocle_result {
  uint32_t struct_size; /* set by the host */
  /* Non-zero when the agent believes an obstacle is in the way. */
  int32_t obstacle;
  /* The agent's estimate, 0..1, of the probability that `obstacle` is the
   * right answer for this frame given what it can see. Agents must all mean
   * this so that the arbiter compares like with like. */
  float confidence;
  /* Time to contact in seconds; only meaningful when has_ttc != 0.
   * INFINITY is allowed and means "not approaching". */
  int32_t has_ttc;
  double ttc_s;
  /* Where the obstacle is in the image; only meaningful when has_region != 0. */
  int32_t has_region;
  monocle_rect region;
  /* Diagnostics, shown in the decision log under the agent. */
  uint32_t value_count; /* <= MONOCLE_MAX_VALUES */
  monocle_named_value values[MONOCLE_MAX_VALUES];
  /* Revision 2: answers in metres, typed. */
  /* Distance along the floor to the nearest obstacle on the path, metres;
   * only meaningful when has_distance != 0. */
  int32_t has_distance;
  double distance_m;
  /* Focus of expansion in frame pixels; only meaningful when has_foe != 0. */
  int32_t has_foe;
  float foe_x;
  float foe_y;
  /* The free-space boundary: for each of free_space_count equal-width
   * column bins, left to right, the free distance along the floor in metres
   * (INFINITY: free as far as the agent can tell). 0 bins = not reported. */
  uint32_t free_space_count; /* <= MONOCLE_MAX_FREE_SPACE_BINS */
  float free_space_m[MONOCLE_MAX_FREE_SPACE_BINS];
} monocle_result;

#endif /* MONOCLE_ABI_RESULT_H */
