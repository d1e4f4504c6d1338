# The synthetic scene renderer (ray-cast scenes with exact depth) as a library
# for its tests and the scenegen executable. Nothing of the host links it.
monocle_add_role(scenegen DIR ${CMAKE_CURRENT_SOURCE_DIR}
  PUBLIC_LIBS opencv_core
  PRIVATE_LIBS opencv_imgproc opencv_imgcodecs opencv_videoio fmt::fmt)
add_executable(scenegen scenegen.cpp)
target_compile_options(scenegen PRIVATE ${MONOCLE_WARNINGS})
target_link_libraries(scenegen PRIVATE monocle_scenegen)
install(TARGETS scenegen RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
