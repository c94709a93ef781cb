# The web preview (docs/viewer.md): the command on bad input, and the page in Debian's chromium
# (headless, software WebGL) driven by npm playwright-core. Each test skips (77) with a message
# when chromium, node_modules or shared data are missing, and fails under
# HOLOSTEP_REQUIRE_SHARED_DATA=1. Screenshots land in build/tests/viewer/.
set(VIEWER_TESTS ${CMAKE_CURRENT_SOURCE_DIR})
set(VIEWER_STAGE ${PROJECT_BINARY_DIR}/share/holostep/viewer)
set(VIEWER_SHOTS ${PROJECT_BINARY_DIR}/tests/viewer)

add_test(NAME Viewer.PreviewCommandRejectsBadInput
         COMMAND /usr/bin/python3 ${VIEWER_TESTS}/preview_command_test.py
                 --holostep $<TARGET_FILE:holostep> --viewer ${VIEWER_STAGE})
set_tests_properties(Viewer.PreviewCommandRejectsBadInput PROPERTIES SKIP_RETURN_CODE 77
                     TIMEOUT 120)

foreach(case planned epfl bad-page)
  set(name_planned Viewer.BrowserPlaysPlanBesideSyntheticTake)
  set(name_epfl Viewer.BrowserShowsEpflTakeOnRiggedFigure)
  set(name_bad-page Viewer.BrowserPageNamesBadInput)
  add_test(NAME ${name_${case}}
           COMMAND /usr/bin/python3 ${VIEWER_TESTS}/preview_browser_test.py --case ${case}
                   --holostep $<TARGET_FILE:holostep> --viewer ${VIEWER_STAGE}
                   --data ${HOLOSTEP_SHARED_DATA} --out ${VIEWER_SHOTS})
  # One browser at a time: two SwiftShader renderers on two cores starve the other tests.
  # Label third_party_reader: the sanitizer lane leaves it out (scripts/sanitize.sh).
  set_tests_properties(${name_${case}} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 240
                       RESOURCE_LOCK chromium LABELS third_party_reader)
endforeach()

# holostep preview --serve: the folder on 127.0.0.1 with the right MIME types, nothing outside it.
# No browser: it runs in the sanitizer lane too (the server is HoloStep's own code).
add_test(NAME Viewer.ServeGivesTheFolderAndNothingElse
         COMMAND /usr/bin/python3 ${VIEWER_TESTS}/preview_serve_test.py
                 --holostep $<TARGET_FILE:holostep> --viewer ${VIEWER_STAGE})
set_tests_properties(Viewer.ServeGivesTheFolderAndNothingElse PROPERTIES SKIP_RETURN_CODE 77
                     TIMEOUT 120)

# The interactive page in one chromium session: plans computed in the page against holostep plan,
# showPlan against holostep animate, a goal picked with the mouse, the person of the take.
add_test(NAME Viewer.BrowserPlansAndStepsInThePage
         COMMAND /usr/bin/python3 ${VIEWER_TESTS}/preview_interactive_test.py
                 --holostep $<TARGET_FILE:holostep> --viewer ${VIEWER_STAGE}
                 --module ${PROJECT_BINARY_DIR}/share/holostep/wasm --out ${VIEWER_SHOTS})
set_tests_properties(Viewer.BrowserPlansAndStepsInThePage PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300
                     RESOURCE_LOCK chromium LABELS third_party_reader)

# Obstacles in the interactive page: placed with the mouse, carried by the page's plan requests,
# kept clear of (the plan equal to holostep plan --request's), and a refusal shown in the panel.
add_test(NAME Viewer.BrowserPlansAmongPlacedObstacles
         COMMAND /usr/bin/python3 ${VIEWER_TESTS}/preview_obstacles_test.py
                 --holostep $<TARGET_FILE:holostep> --viewer ${VIEWER_STAGE}
                 --module ${PROJECT_BINARY_DIR}/share/holostep/wasm --out ${VIEWER_SHOTS})
set_tests_properties(Viewer.BrowserPlansAmongPlacedObstacles PROPERTIES SKIP_RETURN_CODE 77
                     TIMEOUT 180 RESOURCE_LOCK chromium LABELS third_party_reader)

# The preview's take-motion reader under mutation (scripts/fuzz_readers.py --preview): a named
# error, never a crash; in both lanes.
add_test(NAME Robustness.MutatedPreviewInputsNeverCrash
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/fuzz_readers.py
                 --bin $<TARGET_FILE:holostep> --preview --cases 300 --model-cases 0 --seed 1)
set_tests_properties(Robustness.MutatedPreviewInputsNeverCrash PROPERTIES TIMEOUT 300)
