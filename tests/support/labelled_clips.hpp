// Tiny labelled clips for end-to-end evaluation tests: gray videos whose
// frames are dark or bright (the test agent answers "obstacle" on dark
// frames) and labels.csv files the test controls.
#ifndef MONOCLE_TESTS_LABELLED_CLIPS_HPP
#define MONOCLE_TESTS_LABELLED_CLIPS_HPP

#include <filesystem>
#include <functional>

namespace monocle::test {

inline constexpr int kLabelledClipFrames = 20;

// An MJPG video of kLabelledClipFrames 64x48 frames, 10 fps: frame i is dark
// (gray 30) when dark(i), else bright (gray 200).
void write_dark_bright_video(const std::filesystem::path& file,
                             const std::function<bool(int)>& dark);

// labels.csv with obstacle(i) (0 or 1) for every frame, no distance or TTC.
void write_obstacle_labels(const std::filesystem::path& file,
                           const std::function<int(int)>& obstacle);

}  // namespace monocle::test

#endif
