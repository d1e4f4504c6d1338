// Where the running monocle code is installed, so that the plugins, the
// agent runner and the default ontology are found relative to it and a
// relocated prefix works. The code is either linked into an executable in
// <prefix>/bin (bin/monocle, the tests in build/bin) or into libmonocle in
// <prefix>/<libdir> (a program that embeds the host); both lead to the same
// <prefix>/bin.
#ifndef MONOCLE_BASE_INSTALL_LAYOUT_HPP
#define MONOCLE_BASE_INSTALL_LAYOUT_HPP

#include <filesystem>

namespace monocle {

// The folder of the monocle executable: the running executable's own when
// this code is linked into it; <libdir>/../bin when it runs from libmonocle
// (the relative path is the build's, CMAKE_INSTALL_LIBDIR to BINDIR). The
// working folder when neither can be read.
std::filesystem::path installed_bin_folder();

// <prefix>/share/monocle beside it: the default ontology (config/) and the
// sample clip (sample/) of an install; the build tree links config/ there.
std::filesystem::path installed_share_folder();

}  // namespace monocle

#endif
