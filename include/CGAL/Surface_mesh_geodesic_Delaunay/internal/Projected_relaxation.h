// Copyright (c) 2026 The Surface_mesh_geodesic_Delaunay project contributors.
// All rights reserved.
//
// This file is part of Surface_mesh_geodesic_Delaunay, a CGAL-style third-party package
// built on CGAL; it is not part of CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : Surface_mesh_geodesic_Delaunay developers

#ifndef CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_INTERNAL_PROJECTED_RELAXATION_H
#define CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_INTERNAL_PROJECTED_RELAXATION_H

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Polygon_mesh_processing/tangential_relaxation.h>
#include <CGAL/Surface_mesh_geodesic_Delaunay/internal/Closest_point_in_triangle.h>
#include <CGAL/Dynamic_property_map.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>

#include <CGAL/squared_distance_3.h>

#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <cstddef>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_geodesic_Delaunay {
namespace internal {

// 1 for an equilateral triangle, 0 for a degenerate one: 2 sqrt(3) area / (sum of squared edges)
template <class Kernel>
double triangle_shape(const typename Kernel::Point_3& a, const typename Kernel::Point_3& b,
                      const typename Kernel::Point_3& c)
{
  const double l = CGAL::to_double(CGAL::squared_distance(a, b) + CGAL::squared_distance(b, c) +
                                   CGAL::squared_distance(c, a));
  const typename Kernel::Vector_3 n = Kernel().construct_cross_product_vector_3_object()(b - a, c - a);
  return l > 0 ? 2 * std::sqrt(3.) * std::sqrt(CGAL::to_double(n.squared_length())) / l : 0.;
}

// the smallest corner angle of the triangle abc, in radians (0 for a degenerate one); it is the
// angle opposite the shortest edge
template <class Kernel>
double smallest_angle(const typename Kernel::Point_3& a, const typename Kernel::Point_3& b,
                      const typename Kernel::Point_3& c)
{
  typedef typename Kernel::Point_3 Point;
  const double ab = CGAL::to_double(CGAL::squared_distance(a, b));
  const double bc = CGAL::to_double(CGAL::squared_distance(b, c));
  const double ca = CGAL::to_double(CGAL::squared_distance(c, a));
  const Point *apex = &c, *p = &a, *q = &b;
  if(bc <= ab && bc <= ca) { apex = &a; p = &b; q = &c; }
  else if(ca <= ab) { apex = &b; p = &c; q = &a; }
  const typename Kernel::Vector_3 u = *p - *apex, v = *q - *apex;
  const typename Kernel::Vector_3 n = Kernel().construct_cross_product_vector_3_object()(u, v);
  return std::atan2(std::sqrt(CGAL::to_double(n.squared_length())), CGAL::to_double(u * v));
}

// Q = 2 sqrt(3) inradius / longest edge of the triangle abc (1 for an equilateral triangle, 0
// for a degenerate one), the benchmarks' measure
template <class Kernel>
double triangle_quality(const typename Kernel::Point_3& a, const typename Kernel::Point_3& b,
                        const typename Kernel::Point_3& c)
{
  const double ab = std::sqrt(CGAL::to_double(CGAL::squared_distance(a, b)));
  const double bc = std::sqrt(CGAL::to_double(CGAL::squared_distance(b, c)));
  const double ca = std::sqrt(CGAL::to_double(CGAL::squared_distance(c, a)));
  const double twice_area =
    std::sqrt(CGAL::to_double(Kernel().construct_cross_product_vector_3_object()(b - a, c - a).squared_length()));
  const double perimeter = ab + bc + ca, longest = (std::max)(ab, (std::max)(bc, ca));
  if(!(perimeter > 0) || !(longest > 0)) return 0;
  return 2 * std::sqrt(3.) * (twice_area / perimeter) / longest;   // inradius = twice_area / perimeter
}

// how far the triangle abc is from issue 5's quality targets: the smaller of Q / 0.6 and its
// smallest angle / 30 degrees (1 when both targets are just met, below 1 when one is missed; 0
// for a degenerate triangle)
template <class Kernel>
double target_score(const typename Kernel::Point_3& a, const typename Kernel::Point_3& b,
                    const typename Kernel::Point_3& c)
{
  return (std::min)(triangle_quality<Kernel>(a, b, c) / 0.6, smallest_angle<Kernel>(a, b, c) / (std::acos(-1.) / 6));
}

// does the triangle (a, v, b) still face the way it did when v moves from `old` to p (its
// normal with p has a positive dot product with its normal with `old`)?  The guard of every
// local move against folding a star
template <class Kernel>
bool keeps_facing(const typename Kernel::Point_3& a, const typename Kernel::Point_3& b,
                  const typename Kernel::Point_3& old, const typename Kernel::Point_3& p)
{
  typedef typename Kernel::Vector_3 Vector;
  auto cross = Kernel().construct_cross_product_vector_3_object();
  return CGAL::to_double(cross(Vector(a, old), Vector(a, b)) * cross(Vector(a, p), Vector(a, b))) > 0;
}

// the cosine of the angle between the normals u and w (1 when one of them is zero: no fold)
template <class Kernel>
double cosine_between(const typename Kernel::Vector_3& u, const typename Kernel::Vector_3& w)
{
  const double l = std::sqrt(CGAL::to_double(u.squared_length()) * CGAL::to_double(w.squared_length()));
  return l > 0 ? CGAL::to_double(u * w) / l : 1.;
}

// the normal of the face on the other side of the edge of h (zero at the border: no fold)
template <class Kernel, class PolygonMesh, class OutputVpm>
typename Kernel::Vector_3 normal_beyond(const PolygonMesh& out, const OutputVpm& vpm,
                                        typename boost::graph_traits<PolygonMesh>::halfedge_descriptor h)
{
  typedef typename Kernel::Vector_3 Vector;
  const auto o = opposite(h, out);
  if(CGAL::is_border(o, out)) return Vector(0, 0, 0);
  const auto& a = get(vpm, source(o, out));
  return Kernel().construct_cross_product_vector_3_object()(Vector(a, get(vpm, target(o, out))),
                                                            Vector(a, get(vpm, target(next(o, out), out))));
}

// is a triangle whose normal goes from n_old to n_new, next to one of normal m, folded onto it
// (more than 150 degrees apart) when it was not before?
template <class Kernel>
bool folds_onto(const typename Kernel::Vector_3& n_old, const typename Kernel::Vector_3& n_new,
                const typename Kernel::Vector_3& m_old, const typename Kernel::Vector_3& m_new)
{
  const double fold = -0.866;   // cos 150 degrees
  return cosine_between<Kernel>(n_new, m_new) < fold && !(cosine_between<Kernel>(n_old, m_old) < fold);
}

// does moving the vertex v of `out` from `old` to p fold its star onto the surface around it:
// does a triangle of the star end more than 150 degrees from a neighbour (across a spoke or a
// rim edge) where it was not before?  keeps_facing() sees each triangle alone, so a triangle
// may tilt by almost 90 degrees and close onto the face beyond its rim (seen on casting ->
// 1,610 seed 11: three triangles turned 172-177 degrees by relaxation steps next to samples the
// repair added, Q 0.229 at the end).  (v's own position in `vpm` is not read.)
template <class Kernel, class PolygonMesh, class OutputVpm>
bool folds_onto_neighbours(const PolygonMesh& out, const OutputVpm& vpm,
                           typename boost::graph_traits<PolygonMesh>::vertex_descriptor v,
                           const typename Kernel::Point_3& old, const typename Kernel::Point_3& p)
{
  typedef typename boost::graph_traits<PolygonMesh>::halfedge_descriptor halfedge_descriptor;
  typedef typename Kernel::Vector_3 Vector;
  auto cross = Kernel().construct_cross_product_vector_3_object();
  for(halfedge_descriptor h : CGAL::halfedges_around_target(v, out)) {
    if(CGAL::is_border(h, out)) continue;
    // the star's triangle (a, v, b), then the one after it around v, (b, v, c)
    const halfedge_descriptor spoke = next(h, out), rim = next(spoke, out);   // v -> b, b -> a
    const auto& a = get(vpm, source(h, out));
    const auto& b = get(vpm, target(spoke, out));
    const Vector n_old = cross(Vector(a, old), Vector(a, b)), n_new = cross(Vector(a, p), Vector(a, b));
    const Vector beyond = normal_beyond<Kernel>(out, vpm, rim);   // (that face does not move)
    if(folds_onto<Kernel>(n_old, n_new, beyond, beyond)) return true;
    const halfedge_descriptor back = opposite(spoke, out);   // b -> v
    if(!CGAL::is_border(back, out)) {
      const auto& c = get(vpm, target(next(back, out), out));
      if(folds_onto<Kernel>(n_old, n_new, cross(Vector(b, old), Vector(b, c)), cross(Vector(b, p), Vector(b, c)))) return true;
    }
  }
  return false;
}

// may the vertex v of `out` move from `old` to p: no triangle of its star turns over
// (keeps_facing()) and none folds onto a neighbour (folds_onto_neighbours())?  The guard of the
// local moves after the extraction
template <class Kernel, class PolygonMesh, class OutputVpm>
bool star_stays_unfolded(const PolygonMesh& out, const OutputVpm& vpm,
                         typename boost::graph_traits<PolygonMesh>::vertex_descriptor v,
                         const typename Kernel::Point_3& old, const typename Kernel::Point_3& p)
{
  for(auto h : CGAL::halfedges_around_target(v, out)) {
    if(CGAL::is_border(h, out)) continue;
    if(!keeps_facing<Kernel>(get(vpm, source(h, out)), get(vpm, target(next(h, out), out)), old, p)) return false;
  }
  return !folds_onto_neighbours<Kernel>(out, vpm, v, old, p);
}

// the worst target_score() of the triangles around the vertex v of `out` with v at p
template <class Kernel, class PolygonMesh, class OutputVpm>
double worst_star_score(const PolygonMesh& out, const OutputVpm& vpm,
                        typename boost::graph_traits<PolygonMesh>::vertex_descriptor v, const typename Kernel::Point_3& p)
{
  double worst = std::numeric_limits<double>::infinity();
  for(auto h : CGAL::halfedges_around_target(v, out))
    if(!CGAL::is_border(h, out)) worst = (std::min)(worst, target_score<Kernel>(get(vpm, source(h, out)), p, get(vpm, target(next(h, out), out))));
  return worst;
}

// the worst target_score() of the triangles around v with v moved from `old` to p, or -1 when
// the move is refused: it turns a triangle over, or leaves `old` farther than
// sqrt(allowed_gap2) from the new star (the guards of the local searches on the input).  No
// fold guard here (folds_onto_neighbours()): these searches raise the worst triangles, and at
// Laurana50k's border that needed a fold (-> 2,000, seeds 1, 2, 4: Q 0.34 with the fold, 0.09
// with the guard)
template <class Kernel, class PolygonMesh, class OutputVpm>
double moved_star_score(const PolygonMesh& out, const OutputVpm& vpm,
                        typename boost::graph_traits<PolygonMesh>::vertex_descriptor v,
                        const typename Kernel::Point_3& old, const typename Kernel::Point_3& p, double allowed_gap2)
{
  double smallest = std::numeric_limits<double>::infinity(), gap = std::numeric_limits<double>::infinity();
  for(auto h : CGAL::halfedges_around_target(v, out)) {
    if(CGAL::is_border(h, out)) continue;
    const typename Kernel::Point_3& a = get(vpm, source(h, out));
    const typename Kernel::Point_3& b = get(vpm, target(next(h, out), out));
    if(!keeps_facing<Kernel>(a, b, old, p)) return -1;
    smallest = (std::min)(smallest, target_score<Kernel>(a, p, b));
    gap = (std::min)(gap, CGAL::to_double(CGAL::squared_distance(old, typename Kernel::Triangle_3(a, p, b))));
  }
  if(gap > allowed_gap2) return -1;
  return smallest;
}

// the faces of `out` that intersect another face (PMP::self_intersections), both faces of every
// intersecting pair, in the order of the pairs
template <class Kernel, class PolygonMesh, class OutputVpm>
std::vector<typename boost::graph_traits<PolygonMesh>::face_descriptor>
faces_that_intersect(const PolygonMesh& out, const OutputVpm& vpm)
{
  typedef typename boost::graph_traits<PolygonMesh>::face_descriptor face_descriptor;
  std::vector<std::pair<face_descriptor, face_descriptor> > pairs;
  CGAL::Polygon_mesh_processing::self_intersections(faces(out), out, std::back_inserter(pairs),
                                                    CGAL::parameters::vertex_point_map(vpm).geom_traits(Kernel()));
  std::vector<face_descriptor> result;
  result.reserve(2 * pairs.size());
  for(const auto& fp : pairs) { result.push_back(fp.first); result.push_back(fp.second); }
  return result;
}

// the star of an output vertex, for the local searches and the fit to the input: its unit
// normal (sum of the incident triangles' area vectors), mean incident edge length, and a
// tangent basis (the coordinate axis least aligned with the normal, made orthogonal); false
// when the normal vanishes
template <class Kernel>
struct Star_frame { typename Kernel::Vector_3 normal, t1, t2; double mean_edge; };

template <class Kernel, class PolygonMesh, class OutputVpm>
bool star_frame(const PolygonMesh& out, const OutputVpm& vpm_out,
                typename boost::graph_traits<PolygonMesh>::vertex_descriptor v, Star_frame<Kernel>& frame)
{
  typedef typename Kernel::Point_3 Point;
  typedef typename Kernel::Vector_3 Vector;
  auto cross = Kernel().construct_cross_product_vector_3_object();
  const Point old = get(vpm_out, v);
  Vector normal(0, 0, 0);
  double edge_sum = 0;
  std::size_t degree = 0;
  for(auto h : CGAL::halfedges_around_target(v, out)) {
    const Point& a = get(vpm_out, source(h, out));
    const Point& b = get(vpm_out, target(next(h, out), out));
    if(!CGAL::is_border(h, out)) normal = normal + cross(Vector(a, old), Vector(a, b));   // (no face: the border)
    edge_sum += std::sqrt(CGAL::to_double(CGAL::squared_distance(a, old)));
    ++degree;
  }
  const double normal_length = std::sqrt(CGAL::to_double(normal.squared_length()));
  if(degree == 0 || !(normal_length > 0)) return false;
  frame.mean_edge = edge_sum / double(degree);
  frame.normal = normal / normal_length;
  const double nx = std::abs(CGAL::to_double(frame.normal.x())), ny = std::abs(CGAL::to_double(frame.normal.y())),
               nz = std::abs(CGAL::to_double(frame.normal.z()));
  const Vector axis = (nx <= ny && nx <= nz) ? Vector(1, 0, 0) : (ny <= nz ? Vector(0, 1, 0) : Vector(0, 0, 1));
  frame.t1 = cross(frame.normal, axis);
  frame.t1 = frame.t1 / std::sqrt(CGAL::to_double(frame.t1.squared_length()));
  frame.t2 = cross(frame.normal, frame.t1);
  return true;
}

/*
 * Continuous placement of the output vertices, after the evolution: the samples sit on input
 * vertices, so the output's edge lengths cannot be more even than the input's vertex spacing.
 * A step moves every interior output vertex, in vertex order, to the area-weighted centroid of
 * its incident triangles (a Lloyd step of the output mesh), then onto the closest point of the
 * input surface.  A move is refused when it would turn an incident triangle over (its normal
 * against the old one), jump farther than half the mean incident edge (onto another sheet of a
 * thin part), or make the worst incident triangle worse and below 1/2 in shape.
 * Border vertices stay where they are (on the input's border).  Sequential and deterministic.
 */
template <class TriangleMesh, class InputVpm, class Kernel>
class Projected_relaxation
{
  typedef CGAL::AABB_face_graph_triangle_primitive<TriangleMesh, InputVpm> Primitive;
  typedef CGAL::AABB_traits<Kernel, Primitive> Traits;
  typedef CGAL::AABB_tree<Traits> Tree;
  typedef typename Kernel::Point_3 Point;
  typedef typename Kernel::Vector_3 Vector;
  typedef internal::Star_frame<Kernel> Star_frame;

public:
  Projected_relaxation(const TriangleMesh& tm_in, const InputVpm& vpm_in, double fidelity = 0.1)
    : m_tree(faces(tm_in).first, faces(tm_in).second, tm_in, vpm_in), m_fidelity(fidelity), m_tm(tm_in), m_vpm(vpm_in)
  {
    m_tree.build();
    m_tree.accelerate_distance_queries();
  }

