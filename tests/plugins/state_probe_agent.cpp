// ABI revision 3's state folder (host->state_dir) seen from a plugin: reports
// whether the host offered one and how many earlier runs left a line in it,
// and leaves its own line when destroyed. Built twice: as a revision-3
// plugin (state_probe) and, with STATE_PROBE_REVISION=2, as one answering
// revision 2 (state_probe_v2), which must not ask for the folder (it would
// not know the service) and must load and run as before.
#include <monocle/sdk/agent_plugin.hpp>

#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

#ifndef STATE_PROBE_REVISION
#define STATE_PROBE_REVISION 3
#endif

namespace {

constexpr uint32_t kRevision = STATE_PROBE_REVISION;

const monocle_agent_descriptor kDescriptor = {
    sizeof(monocle_agent_descriptor),
    kRevision >= 3 ? "state_probe" : "state_probe_v2",
    "State folder probe (test)",
    "1.0.0",
    "Reports the host's state folder and the runs that wrote into it before.",
    nullptr,
    0,
    0,  // reserved_r4
    0};

class StateProbe final : public monocle::sdk::Agent {
 public:
  StateProbe(const monocle::sdk::Host& host, const monocle::sdk::Params& /*params*/)
      : folder_(kRevision >= 3 ? host.state_dir() : std::nullopt) {
    if (!folder_.has_value()) return;
    std::ifstream runs(*folder_ / "runs.txt");
    for (std::string line; std::getline(runs, line);) ++previous_runs_;
  }
  StateProbe(const StateProbe&) = delete;
  StateProbe& operator=(const StateProbe&) = delete;
  StateProbe(StateProbe&&) = delete;
  StateProbe& operator=(StateProbe&&) = delete;
  ~StateProbe() override {
    if (!folder_.has_value()) return;
    std::ofstream runs(*folder_ / "runs.txt", std::ios::app);
    runs << "run\n";
  }

  float evaluate_confidence(const monocle_frame& /*frame*/) override { return 0.5F; }

  void process(const monocle_frame& /*frame*/, monocle::sdk::Result& result) override {
    result.set_confidence(0.5F);
    result.add_value("has_state_dir", folder_.has_value() ? 1.0 : 0.0);
    result.add_value("state_dir_is_folder",
                     folder_.has_value() && std::filesystem::is_directory(*folder_) ? 1.0 : 0.0);
    result.add_value("previous_runs", previous_runs_);
  }

 private:
  std::optional<std::filesystem::path> folder_;
  int previous_runs_ = 0;
};

}  // namespace

// The SDK's entry answers its own revision; this one answers kRevision.
MONOCLE_EXTERN_C MONOCLE_EXPORT monocle_status
monocle_agent_entry_v1(uint32_t host_min_abi, uint32_t host_max_abi,
                       const monocle_agent_api** out_api) MONOCLE_NOEXCEPT {
  if (out_api == nullptr) return MONOCLE_ERROR_INVALID_ARGUMENT;
  *out_api = nullptr;
  if (kRevision < host_min_abi || kRevision > host_max_abi) return MONOCLE_ERROR_ABI_MISMATCH;
  static const monocle_agent_api api = [] {
    monocle_agent_api table = *monocle::sdk::detail::Adapter<StateProbe>::table(&kDescriptor);
    table.abi_version = kRevision;
    return table;
  }();
  *out_api = &api;
  return MONOCLE_OK;
}
