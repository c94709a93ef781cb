# plugin/wasm: the runtime's model, planner and motion as a WebAssembly module for the web preview
# (docs/viewer.md, "The module"), compiled by Debian's emscripten from the very source lists of
# the native runtime libraries (whatever the other parts add is in the module at the next build),
# plus the thin C entry of this folder. GLM and nlohmann-json only: never tinygltf, never analysis.
#
# Staged in build/share/holostep/wasm/ (holostep_wasm.js, holostep_wasm.wasm), where `holostep
# preview` and `holostep demo` copy it from. Built when emcc is found; without it the build says
# so and the pages have no interactive mode, unless HOLOSTEP_REQUIRE_SHARED_DATA=1 (CI), where
# scripts/install-deps.sh installed it and its absence is an error. scripts/sanitize.sh turns it
# off (HOLOSTEP_BUILD_WASM=OFF): the module's bytes do not depend on the sanitizers.

# The character file the module reads (holostep.skeleton/1), natively for the CLI that writes it.
add_library(holostep_skeleton_json STATIC ${CMAKE_CURRENT_SOURCE_DIR}/skeleton_json.cpp)
target_include_directories(holostep_skeleton_json PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(holostep_skeleton_json PUBLIC holostep_runtime_motion)
set_target_properties(holostep_skeleton_json PROPERTIES POSITION_INDEPENDENT_CODE ON)
# The module's C entry built natively, so tests/wasm checks it against the library directly.
add_library(holostep_wasm_native STATIC ${CMAKE_CURRENT_SOURCE_DIR}/holostep_wasm.cpp)
target_link_libraries(holostep_wasm_native PUBLIC holostep_skeleton_json holostep_runtime_motion)

option(HOLOSTEP_BUILD_WASM "Build the web preview's WebAssembly module (needs emscripten's emcc)" ON)
set(HOLOSTEP_WASM_STAGE ${PROJECT_BINARY_DIR}/share/holostep/wasm)
set(HOLOSTEP_WASM_STAGE ${HOLOSTEP_WASM_STAGE} PARENT_SCOPE)
set(HOLOSTEP_WASM_BUILT FALSE PARENT_SCOPE)
if(NOT HOLOSTEP_BUILD_WASM)
  message(STATUS "HoloStep: the WebAssembly module is off (HOLOSTEP_BUILD_WASM=OFF)")
  return()
endif()
find_program(HOLOSTEP_EMCC emcc)
if(NOT HOLOSTEP_EMCC)
  set(why "emcc (Debian package emscripten) not found: the web preview is built without its "
          "interactive mode; bash scripts/install-deps.sh installs it")
  if("$ENV{HOLOSTEP_REQUIRE_SHARED_DATA}" STREQUAL "1")
    message(FATAL_ERROR "HoloStep: ${why} (HOLOSTEP_REQUIRE_SHARED_DATA=1: required)")
  endif()
  message(WARNING "HoloStep: ${why}")
  return()
endif()

# emcc must never see /usr/include (glibc's headers break the wasm build): a folder holding only
# links to the GLM and nlohmann-json headers stands in for it.
set(headers_only ${CMAKE_CURRENT_BINARY_DIR}/include)
file(MAKE_DIRECTORY ${headers_only})
foreach(lib_header IN ITEMS "glm::glm;glm/glm.hpp;glm" "nlohmann_json::nlohmann_json;nlohmann/json.hpp;nlohmann")
  list(GET lib_header 0 lib)
  list(GET lib_header 1 probe)
  list(GET lib_header 2 folder)
  get_target_property(dirs ${lib} INTERFACE_INCLUDE_DIRECTORIES)
  find_path(found ${probe} PATHS ${dirs} NO_DEFAULT_PATH NO_CACHE)
  if(NOT found)
    message(FATAL_ERROR "HoloStep: ${probe} not found in ${dirs} for the WebAssembly module")
  endif()
  file(CREATE_LINK ${found}/${folder} ${headers_only}/${folder} SYMBOLIC)
  unset(found)
endforeach()

# Flags: those of the native build that change results (no fused multiply-add; wasm has none
# anyway) and C++ exceptions caught (the JSON readers report malformed input through them).
# NODE_PATH: emscripten's JS tools need Debian's node modules under the machine's own node.
set(emcc ${CMAKE_COMMAND} -E env NODE_PATH=/usr/share/nodejs ${HOLOSTEP_EMCC})
set(compile_flags -std=c++20 -O2 -DNDEBUG -ffp-contract=off -fno-math-errno -fwasm-exceptions -Wall
                  -Wextra -I${PROJECT_SOURCE_DIR} -I${headers_only})

set(sources ${CMAKE_CURRENT_SOURCE_DIR}/holostep_wasm.cpp ${CMAKE_CURRENT_SOURCE_DIR}/skeleton_json.cpp)
set(runtime_parts holostep_runtime_core holostep_runtime_model holostep_runtime_planner
                  holostep_runtime_motion)
foreach(part IN LISTS runtime_parts)
  get_target_property(type ${part} TYPE)
  if(NOT type STREQUAL "STATIC_LIBRARY")
    continue()  # a part with no code yet
  endif()
  get_target_property(part_sources ${part} SOURCES)
  get_target_property(part_dir ${part} SOURCE_DIR)
  foreach(src IN LISTS part_sources)
    if(NOT IS_ABSOLUTE ${src})
      set(src ${part_dir}/${src})
    endif()
    if(src MATCHES "\\.cpp$")
      list(APPEND sources ${src})
    endif()
  endforeach()
endforeach()

set(objects "")
foreach(src IN LISTS sources)
  file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR} ${src})
  if(rel MATCHES "^\\.\\./")  # generated in the build tree (the embedded default model)
    file(RELATIVE_PATH rel ${PROJECT_BINARY_DIR} ${src})
    set(rel generated/${rel})
  endif()
  set(obj ${CMAKE_CURRENT_BINARY_DIR}/obj/${rel}.o)
  get_filename_component(obj_dir ${obj} DIRECTORY)
  file(MAKE_DIRECTORY ${obj_dir})
  add_custom_command(
    OUTPUT ${obj}
    COMMAND ${emcc} ${compile_flags} -MD -MF ${obj}.d -c ${src} -o ${obj}
    DEPENDS ${src}
    DEPFILE ${obj}.d
    COMMENT "emcc ${rel}"
    VERBATIM)
  list(APPEND objects ${obj})
