# The WebAssembly module (plugin/wasm, docs/viewer.md "The module"): its character file and C
# entry built natively (wasm_tests, in both lanes), the module under node against the native
# planner on a grid of requests, and the exhaustive printer check (built on demand only).
add_executable(wasm_tests ${CMAKE_CURRENT_SOURCE_DIR}/skeleton_json_test.cpp)
target_link_libraries(wasm_tests PRIVATE holostep_wasm_native holostep_runtime holostep_test_support
                                         GTest::gtest_main)
gtest_discover_tests(wasm_tests DISCOVERY_TIMEOUT 60)

# Every positive float through the planner's printer and std::to_chars (about 20 min of a core):
# cmake --build build --target json_number_exhaustive && build/bin/json_number_exhaustive
add_executable(json_number_exhaustive EXCLUDE_FROM_ALL
               ${CMAKE_CURRENT_SOURCE_DIR}/json_number_exhaustive.cpp)
target_link_libraries(json_number_exhaustive PRIVATE holostep_runtime_planner)

# node reads only files the native build wrote (the module, the requests) and the test compares
# them with `holostep plan`: a third-party reader, left out of the sanitizer lane (which builds
# no module).
add_test(NAME Wasm.ModuleMatchesNativePlansOnAGrid
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/module_grid_test.py
                 --holostep $<TARGET_FILE:holostep> --module ${PROJECT_BINARY_DIR}/share/holostep/wasm
                 --work ${PROJECT_BINARY_DIR}/tests/wasm/grid)
set_tests_properties(Wasm.ModuleMatchesNativePlansOnAGrid PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300
                     LABELS third_party_reader)
