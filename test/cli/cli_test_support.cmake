# Copyright (c) 2026 The Surface_mesh_geodesic_Delaunay project contributors.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Shared by the command-line tests (include() it after setting PROGRAM,
# PROGRAM_NAME and WORK): a fresh work directory, fail(), and
#   run(<name> <expect: ok|error> <stderr regex or ""> args...)
# which runs PROGRAM and leaves rc, out and err set. An "error" run must exit
# non-zero with exactly one "<PROGRAM_NAME>: ..." line on stderr.

file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")

function(fail msg)
  message(SEND_ERROR "FAIL: ${msg}")
endfunction()

macro(run name expect regex)
  execute_process(COMMAND "${PROGRAM}" ${ARGN}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if("${expect}" STREQUAL "ok")
    if(NOT rc EQUAL 0)
      fail("${name}: exit ${rc}, stderr: ${err}")
    endif()
  else()
    if(rc EQUAL 0)
      fail("${name}: accepted, stdout: ${out}")
    endif()
    if(NOT err MATCHES "^${PROGRAM_NAME}: [^\n]+\n")
      fail("${name}: stderr is not one '${PROGRAM_NAME}: ...' line: '${err}'")
    endif()
    if(NOT "${regex}" STREQUAL "" AND NOT err MATCHES "${regex}")
      fail("${name}: stderr '${err}' does not match '${regex}'")
    endif()
  endif()
endmacro()
