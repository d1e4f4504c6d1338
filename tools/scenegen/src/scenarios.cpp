#include "monocle/scenegen/scenarios.hpp"

#include <algorithm>

namespace monocle::scene {
namespace {

Texture plain(const Vec3& colour) {
  return Texture{Pattern::plain, colour, {}, 1.0, 0.0, 0};
}

Texture speckle(const Vec3& colour, double scale, double contrast, uint32_t seed) {
  return Texture{Pattern::speckle, colour, {}, scale, contrast, seed};
}

Texture blobs(double scale, uint32_t seed) {
  return Texture{Pattern::colour_blobs, {}, {}, scale, 0.0, seed};
}

Texture bricks(uint32_t seed) {
  return Texture{Pattern::bricks, {70, 90, 170}, {190, 195, 200}, 0.12, 0.5, seed};
}

Texture tiles() {
  return Texture{Pattern::checker, {170, 170, 165}, {90, 95, 100}, 0.4, 0.0, 0};
}

void add_floor(Scene& scene, const Texture& texture) {
  scene.quads.push_back(Quad{{-20, 0, -20}, {40, 0, 0}, {0, 0, 40}, texture, true});
}

// A wall across the view at depth z (facing -z).
void add_wall_z(Scene& scene, double z, double half_width, double height, const Texture& texture) {
  scene.quads.push_back(
      Quad{{-half_width, 0, z}, {2 * half_width, 0, 0}, {0, height, 0}, texture, false});
}

// A wall along z at lateral position x.
void add_wall_x(Scene& scene, double x, double z_from, double z_to, double height,
                const Texture& texture) {
  scene.quads.push_back(
      Quad{{x, 0, z_from}, {0, 0, z_to - z_from}, {0, height, 0}, texture, false});
}

Keyframe key(double t, const Vec3& position, double yaw = 0.0, double pitch = 0.0) {
  return Keyframe{t, Pose{position, yaw, pitch}};
}

// Textured floor seen from above, like a poster or patterned carpet.
Texture floor_poster(uint32_t seed) {
  return speckle({120, 135, 150}, 0.05, 0.9, seed);
}

}  // namespace

Pose pose_at(const std::vector<Keyframe>& path, double t) {
  if (path.empty()) return {};
  if (t <= path.front().t) return path.front().pose;
  if (t >= path.back().t) return path.back().pose;
  const auto next =
      std::find_if(path.begin(), path.end(), [&](const Keyframe& k) { return k.t > t; });
  const Keyframe& a = *(next - 1);
  const Keyframe& b = *next;
  const double w = (t - a.t) / (b.t - a.t);
  return Pose{a.pose.position * (1 - w) + b.pose.position * w,
              a.pose.yaw_deg * (1 - w) + b.pose.yaw_deg * w,
              a.pose.pitch_deg * (1 - w) + b.pose.pitch_deg * w};
}

std::vector<Scenario> standard_scenarios(uint32_t seed) {
  std::vector<Scenario> suite;
  const Vec3 wall_white{205, 210, 212};
  const Vec3 floor_gray{140, 145, 150};
  {
    Scenario s;
    s.name = "plain_wall_approach";
    s.description = "level camera walks at 0.6 m/s towards a plain painted wall (4.0 m to 0.44 m)";
    add_floor(s.scene, speckle(floor_gray, 0.2, 0.06, seed));
    add_wall_z(s.scene, 5.0, 6.0, 4.0, plain(wall_white));
    s.path = {key(0.0, {0, 1.0, 1.0}), key(6.0, {0, 1.0, 4.6})};
    suite.push_back(std::move(s));
  }
  {
    Scenario s;
    s.name = "colourful_obstacle_approach";
    s.description = "level camera walks at 0.55 m/s towards a colourful box in a brick room";
    add_floor(s.scene, speckle({90, 120, 150}, 0.15, 0.5, seed + 1));
    add_wall_z(s.scene, 9.0, 8.0, 3.0, bricks(seed + 2));
    add_box(s.scene, {-0.6, 0.0, 4.0}, {0.6, 1.4, 4.6}, blobs(0.3, seed + 3));
    s.path = {key(0.0, {0, 0.9, 0.4}), key(6.0, {0, 0.9, 3.7})};
    suite.push_back(std::move(s));
  }
  {
    Scenario s;
    s.name = "floor_object_from_above";
    s.description =
        "camera 0.8 m high pitched -60 deg moves at 0.25 m/s over a textured floor and a box on it";
    add_floor(s.scene, floor_poster(seed + 4));
    add_box(s.scene, {-0.15, 0.0, 1.25}, {0.15, 0.25, 1.55}, blobs(0.12, seed + 5));
    s.path = {key(0.0, {0, 0.8, 0.0}, 0.0, -60.0), key(6.0, {0, 0.8, 1.5}, 0.0, -60.0)};
    suite.push_back(std::move(s));
  }
  {
    Scenario s;
    s.name = "plain_floor_from_above";
    s.description =
        "camera 0.8 m high pitched -60 deg moves at 0.25 m/s over an empty low-contrast floor";
    add_floor(s.scene, speckle(floor_gray, 0.1, 0.15, seed + 6));
    s.path = {key(0.0, {0, 0.8, 0.0}, 0.0, -60.0), key(6.0, {0, 0.8, 1.5}, 0.0, -60.0)};
    suite.push_back(std::move(s));
  }
  {
    Scenario s;
    s.name = "free_corridor";
    s.description = "level camera walks at 0.8 m/s down a free 2 m wide corridor with brick walls";
    add_floor(s.scene, tiles());
    add_wall_x(s.scene, -1.0, -1.0, 30.0, 2.5, bricks(seed + 7));
    add_wall_x(s.scene, 1.0, -1.0, 30.0, 2.5, bricks(seed + 8));
    add_wall_z(s.scene, 30.0, 1.0, 2.5, blobs(0.5, seed + 9));
    s.scene.quads.push_back(
        Quad{{-1, 2.5, -1}, {2, 0, 0}, {0, 0, 31}, plain({225, 225, 225}), false});
    s.path = {key(0.0, {0, 1.2, 0.0}), key(6.0, {0, 1.2, 4.8})};
    suite.push_back(std::move(s));
  }
  {
    Scenario s;
    s.name = "sideways_pan";
    s.description = "level camera slides sideways at 0.5 m/s past a colourful wall 2.5 m away";
    add_floor(s.scene, speckle({90, 120, 150}, 0.15, 0.5, seed + 10));
    add_wall_z(s.scene, 2.5, 6.0, 3.0, blobs(0.35, seed + 11));
    add_box(s.scene, {-0.3, 0.0, 1.9}, {0.3, 0.7, 2.2}, bricks(seed + 12));
    s.path = {key(0.0, {-1.5, 1.0, 0.0}), key(6.0, {1.5, 1.0, 0.0})};
    suite.push_back(std::move(s));
  }
  {
    Scenario s;
    s.name = "mixed_tour";
    s.description =
        "stochastic tour: colourful box, turn to a plain wall, look down at an object on the floor";
    s.frames = 150;
    add_floor(s.scene, floor_poster(seed + 13));
    add_box(s.scene, {-0.6, 0.0, 4.0}, {0.6, 1.4, 4.6}, blobs(0.3, seed + 14));
    add_wall_x(s.scene, 4.0, -2.0, 10.0, 3.0, plain(wall_white));
    add_box(s.scene, {2.85, 0.0, 1.5}, {3.15, 0.3, 1.8}, blobs(0.12, seed + 15));
    s.path = {key(0.0, {0, 1.0, 0.0}),
              key(3.0, {0, 1.0, 2.8}),
              key(3.6, {0, 1.0, 2.8}),
              key(4.6, {0, 1.0, 2.8}, 90.0),
              key(7.6, {3.0, 1.0, 2.8}, 90.0),
              key(8.4, {3.0, 1.0, 2.8}, 180.0, -60.0),
              key(10.0, {3.0, 1.0, 1.9}, 180.0, -60.0)};
    suite.push_back(std::move(s));
  }
  return suite;
}

}  // namespace monocle::scene
