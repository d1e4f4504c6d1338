// Reading a user's input file (ontology, camera sidecar, manifest, labels,
// IMU, odometry) whole, with the checks every such file gets before any
// parser sees it: it must be a regular file (not a folder, a FIFO, /dev/zero)
// and no larger than a stated limit, so a wrong path can neither hang the
// host nor fill its memory.
#ifndef MONOCLE_BASE_INPUT_FILE_HPP
#define MONOCLE_BASE_INPUT_FILE_HPP

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace monocle {

// The limits, stated for users in docs/architecture.md ("Failure model").
inline constexpr std::uintmax_t kMaxConfigBytes = 1U << 20;    // YAML files: 1 MiB
inline constexpr std::uintmax_t kMaxSidecarBytes = 64U << 20;  // CSV sidecars: 64 MiB

// The whole file. `what` names it in messages ("ontology", "IMU"), `option`
// says where it came from ("--config"). Throws InputError naming the file and
// what to do.
std::string read_input_file(const std::filesystem::path& file, std::string_view what,
                            std::string_view option, std::uintmax_t max_bytes);

}  // namespace monocle

#endif