endforeach()

# One link, used by the page and by the node test alike (the test hands node the .wasm bytes, so
# nothing is fetched): an ES module exporting a factory, the .wasm beside it.
set(exports _holostep_wasm_plan _holostep_wasm_error _holostep_wasm_set_model
            _holostep_wasm_set_character _holostep_wasm_joint_count _holostep_wasm_start_plan
            _holostep_wasm_duration _holostep_wasm_pose _holostep_wasm_models _malloc _free)
list(JOIN exports "," exports)
set(link_flags -O2 -fwasm-exceptions -sMODULARIZE=1 -sEXPORT_ES6=1 -sEXPORT_NAME=createHoloStep
               -sENVIRONMENT=web -sALLOW_MEMORY_GROWTH=1 -sFILESYSTEM=0
               -sEXPORTED_FUNCTIONS=${exports}
               -sEXPORTED_RUNTIME_METHODS=UTF8ToString,stringToUTF8,lengthBytesUTF8)
set(module_js ${HOLOSTEP_WASM_STAGE}/holostep_wasm.js)
set(module_wasm ${HOLOSTEP_WASM_STAGE}/holostep_wasm.wasm)
add_custom_command(
  OUTPUT ${module_js} ${module_wasm}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${HOLOSTEP_WASM_STAGE}
  COMMAND ${emcc} ${link_flags} ${objects} -o ${module_js}
  DEPENDS ${objects}
  COMMENT "Linking the WebAssembly module ${module_js}"
  VERBATIM)
add_custom_target(holostep_wasm ALL DEPENDS ${module_js} ${module_wasm})
# The generated default-model source is an output of the runtime's own custom command.
add_dependencies(holostep_wasm holostep_runtime_model)
set(HOLOSTEP_WASM_BUILT TRUE PARENT_SCOPE)
