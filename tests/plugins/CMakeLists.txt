# Plugins the ABI tests load through the real loader: good ones, and one for
# each way a plugin can be wrong. Each case gets its own folder under
# ${MONOCLE_TEST_PLUGIN_DIR} so a test scans exactly the case it means.
add_custom_target(monocle_test_plugins)

function(monocle_test_plugin target case)
  monocle_add_agent(${target} SOURCES ${ARGN} LIBRARIES opencv_core
                    OUTPUT_DIR ${MONOCLE_TEST_PLUGIN_DIR}/${case})
  add_dependencies(monocle_test_plugins ${target})
endfunction()

# good/: usable agents, including one that fails on purpose.
monocle_test_plugin(monocle_agent_test_good good test_good_agent.cpp)
monocle_test_plugin(monocle_agent_test_failing good test_failing_agent.cpp)

# abi/: refuses the host's ABI range, or answers outside it.
monocle_test_plugin(monocle_agent_refuses_abi abi refuses_abi.cpp)
monocle_test_plugin(monocle_agent_answers_abi_99 abi answers_abi_99.cpp)

# no_entry/: a shared library without the entry point.
monocle_test_plugin(not_a_plugin no_entry not_a_plugin.cpp)

# missing_functions/: a table with NULL entries.
monocle_test_plugin(monocle_agent_missing_functions missing_functions missing_functions.cpp)

# duplicate/: two files declaring the same agent id.
monocle_test_plugin(duplicate_first duplicate test_good_agent.cpp)
monocle_test_plugin(duplicate_second duplicate test_good_agent.cpp)

# undefined/: links despite an unresolved symbol (no -z defs), fails at load.
add_library(monocle_agent_undefined_symbol MODULE undefined_symbol.cpp)
set_target_properties(monocle_agent_undefined_symbol PROPERTIES PREFIX ""
  LIBRARY_OUTPUT_DIRECTORY ${MONOCLE_TEST_PLUGIN_DIR}/undefined)
target_link_libraries(monocle_agent_undefined_symbol PRIVATE monocle::sdk)
add_dependencies(monocle_test_plugins monocle_agent_undefined_symbol)

# garbage/: a file named like a plugin that is not a shared object at all.
add_custom_command(TARGET monocle_test_plugins POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E make_directory ${MONOCLE_TEST_PLUGIN_DIR}/garbage
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/garbage.txt
          ${MONOCLE_TEST_PLUGIN_DIR}/garbage/monocle_agent_garbage.so)

# scheduling/: an agent with steerable confidence and speed that detects
# being called from two threads at once, for the scheduler tests.
monocle_test_plugin(monocle_agent_scheduling_probe scheduling scheduling_probe_agent.cpp)

# geometry/: an agent that echoes ABI revision 2's camera, danger and speed
# and fills its typed distance, focus of expansion and free-space members.
monocle_test_plugin(monocle_agent_geometry_probe geometry geometry_probe_agent.cpp)

# state/: an agent that reports ABI revision 3's state folder, and the same
# agent answering revision 2 (which must not be offered one).
monocle_test_plugin(monocle_agent_state_probe state state_probe_agent.cpp)
monocle_test_plugin(monocle_agent_state_probe_v2 state state_probe_agent.cpp)
target_compile_definitions(monocle_agent_state_probe_v2 PRIVATE STATE_PROBE_REVISION=2)

# frames/: an agent that reports ABI revision 4's derived images (the small
# gray image, a gray image when no agent reads colour), and the same agent
# declaring that it reads only the gray plane.
monocle_test_plugin(monocle_agent_frame_probe frames frame_probe_agent.cpp)
target_link_libraries(monocle_agent_frame_probe PRIVATE opencv_imgproc)
monocle_test_plugin(monocle_agent_frame_probe_gray frames frame_probe_agent.cpp)
target_link_libraries(monocle_agent_frame_probe_gray PRIVATE opencv_imgproc)
target_compile_definitions(monocle_agent_frame_probe_gray PRIVATE FRAME_PROBE_READS=0)

# faulty/: an agent that crashes, hangs or eats memory on a chosen frame, for
# the isolation tests (isolation: process), which put it beside the real agents.
monocle_test_plugin(monocle_agent_test_faulty faulty faulty_agent.cpp)

# raw_throwing/: raw C ABI, no SDK, an exception escaping process().
monocle_test_plugin(monocle_agent_test_raw_throwing raw_throwing raw_throwing_agent.cpp)

# threads/: an agent that reports cv::getNumThreads() of its process, for the
# test that the runner applies host.opencv_threads (isolation: process).
monocle_test_plugin(monocle_agent_threads_probe threads threads_probe_agent.cpp)
