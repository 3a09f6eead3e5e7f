# Copyright (c) 2026 The Surface_mesh_geodesic_Delaunay project contributors.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Defective input through isotropic_simplification and geodesic_distances (issue 6): each
# case either gives a result that corpus_check accepts, or a refusal (non-zero exit, one
# "<program>: ..." line, no output file); the outcome chosen for each case is asserted.
# Also: repeated runs with the same seed give the same bytes.
#   cmake -DSIMPLIFY=... -DDISTANCES=... -DCHECK=... -DDATA=<build>/data/meshes -DWORK=<dir>
#         -P bad_input_cli.cmake

file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")

function(fail msg)
  message(SEND_ERROR "FAIL: ${msg}")
endfunction()

# run_case(<name> <program path> <program name> <ok|error> <stderr regex or ""> <output> args...)
macro(run_case name program program_name expect regex output)
  file(REMOVE "${output}")
  execute_process(COMMAND "${program}" ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err
                  TIMEOUT 300)
  if("${expect}" STREQUAL "ok")
    if(NOT rc EQUAL 0)
      fail("${name}: exit ${rc}, stderr: ${err}")
    elseif(NOT EXISTS "${output}")
      fail("${name}: no output file")
    endif()
  else()
    if(rc EQUAL 0 OR NOT rc MATCHES "^[0-9]+$")
      fail("${name}: expected a refusal, got exit '${rc}', stdout: ${out}")
    endif()
    # notes on what the reading changed may come first
    string(REGEX REPLACE "${program_name}: note: [^\n]*\n" "" _error "${err}")
    if(NOT _error MATCHES "^${program_name}: [^\n]+\n$")
      fail("${name}: stderr is not one '${program_name}: ...' line: '${err}'")
    endif()
    if(EXISTS "${output}")
      fail("${name}: a refused run wrote ${output}")
    endif()
  endif()
  if(NOT "${regex}" STREQUAL "" AND NOT err MATCHES "${regex}")
    fail("${name}: stderr '${err}' does not match '${regex}'")
  endif()
endmacro()

# check(<name> simplification|distances <input> <output> [sources])
macro(check name kind input output)
  execute_process(COMMAND "${CHECK}" ${kind} "${input}" "${output}" ${ARGN}
                  RESULT_VARIABLE crc OUTPUT_VARIABLE cout ERROR_VARIABLE cerr)
  if(NOT crc EQUAL 0)
    fail("${name}: corpus_check ${kind}: ${cout}${cerr}")
  endif()
endmacro()

set(S "${WORK}/s.off")
set(D "${WORK}/d.txt")
set(tet_points "0 0 0\n1 0 0\n0 1 0\n0 0 1\n")
set(tet_faces "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n")

# --- unreadable, empty, point sets -----------------------------------------------------------
file(WRITE "${WORK}/empty.off" "")
file(WRITE "${WORK}/no_faces.off" "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n")
file(MAKE_DIRECTORY "${WORK}/a_directory.off")
foreach(case empty no_faces a_directory)
  run_case(${case}_s "${SIMPLIFY}" isotropic_simplification error "" "${S}" "${WORK}/${case}.off" "${S}" --vertices 4)
  run_case(${case}_d "${DISTANCES}" geodesic_distances error "" "${D}" "${WORK}/${case}.off" --source-vertices 0 --output "${D}")
endforeach()

# --- a header that declares more elements than the file holds: refused before CGAL allocates --
file(WRITE "${WORK}/huge_count.off" "OFF\n422222222 4 0\n0 0 0\n1 0 0\n")
file(WRITE "${WORK}/huge_count.ply"
     "ply\nformat ascii 1.0\nelement vertex 900000000\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n")
foreach(case huge_count.off huge_count.ply)
  run_case(${case}_s "${SIMPLIFY}" isotropic_simplification error "declares [0-9]+ (vertices|elements 'vertex'), more than its [0-9]+ bytes" "${S}" "${WORK}/${case}" "${S}" --vertices 4)
  run_case(${case}_d "${DISTANCES}" geodesic_distances error "declares [0-9]+ (vertices|elements 'vertex'), more than its [0-9]+ bytes" "${D}" "${WORK}/${case}" --source-vertices 0 --output "${D}")
endforeach()

