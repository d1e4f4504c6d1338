// {{name}}: a monocle agent. A starting point: the detector below is small but
// real, so the project builds, tests and runs from the first minute; replace
// its cue with yours and keep the shape (a cheap confidence check apart from
// the full estimate, confidence as a probability, parameters declared).
//
// The cue: the strip of image just above the bottom edge is taken as the
// floor just ahead. Scanning the central columns upward, the first rows whose
// gray level is unlike that floor are where something stands on it. With the
// frame's camera (the ontology's `camera` section) that row is a distance
// along the floor, judged by the host's danger rule; without one, the agent
// calls an obstacle when the row is in the lower part of the image.
#ifndef {{NAME}}_AGENT_HPP
#define {{NAME}}_AGENT_HPP

#include <monocle/sdk/agent_plugin.hpp>

#include <opencv2/core.hpp>

#include <optional>

namespace {{name}} {

// What the plugin tells the host: its id, version and declared parameters.
// The calibration (monocle calibrate-confidence) is keyed on id and version:
// bump the version whenever what the confidence means changes.
extern const monocle_agent_descriptor kDescriptor;

// The floor strip and the first row above it that does not look like it.
struct FloorScan {
  double floor_mean = 0.0;         // gray level of the floor strip
  double floor_sigma = 0.0;        // its spread, at least 1 gray level
  double floor_quality = 0.0;      // 0..1: how plain the strip is, i.e. how usable as a model
  std::optional<int> contact_row;  // first unlike-floor row from the bottom, if any
};

class {{ClassName}} final : public monocle::sdk::Agent {
 public:
  {{ClassName}}(const monocle::sdk::Host& host, const monocle::sdk::Params& params);

  // Cheap, every frame: how likely the answer would be right on this scene.
  float evaluate_confidence(const monocle_frame& frame) override;
  // On the frames the scheduler picks: the answer, its confidence, a distance
  // when the camera is known.
  void process(const monocle_frame& frame, monocle::sdk::Result& result) override;

 private:
  [[nodiscard]] FloorScan scan(const cv::Mat& gray) const;

  monocle::sdk::Host host_;
  double floor_rows_share_;
  double unlike_sigmas_;
  double near_share_;
};

}  // namespace {{name}}

#endif
