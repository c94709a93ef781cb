file(GLOB HOLOSTEP_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(holostep ${HOLOSTEP_CLI_SOURCES})
target_link_libraries(holostep PRIVATE holostep_analysis holostep_runtime CLI11::CLI11
                                       nlohmann_json::nlohmann_json Threads::Threads)
target_include_directories(holostep PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(holostep PRIVATE HOLOSTEP_VERSION="${PROJECT_VERSION}")
add_subdirectory(viewer)
add_subdirectory(c_api)
add_subdirectory(csharp)