# face lines whose corner count CGAL 5.5's reader would cast from a negative or huge double
file(WRITE "${WORK}/negative_corners.off" "OFF\n4 4 0\n${tet_points}-3 0 1 2\n3 0 1 3\n3 0 3 2\n3 1 2 3\n")
file(WRITE "${WORK}/huge_corners.off" "OFF\n4 4 0\n${tet_points}3 0 2 1\n3555555555555550 1 3\n3 0 3 2\n3 1 2 3\n")
file(WRITE "${WORK}/huge_index.off" "OFF\n4 4 0\n${tet_points}3 0 2 1\n3 0 21333333333333333333333333333 3\n3 0 3 2\n3 1 2 3\n")
run_case(huge_index_d "${DISTANCES}" geodesic_distances error "face 1 refers to a vertex that does not exist" "${D}"
         "${WORK}/huge_index.off" --source-vertices 0 --output "${D}")
# the keyword ends at its first character that is neither a letter nor a digit, as CGAL reads
# it: "OFF:" is OFF, and its face lines are checked too (found by the fuzz target)
file(WRITE "${WORK}/colon_keyword.off" "OFF:\n4 4 0\n${tet_points}3 0 2 1\n3 0 -01 3\n3 0 3 2\n3 1 2 3\n")
run_case(colon_keyword_d "${DISTANCES}" geodesic_distances error "face 1 refers to a vertex that does not exist" "${D}"
         "${WORK}/colon_keyword.off" --source-vertices 0 --output "${D}")
# binary OFF with little-endian counts (as ../shared/meshes/amo.off; the format is big-endian)
run_case(little_endian_d "${DISTANCES}" geodesic_distances error "little-endian counts, 4 vertices and 4 faces" "${D}"
         "${CMAKE_CURRENT_LIST_DIR}/inputs/little_endian_binary.off" --source-vertices 0 --output "${D}")
foreach(case negative_corners huge_corners)
  run_case(${case}_s "${SIMPLIFY}" isotropic_simplification error "face [0-9]+ declares .* corners" "${S}" "${WORK}/${case}.off" "${S}" --vertices 4)
  run_case(${case}_d "${DISTANCES}" geodesic_distances error "face [0-9]+ declares .* corners" "${D}" "${WORK}/${case}.off" --source-vertices 0 --output "${D}")
endforeach()

# --- NaN and infinite coordinates: refused ------------------------------------------------------
# (CGAL's text readers already fail on "nan" and "inf"; binary formats reach our own check)
file(WRITE "${WORK}/nan.off" "OFF\n4 4 0\n0 0 0\nnan 0 0\n0 1 0\n0 0 1\n${tet_faces}")
file(WRITE "${WORK}/inf.off" "OFF\n4 4 0\n0 0 0\n1 0 0\n0 inf 0\n0 0 1\n${tet_faces}")
foreach(case nan inf)
  run_case(${case}_s "${SIMPLIFY}" isotropic_simplification error "cannot read|NaN or infinite" "${S}" "${WORK}/${case}.off" "${S}" --vertices 4)
  run_case(${case}_d "${DISTANCES}" geodesic_distances error "cannot read|NaN or infinite" "${D}" "${WORK}/${case}.off" --source-vertices 0 --output "${D}")
endforeach()

# binary files: the readers take any bit pattern, our own check refuses it
foreach(file nan_coordinate_binary.stl inf_coordinate_binary.ply)
  run_case(${file}_s "${SIMPLIFY}" isotropic_simplification error "NaN or infinite" "${S}" "${CMAKE_CURRENT_LIST_DIR}/inputs/${file}" "${S}" --vertices 4)
  run_case(${file}_d "${DISTANCES}" geodesic_distances error "NaN or infinite" "${D}" "${CMAKE_CURRENT_LIST_DIR}/inputs/${file}" --source-vertices 0 --output "${D}")
endforeach()

# polygons that CGAL 5.5's triangulate_faces() broke (found by the fuzz target): once repaired, a
# pentagon whose diagonal is already an edge, and a degenerate polygon that crashed it; the
# fans of fan_triangulated() give valid meshes
foreach(file pentagon_whose_diagonal_is_an_edge.obj degenerate_polygon.obj)
  run_case(${file}_s "${SIMPLIFY}" isotropic_simplification ok "triangulated 1 polygons" "${S}"
           "${CMAKE_CURRENT_LIST_DIR}/inputs/${file}" "${S}" --vertices 4)
  check(${file}_s simplification "${CMAKE_CURRENT_LIST_DIR}/inputs/${file}" "${S}")
