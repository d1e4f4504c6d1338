# Tools around the host: the evaluation library (`monocle eval` links it, the
# host does not) and the synthetic scene renderer (its own executable).
add_subdirectory(eval)
add_subdirectory(scenegen)
