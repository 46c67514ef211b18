cmake_minimum_required(VERSION 3.20)
project(shadebench VERSION 0.1.0 LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_package(PkgConfig REQUIRED)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(glfw3 3.3 REQUIRED)
# OpenImageIO's CMake config names /usr/include/opencv4, absent without libopencv-dev: use pkg-config.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(glm REQUIRED)
find_package(Threads REQUIRED)
find_package(GTest REQUIRED)
find_package(embree 3 REQUIRED)  # the reference renderer's ray casting of meshes

# --- GL loader: glad2, generated at build time (never committed; libepoxy crashes under OSMesa) ---
find_program(GLAD_EXECUTABLE glad PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
set(GLAD_DIR ${CMAKE_BINARY_DIR}/glad)
add_custom_command(
  OUTPUT ${GLAD_DIR}/src/gl.c ${GLAD_DIR}/include/glad/gl.h
  COMMAND ${GLAD_EXECUTABLE} --api gl:core=4.5 --out-path ${GLAD_DIR} --reproducible c
  COMMENT "Generating the glad2 GL 4.5 core loader"
  VERBATIM)
add_library(glad STATIC ${GLAD_DIR}/src/gl.c)
target_include_directories(glad SYSTEM PUBLIC ${GLAD_DIR}/include)
set_target_properties(glad PROPERTIES POSITION_INDEPENDENT_CODE ON)

# --- Files embedded into the binary: shaders and built-in scene files ---
file(GLOB_RECURSE EMBEDDED_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_SOURCE_DIR}/variants/*.vert ${CMAKE_SOURCE_DIR}/variants/*.frag ${CMAKE_SOURCE_DIR}/variants/*.glsl
  ${CMAKE_SOURCE_DIR}/harness/*.vert ${CMAKE_SOURCE_DIR}/harness/*.frag ${CMAKE_SOURCE_DIR}/harness/*.glsl
  ${CMAKE_SOURCE_DIR}/scenes/*.json)
set(EMBEDDED_CPP ${CMAKE_BINARY_DIR}/embedded_files.cpp)
string(REPLACE ";" "|" EMBEDDED_SOURCES_ARG "${EMBEDDED_SOURCES}")  # a list survives the command line this way
add_custom_command(
  OUTPUT ${EMBEDDED_CPP}
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUTPUT=${EMBEDDED_CPP}
          "-DFILES=${EMBEDDED_SOURCES_ARG}" -P ${CMAKE_SOURCE_DIR}/cmake/embed_files.cmake
  DEPENDS ${EMBEDDED_SOURCES} ${CMAKE_SOURCE_DIR}/cmake/embed_files.cmake
  COMMENT "Embedding shaders and scene files"
  VERBATIM)

# --- Core library ---
file(GLOB_RECURSE CORE_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_SOURCE_DIR}/harness/*.cpp ${CMAKE_SOURCE_DIR}/variants/*.cpp ${CMAKE_SOURCE_DIR}/scenes/*.cpp)
list(FILTER CORE_SOURCES EXCLUDE REGEX ".*/harness/main\\.cpp$")
add_library(shadebench_core STATIC ${CORE_SOURCES} ${EMBEDDED_CPP})
target_include_directories(shadebench_core PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(shadebench_core PUBLIC
  glad PkgConfig::EGL PkgConfig::OSMESA glfw PkgConfig::OIIO nlohmann_json::nlohmann_json
  glm::glm embree Threads::Threads ${CMAKE_DL_LIBS})
target_compile_definitions(shadebench_core PUBLIC
  GLM_FORCE_CXX17
  SHADEBENCH_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  SHADEBENCH_BUILD_TYPE="${CMAKE_BUILD_TYPE}"
  SHADEBENCH_VERSION="${PROJECT_VERSION}")
target_compile_options(shadebench_core PRIVATE -Wall -Wextra -Wpedantic -Wshadow)

add_executable(shadebench harness/main.cpp)
target_link_libraries(shadebench PRIVATE shadebench_core)
target_compile_options(shadebench PRIVATE -Wall -Wextra -Wpedantic)

# --- Tests: one GoogleTest executable, registered with CTest ---
enable_testing()
file(GLOB TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/*.cpp)
add_executable(shadebench_tests ${TEST_SOURCES})
target_include_directories(shadebench_tests PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(shadebench_tests PRIVATE shadebench_core GTest::gtest GTest::gtest_main)
target_compile_definitions(shadebench_tests PRIVATE
  SHADEBENCH_BINARY="$<TARGET_FILE:shadebench>"
  SHADEBENCH_FIXTURES_DIR="${CMAKE_SOURCE_DIR}/tests/fixtures")  # copied from the project's shared/fixtures
add_dependencies(shadebench_tests shadebench)
# Everything but the window path runs headless (EGL surfaceless, OSMesa).
add_test(NAME headless COMMAND shadebench_tests --gtest_filter=-Glfw*)
# The GLFW window path needs an X display: xvfb-run provides one; the test fails, not skips, without it.
find_program(XVFB_RUN xvfb-run REQUIRED)
add_test(NAME window_glfw COMMAND ${XVFB_RUN} -a $<TARGET_FILE:shadebench_tests> --gtest_filter=Glfw*)
set_tests_properties(headless window_glfw PROPERTIES TIMEOUT 900)
