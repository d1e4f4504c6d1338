// Host-side, owned copy of what an agent plugin declares about itself, so the
// ontology can be validated against it without touching the plugin again.
#ifndef MONOCLE_PLUGIN_AGENT_SCHEMA_HPP
#define MONOCLE_PLUGIN_AGENT_SCHEMA_HPP

#include <monocle/agent_abi.h>

#include <filesystem>
#include <string>
#include <vector>

namespace monocle {

struct ParamSpec {
  std::string key;
  monocle_param_type type = MONOCLE_PARAM_DOUBLE;
  double default_number = 0.0;
  double min = 0.0;
  double max = 0.0;
  std::string default_text;          // CHOICE
  std::vector<std::string> choices;  // CHOICE
  std::string unit;
  std::string help;
};

struct AgentSchema {
  std::string id;
  std::string name;
  std::string version;
  std::string description;
  uint32_t abi_version = 0;
  // What the agent reads of a frame beyond `gray` (monocle_frame_reads): the
  // descriptor's `reads` from a plugin of revision 4 or later; an older
  // plugin may read the colour image and knows nothing derived.
  uint32_t reads = MONOCLE_READS_COLOUR;
  std::filesystem::path library;  // the plugin file it came from
  std::vector<ParamSpec> params;  // in declaration order
};

// Copies a plugin's C descriptor into owned strings.
AgentSchema schema_from_descriptor(const monocle_agent_descriptor& descriptor, uint32_t abi_version,
                                   const std::filesystem::path& library);

// "double", "int", "bool", "choice".
const char* param_type_name(monocle_param_type type) noexcept;

}  // namespace monocle

#endif
