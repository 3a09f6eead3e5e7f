// Copyright (c) 2026 The Surface_mesh_geodesic_Delaunay project contributors.
// All rights reserved.
//
// This file is part of Surface_mesh_geodesic_Delaunay, a CGAL-style third-party package
// built on CGAL; it is not part of CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : Surface_mesh_geodesic_Delaunay developers

#ifndef SMGD_BENCHMARK_MESH_QUALITY_H
#define SMGD_BENCHMARK_MESH_QUALITY_H

// Quality of a triangle mesh produced from an input mesh (a simplification or a remeshing),
// for the benchmarks.  NOT part of the installed package.
//
//   smgd_bench::Mesh_quality q = smgd_bench::mesh_quality(output, input);
//   smgd_bench::Topology t = smgd_bench::topology(output);
//
// The figures, for a `CGAL::Surface_mesh<Epick::Point_3>` (straight edges, Euclidean):
//   - vertices, faces;
//   - Q of a triangle = 2*sqrt(3) * inradius / longest edge (1 for an equilateral triangle,
//     0 for a degenerate one); Qmin and Qavg over the faces (Qavg unweighted);
//   - the smallest corner angle (degrees) and the percentage of corner angles under 30 degrees;
//   - the coefficient of variation (population standard deviation / mean) of the edge lengths;
//   - the percentage of *interior* vertices (not on a border) of valence 6; border vertices
//     are left out (their regular valence is 4);
//   - the symmetric Hausdorff distance to the input, in % of the diagonal of the input's
//     bounding box: by default certified to within `Hausdorff_sampling::certified_error`
//     times that diagonal (CGAL::Polygon_mesh_processing::bounded_error_symmetric_Hausdorff_
//     distance, sequential; 0.01 % by default), else sampled (below);
//   - the topology (`Topology`): valid halfedge structure, triangles only, no non-manifold
//     vertex, connected components, Euler characteristic V - E + F, border loops; compared
//     with the input's (`same_topology_as_input`, `topology_note`).
//
// Hausdorff sampling.  Each side samples the other mesh's distance at: all its vertices, a
// fixed number of points uniformly at random on its faces (area-weighted; default 200,000)
// and on its edges (length-weighted; default 50,000), with a fixed seed, so that the value
// does not depend on the meshes' resolutions.  The approximation is from below (a maximum over
// samples).  Measured (`benchmark_isotropic_simplification --hausdorff-study`) on bunny00,
// armadillo and refined_elephant simplified to 2,000 and 5,000 vertices, from 25,000 to 800,000
// face points and two seeds: the value moves by at most 4 % of itself (bunny00 -> 5,000,
// isotropic remeshing 0.925-0.961 %), so two significant digits, the second within +-2; after an
// edge collapse it does not move at all (the farthest point is an input vertex, always sampled).
// 200,000 face points cost 1-3 s per symmetric distance on these meshes.
// But on stanford-bunny -> 5,000 (ours, 2026-12-25) seeds 1-4 gave 0.295, 0.339, 0.350 and
// 0.327 %, and the certified value is 0.360 %: the farthest point lies inside a face of the
// output, which 20 random points a face can miss.  Hence the certified default, which costs
// about the same (1.0-1.9 s on these meshes at 0.01 %).

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/distance.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Polygon_mesh_processing/shape_predicates.h>
#include <CGAL/Random.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace smgd_bench {

typedef CGAL::Exact_predicates_inexact_constructions_kernel Quality_kernel;
typedef CGAL::Surface_mesh<Quality_kernel::Point_3> Quality_mesh;

/// the combinatorial and topological state of a mesh
struct Topology
{
  std::size_t vertices = 0, edges = 0, faces = 0;
  bool valid = false;                  ///< `CGAL::is_valid_polygon_mesh()`
  bool triangles_only = false;         ///< `CGAL::is_triangle_mesh()`
  std::size_t non_manifold_vertices = 0;
  std::size_t degenerate_faces = 0;    ///< exactly collinear corners (`PMP::is_degenerate_triangle_face`)
  std::size_t components = 0;          ///< connected components (through edges)
  long euler_characteristic = 0;       ///< V - E + F
  std::size_t border_loops = 0;
  bool self_intersecting = false;      ///< only when `check_self_intersections` was asked
  bool self_intersections_checked = false;

  /// a 2-manifold, closed (no border loop) or bordered
  bool manifold() const { return valid && triangles_only && non_manifold_vertices == 0; }
  bool closed() const { return border_loops == 0; }
};

