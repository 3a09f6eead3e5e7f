# Copyright (c) 2026 The Surface_mesh_geodesic_Delaunay project contributors.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Header-only CGAL-style package: exact geodesics (Xin-Wang), geodesic Voronoi/Delaunay and
# isotropic simplification on triangle meshes.
#
#   cmake -S . -B build && cmake --build build -j2 && ctest --test-dir build -j2
#
# Usable as a top-level project, through add_subdirectory() (then only the header-only target
# is defined, unless the options below are turned on), or after `cmake --install` through
#   find_package(CGAL_Surface_mesh_geodesic_Delaunay)
#   target_link_libraries(my_program PRIVATE CGAL::Surface_mesh_geodesic_Delaunay)

cmake_minimum_required(VERSION 3.18...3.27)
project(CGAL_Surface_mesh_geodesic_Delaunay
        VERSION 0.1.0
        DESCRIPTION "Exact geodesics, geodesic Voronoi/Delaunay and isotropic simplification for CGAL"
        LANGUAGES CXX)

if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(SMGD_TOP_LEVEL ON)
else()
  set(SMGD_TOP_LEVEL OFF)
endif()

# Must come before find_package(CGAL): CGAL_add_test.cmake declares BUILD_TESTING OFF otherwise.
if(SMGD_TOP_LEVEL)
  include(CTest)
endif()

