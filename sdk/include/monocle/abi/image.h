/* monocle agent ABI: frames as borrowed image views.
 *
 * Frames are owned by the host. An agent may read them only for the duration
 * of the call they are passed to; it must copy whatever it wants to keep for
 * the next frame (previous gray image, tracked points, ...). */
#ifndef MONOCLE_ABI_IMAGE_H
#define MONOCLE_ABI_IMAGE_H

#include "camera.h"
#include "version.h"

typedef enum monocle_pixel_format {
  MONOCLE_PIXEL_GRAY8 = 1, /* one uint8_t per pixel */
  MONOCLE_PIXEL_BGR8 = 2   /* three uint8_t per pixel, blue first (OpenCV order) */
} monocle_pixel_format;

/* A borrowed view of one image plane. Rows are `stride_bytes` apart and may be
 * padded. `data` is NULL (and width, height 0) when the view is absent.
 * Frozen: no struct_size, embedded in monocle_frame, so it never grows; a
 * later revision adds what it needs to monocle_frame instead. */
typedef struct monocle_image_view {
  const uint8_t* data;
  int32_t width;
  int32_t height;
  int32_t stride_bytes;
  int32_t format; /* a monocle_pixel_format */
} monocle_image_view;

/* One frame as the hardware agent delivered it, plus what the host derived
 * from it once for every agent (so no agent repeats the conversion). Grows at
 * its end (version.h): an agent reads only what struct_size covers.
 * `image` is BGR8 only when some agent of the run reads colour (revision 4:
 * MONOCLE_READS_COLOUR, or any plugin of revision 3 or older); otherwise it
 * may be the GRAY8 `gray` plane itself, so every agent must cope with a
 * GRAY8 image, as it always had to for a gray camera. */
typedef struct monocle_frame {
  uint32_t struct_size;     /* sizeof(monocle_frame) as the host compiled it */
  uint64_t sequence;        /* 0-based index of the frame in the run */
  double timestamp_s;       /* seconds since the first frame of the run */
  monocle_image_view image; /* as captured: BGR8 or GRAY8 */
  monocle_image_view gray;  /* always present: GRAY8, same size as image */
  /* Camera orientation. Only meaningful when orientation_known != 0.
   * pitch 0 = optical axis level, -90 = looking straight down at the floor;
   * roll positive = clockwise as seen from behind the camera. Degrees. */
  int32_t orientation_known;
  float pitch_deg;
  float roll_deg;
  /* Revision 2. Each member starts at or after the revision-1 sizeof(). */
  const monocle_camera* camera; /* NULL when the ontology states no camera */
  const monocle_danger* danger; /* the danger rule; NULL only from a revision-1 host */
  double speed_mps;             /* forward speed, m/s; only meaningful when speed_known != 0 */
  int32_t speed_known;
  /* Revision 4: images derived once per frame by the host, for every agent
   * that reads them, instead of each agent deriving its own. Each is present
   * only when some agent of the run declared it in its descriptor's `reads`
   * (agent.h); otherwise, and from an older host, data is NULL.
   * small_gray: `gray` area-averaged over small_factor x small_factor pixels
   * (GRAY8, cv::resize with INTER_AREA and fx = fy = 1/small_factor), where
   * small_factor is the whole number nearest to gray.width /
   * MONOCLE_SMALL_GRAY_WIDTH, at least 1; small_factor is 0 when absent.
   * small_gray starts at revision 3's sizeof() (it is 8-byte aligned). */
  monocle_image_view small_gray;
  int32_t small_factor;
} monocle_frame;

/* The width small_gray is aimed at: the 160-px working image the shipped
 * surface agents and optical_flow's texture check analyse (revision 4). */
#define MONOCLE_SMALL_GRAY_WIDTH 160

#endif /* MONOCLE_ABI_IMAGE_H */
