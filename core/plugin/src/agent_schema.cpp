#include "monocle/plugin/agent_schema.hpp"

namespace monocle {
namespace {
std::string text_or_empty(const char* text) {
  return text != nullptr ? std::string(text) : std::string();
}
}  // namespace

AgentSchema schema_from_descriptor(const monocle_agent_descriptor& descriptor, uint32_t abi_version,
                                   const std::filesystem::path& library) {
  AgentSchema schema;
  schema.id = text_or_empty(descriptor.id);
  schema.name = text_or_empty(descriptor.name);
  schema.version = text_or_empty(descriptor.version);
  schema.description = text_or_empty(descriptor.description);
  schema.abi_version = abi_version;
  if (abi_version >= 4 && MONOCLE_STRUCT_HAS(&descriptor, monocle_agent_descriptor, reads)) {
    schema.reads = descriptor.reads;
  }
  schema.library = library;
  for (uint32_t i = 0; i < descriptor.param_count && descriptor.params != nullptr; ++i) {
    const monocle_param_decl& decl = descriptor.params[i];
    ParamSpec spec;
    spec.key = text_or_empty(decl.key);
    spec.type = static_cast<monocle_param_type>(decl.type);
    spec.default_number = decl.default_number;
    spec.min = decl.min;
    spec.max = decl.max;
    spec.default_text = text_or_empty(decl.default_text);
    for (const char* const* choice = decl.choices; choice != nullptr && *choice != nullptr;
         ++choice) {
      spec.choices.emplace_back(*choice);
    }
    spec.unit = text_or_empty(decl.unit);
    spec.help = text_or_empty(decl.help);
    schema.params.push_back(std::move(spec));
  }
  return schema;
}

const char* param_type_name(monocle_param_type type) noexcept {
  switch (type) {
    case MONOCLE_PARAM_BOOL:
      return "bool";
    case MONOCLE_PARAM_INT:
      return "int";
    case MONOCLE_PARAM_DOUBLE:
      return "double";
    case MONOCLE_PARAM_CHOICE:
      return "choice";
  }
  return "unknown";
}

}  // namespace monocle
