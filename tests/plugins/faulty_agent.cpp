// An agent that fails on purpose, for the fault battery (docs/reliability.md):
// on frame `on_frame` (and, with `repeat`, every frame after) its process()
// dereferences a null pointer (crash), never returns (hang), allocates and
// touches memory until it is stopped (memory, up to 4 GiB, then it hangs),
// throws (throw), returns an error status (error), reports a region far
// outside the image, or over its edge (region_outside), allocates 2 GiB, touches 160 MiB of it,
// holds it 0.3 s and frees it (big_alloc), logs a 1 MB line (log_flood) or a line with a forged
// host log line, ANSI escapes and invalid UTF-8, also posted as a message (bad_text). With
// after_destroy, destroy() leaves a thread of its own that goes on calling every host service, the
// bug ABI hosts must survive; it writes what the host answered to the file
// $MONOCLE_TEST_FAULTY_REPORT names. With slow_confidence, evaluate_confidence() on that frame
// takes `slow_ms` (past the in-process hang deadline, so the host abandons the call) and then
// checks that the frame it was handed is still the same frame with the same pixels, as the hang
// guard promises an abandoned call; it writes the answer to the same report file. Otherwise a plain
// agent: confident, no obstacle, reporting the frame and how many messages it was delivered (to
// check that on_message reaches an agent in its own process). Built against sdk/ alone like any
// third-party plugin.
#include <monocle/sdk/agent_plugin.hpp>

#include <sys/mman.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace {

constexpr const char* kHow[] = {"none",      "crash",    "hang",           "memory",
                                "throw",     "error",    "region_outside", "big_alloc",
                                "log_flood", "bad_text", "after_destroy",  "slow_confidence",
                                nullptr};

const monocle_param_decl kParams[] = {
    monocle::sdk::choice_param("how", "crash", kHow,
                               "none; crash: null dereference; hang: never returns; memory: "
                               "allocates until stopped"),
    monocle::sdk::int_param("on_frame", 10, 0, 1000000, "frame", "the frame the fault strikes on"),
    monocle::sdk::bool_param("repeat", false, "also on every frame after on_frame"),
    monocle::sdk::int_param("slow_ms", 6000, 0, 60000, "ms", "how long slow_confidence takes"),
};

const monocle_agent_descriptor kDescriptor = {
    sizeof(monocle_agent_descriptor),
    "test_faulty",
    "Test agent (faulty)",
    "1.0.0",
    "Crashes, hangs or eats memory on purpose. For tests.",
    kParams,
    sizeof(kParams) / sizeof(kParams[0]),
    0,  // reserved_r4
    0};

// A forged host log line, a terminal escape and bytes that are not UTF-8.
constexpr const char* kBadText =
    "looks fine\n[00:00:00.000] [error] forged host line \x1b[31mred\x1b[0m \xff\xfe end";

// Writes `text` to the file `path` names, whole or not at all.
void write_report(const std::string& path, const std::string& text) {
  if (path.empty()) return;
  const std::string tmp = path + ".tmp";
  if (std::FILE* out = std::fopen(tmp.c_str(), "w")) {
    std::fputs(text.c_str(), out);
    std::fclose(out);
    std::rename(tmp.c_str(), path.c_str());
  }
}

// What a plugin thread left running past destroy() does: call the host's
// services, which must refuse safely, then say what they answered.
void call_host_after_destroy(const monocle::sdk::Host host, const std::string& report) {
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  int refused_posts = 0;
  int64_t now = -1;
  bool state_dir_null = true;
  for (int i = 0; i < 200; ++i) {
    host.warn("a thread of the faulty agent after destroy()");
    refused_posts += host.post(MONOCLE_INFORM, "after_destroy", 0.0, 0) ? 0 : 1;
    now = host.now_ns();
    state_dir_null = state_dir_null && !host.state_dir().has_value();
  }
  write_report(report, "refused_posts " + std::to_string(refused_posts) + "\nnow_ns " +
                           std::to_string(now) + "\nstate_dir_null " +
                           std::to_string(state_dir_null ? 1 : 0) + "\n");
}

// A sum of every pixel of the gray plane, to tell whether it was overwritten.
uint64_t pixel_sum(const monocle_image_view& image) noexcept {
  uint64_t sum = 0;
  for (int32_t row = 0; row < image.height; ++row) {
    const uint8_t* pixels = image.data + static_cast<std::ptrdiff_t>(row) * image.stride_bytes;
    for (int32_t column = 0; column < image.width; ++column) {
      sum = sum * 31 + pixels[column];
    }
  }
  return sum;
}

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
  ResidentChunk(ResidentChunk&&) = delete;
  ResidentChunk& operator=(ResidentChunk&&) = delete;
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

