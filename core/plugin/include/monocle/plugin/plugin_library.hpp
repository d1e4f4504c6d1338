// One loaded agent plugin: RAII over the shared library, host-side copies of
// its negotiated function table and descriptor, and an owned copy of what the
// descriptor declares. Loading is the only
// place that touches dlopen; every step is logged so users can debug plugin
// problems from the log alone.
#ifndef MONOCLE_PLUGIN_PLUGIN_LIBRARY_HPP
#define MONOCLE_PLUGIN_PLUGIN_LIBRARY_HPP

#include "monocle/plugin/agent_schema.hpp"

#include <monocle/agent_abi.h>

#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>

namespace monocle {

// The range of ABI revisions this host speaks.
inline constexpr uint32_t kHostAbiMin = 1;
inline constexpr uint32_t kHostAbiMax = MONOCLE_ABI_VERSION;

enum class PluginLoadFailure {
  not_loadable,       // dlopen failed (not a shared object, wrong architecture, ...)
  undefined_symbols,  // dlopen failed on an unresolved symbol
  not_a_plugin,       // no monocle_agent_entry_v1 symbol
  abi_mismatch,       // no common ABI revision
  missing_functions,  // the function table lacks a required entry
  bad_descriptor      // descriptor missing, malformed id, bad parameter declarations
};

const char* to_string(PluginLoadFailure failure) noexcept;

class PluginLoadError : public std::runtime_error {
 public:
  PluginLoadError(std::filesystem::path file, PluginLoadFailure failure, const std::string& detail);
  [[nodiscard]] const std::filesystem::path& file() const noexcept { return file_; }
  [[nodiscard]] PluginLoadFailure failure() const noexcept { return failure_; }
  [[nodiscard]] const std::string& detail() const noexcept { return detail_; }

 private:
  std::filesystem::path file_;
  PluginLoadFailure failure_;
  std::string detail_;
};

// Stays loaded for as long as any instance created from it may run: the host
// keeps every PluginLibrary alive for the whole run and never unloads early.
class PluginLibrary {
 public:
  // Loads `file` (made absolute and canonical) with immediate binding and
  // local symbols, negotiates the ABI and validates the descriptor.
  // Throws PluginLoadError naming the file and the reason.
  static std::shared_ptr<const PluginLibrary> load(const std::filesystem::path& file);

  PluginLibrary(const PluginLibrary&) = delete;
  PluginLibrary& operator=(const PluginLibrary&) = delete;
  PluginLibrary(PluginLibrary&&) = delete;
  PluginLibrary& operator=(PluginLibrary&&) = delete;
  ~PluginLibrary();  // unloads the library: only once nothing of it can run

  // The plugin's function table as this host reads it: the members the
  // plugin's struct_size covers, the rest zero, so a function an older
  // revision does not have is NULL. Its descriptor points at descriptor().
  [[nodiscard]] const monocle_agent_api& api() const noexcept { return api_; }
  // The plugin's descriptor, normalised the same way.
  [[nodiscard]] const monocle_agent_descriptor& descriptor() const noexcept { return descriptor_; }
  [[nodiscard]] const AgentSchema& schema() const noexcept { return schema_; }
  [[nodiscard]] const std::filesystem::path& file() const noexcept { return schema_.library; }

 private:
  // The loaded shared object. Boost.DLL stays inside the plugin room: no
  // file that includes this header sees it.
  struct LoadedObject;

  PluginLibrary(std::unique_ptr<LoadedObject> library, const monocle_agent_api& api,
                const monocle_agent_descriptor& descriptor, AgentSchema schema);

  std::unique_ptr<LoadedObject> library_;  // declared first: destroyed last
  // Host-side copies; the pointers inside them still point into the library.
  monocle_agent_descriptor descriptor_;
  monocle_agent_api api_;  // api_.descriptor == &descriptor_
  AgentSchema schema_;
};

}  // namespace monocle

#endif
