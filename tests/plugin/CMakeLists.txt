# The C ABI's own tests beyond plugin_tests (which tests/CMakeLists.txt makes from *_test.cpp):
# the header compiled as C99 and as C++, the exported symbols, the installed package and its
# consumers (CMake and pkg-config), the C and Python clients against the installed library, and
# mutation fuzzing of holostep_plan_json.
target_link_libraries(plugin_tests PRIVATE holostep_plugin)
add_dependencies(plugin_tests holostep)