  template <class PolygonMesh, class OutputVpm>
  void step(PolygonMesh& out, const OutputVpm& vpm_out) const
  {
    typedef typename boost::graph_traits<PolygonMesh>::vertex_descriptor vertex_descriptor;
    typedef typename boost::graph_traits<PolygonMesh>::halfedge_descriptor halfedge_descriptor;
    auto cross = Kernel().construct_cross_product_vector_3_object();
    for(vertex_descriptor v : vertices(out)) {
      if(halfedge(v, out) == boost::graph_traits<PolygonMesh>::null_halfedge() || CGAL::is_border(v, out)) continue;
      const Point old = get(vpm_out, v);
      double wsum = 0, x = 0, y = 0, z = 0;
      for(halfedge_descriptor h : CGAL::halfedges_around_target(v, out)) {
        const Point& a = get(vpm_out, source(h, out));
        const Point& b = get(vpm_out, target(next(h, out), out));
        const double w = std::sqrt(CGAL::to_double(cross(Vector(a, old), Vector(a, b)).squared_length()));   // twice the area
        x += w * (CGAL::to_double(a.x()) + CGAL::to_double(b.x()) + CGAL::to_double(old.x())) / 3;
        y += w * (CGAL::to_double(a.y()) + CGAL::to_double(b.y()) + CGAL::to_double(old.y())) / 3;
        z += w * (CGAL::to_double(a.z()) + CGAL::to_double(b.z()) + CGAL::to_double(old.z())) / 3;
        wsum += w;
      }
      if(!(wsum > 0)) continue;
      const Point moved = m_tree.closest_point(Point(x / wsum, y / wsum, z / wsum));
      // refused: a fold (of a triangle, or onto a neighbour), a jump (to another sheet of a thin
      // part) longer than half the mean incident edge, or a worst incident triangle made worse
      // below 1/2
      double before = 1, after = 1, edge_sum = 0;
      std::size_t degree = 0;
      bool ok = true;
      for(halfedge_descriptor h : CGAL::halfedges_around_target(v, out)) {
        const Point& a = get(vpm_out, source(h, out));
        const Point& b = get(vpm_out, target(next(h, out), out));
        if(!keeps_facing<Kernel>(a, b, old, moved)) { ok = false; break; }
        before = (std::min)(before, triangle_shape<Kernel>(a, old, b));
        after = (std::min)(after, triangle_shape<Kernel>(a, moved, b));
        edge_sum += std::sqrt(CGAL::to_double(CGAL::squared_distance(a, old)));
        ++degree;
      }
      if(!ok || degree == 0 || folds_onto_neighbours<Kernel>(out, vpm_out, v, old, moved)) continue;
      const double mean_edge = edge_sum / double(degree);
      if(CGAL::to_double(CGAL::squared_distance(old, moved)) > CGAL::square(0.5 * mean_edge)) continue;
      if(after < before && after < 0.5) continue;
      // fidelity: the old position is a point of the input (a sample, or projected); the new
      // star must pass within `m_fidelity` mean edges of it (default 0.1), else the move cuts a tip or
      // a ridge off (measured: without this, one step raises the Hausdorff distance of bunny00
      // -> 2,000 from 1.0 % to 1.8 % of the diagonal)
      double gap = std::numeric_limits<double>::infinity();
      for(halfedge_descriptor h : CGAL::halfedges_around_target(v, out)) {
        const typename Kernel::Triangle_3 t(get(vpm_out, source(h, out)), moved, get(vpm_out, target(next(h, out), out)));
        gap = (std::min)(gap, CGAL::to_double(CGAL::squared_distance(old, t)));
      }
      if(gap > CGAL::square(m_fidelity * mean_edge)) continue;
      put(vpm_out, v, moved);
    }
  }

