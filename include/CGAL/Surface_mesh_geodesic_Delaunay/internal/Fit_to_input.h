// Copyright (c) 2026 The Surface_mesh_geodesic_Delaunay project contributors.
// All rights reserved.
//
// This file is part of Surface_mesh_geodesic_Delaunay, a CGAL-style third-party package
// built on CGAL; it is not part of CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : Surface_mesh_geodesic_Delaunay developers

#ifndef CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_INTERNAL_FIT_TO_INPUT_H
#define CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_INTERNAL_FIT_TO_INPUT_H

#include <CGAL/Surface_mesh_geodesic_Delaunay/internal/Closest_point_in_triangle.h>
#include <CGAL/Surface_mesh_geodesic_Delaunay/internal/Projected_relaxation.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_geodesic_Delaunay {
namespace internal {

/*
 * Moves that made the output cut through itself go back: the vertices of the faces that
 * intersect another face (PMP::self_intersections) are put back where `moved` (vertex, position
 * before) says, latest move first, so that a vertex moved several times ends where it started;
 * at most 4 rounds.  Returns the number of entries of `moved` undone (they get the null vertex).
 */
template <class Kernel, class PolygonMesh, class OutputVpm>
std::size_t undo_intersecting_moves(PolygonMesh& out, const OutputVpm& vpm,
                                    std::vector<std::pair<typename boost::graph_traits<PolygonMesh>::vertex_descriptor,
                                                          typename Kernel::Point_3> >& moved)
{
  typedef typename boost::graph_traits<PolygonMesh>::vertex_descriptor vertex_descriptor;
  typedef typename boost::graph_traits<PolygonMesh>::face_descriptor face_descriptor;
  const vertex_descriptor null_vertex = boost::graph_traits<PolygonMesh>::null_vertex();
  std::size_t undone = 0;
  for(int round = 0; round < 4 && undone < moved.size(); ++round) {
    const std::vector<face_descriptor> intersecting = faces_that_intersect<Kernel>(out, vpm);
    if(intersecting.empty()) break;
    auto bad = get(CGAL::dynamic_vertex_property_t<bool>(), out);
    for(vertex_descriptor v : vertices(out)) put(bad, v, false);
    for(face_descriptor f : intersecting)
      for(vertex_descriptor v : CGAL::vertices_around_face(halfedge(f, out), out)) put(bad, v, true);
    std::size_t this_round = 0;
    for(auto it = moved.rbegin(); it != moved.rend(); ++it) {
      if(it->first == null_vertex || !get(bad, it->first)) continue;
      put(vpm, it->first, it->second);
      it->first = null_vertex;
      ++this_round;
    }
    undone += this_round;
    if(this_round == 0) break;
  }
  return undone;
}

/*
 * Fitting the output to the input, last in the output optimisation.  The output's vertices lie
 * on the input surface, so on every curved part its triangles are chords, all on one side of
 * the surface: the distance between the two is the chords' sagitta, largest at the tips and
 * ridges.  Here every interior output vertex moves along its normal by a damped least-squares
 * offset: the input's points (its vertices) are matched to their closest output faces, and a
 * vertex moves by `gain` times sum(w s) / sum(w^2) over the points matched to its faces (s:
 * the point's distance to the output, signed by the side of the interpolated vertex normal it
 * is on; w: the vertex's barycentric weight at the matched point), at most `clamp` times its
 * mean incident edge.  The output then crosses the input instead of lying on one side of it.
 * Measured (seed 1; bunny00 -> 2,000 and 5,000, refined_elephant and armadillo -> 2,000): the
 * symmetric Hausdorff distance 0.916 -> 0.665, 0.601 -> 0.408, 0.955 -> 0.698, 1.292 -> 1.203 %
 * of the diagonal; gains 0.5 and 1, two or three passes, a clamp of half the mean edge: none
 * better on all of them.
 *
 * A point is matched by a walk over the output from the output vertex of its Voronoi cell's
 * sample (`start`, per point): the nearest face of that vertex's star, then across edges while
 * a neighbour face is nearer.  Unlike a closest-point search this cannot match a point to
 * another sheet of a thin part.  A move is refused when it turns an incident triangle over or
 * folds one onto a neighbour (star_stays_unfolded(), as in lower_deviation_peaks(), where that
 * guard mends armadillo -> 2,077 seed 8), or brings the worst `target_score()` of the vertex's
 * star under the smaller of its start value and `floor`, and then half and a quarter of the offset are tried; border
 * vertices stay.
 * Vertices of faces that then intersect another face go back (the output is checked with
 * PMP::self_intersections, at most 4 rounds).  The matching runs on `threads` threads, the
 * rest in order: the result does not depend on the number of threads.  Returns the number of
 * vertices moved.
 */
template <class PolygonMesh, class OutputVpm, class Kernel>
std::size_t fit_to_input(PolygonMesh& out, const OutputVpm& vpm, const Kernel&,
                         const std::vector<typename Kernel::Point_3>& points,
                         const std::vector<typename boost::graph_traits<PolygonMesh>::vertex_descriptor>& start,
                         unsigned threads, double gain = 0.7, double clamp = 0.25, double floor = 1.1)
{
  typedef typename boost::graph_traits<PolygonMesh>::vertex_descriptor vertex_descriptor;
  typedef typename boost::graph_traits<PolygonMesh>::halfedge_descriptor halfedge_descriptor;
  typedef typename boost::graph_traits<PolygonMesh>::face_descriptor face_descriptor;
  typedef typename Kernel::Point_3 Point;
  typedef typename Kernel::Vector_3 Vector;
  const face_descriptor null_face = boost::graph_traits<PolygonMesh>::null_face();
  auto cross = Kernel().construct_cross_product_vector_3_object();

  // the vertices' unit normals (the sum of the incident triangles' area vectors)
  auto vertex_normal = get(CGAL::dynamic_vertex_property_t<Vector>(), out);
  for(vertex_descriptor v : vertices(out)) {
    Vector normal(0, 0, 0);
    if(halfedge(v, out) != boost::graph_traits<PolygonMesh>::null_halfedge())
      for(halfedge_descriptor h : CGAL::halfedges_around_target(v, out)) {
        if(CGAL::is_border(h, out)) continue;
        const Point& a = get(vpm, source(h, out));
        const Point& b = get(vpm, target(next(h, out), out));
        normal = normal + cross(Vector(a, get(vpm, v)), Vector(a, b));
      }
    const double length = std::sqrt(CGAL::to_double(normal.squared_length()));
    put(vertex_normal, v, length > 0 ? normal / length : normal);
  }

  // ---- the match of every point: face, weights, signed distance (independent per point)
  struct Match { face_descriptor face; double w[3]; double signed_distance; };
  const std::size_t n = points.size();
  std::vector<Match> match(n);
  const long long nn = static_cast<long long>(n);
#ifdef CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_USE_OPENMP
#pragma omp parallel for schedule(dynamic, 256) num_threads((std::max)(1u, threads))
#else
  (void)threads;
#endif
  for(long long ii = 0; ii < nn; ++ii) {
    const std::size_t i = std::size_t(ii);
    Match& m = match[i];
    m.face = null_face;
    if(i >= start.size()) continue;
    const double p[3] = {CGAL::to_double(points[i].x()), CGAL::to_double(points[i].y()), CGAL::to_double(points[i].z())};
    const double best = nearest_face_from_vertex(out, vpm, p, start[i], m.face, m.w, 16);
    if(m.face == null_face) continue;
    double a[3], b[3], c[3];
    face_corners(out, vpm, m.face, a, b, c);
    // the distance, signed by the side of the normal interpolated from the corners' normals
    // at the closest point: whichever face of an edge or a vertex that point is found on, the
    // same value (the face's own normal can give either sign there, at a sharp fold)
    const halfedge_descriptor h = halfedge(m.face, out);
    const vertex_descriptor corner[3] = {source(h, out), target(h, out), target(next(h, out), out)};
    double along = 0;
    for(int k = 0; k < 3; ++k) {
      const double q = m.w[0] * a[k] + m.w[1] * b[k] + m.w[2] * c[k];
      double normal = 0;
      for(int j = 0; j < 3; ++j) normal += m.w[j] * CGAL::to_double(get(vertex_normal, corner[j])[k]);
      along += (p[k] - q) * normal;
    }
    m.signed_distance = along > 0 ? std::sqrt(best) : (along < 0 ? -std::sqrt(best) : 0.);
  }

  // ---- the offsets, accumulated in point order
  auto numerator = get(CGAL::dynamic_vertex_property_t<double>(), out);
  auto denominator = get(CGAL::dynamic_vertex_property_t<double>(), out);
  for(vertex_descriptor v : vertices(out)) { put(numerator, v, 0.); put(denominator, v, 0.); }
  for(const Match& m : match) {
    if(m.face == null_face) continue;
    const halfedge_descriptor h = halfedge(m.face, out);
    const vertex_descriptor corner[3] = {source(h, out), target(h, out), target(next(h, out), out)};
    for(int k = 0; k < 3; ++k) {
      put(numerator, corner[k], get(numerator, corner[k]) + m.w[k] * m.signed_distance);
      put(denominator, corner[k], get(denominator, corner[k]) + m.w[k] * m.w[k]);
    }
  }

  // ---- the moves, in vertex order, each guarded with the current positions of its star
  auto worst_score = [&](vertex_descriptor v, const Point& p) { return worst_star_score<Kernel>(out, vpm, v, p); };
  std::vector<std::pair<vertex_descriptor, Point> > moved;   // vertex, old position
  for(vertex_descriptor v : vertices(out)) {
    const double den = get(denominator, v);
    if(!(den > 0) || CGAL::is_border(v, out)) continue;
    const Point old = get(vpm, v);
    Star_frame<Kernel> frame;
    if(!star_frame(out, vpm, v, frame)) continue;
    const double limit = clamp * frame.mean_edge;
    const double offset = (std::max)(-limit, (std::min)(limit, gain * get(numerator, v) / den));
    if(offset == 0) continue;
    // the offset, or half or a quarter of it when the whole one is refused
    const double before = worst_score(v, old);
    bool accepted = false;
    for(double part = 1; part > 0.2 && !accepted; part *= 0.5) {
      const Point p = old + (part * offset) * frame.normal;
      if(!star_stays_unfolded<Kernel>(out, vpm, v, old, p) || worst_score(v, p) < (std::min)(before, floor)) continue;
      put(vpm, v, p);
      accepted = true;
    }
    if(!accepted) continue;
    moved.emplace_back(v, old);
  }

  return moved.size() - undo_intersecting_moves<Kernel>(out, vpm, moved);
}

} // namespace internal
} // namespace Surface_mesh_geodesic_Delaunay
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_INTERNAL_FIT_TO_INPUT_H
