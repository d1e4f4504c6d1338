/* monocle agent ABI (revision 2): the camera's geometry and the danger rule.
 *
 * The host fills both from the ontology (docs/ontology.md: 'camera',
 * 'danger') and hands them with every frame, borrowed for the call. With the
 * camera an agent can turn an image row into metres along the floor:
 *   d = height_m / tan(pitch_below_horizon + atan((v - cy) / fy)).
 * Both grow at their end like every struct with a struct_size (version.h). */
#ifndef MONOCLE_ABI_CAMERA_H
#define MONOCLE_ABI_CAMERA_H

#include "version.h"

typedef struct monocle_camera {
  uint32_t struct_size;
  double height_m; /* optical centre above the floor, metres */
  /* Pinhole intrinsics in pixels for this frame's image size, in continuous
   * image coordinates (the centre of the top-left pixel is at 0.5, 0.5). */
  double fx;
  double fy;
  double cx;
  double cy;
  double k1; /* radial distortion (Brown's model); 0 = none */
  double k2;
} monocle_camera;

/* An obstacle is in the way when it is nearer than distance_m along the
 * path, or reached sooner than ttc_s: one definition for every agent. */
typedef struct monocle_danger {
  uint32_t struct_size;
  double distance_m;
  double ttc_s;
} monocle_danger;

#endif /* MONOCLE_ABI_CAMERA_H */
