# runtime/: the in-engine half, one static library per part (each builds and tests alone).
# core, model, planner and motion use GLM only (model also a JSON reader, for its loader); gltf is
# the only part that uses tinygltf. Nothing here may use Eigen or analysis code. Position-
# independent so that plugin/ can link the parts into libholostep.so.
function(holostep_runtime_part name dir)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  if(sources)
    add_library(${name} STATIC ${sources})
    target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
    target_link_libraries(${name} PUBLIC ${ARGN})
    set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  else()  # a part with no code yet
    add_library(${name} INTERFACE)
    target_include_directories(${name} INTERFACE ${PROJECT_SOURCE_DIR})
    target_link_libraries(${name} INTERFACE ${ARGN})
  endif()
endfunction()

holostep_runtime_part(holostep_runtime_core core glm::glm)
holostep_runtime_part(holostep_runtime_model model holostep_runtime_core nlohmann_json::nlohmann_json)
holostep_runtime_part(holostep_runtime_planner planner holostep_runtime_model)
holostep_runtime_part(holostep_runtime_motion motion holostep_runtime_planner)
holostep_runtime_part(holostep_runtime_gltf gltf holostep_runtime_motion TinyGLTF::TinyGLTF)

# Everything of the runtime, for the CLI, the plugin and the tests.
add_library(holostep_runtime INTERFACE)
target_link_libraries(holostep_runtime INTERFACE holostep_runtime_gltf holostep_runtime_motion
                                                 holostep_runtime_planner holostep_runtime_model
                                                 holostep_runtime_core)

# The default model ships inside holostep_runtime_model: runtime/model/default_model.json as a
# byte array, regenerated whenever the JSON changes.
set(holostep_default_model_json ${CMAKE_CURRENT_SOURCE_DIR}/model/default_model.json)
set(holostep_default_model_cpp ${CMAKE_CURRENT_BINARY_DIR}/default_model_data.cpp)
add_custom_command(
  OUTPUT ${holostep_default_model_cpp}
  COMMAND ${CMAKE_COMMAND} -DIN=${holostep_default_model_json} -DOUT=${holostep_default_model_cpp}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/model/embed_model.cmake
  DEPENDS ${holostep_default_model_json} ${CMAKE_CURRENT_SOURCE_DIR}/model/embed_model.cmake
  COMMENT "Embedding the default stepping model")
target_sources(holostep_runtime_model PRIVATE ${holostep_default_model_cpp})
