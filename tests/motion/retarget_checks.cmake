# Re-targeting and chaining (issue 20; docs/planner.md, "Re-targeting and chaining"): `holostep
# step --then` outputs measured from the written files with the independent numpy GLB reader
# (pins at keys, joint speeds, pelvis acceleration, the last goal), and the refusal of bad
# --then values and plan "segments". Only reads files with numpy/SciPy: third_party_reader.
add_test(NAME Motion.RetargetMeasuredFromTheFiles
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/motion/check_retarget.py
                 --holostep $<TARGET_FILE:holostep> --work ${PROJECT_BINARY_DIR}/retarget-check)
set_tests_properties(Motion.RetargetMeasuredFromTheFiles PROPERTIES TIMEOUT 300
                     LABELS third_party_reader)
add_test(NAME Motion.RetargetOnRiggedFigure
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/motion/check_retarget.py
                 --holostep $<TARGET_FILE:holostep> --work ${PROJECT_BINARY_DIR}/retarget-rigged
                 --character ${HOLOSTEP_SHARED_DATA}/gltf-rigged-figure/RiggedFigure.glb)
set_tests_properties(Motion.RetargetOnRiggedFigure PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300
                     LABELS third_party_reader)
