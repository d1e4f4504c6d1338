# Labelled evaluation: manifests, labels, metrics, reports and pictures. It
# drives the host's session in memory.
monocle_add_role(eval DIR ${CMAKE_CURRENT_SOURCE_DIR} DEPENDS run
  PRIVATE_LIBS yaml-cpp opencv_imgproc)
