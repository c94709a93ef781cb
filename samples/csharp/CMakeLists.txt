# samples/csharp: the C# binding (plugin/bindings/csharp) under Mono, built when mcs and mono are
# found (plugin/bindings/csharp/HoloStepCSharp.cmake): build/bin/holostep-plan-cs.exe (a request's
# plan, the bytes of `holostep plan --request`) and build/bin/holostep-agents-cs.exe (a batch of
# agents and their feet). Run them as `mono build/bin/NAME.exe ...`; each finds libholostep through
# the <dllmap> in its .exe.config.
include(${PROJECT_SOURCE_DIR}/plugin/bindings/csharp/HoloStepCSharp.cmake)
if(HOLOSTEP_CSHARP)
  holostep_csharp_program(TARGET holostep_plan_cs
                          OUTPUT ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/holostep-plan-cs.exe
                          SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/PlanCs.cs)
  holostep_csharp_program(TARGET holostep_agents_cs
                          OUTPUT ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/holostep-agents-cs.exe
                          SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/AgentsCs.cs)
endif()
