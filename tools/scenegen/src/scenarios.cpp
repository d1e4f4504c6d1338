#include "monocle/scenegen/scenarios.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>

namespace monocle::scene {
namespace {

// Deterministic draws for one scenario and seed (splitmix64 over the
// scenario's name and the seed), so adding a scenario changes no other one.
class Draw {
 public:
  Draw(const std::string& name, uint32_t seed) {
    uint64_t h = 0xCBF29CE484222325ULL;  // FNV-1a of the name
    for (const char c : name) {
      h ^= static_cast<uint8_t>(c);
      h *= 0x100000001B3ULL;
    }
    state_ = h ^ (static_cast<uint64_t>(seed) * 0x9E3779B97F4A7C15ULL);
  }

  double uniform(double low, double high) { return low + (high - low) * next01(); }

  // A draw rounded to `step` (camera heights to the centimetre, so what the
  // sidecar states is what was rendered).
  double rounded(double low, double high, double step) {
    return std::clamp(std::round(uniform(low, high) / step) * step, low, high);
  }

  bool chance(double p) { return next01() < p; }

  uint32_t texture_seed() { return static_cast<uint32_t>(next() >> 32); }

 private:
  uint64_t next() {
    uint64_t z = (state_ += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }
  double next01() { return static_cast<double>(next() >> 11) * (1.0 / 9007199254740992.0); }

  uint64_t state_ = 0;
};

Texture plain(const Vec3& colour) {
  Texture t;
  t.pattern = Pattern::plain;
  t.a = colour;
  return t;
}

Texture speckle(const Vec3& colour, double scale, double contrast, uint32_t seed) {
  Texture t;
  t.pattern = Pattern::speckle;
  t.a = colour;
  t.scale = scale;
  t.contrast = contrast;
  t.seed = seed;
  return t;
}

Texture blobs(double scale, uint32_t seed) {
  Texture t;
  t.pattern = Pattern::colour_blobs;
  t.scale = scale;
  t.seed = seed;
  return t;
}

Texture bricks(uint32_t seed) {
  Texture t;
  t.pattern = Pattern::bricks;
  t.a = {70, 90, 170};
  t.b = {190, 195, 200};
  t.scale = 0.12;
  t.contrast = 0.5;
  t.seed = seed;
  return t;
}

Texture tiles() {
  Texture t;
  t.pattern = Pattern::checker;
  t.a = {170, 170, 165};
  t.b = {90, 95, 100};
  t.scale = 0.4;
  return t;
}

// Leaves of a hedge: small, close in tone, veiled towards a bright haze.
Texture leaves(Draw& d, double haze) {
  Texture t;
  t.pattern = Pattern::foliage;
  t.a = {d.uniform(55, 80), d.uniform(120, 150), d.uniform(70, 100)};
  t.b = {235, 240, 240};
  t.scale = d.uniform(0.03, 0.06);
  t.contrast = d.uniform(0.08, 0.18);
  t.haze = haze;
  t.seed = d.texture_seed();
  return t;
}

// Textured floor seen from above, like a poster or patterned carpet.
Texture floor_poster(uint32_t seed) {
  return speckle({120, 135, 150}, 0.05, 0.9, seed);
}

const Vec3 kWallWhite{205, 210, 212};
const Vec3 kFloorGray{140, 145, 150};

void add_floor(Scene& scene, const Texture& texture) {
  scene.quads.push_back(Quad{{-40, 0, -40}, {80, 0, 0}, {0, 0, 80}, texture, true});
}

// A wall across the view at depth z (facing -z), centred on x = 0.
void add_wall_z(Scene& scene, double z, double half_width, double height, const Texture& texture) {
  scene.quads.push_back(
      Quad{{-half_width, 0, z}, {2 * half_width, 0, 0}, {0, height, 0}, texture, false});
}

// A wall across the view at depth z large enough to fill the view of a
// camera `camera_height` high from any nearer point.
void add_far_wall_z(Scene& scene, double z, double camera_height, const Texture& texture) {
  add_wall_z(scene, z, 2.0 + 0.7 * z, camera_height + 1.0 + 0.5 * z, texture);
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

// Level walk along +z from z_from to z_to at `speed`, then `hold_s` at rest.
std::vector<Keyframe> walk(double x, double height, double z_from, double z_to, double speed,
                           double hold_s, double pitch = 0.0) {
  const double moving = std::abs(z_to - z_from) / speed;
  return {key(0.0, {x, height, z_from}, 0.0, pitch), key(moving, {x, height, z_to}, 0.0, pitch),
          key(moving + hold_s, {x, height, z_to}, 0.0, pitch)};
}

// Lighting, sensor and blur of one clip: a slow gain drift on every clip, a
// sudden step (a light switched on or off) and motion blur on about half.
Nuisances draw_nuisances(Draw& d, double duration_s) {
  Nuisances n;
  n.noise_sigma = d.uniform(2.0, 4.0);
  n.exposure_amplitude = d.uniform(0.02, 0.08);
  n.exposure_period_s = d.uniform(3.0, 6.0);
  n.drift_per_s = d.uniform(-0.03, 0.03);
  if (d.chance(0.5)) {
    n.light_step_s = d.uniform(0.3, 0.7) * duration_s;
    n.light_step_gain = d.chance(0.5) ? d.uniform(1.25, 1.5) : d.uniform(0.6, 0.8);
  }
  if (d.chance(0.5)) n.shutter_s = d.uniform(0.03, 0.06);
  return n;
}

std::string lighting_note(const Nuisances& n) {
  std::string note;
  if (n.light_step_s)
    note += fmt::format("; light {} at {:.1f} s", n.light_step_gain > 1.0 ? "on" : "off",
                        *n.light_step_s);
  if (n.shutter_s > 0.0)
    note += fmt::format("; motion blur ({:.0f} ms shutter)", 1e3 * n.shutter_s);
  return note;
}

// Frames, lighting and the drawn values every scenario ends with.
void finish(Scenario& s, Draw& d, double speed) {
  const double duration = s.path.back().t;
  s.frames = std::clamp(static_cast<int>(std::lround(duration * s.fps)), 60, 120);
  s.nuisances = draw_nuisances(d, s.frames / s.fps);
  s.camera_height_m = s.path.front().pose.position[1];
  s.pitch_deg = s.path.front().pose.pitch_deg;
  s.speed_mps = speed;
  s.description += lighting_note(s.nuisances);
}

Scenario begin(const char* name, uint32_t seed, Intent intent) {
  Scenario s;
  s.name = name;
  s.seed = seed;
  s.intent = intent;
  return s;
}

double ttc_of(const Scenario& s) {
  return s.rule.danger_ttc_s.value_or(0.0);
}

Scenario plain_wall_approach(uint32_t seed) {
  Scenario s = begin("plain_wall_approach", seed, Intent::obstacle_at_end);
  Draw d(s.name, seed);
  const double h = d.rounded(0.5, 1.5, 0.01);
  const double v = d.rounded(0.3, 1.5, 0.01);
  const double end = d.uniform(0.35, 0.55);
  const double wall = end + v * d.uniform(4.5, 6.0);
  add_floor(s.scene, speckle(kFloorGray, 0.2, 0.06, d.texture_seed()));
  add_far_wall_z(s.scene, wall, h, plain(kWallWhite * d.uniform(0.9, 1.05)));
  s.path = walk(0.0, h, 0.0, wall - end, v, 0.5);
  s.description = fmt::format(
      "level camera {:.2f} m high walks at {:.2f} m/s towards a plain painted wall ({:.1f} m to "
      "{:.2f} m)",
      h, v, wall, end);
  finish(s, d, v);
  return s;
}

Scenario colourful_obstacle_approach(uint32_t seed) {
  Scenario s = begin("colourful_obstacle_approach", seed, Intent::obstacle_at_end);
  Draw d(s.name, seed);
  const double h = d.rounded(0.5, 1.2, 0.01);
  const double v = d.rounded(0.3, 1.5, 0.01);
  const double half_width = 0.5 * d.uniform(0.8, 1.4);
  const double height = std::max(d.uniform(1.0, 1.6), h + 0.2);
  const double offset = d.uniform(-0.15, 0.15);
  const double stop = d.uniform(0.5, 0.9);
  const double front = stop + v * d.uniform(4.0, 6.0);
  add_floor(s.scene, speckle({90, 120, 150}, 0.15, 0.5, d.texture_seed()));
  add_far_wall_z(s.scene, front + d.uniform(3.0, 5.0), h, bricks(d.texture_seed()));
  add_box(s.scene, {offset - half_width, 0.0, front}, {offset + half_width, height, front + 0.6},
          blobs(0.3, d.texture_seed()));
  s.path = walk(0.0, h, 0.0, front - stop, v, 0.5);
  s.description = fmt::format(
      "level camera {:.2f} m high walks at {:.2f} m/s towards a colourful {:.1f} m wide box in a "
      "brick room, stopping {:.2f} m before it",
      h, v, 2 * half_width, stop);
  finish(s, d, v);
  return s;
}

Scenario floor_object_from_above(uint32_t seed) {
  Scenario s = begin("floor_object_from_above", seed, Intent::mixed);
  Draw d(s.name, seed);
  const double h = d.rounded(0.6, 1.1, 0.01);
  const double pitch = d.rounded(-65.0, -50.0, 0.1);
  const double v = d.rounded(0.2, 0.5, 0.01);
  const double length = v * d.uniform(5.5, 7.0);
  const double down = std::sin(-pitch * std::numbers::pi / 180.0);
  const double ahead = h / std::tan(-pitch * std::numbers::pi / 180.0);
  // The box's top is seen 0.4..0.75 m deep along the optical axis.
  const double top_depth = d.uniform(0.4, std::min(0.75, (h - 0.15) / down));
  const double box_height = h - top_depth * down;
  const double half = 0.5 * d.uniform(0.25, 0.4);
  const double x = d.uniform(-0.05, 0.05);
  const double z = ahead + 0.55 * length;
  add_floor(s.scene, floor_poster(d.texture_seed()));
  add_box(s.scene, {x - half, 0.0, z - half}, {x + half, box_height, z + half},
          blobs(0.12, d.texture_seed()));
  s.path = walk(0.0, h, 0.0, length, v, 0.0, pitch);
  s.description = fmt::format(
      "camera {:.2f} m high pitched {:.1f} deg moves at {:.2f} m/s over a textured floor and a "
      "{:.2f} m high box on it",
      h, pitch, v, box_height);
  finish(s, d, v);
  return s;
}

Scenario plain_floor_from_above(uint32_t seed) {
  Scenario s = begin("plain_floor_from_above", seed, Intent::clear);
  Draw d(s.name, seed);
  const double h = d.rounded(0.5, 1.4, 0.01);
  const double pitch = d.rounded(-70.0, -45.0, 0.1);
  const double v = d.rounded(0.2, 0.8, 0.01);
  const double length = v * d.uniform(5.0, 7.0);
  add_floor(s.scene,
            speckle(kFloorGray, d.uniform(0.05, 0.15), d.uniform(0.08, 0.2), d.texture_seed()));
  s.path = walk(0.0, h, 0.0, length, v, 0.0, pitch);
  s.description = fmt::format(
      "camera {:.2f} m high pitched {:.1f} deg moves at {:.2f} m/s over an empty low-contrast "
      "floor",
      h, pitch, v);
  finish(s, d, v);
  return s;
}

// A corridor of half-width `half` along +z (walls, far end, ceiling).
void add_corridor(Scene& scene, double half, double ceiling, const Texture& left,
                  const Texture& right, const Texture& end, const Texture& top) {
  add_wall_x(scene, -half, -1.0, 30.0, ceiling, left);
  add_wall_x(scene, half, -1.0, 30.0, ceiling, right);
  add_wall_z(scene, 30.0, half, ceiling, end);
  scene.quads.push_back(Quad{{-half, ceiling, -1}, {2 * half, 0, 0}, {0, 0, 31}, top, false});
}

Scenario free_corridor(uint32_t seed) {
  Scenario s = begin("free_corridor", seed, Intent::clear);
  Draw d(s.name, seed);
  const double h = d.rounded(0.5, 1.5, 0.01);
  const double v = d.rounded(0.3, 1.2, 0.01);
  const double half = d.uniform(1.0, 1.5);
  const double ceiling = d.uniform(2.4, 2.8);
  const double x = d.uniform(-0.1, 0.1);
  add_floor(s.scene, tiles());
  add_corridor(s.scene, half, ceiling, bricks(d.texture_seed()), bricks(d.texture_seed()),
               blobs(0.5, d.texture_seed()), plain({225, 225, 225}));
  s.path = walk(x, h, 0.0, v * d.uniform(5.0, 7.0), v, 0.0);
  s.description = fmt::format(
      "level camera {:.2f} m high walks at {:.2f} m/s down a free {:.1f} m wide corridor with "
      "brick walls",
      h, v, 2 * half);
  finish(s, d, v);
  return s;
}

Scenario sideways_pan(uint32_t seed) {
  Scenario s = begin("sideways_pan", seed, Intent::clear);
  Draw d(s.name, seed);
  const double h = d.rounded(0.5, 1.4, 0.01);
  const double v = d.rounded(0.3, 1.0, 0.01);
  const double wall = d.uniform(2.0, 3.5);
  const double box = wall - d.uniform(0.4, 0.6);
  const double length = v * d.uniform(5.0, 7.0);
  add_floor(s.scene, speckle({90, 120, 150}, 0.15, 0.5, d.texture_seed()));
  add_wall_z(s.scene, wall, 6.0 + 0.5 * length, 3.0, blobs(0.35, d.texture_seed()));
  add_box(s.scene, {-0.3, 0.0, box}, {0.3, 0.7, box + 0.3}, bricks(d.texture_seed()));
  const double moving = length / v;
  s.path = {key(0.0, {-0.5 * length, h, 0.0}), key(moving, {0.5 * length, h, 0.0})};
  s.description = fmt::format(
      "level camera {:.2f} m high slides sideways at {:.2f} m/s past a colourful wall {:.1f} m "
      "away",
      h, v, wall);
  finish(s, d, v);
  return s;
}

Scenario mixed_tour(uint32_t seed) {
  Scenario s = begin("mixed_tour", seed, Intent::mixed);
  Draw d(s.name, seed);
  const double h = d.rounded(0.8, 1.1, 0.01);
  const double v = d.rounded(1.1, 1.5, 0.01);
  const double approach = d.uniform(2.0, 2.6);
  const double gap = d.uniform(1.1, 1.4);
  const double across = d.uniform(2.0, 2.6);
  const double wall_gap = d.uniform(0.8, 1.1);
  const double ahead = h / std::tan(std::numbers::pi / 3.0);
  add_floor(s.scene, floor_poster(d.texture_seed()));
  add_box(s.scene, {-0.6, 0.0, approach + gap}, {0.6, 1.4, approach + gap + 0.6},
          blobs(0.3, d.texture_seed()));
  add_wall_x(s.scene, across + wall_gap, -2.0, 10.0, 3.0, plain(kWallWhite));
  const double box_z = approach - 0.45 - ahead;
  add_box(s.scene, {across - 0.15, 0.0, box_z - 0.15}, {across + 0.15, 0.3, box_z + 0.15},
          blobs(0.12, d.texture_seed()));
  const double t1 = approach / v;
  const double t2 = t1 + 0.3;
  const double t3 = t2 + 0.8;
  const double t4 = t3 + across / v;
  const double t5 = t4 + 0.8;
  const double t6 = t5 + 1.2;
  s.path = {key(0.0, {0, h, 0.0}),
            key(t1, {0, h, approach}),
            key(t2, {0, h, approach}),
            key(t3, {0, h, approach}, 90.0),
            key(t4, {across, h, approach}, 90.0),
            key(t5, {across, h, approach}, 180.0, -60.0),
            key(t6, {across, h, approach - 0.9}, 180.0, -60.0)};
  s.description = fmt::format(
      "tour at {:.2f} m/s, camera {:.2f} m high: colourful box, turn to a plain wall, look down at "
      "an object on the floor",
      v, h);
  finish(s, d, v);
  return s;
}

Scenario far_wall_stop(uint32_t seed) {
  Scenario s = begin("far_wall_stop", seed, Intent::clear);
  Draw d(s.name, seed);
  const double h = d.rounded(0.3, 1.5, 0.01);
  const double v = d.rounded(0.4, 1.5, 0.01);
  // Stops well before: never nearer than the danger distance, and never
  // closing fast enough for the TTC rule.
  const double stop = std::max(d.uniform(2.5, 4.0), 1.3 * ttc_of(s) * v + 0.3);
  const double wall = stop + v * d.uniform(3.5, 5.0);
  add_floor(s.scene, speckle(kFloorGray, 0.2, 0.08, d.texture_seed()));
  add_far_wall_z(s.scene, wall, h, plain(kWallWhite * d.uniform(0.85, 1.05)));
  s.path = walk(0.0, h, 0.0, wall - stop, v, d.uniform(1.5, 2.5));
  s.description = fmt::format(
      "level camera {:.2f} m high walks at {:.2f} m/s towards a plain wall {:.1f} m away and stops "
      "{:.1f} m before it",
      h, v, wall, stop);
  finish(s, d, v);
  return s;
}

Scenario far_wall_approach_near(uint32_t seed) {
  Scenario s = begin("far_wall_approach_near", seed, Intent::obstacle_at_end);
  Draw d(s.name, seed);
  const double h = d.rounded(0.3, 1.5, 0.01);
  const double v = d.rounded(0.9, 2.0, 0.01);
  const double end = d.uniform(0.4, 0.7);
  const double wall = end + v * d.uniform(4.5, 5.5);
  add_floor(s.scene, speckle(kFloorGray, 0.2, 0.08, d.texture_seed()));
  add_far_wall_z(s.scene, wall, h, plain(kWallWhite * d.uniform(0.85, 1.05)));
  s.path = walk(0.0, h, 0.0, wall - end, v, d.uniform(1.0, 2.0));
  s.description = fmt::format(
      "level camera {:.2f} m high walks at {:.2f} m/s from {:.1f} m to {:.2f} m before a plain "
      "wall and stays there",
      h, v, wall, end);
  finish(s, d, v);
  return s;
}

Scenario plain_corridor(uint32_t seed) {
  Scenario s = begin("plain_corridor", seed, Intent::clear);
  Draw d(s.name, seed);
  const double h = d.rounded(0.3, 1.5, 0.01);
  const double v = d.rounded(0.3, 1.2, 0.01);
  const double half = d.uniform(0.9, 1.6);
  const double ceiling = d.uniform(2.4, 2.8);
  const Vec3 paint = kWallWhite * d.uniform(0.8, 1.05);
  add_floor(s.scene, speckle(kFloorGray, 0.1, d.uniform(0.05, 0.12), d.texture_seed()));
  add_corridor(s.scene, half, ceiling, plain(paint), plain(paint * 0.97), plain(paint * 0.93),
               plain({225, 225, 225}));
  s.path = walk(0.0, h, 0.0, v * d.uniform(5.0, 7.0), v, 0.0);
  s.description = fmt::format(
      "level camera {:.2f} m high walks at {:.2f} m/s down a free {:.1f} m wide corridor with "
      "plain walls",
      h, v, 2 * half);
  finish(s, d, v);
  return s;
}

Scenario floor_object_level(uint32_t seed) {
  Scenario s = begin("floor_object_level", seed, Intent::obstacle_at_end);
  Draw d(s.name, seed);
  const double h = d.rounded(0.3, 0.5, 0.01);
  const double v = d.rounded(0.3, 1.2, 0.01);
  const double height = h + d.uniform(0.05, 0.3);  // up to the camera and a little above
  const double half = 0.5 * d.uniform(0.4, 0.7);
  const double x = d.uniform(-0.1, 0.1);
  const double stop = d.uniform(0.35, 0.6);
  const double front = stop + v * d.uniform(4.0, 6.0);
  add_floor(s.scene, floor_poster(d.texture_seed()));
  add_far_wall_z(s.scene, front + d.uniform(4.0, 8.0), h, bricks(d.texture_seed()));
  const int kind = static_cast<int>(d.uniform(0.0, 3.0));
  const Texture texture = kind == 0   ? blobs(0.15, d.texture_seed())
                          : kind == 1 ? bricks(d.texture_seed())
                                      : speckle({80, 110, 160}, 0.05, 0.6, d.texture_seed());
  add_box(s.scene, {x - half, 0.0, front}, {x + half, height, front + 0.4}, texture);
  s.path = walk(0.0, h, 0.0, front - stop, v, 0.7);
  s.description = fmt::format(
      "level camera (pitch 0) {:.2f} m high walks at {:.2f} m/s up to a {:.2f} m high object on "
      "the floor, stopping {:.2f} m before it",
      h, v, height, stop);
  finish(s, d, v);
  return s;
}

// Cruise, then brake so that the time to contact never falls below tau
// (exponential approach of the stopping point), then stop and rest.
Scenario obstacle_approach_stop(uint32_t seed) {
  Scenario s = begin("obstacle_approach_stop", seed, Intent::clear);
  Draw d(s.name, seed);
  const double h = d.rounded(0.4, 1.3, 0.01);
  const double v = d.rounded(0.3, 1.2, 0.01);
  const double half_width = 0.5 * d.uniform(0.8, 1.4);
  const double height = std::max(d.uniform(1.0, 1.6), h + 0.3);
  const double stop = d.uniform(1.3, 1.8);
  const double tau = 1.3 * std::max(ttc_of(s), 2.0);
  const double cruise_s = 1.5;
  const double brake_s = 4.0;
  const double rest_s = 1.5;
  const double front = stop + tau * v + cruise_s * v;
  const double target = front - stop;  // never reached: braking ends short of it
  add_floor(s.scene, speckle({90, 120, 150}, 0.15, 0.5, d.texture_seed()));
  add_far_wall_z(s.scene, front + d.uniform(3.0, 5.0), h, bricks(d.texture_seed()));
  add_box(s.scene, {-half_width, 0.0, front}, {half_width, height, front + 0.6},
          blobs(0.3, d.texture_seed()));
  s.path.push_back(key(0.0, {0, h, 0.0}));
  for (double t = 0.0; t <= brake_s + 1e-9; t += 0.1)
    s.path.push_back(key(cruise_s + t, {0, h, target - tau * v * std::exp(-t / tau)}));
  const Vec3 rest = s.path.back().pose.position;
  s.path.push_back(key(cruise_s + brake_s + rest_s, rest));
  s.description = fmt::format(
      "level camera {:.2f} m high walks at {:.2f} m/s towards a colourful box, brakes and rests "
      "{:.2f} m before it: near but not closing",
      h, v, front - rest[2]);
  finish(s, d, v);
  return s;
}

Scenario foliage_clear(uint32_t seed) {
  Scenario s = begin("foliage_clear", seed, Intent::clear);
  Draw d(s.name, seed);
  const double h = d.rounded(0.4, 1.5, 0.01);
  const double v = d.rounded(0.3, 1.2, 0.01);
  const double half = d.uniform(1.2, 2.0);
  const double hedge = d.uniform(1.5, 2.5);
  const double haze = d.uniform(0.2, 0.45);
  add_floor(s.scene, speckle({70, 115, 105}, 0.08, 0.25, d.texture_seed()));
  add_wall_x(s.scene, -half, -1.0, 30.0, hedge, leaves(d, haze));
  add_wall_x(s.scene, half, -1.0, 30.0, hedge, leaves(d, haze));
  add_wall_z(s.scene, d.uniform(18.0, 28.0), 20.0, 6.0, leaves(d, std::min(0.8, haze + 0.3)));
  s.path = walk(0.0, h, 0.0, v * d.uniform(5.0, 7.0), v, 0.0);
  s.description = fmt::format(
      "level camera {:.2f} m high walks at {:.2f} m/s along a free {:.1f} m wide path between "
      "hazy hedges",
      h, v, 2 * half);
  finish(s, d, v);
  return s;
}

Scenario foliage_near(uint32_t seed) {
  Scenario s = begin("foliage_near", seed, Intent::obstacle_at_end);
  Draw d(s.name, seed);
  const double h = d.rounded(0.3, 1.5, 0.01);
  const double v = d.rounded(0.3, 1.2, 0.01);
  const double end = d.uniform(0.4, 0.7);
  const double hedge = end + v * d.uniform(4.0, 6.0);
  const double haze = d.uniform(0.2, 0.5);
  add_floor(s.scene, speckle({70, 115, 105}, 0.08, 0.25, d.texture_seed()));
  add_wall_z(s.scene, hedge, 2.0 + 0.7 * hedge, std::max(d.uniform(1.6, 2.5), h + 0.4),
             leaves(d, haze));
  s.path = walk(0.0, h, 0.0, hedge - end, v, 1.0);
  s.description = fmt::format(
      "level camera {:.2f} m high walks at {:.2f} m/s into a hazy, over-exposed hedge ({:.1f} m to "
      "{:.2f} m)",
      h, v, hedge, end);
  finish(s, d, v);
  s.nuisances.exposure_amplitude += 0.05;
  return s;
}

Scenario low_contrast_approach(uint32_t seed) {
  Scenario s = begin("low_contrast_approach", seed, Intent::obstacle_at_end);
  Draw d(s.name, seed);
  const double h = d.rounded(0.4, 1.5, 0.01);
  const double v = d.rounded(0.3, 1.5, 0.01);
  const double end = d.uniform(0.4, 0.7);
  const double front = end + v * d.uniform(4.5, 6.0);
  const double half_width = 0.5 * d.uniform(1.6, 2.5);
  const Vec3 tone{d.uniform(150, 170), d.uniform(160, 175), d.uniform(165, 185)};
  add_floor(s.scene, speckle(tone * 0.85, 0.1, d.uniform(0.05, 0.1), d.texture_seed()));
  add_far_wall_z(s.scene, front + 3.0, h,
                 speckle(tone * 1.05, 0.2, d.uniform(0.03, 0.06), d.texture_seed()));
  add_box(s.scene, {-half_width, 0.0, front}, {half_width, h + d.uniform(0.8, 1.2), front + 0.3},
          speckle(tone, d.uniform(0.02, 0.06), d.uniform(0.03, 0.08), d.texture_seed()));
  s.path = walk(0.0, h, 0.0, front - end, v, 0.5);
  s.description = fmt::format(
      "level camera {:.2f} m high walks at {:.2f} m/s up to a low-contrast plastered block in a "
      "room of the same tone ({:.1f} m to {:.2f} m)",
      h, v, front, end);
  finish(s, d, v);
  return s;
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

std::string clip_name(const Scenario& scenario) {
  return fmt::format("{}-s{}", scenario.name, scenario.seed);
}

std::vector<Scenario> standard_scenarios(uint32_t seed) {
  const std::vector<std::function<Scenario(uint32_t)>> makers = {plain_wall_approach,
                                                                 colourful_obstacle_approach,
                                                                 floor_object_from_above,
                                                                 plain_floor_from_above,
                                                                 free_corridor,
                                                                 sideways_pan,
                                                                 mixed_tour,
                                                                 far_wall_stop,
                                                                 far_wall_approach_near,
                                                                 plain_corridor,
                                                                 floor_object_level,
                                                                 obstacle_approach_stop,
                                                                 foliage_clear,
                                                                 foliage_near,
                                                                 low_contrast_approach};
  std::vector<Scenario> suite;
  suite.reserve(makers.size());
  for (const auto& make : makers) suite.push_back(make(seed));
  return suite;
}

std::vector<Scenario> standard_suite(const std::vector<uint32_t>& seeds) {
  std::vector<Scenario> suite;
  for (const uint32_t seed : seeds) {
    std::vector<Scenario> one = standard_scenarios(seed);
    suite.insert(suite.end(), std::make_move_iterator(one.begin()),
                 std::make_move_iterator(one.end()));
  }
  return suite;
}

std::vector<uint32_t> default_seeds() {
  return {1, 2, 3, 4};
}

SeedSplit split_seeds(const std::vector<uint32_t>& seeds) {
  const size_t tune = (seeds.size() + 1) / 2;
  return SeedSplit{{seeds.begin(), seeds.begin() + static_cast<std::ptrdiff_t>(tune)},
                   {seeds.begin() + static_cast<std::ptrdiff_t>(tune), seeds.end()}};
}

}  // namespace monocle::scene