  /*
   * Targeted treatment of the worst triangles, after the relaxation steps: every interior vertex
   * of a triangle whose `target_score()` is under `threshold` moves to the point of the input,
   * near it, that maximises the smallest `target_score()` of its incident triangles.  A pattern
   * search in its tangent plane: 8 directions, from a fifth of the mean incident edge, the step
   * halved when no direction gains; every trial point is projected onto the input (by a walk
   * from the face of the best point so far).  A trial
   * point is refused when it turns an incident triangle over, lies farther than `max_jump`
   * mean incident edges from the start, or leaves the start (a point of the input) more than
   * `fidelity` mean edges away from the new star (the guard of `step()`, tighter: measured on
   * armadillo -> 2,000, with 0.1 the Hausdorff distance went from 1.22 % to 1.35 % of the
   * diagonal, with 0.05 to 1.20 %).  `passes` sweeps in vertex order.
   * The moves are local, so one can push a triangle through a nearby sheet of a thin part: the
   * output is then checked for self-intersections, and the moved vertices of the faces that
   * intersect go back to where they started and stay there while the passes are run again (at
   * most twice more).  Sequential and deterministic.  Returns the number of vertices moved.
   */
  template <class PolygonMesh, class OutputVpm>
  std::size_t raise_worst_triangles(PolygonMesh& out, const OutputVpm& vpm_out, double threshold,
                                    std::size_t passes, double fidelity, double max_jump) const
  {
    typedef typename boost::graph_traits<PolygonMesh>::vertex_descriptor vertex_descriptor;
    typedef typename boost::graph_traits<PolygonMesh>::halfedge_descriptor halfedge_descriptor;
    typedef typename boost::graph_traits<PolygonMesh>::face_descriptor face_descriptor;
    auto score_of_face = [&](face_descriptor f) {
      const halfedge_descriptor h = halfedge(f, out);
      return target_score<Kernel>(get(vpm_out, source(h, out)), get(vpm_out, target(h, out)),
                                  get(vpm_out, target(next(h, out), out)));
    };
    // the start of every moved vertex, in the order of the first moves; the vertices that went
    // back after an intersection
    std::vector<std::pair<vertex_descriptor, Point> > start_of;
    std::vector<vertex_descriptor> frozen;
    auto find_start = [&start_of](vertex_descriptor w) {
      return std::find_if(start_of.begin(), start_of.end(),
                          [w](const std::pair<vertex_descriptor, Point>& x) { return x.first == w; });
    };
    // A vertex is searched again only when it or a neighbour moved since its last search: the
    // search reads only its star, so it would find the same (the output unchanged).
    auto stale = get(CGAL::dynamic_vertex_property_t<bool>(), out);
    auto mark_star = [&](vertex_descriptor w) {
      put(stale, w, true);
      for(vertex_descriptor u : CGAL::vertices_around_target(halfedge(w, out), out)) put(stale, u, true);
    };
    const double pi = std::acos(-1.);
    for(std::size_t attempt = 0; attempt < 3; ++attempt) {
      for(vertex_descriptor v : vertices(out)) put(stale, v, true);
      for(std::size_t pass = 0; pass < passes; ++pass) {
        std::size_t moved_this_pass = 0;
        for(vertex_descriptor v : vertices(out)) {
          if(!get(stale, v)) continue;
          put(stale, v, false);
          if(halfedge(v, out) == boost::graph_traits<PolygonMesh>::null_halfedge() || CGAL::is_border(v, out)) continue;
          if(std::find(frozen.begin(), frozen.end(), v) != frozen.end()) continue;
          double worst = std::numeric_limits<double>::infinity();
          for(face_descriptor f : CGAL::faces_around_target(halfedge(v, out), out))
            worst = (std::min)(worst, score_of_face(f));
          if(!(worst < threshold)) continue;
          const Point old = get(vpm_out, v);
          Star_frame frame;
          if(!star_frame(out, vpm_out, v, frame)) continue;
          const double mean_edge = frame.mean_edge;
          const Vector &t1 = frame.t1, &t2 = frame.t2;
          // the smallest score of the star with v at p, or -1 when p is refused
          auto score = [&](const Point& p) -> double {
            if(CGAL::to_double(CGAL::squared_distance(old, p)) > CGAL::square(max_jump * mean_edge)) return -1;
            return moved_star_score<Kernel>(out, vpm_out, v, old, p, CGAL::square(fidelity * mean_edge));
          };
          const double start = score(old);
          Point best = old;
          double best_score = start;
          double step = 0.2 * mean_edge;
          // trial points projected by a walk over the input from the face of the best point so
          // far (closest_point_near(), as in improve_shapes(): it stays on that sheet of a thin
          // part).  The search tree's projections, even with the best point as a hint, made
          // this pass most of the run where most vertices have a bad triangle: cheese.off (genus
          // 133) -> 2,000, four calls of 5.3-6.2 s each, 1.7-1.9 s so.  The walk's projection
          // rounds differently in the last bits.  On 13 inputs with 6 seeds or counts each, 59
          // of 78 outputs kept their Hausdorff distance to the digits printed; of the others 8
          // rose and 11 fell, by up to 27 % either way, as any small change moves them (mean
          // Qavg unchanged, no new Qmin under 0.6)
          input_face best_face = m_tree.closest_point_and_primitive(old).second;
          for(int it = 0; it < 24 && step > 0.005 * mean_edge; ++it) {
            Point trial_point = best;
            input_face trial_face = best_face;
            double trial_score = best_score;
            for(int k = 0; k < 8; ++k) {
              const double theta = k * pi / 4;
              input_face f = best_face;
              const Point p = closest_point_near(best + step * (std::cos(theta) * t1 + std::sin(theta) * t2), f, true);
              const double s = score(p);
              if(s > trial_score) { trial_score = s; trial_point = p; trial_face = f; }
            }
            if(trial_score > best_score) { best_score = trial_score; best = trial_point; best_face = trial_face; }
            else step *= 0.5;
          }
          if(!(best_score > start + 1e-4)) continue;
          if(find_start(v) == start_of.end()) start_of.emplace_back(v, old);
          put(vpm_out, v, best);
          mark_star(v);
          ++moved_this_pass;
        }
        if(moved_this_pass == 0) break;
      }
      // the set of intersecting pairs, not their order, decides what goes back
      std::size_t sent_back = 0;
      for(std::size_t round = 0; round < 8 && !start_of.empty(); ++round) {
        std::size_t this_round = 0;
        for(face_descriptor f : faces_that_intersect<Kernel>(out, vpm_out))
          for(vertex_descriptor w : CGAL::vertices_around_face(halfedge(f, out), out)) {
            const auto it = find_start(w);
            if(it == start_of.end()) continue;
            put(vpm_out, w, it->second);
            start_of.erase(it);
            frozen.push_back(w);
            ++this_round;
          }
        sent_back += this_round;
        if(this_round == 0) break;
      }
      if(sent_back == 0) break;
    }
    return start_of.size();
  }

