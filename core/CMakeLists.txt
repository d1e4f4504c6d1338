# monocle_core: everything the host is made of, as a library so tests can use
# each part; the monocle executable is a thin command-line layer over it.
file(GLOB MONOCLE_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(monocle_core STATIC ${MONOCLE_CORE_SOURCES})
target_include_directories(monocle_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_options(monocle_core PRIVATE ${MONOCLE_WARNINGS})
target_link_libraries(monocle_core
  PUBLIC monocle::sdk ${OpenCV_LIBS} yaml-cpp spdlog::spdlog nlohmann_json::nlohmann_json
         Boost::filesystem Boost::program_options Threads::Threads ${CMAKE_DL_LIBS})

file(GLOB MONOCLE_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/*.cpp)
add_executable(monocle ${MONOCLE_APP_SOURCES})
target_compile_options(monocle PRIVATE ${MONOCLE_WARNINGS})
target_link_libraries(monocle PRIVATE monocle_core)
