# One test executable per file (spdlog's habit: one tests/test_<feature>.cpp
# per feature), all registered with CTest through gtest_discover_tests.
include(GoogleTest)

set(MONOCLE_TEST_PLUGIN_DIR ${CMAKE_BINARY_DIR}/test-plugins)

function(monocle_add_test source)
  get_filename_component(_name ${source} NAME_WE)
  add_executable(${_name} ${source})
  target_compile_options(${_name} PRIVATE ${MONOCLE_WARNINGS})
  target_link_libraries(${_name} PRIVATE GTest::gtest GTest::gtest_main ${ARGN})
  target_compile_definitions(${_name} PRIVATE
    MONOCLE_SHARED_DATA_DIR="${MONOCLE_SHARED_DATA_DIR}"
    MONOCLE_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    MONOCLE_BINARY_DIR="${CMAKE_BINARY_DIR}"
    MONOCLE_PLUGIN_DIR="${MONOCLE_PLUGIN_OUTPUT_DIR}"
    MONOCLE_TEST_PLUGIN_DIR="${MONOCLE_TEST_PLUGIN_DIR}"
    MONOCLE_HOST_BINARY="$<TARGET_FILE:monocle>")
  set(_environment
    "GLIBC_TUNABLES=glibc.malloc.mmap_threshold=67108864:glibc.malloc.trim_threshold=268435456"
    "XDG_DATA_HOME=${CMAKE_BINARY_DIR}/test-xdg-data" "MONOCLE_PLUGIN_PATH="
    ${MONOCLE_SANITIZER_TEST_ENV})
  if(_name IN_LIST MONOCLE_TESTS_EXPECTING_SIGSEGV AND MONOCLE_SANITIZE)
    # These tests crash a plugin on purpose and check that the process dies
    # of SIGSEGV (139, "killed by signal 11"); the sanitizer's own SEGV
    # handler would turn that into a report and exit status 1 (ASan) or 66
    # (TSan). The fault is the test's, not a finding.
    list(TRANSFORM _environment REPLACE "^([AT]SAN_OPTIONS)=(.*)$" "\\1=\\2:handle_segv=0")
  endif()
  # The environment reaches each discovered test as `env VAR=value... test`:
  # gtest_discover_tests(PROPERTIES ENVIRONMENT "A;B;C") keeps only the first
  # variable (the others become stray property names), which had silently
  # dropped XDG_DATA_HOME and MONOCLE_PLUGIN_PATH= from every GoogleTest test.
  set_target_properties(${_name} PROPERTIES CROSSCOMPILING_EMULATOR "env;${_environment}")
  if(_name MATCHES "${MONOCLE_THREADED_TESTS}")
    add_dependencies(monocle_threaded_tests ${_name})
    gtest_discover_tests(${_name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS threads)
  else()
    gtest_discover_tests(${_name} DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

# The tests of code that runs on several threads (the schedulers, the message
# space between agents, agents in child processes): the ThreadSanitizer build
# (tools/run-tests.sh --tsan) builds and runs only these, by label.
set(MONOCLE_THREADED_TESTS
  "^test_(scheduler_.*|agent_isolation|isolation_.*|agent_instance|agents_together|hang_guard_.*)$")
add_custom_target(monocle_threaded_tests)
set(MONOCLE_TESTS_EXPECTING_SIGSEGV test_isolation_faults test_agent_isolation)

# Helpers shared by the tests: frames from cv::Mat, synthetic scenes.
file(GLOB _support_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_library(monocle_test_support STATIC ${_support_sources})
target_include_directories(monocle_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_compile_options(monocle_test_support PRIVATE ${MONOCLE_WARNINGS})
target_link_libraries(monocle_test_support PUBLIC monocle::sdk monocle_plugin_common ${OpenCV_LIBS} GTest::gtest
  nlohmann_json::nlohmann_json)
target_compile_definitions(monocle_test_support PRIVATE MONOCLE_HOST_BINARY="$<TARGET_FILE:monocle>"
  MONOCLE_TEST_PLUGIN_DIR="${MONOCLE_TEST_PLUGIN_DIR}" MONOCLE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# Test plugins built through the real ABI (good and deliberately broken ones).
add_subdirectory(plugins)
# The ABI's growth rule: frozen revision-1 fixtures and a grown-header host.
add_subdirectory(abi)

# Host unit and end-to-end tests: link the host library (test_eval_* the
# evaluation library, test_scene_* the scene renderer and yaml-cpp to read
# what it writes, test_host_library the shared libmonocle).
file(GLOB _real_plugin_dirs LIST_DIRECTORIES true ${CMAKE_SOURCE_DIR}/plugins/*)
file(GLOB _unit_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/test_*.cpp)
foreach(_src IN LISTS _unit_tests)
  get_filename_component(_name ${_src} NAME_WE)
  set(_support monocle_test_support)
  if(_name MATCHES "^test_eval_")
    set(_libraries monocle_eval)
  elseif(_name MATCHES "^test_scene_")
    set(_libraries monocle_scenegen yaml-cpp)
  elseif(_name STREQUAL "test_host_library")
    # Only libmonocle and its public header, as an embedding program has
    # them (OpenCV decodes the frames it pushes; nlohmann/json compares lines).
    set(_libraries monocle_host opencv_videoio nlohmann_json::nlohmann_json)
    set(_support)
  else()
    set(_libraries monocle_run)
  endif()
  monocle_add_test(${_src} ${_libraries} ${_support})
  add_dependencies(${_name} monocle monocle_test_plugins)
  if(_name STREQUAL "test_decision_freshness")
    add_dependencies(${_name} scenegen)  # renders the clips it runs
  endif()
  # End-to-end tests use the real agents from the default plugin folder.
  foreach(_plugin_dir IN LISTS _real_plugin_dirs)
    get_filename_component(_agent ${_plugin_dir} NAME)
    if(TARGET monocle_agent_${_agent})
      add_dependencies(${_name} monocle_agent_${_agent})
    endif()
  endforeach()
endforeach()

# Agent tests: tests/agents/<agent_id>/test_*.cpp link that agent's
# implementation library (monocle_agent_<agent_id>_impl) and the test support.
file(GLOB _agent_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/agents/*)
foreach(_dir IN LISTS _agent_dirs)
  if(IS_DIRECTORY ${_dir})
    get_filename_component(_agent ${_dir} NAME)
    file(GLOB _agent_tests CONFIGURE_DEPENDS ${_dir}/test_*.cpp)
    # Helpers of an agent's tour tests: the other .cpp files of its folder.
    file(GLOB _tour_helpers CONFIGURE_DEPENDS ${_dir}/*.cpp)
    list(FILTER _tour_helpers EXCLUDE REGEX "/test_[^/]*\\.cpp$")
    foreach(_src IN LISTS _agent_tests)
      monocle_add_test(${_src} monocle_agent_${_agent}_impl monocle_test_support)
      get_filename_component(_name ${_src} NAME_WE)
      # test_*_tours render generated scenarios in memory (the scene
      # generator's library), so a clean clone needs no rendered clips.
      if(_name MATCHES "_tours$")
        target_sources(${_name} PRIVATE ${_tour_helpers})
        target_include_directories(${_name} PRIVATE ${_dir})
        target_link_libraries(${_name} PRIVATE monocle_scenegen)
      endif()
      # Some agent tests also load the built plugin through the real ABI.
      add_dependencies(${_name} monocle_agent_${_agent})
    endforeach()
  endif()
endforeach()

# ABI header compiles as C11 (and as C++ through every other test).
add_library(monocle_abi_c_check OBJECT abi_c_check.c)
target_compile_options(monocle_abi_c_check PRIVATE -Wall -Wextra -Wpedantic -Werror)
target_link_libraries(monocle_abi_c_check PRIVATE monocle::sdk)

# A plugin built out of tree from sdk/ alone, dropped in beside the real
# agents and enabled in a YAML file, through the real binary.
add_test(NAME OutOfTreePlugin.BuildsFromSdkAloneAndRuns
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/out_of_tree_plugin.sh ${CMAKE_SOURCE_DIR}
          $<TARGET_FILE:monocle> ${MONOCLE_PLUGIN_OUTPUT_DIR}
          ${CMAKE_SOURCE_DIR}/tests/data/sample/video.avi)

# --version, plugins and check load no videoio, imgcodecs or GStreamer (the
# media module, core/media, is opened only by what needs it); a run does.
add_test(NAME StartUp.CommandsWithoutASourceLoadNoMediaLibraries
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/start_libraries.sh ${CMAKE_SOURCE_DIR}
          $<TARGET_FILE:monocle>)

# The commit `monocle --version` names is read at every build.
add_test(NAME Version.BuildCommitFollowsTheCheckout
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/build_commit.sh ${CMAKE_SOURCE_DIR})

# `cmake --install` into a prefix: layout, relocation, the installed default
# ontology, and an agent built against the installed CMake package.
add_test(NAME Install.TreeRunsRelocatedAndBuildsAnAgent
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_tree.sh ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR})

# `monocle new-agent` from an installed prefix: the generated project builds
# against the installed package, passes its own tests and runs beside the
# shipped agents through MONOCLE_PLUGIN_PATH.
add_test(NAME Install.NewAgentBuildsTestsAndRunsBesideTheShippedOnes
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/new_agent.sh ${CMAKE_BINARY_DIR})

# The .deb packages: built with cpack, installed with apt-get, run, purged
# (as root only; skipped elsewhere).
add_test(NAME Install.DebianPackagesInstallRunAndPurge
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/deb_package.sh ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR})
set_tests_properties(Install.DebianPackagesInstallRunAndPurge PROPERTIES SKIP_RETURN_CODE 77
  RUN_SERIAL ON)

# The architecture's layering (core/CMakeLists.txt): no include runs upward,
# sdk/ knows nothing of the host, plugins see only sdk/, plugins/common and
# OpenCV. The second test proves the check fails when a rule is broken.
add_test(NAME Layering.NoUpwardIncludes COMMAND ${CMAKE_SOURCE_DIR}/tools/check-layers.sh)
add_test(NAME Layering.CheckCatchesEveryKindOfViolation
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_layers_catches_violations.sh ${CMAKE_SOURCE_DIR})

# The code in .clang-format's style (tools/lint.sh), and the check failing on
# a line off it.
add_test(NAME Lint.FormatIsClean COMMAND ${CMAKE_SOURCE_DIR}/tools/lint.sh)
add_test(NAME Lint.CheckCatchesAMisformattedLine
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/lint_catches_violations.sh ${CMAKE_SOURCE_DIR})

# The decision lines of a real run against docs/schema/decision.schema.json,
# and lines broken on purpose against it, which must fail (python3-jsonschema).
add_test(NAME OutputSchema.SampleDecisionsValidate
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/decision_schema.sh ${CMAKE_SOURCE_DIR}
          $<TARGET_FILE:monocle> ${MONOCLE_PLUGIN_OUTPUT_DIR} valid)
add_test(NAME OutputSchema.RevisionTwoFieldsValidate
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/decision_schema_revision_two.sh ${CMAKE_SOURCE_DIR}
          $<TARGET_FILE:monocle> ${MONOCLE_TEST_PLUGIN_DIR}/geometry)
add_test(NAME OutputSchema.BrokenLinesFailValidation
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/decision_schema.sh ${CMAKE_SOURCE_DIR}
          $<TARGET_FILE:monocle> ${MONOCLE_PLUGIN_OUTPUT_DIR} broken)

# The progress line of `monocle run`: on a (pseudo-)terminal made by
# util-linux `script` it ends at the sample's 150 frames; with stderr a file,
# or with --quiet, there is none.
add_test(NAME RunProgress.OnATerminalOnly
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/progress_on_terminal.sh ${CMAKE_SOURCE_DIR}
          $<TARGET_FILE:monocle> ${MONOCLE_PLUGIN_OUTPUT_DIR})

# --publish against a real mosquitto the test starts on a free loopback port
# (Debian mosquitto, mosquitto-clients): every decision arrives in order and
# equal to its line, a broker killed mid-run is reconnected to, an absent one
# does not stop the run, a bad URL exits 2.
add_test(NAME MqttPublish.RealBrokerInOrderReconnectsAndSurvivesItsLoss
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mqtt_publish.sh ${CMAKE_SOURCE_DIR}
          $<TARGET_FILE:monocle> ${MONOCLE_PLUGIN_OUTPUT_DIR})

# Live --imu over MQTT (a real mosquitto on a loopback port) and --odometry
# over UDP through the real binary: fresh samples used with their ages,
# unknown after the timeout, counted in the summary; a broker away at the
# start and lost mid-run survived; bad addresses exit 2.
add_test(NAME LiveInputs.MqttImuAndUdpOdometryAgesTimeoutsAndCounts
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/live_inputs.sh ${CMAKE_SOURCE_DIR}
          $<TARGET_FILE:monocle> ${MONOCLE_PLUGIN_OUTPUT_DIR})

# The live view (monocle run --serve) from outside, through the real binary,
# plugins and sample clip: Foxglove's own client library subscribes and gets
# decisions and a picture; headless Chromium (Debian's, driven by
# playwright-core) loads the page, sees a picture and the decision change, and
# leaves a screenshot in the build tree. Node.js and the npm packages of
# tests/web are installed by tools/install-deps.sh; each test says so when
# they are missing, and kills its monocle process however it ends.
find_program(MONOCLE_NODE node)
if(MONOCLE_NODE)
  add_test(NAME LiveView.FoxgloveClientGetsDecisionsAndAPicture
    COMMAND ${MONOCLE_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/web/foxglove_client.test.mjs
            $<TARGET_FILE:monocle> ${CMAKE_SOURCE_DIR} ${MONOCLE_PLUGIN_OUTPUT_DIR})
  add_test(NAME LiveView.BrowserShowsAPictureAndTheDecisionChanging
    COMMAND ${MONOCLE_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/web/browser.test.mjs
            $<TARGET_FILE:monocle> ${CMAKE_SOURCE_DIR} ${MONOCLE_PLUGIN_OUTPUT_DIR}
            ${CMAKE_BINARY_DIR}/test-artefacts/live-view.png)
  file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/test-artefacts)
  set_tests_properties(LiveView.FoxgloveClientGetsDecisionsAndAPicture
    LiveView.BrowserShowsAPictureAndTheDecisionChanging PROPERTIES LABELS web TIMEOUT 180)
else()
  message(STATUS "node not found: the live view's web tests (label web) are left out; "
                 "run tools/install-deps.sh")
endif()

# Every fenced command and YAML block of README.md and docs/ runs against the
# built tree, or carries a visible no-run line with its reason
# (tests/docs_examples.py, docs/architecture.md "Examples that run"); and
# the check fails, naming page and line, when an example is broken.
add_test(NAME Docs.EveryExampleRunsOrSaysWhyNot
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs_examples.py --source ${CMAKE_SOURCE_DIR}
          --build ${CMAKE_BINARY_DIR})
add_test(NAME Docs.ABrokenExampleFailsNamingPageAndLine
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/docs_examples_fail.sh ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR})

# No user plugin folder or MONOCLE_PLUGIN_PATH of the machine's leaks into a
# test: the shell tests get the same environment as the GoogleTest ones.
get_property(_shell_tests DIRECTORY PROPERTY TESTS)
foreach(_test IN LISTS _shell_tests)
  set_property(TEST ${_test} APPEND PROPERTY ENVIRONMENT
    "XDG_DATA_HOME=${CMAKE_BINARY_DIR}/test-xdg-data" "MONOCLE_PLUGIN_PATH="
    ${MONOCLE_SANITIZER_TEST_ENV})
endforeach()

# The packaging tests install and run the build as a user would get it: a
# sanitized build is not that (its binaries need the sanitizer runtime and
# its options), and they test CMake's and cpack's install rules, not code.
# The sanitized suite leaves them out by this label (tools/run-tests.sh).
# So are the docs' examples: they install, build agents and run benchmarks,
# which a sanitized build (no benchmarks) does not have.
set_tests_properties(Install.TreeRunsRelocatedAndBuildsAnAgent
  Install.NewAgentBuildsTestsAndRunsBesideTheShippedOnes
  Install.DebianPackagesInstallRunAndPurge PROPERTIES LABELS packaging)
set_tests_properties(Docs.EveryExampleRunsOrSaysWhyNot Docs.ABrokenExampleFailsNamingPageAndLine
  PROPERTIES LABELS "packaging;docs")
# About 5 minutes on a busy 2-core machine (every example in turn; the
# benchmarks' are the longest): more than run-tests.sh's default timeout.
set_tests_properties(Docs.EveryExampleRunsOrSaysWhyNot PROPERTIES TIMEOUT 1200)
