# The SDK is the only thing a plugin needs: the C ABI headers, the header-only
# C++ helper and the CMake function that builds a well-formed plugin. Installed
# as the monocle CMake package (find_package(monocle): monocle::sdk and
# monocle_add_agent()) and as monocle-sdk.pc for other build systems.
add_library(monocle_sdk INTERFACE)
add_library(monocle::sdk ALIAS monocle_sdk)
set_target_properties(monocle_sdk PROPERTIES EXPORT_NAME sdk)
target_include_directories(monocle_sdk INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)

include(${CMAKE_CURRENT_SOURCE_DIR}/cmake/MonocleAgent.cmake)

install(DIRECTORY include/monocle DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT dev)
# The agent project `monocle new-agent NAME` fills in: with the SDK, since
# what it makes builds against the SDK and nothing else.
install(DIRECTORY template/ DESTINATION ${MONOCLE_INSTALL_SHAREDIR}/template COMPONENT dev)
install(TARGETS monocle_sdk EXPORT monocleTargets COMPONENT dev)
install(EXPORT monocleTargets NAMESPACE monocle:: DESTINATION ${MONOCLE_INSTALL_CMAKEDIR}
  COMPONENT dev)

include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/monocleConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/monocleConfig.cmake
  INSTALL_DESTINATION ${MONOCLE_INSTALL_CMAKEDIR}
  PATH_VARS CMAKE_INSTALL_INCLUDEDIR MONOCLE_INSTALL_PLUGINDIR)
# 0.x: a minor release may change the SDK, so only the same minor version fits.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/monocleConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES
  ${CMAKE_CURRENT_BINARY_DIR}/monocleConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/monocleConfigVersion.cmake
  cmake/MonocleAgent.cmake
  cmake/agent.map
  DESTINATION ${MONOCLE_INSTALL_CMAKEDIR} COMPONENT dev)

# Relative to the .pc file itself, so a relocated prefix still works.
file(RELATIVE_PATH MONOCLE_PC_TO_PREFIX "/prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/prefix")
configure_file(cmake/monocle-sdk.pc.in ${CMAKE_CURRENT_BINARY_DIR}/monocle-sdk.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/monocle-sdk.pc
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig COMPONENT dev)
