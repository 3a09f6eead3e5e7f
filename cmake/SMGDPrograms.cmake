# Copyright (c) 2026 The Surface_mesh_geodesic_Delaunay project contributors.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# What the project's own programs (tests, examples, benchmarks) share:
#
#   SMGD::support            INTERFACE target, not installed: puts test/common on the include path
#                            (header <smgd_support/data.h>: smgd_support::find_mesh(),
#                            read_mesh(), load_mesh()) and defines SMGD_DATA_DIR / SMGD_SOURCE_DIR.
#   smgd_add_program(name src...)
#                            an executable in build/bin, linked with the package and
#                            SMGD::support, compiled with -Wall -Wextra (and -Werror when
#                            CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_WARNINGS_AS_ERRORS is ON).
#   CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_SANITIZERS
#                            e.g. "address,undefined": every program is compiled and linked with
#                            -fsanitize=<list>, and any report is fatal (README: the sanitizer
#                            pass of the test command).

add_library(smgd_support INTERFACE)
add_library(SMGD::support ALIAS smgd_support)
target_include_directories(smgd_support INTERFACE "${PROJECT_SOURCE_DIR}/test/common")
target_compile_definitions(smgd_support INTERFACE
                           "SMGD_DATA_DIR=\"${SMGD_DATA_DIR}\""
                           "SMGD_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")
target_link_libraries(smgd_support INTERFACE CGAL::Surface_mesh_geodesic_Delaunay)

set(CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_SANITIZERS "" CACHE STRING
    "Sanitizers for the project's programs, as for -fsanitize= (e.g. address,undefined); empty: none")
set(SMGD_SANITIZER_FLAGS "")
set(SMGD_SANITIZER_LINK_FLAGS "")
if(CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_SANITIZERS)
  # no recovery: a report fails the test that triggered it; frame pointers for readable stacks;
  # -O1 (after the build type's -O3): the sanitizers' advice, and CGAL's templates compile
  # twice as fast
  set(SMGD_SANITIZER_FLAGS -fsanitize=${CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_SANITIZERS}
                           -fno-sanitize-recover=all -fno-omit-frame-pointer -O1)
  set(SMGD_SANITIZER_LINK_FLAGS -fsanitize=${CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_SANITIZERS})
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # GCC's flow analysis gives false maybe-uninitialized warnings under -fsanitize (in
    # CGAL's property maps); the normal build keeps the warning
    list(APPEND SMGD_SANITIZER_FLAGS -Wno-maybe-uninitialized)
  endif()
  message(STATUS "Programs built with -fsanitize=${CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_SANITIZERS}")
endif()

set(SMGD_WARNING_FLAGS "")
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set(SMGD_WARNING_FLAGS -Wall -Wextra)
  if(CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_WARNINGS_AS_ERRORS)
    list(APPEND SMGD_WARNING_FLAGS -Werror)
  endif()
endif()

function(smgd_add_program name)
  if(NOT ARGN)
    message(FATAL_ERROR "smgd_add_program(${name}): no source file given")
  endif()
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE CGAL::Surface_mesh_geodesic_Delaunay SMGD::support)
  target_compile_options(${name} PRIVATE ${SMGD_WARNING_FLAGS} ${SMGD_SANITIZER_FLAGS})
  target_link_options(${name} PRIVATE ${SMGD_SANITIZER_LINK_FLAGS})
endfunction()
