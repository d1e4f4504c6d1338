// Frames for agents in child processes, through shared memory: the host
// copies each frame's pixels once into a slot (a memfd it maps read-write),
// and every runner maps that slot read-only and reads them in place, so an
// extra agent costs no copy. The slot's descriptor is passed to a runner
// (SCM_RIGHTS) the first time it needs that slot, as a read-only reopening,
// so a plugin cannot scribble over what the other agents see.
#ifndef MONOCLE_ISOLATION_SHARED_FRAMES_HPP
#define MONOCLE_ISOLATION_SHARED_FRAMES_HPP

#include "monocle/isolation/unique_fd.hpp"

#include <monocle/agent_abi.h>

#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <vector>

namespace monocle {

// One image plane inside a slot.
struct PlaneWire {
  uint64_t offset = 0;
  int32_t width = 0;
  int32_t height = 0;
  int32_t stride_bytes = 0;
  int32_t format = 0;
};

// A frame as it crosses the channel: where its planes are, and its pointer-
// free members by value (the camera and danger structs copied).
struct FrameWire {
  uint32_t slot = 0;
  uint32_t generation = 0;  // changes when the slot gets a new, larger memfd
  uint64_t slot_bytes = 0;
  uint64_t sequence = 0;
  double timestamp_s = 0.0;
  PlaneWire image;
  PlaneWire gray;
  uint32_t frame_struct_size = 0;  // the host frame's struct_size
  int32_t orientation_known = 0;
  float pitch_deg = 0.0F;
  float roll_deg = 0.0F;
  int32_t has_camera = 0;
  int32_t has_danger = 0;
  monocle_camera camera{};
  monocle_danger danger{};
  double speed_mps = 0.0;
  int32_t speed_known = 0;
  int32_t small_factor = 0;  // revision 4's small gray image, when the host derived one
  PlaneWire small_gray;
};

// A mapping of shared memory, unmapped when its owner goes.
class SharedMapping {
 public:
  SharedMapping() noexcept = default;
  // Maps `bytes` of `fd`; read-only unless `writable`. Throws std::system_error.
  SharedMapping(int fd, std::size_t bytes, bool writable);
  SharedMapping(const SharedMapping&) = delete;
  SharedMapping& operator=(const SharedMapping&) = delete;
  SharedMapping(SharedMapping&& other) noexcept;
  SharedMapping& operator=(SharedMapping&& other) noexcept;
  ~SharedMapping();
  [[nodiscard]] uint8_t* data() const noexcept { return static_cast<uint8_t*>(address_); }
  [[nodiscard]] std::size_t size() const noexcept { return bytes_; }

 private:
  void* address_ = nullptr;
  std::size_t bytes_ = 0;
};

class FrameArena;

// [the calling agent's strand] One agent's hold on a published frame, for
// the duration of one call: the slot is not reused while a lease is alive.
class FrameLease {
 public:
  FrameLease(std::shared_ptr<FrameArena> arena, std::size_t slot, FrameWire wire, int read_fd);
  FrameLease(const FrameLease&) = delete;
  FrameLease& operator=(const FrameLease&) = delete;
  FrameLease(FrameLease&&) = delete;
  FrameLease& operator=(FrameLease&&) = delete;
  ~FrameLease();
  [[nodiscard]] const FrameWire& wire() const noexcept { return wire_; }
  // The slot's read-only descriptor, owned by the arena (valid while leased).
  [[nodiscard]] int read_fd() const noexcept { return read_fd_; }

 private:
  std::shared_ptr<FrameArena> arena_;
  std::size_t slot_;
  FrameWire wire_;
  int read_fd_;
};

// The host's frame slots, shared by every out-of-process agent of the
// process. [any thread] publish() is serialised by a mutex.
class FrameArena : public std::enable_shared_from_this<FrameArena> {
 public:
  // The process-wide arena, made on first use and freed with its last user.
  static std::shared_ptr<FrameArena> shared();

  // Copies `frame`'s planes into a slot, unless a slot already holds this
  // frame (same sequence, timestamp and size: the second and later agents of
  // a frame find it there). Throws std::system_error when memory runs out.
  std::unique_ptr<FrameLease> publish(const monocle_frame& frame);

  // [FrameLease] Gives a slot back.
  void release(std::size_t slot) noexcept;

 private:
  struct Slot {
    UniqueFd memfd;    // read-write, the host's
    UniqueFd read_fd;  // read-only reopening, what runners get
    SharedMapping mapping;
    uint32_t generation = 0;
    int users = 0;
    uint64_t last_use = 0;
    bool holds_frame = false;
    uint64_t sequence = 0;
    double timestamp_s = 0.0;
    int32_t width = 0;
    int32_t height = 0;
    FrameWire wire;
  };
  std::mutex mutex_;
  std::vector<Slot> slots_;
  uint64_t uses_ = 0;
  uint32_t generations_ = 0;
};

// [the runner's main thread] The runner's read-only mappings of the host's
// slots, kept until the slot's generation changes.
class SlotMappings {
 public:
  // The frame `wire` describes, its pointers into the mapped slot; maps the
  // slot first from `fd` when this generation is new. Throws WireError-like
  // std::runtime_error when the slot is unknown and no fd came, or the
  // planes do not fit in the slot.
  monocle_frame frame_of(const FrameWire& wire, UniqueFd fd);

 private:
  struct Mapped {
    uint32_t generation = 0;
    SharedMapping mapping;
  };
  std::map<uint32_t, Mapped> slots_;
  monocle_camera camera_{};
  monocle_danger danger_{};
};

}  // namespace monocle

#endif
