# The C ABI's own tests beyond plugin_tests (which tests/CMakeLists.txt makes from *_test.cpp):
# the header compiled as C99 and as C++, the exported symbols, the installed package and its
# consumers (CMake and pkg-config), the C and Python clients against the installed library, and
# mutation fuzzing of holostep_plan_json.
target_link_libraries(plugin_tests PRIVATE holostep_plugin)
add_dependencies(plugin_tests holostep)

set(plugin_strict_c -Wall -Wextra -Werror -pedantic)

# The header as C99 and as C++.
add_executable(holostep_header_check_c header_check.c)
set_target_properties(holostep_header_check_c PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON
                                                         C_EXTENSIONS OFF)
target_compile_options(holostep_header_check_c PRIVATE ${plugin_strict_c})
target_link_libraries(holostep_header_check_c PRIVATE holostep_plugin)
add_executable(holostep_header_check_cxx header_check_cxx.cpp)
target_compile_options(holostep_header_check_cxx PRIVATE ${plugin_strict_c})
target_include_directories(holostep_header_check_cxx PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(holostep_header_check_cxx PRIVATE holostep_plugin)
add_test(NAME Plugin.HeaderCompilesAsC99 COMMAND holostep_header_check_c)
add_test(NAME Plugin.HeaderCompilesAsCxx COMMAND holostep_header_check_cxx)

add_test(NAME Plugin.ExportsOnlyTheCApi
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/exports_check.sh $<TARGET_FILE:holostep_plugin>
                 ${PROJECT_SOURCE_DIR}/plugin/include/holostep/holostep.h)

# What the clients must print, from the runtime itself.
add_executable(holostep_plugin_reference runtime_feet_reference.cpp)
target_link_libraries(holostep_plugin_reference PRIVATE holostep_runtime)
set(plugin_compare ${CMAKE_CURRENT_SOURCE_DIR}/compare_feet.py)
add_test(NAME Plugin.CSampleMatchesTheRuntime
         COMMAND /usr/bin/python3 ${plugin_compare} --reference
                 $<TARGET_FILE:holostep_plugin_reference> -- $<TARGET_FILE:holostep_c_sample>)

# The installed package: one install (fixture), then consumers of it.
set(plugin_work ${CMAKE_CURRENT_BINARY_DIR}/installed)
set(plugin_install_check ${CMAKE_CURRENT_SOURCE_DIR}/install_check.sh)
add_test(NAME Plugin.InstallPackage
         COMMAND bash ${plugin_install_check} install ${PROJECT_BINARY_DIR} ${plugin_work}
                 ${CMAKE_INSTALL_LIBDIR})
set_tests_properties(Plugin.InstallPackage PROPERTIES FIXTURES_SETUP holostep_installed)
add_test(NAME Plugin.ConsumerCMake
         COMMAND bash ${plugin_install_check} cmake ${PROJECT_SOURCE_DIR} ${plugin_work}
                 $<TARGET_FILE:holostep_plugin_reference> "${HOLOSTEP_SANITIZE_FLAGS}")
add_test(NAME Plugin.ConsumerPkgConfig
         COMMAND bash ${plugin_install_check} pkgconfig ${PROJECT_SOURCE_DIR} ${plugin_work}
                 $<TARGET_FILE:holostep_plugin_reference> "${HOLOSTEP_SANITIZE_FLAGS}")
add_test(NAME Plugin.PythonClient
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/python_client.py --lib
                 ${plugin_work}/prefix/${CMAKE_INSTALL_LIBDIR}/libholostep.so --reference
                 $<TARGET_FILE:holostep_plugin_reference> --holostep $<TARGET_FILE:holostep>)
set_tests_properties(Plugin.ConsumerCMake Plugin.ConsumerPkgConfig Plugin.PythonClient
                     PROPERTIES FIXTURES_REQUIRED holostep_installed TIMEOUT 300)
if(HOLOSTEP_SANITIZE_FLAGS)
  # An instrumented library inside /usr/bin/python3 needs its sanitizer runtimes loaded first;
  # the interpreter's own allocations are not ours to leak-check.
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so
                  OUTPUT_VARIABLE plugin_asan OUTPUT_STRIP_TRAILING_WHITESPACE)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libubsan.so
                  OUTPUT_VARIABLE plugin_ubsan OUTPUT_STRIP_TRAILING_WHITESPACE)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libstdc++.so
                  OUTPUT_VARIABLE plugin_stdcxx OUTPUT_STRIP_TRAILING_WHITESPACE)
  set_tests_properties(
    Plugin.PythonClient
    PROPERTIES ENVIRONMENT
               "LD_PRELOAD=${plugin_asan}:${plugin_ubsan}:${plugin_stdcxx};ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
endif()

# Mutated plan requests through holostep_plan_json (scripts/fuzz_readers.py --plan-json).
add_executable(holostep_plan_json_fuzz plan_json_fuzz_driver.c)
set_target_properties(holostep_plan_json_fuzz PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON)
target_compile_options(holostep_plan_json_fuzz PRIVATE ${plugin_strict_c})
target_link_libraries(holostep_plan_json_fuzz PRIVATE holostep_plugin)
add_test(NAME Robustness.MutatedPlanRequestsNeverCrash
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/fuzz_readers.py --plan-json
                 $<TARGET_FILE:holostep_plan_json_fuzz> --cases 2000 --seed 1)
set_tests_properties(Robustness.MutatedPlanRequestsNeverCrash PROPERTIES TIMEOUT 600)
