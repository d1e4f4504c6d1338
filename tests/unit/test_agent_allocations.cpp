// Issue 14: no per-frame allocation in an agent's steady state. Each shipped
// agent is loaded from the real plugin folder through the C ABI and fed the
// bundled sample's frames (decoded before counting, with the sample's camera,
// danger rule and pitch track), twice; in the second pass every heap allocation made
// while the agent's evaluate_confidence() and process() run is counted by
// this executable's own malloc family, which the dynamic linker binds in
// place of glibc's for every library of the process (ELF interposition).
//
// Each allocation is put down to whoever asked for it: the first return
// address outside the C and C++ runtimes. In the agent's own library (its
// containers, its temporaries) it must not happen once the agent is warm;
// in OpenCV (LK's per-point buffers, RANSAC, filter kernels) it is counted
// and reported, since only replacing those functions would remove it.
//
// Sanitizer builds replace malloc themselves: the test skips there.
#include "monocle/hardware/frame_source.hpp"
#include "monocle/plugin/plugin_library.hpp"

#include "default_params.hpp"

#include <monocle/agent_abi.h>
#include <monocle/sdk/opencv.hpp>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cxxabi.h>
#include <dlfcn.h>
#include <execinfo.h>
#include <link.h>
#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define MONOCLE_COUNTS_ALLOCATIONS 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || \
    __has_feature(memory_sanitizer)
#define MONOCLE_COUNTS_ALLOCATIONS 0  // clang's sanitizers
#else
#define MONOCLE_COUNTS_ALLOCATIONS 1
#endif
#else
#define MONOCLE_COUNTS_ALLOCATIONS 1
#endif

namespace {

// Counted only while `counting` is set, on any thread (OpenCV may hand work
// to its pool): the allocations an agent call causes, wherever they happen.
std::atomic<bool> counting{false};
std::atomic<uint64_t> allocations{0};
std::atomic<uint64_t> by_agent_code{0};

// Address ranges of loaded objects, found before counting starts (finding
// them inside malloc could take the loader's lock).
struct AddressRange {
  uintptr_t begin = 0;
  uintptr_t end = 0;
};
constexpr size_t kMaxRanges = 64;
std::array<AddressRange, kMaxRanges> runtime_ranges{};  // libc, libstdc++, libgcc, this test
size_t runtime_range_count = 0;
std::array<AddressRange, kMaxRanges> agent_ranges{};  // the agent's own library
size_t agent_range_count = 0;

bool in(const std::array<AddressRange, kMaxRanges>& ranges, size_t count, uintptr_t address) {
  return std::any_of(
      ranges.begin(), ranges.begin() + static_cast<std::ptrdiff_t>(count),
      [&](const AddressRange& range) { return address >= range.begin && address < range.end; });
}

// MONOCLE_TRACE_ALLOCATIONS=own (or =all) also keeps where each allocation
// of the agent's code (or each allocation) came from, a few return addresses
// in a fixed buffer (tracing must not allocate), and the test prints the
// busiest call sites: where to look first.
constexpr int kTraceDepth = 10;
constexpr size_t kMaxTraces = 1 << 16;
std::array<std::array<void*, kTraceDepth>, kMaxTraces> traces{};
std::atomic<size_t> traced{0};
enum class Tracing { off, own, all };
Tracing tracing_from_environment() {
  const char* const value = std::getenv("MONOCLE_TRACE_ALLOCATIONS");
  if (value == nullptr) return Tracing::off;
  return std::string_view(value) == "all" ? Tracing::all : Tracing::own;
}
const Tracing tracing = tracing_from_environment();
thread_local bool inside_note = false;

void note_allocation() noexcept {
  if (!counting.load(std::memory_order_relaxed) || inside_note) return;
  allocations.fetch_add(1, std::memory_order_relaxed);
  inside_note = true;
  std::array<void*, kTraceDepth> frames{};
  const int depth = backtrace(frames.data(), kTraceDepth);
  bool own = false;
  for (int i = 1; i < depth; ++i) {
    const auto address = reinterpret_cast<uintptr_t>(frames[i]);  // NOLINT(*-reinterpret-cast)
    if (in(runtime_ranges, runtime_range_count, address)) continue;
    own = in(agent_ranges, agent_range_count, address);
    break;
  }
  if (own) by_agent_code.fetch_add(1, std::memory_order_relaxed);
  if (tracing == Tracing::all || (tracing == Tracing::own && own)) {
    const size_t slot = traced.fetch_add(1, std::memory_order_relaxed);
    if (slot < kMaxTraces) traces[slot] = frames;
  }
  inside_note = false;
}

}  // namespace

