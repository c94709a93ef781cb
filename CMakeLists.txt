cmake_minimum_required(VERSION 3.25)
project(HoloStep VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(HOLOSTEP_BUILD_TESTS "Build the test suite" ON)
option(HOLOSTEP_BUILD_BENCH "Build the benchmarks" ON)

add_compile_options(-Wall -Wextra -Wpedantic)
# Bit-for-bit parity with SciPy's filters needs the same operation order: no fused multiply-add.
add_compile_options(-ffp-contract=off)
# Nothing reads errno after a math call; without this GCC keeps a branch to the library beside
# every inline sqrt, and loops of square roots (virtual heel, rigid fits) cannot be vectorised.
# It changes no result: sqrt is exact either way.
add_compile_options(-fno-math-errno)

find_package(Eigen3 3.3 CONFIG REQUIRED)
find_package(glm CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(Threads REQUIRED)
find_package(TinyGLTF CONFIG REQUIRED)
find_package(Boost 1.74 CONFIG REQUIRED COMPONENTS headers)  # Boost.Polygon (figures' Voronoi)

add_subdirectory(runtime)
add_subdirectory(analysis)
add_subdirectory(plugin)
add_subdirectory(samples)

if(HOLOSTEP_BUILD_TESTS)
  enable_testing()
  find_package(GTest CONFIG REQUIRED)
  add_subdirectory(tests)
endif()
if(HOLOSTEP_BUILD_BENCH)
  find_package(benchmark CONFIG REQUIRED)
  add_subdirectory(bench)
endif()
