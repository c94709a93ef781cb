# The body figures of issue 17 (docs/validation.md, "The body: pelvis, arms, trunk and head,
# ..."): people's, from the seed trials' markers (the independent numpy C3D reader), and
# HoloStep's on the demo's animations (the independent numpy GLB reader; the glTF test grid's
# are in Gltf.MotionMeasuredFromTheFiles).
# Both only read files with numpy and SciPy: label third_party_reader (the sanitizer lane leaves
# them out).
add_test(NAME Motion.CapturedTrialsBodyFigures
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/motion/captured_body_figures.py
                 --c3d ${HOLOSTEP_SHARED_DATA}/epfl-stepping-subject12 --check
                 --motion-settings ${PROJECT_SOURCE_DIR}/runtime/motion/motion_settings.h)
set_tests_properties(Motion.CapturedTrialsBodyFigures PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300
                     LABELS third_party_reader)
add_test(NAME Demo.BodyFiguresMeasuredFromTheFiles
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/gltf/check_motion.py
                 --demo ${PROJECT_BINARY_DIR}/demo-check/default --holostep $<TARGET_FILE:holostep>)
set_tests_properties(Demo.BodyFiguresMeasuredFromTheFiles PROPERTIES
                     FIXTURES_REQUIRED demo_default_folder TIMEOUT 600 LABELS third_party_reader)
