# Copyright (c) 2026 The Surface_mesh_geodesic_Delaunay project contributors.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# A tiny downstream project, configured and built by the consumer.* tests:
#   -DSMGD_CONSUMER_MODE=package       find_package() of the installed package
#   -DSMGD_CONSUMER_MODE=subdirectory  add_subdirectory(<source tree of the package>)

cmake_minimum_required(VERSION 3.18)
project(smgd_consumer LANGUAGES CXX)

if(SMGD_CONSUMER_MODE STREQUAL "subdirectory")
  add_subdirectory("${SMGD_SOURCE_DIR}" smgd)
else()
  find_package(CGAL_Surface_mesh_geodesic_Delaunay 0.1 REQUIRED)
  message(STATUS "smgd_consumer: package config in ${CGAL_Surface_mesh_geodesic_Delaunay_DIR}")
endif()

add_executable(smgd_consumer main.cpp)
target_link_libraries(smgd_consumer PRIVATE CGAL::Surface_mesh_geodesic_Delaunay)
