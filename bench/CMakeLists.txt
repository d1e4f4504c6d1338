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
# bench_gray_reduction decodes the bundled clip itself.
target_link_libraries(bench_gray_reduction PRIVATE opencv_imgproc opencv_videoio)
target_compile_definitions(bench_gray_reduction PRIVATE MONOCLE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# bench_measure runs clips as `monocle eval` does and re-encodes them itself.
target_link_libraries(bench_measure PRIVATE monocle_eval opencv_imgproc opencv_videoio)
# bench_measure_crop_check compares a kept clip with its source (the test below).
target_link_libraries(bench_measure_crop_check PRIVATE opencv_imgproc opencv_videoio)
if(MONOCLE_BUILD_TESTS)
  # A smoke run of the issue-14 benchmark (the bundled clip, 320x240, 30
  # frames, once; a few seconds): it runs every schedule end to end and prints
  # a table row for the clip and the size's totals. It times nothing.
  add_test(NAME Bench.MeasureQuickPrintsTheTable
    COMMAND bench_measure --quick --plugin-path ${MONOCLE_PLUGIN_OUTPUT_DIR}
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(Bench.MeasureQuickPrintsTheTable PROPERTIES LABELS bench TIMEOUT 120
    PASS_REGULAR_EXPRESSION "\\| 320x240 \\| sample \\| 30 \\|.*\\| 320x240 \\| \\*\\*total, 1 clip\\*\\* \\| 30 \\|.*load average at end")
  # --keep DIR leaves the re-encoded clips and their cameras behind for
  # `monocle run` to replay (docs/performance.md, "F1 at 1280x720"); without
  # it the folder is removed. A kept clip is the source's centre crop to the
  # size's aspect ratio, scaled (square pixels), not the frame stretched: the
  # 4:3 sample at 1280x720 loses rows and keeps its field of view, at 320x320
  # it loses columns and its kept camera the field of view they covered.
  set(_keep ${CMAKE_CURRENT_BINARY_DIR}/measure-keep)
  set(_check $<TARGET_FILE:bench_measure_crop_check>)
  set(_sample ${CMAKE_SOURCE_DIR}/tests/data/sample)
  add_test(NAME Bench.MeasureKeepLeavesTheClips
    COMMAND sh -c "rm -rf '${_keep}' && '$<TARGET_FILE:bench_measure>' --quick --sizes 320x240,1280x720,320x320 --keep '${_keep}' --plugin-path '${MONOCLE_PLUGIN_OUTPUT_DIR}' >/dev/null 2>&1 && test -s '${_keep}/sample.320x240.avi' && '${_check}' '${_sample}/video.avi' '${_keep}/sample.1280x720.avi' '${_sample}/camera.yaml' '${_keep}/sample.1280x720.camera.yaml' && '${_check}' '${_sample}/video.avi' '${_keep}/sample.320x320.avi' '${_sample}/camera.yaml' '${_keep}/sample.320x320.camera.yaml'"
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(Bench.MeasureKeepLeavesTheClips PROPERTIES LABELS bench TIMEOUT 120)
endif()
