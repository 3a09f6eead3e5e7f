// Copyright (c) 2026 The Surface_mesh_geodesic_Delaunay project contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The length scale the tests state their tolerances in.

#ifndef SMGD_SUPPORT_GEOMETRY_H
#define SMGD_SUPPORT_GEOMETRY_H

#include <CGAL/Bbox_3.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/number_utils.h>

#include <cmath>

namespace smgd_support {

/// the length of the diagonal of the bounding box of the mesh `m`'s vertices
template <class Mesh>
double bbox_diagonal(const Mesh& m)
{
  const CGAL::Bbox_3 b = CGAL::Polygon_mesh_processing::bbox(m);
  return std::sqrt(CGAL::square(b.xmax() - b.xmin()) + CGAL::square(b.ymax() - b.ymin()) +
                   CGAL::square(b.zmax() - b.zmin()));
}

} // namespace smgd_support

#endif // SMGD_SUPPORT_GEOMETRY_H