endforeach()
# a closed surface of a square and two triangles on its diagonal 0-2: the fan takes the other
# diagonal (1-3) and keeps the surface a 2-manifold (the square's best corner, 0, would not)
file(WRITE "${WORK}/square_with_diagonal.off" "OFF\n4 3 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n3 0 2 1\n3 0 3 2\n")
run_case(diagonal_d "${DISTANCES}" geodesic_distances ok "triangulated 1 polygons" "${D}"
         "${WORK}/square_with_diagonal.off" --source-vertices 0 --output "${D}")
check(diagonal_d distances "${WORK}/square_with_diagonal.off" "${D}" 1)

# --- polygons: triangulated, and said so; face sources on them refused -------------------------
run_case(quads_s "${SIMPLIFY}" isotropic_simplification ok "triangulated [0-9]+ polygons" "${S}"
         "${DATA}/cross_quad.off" "${S}" --vertices 40 --seed 1)
check(quads_s simplification "${DATA}/cross_quad.off" "${S}")
run_case(quads_d "${DISTANCES}" geodesic_distances ok "triangulated [0-9]+ polygons" "${D}"
         "${DATA}/cross_quad.off" --source-vertices 0 --output "${D}")
check(quads_d distances "${DATA}/cross_quad.off" "${D}" 1)
file(WRITE "${WORK}/quad_face_source.txt" "f 0 0.25 0.25 0.5\n")
run_case(quad_face_source "${DISTANCES}" geodesic_distances error "need a triangle" "${D}"
         "${DATA}/cross_quad.off" --sources "${WORK}/quad_face_source.txt" --output "${D}")

# --- a polygon that uses a vertex twice (CGAL 5.5's orientation loops forever on it) -------------
file(WRITE "${WORK}/repeated.off" "OFF\n5 1 0\n0 0 0\n2 0 0\n2 2 0\n1 1 0\n0 2 0\n7 0 1 3 2 4 3 0\n")
run_case(repeated_vertex_d "${DISTANCES}" geodesic_distances error "uses vertex [0-9]+ twice" "${D}"
         "${WORK}/repeated.off" --source-vertices 0 --output "${D}")
# the repair splits it into polygons that do not
run_case(repeated_vertex_s "${SIMPLIFY}" isotropic_simplification ok "repaired" "${S}" "${WORK}/repeated.off" "${S}" --vertices 4)
check(repeated_vertex_s simplification "${WORK}/repeated.off" "${S}")

# --- non-manifold: two tetrahedra sharing a vertex ---------------------------------------------
# isotropic_simplification splits the vertex (a new mesh is written anyway); geodesic_distances
# must keep the file's numbering and refuses
file(WRITE "${WORK}/bowtie.off"
     "OFF\n7 8 0\n${tet_points}-1 0 0\n0 -1 0\n0 0 -1\n${tet_faces}3 0 4 5\n3 0 6 4\n3 0 5 6\n3 4 6 5\n")
run_case(nonmanifold_s "${SIMPLIFY}" isotropic_simplification ok "non-manifold vertices split" "${S}"
         "${WORK}/bowtie.off" "${S}" --vertices 8 --seed 1)
check(nonmanifold_s simplification "${WORK}/bowtie.off" "${S}")
run_case(nonmanifold_d "${DISTANCES}" geodesic_distances error "not an oriented 2-manifold" "${D}"
         "${WORK}/bowtie.off" --source-vertices 0 --output "${D}")

# --- an isolated vertex: unreachable for geodesic_distances, dropped by the repair -----------
file(WRITE "${WORK}/isolated.off" "OFF\n5 4 0\n${tet_points}5 5 5\n${tet_faces}")
run_case(isolated_d "${DISTANCES}" geodesic_distances ok "" "${D}" "${WORK}/isolated.off" --source-vertices 0 --output "${D}")
check(isolated_d distances "${WORK}/isolated.off" "${D}" 1)
file(STRINGS "${D}" lines)
list(GET lines 4 last)
if(NOT last STREQUAL "inf -1")
  fail("isolated_d: the isolated vertex has '${last}', expected 'inf -1'")
endif()
run_case(isolated_s "${SIMPLIFY}" isotropic_simplification ok "repaired" "${S}" "${WORK}/isolated.off" "${S}" --vertices 4)
check(isolated_s simplification "${WORK}/isolated.off" "${S}")

