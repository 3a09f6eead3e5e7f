// Copyright (c) 2026 The Surface_mesh_geodesic_Delaunay project contributors.
// All rights reserved.
//
// This file is part of Surface_mesh_geodesic_Delaunay, a CGAL-style third-party package
// built on CGAL; it is not part of CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : Surface_mesh_geodesic_Delaunay developers

#ifndef CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_INTERNAL_CLOSEST_POINT_IN_TRIANGLE_H
#define CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_INTERNAL_CLOSEST_POINT_IN_TRIANGLE_H

namespace CGAL {
namespace Surface_mesh_geodesic_Delaunay {
namespace internal {

// The point of the triangle abc nearest to p, as barycentric weights w (of a, b, c): the
// region of the triangle's plane p projects into decides whether it is a corner, a point of
// an edge or an interior point.  Returns the squared distance.
inline double closest_point_in_triangle(const double p[3], const double a[3], const double b[3], const double c[3],
                                        double w[3])
{
  auto dot = [](const double* u, const double* v) { return u[0] * v[0] + u[1] * v[1] + u[2] * v[2]; };
  const double ab[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const double ac[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  const double ap[3] = {p[0] - a[0], p[1] - a[1], p[2] - a[2]};
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  auto set = [&](double wa, double wb, double wc) { w[0] = wa; w[1] = wb; w[2] = wc; };
  if(d1 <= 0 && d2 <= 0) set(1, 0, 0);
  else {
    const double bp[3] = {p[0] - b[0], p[1] - b[1], p[2] - b[2]};
    const double d3 = dot(ab, bp), d4 = dot(ac, bp);
    const double cp[3] = {p[0] - c[0], p[1] - c[1], p[2] - c[2]};
    const double d5 = dot(ab, cp), d6 = dot(ac, cp);
    const double vc = d1 * d4 - d3 * d2, vb = d5 * d2 - d1 * d6, va = d3 * d6 - d5 * d4;
    if(d3 >= 0 && d4 <= d3) set(0, 1, 0);
    else if(d6 >= 0 && d5 <= d6) set(0, 0, 1);
    else if(vc <= 0 && d1 >= 0 && d3 <= 0) { const double t = d1 / (d1 - d3); set(1 - t, t, 0); }
    else if(vb <= 0 && d2 >= 0 && d6 <= 0) { const double t = d2 / (d2 - d6); set(1 - t, 0, t); }
    else if(va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
      const double t = (d4 - d3) / ((d4 - d3) + (d5 - d6));
      set(0, 1 - t, t);
    } else {
      const double sum = va + vb + vc;
      if(!(sum > 0)) set(1, 0, 0);   // a degenerate triangle: its first corner
      else set(va / sum, vb / sum, vc / sum);
    }
  }
  double d = 0;
  for(int k = 0; k < 3; ++k) {
    const double q = w[0] * a[k] + w[1] * b[k] + w[2] * c[k];
    d += (p[k] - q) * (p[k] - q);
  }
  return d;
}

} // namespace internal
} // namespace Surface_mesh_geodesic_Delaunay
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_INTERNAL_CLOSEST_POINT_IN_TRIANGLE_H
