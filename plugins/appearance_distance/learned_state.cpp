#include "learned_state.hpp"

#include <unistd.h>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>

namespace monocle::agents::appearance_distance {
namespace {

constexpr const char* kMagic = "monocle-appearance-distance-state";
constexpr int kFormatVersion = 1;
// Far more than any memory_size a person sets: a count above it is garbage.
constexpr uint64_t kMostExemplars = 1000000;
// exp(+-20): 2e-9 m .. 5e8 m; a log distance outside is not a distance.
constexpr double kMostLogDistance = 20.0;

template <typename Number>
void write_numbers(std::ostream& out, const char* key, const std::vector<Number>& values) {
  out << key;
  for (const Number value : values) out << ' ' << value;
  out << '\n';
}

// Reads the line `key v1 .. vN`; false when the key differs, a value is
// missing or not finite, or more follow.
bool read_numbers(std::istream& in, const std::string& key, size_t count,
                  std::vector<double>& values) {
  std::string line;
  if (!std::getline(in, line)) return false;
  std::istringstream fields(line);
  std::string found;
  if (!(fields >> found) || found != key) return false;
  values.assign(count, 0.0);
  for (double& value : values) {
    if (!(fields >> value) || !std::isfinite(value)) return false;
  }
  std::string rest;
  return !(fields >> rest);
}

// Reads the line `key N` with N an unsigned count.
bool read_count(std::istream& in, const std::string& key, uint64_t& count) {
  std::string line;
  if (!std::getline(in, line)) return false;
  std::istringstream fields(line);
  std::string found;
  std::string rest;
  if (!(fields >> found) || found != key) return false;
  long long value = -1;
  if (!(fields >> value) || value < 0 || (fields >> rest)) return false;
  count = static_cast<uint64_t>(value);
  return true;
}

}  // namespace

void save_learned_state(const std::filesystem::path& file, const LearnedState& state) {
  const ModelSnapshot& model = state.model;
  // The process id keeps two writers (two runs sharing a folder) from
  // writing the same temporary file; the last rename wins, whole.
  std::filesystem::path temporary = file;
  temporary += ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(temporary, std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + temporary.string());
    out.precision(9);  // float features round-trip exactly, doubles nearly
    out << kMagic << ' ' << kFormatVersion << '\n';
    out << "signature " << state.signature << '\n';
    out << "dimension " << model.mean.size() << '\n';
    out << "samples " << model.samples << '\n';
    write_numbers(out, "mean", model.mean);
    write_numbers(out, "m2", model.m2);
    out << "held_out " << state.held_out_errors.size() << '\n';
    write_numbers(out, "errors", state.held_out_errors);
    write_numbers(out, "nearest", state.held_out_nearest);
    out << "exemplars " << model.exemplars.size() << '\n';
    for (const Exemplar& exemplar : model.exemplars) {
      out << exemplar.log_distance;
      for (const float value : exemplar.features) out << ' ' << value;
      out << '\n';
    }
    out << "end\n";
    out.flush();
    if (!out) {
      std::error_code ignored;
      std::filesystem::remove(temporary, ignored);
      throw std::runtime_error("cannot write " + temporary.string());
    }
  }
  std::error_code error;
  std::filesystem::rename(temporary, file, error);
  if (error) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw std::runtime_error("cannot replace " + file.string() + ": " + error.message());
  }
}

std::variant<LearnedState, std::string> load_learned_state(const std::filesystem::path& file,
                                                           const std::string& signature,
                                                           int dimension) {
  std::ifstream in(file);
  if (!in) return "cannot be read";
  std::string line;
  if (!std::getline(in, line) || line.rfind(kMagic, 0) != 0) {
    return "is not an appearance_distance state file";
  }
  if (line != std::string(kMagic) + ' ' + std::to_string(kFormatVersion)) {
    return "has another format version (" + line.substr(std::string(kMagic).size()) + ")";
  }
  LearnedState state;
  if (!std::getline(in, line) || line.rfind("signature ", 0) != 0) return "has no signature";
  state.signature = line.substr(std::string("signature ").size());
  if (state.signature != signature) {
    return "was learnt with other features (" + state.signature + ", now " + signature + ")";
  }
  uint64_t stored_dimension = 0;
  if (!read_count(in, "dimension", stored_dimension) ||
      stored_dimension != static_cast<uint64_t>(dimension)) {
    return "has another feature dimension";
  }
  ModelSnapshot& model = state.model;
  if (!read_count(in, "samples", model.samples)) return "has a bad sample count";
  const auto size = static_cast<size_t>(dimension);
  if (!read_numbers(in, "mean", size, model.mean)) return "has bad feature means";
  if (!read_numbers(in, "m2", size, model.m2)) return "has bad feature variances";
  for (const double m2 : model.m2) {
    if (m2 < 0.0) return "has a negative variance";
  }
  uint64_t held_out = 0;
  if (!read_count(in, "held_out", held_out) || held_out > kMostExemplars) {
    return "has a bad held-out count";
  }
  if (!read_numbers(in, "errors", static_cast<size_t>(held_out), state.held_out_errors)) {
    return "has bad held-out errors";
  }
  if (!read_numbers(in, "nearest", static_cast<size_t>(held_out), state.held_out_nearest)) {
    return "has bad held-out distances";
  }
  for (size_t i = 0; i < state.held_out_errors.size(); ++i) {
    if (state.held_out_errors[i] < 0.0 || state.held_out_nearest[i] < 0.0) {
      return "has a negative held-out figure";
    }
  }
  uint64_t exemplars = 0;
  if (!read_count(in, "exemplars", exemplars) || exemplars > kMostExemplars ||
      exemplars > model.samples) {
    return "has a bad exemplar count";
  }
  model.exemplars.reserve(static_cast<size_t>(exemplars));
  std::vector<double> numbers;
  for (uint64_t i = 0; i < exemplars; ++i) {
    if (!std::getline(in, line)) return "ends before its exemplars do";
    std::istringstream fields(line);
    Exemplar exemplar;
    double log_distance = 0.0;
    if (!(fields >> log_distance) || !std::isfinite(log_distance) ||
        std::fabs(log_distance) > kMostLogDistance) {
      return "has a bad distance in exemplar " + std::to_string(i + 1);
    }
    exemplar.log_distance = static_cast<float>(log_distance);
    exemplar.features.resize(size);
    for (float& value : exemplar.features) {
      double number = 0.0;
      if (!(fields >> number) || !std::isfinite(number)) {
        return "has a bad feature in exemplar " + std::to_string(i + 1);
      }
      value = static_cast<float>(number);
    }
    std::string rest;
    if (fields >> rest) return "has too many features in exemplar " + std::to_string(i + 1);
    model.exemplars.push_back(std::move(exemplar));
  }
  if (!std::getline(in, line) || line != "end") return "does not end where it should";
  return state;
}

}  // namespace monocle::agents::appearance_distance
