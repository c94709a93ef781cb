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