# CGAL 5.5 leaves the build type empty, which means -O0.
if(SMGD_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type (Release, Debug, RelWithDebInfo, MinSizeRel)" FORCE)
endif()

option(CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_WITH_OPENMP
       "Use OpenMP in the package's parallel code paths (defines CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_USE_OPENMP)" ON)
option(CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_BUILD_TESTS "Build the tests (with BUILD_TESTING)" ${SMGD_TOP_LEVEL})
option(CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_BUILD_EXAMPLES "Build the examples and the demo target" ${SMGD_TOP_LEVEL})
option(CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_BUILD_BENCHMARKS "Build the benchmarks (never run by ctest)" ${SMGD_TOP_LEVEL})
option(CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_BUILD_FUZZERS
       "Build the libFuzzer target of the command-line parsing (needs clang) and the fuzz target" OFF)
option(CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_BUILD_DOC "Define the doc target (needs doxygen)" ${SMGD_TOP_LEVEL})
option(CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_WARNINGS_AS_ERRORS
       "Compile the project's own programs with -Werror (in addition to -Wall -Wextra)" ${SMGD_TOP_LEVEL})
option(CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_INSTALL "Generate the install rules" ${SMGD_TOP_LEVEL})

# --- dependencies -----------------------------------------------------------------------------

find_package(CGAL 5.5 REQUIRED)
find_package(Eigen3 3.3 QUIET)
include(CGAL_Eigen3_support)
if(CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_WITH_OPENMP)
  find_package(OpenMP COMPONENTS CXX)
  if(NOT TARGET OpenMP::OpenMP_CXX)
    message(WARNING "OpenMP was not found: the package is built without it. "
                    "Set CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_WITH_OPENMP=OFF to silence this warning.")
  endif()
endif()

# --- the header-only package ------------------------------------------------------------------

include(GNUInstallDirs)

add_library(CGAL_Surface_mesh_geodesic_Delaunay INTERFACE)
add_library(CGAL::Surface_mesh_geodesic_Delaunay ALIAS CGAL_Surface_mesh_geodesic_Delaunay)
set_target_properties(CGAL_Surface_mesh_geodesic_Delaunay PROPERTIES EXPORT_NAME Surface_mesh_geodesic_Delaunay)
target_include_directories(CGAL_Surface_mesh_geodesic_Delaunay INTERFACE
                           $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(CGAL_Surface_mesh_geodesic_Delaunay INTERFACE cxx_std_17)
target_link_libraries(CGAL_Surface_mesh_geodesic_Delaunay INTERFACE CGAL::CGAL)   # carries -frounding-math

set(SMGD_LINKS_EIGEN OFF)
if(TARGET CGAL::Eigen3_support)
  set(SMGD_LINKS_EIGEN ON)
  target_link_libraries(CGAL_Surface_mesh_geodesic_Delaunay INTERFACE CGAL::Eigen3_support)
else()
  message(STATUS "Eigen3 not found: CGAL::Eigen3_support is not linked (install libeigen3-dev)")
endif()

set(SMGD_LINKS_OPENMP OFF)
if(CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_WITH_OPENMP AND TARGET OpenMP::OpenMP_CXX)
  set(SMGD_LINKS_OPENMP ON)
  target_link_libraries(CGAL_Surface_mesh_geodesic_Delaunay INTERFACE OpenMP::OpenMP_CXX)
  target_compile_definitions(CGAL_Surface_mesh_geodesic_Delaunay INTERFACE
                             CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_USE_OPENMP)
endif()
message(STATUS "CGAL::Surface_mesh_geodesic_Delaunay: CGAL ${CGAL_VERSION}, Eigen ${SMGD_LINKS_EIGEN}, OpenMP ${SMGD_LINKS_OPENMP}")

# --- install and package config ---------------------------------------------------------------

if(CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_INSTALL)
  include(CMakePackageConfigHelpers)
  set(SMGD_CONFIG_INSTALL_DIR "${CMAKE_INSTALL_DATADIR}/cmake/CGAL_Surface_mesh_geodesic_Delaunay")

  install(DIRECTORY "${PROJECT_SOURCE_DIR}/include/"
          DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}"
          FILES_MATCHING PATTERN "*.h")
  install(TARGETS CGAL_Surface_mesh_geodesic_Delaunay EXPORT CGAL_Surface_mesh_geodesic_DelaunayTargets)
  install(EXPORT CGAL_Surface_mesh_geodesic_DelaunayTargets
          NAMESPACE CGAL::
          DESTINATION "${SMGD_CONFIG_INSTALL_DIR}")

  configure_package_config_file(
    "${PROJECT_SOURCE_DIR}/cmake/CGAL_Surface_mesh_geodesic_DelaunayConfig.cmake.in"
    "${PROJECT_BINARY_DIR}/CGAL_Surface_mesh_geodesic_DelaunayConfig.cmake"
    INSTALL_DESTINATION "${SMGD_CONFIG_INSTALL_DIR}")
  write_basic_package_version_file(
    "${PROJECT_BINARY_DIR}/CGAL_Surface_mesh_geodesic_DelaunayConfigVersion.cmake"
    COMPATIBILITY SameMinorVersion
    ARCH_INDEPENDENT)
  install(FILES "${PROJECT_BINARY_DIR}/CGAL_Surface_mesh_geodesic_DelaunayConfig.cmake"
                "${PROJECT_BINARY_DIR}/CGAL_Surface_mesh_geodesic_DelaunayConfigVersion.cmake"
          DESTINATION "${SMGD_CONFIG_INSTALL_DIR}")
  install(FILES "${PROJECT_SOURCE_DIR}/LICENSE" "${PROJECT_SOURCE_DIR}/README.md"
          DESTINATION "${CMAKE_INSTALL_DOCDIR}")
endif()

# --- the project's own programs: tests, examples, benchmarks ----------------------------------

set(SMGD_BUILD_TESTS OFF)
if(CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_BUILD_TESTS AND BUILD_TESTING)
  set(SMGD_BUILD_TESTS ON)
endif()

if(SMGD_BUILD_TESTS OR CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_BUILD_EXAMPLES
   OR CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_BUILD_BENCHMARKS)
  # every executable of the project lands in build/bin
  set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
  include("${PROJECT_SOURCE_DIR}/cmake/SMGDData.cmake")       # CGAL's meshes into build/data
  include("${PROJECT_SOURCE_DIR}/cmake/SMGDPrograms.cmake")   # SMGD::support, smgd_add_program()
endif()

if(SMGD_BUILD_TESTS)
  add_subdirectory(test)
endif()
if(CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_BUILD_BENCHMARKS)
  add_subdirectory(benchmark)
  add_subdirectory(doc/figures)   # the `figures` target (make_figures is not built by default)
endif()
if(CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_BUILD_DOC)
  add_subdirectory(doc)
endif()
