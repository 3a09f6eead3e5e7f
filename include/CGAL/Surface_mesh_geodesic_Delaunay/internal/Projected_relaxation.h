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
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <CGAL/squared_distance_3.h>

#include <boost/graph/graph_traits.hpp>

#include <cmath>
#include <limits>
#include <cstddef>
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

public:
  Projected_relaxation(const TriangleMesh& tm_in, const InputVpm& vpm_in, double fidelity = 0.1)
    : m_tree(faces(tm_in).first, faces(tm_in).second, tm_in, vpm_in), m_fidelity(fidelity)
  {
    m_tree.accelerate_distance_queries();
  }

  template <class PolygonMesh, class OutputVpm>
  void step(PolygonMesh& out, const OutputVpm& vpm_out) const
  {
    typedef typename boost::graph_traits<PolygonMesh>::vertex_descriptor vertex_descriptor;
    typedef typename boost::graph_traits<PolygonMesh>::halfedge_descriptor halfedge_descriptor;
    auto cross = Kernel().construct_cross_product_vector_3_object();
    // the normal of the face of h (h's target is the moving vertex) with `p` in place of it
    auto normal_with = [&](halfedge_descriptor h, const Point& p) -> Vector {
      const Point& a = get(vpm_out, source(h, out));
      const Point& b = get(vpm_out, target(next(h, out), out));
      return cross(Vector(a, p), Vector(a, b));   // the face runs a -> v -> b
    };
    for(vertex_descriptor v : vertices(out)) {
      if(halfedge(v, out) == boost::graph_traits<PolygonMesh>::null_halfedge() || CGAL::is_border(v, out)) continue;
      const Point old = get(vpm_out, v);
      double wsum = 0, x = 0, y = 0, z = 0;
      for(halfedge_descriptor h : CGAL::halfedges_around_target(v, out)) {
        const Point& a = get(vpm_out, source(h, out));
        const Point& b = get(vpm_out, target(next(h, out), out));
        const double w = std::sqrt(CGAL::to_double(normal_with(h, old).squared_length()));
        x += w * (CGAL::to_double(a.x()) + CGAL::to_double(b.x()) + CGAL::to_double(old.x())) / 3;
        y += w * (CGAL::to_double(a.y()) + CGAL::to_double(b.y()) + CGAL::to_double(old.y())) / 3;
        z += w * (CGAL::to_double(a.z()) + CGAL::to_double(b.z()) + CGAL::to_double(old.z())) / 3;
        wsum += w;
      }
      if(!(wsum > 0)) continue;
      const Point moved = m_tree.closest_point(Point(x / wsum, y / wsum, z / wsum));
      // refused: a fold, a jump (to another sheet of a thin part) longer than half the mean
      // incident edge, or a worst incident triangle made worse below 1/2
      double before = 1, after = 1, edge_sum = 0;
      std::size_t degree = 0;
      bool ok = true;
      for(halfedge_descriptor h : CGAL::halfedges_around_target(v, out)) {
        const Point& a = get(vpm_out, source(h, out));
        const Point& b = get(vpm_out, target(next(h, out), out));
        const Vector n0 = normal_with(h, old), n1 = normal_with(h, moved);
        if(!(CGAL::to_double(n0 * n1) > 0)) { ok = false; break; }
        before = (std::min)(before, triangle_shape<Kernel>(a, old, b));
        after = (std::min)(after, triangle_shape<Kernel>(a, moved, b));
        edge_sum += std::sqrt(CGAL::to_double(CGAL::squared_distance(a, old)));
        ++degree;
      }
      if(!ok || degree == 0) continue;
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

  double squared_distance_to_input(const Point& p) const { return CGAL::to_double(m_tree.squared_distance(p)); }

private:
  Tree m_tree;
  double m_fidelity;
};

/*
 * Edge flips towards valence 6 (4 on the border), as in isotropic remeshing: an interior edge
 * ab with opposite corners c, d is flipped to cd when that lowers the sum of the squared
 * valence excesses of a, b, c, d, when cd is not already an edge (the topology stays), and
 * when the two new triangles face the way the old ones did and, if worse than the old ones,
 * still have a shape above 0.4, and when the new edge's midpoint is no farther from the input
 * than the old one's (up to 1 % of the edge).  Sweeps the edges in order until none flips (at most
 * `max_sweeps`).
 * Returns the number of flips.
 */
template <class PolygonMesh, class OutputVpm, class Kernel, class SquaredDistanceToInput>
std::size_t valence_flips(PolygonMesh& out, const OutputVpm& vpm, std::size_t max_sweeps, const Kernel&,
                          const SquaredDistanceToInput& squared_distance_to_input)
{
  typedef typename boost::graph_traits<PolygonMesh>::vertex_descriptor vertex_descriptor;
  typedef typename boost::graph_traits<PolygonMesh>::halfedge_descriptor halfedge_descriptor;
  typedef typename boost::graph_traits<PolygonMesh>::edge_descriptor edge_descriptor;
  typedef typename Kernel::Point_3 Point;
  typedef typename Kernel::Vector_3 Vector;
  auto cross = Kernel().construct_cross_product_vector_3_object();
  auto target_valence = [&](vertex_descriptor v) { return CGAL::is_border(v, out) ? 4 : 6; };
  auto valence = [&](vertex_descriptor v) { return int(CGAL::halfedges_around_target(v, out).size()); };
  auto shape = [](const Point& a, const Point& b, const Point& c) { return triangle_shape<Kernel>(a, b, c); };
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
      // old faces: (a, b, c) and (b, a, d); new faces: (c, d, b)... in the orientation of the old
      const Vector n_old = cross(pb - pa, pc - pa) + cross(pa - pb, pd - pb);
      const Vector n1 = cross(pd - pc, pb - pc), n2 = cross(pc - pd, pa - pd);
      if(!(CGAL::to_double(n1 * n_old) > 0) || !(CGAL::to_double(n2 * n_old) > 0)) continue;
      // the relaxation that follows restores most shapes, but not a triangle made much worse
      if(worst_new < worst_old && worst_new < 0.4) continue;
      // fidelity: the new edge must stay as close to the input as the old one (up to 1 % of its
      // length), else a flip across a crease or a concave fold cuts the shape
      const double old_gap = squared_distance_to_input(Kernel().construct_midpoint_3_object()(pa, pb));
      const double new_gap = squared_distance_to_input(Kernel().construct_midpoint_3_object()(pc, pd));
      if(new_gap > (std::max)(old_gap, 1e-4 * CGAL::to_double(CGAL::squared_distance(pc, pd)))) continue;
      CGAL::Euler::flip_edge(h, out);
      ++this_sweep;
    }
    flips += this_sweep;
    if(this_sweep == 0) break;
  }
  return flips;
}

} // namespace internal
} // namespace Surface_mesh_geodesic_Delaunay
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_INTERNAL_PROJECTED_RELAXATION_H
