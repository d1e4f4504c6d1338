// Reads a shared reference clip (frames/NNNN.png + labels.csv) for the
// optical_flow tests; the tests skip when the shared data is absent.
#ifndef MONOCLE_TESTS_AGENTS_OPTICAL_FLOW_CLIP_READER_HPP
#define MONOCLE_TESTS_AGENTS_OPTICAL_FLOW_CLIP_READER_HPP

#include <flow_scenes.hpp>

#include <opencv2/imgcodecs.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace monocle::test {

inline std::filesystem::path shared_clip(const char* name) {
  return std::filesystem::path(MONOCLE_SHARED_DATA_DIR) / name;
}

// ttc_s per frame from labels.csv (frame,obstacle,distance_m,ttc_s); NaN
// where unknown, infinity for "inf".
inline std::vector<double> read_ttc_labels(const std::filesystem::path& clip) {
  std::vector<double> ttcs;
  std::ifstream file(clip / "labels.csv");
  std::string line;
  std::getline(file, line);  // header
  while (std::getline(file, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();  // CRLF files
    std::vector<std::string> fields;
    std::stringstream row(line);
    for (std::string field; std::getline(row, field, ',');) fields.push_back(field);
    // A trailing empty field is not returned by getline: treat it as unknown.
    const std::string ttc = fields.size() > 3 ? fields[3] : std::string();
    if (ttc.empty()) {
      ttcs.push_back(std::numeric_limits<double>::quiet_NaN());
    } else if (ttc == "inf") {
      ttcs.push_back(std::numeric_limits<double>::infinity());
    } else {
      ttcs.push_back(std::stod(ttc));
    }
  }
  return ttcs;
}

// Frames as gray images with timestamps at `fps`; true TTC from the labels.
inline std::vector<SceneFrame> read_clip(const std::filesystem::path& clip, double fps) {
  const std::vector<double> ttcs = read_ttc_labels(clip);
  std::vector<SceneFrame> frames;
  for (std::size_t k = 0;; ++k) {
    char name[16];
    std::snprintf(name, sizeof(name), "%04zu.png", k);
    const std::filesystem::path path = clip / "frames" / name;
    if (!std::filesystem::exists(path)) break;
    SceneFrame frame;
    frame.image = cv::imread(path.string(), cv::IMREAD_GRAYSCALE);
    frame.timestamp_s = static_cast<double>(k) / fps;
    frame.true_ttc_s = k < ttcs.size() ? ttcs[k] : std::numeric_limits<double>::quiet_NaN();
    frames.push_back(frame);
  }
  return frames;
}

}  // namespace monocle::test

#endif
