# Copyright (c) 2026 The Surface_mesh_geodesic_Delaunay project contributors.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Command-line behaviour of isotropic_simplification: a result in every output format, the
# progress and summary lines, determinism, and bad input (non-zero exit, one clear line on
# stderr, no output file written, the input never overwritten).
#   cmake -DPROGRAM=... -DDATA=<build>/data/meshes -DWORK=<dir> -P isotropic_simplification_cli.cmake

set(PROGRAM_NAME isotropic_simplification)
include("${CMAKE_CURRENT_LIST_DIR}/cli_test_support.cmake")

set(elephant "${DATA}/elephant.off")

# --- results --------------------------------------------------------------------------------
run(off ok "" "${elephant}" "${WORK}/out.off" --vertices 300 --seed 2 --iterations 4)
foreach(key "vertices=[0-9]+" "faces=[0-9]+" "iterations=[1-4]" "max_deviation=[0-9.e-]+"
        "samples_added_by_repair=[0-9]+" "valid=1" "time_s=[0-9.e-]+")
  if(NOT out MATCHES "${key}")
    fail("off: summary '${out}' lacks ${key}")
  endif()
endforeach()
# the asked count, plus what the repair added
string(REGEX MATCH "samples_added_by_repair=([0-9]+)" _ "${out}")
math(EXPR expected_vertices "300 + ${CMAKE_MATCH_1}")
if(NOT out MATCHES "vertices=${expected_vertices} ")
  fail("off: '${out}' should have ${expected_vertices} vertices")
endif()
if(NOT err MATCHES "initial: max deviation" OR NOT err MATCHES "iteration 1: max deviation [0-9.]+, mean [0-9.]+, moved [0-9]+")
  fail("off: progress on stderr is '${err}'")
endif()
string(REGEX MATCH "vertices=([0-9]+) faces=([0-9]+)" _ "${out}")
set(nv "${CMAKE_MATCH_1}")
set(nf "${CMAKE_MATCH_2}")
file(STRINGS "${WORK}/out.off" off LIMIT_COUNT 2)
list(GET off 1 counts)
if(NOT counts MATCHES "^${nv} ${nf} ")
  fail("off: header '${counts}', expected ${nv} vertices and ${nf} faces")
endif()
# elephant: closed, V - E + F = -4; a closed triangle mesh has E = 3F/2
math(EXPR chi "${nv} - (3 * ${nf}) / 2 + ${nf}")
if(NOT chi EQUAL -4)
  fail("off: Euler characteristic ${chi}, the input has -4")
endif()
file(GLOB leftovers "${WORK}/*.tmp*")
if(leftovers)
  fail("temporary files left: ${leftovers}")
endif()

foreach(ext ply obj stl)
  run(${ext} ok "" "${elephant}" "${WORK}/out.${ext}" --vertices 200 --quiet --mode paper --threads 1)
  if(NOT EXISTS "${WORK}/out.${ext}")
    fail("${ext}: no output file")
  endif()
  if(NOT err STREQUAL "")
    fail("${ext}: --quiet printed '${err}'")
  endif()
endforeach()

# same seed, any thread count: the same bytes
run(seed_a ok "" "${elephant}" "${WORK}/a.off" --vertices 150 --seed 7 --threads 1 --quiet)
run(seed_b ok "" "${elephant}" "${WORK}/b.off" --vertices 150 --seed 7 --threads 2 --quiet)
file(SHA256 "${WORK}/a.off" ha)
file(SHA256 "${WORK}/b.off" hb)
if(NOT ha STREQUAL hb)
  fail("seed 7 gave different files with 1 and 2 threads")
endif()
if(NOT out MATCHES "fitted=[1-9]")
  fail("seed_b: no vertex fitted to the input: '${out}'")
endif()

# --no-fit: no vertex fitted to the input, so another file
run(no_fit ok "" "${elephant}" "${WORK}/c.off" --vertices 150 --seed 7 --threads 2 --quiet --no-fit)
if(NOT out MATCHES "fitted=0( |\n|$)")
  fail("no_fit: the summary does not say fitted=0: '${out}'")
endif()
file(SHA256 "${WORK}/c.off" hc)
if(ha STREQUAL hc)
  fail("--no-fit gave the same file as the default")
endif()

# --- bad input ------------------------------------------------------------------------------
run(no_args error "usage" )
run(no_vertices error "--vertices" "${elephant}" "${WORK}/x.off")
run(bad_number error "--vertices" "${elephant}" "${WORK}/x.off" --vertices 12abc)
run(negative error "--vertices" "${elephant}" "${WORK}/x.off" --vertices -5)
run(zero error "--vertices 0" "${elephant}" "${WORK}/x.off" --vertices 0)
run(too_many error "expected 1 to" "${elephant}" "${WORK}/x.off" --vertices 100000)
run(bad_tolerance error "--tolerance" "${elephant}" "${WORK}/x.off" --vertices 50 --tolerance nan)
run(bad_mode error "--mode" "${elephant}" "${WORK}/x.off" --vertices 50 --mode fast)
run(bad_threads error "--threads" "${elephant}" "${WORK}/x.off" --vertices 50 --threads 0)
run(unknown_option error "unknown option" "${elephant}" "${WORK}/x.off" --vertices 50 --fast)
run(missing_file error "cannot open" "${WORK}/nothing.off" "${WORK}/x.off" --vertices 50)
# (polygons are triangulated: test/cli/bad_input_cli.cmake)
file(WRITE "${WORK}/segment.off" "OFF\n3 1 0\n0 0 0\n1 0 0\n1 1 0\n2 0 1\n")
run(two_vertex_face error "at least 3" "${WORK}/segment.off" "${WORK}/x.off" --vertices 2)
file(WRITE "${WORK}/truncated.off" "OFF\n4 2 0\n0 0 0\n1 0 0\n")
run(truncated error "" "${WORK}/truncated.off" "${WORK}/x.off" --vertices 2)
if(EXISTS "${WORK}/x.off")
  fail("an output file was written by a failed run")
endif()
# the output is the input (also through another path): refused, input untouched
file(COPY "${elephant}" DESTINATION "${WORK}")
file(SHA256 "${WORK}/elephant.off" before)
run(same_file error "is the input" "${WORK}/elephant.off" "${WORK}/elephant.off" --vertices 50)
run(same_file_other_path error "is the input" "${WORK}/elephant.off" "${WORK}/./elephant.off" --vertices 50)
file(SHA256 "${WORK}/elephant.off" after)
if(NOT before STREQUAL after)
  fail("the input was modified")
endif()
run(unwritable error "cannot write" "${elephant}" "${WORK}/no/such/dir/x.off" --vertices 50 --iterations 1)
