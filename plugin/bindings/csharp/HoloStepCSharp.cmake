# C# programs on the binding, built with Mono's mcs (Debian: mono-mcs, mono-runtime; installed by
# scripts/install-deps.sh). Included by samples/csharp and tests/csharp.
#
# HOLOSTEP_CSHARP is ON when mcs and mono are found. Without them the C# programs and their tests
# are skipped with a message, except in CI (HOLOSTEP_REQUIRE_SHARED_DATA=1), where that is an
# error: the scripts install Mono there. (No include_guard: each including folder gets the
# variables; the message is printed once.)

find_program(HOLOSTEP_MCS mcs)
find_program(HOLOSTEP_MONO mono)
if(HOLOSTEP_MCS AND HOLOSTEP_MONO)
  set(HOLOSTEP_CSHARP ON)
elseif("$ENV{HOLOSTEP_REQUIRE_SHARED_DATA}" STREQUAL "1")
  message(FATAL_ERROR "C# binding: mcs or mono not found, and HOLOSTEP_REQUIRE_SHARED_DATA=1 "
                      "(CI) needs them: apt-get install mono-mcs mono-runtime "
                      "(scripts/install-deps.sh)")
else()
  set(HOLOSTEP_CSHARP OFF)
  get_property(told GLOBAL PROPERTY HOLOSTEP_CSHARP_TOLD)
  set_property(GLOBAL PROPERTY HOLOSTEP_CSHARP_TOLD ON)
endif()
if(NOT HOLOSTEP_CSHARP AND NOT told)
  message(STATUS "C# binding: mcs or mono not found; the C# samples and tests are skipped "
                 "(apt-get install mono-mcs mono-runtime)")
endif()

set(HOLOSTEP_CSHARP_BINDING_DIR ${CMAKE_CURRENT_LIST_DIR})
file(GLOB HOLOSTEP_CSHARP_BINDING CONFIGURE_DEPENDS ${CMAKE_CURRENT_LIST_DIR}/*.cs)

# holostep_csharp_program(TARGET <target> OUTPUT <dir>/<name>.exe [LIBRARY] SOURCES <file.cs>...)
# Compiles the binding and SOURCES into one assembly with mcs (C# 7.2, the newest mcs speaks;
# every warning an error) and writes <name>.exe.config beside it: a <dllmap> from "holostep" to
# libholostep's SONAME in the build's lib/, relative to the assembly's folder (Mono resolves a
# relative target against it), so the program runs from anywhere without LD_LIBRARY_PATH.
# LIBRARY: a .dll, compiled only (the Unity component against its stub).
function(holostep_csharp_program)
  cmake_parse_arguments(arg "LIBRARY" "TARGET;OUTPUT" "SOURCES" ${ARGN})
  set(kind exe)
  if(arg_LIBRARY)
    set(kind library)
  endif()
  get_filename_component(dir ${arg_OUTPUT} DIRECTORY)
  file(RELATIVE_PATH to_lib ${dir} ${PROJECT_BINARY_DIR}/lib)
  if(NOT arg_LIBRARY)
    file(GENERATE OUTPUT ${arg_OUTPUT}.config
         CONTENT "<configuration>\n  <dllmap dll=\"holostep\" target=\"${to_lib}/$<TARGET_SONAME_FILE_NAME:holostep_plugin>\"/>\n</configuration>\n")
  endif()
  add_custom_command(
    OUTPUT ${arg_OUTPUT}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${dir}
    COMMAND ${HOLOSTEP_MCS} -nologo -langversion:7.2 -warn:4 -warnaserror+ -target:${kind}
            -out:${arg_OUTPUT} ${HOLOSTEP_CSHARP_BINDING} ${arg_SOURCES}
    DEPENDS ${HOLOSTEP_CSHARP_BINDING} ${arg_SOURCES}
    COMMENT "mcs ${arg_OUTPUT}"
    VERBATIM)
  add_custom_target(${arg_TARGET} ALL DEPENDS ${arg_OUTPUT})
  add_dependencies(${arg_TARGET} holostep_plugin)
endfunction()