# --- duplicate points: two triangles of a square that do not share their diagonal's points ----
# geodesic_distances keeps them apart (the second triangle is unreachable); the repair merges them
file(WRITE "${WORK}/duplicates.off" "OFF\n6 2 0\n0 0 0\n1 0 0\n1 1 0\n0 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 3 4 5\n")
run_case(duplicates_d "${DISTANCES}" geodesic_distances ok "" "${D}" "${WORK}/duplicates.off" --source-vertices 1 --output "${D}")
check(duplicates_d distances "${WORK}/duplicates.off" "${D}" 1)
file(STRINGS "${D}" lines)
list(GET lines 5 far)
if(NOT far STREQUAL "inf -1")
  fail("duplicates_d: vertex 5 of the other triangle has '${far}', expected 'inf -1'")
endif()
run_case(duplicates_s "${SIMPLIFY}" isotropic_simplification ok "repaired" "${S}" "${WORK}/duplicates.off" "${S}" --vertices 4)
check(duplicates_s simplification "${WORK}/duplicates.off" "${S}")

# --- zero-area faces and a zero-length edge in a flat grid -------------------------------------
# 4 x 4 vertices; vertex 5 moved onto vertex 6 (a zero-length edge, two zero-area faces), vertex 9
# onto the segment 8-10 (a zero-area face)
set(points "")
foreach(j RANGE 3)
  foreach(i RANGE 3)
    set(x ${i})
    set(y ${j})
    if(i EQUAL 1 AND j EQUAL 1)
      set(x 2)
    elseif(i EQUAL 1 AND j EQUAL 2)
      set(y 2)
    endif()
    string(APPEND points "${x} ${y} 0\n")
  endforeach()
endforeach()
set(faces "")
foreach(j RANGE 2)
  foreach(i RANGE 2)
    math(EXPR a "4 * ${j} + ${i}")
    math(EXPR b "${a} + 1")
    math(EXPR c "${a} + 5")
    math(EXPR d "${a} + 4")
    string(APPEND faces "3 ${a} ${b} ${c}\n3 ${a} ${c} ${d}\n")
  endforeach()
endforeach()
file(WRITE "${WORK}/degenerate.off" "OFF\n16 18 0\n${points}${faces}")
run_case(degenerate_d "${DISTANCES}" geodesic_distances ok "" "${D}" "${WORK}/degenerate.off" --source-vertices 0,15 --output "${D}")
check(degenerate_d distances "${WORK}/degenerate.off" "${D}" 2)
file(STRINGS "${D}" lines)
foreach(line IN LISTS lines)
  if(line MATCHES "inf|nan")
    fail("degenerate_d: a vertex of the connected grid got '${line}'")
  endif()
endforeach()
run_case(degenerate_s "${SIMPLIFY}" isotropic_simplification ok "" "${S}" "${WORK}/degenerate.off" "${S}" --vertices 6 --seed 1)
check(degenerate_s simplification "${WORK}/degenerate.off" "${S}")

# --- target counts ------------------------------------------------------------------------------
# all the vertices
run_case(all_vertices "${SIMPLIFY}" isotropic_simplification ok "" "${S}" "${DATA}/cube.off" "${S}" --vertices 8 --quiet)
check(all_vertices simplification "${DATA}/cube.off" "${S}")
# fewer than 4 per component: the repair adds samples (reported); the result is still valid
run_case(few_per_component "${SIMPLIFY}" isotropic_simplification ok "" "${S}" "${DATA}/blobby_3cc.off" "${S}" --vertices 5 --quiet)
check(few_per_component simplification "${DATA}/blobby_3cc.off" "${S}")
if(NOT out MATCHES "samples_added_by_repair=[1-9]")
  fail("few_per_component: '${out}' reports no sample added by the repair")
endif()

# --- the same seed twice: the same bytes --------------------------------------------------------
foreach(k 1 2)
  run_case(repeat_s${k} "${SIMPLIFY}" isotropic_simplification ok "" "${WORK}/r${k}.off" "${DATA}/knot1.off" "${WORK}/r${k}.off"
           --vertices 300 --seed 5 --quiet)
  run_case(repeat_d${k} "${DISTANCES}" geodesic_distances ok "" "${WORK}/r${k}.txt" "${DATA}/knot1.off"
           --random-sources 50 --seed 5 --output "${WORK}/r${k}.txt")
endforeach()
foreach(ext off txt)
  file(SHA256 "${WORK}/r1.${ext}" h1)
  file(SHA256 "${WORK}/r2.${ext}" h2)
  if(NOT h1 STREQUAL h2)
    fail("repeat: two runs with seed 5 wrote different .${ext} files")
  endif()
endforeach()
