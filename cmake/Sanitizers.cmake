# Sanitized builds of the project's own code (docs/reliability.md, "Sanitizers
# and fuzzing"). Included before any target is defined, so the flags reach
# every target of this tree alike: the host, its roles, the runner, the shipped
# and test plugins and the tests. A plugin is dlopen()ed into the host, so it
# must carry the same sanitizer runtime as the host that loads it. Third-party
# libraries (OpenCV, yaml-cpp, spdlog, Boost) are Debian's and stay as they are.
#
#   -DMONOCLE_SANITIZE=address,undefined    build-asan (tools/run-tests.sh --asan)
#   -DMONOCLE_SANITIZE=thread               build-tsan (tools/run-tests.sh --tsan)
#   -DMONOCLE_FUZZ=ON (clang)               build-fuzz (tools/run-tests.sh --fuzz)
set(MONOCLE_SANITIZE "" CACHE STRING
    "Sanitizers for the project's own targets: address,undefined or thread (empty: none)")
option(MONOCLE_FUZZ "Build only the libFuzzer harnesses of tests/fuzz (clang)" OFF)

if(MONOCLE_SANITIZE AND MONOCLE_FUZZ)
  message(FATAL_ERROR "MONOCLE_FUZZ brings its own sanitizers; leave MONOCLE_SANITIZE empty")
endif()

if(MONOCLE_SANITIZE)
  if(NOT MONOCLE_SANITIZE MATCHES "^(address,undefined|undefined,address|address|undefined|thread)$")
    message(FATAL_ERROR "MONOCLE_SANITIZE=${MONOCLE_SANITIZE}: use address,undefined or thread")
  endif()
  # Frame pointers give whole stacks in every report, also through code
  # built without them; undefined behaviour stops the test (a report that
  # lets the run go on is easy to miss in a passing suite).
  set(_monocle_sanitize_flags -fsanitize=${MONOCLE_SANITIZE} -fno-omit-frame-pointer)
  if(MONOCLE_SANITIZE MATCHES "undefined")
    list(APPEND _monocle_sanitize_flags -fno-sanitize-recover=undefined)
  endif()
  add_compile_options(${_monocle_sanitize_flags})
  add_link_options(-fsanitize=${MONOCLE_SANITIZE})
endif()

if(MONOCLE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "MONOCLE_FUZZ needs clang's libFuzzer: -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Coverage feedback and ASan/UBSan for every library a harness links; the
  # harnesses add -fsanitize=fuzzer (libFuzzer's main) at link time.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined
                      -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# The runtime options every test runs with (ctest's ENVIRONMENT, inherited by
# the monocle processes and agent runners a test starts), so that
# `ctest --test-dir build-asan` behaves as tools/run-tests.sh does. Each
# report ends the process with a failing status and a whole stack; the
# suppression files hold third-party findings only, each with its reason.
set(MONOCLE_SANITIZER_TEST_ENV "")
set(_monocle_supp ${CMAKE_SOURCE_DIR}/tools/sanitizers)
if(MONOCLE_SANITIZE MATCHES "address")
  list(APPEND MONOCLE_SANITIZER_TEST_ENV
    "ASAN_OPTIONS=detect_leaks=1:halt_on_error=1:strict_init_order=1:check_initialization_order=1:detect_stack_use_after_return=1"
    "LSAN_OPTIONS=suppressions=${_monocle_supp}/lsan.supp:print_suppressions=0"
    # Opening a source, Debian's OpenCV also probes its gPhoto2 backend
    # (DSLR cameras), whose gp_camera_autodetect leaks 22 KB per process
    # (libusb device lists, through a port module it has unloaded by exit,
    # so no suppression can name it). No test uses a gPhoto2 camera.
    "OPENCV_VIDEOIO_PRIORITY_GPHOTO2=0")
endif()
if(MONOCLE_SANITIZE MATCHES "undefined")
  list(APPEND MONOCLE_SANITIZER_TEST_ENV
    "UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1:suppressions=${_monocle_supp}/ubsan.supp")
endif()
if(MONOCLE_SANITIZE STREQUAL "thread")
  list(APPEND MONOCLE_SANITIZER_TEST_ENV
    "TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1:suppressions=${_monocle_supp}/tsan.supp"
    # OpenCV's parallel_for_ bodies run serially in the caller: TSan cannot
    # see the synchronisation inside Debian's (uninstrumented) TBB, so its
    # worker threads only bring false reports (tools/sanitizers/tsan.supp),
    # and monocle's own threads are what these tests are for.
    "OPENCV_FOR_THREADS_NUM=1")
endif()