  /*
   * A last sweep for the mean shape: every interior vertex, in vertex order, moves on the input
   * to where the sum of the Q of its triangles, minus `length_weight` times the sum of the
   * squared relative differences between its edges' lengths and the output's mean edge length,
   * is largest (a pattern search in its tangent plane: 4 directions, from a tenth of the mean
   * incident edge, 6 halvings at most; trial points projected onto the input by a walk from the
   * input face of the best point so far, `closest_point_near()`: on bunny00 -> 2,000 the sweep
   * took 71 ms with the search tree's projections, 31 ms so, the output's figures equal to 4
   * digits).  A trial point is
   * refused when it turns an incident triangle over or folds one onto a neighbour
   * (folds_onto_neighbours()), lies farther than `max_jump` mean incident
   * edges from the start, leaves the start more than `fidelity` mean edges away from the new
   * star, or brings the worst `target_score()` of the star under the smaller of its start
   * value and `floor`.  Vertices at a crease or a tip (an incident triangle's normal more than
   * `crease` radians from the vertex normal) stay: measured on refined_elephant -> 2,000, moving
   * them raised the Hausdorff distance from 0.955 % to 0.98 % of the diagonal.  Sequential and
   * deterministic.  Returns the number of moves.
   */
  template <class PolygonMesh, class OutputVpm>
  std::size_t improve_shapes(PolygonMesh& out, const OutputVpm& vpm_out, double length_weight, double fidelity,
                             double max_jump, double floor, double crease) const
  {
    typedef typename boost::graph_traits<PolygonMesh>::vertex_descriptor vertex_descriptor;
    typedef typename boost::graph_traits<PolygonMesh>::halfedge_descriptor halfedge_descriptor;
    typedef typename boost::graph_traits<PolygonMesh>::edge_descriptor edge_descriptor;
    auto cross = Kernel().construct_cross_product_vector_3_object();
    double length_sum = 0;
    std::size_t edge_count = 0;
    for(edge_descriptor e : edges(out)) {
      length_sum += std::sqrt(CGAL::to_double(CGAL::squared_distance(get(vpm_out, source(e, out)), get(vpm_out, target(e, out)))));
      ++edge_count;
    }
    if(edge_count == 0 || !(length_sum > 0)) return 0;
    const double mean_length = length_sum / double(edge_count);
    const double cos_crease = std::cos(crease);
    const double pi = std::acos(-1.);
    std::size_t moves = 0;
    for(vertex_descriptor v : vertices(out)) {
      if(halfedge(v, out) == boost::graph_traits<PolygonMesh>::null_halfedge() || CGAL::is_border(v, out)) continue;
      const Point old = get(vpm_out, v);
      Star_frame frame;
      if(!star_frame(out, vpm_out, v, frame)) continue;
      const Vector& normal = frame.normal;
      bool at_crease = false;
      for(halfedge_descriptor h : CGAL::halfedges_around_target(v, out)) {
        const Point& a = get(vpm_out, source(h, out));
        const Point& b = get(vpm_out, target(next(h, out), out));
        const Vector n = cross(Vector(a, old), Vector(a, b));
        const double l = std::sqrt(CGAL::to_double(n.squared_length()));
        if(!(l > 0) || CGAL::to_double(n * normal) < cos_crease * l) { at_crease = true; break; }
      }
      if(at_crease) continue;
      const double mean_edge = frame.mean_edge;
      const Vector &t1 = frame.t1, &t2 = frame.t2;
      // the objective with v at p and the star's worst target score; false when p is refused,
      // or cannot be kept: a triangle scores under `reject_below`, or the objective does not
      // beat `must_beat` (tested in that order, before the costlier fidelity test; bunny00 ->
      // 2,000: 69 -> 64 ms, the rest is mostly the projections onto the input)
      auto evaluate = [&](const Point& p, double reject_below, double must_beat, double& objective, double& worst) -> bool {
        if(CGAL::to_double(CGAL::squared_distance(old, p)) > CGAL::square(max_jump * mean_edge)) return false;
        double quality = 0, spread = 0;
        worst = std::numeric_limits<double>::infinity();
        for(halfedge_descriptor h : CGAL::halfedges_around_target(v, out)) {
          const Point& a = get(vpm_out, source(h, out));
          const Point& b = get(vpm_out, target(next(h, out), out));
          if(!keeps_facing<Kernel>(a, b, old, p)) return false;
          quality += triangle_quality<Kernel>(a, p, b);
          const double score = target_score<Kernel>(a, p, b);
          if(score < reject_below) return false;
          worst = (std::min)(worst, score);
          spread += CGAL::square(std::sqrt(CGAL::to_double(CGAL::squared_distance(a, p))) / mean_length - 1);
        }
        objective = quality - length_weight * spread;
        if(!(objective > must_beat) || folds_onto_neighbours<Kernel>(out, vpm_out, v, old, p)) return false;
        // the old position within `fidelity` mean edges of the new star
        const double allowed_gap = CGAL::square(fidelity * mean_edge);
        for(halfedge_descriptor h : CGAL::halfedges_around_target(v, out)) {
          const Point& a = get(vpm_out, source(h, out));
          const Point& b = get(vpm_out, target(next(h, out), out));
          if(CGAL::to_double(CGAL::squared_distance(old, typename Kernel::Triangle_3(a, p, b))) <= allowed_gap) return true;
        }
        return false;
      };
      const double no_bound = -std::numeric_limits<double>::infinity();
      double start = 0, start_worst = 0;
      if(!evaluate(old, no_bound, no_bound, start, start_worst)) continue;
      const double worst_allowed = (std::min)(start_worst, floor);
      Point best = old;
      double best_objective = start;
      double step = 0.1 * mean_edge;
      // trial points projected by a walk from the input face of the best point so far
      input_face best_face = m_tree.closest_point_and_primitive(old).second;
      for(int it = 0; it < 6; ++it) {
        Point trial_best = best;
        input_face trial_face = best_face;
        double trial_objective = best_objective;
        for(int k = 0; k < 4; ++k) {
          const double theta = k * pi / 2;
          input_face f = best_face;
          const Point p = closest_point_near(best + step * (std::cos(theta) * t1 + std::sin(theta) * t2), f);
          double objective, worst;
          if(evaluate(p, worst_allowed, trial_objective, objective, worst)) {
            trial_objective = objective;
            trial_best = p;
            trial_face = f;
          }
        }
        if(trial_objective > best_objective) { best_objective = trial_objective; best = trial_best; best_face = trial_face; }
        else step *= 0.5;
      }
      if(best_objective > start) {
        put(vpm_out, v, best);
        ++moves;
      }
    }
    return moves;
  }

