// Which ontology a command uses when --config is not given: ./monocle.yaml
// when the working folder has one (a project of the user's), else the
// installed default, found relative to the monocle executable like the
// plugins (../share/monocle/config/ontology.yaml), so a relocated install
// works. The build tree mirrors an install: build/share/monocle/config links
// to the source's config/.
#ifndef MONOCLE_APP_DEFAULT_CONFIG_HPP
#define MONOCLE_APP_DEFAULT_CONFIG_HPP

#include <filesystem>
#include <optional>
#include <string>

namespace monocle::app {

// `given` when set; else the default above, named on stderr (unless `quiet`)
// so the user knows which file ran.
std::filesystem::path choose_config(const std::optional<std::string>& given, bool quiet);

}  // namespace monocle::app

#endif
