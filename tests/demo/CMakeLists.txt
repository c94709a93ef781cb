# holostep demo (docs/demo.md), the folder of README command 1: its contents against what it
# printed and against independent readings of every file (check_demo.py), the Khronos validator
# on its animations, its preview in Debian's chromium, bad input, and a user's capture on a
# third-party rig (shared data: skip, or fail under HOLOSTEP_REQUIRE_SHARED_DATA=1).
set(DEMO_CHECK /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_demo.py
               --holostep $<TARGET_FILE:holostep> --work ${PROJECT_BINARY_DIR}/demo-check)
set(DEMO_DEFAULT ${PROJECT_BINARY_DIR}/demo-check/default)

add_test(NAME Demo.DefaultFolderMatchesWhatItPrinted COMMAND ${DEMO_CHECK} --case default)
set_tests_properties(Demo.DefaultFolderMatchesWhatItPrinted PROPERTIES
                     FIXTURES_SETUP demo_default_folder TIMEOUT 600)
add_test(NAME Demo.KhronosValidatorOnTheDemoAnimations
         COMMAND node ${PROJECT_SOURCE_DIR}/tests/gltf/node/validate.js ${DEMO_DEFAULT}/animations)
add_test(NAME Demo.PreviewPlaysInChromium COMMAND ${DEMO_CHECK} --case browser)
set_tests_properties(Demo.KhronosValidatorOnTheDemoAnimations Demo.PreviewPlaysInChromium
                     PROPERTIES FIXTURES_REQUIRED demo_default_folder SKIP_RETURN_CODE 77
                     TIMEOUT 300)
set_tests_properties(Demo.PreviewPlaysInChromium PROPERTIES RESOURCE_LOCK chromium)
add_test(NAME Demo.BadInputNamesTheFileAndWritesNothing COMMAND ${DEMO_CHECK} --case bad-input)
add_test(NAME Demo.UserCaptureOnRiggedFigure
         COMMAND ${DEMO_CHECK} --case user-take --data ${HOLOSTEP_SHARED_DATA})
set_tests_properties(Demo.BadInputNamesTheFileAndWritesNothing Demo.UserCaptureOnRiggedFigure
                     PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
# Read by other programs only (node, chromium): left out of the sanitizer lane
# (scripts/sanitize.sh), which still runs the demo itself.
set_tests_properties(Demo.KhronosValidatorOnTheDemoAnimations Demo.PreviewPlaysInChromium
                     PROPERTIES LABELS third_party_reader)