#if MONOCLE_COUNTS_ALLOCATIONS
// glibc's own entry points, which its malloc/free are aliases of.
extern "C" {
void* __libc_malloc(size_t size);                      // NOLINT(bugprone-reserved-identifier)
void* __libc_calloc(size_t n, size_t size);            // NOLINT(bugprone-reserved-identifier)
void* __libc_realloc(void* pointer, size_t size);      // NOLINT(bugprone-reserved-identifier)
void* __libc_memalign(size_t alignment, size_t size);  // NOLINT(bugprone-reserved-identifier)

// NOLINTBEGIN(readability-inconsistent-declaration-parameter-name)
void* malloc(size_t size) {
  note_allocation();
  return __libc_malloc(size);
}
void* calloc(size_t n, size_t size) {
  note_allocation();
  return __libc_calloc(n, size);
}
void* realloc(void* pointer, size_t size) {
  note_allocation();
  return __libc_realloc(pointer, size);
}
int posix_memalign(void** out, size_t alignment, size_t size) {
  note_allocation();
  void* const pointer = __libc_memalign(alignment, size);
  if (pointer == nullptr) return 12;  // ENOMEM
  *out = pointer;
  return 0;
}
void* aligned_alloc(size_t alignment, size_t size) {
  note_allocation();
  return __libc_memalign(alignment, size);
}
void* memalign(size_t alignment, size_t size) {
  note_allocation();
  return __libc_memalign(alignment, size);
}
// NOLINTEND(readability-inconsistent-declaration-parameter-name)
}
#endif

