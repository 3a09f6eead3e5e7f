# Copyright (c) 2026 The Surface_mesh_geodesic_Delaunay project contributors.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# The tests, all run by ctest.  CGAL translation units compile slowly, so tests are grouped into
# few GoogleTest executables; each TEST() becomes one ctest test named <executable>.<Suite>.<Test>.
#
#   smgd_add_test_executable(<name> <source>...)
#       a GoogleTest executable (gtest_main is linked: write no main()) in build/bin, linked with
#       the package and SMGD::support (<smgd_support/data.h>), -Wall -Wextra, with this folder
#       on its include path (for "Geodesic_traits_3_archetype.h").

find_package(GTest REQUIRED)
include(GoogleTest)

function(smgd_add_test_executable name)
  smgd_add_program(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE "${CMAKE_CURRENT_FUNCTION_LIST_DIR}")
  gtest_discover_tests(${name}
                       TEST_PREFIX "${name}."
                       WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}"
                       DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS "unit")
endfunction()

# named parameters, the generic plumbing on Surface_mesh and Polyhedron_3, the data helper,
# and the GeodesicTraits_3 archetype instantiating every public function
smgd_add_test_executable(test_foundation test_foundation.cpp test_traits_archetype.cpp)

# exact geodesic distances against CGAL's Surface_mesh_shortest_path and oracle-free properties
smgd_add_test_executable(test_exact_geodesic test_exact_geodesic.cpp)
# OpenMesh through CGAL's graph adaptor, when Debian's libopenmesh-dev is installed
find_package(OpenMesh CONFIG QUIET)
if(OpenMesh_FOUND)
  target_sources(test_exact_geodesic PRIVATE test_exact_geodesic_openmesh.cpp)
  target_link_libraries(test_exact_geodesic PRIVATE OpenMeshCore)
  # GCC 12 flags OpenMesh 9's own property vectors (inlined from its headers) as maybe-uninitialized
  set_source_files_properties(test_exact_geodesic_openmesh.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
else()
  message(STATUS "OpenMesh not found (Debian package libopenmesh-dev): its geodesic test is not built")
endif()

# Command-line programs: test/cli/<program>_cli.cmake runs build/bin/<program> on real meshes
# (results, formats, bad input).  examples/ is added after test/, so the target does not exist
# yet here: test the option, not the target.
function(smgd_add_cli_test program)
  if(CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_BUILD_EXAMPLES)
    add_test(NAME cli.${program}
             COMMAND "${CMAKE_COMMAND}" -DPROGRAM=$<TARGET_FILE:${program}>
                     -DDATA=${SMGD_DATA_DIR}/meshes -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_${program}
                     -P "${CMAKE_CURRENT_SOURCE_DIR}/cli/${program}_cli.cmake")
    set_tests_properties(cli.${program} PROPERTIES LABELS "cli")
  endif()
endfunction()

smgd_add_cli_test(geodesic_distances)

# --- add further test executables here ----------------------------------------------------------

# --- compile-time concept checks must reject wrong arguments with one readable error -----------
# Each case is a target outside `all`; the test builds it and expects the build to fail with the
# given message as its only error.
function(smgd_add_compile_failure_test case expected_message)
  set(target compile_failure_${case})
  smgd_add_program(${target} compile_failure/concept_violations.cpp)
  set_target_properties(${target} PROPERTIES EXCLUDE_FROM_ALL ON)
  target_compile_definitions(${target} PRIVATE SMGD_CASE_${case})
  add_test(NAME compile_failure.${case}
           COMMAND "${CMAKE_COMMAND}"
                   -DBINARY_DIR=${CMAKE_BINARY_DIR} -DTARGET=${target}
                   "-DEXPECTED=${expected_message}" -DMAX_ERRORS=1
                   -P "${CMAKE_CURRENT_SOURCE_DIR}/compile_failure/expect_compile_failure.cmake")
  # two builds of the same tree must not run at once
  set_tests_properties(compile_failure.${case} PROPERTIES RESOURCE_LOCK smgd_build_tree LABELS "compile")
endfunction()

smgd_add_compile_failure_test(wrong_point_type
  "vertex_angle_sums(): vertex_point_map must be a model of ReadablePropertyMap")
smgd_add_compile_failure_test(read_only_output_map
  "vertex_angle_sums(): vertex_angle_sum_map must be a model of WritablePropertyMap")
smgd_add_compile_failure_test(not_a_graph
  "vertex_angle_sums(): TriangleMesh must be a model of FaceListGraph and HalfedgeListGraph")
smgd_add_compile_failure_test(edge_lengths_not_numbers
  "vertex_angle_sums(): edge_length_map must be a model of ReadablePropertyMap")

# --- the installed package and add_subdirectory() from a tiny out-of-tree consumer -------------
foreach(mode package subdirectory)
  add_test(NAME consumer.${mode}
           COMMAND "${CMAKE_COMMAND}"
                   -DMODE=${mode}
                   -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                   -DBINARY_DIR=${PROJECT_BINARY_DIR}
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer_${mode}
                   -DGENERATOR=${CMAKE_GENERATOR}
                   -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
                   -P "${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer.cmake")
  set_tests_properties(consumer.${mode} PROPERTIES LABELS "install" TIMEOUT 600)
endforeach()

# --- configuring without CGAL's data set succeeds and names the Debian package -----------------
add_test(NAME data.configure_without_tarball
         COMMAND "${CMAKE_COMMAND}"
                 -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/configure_without_tarball
                 -DGENERATOR=${CMAKE_GENERATOR}
                 -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
                 -P "${CMAKE_CURRENT_SOURCE_DIR}/configure_without_data.cmake")
set_tests_properties(data.configure_without_tarball PROPERTIES LABELS "install" TIMEOUT 300)

# geodesic Voronoi diagram and Delaunay triangulation: validity, SMSP labels, 2D Delaunay, exact edges
smgd_add_test_executable(test_geodesic_Delaunay test_geodesic_Delaunay.cpp)

smgd_add_cli_test(geodesic_delaunay)

# isotropic simplification: topology on real meshes, the paper's rule by brute force with SMSP,
# determinism and thread-count invariance, the visitor, bad input; test_reliability.cpp: random
# meshes against SMSP, scale invariance, calls from several threads
smgd_add_test_executable(test_isotropic_simplification test_isotropic_simplification.cpp test_reliability.cpp)
# the output's shape figures, the same as the benchmark tables'
target_include_directories(test_isotropic_simplification PRIVATE "${PROJECT_SOURCE_DIR}/benchmark")

smgd_add_cli_test(isotropic_simplification)

# --- the corpus run: every surface mesh of CGAL's data set and of Debian's assimp-testmodels ----
# through isotropic_simplification and geodesic_distances; `ctest -L corpus` runs it alone and
# writes build/test/corpus/REPORT.md (its last copy is committed as test/corpus/REPORT.md).
if(CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_BUILD_EXAMPLES)
  smgd_add_program(corpus_check corpus/corpus_check.cpp)
  set(SMGD_ASSIMP_MODELS_DIR "/usr/share/assimp/models" CACHE PATH
      "Debian's assimp-testmodels, part of the corpus run")
  set(corpus_entries "")
  foreach(folder meshes)  # points_3/ holds point sets, not surfaces
    file(GLOB_RECURSE found "${SMGD_DATA_DIR}/${folder}/*")
    list(SORT found)
    foreach(f IN LISTS found)
      if(f MATCHES "\\.([oO][fF][fF]|[pP][lL][yY]|[oO][bB][jJ]|[sS][tT][lL])$")
        file(RELATIVE_PATH label "${SMGD_DATA_DIR}" "${f}")
        string(APPEND corpus_entries "cgal-data/${label}\t${f}\n")
      endif()
    endforeach()
  endforeach()
  if(IS_DIRECTORY "${SMGD_ASSIMP_MODELS_DIR}")
    file(GLOB_RECURSE found "${SMGD_ASSIMP_MODELS_DIR}/*")
    list(SORT found)
    foreach(f IN LISTS found)
      if(f MATCHES "\\.([oO][fF][fF]|[pP][lL][yY]|[oO][bB][jJ]|[sS][tT][lL])$")
        file(RELATIVE_PATH label "${SMGD_ASSIMP_MODELS_DIR}" "${f}")
        string(APPEND corpus_entries "assimp/${label}\t${f}\n")
      endif()
    endforeach()
  else()
    message(STATUS "${SMGD_ASSIMP_MODELS_DIR} not found (Debian package assimp-testmodels): "
                   "the corpus run covers CGAL's data set only")
  endif()
  # defective input, one case each (test/cli/bad_input_cli.cmake)
  add_test(NAME cli.bad_input
           COMMAND "${CMAKE_COMMAND}"
                   -DSIMPLIFY=$<TARGET_FILE:isotropic_simplification>
                   -DDISTANCES=$<TARGET_FILE:geodesic_distances>
                   -DCHECK=$<TARGET_FILE:corpus_check>
                   -DDATA=${SMGD_DATA_DIR}/meshes -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_bad_input
                   -P "${CMAKE_CURRENT_SOURCE_DIR}/cli/bad_input_cli.cmake")
  set_tests_properties(cli.bad_input PROPERTIES LABELS "cli")

  set(corpus_dir "${CMAKE_CURRENT_BINARY_DIR}/corpus")
  file(WRITE "${corpus_dir}/files.txt" "${corpus_entries}")
  set(corpus_shards 2)
  set(corpus_reports "")
  math(EXPR last_shard "${corpus_shards} - 1")
  foreach(shard RANGE ${last_shard})
    add_test(NAME corpus.shard${shard}
             COMMAND "${CMAKE_COMMAND}"
                     -DSIMPLIFY=$<TARGET_FILE:isotropic_simplification>
                     -DDISTANCES=$<TARGET_FILE:geodesic_distances>
                     -DCHECK=$<TARGET_FILE:corpus_check>
                     -DFILES=${corpus_dir}/files.txt -DSHARD=${shard} -DSHARDS=${corpus_shards}
                     -DWORK=${corpus_dir}/work${shard} -DREPORT=${corpus_dir}/shard${shard}.tsv
                     -DTIMEOUT=120
                     -P "${CMAKE_CURRENT_SOURCE_DIR}/corpus/run_corpus.cmake")
    set_tests_properties(corpus.shard${shard} PROPERTIES LABELS "corpus" TIMEOUT 1800)
    list(APPEND corpus_reports "${corpus_dir}/shard${shard}.tsv")
  endforeach()
  string(REPLACE ";" "," corpus_reports_arg "${corpus_reports}")
  add_test(NAME corpus.report
           COMMAND "${CMAKE_COMMAND}" "-DREPORTS=${corpus_reports_arg}" -DOUTPUT=${corpus_dir}/REPORT.md
                   -P "${CMAKE_CURRENT_SOURCE_DIR}/corpus/merge_report.cmake")
  set_tests_properties(corpus.report PROPERTIES LABELS "corpus" DEPENDS "corpus.shard0;corpus.shard1")
endif()

# --- fuzzing the command-line programs' parsing (test/fuzz/fuzz_command_line_input.cpp) ------------
# Normal build: the fuzz entry point with a main() that replays the seeds and the regression
# inputs (crashes the fuzzer found), as a test.  With CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_BUILD_FUZZERS
# (a clang build, e.g. cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++
# -DCGAL_SURFACE_MESH_GEODESIC_DELAUNAY_BUILD_FUZZERS=ON -DCGAL_SURFACE_MESH_GEODESIC_DELAUNAY_WITH_OPENMP=OFF):
# the libFuzzer binary, and `cmake --build build-fuzz --target fuzz` runs it for
# SMGD_FUZZ_SECONDS (default 300) from the seeds; crashes land in build-fuzz/test/fuzz_artifacts.
file(GLOB fuzz_inputs "${CMAKE_CURRENT_SOURCE_DIR}/fuzz/seeds/*" "${CMAKE_CURRENT_SOURCE_DIR}/fuzz/regressions/*")
list(SORT fuzz_inputs)
if(CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_BUILD_FUZZERS needs clang (libFuzzer): "
                        "configure a separate build with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  smgd_add_program(fuzz_command_line_input fuzz/fuzz_command_line_input.cpp)
  target_compile_definitions(fuzz_command_line_input PRIVATE SMGD_LIBFUZZER)
  target_compile_options(fuzz_command_line_input PRIVATE -fsanitize=fuzzer,address,undefined -O1 -g)
  target_link_options(fuzz_command_line_input PRIVATE -fsanitize=fuzzer,address,undefined)
  set(SMGD_FUZZ_SECONDS 300 CACHE STRING "How long the fuzz target runs")
  set(fuzz_work "${CMAKE_CURRENT_BINARY_DIR}/fuzz_corpus")
  set(fuzz_artifacts "${CMAKE_CURRENT_BINARY_DIR}/fuzz_artifacts/")
  add_custom_target(fuzz
                    COMMAND "${CMAKE_COMMAND}" -E make_directory "${fuzz_work}" "${fuzz_artifacts}"
                    COMMAND fuzz_command_line_input -max_total_time=${SMGD_FUZZ_SECONDS} -timeout=30
                            -rss_limit_mb=4096 -artifact_prefix=${fuzz_artifacts}
                            "${fuzz_work}" "${CMAKE_CURRENT_SOURCE_DIR}/fuzz/seeds"
                    DEPENDS fuzz_command_line_input
                    COMMENT "fuzzing the command-line parsing for ${SMGD_FUZZ_SECONDS} s"
                    USES_TERMINAL VERBATIM)
else()
  smgd_add_program(fuzz_replay fuzz/fuzz_command_line_input.cpp)
  add_test(NAME fuzz.replay_seeds_and_regressions COMMAND fuzz_replay ${fuzz_inputs})
  set_tests_properties(fuzz.replay_seeds_and_regressions PROPERTIES LABELS "unit"
                       PASS_REGULAR_EXPRESSION "replayed [1-9][0-9]* inputs"
                       TIMEOUT 300)  # every input takes well under a second; a hang must fail
endif()
