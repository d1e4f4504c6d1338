#include "default_config.hpp"

#include <monocle/base/install_layout.hpp>

#include <cstdio>
#include <system_error>

namespace monocle::app {

std::filesystem::path choose_config(const std::optional<std::string>& given, bool quiet) {
  if (given.has_value()) return *given;
  std::error_code error;
  const std::filesystem::path local = "monocle.yaml";
  std::filesystem::path chosen = std::filesystem::is_regular_file(local, error)
                                     ? local
                                     : installed_share_folder() / "config" / "ontology.yaml";
  if (!quiet) {
    std::fprintf(stderr, "monocle: no --config given; using %s%s\n", chosen.string().c_str(),
                 chosen == local ? " (the working folder's)" : " (the installed default)");
  }
  return chosen;
}

}  // namespace monocle::app
