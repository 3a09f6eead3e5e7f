#!/usr/bin/env bash
# Copyright (c) 2026 The Surface_mesh_geodesic_Delaunay project contributors.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# The sanitizer pass of the README's test command (issue 6): builds the tests, the examples and
# the command-line programs once more with AddressSanitizer + UndefinedBehaviorSanitizer in
# build-sanitize/ (at -O1; any report aborts the program) and runs the unit and command-line
# tests there.  Left out: the corpus run (ctest -L corpus, minutes of work that the normal
# build covers), the examples, the compile-failure and install tests (they only build).
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build-sanitize \
      -DCGAL_SURFACE_MESH_GEODESIC_DELAUNAY_SANITIZERS=address,undefined \
      -DCGAL_SURFACE_MESH_GEODESIC_DELAUNAY_BUILD_BENCHMARKS=OFF \
      -DCGAL_SURFACE_MESH_GEODESIC_DELAUNAY_BUILD_DOC=OFF
# the tests and the programs the command-line tests run (not the examples: the normal build
# runs them)
cmake --build build-sanitize -j2 --target test_foundation test_exact_geodesic test_geodesic_Delaunay \
      test_isotropic_simplification geodesic_distances geodesic_delaunay isotropic_simplification \
      corpus_check fuzz_replay
# halt_on_error: the first report fails the test; detect_leaks: LeakSanitizer too
export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:abort_on_error=0"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
# Left out here too: the comparisons with SMSP at 1000 and 2000 sources.  Under the sanitizers
# SMSP itself (header code, instrumented with ours) and its single-source confirmations take
# minutes per case (measured: cow 1000 face sources 70 s, mech-holes-shark 1000 face sources
# over 10 min); the same code of ours runs sanitized with 100 sources and in the simplification
# tests, and unsanitized at 1000 and 2000 sources in the normal build.
ctest --test-dir build-sanitize --output-on-failure -j2 -L "unit|cli" \
      -E "Against_SMSP\.distances_and_labels/.*_(1000|2000)_"
