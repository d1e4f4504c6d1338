#include "monocle/isolation/shared_frames.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>
#include <system_error>

namespace monocle {
namespace {

constexpr std::size_t kPlaneAlignment = 64;

std::size_t align_up(std::size_t bytes) {
  return (bytes + kPlaneAlignment - 1) / kPlaneAlignment * kPlaneAlignment;
}

int bytes_per_pixel(int32_t format) {
  return format == MONOCLE_PIXEL_BGR8 ? 3 : 1;
}

std::size_t packed_bytes(const monocle_image_view& view) {
  if (view.data == nullptr) return 0;
  return static_cast<std::size_t>(view.width) * bytes_per_pixel(view.format) *
         static_cast<std::size_t>(view.height);
}

// Copies `view` row by row (its stride may be padded) to `target`, packed.
PlaneWire copy_plane(const monocle_image_view& view, uint8_t* base, std::size_t offset) {
  PlaneWire plane;
  if (view.data == nullptr) return plane;
  const std::size_t row = static_cast<std::size_t>(view.width) * bytes_per_pixel(view.format);
  for (int32_t y = 0; y < view.height; ++y) {
    std::memcpy(base + offset + row * static_cast<std::size_t>(y),
                view.data + static_cast<std::ptrdiff_t>(view.stride_bytes) * y, row);
  }
  plane.offset = offset;
  plane.width = view.width;
  plane.height = view.height;
  plane.stride_bytes = static_cast<int32_t>(row);
  plane.format = view.format;
  return plane;
}

monocle_image_view view_of(const PlaneWire& plane, const SharedMapping& mapping) {
  monocle_image_view view{};
  if (plane.width <= 0 || plane.height <= 0) return view;
  const std::size_t end = plane.offset + static_cast<std::size_t>(plane.stride_bytes) *
                                             static_cast<std::size_t>(plane.height);
  if (plane.stride_bytes < plane.width * bytes_per_pixel(plane.format) || end > mapping.size()) {
    throw std::runtime_error("frame plane does not fit in its shared slot");
  }
  view.data = mapping.data() + plane.offset;
  view.width = plane.width;
  view.height = plane.height;
  view.stride_bytes = plane.stride_bytes;
  view.format = plane.format;
  return view;
}

[[noreturn]] void throw_errno(const char* what) {
  throw std::system_error(errno, std::generic_category(), what);
}

}  // namespace

SharedMapping::SharedMapping(int fd, std::size_t bytes, bool writable)
    : address_(
          ::mmap(nullptr, bytes, writable ? PROT_READ | PROT_WRITE : PROT_READ, MAP_SHARED, fd, 0)),
      bytes_(bytes) {
  if (address_ == MAP_FAILED) {
    address_ = nullptr;
    throw_errno("mmap of a frame slot");
  }
}

SharedMapping::SharedMapping(SharedMapping&& other) noexcept
    : address_(std::exchange(other.address_, nullptr)), bytes_(std::exchange(other.bytes_, 0)) {}

SharedMapping& SharedMapping::operator=(SharedMapping&& other) noexcept {
  if (this != &other) {
    if (address_ != nullptr) ::munmap(address_, bytes_);
    address_ = std::exchange(other.address_, nullptr);
    bytes_ = std::exchange(other.bytes_, 0);
  }
  return *this;
}

SharedMapping::~SharedMapping() {
  if (address_ != nullptr) ::munmap(address_, bytes_);
}

FrameLease::FrameLease(std::shared_ptr<FrameArena> arena, std::size_t slot, FrameWire wire,
                       int read_fd)
    : arena_(std::move(arena)), slot_(slot), wire_(wire), read_fd_(read_fd) {}

FrameLease::~FrameLease() {
  arena_->release(slot_);
}

std::shared_ptr<FrameArena> FrameArena::shared() {
  static std::mutex mutex;
  static std::weak_ptr<FrameArena> current;
  const std::lock_guard lock(mutex);
  std::shared_ptr<FrameArena> arena = current.lock();
  if (!arena) {
    arena = std::make_shared<FrameArena>();
    current = arena;
  }
  return arena;
}

std::unique_ptr<FrameLease> FrameArena::publish(const monocle_frame& frame) {
  const std::lock_guard lock(mutex_);
  ++uses_;
  for (std::size_t i = 0; i < slots_.size(); ++i) {
    Slot& slot = slots_[i];
    if (slot.holds_frame && slot.sequence == frame.sequence &&
        slot.timestamp_s == frame.timestamp_s && slot.width == frame.image.width &&
        slot.height == frame.image.height) {
      ++slot.users;
      slot.last_use = uses_;
      return std::make_unique<FrameLease>(shared_from_this(), i, slot.wire, slot.read_fd.get());
    }
  }
  // The least recently used free slot, or a new one: every agent holds at
  // most one lease at a time, so the slots stay as many as the agents.
  std::size_t chosen = slots_.size();
  for (std::size_t i = 0; i < slots_.size(); ++i) {
    if (slots_[i].users == 0 &&
        (chosen == slots_.size() || slots_[i].last_use < slots_[chosen].last_use)) {
      chosen = i;
    }
  }
  if (chosen == slots_.size()) slots_.emplace_back();
  Slot& slot = slots_[chosen];
  slot.holds_frame = false;
  // A plane that is another plane (a gray run's image is its gray plane; a
  // small frame's small gray image is its gray plane) is copied once.
  const bool image_is_gray = frame.image.data == frame.gray.data;
  const bool small_is_gray = frame.small_gray.data == frame.gray.data;
  const std::size_t gray_offset = image_is_gray ? 0 : align_up(packed_bytes(frame.image));
  const std::size_t small_offset = gray_offset + align_up(packed_bytes(frame.gray));
  const std::size_t needed = std::max<std::size_t>(
      small_offset + (small_is_gray ? 0 : packed_bytes(frame.small_gray)), 4096);
  if (!slot.memfd.valid() || slot.mapping.size() < needed) {
    UniqueFd memfd(::memfd_create("monocle-frame", MFD_CLOEXEC));
    if (!memfd.valid()) throw_errno("memfd_create for a frame slot");
    if (::ftruncate(memfd.get(), static_cast<off_t>(needed)) != 0) throw_errno("ftruncate");
    // A read-only reopening: a runner mapping it cannot ask for PROT_WRITE.
    const std::string path = "/proc/self/fd/" + std::to_string(memfd.get());
    UniqueFd read_fd(::open(path.c_str(), O_RDONLY | O_CLOEXEC));
    if (!read_fd.valid()) throw_errno("reopening a frame slot read-only");
    slot.mapping = SharedMapping(memfd.get(), needed, true);
    slot.memfd = std::move(memfd);
    slot.read_fd = std::move(read_fd);
    slot.generation = ++generations_;
  }
  FrameWire wire;
  wire.slot = static_cast<uint32_t>(chosen);
  wire.generation = slot.generation;
  wire.slot_bytes = slot.mapping.size();
  wire.sequence = frame.sequence;
  wire.timestamp_s = frame.timestamp_s;
  wire.gray = copy_plane(frame.gray, slot.mapping.data(), gray_offset);
  wire.image = image_is_gray ? wire.gray : copy_plane(frame.image, slot.mapping.data(), 0);
  wire.small_gray =
      small_is_gray ? wire.gray : copy_plane(frame.small_gray, slot.mapping.data(), small_offset);
  wire.small_factor = frame.small_factor;
  wire.frame_struct_size = frame.struct_size;
  wire.orientation_known = frame.orientation_known;
  wire.pitch_deg = frame.pitch_deg;
  wire.roll_deg = frame.roll_deg;
  if (frame.camera != nullptr) {
    wire.has_camera = 1;
    wire.camera = *frame.camera;
  }
  if (frame.danger != nullptr) {
    wire.has_danger = 1;
    wire.danger = *frame.danger;
  }
  wire.speed_mps = frame.speed_mps;
  wire.speed_known = frame.speed_known;
  slot.wire = wire;
  slot.holds_frame = true;
  slot.sequence = frame.sequence;
  slot.timestamp_s = frame.timestamp_s;
  slot.width = frame.image.width;
  slot.height = frame.image.height;
  slot.users = 1;
  slot.last_use = uses_;
  return std::make_unique<FrameLease>(shared_from_this(), chosen, wire, slot.read_fd.get());
}

void FrameArena::release(std::size_t slot) noexcept {
  const std::lock_guard lock(mutex_);
  if (slot < slots_.size() && slots_[slot].users > 0) --slots_[slot].users;
}

monocle_frame SlotMappings::frame_of(const FrameWire& wire, UniqueFd fd) {
  auto found = slots_.find(wire.slot);
  if (found == slots_.end() || found->second.generation != wire.generation) {
    if (!fd.valid()) throw std::runtime_error("frame slot not mapped and no descriptor sent");
    Mapped mapped{wire.generation, SharedMapping(fd.get(), wire.slot_bytes, false)};
    found = slots_.insert_or_assign(wire.slot, std::move(mapped)).first;
  }
  const SharedMapping& mapping = found->second.mapping;
  monocle_frame frame{};
  frame.struct_size = std::min<uint32_t>(wire.frame_struct_size, sizeof(frame));
  frame.sequence = wire.sequence;
  frame.timestamp_s = wire.timestamp_s;
  frame.image = view_of(wire.image, mapping);
  frame.gray = view_of(wire.gray, mapping);
  frame.small_gray = view_of(wire.small_gray, mapping);
  frame.small_factor = wire.small_factor;
  frame.orientation_known = wire.orientation_known;
  frame.pitch_deg = wire.pitch_deg;
  frame.roll_deg = wire.roll_deg;
  camera_ = wire.camera;
  danger_ = wire.danger;
  frame.camera = wire.has_camera != 0 ? &camera_ : nullptr;
  frame.danger = wire.has_danger != 0 ? &danger_ : nullptr;
  frame.speed_mps = wire.speed_mps;
  frame.speed_known = wire.speed_known;
  return frame;
}

}  // namespace monocle
