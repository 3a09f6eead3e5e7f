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

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/number_utils.h>

#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <limits>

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

// the corners of the triangle f of `g` (positions from `vpm`), as doubles
template <class Graph, class Vpm>
void face_corners(const Graph& g, const Vpm& vpm, typename boost::graph_traits<Graph>::face_descriptor f,
                  double a[3], double b[3], double c[3])
{
  const auto h = halfedge(f, g);
  const auto& pa = get(vpm, source(h, g));
  const auto& pb = get(vpm, target(h, g));
  const auto& pc = get(vpm, target(next(h, g), g));
  for(int k = 0; k < 3; ++k) { a[k] = CGAL::to_double(pa[k]); b[k] = CGAL::to_double(pb[k]); c[k] = CGAL::to_double(pc[k]); }
}

// A walk over the faces of `g` towards q: from the face `at`, to the neighbour across an edge
// that is nearest to q while one is strictly nearer, at most `max_steps` times.  `at` becomes
// the face reached, w the weights of its point nearest to q, a, b, c its corners.  Returns the
// squared distance from q to that point.  With `through_corners`, when that point is a corner
// the faces around the corner are neighbours too: off the surface, the nearest point of a face
// is often a corner, which its edge neighbours share, so without them the walk stops there
// short of the nearest face (measured on the output of bunny00 -> 2,000, walks over the input
// from a corner's nearest face to points of its faces: 546 of 15,984 stopped short, up to 610
// times too far, and 2 with the corners; with 7 points per face, 2,040 of 3,996 faces had one).
template <class Graph, class Vpm>
double walk_to_nearest_face(const Graph& g, const Vpm& vpm, const double q[3],
                            typename boost::graph_traits<Graph>::face_descriptor& at, double w[3],
                            double a[3], double b[3], double c[3], int max_steps, bool through_corners = false)
{
  typedef typename boost::graph_traits<Graph>::face_descriptor face_descriptor;
  const face_descriptor null_face = boost::graph_traits<Graph>::null_face();
  face_corners(g, vpm, at, a, b, c);
  double best = closest_point_in_triangle(q, a, b, c, w);
  for(int step = 0; step < max_steps; ++step) {
    face_descriptor nearer = null_face;
    double nearer_w[3], nearer_a[3], nearer_b[3], nearer_c[3];
    auto consider = [&](face_descriptor f) {
      if(f == null_face || f == at) return;
      double fw[3], fa[3], fb[3], fc[3];
      face_corners(g, vpm, f, fa, fb, fc);
      const double d = closest_point_in_triangle(q, fa, fb, fc, fw);
      // (only nearer by a relative 1e-9: of two faces as near, as at their common edge, the walk
      // stays on the one it is on at any scale, not on the one rounding favours)
      if(!(d < best * (1 - 1e-9))) return;
      best = d;
      nearer = f;
      std::copy(fw, fw + 3, nearer_w);
      std::copy(fa, fa + 3, nearer_a); std::copy(fb, fb + 3, nearer_b); std::copy(fc, fc + 3, nearer_c);
    };
    int corner = -1;
    if(through_corners)
      for(int k = 0; k < 3; ++k)
        if(w[k] == 1) corner = k;
    const auto h0 = halfedge(at, g);
    if(corner < 0) {
      for(auto h : CGAL::halfedges_around_face(h0, g)) consider(face(opposite(h, g), g));
    } else {
      // corner k is the source of h0 (0), its target (1) or the target of next(h0) (2)
      const auto hc = corner == 0 ? prev(h0, g) : (corner == 1 ? h0 : next(h0, g));
      for(auto h : CGAL::halfedges_around_target(hc, g)) consider(face(h, g));
      for(auto h : CGAL::halfedges_around_face(h0, g)) consider(face(opposite(h, g), g));
    }
    if(nearer == null_face) break;
    at = nearer;
    std::copy(nearer_w, nearer_w + 3, w);
    std::copy(nearer_a, nearer_a + 3, a); std::copy(nearer_b, nearer_b + 3, b); std::copy(nearer_c, nearer_c + 3, c);
  }
  return best;
}

// The face of `g` nearest to q reached from the vertex `from`: the nearest face of its star,
// then walk_to_nearest_face() from it (`through_corners` passed on).  `at` becomes that face
// (the null face when `from` is the null vertex or has no face), w the weights of its point
// nearest to q.  Returns the squared distance (infinity without a face).
template <class Graph, class Vpm>
double nearest_face_from_vertex(const Graph& g, const Vpm& vpm, const double q[3],
                                typename boost::graph_traits<Graph>::vertex_descriptor from,
                                typename boost::graph_traits<Graph>::face_descriptor& at, double w[3], int max_steps,
                                bool through_corners = false)
{
  typedef typename boost::graph_traits<Graph>::face_descriptor face_descriptor;
  const face_descriptor null_face = boost::graph_traits<Graph>::null_face();
  at = null_face;
  double best = std::numeric_limits<double>::infinity();
  if(from == boost::graph_traits<Graph>::null_vertex() || halfedge(from, g) == boost::graph_traits<Graph>::null_halfedge())
    return best;
  double a[3], b[3], c[3];
  for(auto h : CGAL::halfedges_around_target(from, g)) {
    const face_descriptor f = face(h, g);
    if(f == null_face) continue;
    face_corners(g, vpm, f, a, b, c);
    const double d = closest_point_in_triangle(q, a, b, c, w);
    if(d < best * (1 - 1e-9)) { best = d; at = f; }   // (ties: the first, as in the walk)
  }
  if(at == null_face) return best;
  return walk_to_nearest_face(g, vpm, q, at, w, a, b, c, max_steps, through_corners);
}

} // namespace internal
} // namespace Surface_mesh_geodesic_Delaunay
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_INTERNAL_CLOSEST_POINT_IN_TRIANGLE_H
