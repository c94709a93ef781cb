# plugin/: the C ABI over runtime/ as the shared library libholostep.so (docs/c-api.md). Only the
# holostep_* functions are exported: hidden visibility for the plugin's own code and a version
# script for everything linked in (the runtime's static parts, instantiated templates).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# Bumped on a change that breaks programs built against an older header; it is the SONAME.
set(HOLOSTEP_ABI_VERSION 1)
configure_file(include/holostep/holostep_version.h.in
               ${CMAKE_CURRENT_BINARY_DIR}/include/holostep/holostep_version.h @ONLY)

file(GLOB holostep_plugin_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(holostep_plugin SHARED ${holostep_plugin_sources})
add_library(HoloStep::holostep ALIAS holostep_plugin)
target_include_directories(
  holostep_plugin PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                         $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
                         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(holostep_plugin PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(holostep_plugin PRIVATE holostep_runtime Threads::Threads)
target_compile_definitions(holostep_plugin PRIVATE HOLOSTEP_BUILDING_LIBRARY)
set(holostep_version_script ${CMAKE_CURRENT_SOURCE_DIR}/holostep.map)
set_target_properties(
  holostep_plugin
  PROPERTIES OUTPUT_NAME holostep
             EXPORT_NAME holostep
             VERSION ${PROJECT_VERSION}
             SOVERSION ${HOLOSTEP_ABI_VERSION}
             CXX_VISIBILITY_PRESET hidden
             VISIBILITY_INLINES_HIDDEN ON
             LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib
             LINK_DEPENDS ${holostep_version_script})
target_link_options(holostep_plugin PRIVATE "LINKER:--version-script=${holostep_version_script}"
                    "LINKER:--exclude-libs,ALL" "LINKER:--no-undefined")
# A sanitizer build (scripts/sanitize.sh) compiles everything instrumented; the library then links
# the sanitizer runtimes itself, so that --no-undefined holds and any host process can load it.
string(REGEX MATCH "-fsanitize=[^ ]+" holostep_sanitize "${CMAKE_CXX_FLAGS}")
if(holostep_sanitize)
  target_link_options(holostep_plugin PRIVATE ${holostep_sanitize})
endif()
set(HOLOSTEP_SANITIZE_FLAGS "${holostep_sanitize}" PARENT_SCOPE)

# `cmake --install build --prefix P [--component holostep]`: the header, the library, a CMake
# package (find_package(HoloStep) -> HoloStep::holostep) and holostep.pc.
set(holostep_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/HoloStep)
install(TARGETS holostep_plugin EXPORT HoloStepTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT holostep
                NAMELINK_COMPONENT holostep
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT holostep)
install(FILES include/holostep/holostep.h
              ${CMAKE_CURRENT_BINARY_DIR}/include/holostep/holostep_version.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/holostep COMPONENT holostep)
install(EXPORT HoloStepTargets NAMESPACE HoloStep:: DESTINATION ${holostep_cmake_dir}
        COMPONENT holostep)
configure_package_config_file(cmake/HoloStepConfig.cmake.in
                              ${CMAKE_CURRENT_BINARY_DIR}/HoloStepConfig.cmake
                              INSTALL_DESTINATION ${holostep_cmake_dir})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/HoloStepConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/HoloStepConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/HoloStepConfigVersion.cmake
        DESTINATION ${holostep_cmake_dir} COMPONENT holostep)
# holostep.pc finds its prefix relative to itself, so it is right for whatever --prefix is given
# at install time.
file(RELATIVE_PATH holostep_pc_to_prefix "/prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/prefix")
configure_file(holostep.pc.in ${CMAKE_CURRENT_BINARY_DIR}/holostep.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/holostep.pc
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig COMPONENT holostep)

# The WebAssembly module of the web preview (plugin/wasm).
add_subdirectory(wasm)
