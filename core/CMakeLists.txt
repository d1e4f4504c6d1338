# The host, one folder and one static library per role of the paper's
# architecture. Each role's public headers live in <role>/include/monocle/<role>/
# and its sources in <role>/src/; a role sees only the headers of the roles it
# links, so the compiler itself refuses an include that runs upward. The
# layering, bottom to top (tools/check-layers.sh checks it too):
#
#   base                       diagnostics, CPU clock, JSON-lines files
#   plugin                     loading agent shared libraries through the C ABI
#   isolation                  agents in child processes: the runner, its channel,
#                              frames in shared memory (docs/reliability.md)
#   ontology                   the YAML file, parsed and bound to the plugins
#   messages                   the message space and its sinks
#   hardware                   the hardware agent: frame sources, orientation
#   inputs                     live orientation and speed (--imu, --odometry on an
#                              MQTT topic over Paho or a UDP port over Asio),
#                              behind hardware's LiveFeed interface
#   agent                      a live agent instance and its per-frame report
#   schedule | decide          when and where agents run | the arbiter
#   output | view              decisions and the run summary as JSON | pictures
#                              of decisions: the overlay video, drawing shared
#                              with the evaluation's plots
#   publish                    decisions sent to a robot (--publish, MQTT over Paho)
#   live                       the live view (--serve): page, WebSockets, Foxglove
#   run                        host setup and the session: frames in, decisions out
#   host | app                 libmonocle, the session for programs that embed the
#                              host (one public header) | the monocle executable
#                              (links run and tools/eval)

