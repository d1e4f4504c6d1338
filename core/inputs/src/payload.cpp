#include "monocle/inputs/payload.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <optional>
#include <stdexcept>

namespace monocle {
namespace {

// The payload as a JSON object; throws std::invalid_argument saying why not.
nlohmann::json object_of(std::string_view payload) {
  nlohmann::json json = nlohmann::json::parse(payload, nullptr, false);
  if (json.is_discarded()) throw std::invalid_argument("not JSON");
  if (!json.is_object()) throw std::invalid_argument("not a JSON object");
  return json;
}

// The field as a finite number within -limit..limit; none when absent and
// optional; throws std::invalid_argument otherwise.
std::optional<double> number(const nlohmann::json& object, const char* name, double limit,
                             bool required) {
  const auto field = object.find(name);
  if (field == object.end() || field->is_null()) {
    if (required) throw std::invalid_argument(fmt::format("no \"{}\"", name));
    return std::nullopt;
  }
  if (!field->is_number()) throw std::invalid_argument(fmt::format("\"{}\" is not a number", name));
  const double value = field->get<double>();
  if (!std::isfinite(value)) throw std::invalid_argument(fmt::format("\"{}\" is not finite", name));
  if (std::abs(value) > limit) {
    throw std::invalid_argument(
        fmt::format("\"{}\" {} is outside -{}..{}", name, value, limit, limit));
  }
  return value;
}

constexpr double kAnyTime = 1e12;  // seconds: a sender's clock may start anywhere

}  // namespace

OrientationPayload parse_orientation_payload(std::string_view payload) {
  try {
    const nlohmann::json object = object_of(payload);
    Sample<Orientation> sample;
    sample.t = *number(object, "t", kAnyTime, true);
    sample.value.pitch_deg = static_cast<float>(*number(object, "pitch_deg", 90.0, true));
    sample.value.roll_deg =
        static_cast<float>(number(object, "roll_deg", 180.0, false).value_or(0.0));
    return sample;
  } catch (const std::exception& error) {
    return std::string(error.what());
  }
}

SpeedPayload parse_speed_payload(std::string_view payload) {
  try {
    const nlohmann::json object = object_of(payload);
    Sample<double> sample;
    sample.t = *number(object, "t", kAnyTime, true);
    sample.value = *number(object, "speed_mps", 100.0, true);
    return sample;
  } catch (const std::exception& error) {
    return std::string(error.what());
  }
}

}  // namespace monocle
