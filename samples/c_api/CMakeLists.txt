# samples/c_api: a C program on the HoloStep C ABI. Builds inside the HoloStep tree (against the
# plugin target) or alone against an installed HoloStep:
#   cmake -S samples/c_api -B build-sample -DCMAKE_PREFIX_PATH=<install prefix>
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  cmake_minimum_required(VERSION 3.16)
  project(holostep_c_sample LANGUAGES C)
  find_package(HoloStep 0.1 CONFIG REQUIRED)
endif()

add_executable(holostep_c_sample main.c)
set_target_properties(holostep_c_sample PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON
                                                   C_EXTENSIONS OFF)
target_compile_options(holostep_c_sample PRIVATE -Wall -Wextra -Werror -pedantic)
target_link_libraries(holostep_c_sample PRIVATE HoloStep::holostep m)
