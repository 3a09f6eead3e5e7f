// Copyright (c) 2026 The Surface_mesh_geodesic_Delaunay project contributors.
// All rights reserved.
//
// This file is part of Surface_mesh_geodesic_Delaunay, a CGAL-style third-party package
// built on CGAL; it is not part of CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : Surface_mesh_geodesic_Delaunay developers

#ifndef CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_H
#define CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_H

/// \file Surface_mesh_geodesic_Delaunay.h
/// Includes every public header of the package.

#include <CGAL/Surface_mesh_geodesic_Delaunay/parameters.h>
#include <CGAL/Surface_mesh_geodesic_Delaunay/Exact_geodesic_distances_3.h>
#include <CGAL/Surface_mesh_geodesic_Delaunay/exact_geodesic_distances.h>
#include <CGAL/Surface_mesh_geodesic_Delaunay/vertex_angle_sums.h>
#include <CGAL/Surface_mesh_geodesic_Delaunay/Geodesic_Delaunay_triangulation_3.h>
#include <CGAL/Surface_mesh_geodesic_Delaunay/geodesic_Delaunay_triangulation.h>
#include <CGAL/Surface_mesh_geodesic_Delaunay/geodesic_Voronoi_labelling.h>
#include <CGAL/Surface_mesh_geodesic_Delaunay/geodesic_sampling.h>
#include <CGAL/Surface_mesh_geodesic_Delaunay/Isotropic_simplification_result.h>
#include <CGAL/Surface_mesh_geodesic_Delaunay/isotropic_simplification.h>

#endif // CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_H
