# analysis/: the offline half. One static library per part so a part builds and tests alone;
# holostep_analysis is the umbrella the CLI and tests link.
function(holostep_part name dir)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  if(sources)
    add_library(${name} STATIC ${sources})
    target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
    target_link_libraries(${name} PUBLIC ${ARGN})
  else()  # a part with no code yet
    add_library(${name} INTERFACE)
    target_include_directories(${name} INTERFACE ${PROJECT_SOURCE_DIR})
    target_link_libraries(${name} INTERFACE ${ARGN})
  endif()
endfunction()

holostep_part(holostep_analysis_io io nlohmann_json::nlohmann_json)
holostep_part(holostep_analysis_stance stance holostep_analysis_io Eigen3::Eigen)
holostep_part(holostep_analysis_synth synth holostep_analysis_io)
# The model's fit uses the runtime model's public definitions (terms, frames, support measures)
# so that what it fits is what the runtime evaluates.
holostep_part(holostep_analysis_model model holostep_analysis_stance holostep_runtime_model
              Eigen3::Eigen)
# The figures of `holostep figures`: SVG, Boost.Polygon's Voronoi, the runtime model's QDA.
holostep_part(holostep_analysis_figures figures holostep_analysis_model holostep_runtime_model
              Boost::headers)

add_library(holostep_analysis INTERFACE)
target_link_libraries(holostep_analysis INTERFACE holostep_analysis_figures holostep_analysis_model
                                                  holostep_analysis_stance
                                                  holostep_analysis_synth holostep_analysis_io)
