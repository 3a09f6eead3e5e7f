# Copyright (c) 2026 The Surface_mesh_geodesic_Delaunay project contributors.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# cmake -DBINARY_DIR=<build> -DTARGET=<target> -DEXPECTED=<message> -DMAX_ERRORS=<n> -P <this>
#
# Builds TARGET in BINARY_DIR.  With an empty EXPECTED the build must succeed; otherwise it must
# fail, its output must contain EXPECTED, and it must report at most MAX_ERRORS "error:" lines
# (a concept check is only useful if its error is not buried under pages of template noise).

execute_process(COMMAND "${CMAKE_COMMAND}" --build "${BINARY_DIR}" --target "${TARGET}"
                RESULT_VARIABLE result
                OUTPUT_VARIABLE output
                ERROR_VARIABLE output)

if(EXPECTED STREQUAL "")
  if(NOT result EQUAL 0)
    message(FATAL_ERROR "${TARGET} should compile but did not:\n${output}")
  endif()
  message(STATUS "${TARGET} compiles, as it should")
  return()
endif()

if(result EQUAL 0)
  message(FATAL_ERROR "${TARGET} compiled, but the concept checks should have rejected it")
endif()
string(FIND "${output}" "${EXPECTED}" position)
if(position EQUAL -1)
  message(FATAL_ERROR "${TARGET} failed to compile, but not with the expected message "
                      "'${EXPECTED}':\n${output}")
endif()
string(REGEX MATCHALL "error:" errors "${output}")
list(LENGTH errors number_of_errors)
if(number_of_errors GREATER MAX_ERRORS)
  message(FATAL_ERROR "${TARGET} failed with the expected message, but with ${number_of_errors} "
                      "error lines (at most ${MAX_ERRORS} wanted):\n${output}")
endif()
message(STATUS "${TARGET} was rejected with '${EXPECTED}' (${number_of_errors} error lines)")
