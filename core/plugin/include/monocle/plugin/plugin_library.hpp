// One loaded agent plugin: RAII over the shared library, its negotiated
// function table and an owned copy of its descriptor. Loading is the only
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

  [[nodiscard]] const monocle_agent_api& api() const noexcept { return *api_; }
  [[nodiscard]] const AgentSchema& schema() const noexcept { return schema_; }
  [[nodiscard]] const std::filesystem::path& file() const noexcept { return schema_.library; }

 private:
  // The loaded shared object. Boost.DLL stays inside the plugin room: no
  // file that includes this header sees it.
  struct LoadedObject;

  PluginLibrary(std::unique_ptr<LoadedObject> library, const monocle_agent_api* api,
                AgentSchema schema);

  std::unique_ptr<LoadedObject> library_;  // declared first: destroyed last
  const monocle_agent_api* api_;           // static inside the library
  AgentSchema schema_;
};

}  // namespace monocle

#endif
