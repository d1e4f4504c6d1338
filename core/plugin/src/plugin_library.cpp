#include "monocle/plugin/plugin_library.hpp"

#include "monocle/plugin/abi_struct.hpp"

#include <spdlog/spdlog.h>
#include <boost/dll/shared_library.hpp>

#include <dlfcn.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <set>

namespace monocle {
namespace {

bool is_valid_id(const char* id) {
  if (id == nullptr || *id == '\0') return false;
  const std::string_view text(id);
  return std::all_of(text.begin(), text.end(), [](char c) {
    return std::islower(static_cast<unsigned char>(c)) != 0 ||
           std::isdigit(static_cast<unsigned char>(c)) != 0 || c == '_';
  });
}

// Returns an empty string when the declaration is well formed.
std::string check_param(const monocle_param_decl& decl) {
  if (!is_valid_id(decl.key)) return "a parameter key is empty or not [a-z0-9_]+";
  const std::string key = decl.key;
  switch (decl.type) {
    case MONOCLE_PARAM_BOOL:
      if (decl.default_number != 0.0 && decl.default_number != 1.0) {
        return "parameter '" + key + "': bool default must be 0 or 1";
      }
      return {};
    case MONOCLE_PARAM_INT:
    case MONOCLE_PARAM_DOUBLE:
      if (!(decl.min <= decl.max)) return "parameter '" + key + "': min > max";
      if (decl.default_number < decl.min || decl.default_number > decl.max) {
        return "parameter '" + key + "': default outside [min, max]";
      }
      if (decl.type == MONOCLE_PARAM_INT &&
          std::floor(decl.default_number) != decl.default_number) {
        return "parameter '" + key + "': int default is not an integer";
      }
      return {};
    case MONOCLE_PARAM_CHOICE: {
      if (decl.choices == nullptr || decl.choices[0] == nullptr) {
        return "parameter '" + key + "': choice without choices";
      }
      if (decl.default_text == nullptr) return "parameter '" + key + "': choice without default";
      for (const char* const* choice = decl.choices; *choice != nullptr; ++choice) {
        if (std::string_view(*choice) == decl.default_text) return {};
      }
      return "parameter '" + key + "': default is not one of the choices";
    }
    default:
      return "parameter '" + key + "': unknown type " + std::to_string(decl.type);
  }
}

// "struct_size 40 is smaller than revision 1's 64 bytes" when `size` is
// below the first published revision's; empty when it is not.
std::string below_revision_one(uint32_t size, std::size_t revision_one_size) {
  if (size >= revision_one_size) return {};
  return "struct_size " + std::to_string(size) + " is smaller than revision 1's " +
         std::to_string(revision_one_size) + " bytes; rebuild the plugin against this SDK";
}

std::string check_descriptor(const monocle_agent_descriptor& descriptor) {
  if (!is_valid_id(descriptor.id)) return "agent id is empty or not made of [a-z0-9_]";
  if (descriptor.param_count > 0 && descriptor.params == nullptr) {
    return "param_count is " + std::to_string(descriptor.param_count) + " but params is NULL";
  }
  std::set<std::string> keys;
  for (uint32_t i = 0; i < descriptor.param_count; ++i) {
    if (std::string problem = check_param(descriptor.params[i]); !problem.empty()) return problem;
    if (!keys.insert(descriptor.params[i].key).second) {
      return std::string("parameter '") + descriptor.params[i].key + "' is declared twice";
    }
  }
  return {};
}

std::string missing_functions(const monocle_agent_api& api) {
  std::string missing;
  const auto require = [&missing](bool present, const char* name) {
    if (present) return;
    if (!missing.empty()) missing += ", ";
    missing += name;
  };
  require(api.create != nullptr, "create");
  require(api.destroy != nullptr, "destroy");
  require(api.evaluate_confidence != nullptr, "evaluate_confidence");
  require(api.process != nullptr, "process");
  require(api.last_error != nullptr, "last_error");
  return missing;
}

boost::dll::shared_library open_library(const std::filesystem::path& file) {
  try {
    // Immediate binding so an unresolved symbol fails here, not mid-run;
    // local symbols so two plugins cannot interpose each other's internals.
    return boost::dll::shared_library(
        boost::dll::fs::path(file.string()),
        boost::dll::load_mode::rtld_now | boost::dll::load_mode::rtld_local);
  } catch (const std::exception& error) {
    // The throwing overload keeps dlerror()'s text, which names the symbol.
    const std::string detail = error.what();
    const bool undefined = detail.find("undefined symbol") != std::string::npos;
    throw PluginLoadError(
        file, undefined ? PluginLoadFailure::undefined_symbols : PluginLoadFailure::not_loadable,
        detail);
  }
}

// Marks the loaded library RTLD_NODELETE, so that no dlclose unmaps it: a
// plugin's own thread may still run its code after destroy() (or a call
// left running by the hang guard), and unloading code under a running
// thread is a crash, at any time until the process exits. A plugin host's
// memory for that is one mapping per plugin file, as GStreamer's: it never
// unloads plugins either. Reopening with RTLD_NOLOAD only finds the loaded
// copy and sets the flag; that extra handle is closed at once.
void keep_loaded(const std::filesystem::path& file) {
  void* handle = dlopen(file.c_str(), RTLD_NOW | RTLD_NOLOAD | RTLD_NODELETE);
  if (handle == nullptr) {
    spdlog::warn("plugin {}: could not be marked to stay loaded ({})", file.string(),
                 dlerror() != nullptr ? "dlopen failed" : "unknown");
    return;
  }
  dlclose(handle);
  spdlog::debug("plugin {}: stays loaded until the process ends (RTLD_NODELETE)", file.string());
}

}  // namespace

const char* to_string(PluginLoadFailure failure) noexcept {
  switch (failure) {
    case PluginLoadFailure::not_loadable:
      return "cannot be loaded";
    case PluginLoadFailure::undefined_symbols:
      return "has undefined symbols";
    case PluginLoadFailure::not_a_plugin:
      return "is not a monocle agent plugin";
    case PluginLoadFailure::abi_mismatch:
      return "speaks another ABI version";
    case PluginLoadFailure::missing_functions:
      return "lacks required functions";
    case PluginLoadFailure::bad_descriptor:
      return "has a malformed descriptor";
  }
  return "failed";
}

PluginLoadError::PluginLoadError(std::filesystem::path file, PluginLoadFailure failure,
                                 const std::string& detail)
    : std::runtime_error(file.string() + ": " + to_string(failure) + ": " + detail),
      file_(std::move(file)),
      failure_(failure),
      detail_(detail) {}

struct PluginLibrary::LoadedObject {
  boost::dll::shared_library library;
};

PluginLibrary::PluginLibrary(std::unique_ptr<LoadedObject> library, const monocle_agent_api& api,
                             const monocle_agent_descriptor& descriptor, AgentSchema schema)
    : library_(std::move(library)), descriptor_(descriptor), api_(api), schema_(std::move(schema)) {
  api_.descriptor = &descriptor_;
}

PluginLibrary::~PluginLibrary() = default;

std::shared_ptr<const PluginLibrary> PluginLibrary::load(const std::filesystem::path& file) {
  std::error_code ec;
  const std::filesystem::path absolute =
      std::filesystem::weakly_canonical(std::filesystem::absolute(file), ec);
  const std::filesystem::path path = ec ? std::filesystem::absolute(file) : absolute;
  spdlog::debug("plugin {}: loading (rtld_now | rtld_local)", path.string());

  boost::dll::shared_library library = open_library(path);
  if (!library.has(MONOCLE_AGENT_ENTRY_SYMBOL)) {
    throw PluginLoadError(path, PluginLoadFailure::not_a_plugin,
                          std::string("it does not export ") + MONOCLE_AGENT_ENTRY_SYMBOL +
                              "; build it with monocle_add_agent() and MONOCLE_AGENT_PLUGIN()");
  }
  // Its code is about to run (the entry, then maybe threads of its own).
  keep_loaded(path);
  auto& entry =
      library.get<std::remove_pointer_t<monocle_agent_entry_fn>>(MONOCLE_AGENT_ENTRY_SYMBOL);
  spdlog::debug("plugin {}: found {}, offering ABI [{}, {}]", path.string(),
                MONOCLE_AGENT_ENTRY_SYMBOL, kHostAbiMin, kHostAbiMax);

  const monocle_agent_api* plugin_api = nullptr;
  monocle_status status = MONOCLE_ERROR;
  try {
    status = entry(kHostAbiMin, kHostAbiMax, &plugin_api);
  } catch (...) {
    throw PluginLoadError(path, PluginLoadFailure::not_a_plugin,
                          "the entry point threw an exception");
  }
  if (status == MONOCLE_ERROR_ABI_MISMATCH) {
    throw PluginLoadError(path, PluginLoadFailure::abi_mismatch,
                          "the host speaks ABI " + std::to_string(kHostAbiMin) + ".." +
                              std::to_string(kHostAbiMax) +
                              " and the plugin refused it; rebuild the plugin against this SDK");
  }
  if (status != MONOCLE_OK || plugin_api == nullptr) {
    throw PluginLoadError(path, PluginLoadFailure::not_a_plugin,
                          "the entry point returned status " + std::to_string(status) +
                              (plugin_api == nullptr ? " and no function table" : ""));
  }
  // The table and the descriptor grow at their end: read what their
  // struct_size covers into zeroed host-side copies, so a member the
  // plugin's revision lacks reads as zero / NULL (docs/abi.md).
  const uint32_t api_size = declared_struct_size(plugin_api);
  if (const std::string problem = below_revision_one(api_size, MONOCLE_AGENT_API_SIZE_V1);
      !problem.empty()) {
    throw PluginLoadError(path, PluginLoadFailure::missing_functions, "function table " + problem);
  }
  const auto api = copy_known_members<monocle_agent_api>(plugin_api);
  if (api.abi_version < kHostAbiMin || api.abi_version > kHostAbiMax) {
    throw PluginLoadError(path, PluginLoadFailure::abi_mismatch,
                          "the plugin answered ABI " + std::to_string(api.abi_version) +
                              ", outside the offered " + std::to_string(kHostAbiMin) + ".." +
                              std::to_string(kHostAbiMax) + "; rebuild it against this SDK");
  }
  if (const std::string missing = missing_functions(api); !missing.empty()) {
    throw PluginLoadError(path, PluginLoadFailure::missing_functions, "NULL entries: " + missing);
  }
  if (api.descriptor == nullptr) {
    throw PluginLoadError(path, PluginLoadFailure::bad_descriptor,
                          "the function table has no descriptor");
  }
  const uint32_t descriptor_size = declared_struct_size(api.descriptor);
  if (const std::string problem =
          below_revision_one(descriptor_size, MONOCLE_AGENT_DESCRIPTOR_SIZE_V1);
      !problem.empty()) {
    throw PluginLoadError(path, PluginLoadFailure::bad_descriptor, "descriptor " + problem);
  }
  const auto descriptor = copy_known_members<monocle_agent_descriptor>(api.descriptor);
  if (const std::string problem = check_descriptor(descriptor); !problem.empty()) {
    throw PluginLoadError(path, PluginLoadFailure::bad_descriptor, problem);
  }
  spdlog::debug(
      "plugin {}: function table {} bytes, descriptor {} bytes (this host reads up to {} and {})",
      path.string(), api_size, descriptor_size, sizeof(monocle_agent_api),
      sizeof(monocle_agent_descriptor));
  AgentSchema schema = schema_from_descriptor(descriptor, api.abi_version, path);
  spdlog::info("plugin {}: agent '{}' {} (ABI {}, {} parameters)", path.string(), schema.id,
               schema.version, schema.abi_version, schema.params.size());
  return std::shared_ptr<const PluginLibrary>(
      new PluginLibrary(std::make_unique<LoadedObject>(LoadedObject{std::move(library)}), api,
                        descriptor, std::move(schema)));
}

}  // namespace monocle