  /*
   * A sweep for the mean shape, before improve_shapes(): `iterations` rounds of CGAL's uniform
   * tangential relaxation (Polygon_mesh_processing::tangential_relaxation(): every interior
   * vertex towards the mean of its neighbours, in its tangent plane; the targets of a round
   * first, then the moves), then every moved vertex onto the input.  CGAL halves, then gives up,
   * a move that would fold the star, and here also one that would leave the star farther than
   * `fidelity` mean incident edges from where the vertex was before the sweep (a point of the
   * input): without that guard the sweep cut tips (armadillo -> 2,000: Hausdorff distance
   * 1.031 % -> 1.162 % of the diagonal; with it 1.040 %), or one that would fold a triangle onto
   * a neighbour (folds_onto_neighbours(): boot -> 2,110 seed 11 kept a fold and Qmin 0.038
   * without it, 0.465 with it).  The moved vertices go to the nearest input point found by a
   * walk over the input from the face of their start (they stay on its sheet), unless that
   * would turn a triangle of the star over or fold one onto a neighbour, and then back to the
   * start if that would not turn one over, or stay where the sweep put them (not seen on the
   * inputs measured).  Border vertices stay.
   * Sequential and deterministic.  Returns the number of vertices moved.
   */
  template <class PolygonMesh, class OutputVpm>
  std::size_t umbrella_relaxation(PolygonMesh& out, const OutputVpm& vpm_out, unsigned iterations, double fidelity) const
  {
    typedef typename boost::graph_traits<PolygonMesh>::vertex_descriptor vertex_descriptor;
    typedef typename boost::graph_traits<PolygonMesh>::halfedge_descriptor halfedge_descriptor;
    auto start = get(CGAL::dynamic_vertex_property_t<Point>(), out);
    for(vertex_descriptor v : vertices(out)) put(start, v, get(vpm_out, v));
    auto within_fidelity = [&](vertex_descriptor v, const Point& from, const Point& p) {
      // (CGAL asks once the new place p is written; a fold onto a neighbour is refused too)
      if(folds_onto_neighbours<Kernel>(out, vpm_out, v, from, p)) return false;
      double gap = std::numeric_limits<double>::infinity(), edge_sum = 0;
      std::size_t degree = 0;
      for(halfedge_descriptor h : CGAL::halfedges_around_target(v, out)) {
        edge_sum += std::sqrt(CGAL::to_double(CGAL::squared_distance(get(vpm_out, source(h, out)), p)));
        ++degree;
        if(CGAL::is_border(h, out)) continue;
        const typename Kernel::Triangle_3 t(get(vpm_out, source(h, out)), p, get(vpm_out, target(next(h, out), out)));
        gap = (std::min)(gap, CGAL::to_double(CGAL::squared_distance(get(start, v), t)));
      }
      return degree > 0 && gap <= CGAL::square(fidelity * edge_sum / double(degree));
    };
    CGAL::Polygon_mesh_processing::tangential_relaxation(
      out, CGAL::parameters::number_of_iterations(iterations).vertex_point_map(vpm_out).geom_traits(Kernel())
             .allow_move_functor(within_fidelity));
    std::size_t moved = 0;
    for(vertex_descriptor v : vertices(out)) {
      if(halfedge(v, out) == boost::graph_traits<PolygonMesh>::null_halfedge() || CGAL::is_border(v, out)) continue;
      const Point now = get(vpm_out, v), from = get(start, v);
      if(now == from) continue;
      ++moved;
      // does the star with the vertex at q face the way it does with the vertex at `now`?
      auto keeps_orientation = [&](const Point& q) {
        for(halfedge_descriptor h : CGAL::halfedges_around_target(v, out))
          if(!keeps_facing<Kernel>(get(vpm_out, source(h, out)), get(vpm_out, target(next(h, out), out)), now, q)) return false;
        return true;
      };
      // (by a walk over the input from the face of its start: it stays on that sheet)
      input_face at = m_tree.closest_point_and_primitive(from).second;
      const Point onto = closest_point_near(now, at, true);
      if(keeps_orientation(onto) && !folds_onto_neighbours<Kernel>(out, vpm_out, v, from, onto))
        put(vpm_out, v, onto);
      else if(keeps_orientation(from)) {
        put(vpm_out, v, from);
        --moved;
      }
    }
    return moved;
  }

