# A program that embeds the monocle host (docs/embedding.md):
#   cmake -S docs/examples/embed -B /tmp/embed-build -DCMAKE_PREFIX_PATH=<prefix>
#   cmake --build /tmp/embed-build && /tmp/embed-build/embed
# (no CMAKE_PREFIX_PATH when monocle is installed in /usr, from the .deb).
cmake_minimum_required(VERSION 3.25)
project(embed LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(monocle 0.1 REQUIRED)
add_executable(embed embed.cpp)
target_link_libraries(embed PRIVATE monocle::host)
