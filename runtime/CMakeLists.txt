# runtime/: the in-engine half. GLM only: no Eigen, no tinygltf, no per-frame allocation.
file(GLOB HOLOSTEP_RUNTIME_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp)
add_library(holostep_runtime STATIC ${HOLOSTEP_RUNTIME_SOURCES})
target_include_directories(holostep_runtime PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(holostep_runtime PUBLIC glm::glm)