/// the number of border loops: cycles of border halfedges (each visited once)
inline std::size_t count_border_loops(const Quality_mesh& m)
{
  std::vector<bool> seen(m.number_of_halfedges() + m.number_of_removed_halfedges(), false);
  std::size_t loops = 0;
  for(Quality_mesh::Halfedge_index h : m.halfedges())
  {
    if(!m.is_border(h) || seen[std::size_t(h)])
      continue;
    ++loops;
    Quality_mesh::Halfedge_index g = h;
    std::size_t guard = 0;
    do
    {
      seen[std::size_t(g)] = true;
      g = m.next(g);
    } while(g != h && ++guard <= m.number_of_halfedges());
  }
  return loops;
}

/// `check_self_intersections`: also runs `PMP::does_self_intersect()` (quadratic in the worst
/// case; fine for the small outputs of a simplification)
inline Topology topology(const Quality_mesh& m, bool check_self_intersections = false)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  Topology t;
  t.vertices = m.number_of_vertices();
  t.edges = m.number_of_edges();
  t.faces = m.number_of_faces();
  t.valid = CGAL::is_valid_polygon_mesh(m);
  t.triangles_only = CGAL::is_triangle_mesh(m);
  t.euler_characteristic = long(t.vertices) - long(t.edges) + long(t.faces);
  if(!t.valid)
    return t;   // the traversals below assume a valid halfedge structure
  // a vertex is non-manifold when the halfedges around it (its umbrella, from halfedge(v)) are
  // not all the halfedges that end there, or when its umbrella has more than one border halfedge
  // (PMP::is_non_manifold_vertex does the same test but traverses the whole mesh per vertex)
  std::vector<std::size_t> incoming(m.number_of_vertices() + m.number_of_removed_vertices(), 0);
  for(Quality_mesh::Halfedge_index h : m.halfedges())
    ++incoming[std::size_t(m.target(h))];
  for(Quality_mesh::Vertex_index v : m.vertices())
  {
    if(m.halfedge(v) == Quality_mesh::null_halfedge())
      continue;
    std::size_t umbrella = 0, borders = 0;
    for(Quality_mesh::Halfedge_index h : m.halfedges_around_target(m.halfedge(v)))
    {
      ++umbrella;
      if(m.is_border(h))
        ++borders;
    }
    if(umbrella != incoming[std::size_t(v)] || borders > 1)
      ++t.non_manifold_vertices;
  }
  if(t.triangles_only)
    for(Quality_mesh::Face_index f : m.faces())
      if(PMP::is_degenerate_triangle_face(f, m))
        ++t.degenerate_faces;
  t.border_loops = count_border_loops(m);

  // components through edges, on vertices (isolated vertices count as components)
  std::vector<std::size_t> component(m.number_of_vertices() + m.number_of_removed_vertices(),
                                     std::numeric_limits<std::size_t>::max());
  std::vector<Quality_mesh::Vertex_index> stack;
  for(Quality_mesh::Vertex_index s : m.vertices())
  {
    if(component[std::size_t(s)] != std::numeric_limits<std::size_t>::max())
      continue;
    component[std::size_t(s)] = t.components;
    stack.assign(1, s);
    while(!stack.empty())
    {
      const Quality_mesh::Vertex_index v = stack.back();
      stack.pop_back();
      if(m.halfedge(v) == Quality_mesh::null_halfedge())
        continue;
      for(Quality_mesh::Vertex_index w : m.vertices_around_target(m.halfedge(v)))
        if(component[std::size_t(w)] == std::numeric_limits<std::size_t>::max())
        {
          component[std::size_t(w)] = t.components;
          stack.push_back(w);
        }
    }
    ++t.components;
  }
  if(check_self_intersections && t.triangles_only)
  {
    t.self_intersections_checked = true;
    t.self_intersecting = PMP::does_self_intersect(m);
  }
  return t;
}

