# File-based checks of the animated glTF HoloStep writes (issue 13): a fixture program writes
# animations over a grid of plans on the mannequin and on RiggedFigure, then the Khronos
# validator (node), an independent numpy GLB reader (check_motion.py) and Blender measure them.
set(HOLOSTEP_GLTF_CHECKS ${CMAKE_CURRENT_SOURCE_DIR}/gltf)
set(HOLOSTEP_MOTION_FIXTURES ${PROJECT_BINARY_DIR}/motion_fixtures)
add_executable(holostep_motion_fixtures ${HOLOSTEP_GLTF_CHECKS}/write_motion_fixtures.cpp)
target_link_libraries(holostep_motion_fixtures PRIVATE holostep_runtime nlohmann_json::nlohmann_json)
target_include_directories(holostep_motion_fixtures PRIVATE ${PROJECT_SOURCE_DIR})