namespace {

namespace fs = std::filesystem;

// The clip is played twice, the second time straight after the first (its
// timestamps continued): the first pass warms the agent up, through every
// kind of scene the clip has, so whatever its buffers need they have; the
// second pass is counted. A buffer that only grows is allocated once; what
// allocates on every frame shows in the second pass.
constexpr int kPasses = 2;

// The bundled sample, decoded once; each frame owns its pixels.
struct SampleFrames {
  std::vector<cv::Mat> images;
  std::vector<cv::Mat> grays;
  std::vector<double> timestamps;
  std::vector<std::optional<monocle::Orientation>> orientations;
};

SampleFrames decode_sample() {
  monocle::SourceOptions options;
  const fs::path sample = fs::path(MONOCLE_SOURCE_DIR) / "tests" / "data" / "sample";
  options.source = (sample / "video.avi").string();
  options.imu = sample / "imu.csv";
  const auto source = monocle::open_frame_source(options);
  SampleFrames frames;
  monocle::CapturedFrame frame;
  while (source->next(frame)) {
    frames.images.push_back(frame.image.clone());
    frames.grays.push_back(frame.gray.clone());
    frames.timestamps.push_back(frame.timestamp_s);
    frames.orientations.push_back(frame.orientation);
  }
  return frames;
}

// The sample's camera.yaml (1.0 m high, 60 degree horizontal field of view)
// as the host hands it to agents for a frame of `size`.
monocle_camera camera_for(const cv::Size size) {
  monocle_camera camera{};
  camera.struct_size = sizeof(monocle_camera);
  camera.height_m = 1.0;
  const double pi = std::acos(-1.0);
  camera.fx = size.width / 2.0 / std::tan(60.0 / 2.0 * pi / 180.0);
  camera.fy = camera.fx;
  camera.cx = size.width / 2.0;
  camera.cy = size.height / 2.0;
  return camera;
}

void log_nothing(const monocle_host* /*self*/, int32_t /*level*/, const char* /*message*/) {}
monocle_status post_nothing(const monocle_host* /*self*/, const monocle_message* /*message*/) {
  return MONOCLE_OK;
}
int64_t no_clock(const monocle_host* /*self*/) {
  return 0;
}
const char* no_state_dir(const monocle_host* /*self*/) {
  return nullptr;
}

struct Counts {
  uint64_t frames = 0;
  uint64_t allocations = 0;    // all, the agent's code and OpenCV's
  uint64_t by_agent_code = 0;  // asked for by the agent's own library
};

// Fills the address ranges: the runtimes (and this executable, whose malloc
// wrappers are on every stack) and the agent library `agent_file`.
void find_ranges(const fs::path& agent_file) {
  runtime_range_count = 0;
  agent_range_count = 0;
  std::string agent_name = agent_file.filename().string();
  dl_iterate_phdr(
      [](dl_phdr_info* info, size_t /*size*/, void* data) {
        const std::string& wanted = *static_cast<const std::string*>(data);
        const std::string name = info->dlpi_name != nullptr ? info->dlpi_name : "";
        const std::string file = fs::path(name).filename().string();
        const bool runtime = name.empty() || file.starts_with("libc.so") ||
                             file.starts_with("libstdc++") || file.starts_with("libgcc_s");
        const bool agent = file == wanted;
        if (!runtime && !agent) return 0;
        for (int i = 0; i < info->dlpi_phnum; ++i) {
          const ElfW(Phdr)& header = info->dlpi_phdr[i];
          if (header.p_type != PT_LOAD) continue;
          const AddressRange range{info->dlpi_addr + header.p_vaddr,
                                   info->dlpi_addr + header.p_vaddr + header.p_memsz};
          if (agent && agent_range_count < kMaxRanges) agent_ranges[agent_range_count++] = range;
          if (runtime && runtime_range_count < kMaxRanges) {
            runtime_ranges[runtime_range_count++] = range;
          }
        }
        return 0;
      },
      &agent_name);
}

// Runs `agent_id`'s evaluate_confidence() and process() on every frame, as
// the all-threads schedule would, counting allocations after the warm-up.
Counts steady_state_allocations(const std::string& agent_id, const SampleFrames& frames) {
  const fs::path file = fs::path(MONOCLE_PLUGIN_DIR) / ("monocle_agent_" + agent_id + ".so");
  const auto plugin = monocle::PluginLibrary::load(file);
  find_ranges(file);
  EXPECT_GT(agent_range_count, 0U) << file << " not found among the loaded objects";
  const monocle_agent_api& api = plugin->api();
  const monocle::test::DefaultParams params(*api.descriptor);
  const std::vector<monocle_param_value>& values = params.values();

  monocle_host host{};
  host.struct_size = sizeof(monocle_host);
  host.abi_version = api.abi_version;
  host.log = log_nothing;
  host.post_message = post_nothing;
  host.now_ns = no_clock;
  host.state_dir = no_state_dir;
  monocle_agent* agent = nullptr;
  const monocle_status created =
      api.create(&host, values.data(), static_cast<uint32_t>(values.size()), &agent);
  if (created != MONOCLE_OK || agent == nullptr) {
    ADD_FAILURE() << agent_id << ": create failed";
    return {};
  }

  const monocle_camera camera = camera_for(frames.images.front().size());
  monocle_danger danger{};
  danger.struct_size = sizeof(monocle_danger);
  danger.distance_m = 1.5;
  Counts counts;
  const size_t length = frames.images.size();
  const double duration =
      frames.timestamps.back() + (frames.timestamps.back() / static_cast<double>(length - 1));
  for (size_t played = 0; played < kPasses * length; ++played) {
    const size_t index = played % length;
    const size_t pass = played / length;
    monocle_frame frame{};
    frame.struct_size = sizeof(monocle_frame);
    frame.sequence = played;
    frame.timestamp_s = frames.timestamps[index] + static_cast<double>(pass) * duration;
    frame.image = monocle::sdk::image_view_of(frames.images[index]);
    frame.gray = monocle::sdk::image_view_of(frames.grays[index]);
    if (const auto& orientation = frames.orientations[index]) {
      frame.orientation_known = 1;
      frame.pitch_deg = orientation->pitch_deg;
      frame.roll_deg = orientation->roll_deg;
    }
    frame.camera = &camera;
    frame.danger = &danger;
    monocle_result result{};
    result.struct_size = sizeof(monocle_result);
    float confidence = 0.0F;

    const bool steady = pass == kPasses - 1;
    const uint64_t before = allocations.load();
    const uint64_t before_own = by_agent_code.load();
    counting.store(steady);
    (void)api.evaluate_confidence(agent, &frame, &confidence);
    (void)api.process(agent, &frame, &result);
    counting.store(false);
    if (steady) {
      ++counts.frames;
      counts.allocations += allocations.load() - before;
      counts.by_agent_code += by_agent_code.load() - before_own;
    }
  }
  api.destroy(agent);
  return counts;
}

std::string name_of(void* address) {
  Dl_info info{};
  if (dladdr(address, &info) == 0) return "?";
  if (info.dli_sname == nullptr) {
    // A hidden symbol (an agent's own code): the library and offset, for
    // `addr2line -f -C -e LIBRARY OFFSET`.
    const auto offset = reinterpret_cast<uintptr_t>(address) -        // NOLINT(*-reinterpret-cast)
                        reinterpret_cast<uintptr_t>(info.dli_fbase);  // NOLINT(*-reinterpret-cast)
    return fmt::format("{}+{:#x}", fs::path(info.dli_fname).filename().string(), offset);
  }
  int status = 0;
  const std::unique_ptr<char, decltype(&std::free)> demangled(
      abi::__cxa_demangle(info.dli_sname, nullptr, nullptr, &status), &std::free);
  return status == 0 && demangled ? demangled.get() : info.dli_sname;
}

// The call sites (the first frame outside the malloc family) that allocated most.
void print_busiest_sites() {
  std::map<std::string, uint64_t> sites;
  const size_t count = std::min(traced.exchange(0), kMaxTraces);
  for (size_t i = 0; i < count; ++i) {
    std::string site;
    for (int depth = 2; depth < kTraceDepth && traces[i][depth] != nullptr; ++depth) {
      site += (site.empty() ? "" : " <- ") + name_of(traces[i][depth]).substr(0, 60);
    }
    ++sites[site];
  }
  std::vector<std::pair<uint64_t, std::string>> ranked;
  ranked.reserve(sites.size());
  for (const auto& [site, n] : sites) ranked.emplace_back(n, site);
  std::sort(ranked.rbegin(), ranked.rend());
  for (size_t i = 0; i < std::min<size_t>(ranked.size(), 25); ++i) {
    std::cout << ranked[i].first << "  " << ranked[i].second << "\n";
  }
}

// Allocations a frame the agent's own code still makes, at most: a ratchet,
// lowered as each agent was fixed, now 0 for every agent (issue 14).
struct Expectation {
  std::string agent;
  double own_per_frame;
};

void PrintTo(const Expectation& expectation, std::ostream* out) {
  *out << expectation.agent;
}

class AgentAllocations : public ::testing::TestWithParam<Expectation> {};

TEST_P(AgentAllocations, NoneInTheSteadyState) {
  if (!MONOCLE_COUNTS_ALLOCATIONS) GTEST_SKIP() << "the sanitizer owns malloc in this build";
  static const SampleFrames frames = decode_sample();
  ASSERT_GT(frames.images.size(), 100U);
  // The counter itself works: one malloc is one allocation (called through a
  // volatile pointer, so the compiler cannot elide it).
  void* (*volatile allocate)(size_t) = std::malloc;
  counting.store(true);
  const uint64_t before = allocations.load();
  std::free(allocate(1000));  // NOLINT(cppcoreguidelines-no-malloc): counts one malloc on purpose
  counting.store(false);
  ASSERT_EQ(allocations.load() - before, 1U) << "malloc is not interposed";

  traced.store(0);
  const Counts counts = steady_state_allocations(GetParam().agent, frames);
  if (tracing != Tracing::off) print_busiest_sites();
  const auto per_frame = [&](uint64_t n) {
    return static_cast<double>(n) / static_cast<double>(std::max<uint64_t>(counts.frames, 1));
  };
  const std::string& agent = GetParam().agent;
  std::cout << agent << ": " << counts.frames << " steady-state frames, "
            << fmt::format("{:.1f}", per_frame(counts.allocations))
            << " allocations a frame in all, "
            << fmt::format("{:.1f}", per_frame(counts.by_agent_code))
            << " asked for by the agent's own code (MONOCLE_TRACE_ALLOCATIONS=own shows where)\n";
  EXPECT_LE(per_frame(counts.by_agent_code), GetParam().own_per_frame)
      << agent << " allocates in its own code on every frame; run with "
      << "MONOCLE_TRACE_ALLOCATIONS=own to see where";
  if (GetParam().own_per_frame == 0.0) {
    EXPECT_EQ(counts.by_agent_code, 0U) << agent;
  }
}

INSTANTIATE_TEST_SUITE_P(ShippedAgents, AgentAllocations,
                         ::testing::Values(Expectation{"optical_flow", 0.0},
                                           Expectation{"appearance_variation", 0.0},
                                           Expectation{"floor_detection", 0.0},
                                           Expectation{"appearance_distance", 0.0}),
                         [](const auto& test) { return test.param.agent; });

}  // namespace
