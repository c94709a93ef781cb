# The web preview (docs/viewer.md): staged at build time into build/share/holostep/viewer, where
# `holostep preview` finds it (../share/holostep/viewer relative to its own executable).
set(HOLOSTEP_VIEWER_STAGE ${PROJECT_BINARY_DIR}/share/holostep/viewer)
add_custom_target(holostep_viewer ALL
  COMMAND ${CMAKE_COMMAND} -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR} -DDEST=${HOLOSTEP_VIEWER_STAGE}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/stage_viewer.cmake
  COMMENT "Staging the web preview in ${HOLOSTEP_VIEWER_STAGE}"
  VERBATIM)
add_dependencies(holostep holostep_viewer)
# The WebAssembly module (plugin/wasm), staged beside the viewer in build/share/holostep/wasm:
# `holostep preview` and `holostep demo` copy it into every page they write.
if(TARGET holostep_wasm)
  add_dependencies(holostep_viewer holostep_wasm)
endif()
