// A short fingerprint of the configuration a run used, so a subscriber can
// tell two robots (or two runs) with different ontologies apart: the 64-bit
// FNV-1a hash of the ontology file's bytes, as "fnv1a64:<16 hex digits>".
// Not a security digest: it tells files apart, it does not authenticate them.
#ifndef MONOCLE_PUBLISH_CONFIG_DIGEST_HPP
#define MONOCLE_PUBLISH_CONFIG_DIGEST_HPP

#include <filesystem>
#include <string>
#include <string_view>

namespace monocle {

std::string digest_of_text(std::string_view bytes);
// "unknown" when the file cannot be read.
std::string config_digest(const std::filesystem::path& file);

}  // namespace monocle

#endif
