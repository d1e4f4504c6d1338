// Reading a growable ABI struct the other side filled (docs/abi.md,
// "Evolving the ABI"): only the members its struct_size covers, into a
// zero-initialised host-side copy, so members the other side's revision does
// not have read as zero / NULL and nothing past its struct_size is touched.
#ifndef MONOCLE_PLUGIN_ABI_STRUCT_HPP
#define MONOCLE_PLUGIN_ABI_STRUCT_HPP

#include <monocle/agent_abi.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>

namespace monocle {

// The struct_size a growable ABI struct starts with, read without assuming
// the object behind `source` is as large as this host's struct.
inline uint32_t declared_struct_size(const void* source) noexcept {
  uint32_t size = 0;
  std::memcpy(&size, source, sizeof(size));
  return size;
}

// A zeroed Struct holding the first min(struct_size, sizeof(Struct)) bytes of
// `source`. The copy keeps the other side's struct_size, so
// MONOCLE_STRUCT_HAS on it still tells which members that side knew. The
// caller has checked struct_size against the revision-1 size (sizes.h).
template <typename Struct>
Struct copy_known_members(const void* source) noexcept {
  Struct copy{};  // zeroed: the members the other side did not know stay 0
  const std::size_t known = std::min<std::size_t>(declared_struct_size(source), sizeof(Struct));
  std::memcpy(&copy, source, known);
  return copy;
}

}  // namespace monocle

#endif
