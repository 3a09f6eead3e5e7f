# Copyright (c) 2026 The Surface_mesh_geodesic_Delaunay project contributors.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# The corpus run (issue 6): every surface-mesh file of CGAL's data set and of Debian's
# assimp-testmodels goes through isotropic_simplification (target min(1000, V/4)) and
# geodesic_distances (min(100, V) random sources).  Each run must either write a result that
# corpus_check accepts, or exit non-zero with one "<program>: ..." line on stderr (notes aside)
# and write nothing.  A signal is a crash, running past TIMEOUT seconds a hang; both fail the
# test, and so does an invalid output or an unclear refusal.
#
#   cmake -DSIMPLIFY=... -DDISTANCES=... -DCHECK=... -DFILES=<list file> -DSHARD=i -DSHARDS=n
#         -DWORK=<dir> -DREPORT=<tsv> [-DTIMEOUT=s] -P run_corpus.cmake
#
# FILES lists one "<label>\t<path>" a line.  The shard takes every SHARDS-th file from SHARD.
# REPORT gets one line per file and program: label, program, outcome, detail.

if(NOT TIMEOUT)
  set(TIMEOUT 300)
endif()
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
file(STRINGS "${FILES}" entries)
set(report "")
set(failures 0)

# outcome of the last execute_process, in `outcome` and `detail`
macro(classify program output)
  set(detail "")
  if(rc STREQUAL "0")
    set(outcome "ok")
  elseif(rc MATCHES "^[0-9]+$")
    # a refusal: exactly one line that is not a note, "<program>: ...", and no output
    string(REGEX REPLACE "\n$" "" _err "${err}")
    string(REPLACE "\n" ";" _lines "${_err}")
    set(_clear 0)
    set(_unclear 0)
    foreach(_line IN LISTS _lines)
      if(_line MATCHES "^${program}: note: ")
      elseif(_line MATCHES "^${program}: [^ ].+")
        math(EXPR _clear "${_clear} + 1")
        set(detail "${_line}")
      else()
        math(EXPR _unclear "${_unclear} + 1")
      endif()
    endforeach()
    if(NOT _clear EQUAL 1 OR NOT _unclear EQUAL 0)
      set(outcome "UNCLEAR")
      set(detail "exit ${rc}, stderr: ${err}")
    elseif(EXISTS "${output}")
      set(outcome "INVALID")
      set(detail "refused but wrote ${output}: ${detail}")
    else()
      set(outcome "refused")
      string(REPLACE "${path}" "INPUT" detail "${detail}")
    endif()
  elseif(rc MATCHES "timeout")
    set(outcome "HANG")
    set(detail "over ${TIMEOUT} s")
  else()
    set(outcome "CRASH")
    set(detail "${rc}")
  endif()
endmacro()

# After classify(): an "ok" run's output goes through `corpus_check <ARGN>` (INVALID when it
# refuses); then one report line "<label> <program> <outcome> <detail>", and a failure for the
# outcomes that must not happen.  `prefix` and `suffix` frame corpus_check's verdict in the detail;
# `line_suffix` ends the line whatever the outcome.
macro(verify_and_record program prefix suffix line_suffix)
  if(outcome STREQUAL "ok")
    execute_process(COMMAND "${CHECK}" ${ARGN}
                    RESULT_VARIABLE crc OUTPUT_VARIABLE cout ERROR_VARIABLE cerr TIMEOUT ${TIMEOUT})
    string(STRIP "${cout}" cout)
    if(crc STREQUAL "0")
      set(detail "${prefix} ${cout}${suffix}")
    else()
      set(outcome "INVALID")
      set(detail "${cout} ${cerr}")
    endif()
  endif()
  string(REPLACE "\n" " " detail "${detail}")
  string(APPEND report "${label}\t${program}\t${outcome}\t${detail}${line_suffix}\n")
  if(outcome MATCHES "^(CRASH|HANG|INVALID|UNCLEAR)$")
    math(EXPR failures "${failures} + 1")
    message(SEND_ERROR "${label}: ${program}: ${outcome}: ${detail}")
  endif()
endmacro()

list(LENGTH entries n)
set(index 0)
foreach(entry IN LISTS entries)
  math(EXPR mine "${index} % ${SHARDS}")
  math(EXPR index "${index} + 1")
  if(NOT mine EQUAL SHARD)
    continue()
  endif()
  string(REPLACE "\t" ";" fields "${entry}")
  list(GET fields 0 label)
  list(GET fields 1 path)

  # the vertex count as the programs see it (after repair), for the target count
  execute_process(COMMAND "${CHECK}" vertices "${path}" RESULT_VARIABLE vrc OUTPUT_VARIABLE vout ERROR_QUIET
                  TIMEOUT ${TIMEOUT})
  set(vertices 4000)
  if(vrc STREQUAL "0" AND vout MATCHES "^([0-9]+) ([0-9]+)")
    set(vertices "${CMAKE_MATCH_1}")
    set(file_vertices "${CMAKE_MATCH_2}")
  else()
    set(file_vertices 400)
  endif()
  math(EXPR target "${vertices} / 4")
  if(target GREATER 1000)
    set(target 1000)
  elseif(target LESS 1)
    set(target 1)
  endif()
  set(sources 100)
  if(file_vertices LESS 100)
    set(sources ${file_vertices})
  endif()
  if(sources LESS 1)
    set(sources 1)
  endif()

  # --- isotropic_simplification -----------------------------------------------------------------
  set(output "${WORK}/simplified.off")
  file(REMOVE "${output}")
  string(TIMESTAMP t0 "%s")
  execute_process(COMMAND "${SIMPLIFY}" "${path}" "${output}" --vertices ${target} --seed 1 --quiet
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT ${TIMEOUT})
  string(TIMESTAMP t1 "%s")
  math(EXPR seconds "${t1} - ${t0}")
  classify(isotropic_simplification "${output}")
  set(added "")
  if(outcome STREQUAL "ok")
    string(REGEX MATCH "samples_added_by_repair=[0-9]+" added "${out}")
  endif()
  verify_and_record(isotropic_simplification "${target} asked," " ${added}" " (${seconds} s)"
                    simplification "${path}" "${output}")

  # --- geodesic_distances --------------------------------------------------------------------------
  set(output "${WORK}/distances.txt")
  file(REMOVE "${output}")
  execute_process(COMMAND "${DISTANCES}" "${path}" --random-sources ${sources} --seed 1 --output "${output}"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT ${TIMEOUT})
  classify(geodesic_distances "${output}")
  verify_and_record(geodesic_distances "${sources} sources," "" "" distances "${path}" "${output}" ${sources})
endforeach()

file(WRITE "${REPORT}" "${report}")
message(STATUS "corpus shard ${SHARD}/${SHARDS}: ${failures} failures, report ${REPORT}")
