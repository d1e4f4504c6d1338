// What appearance_distance learnt survives the run: saved into the host's
// state folder (ABI revision 3) when the agent is destroyed, loaded when the
// next one is created. A corrupt, truncated or foreign file is a logged
// warning and a fresh start, never a crash; an older host offers no folder
// and nothing is written.
#include "appearance_distance_agent.hpp"
#include "descriptor.hpp"
#include "learned_state.hpp"
#include "synthetic_views.hpp"

#include "default_params.hpp"
#include "host_process.hpp"
#include "test_frame.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using monocle::agents::appearance_distance::appearance_distance_descriptor;
using monocle::agents::appearance_distance::AppearanceDistanceAgent;
using monocle::agents::appearance_distance::kStateFileName;

// A host table as the real host fills it, its log lines collected.
class FakeHost {
 public:
  explicit FakeHost(std::string folder, uint32_t struct_size = sizeof(monocle_host))
      : folder_(std::move(folder)) {
    table_.struct_size = struct_size;
    table_.abi_version = MONOCLE_ABI_VERSION;
    table_.host_data = this;
    table_.log = [](const monocle_host* self, int32_t level, const char* message) {
      auto* host = static_cast<FakeHost*>(self->host_data);
      host->lines_.push_back(std::to_string(level) + " " + message);
    };
    table_.state_dir = [](const monocle_host* self) -> const char* {
      const auto* host = static_cast<const FakeHost*>(self->host_data);
      return host->folder_.empty() ? nullptr : host->folder_.c_str();
    };
  }
  FakeHost(const FakeHost&) = delete;
  FakeHost& operator=(const FakeHost&) = delete;
  FakeHost(FakeHost&&) = delete;
  FakeHost& operator=(FakeHost&&) = delete;
  ~FakeHost() = default;

  [[nodiscard]] monocle::sdk::Host host() const { return monocle::sdk::Host(&table_); }
  [[nodiscard]] std::string warnings() const {
    std::string text;
    for (const std::string& line : lines_) {
      if (line.rfind(std::to_string(MONOCLE_LOG_WARN), 0) == 0) text += line + "\n";
    }
    return text;
  }

 private:
  std::string folder_;
  monocle_host table_{};
  std::vector<std::string> lines_;
};

double walk_distance(int i) {
  return 0.6 + 3.4 * (0.5 + 0.5 * std::sin(i * 0.37));
}

void teach_walk(AppearanceDistanceAgent& agent, int frames) {
  for (int i = 0; i <= frames; ++i) {
    const monocle::test::TestFrame frame(monocle::test::box_view(walk_distance(i)),
                                         static_cast<uint64_t>(i), i / 15.0, 0.0F);
    (void)agent.evaluate_confidence(frame.frame());
    monocle_message message{};
    message.struct_size = sizeof(message);
    message.sender = "optical_flow";
    message.performative = MONOCLE_INFORM;
    message.frame = static_cast<uint64_t>(i);
    message.concept_name = "obstacle";
    message.value = 0.9;
    agent.on_message(message);
    message.concept_name = "distance";
    message.value = walk_distance(i);
    agent.on_message(message);
  }
}

double predict(const AppearanceDistanceAgent& agent, double distance_m) {
  const monocle::test::TestFrame frame(monocle::test::box_view(distance_m, 7), 0, 0.0, 0.0F);
  monocle::agents::appearance_distance::AppearanceFeatures features(
      monocle::agents::appearance_distance::read_settings(
          monocle::test::DefaultParams(appearance_distance_descriptor()).params())
          .features);
  const auto values = features.compute(frame.frame());
  const auto prediction = agent.model().predict(*values);
  return prediction.has_value() ? prediction->distance_m : NAN;
}

class AppearanceDistanceState : public ::testing::Test {
 protected:
  // Teaches an agent 40 frames and destroys it: the state file is written.
  void learn_and_save() {
    const FakeHost host(dir_.path().string());
    auto agent = std::make_unique<AppearanceDistanceAgent>(host.host(), params_.params());
    teach_walk(*agent, 40);
    samples_ = agent->model().samples();
    exemplars_ = agent->model().size();
    checks_ = agent->held_out().count();
    prediction_ = predict(*agent, 1.2);
    confidence_ = agent->confidence();
    agent.reset();
    EXPECT_EQ(host.warnings(), "");
    ASSERT_TRUE(fs::exists(file()));
  }
  [[nodiscard]] fs::path file() const { return dir_ / kStateFileName; }
  void replace_file(const std::string& text) const { monocle::test::write_text(file(), text); }
  [[nodiscard]] std::string file_text() const {
    std::ifstream in(file());
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  }

