# Debian packages with CPack (docs/install.md):
#   cmake --build build && (cd build && cpack -G DEB)
# gives monocle_<version>_<arch>.deb (the host, the shipped agents, the
# default ontology, the sample clip, the docs) and monocle-dev_<version>_<arch>.deb
# (the SDK headers, the CMake package and monocle-sdk.pc), installed under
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
set(CPACK_DEBIAN_DEV_PACKAGE_NAME monocle-dev)
set(CPACK_DEBIAN_DEV_PACKAGE_ARCHITECTURE all)
# The SDK is headers only, but its plugins are loaded by the host it matches.
set(CPACK_DEBIAN_DEV_PACKAGE_DEPENDS "monocle (= ${PROJECT_VERSION})")
set(CPACK_COMPONENT_RUNTIME_DESCRIPTION
    "Monocular obstacle detection by environment-sensitive agents: the host, the shipped agents and the default ontology")
set(CPACK_COMPONENT_DEV_DESCRIPTION
    "SDK to write monocle agent plugins: C ABI headers, C++ helper, CMake package and pkg-config file")
include(CPack)
