// The ABI's growth rule, proven on grown headers: this executable is built
// against a copy of sdk/include in which every growable struct has one more
// trailing member (`uint64_t growth_probe`) and MONOCLE_ABI_VERSION is 2, the
// headers of a future revision (tests/abi/GrowHeaders.cmake). The host roles
// it needs (base, plugin, messages, agent) are compiled into it from source
// against those headers. It checks both directions:
//   - host newer than plugin: the frozen revision-1 fixture loads and runs,
//     and a table or descriptor below revision 1 is refused;
//   - plugin newer than host: an SDK agent called with a frame and a result
//     of exactly the revision-1 size reads and writes nothing past them.
#include <monocle/agent/agent_instance.hpp>
#include <monocle/messages/message_space.hpp>
#include <monocle/plugin/plugin_library.hpp>
#include <monocle/sdk/agent_plugin.hpp>

#include <gtest/gtest.h>
#include <spdlog/sinks/ringbuffer_sink.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#ifndef MONOCLE_ABI_GROWN_FOR_TESTS
#error "test_abi_growth.cpp must be built against the grown headers (tests/abi/CMakeLists.txt)"
#endif

// revision 1's sizeof(): its size rounded up to the struct's alignment, the
// tail padding included (what a revision-1 side sets struct_size to).
template <typename Struct>
constexpr std::size_t revision_one_sizeof(std::size_t revision_one_size) {
  return (revision_one_size + alignof(Struct) - 1) / alignof(Struct) * alignof(Struct);
}
#define MONOCLE_GREW_PAST_REVISION_ONE(type, size_v1) \
  static_assert(offsetof(type, growth_probe) >= revision_one_sizeof<type>(size_v1))

// Every growable struct grew, after revision 1's tail padding.
MONOCLE_GREW_PAST_REVISION_ONE(monocle_frame, MONOCLE_FRAME_SIZE_V1);
MONOCLE_GREW_PAST_REVISION_ONE(monocle_result, MONOCLE_RESULT_SIZE_V1);
MONOCLE_GREW_PAST_REVISION_ONE(monocle_message, MONOCLE_MESSAGE_SIZE_V1);
MONOCLE_GREW_PAST_REVISION_ONE(monocle_host, MONOCLE_HOST_SIZE_V1);
MONOCLE_GREW_PAST_REVISION_ONE(monocle_agent_descriptor, MONOCLE_AGENT_DESCRIPTOR_SIZE_V1);
MONOCLE_GREW_PAST_REVISION_ONE(monocle_agent_api, MONOCLE_AGENT_API_SIZE_V1);
static_assert(monocle::kHostAbiMax == MONOCLE_ABI_VERSION);  // the grown revision

namespace {

std::filesystem::path test_plugin(const std::string& folder, const std::string& file) {
  return std::filesystem::path(MONOCLE_TEST_PLUGIN_DIR) / folder / file;
}

// Every declared parameter at its default, as the ontology binding would give.
monocle::AgentSettings default_settings(const monocle::AgentSchema& schema) {
  monocle::AgentSettings settings;
  settings.id = schema.id;
  for (const monocle::ParamSpec& spec : schema.params) {
    settings.params.push_back(
        monocle::ParamValue{spec.key, spec.type, spec.default_number, spec.default_text, true});
  }
  return settings;
}

// A uniform GRAY8 image and a frame over it, filled the way this (grown) host
// fills frames: struct_size is the grown size and the new member is set.
struct GrayFrame {
  GrayFrame(int width, int height, uint8_t level, uint64_t sequence)
      : pixels(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), level) {
    std::memset(&frame, 0, sizeof(frame));
    frame.struct_size = sizeof(frame);
    frame.sequence = sequence;
    frame.timestamp_s = static_cast<double>(sequence) / 10.0;
    frame.gray = monocle_image_view{pixels.data(), width, height, width, MONOCLE_PIXEL_GRAY8};
    frame.image = frame.gray;
    frame.growth_probe = 0xFEEDFACEU;
  }
  std::vector<uint8_t> pixels;
  monocle_frame frame{};
};