  double squared_distance_to_input(const Point& p) const { return CGAL::to_double(m_tree.squared_distance(p)); }

  typedef typename boost::graph_traits<TriangleMesh>::face_descriptor input_face;

  // the point of the input nearest to p, and its face (by the search tree)
  std::pair<Point, input_face> closest_point_and_face(const Point& p) const
  {
    const auto found = m_tree.closest_point_and_primitive(p);
    return std::make_pair(found.first, found.second);
  }

  // the same, from a known point of the input and its face (near p: the search then prunes
  // most of the tree from the start; the answer is the same)
  std::pair<Point, input_face> closest_point_and_face(const Point& p, const std::pair<Point, input_face>& hint) const
  {
    const auto found = m_tree.closest_point_and_primitive(p, typename Tree::Point_and_primitive_id(hint.first, hint.second));
    return std::make_pair(found.first, found.second);
  }

  // The point of the input nearest to p found by a walk over the input's faces from `face`
  // (to the neighbour across an edge that is nearest, while one is nearer; `at` is updated):
  // for the short moves of the local searches, where the search tree's global answer costs
  // several times more (and can jump to another sheet of a thin part).
  Point closest_point_near(const Point& p, input_face& at, bool through_corners = false) const
  {
    const double q[3] = {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
    double w[3], a[3], b[3], c[3];
    walk_to_nearest_face(m_tm, m_vpm, q, at, w, a, b, c, 256, through_corners);
    return Point(w[0] * a[0] + w[1] * b[0] + w[2] * c[0], w[0] * a[1] + w[1] * b[1] + w[2] * c[1],
                 w[0] * a[2] + w[1] * b[2] + w[2] * c[2]);
  }

private:
  Tree m_tree;
  double m_fidelity;
  const TriangleMesh& m_tm;
  InputVpm m_vpm;
};

// The guards every flip below passes, for an edge ab with the triangles (a, b, c) and
// (b, a, d) that would become cd: the new triangles (c, d, b) and (d, c, a) face the way the old
// ones did, ...
template <class Kernel>
bool flip_keeps_orientation(const typename Kernel::Point_3& pa, const typename Kernel::Point_3& pb,
                            const typename Kernel::Point_3& pc, const typename Kernel::Point_3& pd)
{
  auto cross = Kernel().construct_cross_product_vector_3_object();
  const typename Kernel::Vector_3 n_old = cross(pb - pa, pc - pa) + cross(pa - pb, pd - pb);
  const typename Kernel::Vector_3 n1 = cross(pd - pc, pb - pc), n2 = cross(pc - pd, pa - pd);
  return CGAL::to_double(n1 * n_old) > 0 && CGAL::to_double(n2 * n_old) > 0;
}

// ... and the new edge's midpoint is no farther from the input than the old one's, or within
// `slack` times its length of it (else a flip across a crease or a concave fold cuts the shape)
template <class Kernel, class SquaredDistanceToInput>
bool flip_keeps_fidelity(const typename Kernel::Point_3& pa, const typename Kernel::Point_3& pb,
                         const typename Kernel::Point_3& pc, const typename Kernel::Point_3& pd,
                         const SquaredDistanceToInput& squared_distance_to_input, double slack)
{
  const double old_gap = squared_distance_to_input(Kernel().construct_midpoint_3_object()(pa, pb));
  const double new_gap = squared_distance_to_input(Kernel().construct_midpoint_3_object()(pc, pd));
  return !(new_gap > (std::max)(old_gap, slack * slack * CGAL::to_double(CGAL::squared_distance(pc, pd))));
}

// ... and, for the valence flips, the new edge is no sharper a crease than the old one was, or
// than `max_angle` (radians) between its two triangles' normals: the 5 % fidelity guard lets a
// flip cut across a crease, which the old edge followed (a degenerate old triangle sets no bound:
// the flip may be what mends it)
template <class Kernel>
bool flip_adds_no_crease(const typename Kernel::Point_3& pa, const typename Kernel::Point_3& pb,
                         const typename Kernel::Point_3& pc, const typename Kernel::Point_3& pd, double max_angle)
{
  auto cross = Kernel().construct_cross_product_vector_3_object();
  const typename Kernel::Vector_3 n1 = cross(pb - pa, pc - pa), n2 = cross(pa - pb, pd - pb);
  if(!(CGAL::to_double(n1.squared_length()) > 0 && CGAL::to_double(n2.squared_length()) > 0)) return true;
  const double old_cosine = cosine_between<Kernel>(n1, n2);
  const double new_cosine = cosine_between<Kernel>(cross(pd - pc, pb - pc), cross(pc - pd, pa - pd));
  return new_cosine >= (std::min)(old_cosine, std::cos(max_angle));
}

/*
 * Interior vertices of valence 3 in a flat part: there their three triangles cannot all be good
 * (the angles at v sum to about 2 pi, so each triangle has another angle of at most 30 degrees
 * on average; Q at most 0.46, as in the centroid split of an equilateral triangle) and no
 * vertex move repairs that (at a sharp tip valence 3 is right: a corner of a tetrahedron).
 * Such a vertex v, when its worst triangle has a shape under 0.65 (`triangle_shape()`: 0.6 for
 * the centroid split, the best a flat star of three can do), gets a fourth edge: of the three
 * edges ab opposite v, with corner x across, the one whose flip to vx gives the best worse new
 * triangle is flipped, if that is no more than 0.2 worse than v's worst (the worst triangles are
 * treated after these flips, and a star of four can be made good where one of three cannot: with
 * the flip required to gain 0.1 at once, bunny00 -> 5,110 seed 11 and casting -> 1,588 seed 9
 * kept Q 0.466 at such a star, and with -0.2 they end at 0.581 and 0.660, while the other 154
 * runs of 13 inputs kept their Qmin), a and b keep a valence of at least 4, the new triangles face
 * the way the old ones did, vx is not already an edge, and the midpoint of vx is within 5 % of
 * its length of the input (or no farther than ab's; the case that set it, bunny00 -> 5,000
 * seed 4 with Q 0.46 left, needed 1.7 %, 0.03 % of the diagonal).  Since the valence flips'
 * guard is 5 % too (session 25) no such star was left in those 156 runs: the rule is kept for
 * the flat stars of three the other flips leave (the test builds one).  Returns the number of
 * flips.
 */
template <class PolygonMesh, class OutputVpm, class Kernel, class SquaredDistanceToInput>
std::size_t valence_3_flips(PolygonMesh& out, const OutputVpm& vpm, const Kernel&,
                            const SquaredDistanceToInput& squared_distance_to_input,
                            std::vector<typename boost::graph_traits<PolygonMesh>::halfedge_descriptor>* flipped = nullptr)
{
  typedef typename boost::graph_traits<PolygonMesh>::vertex_descriptor vertex_descriptor;
  typedef typename boost::graph_traits<PolygonMesh>::halfedge_descriptor halfedge_descriptor;
  typedef typename Kernel::Point_3 Point;
  auto shape = [](const Point& a, const Point& b, const Point& c) { return triangle_shape<Kernel>(a, b, c); };
  std::size_t flips = 0;
  std::vector<vertex_descriptor> vs(vertices(out).begin(), vertices(out).end());
  for(vertex_descriptor v : vs) {
    if(CGAL::is_border(v, out) || CGAL::halfedges_around_target(v, out).size() != 3) continue;
    double worst_star = 1;
    for(halfedge_descriptor h : CGAL::halfedges_around_target(v, out))
      worst_star = (std::min)(worst_star, shape(get(vpm, source(h, out)), get(vpm, v), get(vpm, target(next(h, out), out))));
    if(!(worst_star < 0.65)) continue;
    halfedge_descriptor best_edge = boost::graph_traits<PolygonMesh>::null_halfedge();
    double best_shape = worst_star - 0.2;
    for(halfedge_descriptor h : CGAL::halfedges_around_target(v, out)) {
      const halfedge_descriptor e = next(next(h, out), out);   // b -> a, opposite v in its face
      if(CGAL::is_border_edge(e, out)) continue;
      const halfedge_descriptor o = opposite(e, out);
      const vertex_descriptor a = target(e, out), b = source(e, out), x = target(next(o, out), out);
      if(x == v || halfedge(v, x, out).second) continue;
      if(CGAL::halfedges_around_target(a, out).size() <= 4 || CGAL::halfedges_around_target(b, out).size() <= 4) continue;
      const Point &pa = get(vpm, a), &pb = get(vpm, b), &pv = get(vpm, v), &px = get(vpm, x);
      const double worst_new = (std::min)(shape(pv, px, pb), shape(px, pv, pa));
      if(!(worst_new > best_shape)) continue;   // before the guards: the fidelity one queries the input
      // the edge b -> a with the triangles (b, a, v) and (a, b, x) becomes vx
      if(!flip_keeps_orientation<Kernel>(pb, pa, pv, px)) continue;
      if(!flip_keeps_fidelity<Kernel>(pb, pa, pv, px, squared_distance_to_input, 0.05)) continue;
      best_shape = worst_new;
      best_edge = e;
    }
    if(best_edge == boost::graph_traits<PolygonMesh>::null_halfedge()) continue;
    CGAL::Euler::flip_edge(best_edge, out);
    if(flipped) flipped->push_back(best_edge);
    ++flips;
  }
  return flips;
}

/*
 * Edge flips towards valence 6 (4 on the border), as in isotropic remeshing: an interior edge
 * ab with opposite corners c, d is flipped to cd when that lowers the sum of the squared
 * valence excesses of a, b, c, d, when cd is not already an edge (the topology stays), and
 * when the two new triangles face the way the old ones did and, if worse than the old ones,
 * still have a shape above 0.4, when the new edge's midpoint is no farther from the input than
 * the old one's (up to 5 % of the edge), and when the new edge is no sharper a crease than the
 * old one, or than 20 degrees.  Sweeps the edges in order until none flips (at most
 * `max_sweeps`).  Returns the number of flips.
 *
 * The fidelity guard was 1 %, which refuses most flips where the surface curves: a longer new
 * edge's midpoint lies farther below it.  With 5 % and the crease guard, over 13 inputs and two
 * sets of six runs each (one thread; benchmark/README.md, session 25), the mean Qavg went
 * 0.8875 -> 0.8933 and 0.8883 -> 0.8939 (bunny00 -> 5,000 +0.010), the certified Hausdorff
 * distance 0.975 and 0.999 times what it was (geometric mean; armadillo 0.64 and 0.90 times,
 * Laurana50k 1.14 and 1.28), with 1 and 1 runs of the closed inputs under Qmin 0.6 (before: 0
 * and 2; now casting -> 1,522 seed 3, Q 0.344 on a crease, and armadillo -> 2,077 seed 8, 0.574
 * at the tip of an ear).  Without the crease guard, casting -> 1,544 seed 5 and -> 1,599 seed 10
 * ended at Q 0.191 and 0.311, new creases the relaxation then folded.
 */
template <class PolygonMesh, class OutputVpm, class Kernel, class SquaredDistanceToInput>
std::size_t valence_flips(PolygonMesh& out, const OutputVpm& vpm, std::size_t max_sweeps, const Kernel&,
                          const SquaredDistanceToInput& squared_distance_to_input,
                          std::vector<typename boost::graph_traits<PolygonMesh>::halfedge_descriptor>* flipped = nullptr)
{
  typedef typename boost::graph_traits<PolygonMesh>::vertex_descriptor vertex_descriptor;
  typedef typename boost::graph_traits<PolygonMesh>::halfedge_descriptor halfedge_descriptor;
  typedef typename boost::graph_traits<PolygonMesh>::edge_descriptor edge_descriptor;
  typedef typename Kernel::Point_3 Point;
  // valences and border flags kept up to date through the flips, not found by circulating
  // around four vertices for every edge of every sweep (bunny00 -> 2,000, the three rounds:
  // 43 -> 37 ms; what is left is mostly the distance queries to the input)
  auto valence_of = get(CGAL::dynamic_vertex_property_t<int>(), out);
  auto target_of = get(CGAL::dynamic_vertex_property_t<int>(), out);
  for(vertex_descriptor v : vertices(out)) {
    put(valence_of, v, int(CGAL::halfedges_around_target(v, out).size()));
    put(target_of, v, CGAL::is_border(v, out) ? 4 : 6);   // a flip of an interior edge keeps it
  }
  auto target_valence = [&](vertex_descriptor v) { return get(target_of, v); };
  auto valence = [&](vertex_descriptor v) { return get(valence_of, v); };
  auto shape = [](const Point& a, const Point& b, const Point& c) { return triangle_shape<Kernel>(a, b, c); };
  const double max_crease = 20 * std::acos(-1.) / 180;
  std::size_t flips = 0;
  for(std::size_t sweep = 0; sweep < max_sweeps; ++sweep) {
    std::size_t this_sweep = 0;
    std::vector<edge_descriptor> es(edges(out).begin(), edges(out).end());
    for(edge_descriptor e : es) {
      const halfedge_descriptor h = halfedge(e, out);
      if(CGAL::is_border_edge(h, out)) continue;
      const halfedge_descriptor o = opposite(h, out);
      const vertex_descriptor a = source(h, out), b = target(h, out);
      const vertex_descriptor c = target(next(h, out), out), d = target(next(o, out), out);
      if(c == d) continue;
      const int va = valence(a), vb = valence(b), vc = valence(c), vd = valence(d);
      if(va <= 3 || vb <= 3) continue;
      auto sq = [](int x) { return x * x; };
      const int before = sq(va - target_valence(a)) + sq(vb - target_valence(b)) +
                         sq(vc - target_valence(c)) + sq(vd - target_valence(d));
      const int after = sq(va - 1 - target_valence(a)) + sq(vb - 1 - target_valence(b)) +
                        sq(vc + 1 - target_valence(c)) + sq(vd + 1 - target_valence(d));
      const Point &pa = get(vpm, a), &pb = get(vpm, b), &pc = get(vpm, c), &pd = get(vpm, d);
      const double worst_old = (std::min)(shape(pa, pb, pc), shape(pb, pa, pd));
      const double worst_new = (std::min)(shape(pc, pd, pb), shape(pd, pc, pa));
      // valence flips, and flips that save a bad triangle without hurting the valences
      const bool valence_gain = after < before;
      const bool shape_gain = after == before && worst_old < 0.5 && worst_new > worst_old + 0.05;
      if(!valence_gain && !shape_gain) continue;
      if(halfedge(c, d, out).second) continue;   // cd already an edge: the flip would break the topology
      if(!flip_keeps_orientation<Kernel>(pa, pb, pc, pd)) continue;
      // the relaxation that follows restores most shapes, but not a triangle made much worse
      if(worst_new < worst_old && worst_new < 0.4) continue;
      if(!flip_keeps_fidelity<Kernel>(pa, pb, pc, pd, squared_distance_to_input, 0.05)) continue;
      if(!flip_adds_no_crease<Kernel>(pa, pb, pc, pd, max_crease)) continue;
      CGAL::Euler::flip_edge(h, out);
      if(flipped) flipped->push_back(h);
      put(valence_of, a, va - 1); put(valence_of, b, vb - 1);
      put(valence_of, c, vc + 1); put(valence_of, d, vd + 1);
      ++this_sweep;
    }
    flips += this_sweep;
    if(this_sweep == 0) break;
  }
  return flips;
}

/*
 * Angle flips: an interior edge ab whose two triangles (a, b, c), (b, a, d) have a smallest
 * angle under `threshold` (radians) is flipped to cd when that raises the smallest angle of the
 * two triangles by more than `margin`, with the guards of `valence_flips()`: cd not already an
 * edge, a and b keep a valence of at least 3, the new triangles face the way the old ones did,
 * and the new edge's midpoint is no farther from the input than the old one's (up to
 * `fidelity_slack` times the new edge's length, 1 % by default).  Sweeps the edges in order
 * until none flips (at most `max_sweeps`).  Returns the number of flips.
 */
template <class PolygonMesh, class OutputVpm, class Kernel, class SquaredDistanceToInput>
std::size_t angle_flips(PolygonMesh& out, const OutputVpm& vpm, std::size_t max_sweeps, const Kernel&,
                        const SquaredDistanceToInput& squared_distance_to_input, double threshold, double margin,
                        std::vector<typename boost::graph_traits<PolygonMesh>::halfedge_descriptor>* flipped = nullptr,
                        double fidelity_slack = 0.01)
{
  typedef typename boost::graph_traits<PolygonMesh>::vertex_descriptor vertex_descriptor;
  typedef typename boost::graph_traits<PolygonMesh>::halfedge_descriptor halfedge_descriptor;
  typedef typename boost::graph_traits<PolygonMesh>::edge_descriptor edge_descriptor;
  typedef typename Kernel::Point_3 Point;
  auto angle = [](const Point& a, const Point& b, const Point& c) { return smallest_angle<Kernel>(a, b, c); };
  std::size_t flips = 0;
  for(std::size_t sweep = 0; sweep < max_sweeps; ++sweep) {
    std::size_t this_sweep = 0;
    std::vector<edge_descriptor> es(edges(out).begin(), edges(out).end());
    for(edge_descriptor e : es) {
      const halfedge_descriptor h = halfedge(e, out);
      if(CGAL::is_border_edge(h, out)) continue;
      const halfedge_descriptor o = opposite(h, out);
      const vertex_descriptor a = source(h, out), b = target(h, out);
      const vertex_descriptor c = target(next(h, out), out), d = target(next(o, out), out);
      if(c == d || halfedge(c, d, out).second) continue;
      if(CGAL::halfedges_around_target(a, out).size() <= 3 || CGAL::halfedges_around_target(b, out).size() <= 3) continue;
      const Point &pa = get(vpm, a), &pb = get(vpm, b), &pc = get(vpm, c), &pd = get(vpm, d);
      const double worst_old = (std::min)(angle(pa, pb, pc), angle(pb, pa, pd));
      if(!(worst_old < threshold)) continue;
      const double worst_new = (std::min)(angle(pc, pd, pb), angle(pd, pc, pa));
      if(!(worst_new > worst_old + margin)) continue;
      if(!flip_keeps_orientation<Kernel>(pa, pb, pc, pd)) continue;
      if(!flip_keeps_fidelity<Kernel>(pa, pb, pc, pd, squared_distance_to_input, fidelity_slack)) continue;
      CGAL::Euler::flip_edge(h, out);
      if(flipped) flipped->push_back(h);
      ++this_sweep;
    }
    flips += this_sweep;
    if(this_sweep == 0) break;
  }
  return flips;
}

/*
 * Undoes the flips of `flipped` (edges given by a halfedge, in the order flipped) whose faces
 * intersect another face of `out`.  A flip's guards see its own two triangles only: in a thin
 * part the new edge can pass through a nearby sheet (seen on armadillo -> 2,000, seed 2: the
 * third round of valence flips left 4 intersecting pairs, and the output ended at Q 0.38).
 * The whole output is checked (PMP::self_intersections) and the latest flip touching an
 * intersecting face is undone first, round after round, until no flipped edge touches one (at
 * most 8 rounds; an undo that would make an edge twice is skipped).  Intersections the flips
 * did not make are left.  Returns the number of flips undone.
 */
template <class PolygonMesh, class OutputVpm, class Kernel>
std::size_t undo_intersecting_flips(PolygonMesh& out, const OutputVpm& vpm, const Kernel&,
                                    std::vector<typename boost::graph_traits<PolygonMesh>::halfedge_descriptor>& flipped)
{
  typedef typename boost::graph_traits<PolygonMesh>::halfedge_descriptor halfedge_descriptor;
  typedef typename boost::graph_traits<PolygonMesh>::face_descriptor face_descriptor;
  std::size_t undone = 0;
  for(std::size_t round = 0; round < 8 && !flipped.empty(); ++round) {
    const std::vector<face_descriptor> intersecting = faces_that_intersect<Kernel>(out, vpm);
    if(intersecting.empty()) break;
    // (a property map: face descriptors need not be ordered)
    auto bad = get(CGAL::dynamic_face_property_t<bool>(), out);
    for(face_descriptor f : faces(out)) put(bad, f, false);
    for(face_descriptor f : intersecting) put(bad, f, true);
    auto is_bad = [&](face_descriptor f) { return get(bad, f); };
    std::size_t this_round = 0;
    for(std::size_t k = flipped.size(); k-- > 0; ) {
      const halfedge_descriptor h = flipped[k];
      if(!is_bad(face(h, out)) && !is_bad(face(opposite(h, out), out))) continue;
      // back to the other diagonal of the quad, unless that is an edge already
      const auto c = target(next(h, out), out), d = target(next(opposite(h, out), out), out);
      if(c == d || halfedge(c, d, out).second) continue;
      CGAL::Euler::flip_edge(h, out);
      flipped.erase(flipped.begin() + std::ptrdiff_t(k));
      ++this_round;
      break;   // one per round: the others may be fine once this one is back
    }
    undone += this_round;
    if(this_round == 0) break;
  }
  return undone;
}

} // namespace internal
} // namespace Surface_mesh_geodesic_Delaunay
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_INTERNAL_PROJECTED_RELAXATION_H