// Allocates 2 GiB and touches its first 160 MiB (resident, past a 128 MiB
// cap; touching it all takes seconds on a busy machine, which would make it
// a hang), through a volatile pointer so the compiler cannot drop the
// stores to a block that is freed right after.
void touch_two_gib() {
  constexpr std::size_t kTwoGiB = std::size_t{2} << 30;
  constexpr std::size_t kTouched = std::size_t{160} << 20;
  constexpr std::size_t kPage = 4096;
  const std::unique_ptr<char[]> block(new char[kTwoGiB]);  // NOLINT: uninitialised on purpose
  volatile char* bytes = block.get();
  for (std::size_t i = 0; i < kTouched; i += kPage) bytes[i] = 1;
  // Held a moment, as a real agent would use it: a memory cap that polls
  // every 50 ms sees it however fast the pages were touched.
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
}

class FaultyAgent final : public monocle::sdk::Agent {
 public:
  FaultyAgent(const monocle::sdk::Host& host, const monocle::sdk::Params& params)
      : host_(host),
        how_(params.text("how")),
        on_frame_(static_cast<uint64_t>(params.integer("on_frame"))),
        repeat_(params.flag("repeat")),
        slow_ms_(params.integer("slow_ms")) {
    if (const char* report = std::getenv("MONOCLE_TEST_FAULTY_REPORT")) report_ = report;
  }
  FaultyAgent(const FaultyAgent&) = delete;
  FaultyAgent& operator=(const FaultyAgent&) = delete;
  FaultyAgent(FaultyAgent&&) = delete;
  FaultyAgent& operator=(FaultyAgent&&) = delete;
  ~FaultyAgent() override {
    if (how_ == "after_destroy") std::thread(call_host_after_destroy, host_, report_).detach();
  }

  float evaluate_confidence(const monocle_frame& frame) override {
    if (how_ == "slow_confidence" && strikes(frame)) {
      const uint64_t sequence = frame.sequence;
      const uint64_t pixels = pixel_sum(frame.gray);
      std::this_thread::sleep_for(std::chrono::milliseconds(slow_ms_));
      write_report(report_, "frame_kept " + std::to_string(frame.sequence == sequence ? 1 : 0) +
                                "\npixels_kept " +
                                std::to_string(pixel_sum(frame.gray) == pixels ? 1 : 0) + "\n");
    }
    return 0.9F;
  }

  void on_message(const monocle_message& /*message*/) override { ++messages_; }

  void process(const monocle_frame& frame, monocle::sdk::Result& result) override {
    if (strikes(frame)) {
      if (how_ == "crash") crash();
      if (how_ == "hang") hang();
      if (how_ == "memory") eat_memory();
      if (how_ == "throw") throw std::runtime_error("the faulty agent threw on purpose");
      if (how_ == "error") throw std::invalid_argument("the faulty agent failed on purpose");
      if (how_ == "big_alloc") touch_two_gib();
      if (how_ == "log_flood") host_.warn(std::string(std::size_t{1} << 20, 'x'));
      if (how_ == "bad_text") {
        host_.warn(kBadText);
        (void)host_.post(MONOCLE_INFORM, "bad_text", 0.0, frame.sequence, nullptr, kBadText);
      }
      if (how_ == "region_outside") {
        // Even frames: nowhere near the image; odd: over its top-left corner.
        if (frame.sequence % 2 == 0) {
          result.set_region(std::numeric_limits<int>::min(), -5, -10,
                            std::numeric_limits<int>::max());
        } else {
          result.set_region(-50, -50, 100, 100000);
        }
        result.set_obstacle(true);
        result.set_confidence(0.3F);
        return;
      }
    }
    result.set_obstacle(false);
    result.set_confidence(0.3F);
    result.add_value("frame", static_cast<double>(frame.sequence));
    result.add_value("messages", static_cast<double>(messages_));
  }

 private:
  [[nodiscard]] bool strikes(const monocle_frame& frame) const noexcept {
    return frame.sequence == on_frame_ || (repeat_ && frame.sequence > on_frame_);
  }

  monocle::sdk::Host host_;
  std::string how_;
  uint64_t on_frame_;
  bool repeat_;
  int slow_ms_;
  std::string report_;
  uint64_t messages_ = 0;
};

}  // namespace

MONOCLE_AGENT_PLUGIN(FaultyAgent, kDescriptor)