// Captures the host log so the fixture's log lines can be checked.
class LogCapture {
 public:
  LogCapture()
      : sink_(std::make_shared<spdlog::sinks::ringbuffer_sink_mt>(256)),
        previous_(spdlog::default_logger()) {
    auto logger = std::make_shared<spdlog::logger>("abi_growth", sink_);
    logger->set_level(spdlog::level::trace);
    logger->set_pattern("%v");
    spdlog::set_default_logger(logger);
  }
  LogCapture(const LogCapture&) = delete;
  LogCapture& operator=(const LogCapture&) = delete;
  LogCapture(LogCapture&&) = delete;
  LogCapture& operator=(LogCapture&&) = delete;
  ~LogCapture() { spdlog::set_default_logger(previous_); }

  [[nodiscard]] bool saw(const std::string& line) const {
    const std::vector<std::string> lines = sink_->last_formatted();
    return std::any_of(lines.begin(), lines.end(), [&](const std::string& logged) {
      return logged.find(line) != std::string::npos;
    });
  }

 private:
  std::shared_ptr<spdlog::sinks::ringbuffer_sink_mt> sink_;
  std::shared_ptr<spdlog::logger> previous_;
};

// ---------------------------------------------------------------------------
// Host newer than the plugin.

TEST(AbiGrowth, GrownHostLoadsAndRunsTheFrozenRevisionOnePlugin) {
  const LogCapture log;
  const auto plugin =
      monocle::PluginLibrary::load(test_plugin("frozen_v1", "monocle_agent_frozen_v1.so"));

  // The table and descriptor are the host's normalised copies: what the
  // plugin's struct_size covers, the grown member zero.
  const monocle_agent_api& api = plugin->api();
  EXPECT_EQ(api.struct_size, MONOCLE_AGENT_API_SIZE_V1);
  EXPECT_LT(api.struct_size, sizeof(monocle_agent_api));
  EXPECT_EQ(api.abi_version, 1U);
  EXPECT_EQ(api.growth_probe, 0U);
  EXPECT_NE(api.create, nullptr);
  EXPECT_NE(api.on_message, nullptr);
  EXPECT_NE(api.last_error, nullptr);
  ASSERT_EQ(api.descriptor, &plugin->descriptor());
  EXPECT_GE(api.descriptor->struct_size, MONOCLE_AGENT_DESCRIPTOR_SIZE_V1);
  EXPECT_LT(api.descriptor->struct_size, sizeof(monocle_agent_descriptor));
  EXPECT_EQ(api.descriptor->growth_probe, 0U);

  const monocle::AgentSchema& schema = plugin->schema();
  EXPECT_EQ(schema.id, "frozen_v1");
  EXPECT_EQ(schema.name, "Frozen revision-1 fixture");
  EXPECT_EQ(schema.version, "1.0.0");
  EXPECT_EQ(schema.abi_version, 1U);
  ASSERT_EQ(schema.params.size(), 3U);
  EXPECT_EQ(schema.params[0].key, "dark_below");
  EXPECT_DOUBLE_EQ(schema.params[0].default_number, 100.0);
  EXPECT_EQ(schema.params[1].key, "ttc_s");
  EXPECT_EQ(schema.params[1].unit, "s");
  EXPECT_EQ(schema.params[2].type, MONOCLE_PARAM_BOOL);

  monocle::MessageSpace space;
  auto agent = std::make_unique<monocle::AgentInstance>(plugin, default_settings(schema), space, 3);
  EXPECT_TRUE(log.saw("[frozen_v1] frozen_v1 ready"));

  const GrayFrame dark(80, 40, 30, 4);
  float confidence = 0.0F;
  const monocle::CallOutcome evaluated = agent->evaluate_confidence(dark.frame, confidence);
  ASSERT_TRUE(evaluated.ok) << evaluated.error;
  EXPECT_FLOAT_EQ(confidence, 0.6F);

  monocle_result result;
  std::memset(&result, 0xAB, sizeof(result));
  const monocle::CallOutcome processed = agent->process(dark.frame, result);
  ASSERT_TRUE(processed.ok) << processed.error;
  EXPECT_EQ(result.struct_size, sizeof(monocle_result));
  EXPECT_EQ(result.obstacle, 1);  // mean 30 < dark_below 100
  EXPECT_FLOAT_EQ(result.confidence, 0.75F);
  EXPECT_EQ(result.has_ttc, 1);
  EXPECT_DOUBLE_EQ(result.ttc_s, 2.5);
  EXPECT_EQ(result.has_region, 1);
  EXPECT_EQ(result.region.x, 20);
  EXPECT_EQ(result.region.y, 10);
  EXPECT_EQ(result.region.width, 40);
  EXPECT_EQ(result.region.height, 20);
  ASSERT_EQ(result.value_count, 2U);
  EXPECT_STREQ(result.values[0].name, "mean_gray");
  EXPECT_DOUBLE_EQ(result.values[0].value, 30.0);
  EXPECT_STREQ(result.values[1].name, "messages_seen");
  EXPECT_DOUBLE_EQ(result.values[1].value, 0.0);
  EXPECT_EQ(result.growth_probe, 0U);  // zero-filled by the host, unknown to the plugin
  EXPECT_TRUE(log.saw("[frozen_v1] frame 4: mean gray 30"));

  // The revision-1 message it posted reached the message space intact.
  const std::vector<monocle::Message> posted = space.drain();
  ASSERT_EQ(posted.size(), 1U);
  EXPECT_EQ(posted[0].sender, "frozen_v1");
  EXPECT_TRUE(posted[0].is_broadcast());
  EXPECT_EQ(posted[0].performative, MONOCLE_INFORM);
  EXPECT_EQ(posted[0].concept_name, "mean_gray");
  EXPECT_DOUBLE_EQ(posted[0].value, 30.0);
  EXPECT_EQ(posted[0].frame, 4U);

  // A grown message delivered to it arrives (it reads what it knows).
  agent->deliver(monocle::Message{"host", "frozen_v1", MONOCLE_INFORM, "hello", "", 1.0, 4});
  const GrayFrame bright(80, 40, 200, 5);
  ASSERT_TRUE(agent->process(bright.frame, result).ok);
  EXPECT_EQ(result.obstacle, 0);
  EXPECT_EQ(result.has_ttc, 1);
  EXPECT_TRUE(std::isinf(result.ttc_s));
  ASSERT_EQ(result.value_count, 2U);
  EXPECT_DOUBLE_EQ(result.values[1].value, 1.0);
  EXPECT_EQ(result.growth_probe, 0U);

  agent.reset();  // destroy()
  EXPECT_TRUE(log.saw("[frozen_v1] frozen_v1 destroyed"));
  EXPECT_EQ(agent, nullptr);
}

