// The commit this binary was built from, for `monocle --version`: the
// checkout's short commit ("-modified" when its work tree had changes,
// "unknown" outside git). Defined in build_commit.cpp, which the build writes
// (cmake/BuildCommit.cmake).
#ifndef MONOCLE_APP_BUILD_COMMIT_HPP
#define MONOCLE_APP_BUILD_COMMIT_HPP

namespace monocle {

extern const char* const kBuildCommit;

}  // namespace monocle

#endif