/// "ok" when `output` is a 2-manifold with the input's components, Euler characteristic and
/// border loops, else what differs ("chi 2->0", "loops 1->2", "non-manifold 3", ...)
inline std::string topology_difference(const Topology& output, const Topology& input)
{
  std::ostringstream s;
  auto sep = [&s] { if(s.tellp() > 0) s << ","; };
  if(!output.valid) { sep(); s << "invalid"; }
  if(!output.triangles_only) { sep(); s << "non-triangle"; }
  if(output.non_manifold_vertices > 0) { sep(); s << "non-manifold " << output.non_manifold_vertices; }
  if(output.components != input.components) { sep(); s << "cc " << input.components << "->" << output.components; }
  if(output.euler_characteristic != input.euler_characteristic)
  {
    sep();
    s << "chi " << input.euler_characteristic << "->" << output.euler_characteristic;
  }
  if(output.border_loops != input.border_loops) { sep(); s << "loops " << input.border_loops << "->" << output.border_loops; }
  if(output.degenerate_faces > 0) { sep(); s << "degenerate " << output.degenerate_faces; }
  if(output.self_intersections_checked && output.self_intersecting) { sep(); s << "self-intersecting"; }
  const std::string d = s.str();
  return d.empty() ? "ok" : d;
}

/// the sampling of the Hausdorff distance (see the top of this file)
struct Hausdorff_sampling
{
  std::size_t points_on_faces = 200000;
  std::size_t points_on_edges = 50000;
  unsigned int random_seed = 1;
  /// > 0: `mesh_quality()` gives the certified distance, to within this fraction of the
  /// input's bounding-box diagonal, instead of the sampled one
  double certified_error = 1e-4;
};

/// the symmetric Hausdorff distance between `a` and `b` (absolute, in the meshes' units)
inline double symmetric_Hausdorff_distance(const Quality_mesh& a, const Quality_mesh& b,
                                           const Hausdorff_sampling& sampling = Hausdorff_sampling())
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  // CGAL 5.5 draws the points on *edges* from CGAL::get_default_random() (random_seed only
  // seeds the points on faces): reseed it, so that the value is the same on every call
  CGAL::get_default_random() = CGAL::Random(sampling.random_seed);
  return PMP::approximate_symmetric_Hausdorff_distance<CGAL::Sequential_tag>(
    a, b,
    CGAL::parameters::number_of_points_on_faces(sampling.points_on_faces)
      .number_of_points_on_edges(sampling.points_on_edges)
      .random_seed(sampling.random_seed),
    CGAL::parameters::number_of_points_on_faces(sampling.points_on_faces)
      .number_of_points_on_edges(sampling.points_on_edges)
      .random_seed(sampling.random_seed + 1));
}

/// the symmetric Hausdorff distance between `a` and `b` to within `error_bound` (absolute)
inline double certified_symmetric_Hausdorff_distance(const Quality_mesh& a, const Quality_mesh& b, double error_bound)
{
  return CGAL::Polygon_mesh_processing::bounded_error_symmetric_Hausdorff_distance<CGAL::Sequential_tag>(a, b, error_bound);
}