TEST(AbiGrowth, FunctionTableBelowRevisionOneIsRefusedNamingTheSizes) {
  try {
    (void)monocle::PluginLibrary::load(test_plugin("below_v1", "monocle_agent_below_v1_table.so"));
    FAIL() << "loaded a function table below revision 1";
  } catch (const monocle::PluginLoadError& error) {
    EXPECT_EQ(error.failure(), monocle::PluginLoadFailure::missing_functions);
    const std::string expected =
        "function table struct_size " + std::to_string(offsetof(monocle_agent_api, last_error)) +
        " is smaller than revision 1's " + std::to_string(MONOCLE_AGENT_API_SIZE_V1) + " bytes";
    EXPECT_NE(error.detail().find(expected), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("monocle_agent_below_v1_table.so"), std::string::npos);
  }
}

TEST(AbiGrowth, DescriptorBelowRevisionOneIsRefusedNamingTheSizes) {
  try {
    (void)monocle::PluginLibrary::load(
        test_plugin("below_v1", "monocle_agent_below_v1_descriptor.so"));
    FAIL() << "loaded a descriptor below revision 1";
  } catch (const monocle::PluginLoadError& error) {
    EXPECT_EQ(error.failure(), monocle::PluginLoadFailure::bad_descriptor);
    const std::string expected = "descriptor struct_size " +
                                 std::to_string(offsetof(monocle_agent_descriptor, param_count)) +
                                 " is smaller than revision 1's " +
                                 std::to_string(MONOCLE_AGENT_DESCRIPTOR_SIZE_V1) + " bytes";
    EXPECT_NE(error.detail().find(expected), std::string::npos) << error.what();
  }
}

// ---------------------------------------------------------------------------
// Plugin newer than the host: an SDK agent built against the grown headers.

struct ProbeSeen {
  uint64_t frame_probe = 1;  // the frame's growth_probe as the agent saw it
  bool frame_has_probe = true;
  uint32_t frame_struct_size = 0;
  int posts = 0;
  int logs = 0;
  int clock_reads = 0;
};
ProbeSeen seen;  // NOLINT(cppcoreguidelines-avoid-non-const-global-variables): test probe

