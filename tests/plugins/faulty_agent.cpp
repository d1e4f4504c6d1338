// An agent that fails the way no in-process containment can survive, for the
// isolation tests: on frame `on_frame` (and, with `repeat`, every frame
// after) its process() dereferences a null pointer (crash), never returns
// (hang), or allocates and touches memory until it is stopped (memory, up to
// 4 GiB, then it hangs). Otherwise a plain agent: confident, no obstacle,
// reporting the frame and how many messages it was delivered (to check that
// on_message reaches an agent in its own process).
// Built against sdk/ alone like any third-party plugin.
#include <monocle/sdk/agent_plugin.hpp>

#include <sys/mman.h>

#include <chrono>
#include <cstdint>
#include <memory>
#include <thread>
#include <vector>

namespace {

constexpr const char* kHow[] = {"none", "crash", "hang", "memory", nullptr};

const monocle_param_decl kParams[] = {
    monocle::sdk::choice_param("how", "crash", kHow,
                               "none; crash: null dereference; hang: never returns; memory: "
                               "allocates until stopped"),
    monocle::sdk::int_param("on_frame", 10, 0, 1000000, "frame", "the frame the fault strikes on"),
    monocle::sdk::bool_param("repeat", false, "also on every frame after on_frame"),
};

const monocle_agent_descriptor kDescriptor = {
    sizeof(monocle_agent_descriptor),
    "test_faulty",
    "Test agent (faulty)",
    "1.0.0",
    "Crashes, hangs or eats memory on purpose. For tests.",
    kParams,
    sizeof(kParams) / sizeof(kParams[0])};

[[noreturn]] void hang() {
  for (;;) std::this_thread::sleep_for(std::chrono::hours(1));
}

// Not checked by UBSan (build-asan): its null check would end the process
// with a report and status 1 before the store, and the tests need the
// SIGSEGV a plugin's real null dereference gives.
__attribute__((no_sanitize("undefined"))) void crash() {
  // Through a volatile address, so the compiler emits the store (and the
  // process gets SIGSEGV) instead of reasoning about a null pointer.
  volatile std::uintptr_t address = 0;
  *reinterpret_cast<volatile int*>(address) = 1;  // NOLINT: on purpose
}

// Anonymous memory made resident at once (MAP_POPULATE), not page by page:
// touching each page through malloc took 0.3 s per 16 MiB on the loaded
// 2-core machine (0.6 s under ASan), so the cap was not reached before the
// call's 1.3 s hang deadline; populated, a chunk takes about 30 ms.
class ResidentChunk {
 public:
  explicit ResidentChunk(std::size_t size)
      : size_(size),
        address_(mmap(nullptr, size, PROT_READ | PROT_WRITE,
                      MAP_PRIVATE | MAP_ANONYMOUS | MAP_POPULATE, -1, 0)) {}
  ResidentChunk(const ResidentChunk&) = delete;
  ResidentChunk& operator=(const ResidentChunk&) = delete;
  ~ResidentChunk() {
    if (address_ != MAP_FAILED) munmap(address_, size_);
  }

 private:
  std::size_t size_;
  void* address_;
};

[[noreturn]] void eat_memory() {
  constexpr std::size_t kChunk = std::size_t{16} << 20;
  constexpr std::size_t kMaxChunks = 256;  // 4 GiB: a bound even if nothing stops it
  std::vector<std::unique_ptr<ResidentChunk>> chunks;
  for (std::size_t i = 0; i < kMaxChunks; ++i)
    chunks.push_back(std::make_unique<ResidentChunk>(kChunk));
  hang();
}

class FaultyAgent final : public monocle::sdk::Agent {
 public:
  FaultyAgent(const monocle::sdk::Host& /*host*/, const monocle::sdk::Params& params)
      : how_(params.text("how")),
        on_frame_(static_cast<uint64_t>(params.integer("on_frame"))),
        repeat_(params.flag("repeat")) {}

  float evaluate_confidence(const monocle_frame& /*frame*/) override { return 0.9F; }

  void on_message(const monocle_message& /*message*/) override { ++messages_; }

  void process(const monocle_frame& frame, monocle::sdk::Result& result) override {
    const bool strikes = frame.sequence == on_frame_ || (repeat_ && frame.sequence > on_frame_);
    if (strikes) {
      if (how_ == "crash") crash();
      if (how_ == "hang") hang();
      if (how_ == "memory") eat_memory();
    }
    result.set_obstacle(false);
    result.set_confidence(0.3F);
    result.add_value("frame", static_cast<double>(frame.sequence));
    result.add_value("messages", static_cast<double>(messages_));
  }

 private:
  std::string how_;
  uint64_t on_frame_;
  bool repeat_;
  uint64_t messages_ = 0;
};

}  // namespace

MONOCLE_AGENT_PLUGIN(FaultyAgent, kDescriptor)
