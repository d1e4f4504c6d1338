// A small ray caster for synthetic camera sequences with exact ground truth:
// textured rectangles (walls, floors, box faces) seen by a pinhole camera.
// Every pixel comes with its depth and whether it is floor, so labels are
// computed from the same geometry the image is drawn from.
#ifndef MONOCLE_SCENEGEN_RENDER_HPP
#define MONOCLE_SCENEGEN_RENDER_HPP

#include <opencv2/core.hpp>

#include <cstdint>
#include <vector>

namespace monocle::scene {

using Vec3 = cv::Vec3d;  // world: x right, y up, z forward (metres)

enum class Pattern {
  plain,         // one colour: a painted wall
  checker,       // two colours in squares of `scale`: floor tiles
  colour_blobs,  // saturated random hues with fine detail: a colourful object
  speckle,       // gray noise of `contrast` around `a`: linoleum, carpet
  bricks,        // bricks of height `scale` with mortar lines of colour `b`
  foliage,       // leaves of size `scale`, tones of `contrast` around `a`, dark gaps, veiled
                 // towards `b` by `haze` (over-exposed or hazy hedges)
};

struct Texture {
  Pattern pattern = Pattern::plain;
  Vec3 a{200, 200, 200};  // BGR 0..255
  Vec3 b{60, 60, 60};
  double scale = 0.25;  // metres
  double contrast = 0.3;
  uint32_t seed = 1;
  double haze = 0.0;  // 0..1: blend towards `b` (foliage)
};

// A rectangle: origin, and edges `u` and `v` (their lengths are the sides).
struct Quad {
  Vec3 origin;
  Vec3 u;
  Vec3 v;
  Texture texture;
  bool floor = false;  // the ground: never an obstacle
};

struct Scene {
  std::vector<Quad> quads;
  Vec3 light{0.3, 0.85, -0.4};  // direction towards the light
};

// Axis-aligned box from `low` to `high` as six quads.
void add_box(Scene& scene, const Vec3& low, const Vec3& high, const Texture& texture);

struct Pose {
  Vec3 position;
  double yaw_deg = 0.0;    // 0 looks along +z, 90 along +x
  double pitch_deg = 0.0;  // 0 level, -90 straight down
};

struct Camera {
  int width = 320;
  int height = 240;
  double horizontal_fov_deg = 60.0;
  [[nodiscard]] double focal_px() const;
};

// Unit forward axis of a pose: the camera depth of a point P is (P - C) . forward.
Vec3 forward_of(const Pose& pose);

struct RenderedView {
  cv::Mat image;   // BGR8, before sensor nuisances
  cv::Mat depth;   // CV_32F camera depth in metres; +inf where nothing is hit
  cv::Mat floor;   // CV_8U 1 where the floor is seen
  cv::Mat points;  // CV_32FC3 world point seen by each pixel (1 km along the ray where nothing is)
};

RenderedView render(const Scene& scene, const Camera& camera, const Pose& pose);

// Motion blur from the exact geometry: each pixel of `view` averaged along
// the image path its world point takes while the shutter is open, given the
// camera poses at evenly spaced instants of the exposure (the scene is static,
// so the blur grows with the camera's speed and nearness). Returns BGR8.
cv::Mat motion_blur(const RenderedView& view, const Camera& camera,
                    const std::vector<Pose>& shutter_poses);

}  // namespace monocle::scene

#endif