class ProbeAgent final : public monocle::sdk::Agent {
 public:
  ProbeAgent(const monocle::sdk::Host& host, const monocle::sdk::Params& /*params*/)
      : host_(host) {}

  float evaluate_confidence(const monocle_frame& frame) override {
    seen.frame_probe = frame.growth_probe;
    seen.frame_has_probe = MONOCLE_STRUCT_HAS(&frame, monocle_frame, growth_probe);
    seen.frame_struct_size = frame.struct_size;
    return 0.5F;
  }

  void process(const monocle_frame& frame, monocle::sdk::Result& result) override {
    seen.frame_probe = frame.growth_probe;
    result.set_obstacle(true);
    result.set_confidence(0.9F);
    result.set_ttc(3.0);
    result.set_region(1, 2, 3, 4);
    result.add_value("seq", static_cast<double>(frame.sequence));
    // A member the host does not know: must never reach it.
    result.raw().growth_probe = 0x1122334455667788U;
    host_.post(MONOCLE_INFORM, "probe", 1.0, frame.sequence);
    host_.info("processed");
  }

 private:
  monocle::sdk::Host host_;
};

const monocle_agent_descriptor kProbeDescriptor = [] {
  monocle_agent_descriptor descriptor{};
  descriptor.struct_size = sizeof(monocle_agent_descriptor);
  descriptor.id = "probe";
  descriptor.name = "Probe";
  descriptor.version = "0.0.1";
  descriptor.description = "Grown-header SDK agent.";
  return descriptor;
}();

void count_log(const monocle_host* /*self*/, int32_t /*level*/, const char* /*message*/) {
  ++seen.logs;
}
monocle_status count_post(const monocle_host* /*self*/, const monocle_message* /*message*/) {
  ++seen.posts;
  return MONOCLE_OK;
}
int64_t count_clock(const monocle_host* /*self*/) {
  ++seen.clock_reads;
  return 42;
}

// A host table as a revision-1 host fills it.
monocle_host revision_one_host() {
  monocle_host host;
  std::memset(&host, 0, sizeof(host));
  host.struct_size = MONOCLE_HOST_SIZE_V1;
  host.abi_version = 1;
  host.log = &count_log;
  host.post_message = &count_post;
  host.now_ns = &count_clock;
  return host;
}

constexpr uint8_t kFrameGuard = 0xAB;
constexpr uint8_t kResultGuard = 0xCD;
constexpr std::size_t kGuardBytes = 64;

