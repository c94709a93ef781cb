# The C# binding (plugin/bindings/csharp) under Mono, when mcs and mono are found
# (HoloStepCSharp.cmake; in CI they must be). One mono process per test:
# - CSharp.BindingMatchesTheHeader: struct layouts against the C compiler's (layout_dump.c),
#   constants and every function's signature against holostep.h;
# - CSharp.EveryEntryPoint: every entry point through the binding, good and bad input (null,
#   disposed and destroyed handles, bad sizes, non-finite numbers), finalizers freeing what a
#   caller forgot, the Unity axis conversions;
# - CSharp.PlanSampleSameBytesAsTheCli, CSharp.AgentSampleFeetAsTheCClient: the samples
#   (samples/csharp) against `holostep plan --request` on a grid of requests and against the C
#   client (samples/c_api) on a batch of agents, and docs/c-api.md's snippet against the sample.
include(${PROJECT_SOURCE_DIR}/plugin/bindings/csharp/HoloStepCSharp.cmake)
if(NOT HOLOSTEP_CSHARP)
  return()
endif()

add_executable(holostep_cs_layout_dump layout_dump.c)
set_target_properties(holostep_cs_layout_dump PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON)
target_compile_options(holostep_cs_layout_dump PRIVATE -Wall -Wextra -Werror -pedantic)
target_link_libraries(holostep_cs_layout_dump PRIVATE holostep_plugin)

set(cs_dir ${CMAKE_CURRENT_BINARY_DIR})
holostep_csharp_program(TARGET holostep_cs_header_test OUTPUT ${cs_dir}/HeaderMatchTest.exe
                        SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/HeaderMatchTest.cs)
add_test(NAME CSharp.BindingMatchesTheHeader
         COMMAND ${HOLOSTEP_MONO} ${cs_dir}/HeaderMatchTest.exe
                 $<TARGET_FILE:holostep_cs_layout_dump>
                 ${PROJECT_SOURCE_DIR}/plugin/include/holostep/holostep.h)

holostep_csharp_program(TARGET holostep_cs_entry_points OUTPUT ${cs_dir}/EveryEntryPointTest.exe
                        SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/EveryEntryPointTest.cs)
add_test(NAME CSharp.EveryEntryPoint
         COMMAND ${HOLOSTEP_MONO} ${cs_dir}/EveryEntryPointTest.exe ${PROJECT_SOURCE_DIR}
                 ${HOLOSTEP_SHARED_DATA})

# The Unity component of samples/csharp/unity, compiled against a stub of the UnityEngine members
# it uses (it cannot run here: a build failure is the test).
holostep_csharp_program(TARGET holostep_cs_unity_component LIBRARY
                        OUTPUT ${cs_dir}/HoloStepStepper.dll
                        SOURCES ${PROJECT_SOURCE_DIR}/samples/csharp/unity/HoloStepStepper.cs
                                ${CMAKE_CURRENT_SOURCE_DIR}/UnityEngineStub.cs)

set(cs_samples /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_csharp_samples.py
               --mono ${HOLOSTEP_MONO} --bin ${CMAKE_RUNTIME_OUTPUT_DIRECTORY})
add_test(NAME CSharp.PlanSampleSameBytesAsTheCli
         COMMAND ${cs_samples} --case plan --work ${cs_dir}/plan-check)
add_test(NAME CSharp.AgentSampleFeetAsTheCClient
         COMMAND ${cs_samples} --case agents --source ${PROJECT_SOURCE_DIR})
set(cs_tests CSharp.BindingMatchesTheHeader CSharp.EveryEntryPoint
             CSharp.PlanSampleSameBytesAsTheCli CSharp.AgentSampleFeetAsTheCClient)
set_tests_properties(${cs_tests} PROPERTIES TIMEOUT 300)

if(HOLOSTEP_SANITIZE_FLAGS)
  # Mono runs an ASan-built libholostep when the sanitizer runtimes are loaded first (as for
  # Python, tests/plugin): memory errors in the library abort the test. Mono's own allocations
  # are not ours to leak-check (the live-handle count checks our handles), and Mono would start
  # gdb on the abort without no-gdb-backtrace.
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so
                  OUTPUT_VARIABLE cs_asan OUTPUT_STRIP_TRAILING_WHITESPACE)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libubsan.so
                  OUTPUT_VARIABLE cs_ubsan OUTPUT_STRIP_TRAILING_WHITESPACE)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libstdc++.so
                  OUTPUT_VARIABLE cs_stdcxx OUTPUT_STRIP_TRAILING_WHITESPACE)
  set_tests_properties(
    ${cs_tests}
    PROPERTIES ENVIRONMENT
               "LD_PRELOAD=${cs_asan}:${cs_ubsan}:${cs_stdcxx};ASAN_OPTIONS=detect_leaks=0:abort_on_error=1;MONO_DEBUG=no-gdb-backtrace")
endif()
