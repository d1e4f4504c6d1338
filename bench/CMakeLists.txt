file(GLOB _bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(_src IN LISTS _bench_sources)
  get_filename_component(_name ${_src} NAME_WE)
  add_executable(${_name} ${_src})
  target_compile_options(${_name} PRIVATE ${MONOCLE_WARNINGS})
  target_link_libraries(${_name} PRIVATE monocle_run)
endforeach()
# bench_isolation scales the sample to 640x480 itself.
target_link_libraries(bench_isolation PRIVATE opencv_imgproc opencv_videoio)
# bench_cell_statistics times appearance_variation's own classes.
target_link_libraries(bench_cell_statistics PRIVATE monocle_agent_appearance_variation_impl
  opencv_imgproc opencv_videoio)
target_include_directories(bench_cell_statistics PRIVATE ${CMAKE_SOURCE_DIR}/plugins/appearance_variation)
target_compile_definitions(bench_cell_statistics PRIVATE MONOCLE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# bench_measure runs clips as `monocle eval` does and re-encodes them itself.
target_link_libraries(bench_measure PRIVATE monocle_eval opencv_imgproc opencv_videoio)
if(MONOCLE_BUILD_TESTS)
  # A smoke run of the issue-14 benchmark (the bundled clip, 320x240, 30
  # frames, once; a few seconds): it runs every schedule end to end and prints
  # a table row for the clip and the size's totals. It times nothing.
  add_test(NAME Bench.MeasureQuickPrintsTheTable
    COMMAND bench_measure --quick --plugin-path ${MONOCLE_PLUGIN_OUTPUT_DIR}
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(Bench.MeasureQuickPrintsTheTable PROPERTIES LABELS bench TIMEOUT 120
    PASS_REGULAR_EXPRESSION "\\| 320x240 \\| sample \\| 30 \\|.*\\| 320x240 \\| \\*\\*total, 1 clip\\*\\* \\| 30 \\|.*load average at end")
  # --keep DIR leaves the re-encoded clip behind for `monocle run` to replay
  # (docs/performance.md, "F1 at 1280x720"); without it the folder is removed.
  set(_keep ${CMAKE_CURRENT_BINARY_DIR}/measure-keep)
  add_test(NAME Bench.MeasureKeepLeavesTheClips
    COMMAND sh -c "rm -rf '${_keep}' && '$<TARGET_FILE:bench_measure>' --quick --keep '${_keep}' --plugin-path '${MONOCLE_PLUGIN_OUTPUT_DIR}' >/dev/null 2>&1 && test -s '${_keep}/sample.320x240.avi'"
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(Bench.MeasureKeepLeavesTheClips PROPERTIES LABELS bench TIMEOUT 120)
endif()