TEST(AbiGrowth, SdkAgentReadsAndWritesOnlyTheRevisionOneSizeAnOlderHostGives) {
  seen = ProbeSeen{};
  const monocle_agent_api* api =
      monocle::sdk::detail::Adapter<ProbeAgent>::table(&kProbeDescriptor);
  const monocle_host host = revision_one_host();
  monocle_agent* agent = nullptr;
  ASSERT_EQ(api->create(&host, nullptr, 0, &agent), MONOCLE_OK);
  ASSERT_NE(agent, nullptr);

  // A frame of exactly revision 1's size, then guard bytes where the grown
  // members would be.
  std::vector<uint8_t> pixels(std::size_t{16} * 8, 50);
  alignas(monocle_frame) std::array<uint8_t, sizeof(monocle_frame) + kGuardBytes> frame_bytes{};
  frame_bytes.fill(kFrameGuard);
  {
    monocle_frame v1;
    std::memset(&v1, 0, sizeof(v1));
    v1.struct_size = MONOCLE_FRAME_SIZE_V1;
    v1.sequence = 9;
    v1.gray = monocle_image_view{pixels.data(), 16, 8, 16, MONOCLE_PIXEL_GRAY8};
    v1.image = v1.gray;
    std::memcpy(frame_bytes.data(), &v1, MONOCLE_FRAME_SIZE_V1);
  }
  const auto* frame = reinterpret_cast<const monocle_frame*>(frame_bytes.data());

  float confidence = 0.0F;
  ASSERT_EQ(api->evaluate_confidence(agent, frame, &confidence), MONOCLE_OK)
      << api->last_error(agent);
  EXPECT_FLOAT_EQ(confidence, 0.5F);
  EXPECT_EQ(seen.frame_probe, 0U);  // zero, not the guard bytes past the host's frame
  EXPECT_FALSE(seen.frame_has_probe);
  EXPECT_EQ(seen.frame_struct_size, MONOCLE_FRAME_SIZE_V1);  // the host's

  // A result of exactly revision 1's size, zero-filled as the host does, then
  // guard bytes.
  alignas(monocle_result) std::array<uint8_t, sizeof(monocle_result) + kGuardBytes>
      result_bytes{};  // all past V1 is guard
  result_bytes.fill(kResultGuard);
  std::memset(result_bytes.data(), 0, MONOCLE_RESULT_SIZE_V1);
  const auto result_size = static_cast<uint32_t>(MONOCLE_RESULT_SIZE_V1);
  std::memcpy(result_bytes.data(), &result_size, sizeof(result_size));
  auto* result = reinterpret_cast<monocle_result*>(result_bytes.data());

  ASSERT_EQ(api->process(agent, frame, result), MONOCLE_OK) << api->last_error(agent);
  EXPECT_EQ(seen.frame_probe, 0U);
  EXPECT_TRUE(std::all_of(result_bytes.begin() + MONOCLE_RESULT_SIZE_V1, result_bytes.end(),
                          [](uint8_t byte) { return byte == kResultGuard; }))
      << "the agent wrote past the host's result";
  EXPECT_TRUE(std::all_of(frame_bytes.begin() + MONOCLE_FRAME_SIZE_V1, frame_bytes.end(),
                          [](uint8_t byte) { return byte == kFrameGuard; }));
  // The revision-1 fields are filled; struct_size is still the host's.
  EXPECT_EQ(result->struct_size, MONOCLE_RESULT_SIZE_V1);
  EXPECT_EQ(result->obstacle, 1);
  EXPECT_FLOAT_EQ(result->confidence, 0.9F);
  EXPECT_EQ(result->has_ttc, 1);
  EXPECT_DOUBLE_EQ(result->ttc_s, 3.0);
  EXPECT_EQ(result->has_region, 1);
  EXPECT_EQ(result->region.x, 1);
  EXPECT_EQ(result->region.height, 4);
  ASSERT_EQ(result->value_count, 1U);
  EXPECT_STREQ(result->values[0].name, "seq");
  EXPECT_DOUBLE_EQ(result->values[0].value, 9.0);
  EXPECT_EQ(seen.posts, 1);
  EXPECT_EQ(seen.logs, 1);

  // Below revision 1 is refused, with the sizes in last_error().
  std::array<uint8_t, sizeof(monocle_frame)> tiny{};
  const auto tiny_size = static_cast<uint32_t>(offsetof(monocle_frame, gray));
  std::memcpy(tiny.data(), &tiny_size, sizeof(tiny_size));
  EXPECT_EQ(api->evaluate_confidence(agent, reinterpret_cast<const monocle_frame*>(tiny.data()),
                                     &confidence),
            MONOCLE_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(std::string(api->last_error(agent)).find("is smaller than revision 1's"),
            std::string::npos)
      << api->last_error(agent);

  api->destroy(agent);
}

TEST(AbiGrowth, SdkHostCallsOnlyTheServicesTheHostTableCovers) {
  seen = ProbeSeen{};
  monocle_host host = revision_one_host();
  const monocle::sdk::Host full(&host);
  full.info("hello");
  EXPECT_TRUE(full.post(MONOCLE_INFORM, "x", 0.0, 0));
  EXPECT_EQ(full.now_ns(), 42);
  EXPECT_EQ(seen.logs, 1);
  EXPECT_EQ(seen.posts, 1);
  EXPECT_EQ(seen.clock_reads, 1);

  // A table that ends before post_message: only log may be called.
  host.struct_size = static_cast<uint32_t>(offsetof(monocle_host, post_message));
  const monocle::sdk::Host short_host(&host);
  short_host.info("hello");
  EXPECT_FALSE(short_host.post(MONOCLE_INFORM, "x", 0.0, 0));
  EXPECT_EQ(short_host.now_ns(), 0);
  EXPECT_EQ(seen.logs, 2);
  EXPECT_EQ(seen.posts, 1);
  EXPECT_EQ(seen.clock_reads, 1);
}

}  // namespace
