// Teacher labels from the message space. After each frame the host
// broadcasts, for every agent whose estimation ran, an "obstacle" message
// (value: its confidence) and, when its answer has a finite distance, a
// "distance" message (value: metres), both with the frame's sequence. A
// label is the pair from one teacher and one frame, accepted when the
// teacher is one of ours and was confident enough.
#ifndef MONOCLE_APPEARANCE_DISTANCE_TEACHER_INBOX_HPP
#define MONOCLE_APPEARANCE_DISTANCE_TEACHER_INBOX_HPP

#include <monocle/agent_abi.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace monocle::agents::appearance_distance {

struct TeacherLabel {
  std::string teacher;
  uint64_t frame = 0;
  double distance_m = 0.0;
  double confidence = 0.0;
};

class TeacherInbox {
 public:
  // `teachers` empty: every sender but `self_id` and the host.
  TeacherInbox(std::string self_id, std::vector<std::string> teachers, double min_confidence,
               double max_distance_m);

  // Takes one delivered message; ignores what is not a teacher's half label.
  void take(const monocle_message& message);
  // The accepted labels of frames before `frame`, the most confident one
  // per frame (teachers that disagree would teach the same look two
  // distances), oldest first; forgets every half label of those frames.
  [[nodiscard]] std::vector<TeacherLabel> labels_before(uint64_t frame);

 private:
  struct Half {
    std::string teacher;
    uint64_t frame = 0;
    std::optional<double> distance_m;
    std::optional<double> confidence;
  };
  [[nodiscard]] bool is_teacher(const std::string& sender) const;

  std::string self_id_;
  std::vector<std::string> teachers_;
  double min_confidence_;
  double max_distance_m_;
  std::vector<Half> pending_;
};

}  // namespace monocle::agents::appearance_distance

#endif
