# File-based checks of the animated glTF HoloStep writes (issue 13, docs/validation.md): a
# fixture program writes animations over a grid of plans on the mannequin, RiggedFigure and the
# Quaternius robot (shared data; left out with a message when absent, required in CI), then the
# Khronos validator (node), an independent numpy GLB reader (check_motion.py) and Blender's own
# importer measure the files. Missing node_modules or Blender skip (77) unless
# HOLOSTEP_REQUIRE_SHARED_DATA=1.
set(HOLOSTEP_GLTF_CHECKS ${CMAKE_CURRENT_SOURCE_DIR}/gltf)
set(HOLOSTEP_MOTION_FIXTURES ${PROJECT_BINARY_DIR}/motion_fixtures)
add_executable(holostep_motion_fixtures ${HOLOSTEP_GLTF_CHECKS}/write_motion_fixtures.cpp)
target_link_libraries(holostep_motion_fixtures PRIVATE holostep_runtime nlohmann_json::nlohmann_json)
target_include_directories(holostep_motion_fixtures PRIVATE ${PROJECT_SOURCE_DIR})

add_test(NAME Gltf.WriteAnimatedFixtures
         COMMAND holostep_motion_fixtures --out ${HOLOSTEP_MOTION_FIXTURES}
                 --shared ${HOLOSTEP_SHARED_DATA})
set_tests_properties(Gltf.WriteAnimatedFixtures PROPERTIES FIXTURES_SETUP gltf_motion_files
                     TIMEOUT 300)
add_test(NAME Gltf.KhronosValidatorFindsNoError
         COMMAND node ${HOLOSTEP_GLTF_CHECKS}/node/validate.js ${HOLOSTEP_MOTION_FIXTURES})
add_test(NAME Gltf.MotionMeasuredFromTheFiles
         COMMAND /usr/bin/python3 ${HOLOSTEP_GLTF_CHECKS}/check_motion.py ${HOLOSTEP_MOTION_FIXTURES}
                 --json ${HOLOSTEP_MOTION_FIXTURES}/check_motion.json
                 --require-character mannequin)
add_test(NAME Gltf.BlenderImportsEveryFile
         COMMAND /usr/bin/python3 ${HOLOSTEP_GLTF_CHECKS}/run_blender_check.py
                 ${HOLOSTEP_MOTION_FIXTURES})
set_tests_properties(Gltf.KhronosValidatorFindsNoError Gltf.MotionMeasuredFromTheFiles
                     Gltf.BlenderImportsEveryFile PROPERTIES FIXTURES_REQUIRED gltf_motion_files
                     SKIP_RETURN_CODE 77 TIMEOUT 900)

# The checks read the files with other programs (node, numpy, Blender); the sanitizer lane
# leaves them out (label third_party_reader, scripts/sanitize.sh) and keeps the writer.
set_tests_properties(Gltf.KhronosValidatorFindsNoError Gltf.MotionMeasuredFromTheFiles
                     Gltf.BlenderImportsEveryFile PROPERTIES LABELS third_party_reader)

# The CLI tests of this part run the built `holostep`.
add_dependencies(gltf_tests holostep)
