// Embeds the monocle host: the installed sample's decisions pulled one at a
// time, then frames of the program's own pushed through the same agents.
#include <monocle/host/host.hpp>

#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

namespace host = monocle::host;

namespace {

void print(const host::Decision& d) {
  std::printf("frame %3llu t=%6.3f %-8s agent=%-20s confidence=%.2f ttc=%s distance=%s\n",
              static_cast<unsigned long long>(d.frame), d.t,
              !d.known     ? "unknown"
              : d.obstacle ? "obstacle"
                           : "clear",
              d.agent.value_or("none").c_str(), d.confidence,
              d.ttc_s ? std::to_string(*d.ttc_s).c_str() : "none",
              d.distance_m ? std::to_string(*d.distance_m).c_str() : "none");
}

}  // namespace

int main() {
  const std::string share = host::installed_share_folder();
  try {
    host::Options options;
    options.ontology = share + "/config/ontology.yaml";
    options.camera_file = share + "/sample/camera.yaml";  // camera height, field of view
    int leads = 0;
    options.on_message = [&](const host::Message& m) { leads += m.concept_name == "leader"; };
    host::Host monocle(options);

    // Pull: the host reads the source, as `monocle run --source` does.
    host::SourceOptions sample;
    sample.source = share + "/sample/video.avi";
    sample.imu = share + "/sample/imu.csv";
    monocle.open(sample);
    while (const std::optional<host::Decision> decision = monocle.next()) print(*decision);
    const host::Summary summary = monocle.finish();
    std::printf("%llu frames, %llu with an obstacle, %d leader messages\n",
                static_cast<unsigned long long>(summary.frames),
                static_cast<unsigned long long>(summary.obstacle_frames), leads);

    // Push: frames of the program's own (a moving ramp), ten a second, level camera.
    constexpr int kWidth = 320, kHeight = 240;
    std::vector<std::uint8_t> pixels(kWidth * kHeight * 3);
    for (int i = 0; i < 20; ++i) {
      for (std::size_t p = 0; p < pixels.size(); ++p)
        pixels[p] = static_cast<std::uint8_t>(p / 3 + i * 4);
      const host::Frame frame{.width = kWidth,
                              .height = kHeight,
                              .stride = kWidth * 3,
                              .data = pixels.data(),
                              .timestamp_s = i * 0.1,
                              .pitch_deg = 0.0,
                              .speed_mps = 0.5};
      if (const std::optional<host::Decision> decision = monocle.push(frame)) print(*decision);
    }
    std::printf("%s", monocle.finish().text.c_str());
  } catch (const host::Error& error) {
    std::fprintf(stderr, "embed: %s\n", error.what());
    return 1;
  }
  return 0;
}
