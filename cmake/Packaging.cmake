# Debian packages with CPack (docs/install.md):
#   cmake --build build && (cd build && cpack -G DEB)
# gives monocle_<version>_<arch>.deb (the host, the shipped agents, the
# default ontology, the sample clip, the docs, libmonocle.so.0) and
# monocle-dev_<version>_<arch>.deb (the SDK headers, the host library's header
# and .so link, the CMake package, monocle-sdk.pc and monocle-host.pc), installed under
# /usr. The runtime dependencies are bookworm's libraries the binaries link,
# found by dpkg-shlibdeps.
set(CPACK_PACKAGE_NAME monocle)
set(CPACK_PACKAGE_VENDOR "monocle")
set(CPACK_PACKAGE_CONTACT "monocle developers <monocle@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_GENERATOR DEB)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL runtime dev)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_NAME monocle)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SHLIBDEPS ON)
# libmonocle.so.0 is in monocle: a shlibs file lets dpkg-shlibdeps of another
# package (a program embedding the host) find it; CPack's postinst/postrm run
# ldconfig for it.
set(CPACK_DEBIAN_PACKAGE_GENERATE_SHLIBS ON)
set(CPACK_DEBIAN_PACKAGE_GENERATE_SHLIBS_POLICY ">=")
set(CPACK_DEBIAN_DEV_PACKAGE_NAME monocle-dev)
# Of the machine's architecture: it holds the libmonocle.so link and the CMake
# target of the library. Its plugins and programs need the host it matches.
set(CPACK_DEBIAN_DEV_PACKAGE_DEPENDS "monocle (= ${PROJECT_VERSION})")
set(CPACK_COMPONENT_RUNTIME_DESCRIPTION
    "Monocular obstacle detection by environment-sensitive agents: the host, the shipped agents and the default ontology")
set(CPACK_COMPONENT_DEV_DESCRIPTION
    "SDK to write monocle agent plugins (C ABI headers, C++ helper) and to embed the host (libmonocle's header): CMake package and pkg-config files")
include(CPack)