# monocle_add_role(<role> [DIR <folder>] [DEPENDS <role>...]
#                  [PUBLIC_LIBS <lib>...] [PRIVATE_LIBS <lib>...])
# Defines monocle_<role> (alias monocle::<role>) from <folder>/src/*.cpp with
# <folder>/include as its public include folder. DEPENDS names lower roles.
function(monocle_add_role role)
  cmake_parse_arguments(ARG "" "DIR" "DEPENDS;PUBLIC_LIBS;PRIVATE_LIBS" ${ARGN})
  if(NOT ARG_DIR)
    set(ARG_DIR ${CMAKE_CURRENT_SOURCE_DIR}/${role})
  endif()
  file(GLOB _sources CONFIGURE_DEPENDS ${ARG_DIR}/src/*.cpp)
  add_library(monocle_${role} STATIC ${_sources})
  add_library(monocle::${role} ALIAS monocle_${role})
  target_include_directories(monocle_${role} PUBLIC ${ARG_DIR}/include PRIVATE ${ARG_DIR}/src)
  target_compile_options(monocle_${role} PRIVATE ${MONOCLE_WARNINGS})
  # A role's sources share their heavy third-party headers (OpenCV, spdlog,
  # nlohmann/json): compiled as one unit they are parsed once, which keeps a
  # fresh build as fast as before the split into roles.
  set_target_properties(monocle_${role} PROPERTIES UNITY_BUILD ${MONOCLE_UNITY_BUILD})
  list(TRANSFORM ARG_DEPENDS PREPEND monocle_)
  target_link_libraries(monocle_${role}
    PUBLIC ${ARG_DEPENDS} ${ARG_PUBLIC_LIBS}
    PRIVATE ${ARG_PRIVATE_LIBS})
endfunction()

# spdlog is public from the bottom up: every role logs through the one
# process-wide registry of the compiled library, and anything that includes
# spdlog's headers must see the same configuration (SPDLOG_COMPILED_LIB).
monocle_add_role(base
  PUBLIC_LIBS monocle::sdk spdlog::spdlog nlohmann_json::nlohmann_json)
# Where the executable is, from libmonocle (base/install_layout.hpp).
target_compile_definitions(monocle_base PRIVATE MONOCLE_LIBDIR_TO_BINDIR="${MONOCLE_LIBDIR_TO_BINDIR}")
target_link_libraries(monocle_base PRIVATE ${CMAKE_DL_LIBS})
monocle_add_role(plugin DEPENDS base
  PRIVATE_LIBS Boost::filesystem ${CMAKE_DL_LIBS})
monocle_add_role(ontology DEPENDS base plugin
  PRIVATE_LIBS yaml-cpp)
monocle_add_role(messages DEPENDS base)
# The concrete frame sources are in the media module (below); the role keeps
# the interface, the choice of source and what every source shares.
monocle_add_role(hardware DEPENDS base
  PUBLIC_LIBS opencv_core)
# Live --imu / --odometry: Paho's MQTT client and Boost.Asio stay in this
# role; the frame source sees only hardware/live_value.hpp's LiveFeed.
monocle_add_role(inputs DEPENDS hardware
  PRIVATE_LIBS PahoMqttCpp::paho-mqttpp3 Boost::headers Threads::Threads)
# Mechanism for agents out of process; the runner executable is built beside
# bin/monocle, where the host looks for it.
monocle_add_role(isolation DEPENDS base plugin)
add_executable(monocle-agent-runner ${CMAKE_CURRENT_SOURCE_DIR}/isolation/runner/runner_main.cpp)
target_compile_options(monocle-agent-runner PRIVATE ${MONOCLE_WARNINGS})
# opencv_core for cv::setNumThreads (host.opencv_threads): the plugins it
# loads link it anyway, so it costs the runner no start time.
target_link_libraries(monocle-agent-runner PRIVATE monocle_isolation opencv_core)
monocle_add_role(agent DEPENDS plugin isolation ontology messages)
monocle_add_role(schedule DEPENDS agent
  PUBLIC_LIBS Threads::Threads
  PRIVATE_LIBS Boost::headers opencv_core)
monocle_add_role(decide DEPENDS agent)
monocle_add_role(output DEPENDS decide)
# The overlay's video writer and the picture codecs are the media module's.
monocle_add_role(view DEPENDS decide
  PUBLIC_LIBS opencv_core
  PRIVATE_LIBS opencv_imgproc)
# The Paho MQTT client stays in this role: the others see only the
# DecisionPublisher interface and the factory.
monocle_add_role(publish DEPENDS output
  PRIVATE_LIBS PahoMqttCpp::paho-mqttpp3)
# The live view (--serve): Boost.Beast's HTTP and WebSocket server, header-only,
# on threads of its own; the page is embedded in the library at build time.
monocle_add_role(live DEPENDS decide messages view
  PUBLIC_LIBS opencv_core
  PRIVATE_LIBS Boost::headers Threads::Threads)
set(_live_page ${CMAKE_CURRENT_BINARY_DIR}/live_page.cpp)
add_custom_command(OUTPUT ${_live_page}
  COMMAND ${CMAKE_COMMAND} -DIN=${CMAKE_CURRENT_SOURCE_DIR}/live/assets/index.html
    -DOUT=${_live_page} -DNAMESPACE=monocle::live_detail -DFUNCTION=live_page_html
    -P ${CMAKE_SOURCE_DIR}/cmake/EmbedFile.cmake
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/live/assets/index.html ${CMAKE_SOURCE_DIR}/cmake/EmbedFile.cmake
  COMMENT "Embedding the live view's page")
target_sources(monocle_live PRIVATE ${_live_page})
set_source_files_properties(${_live_page} PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
# The media module, lib/monocle/libmonocle_media.so: what needs OpenCV's
# videoio and imgcodecs and GStreamer (some 220 shared objects, a quarter of a
# second to load), opened by the hardware and view roles the first time a
# run needs it (base/media_module.hpp), so that check, plugins and --version
# start without them. It implements interfaces of those roles (their src/
# headers); only its two tables are exported.
file(GLOB _media_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/media/src/*.cpp)
add_library(monocle_media MODULE ${_media_sources}
  # Pure logic the hardware role keeps (and tests); the video source uses it too.
  ${CMAKE_CURRENT_SOURCE_DIR}/hardware/src/video_end.cpp)
target_include_directories(monocle_media PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/media/src
  ${CMAKE_CURRENT_SOURCE_DIR}/hardware/include ${CMAKE_CURRENT_SOURCE_DIR}/hardware/src
  ${CMAKE_CURRENT_SOURCE_DIR}/view/src)
target_compile_options(monocle_media PRIVATE ${MONOCLE_WARNINGS})
target_link_libraries(monocle_media PRIVATE monocle_base opencv_core opencv_imgproc
  opencv_imgcodecs opencv_videoio PkgConfig::GSTREAMER)
set_target_properties(monocle_media PROPERTIES
  OUTPUT_NAME monocle_media PREFIX lib
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib/monocle
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
  UNITY_BUILD ${MONOCLE_UNITY_BUILD})
target_link_options(monocle_media PRIVATE -Wl,--exclude-libs,ALL -Wl,-z,defs)
# GLib's macros (MIN, MAX, TRUE, ...) stay out of the module's other sources.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/media/src/gstreamer_pipeline.cpp
  PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
# Whatever opens a source or writes a picture (bin/monocle, libmonocle, the
# tests) needs the module beside it; building the roles builds it first.
add_dependencies(monocle_hardware monocle_media)
add_dependencies(monocle_view monocle_media)
install(TARGETS monocle_media LIBRARY DESTINATION lib/monocle COMPONENT runtime)

monocle_add_role(run DEPENDS hardware inputs schedule decide output view publish live
  PRIVATE_LIBS opencv_core)

file(GLOB MONOCLE_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/*.cpp)
add_executable(monocle ${MONOCLE_APP_SOURCES})
target_compile_options(monocle PRIVATE ${MONOCLE_WARNINGS})
target_link_libraries(monocle PRIVATE monocle_run monocle_eval Boost::program_options)
# `isolation: process` agents need the runner beside the host.
add_dependencies(monocle monocle-agent-runner)
# What `monocle --version` names: the project version and, from a git
# checkout, the commit the binary was built from, read at every build
# (cmake/BuildCommit.cmake; nothing is fetched).
set(_build_commit_source ${CMAKE_CURRENT_BINARY_DIR}/build_commit.cpp)
add_custom_target(monocle_build_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUT=${_build_commit_source}
    -P ${CMAKE_SOURCE_DIR}/cmake/BuildCommit.cmake
  BYPRODUCTS ${_build_commit_source}
  COMMENT "Reading the commit for monocle --version")
target_sources(monocle PRIVATE ${_build_commit_source})
target_include_directories(monocle PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/app)
add_dependencies(monocle monocle_build_commit)
target_compile_definitions(monocle PRIVATE MONOCLE_VERSION="${PROJECT_VERSION}")

install(TARGETS monocle monocle-agent-runner RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  COMPONENT runtime)

# libmonocle: the session (open a source or push frames, run the agents, get
# decisions) for a program that embeds the host (docs/embedding.md). Its one
# header, host/include/monocle/host/host.hpp, needs only the standard
# library; the role libraries are linked inside, and only the header's API
# is exported (hidden visibility, --exclude-libs for the archives, and the
# version script for what the compiler would still export).
file(GLOB MONOCLE_HOST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/host/src/*.cpp)
add_library(monocle_host SHARED ${MONOCLE_HOST_SOURCES})
add_library(monocle::host ALIAS monocle_host)
set(_host_map ${CMAKE_CURRENT_SOURCE_DIR}/host/libmonocle.map)
# In the libdir of the build tree too, so that it finds bin/ (the runner)
# and lib/monocle/plugins the way the installed one does (base/install_layout.hpp).
set_target_properties(monocle_host PROPERTIES
  OUTPUT_NAME monocle EXPORT_NAME host VERSION ${PROJECT_VERSION} SOVERSION 0
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}
  LINK_DEPENDS ${_host_map})
target_compile_definitions(monocle_host PRIVATE MONOCLE_HOST_BUILDING)
target_compile_options(monocle_host PRIVATE ${MONOCLE_WARNINGS})
target_include_directories(monocle_host
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/host/include>
         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/host/src)
target_link_libraries(monocle_host PRIVATE monocle_run opencv_imgproc)
target_link_options(monocle_host PRIVATE -Wl,--exclude-libs,ALL -Wl,-z,defs
  -Wl,--version-script=${_host_map})
add_dependencies(monocle_host monocle-agent-runner)

install(TARGETS monocle_host EXPORT monocleTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT runtime NAMELINK_COMPONENT dev)
install(FILES host/include/monocle/host/host.hpp
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/monocle/host COMPONENT dev)
# Relative to the .pc file itself, so a relocated prefix still works (as monocle-sdk.pc).
file(RELATIVE_PATH MONOCLE_PC_TO_PREFIX "/prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/prefix")
configure_file(host/monocle-host.pc.in ${CMAKE_CURRENT_BINARY_DIR}/monocle-host.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/monocle-host.pc
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig COMPONENT dev)