  monocle::test::TempDir dir_;
  monocle::test::DefaultParams params_{appearance_distance_descriptor()};
  uint64_t samples_ = 0;
  size_t exemplars_ = 0;
  size_t checks_ = 0;
  double prediction_ = 0.0;
  double confidence_ = 0.0;
};

TEST_F(AppearanceDistanceState, RoundTripGivesTheSameModel) {
  learn_and_save();
  ASSERT_GT(exemplars_, 30U);
  const FakeHost host(dir_.path().string());
  const AppearanceDistanceAgent loaded(host.host(), params_.params());
  EXPECT_EQ(host.warnings(), "");
  EXPECT_EQ(loaded.model().samples(), samples_);
  EXPECT_EQ(loaded.model().size(), exemplars_);
  EXPECT_EQ(loaded.held_out().count(), checks_);
  EXPECT_NEAR(predict(loaded, 1.2), prediction_, 1e-4);
  EXPECT_NEAR(loaded.confidence(), confidence_, 1e-6);
  EXPECT_GT(loaded.confidence(), 0.0) << "a loaded agent speaks from its first frame";
  // No temporary file is left beside it.
  int files = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(dir_.path())) ++files;
  EXPECT_EQ(files, 1);
}

TEST_F(AppearanceDistanceState, CorruptTruncatedOrForeignFilesAreAWarningAndAFreshStart) {
  learn_and_save();
  const std::string good = file_text();
  std::string garbled = good;
  garbled.replace(garbled.find("exemplars "), 12, "exemplars x");
  std::string nan_feature = good;
  nan_feature.replace(nan_feature.rfind("end\n") - 3, 2, "na");
  const std::vector<std::pair<std::string, std::string>> cases{
      {"garbage",
       "\x7f"
       "ELF not a state at all\n"},
      {"empty", ""},
      {"truncated", good.substr(0, good.size() / 2)},
      {"garbled count", garbled},
      {"not a number", nan_feature},
      {"other version", "monocle-appearance-distance-state 99\n"},
  };
  for (const auto& [what, text] : cases) {
    SCOPED_TRACE(what);
    replace_file(text);
    const FakeHost host(dir_.path().string());
    const AppearanceDistanceAgent agent(host.host(), params_.params());
    EXPECT_EQ(agent.model().size(), 0U);
    EXPECT_EQ(agent.confidence(), 0.0);
    EXPECT_NE(host.warnings().find("starting fresh"), std::string::npos) << host.warnings();
    EXPECT_FALSE(fs::exists(file())) << "moved aside, so the end of the run cannot overwrite it";
    EXPECT_EQ(monocle::test::read_text(fs::path(file().string() + ".rejected")), text);
  }
  // Learnt with other features: not comparable, so not used.
  replace_file(good);
  monocle::test::DefaultParams other(appearance_distance_descriptor());
  other.set("grid_rows", 3);
  const FakeHost host(dir_.path().string());
  const AppearanceDistanceAgent agent(host.host(), other.params());
  EXPECT_EQ(agent.model().size(), 0U);
  EXPECT_NE(host.warnings().find("other features"), std::string::npos) << host.warnings();
}

TEST_F(AppearanceDistanceState, AnOlderHostOffersNoFolderAndNothingIsWritten) {
  // A revision-2 host's table ends at now_ns.
  const FakeHost host(dir_.path().string(), MONOCLE_SIZE_THROUGH(monocle_host, now_ns));
  EXPECT_FALSE(host.host().state_dir().has_value());
  {
    AppearanceDistanceAgent agent(host.host(), params_.params());
    EXPECT_FALSE(agent.state_file().has_value());
    teach_walk(agent, 10);
  }
  EXPECT_FALSE(fs::exists(file()));
  // A revision-3 host that keeps no state says NULL.
  const FakeHost stateless("");
  EXPECT_FALSE(stateless.host().state_dir().has_value());
}

}  // namespace