/// the length of the diagonal of the bounding box of `m`
inline double bounding_box_diagonal(const Quality_mesh& m)
{
  const CGAL::Bbox_3 b = CGAL::Polygon_mesh_processing::bbox(m);
  const double dx = b.xmax() - b.xmin(), dy = b.ymax() - b.ymin(), dz = b.zmax() - b.zmin();
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

struct Mesh_quality
{
  std::size_t vertices = 0, faces = 0;
  double q_min = 0., q_avg = 0.;
  double min_angle_degrees = 0.;
  double percent_angles_below_30 = 0.;
  double edge_length_cv = 0.;
  std::size_t interior_vertices = 0;
  double percent_valence_6 = 0.;          ///< of the interior vertices
  double hausdorff = -1.;                 ///< absolute; -1 when not computed
  double hausdorff_percent_of_diagonal = -1.;
  Topology topology;
  Topology input_topology;
  bool same_topology_as_input = false;    ///< manifold, same components, Euler characteristic, border loops
  std::string topology_note;              ///< "ok" or what differs (`topology_difference`)
};

/// the shape figures of `m` alone (no Hausdorff distance, no comparison with an input)
inline Mesh_quality shape_quality(const Quality_mesh& m)
{
  typedef Quality_kernel::Point_3 Point;
  typedef Quality_kernel::Vector_3 Vector;
  Mesh_quality q;
  q.vertices = m.number_of_vertices();
  q.faces = m.number_of_faces();

  const double pi = std::acos(-1.);
  const double thirty_degrees = pi / 6.;
  double q_sum = 0., min_angle = pi;
  std::size_t angles = 0, small_angles = 0;
  q.q_min = std::numeric_limits<double>::infinity();
  for(Quality_mesh::Face_index f : m.faces())
  {
    const Quality_mesh::Halfedge_index h = m.halfedge(f);
    const Point& p0 = m.point(m.source(h));
    const Point& p1 = m.point(m.target(h));
    const Point& p2 = m.point(m.target(m.next(h)));
    const Point* p[3] = {&p0, &p1, &p2};
    double length[3];   // length[i]: the edge opposite corner i
    for(int i = 0; i < 3; ++i)
      length[i] = std::sqrt(CGAL::squared_distance(*p[(i + 1) % 3], *p[(i + 2) % 3]));
    const double twice_area = std::sqrt(CGAL::cross_product(p1 - p0, p2 - p0).squared_length());
    const double perimeter = length[0] + length[1] + length[2];
    const double longest = std::max(length[0], std::max(length[1], length[2]));
    // inradius = area / semi-perimeter = twice_area / perimeter
    const double quality = (perimeter > 0. && longest > 0.)
                             ? 2. * std::sqrt(3.) * (twice_area / perimeter) / longest : 0.;
    q.q_min = std::min(q.q_min, quality);
    q_sum += quality;
    for(int i = 0; i < 3; ++i)
    {
      const Vector u = *p[(i + 1) % 3] - *p[i], v = *p[(i + 2) % 3] - *p[i];
      const double angle = std::atan2(std::sqrt(CGAL::cross_product(u, v).squared_length()), u * v);
      min_angle = std::min(min_angle, angle);
      ++angles;
      if(angle < thirty_degrees)
        ++small_angles;
    }
  }
  if(q.faces > 0)
    q.q_avg = q_sum / double(q.faces);
  else
    q.q_min = 0.;
  q.min_angle_degrees = min_angle * 180. / pi;
  q.percent_angles_below_30 = angles > 0 ? 100. * double(small_angles) / double(angles) : 0.;

  double sum = 0., sum_squares = 0.;
  std::size_t edges = 0;
  for(Quality_mesh::Edge_index e : m.edges())
  {
    const double l = std::sqrt(CGAL::squared_distance(m.point(m.source(m.halfedge(e))),
                                                      m.point(m.target(m.halfedge(e)))));
    sum += l;
    sum_squares += l * l;
    ++edges;
  }
  if(edges > 0 && sum > 0.)
  {
    const double mean = sum / double(edges);
    const double variance = std::max(sum_squares / double(edges) - mean * mean, 0.);
    q.edge_length_cv = std::sqrt(variance) / mean;
  }

  std::size_t valence_6 = 0;
  for(Quality_mesh::Vertex_index v : m.vertices())
  {
    if(m.halfedge(v) == Quality_mesh::null_halfedge() || m.is_border(v, /*check_all_incident_halfedges=*/true))
      continue;
    ++q.interior_vertices;
    if(m.degree(v) == 6)
      ++valence_6;
  }
  q.percent_valence_6 = q.interior_vertices > 0 ? 100. * double(valence_6) / double(q.interior_vertices) : 0.;
  return q;
}

/// all the figures of `output` against `input` (see the top of this file);
/// `check_self_intersections` is forwarded to `topology()` for the output
inline Mesh_quality mesh_quality(const Quality_mesh& output, const Quality_mesh& input,
                                 const Hausdorff_sampling& sampling = Hausdorff_sampling(),
                                 bool check_self_intersections = true)
{
  Mesh_quality q = shape_quality(output);
  q.topology = topology(output, check_self_intersections);
  q.input_topology = topology(input);
  q.topology_note = topology_difference(q.topology, q.input_topology);
  q.same_topology_as_input = q.topology.manifold() && q.topology.components == q.input_topology.components &&
                             q.topology.euler_characteristic == q.input_topology.euler_characteristic &&
                             q.topology.border_loops == q.input_topology.border_loops;
  if(output.number_of_faces() > 0 && input.number_of_faces() > 0 && q.topology.triangles_only)
  {
    const double diagonal = bounding_box_diagonal(input);
    q.hausdorff = sampling.certified_error > 0 && diagonal > 0
                    ? certified_symmetric_Hausdorff_distance(output, input, sampling.certified_error * diagonal)
                    : symmetric_Hausdorff_distance(output, input, sampling);
    q.hausdorff_percent_of_diagonal = diagonal > 0. ? 100. * q.hausdorff / diagonal : -1.;
  }
  return q;
}

} // namespace smgd_bench

#endif // SMGD_BENCHMARK_MESH_QUALITY_H
