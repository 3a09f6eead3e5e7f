// Copyright (c) 2026 The Surface_mesh_geodesic_Delaunay project contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Geodesic Voronoi diagram and Delaunay triangulation: validity after repair on
// real meshes (genus 0 and > 0, borders, several components), labels against
// CGAL's Surface_mesh_shortest_path (SMSP), the flat case against CGAL's 2D
// Delaunay triangulation, exact edge lengths and polylines, incremental
// relabelling, the defect report, sampling, and the generic interfaces.

#include <smgd_support/data.h>
#include <smgd_support/geometry.h>
#include <smgd_support/smsp_sources.h>
#include <smgd_support/generated_meshes.h>

#include <CGAL/Surface_mesh_geodesic_Delaunay/Geodesic_Delaunay_triangulation_3.h>
#include <CGAL/Surface_mesh_geodesic_Delaunay/exact_geodesic_distances.h>
#include <CGAL/Surface_mesh_geodesic_Delaunay/geodesic_Delaunay_triangulation.h>
#include <CGAL/Surface_mesh_geodesic_Delaunay/geodesic_Voronoi_labelling.h>
#include <CGAL/Surface_mesh_geodesic_Delaunay/geodesic_sampling.h>

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/manifoldness.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Random.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_shortest_path.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>
#include <CGAL/boost/graph/helpers.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

namespace {

namespace SMGD = CGAL::Surface_mesh_geodesic_Delaunay;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;
typedef Mesh::Vertex_index vertex_descriptor;
typedef Mesh::Face_index face_descriptor;
typedef SMGD::Geodesic_Delaunay_triangulation_3<Mesh> DT;
typedef CGAL::Surface_mesh_shortest_path<CGAL::Surface_mesh_shortest_path_traits<K, Mesh> > SMSP;

const Mesh& cached_mesh(const std::string& name)
{
  static std::map<std::string, Mesh> cache;
  auto it = cache.find(name);
  if(it == cache.end()) it = cache.emplace(name, smgd_support::load_mesh<Mesh>(name)).first;
  return it->second;
}

using smgd_support::bbox_diagonal;

std::vector<vertex_descriptor> random_samples(const Mesh& m, std::size_t n, unsigned seed)
{
  std::vector<vertex_descriptor> s;
  SMGD::random_vertex_samples(m, n, std::back_inserter(s), SMGD::parameters::random_seed(seed));
  return s;
}

// Euler characteristic and border loops of a whole mesh
std::pair<long, std::size_t> topology(const Mesh& m)
{
  std::vector<Mesh::Halfedge_index> cycles;
  CGAL::Polygon_mesh_processing::extract_boundary_cycles(m, std::back_inserter(cycles));
  return std::make_pair(long(num_vertices(m)) - long(num_edges(m)) + long(num_faces(m)), cycles.size());
}

// ------------------------------------------------------------------ real meshes

struct Repair_case { std::string mesh; std::size_t samples; };

class Repaired_dual : public ::testing::TestWithParam<Repair_case> {};

TEST_P(Repaired_dual, is_a_manifold_with_the_input_topology)
{
  const Repair_case c = GetParam();
  const Mesh& m = cached_mesh(c.mesh);
  DT dt(m);
  dt.set_samples(random_samples(m, c.samples, 11));
  const std::size_t added = dt.repair();
  ASSERT_TRUE(dt.is_valid()) << added << " samples added";
  EXPECT_TRUE(dt.cell_defects().empty());
  EXPECT_TRUE(dt.pair_defects().empty());
  EXPECT_EQ(dt.number_of_filled_holes(), 0u);   // a valid labelling never needs the hole rule
  EXPECT_EQ(dt.number_of_samples(), c.samples + added);
  long chi = 0;
  std::size_t loops = 0;
  for(const DT::Component_report& r : dt.component_reports()) {
    EXPECT_TRUE(r.valid);
    EXPECT_GT(r.samples, 0u);
    EXPECT_EQ(r.dual_euler_characteristic, r.input_euler_characteristic);
    EXPECT_EQ(r.dual_border_loops, r.input_border_loops);
    EXPECT_EQ(r.dual_components, 1u);
    chi += r.input_euler_characteristic;
    loops += r.input_border_loops;
  }
  // the report's input topology is the mesh's
  EXPECT_EQ(topology(m), std::make_pair(chi, loops));
  std::vector<std::size_t> fcc(num_faces(m));
  EXPECT_EQ(dt.component_reports().size(),
            CGAL::Polygon_mesh_processing::connected_components(m, CGAL::make_property_map(fcc)));

  // the extracted mesh: a valid polygon mesh with the same topology, vertices at the samples
  Mesh out;
  std::map<vertex_descriptor, vertex_descriptor> to_input;
  EXPECT_TRUE(dt.extract(out, CGAL::parameters::vertex_to_vertex_map(boost::make_assoc_property_map(to_input))));
  EXPECT_TRUE(CGAL::is_valid_polygon_mesh(out));
  EXPECT_EQ(num_faces(out), dt.triangles().size());
  EXPECT_EQ(num_vertices(out), dt.number_of_samples());
  EXPECT_EQ(num_edges(out), dt.edges().size());
  EXPECT_EQ(topology(out), std::make_pair(chi, loops));
  ASSERT_EQ(to_input.size(), num_vertices(out));
  for(const auto& p : to_input) EXPECT_EQ(out.point(p.first), m.point(p.second));
  // every output face is a dual triangle, with its orientation
  std::set<std::array<vertex_descriptor, 3> > faces_in;
  for(auto f : faces(out)) {
    auto h = halfedge(f, out);
    std::array<vertex_descriptor, 3> t = {{to_input[source(h, out)], to_input[target(h, out)],
                                           to_input[target(next(h, out), out)]}};
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    faces_in.insert(t);
  }
  for(const DT::Triangle& t : dt.triangles()) {
    std::array<vertex_descriptor, 3> s = {{dt.samples()[t[0]], dt.samples()[t[1]], dt.samples()[t[2]]}};
    std::rotate(s.begin(), std::min_element(s.begin(), s.end()), s.end());
    EXPECT_TRUE(faces_in.count(s)) << "dual triangle missing or reversed in the output";
  }
  // neighbour rings: cycles (paths on the border) through the triangles around each sample
  for(std::size_t i = 0; i < dt.number_of_samples(); ++i) {
    const std::vector<std::size_t>& ring = dt.neighbour_ring(i);
    std::size_t degree = 0;
    for(const auto& e : dt.edges()) degree += (e.first == i || e.second == i);
    EXPECT_EQ(ring.size(), degree);
    for(std::size_t k = 0; k + 1 < ring.size(); ++k)
      EXPECT_NE(dt.edge_index(ring[k], ring[k + 1]), DT::no_sample());
  }
}

std::vector<Repair_case> repair_cases()
{
  return {{"elephant", 150}, {"elephant", 600}, {"knot1", 200}, {"handle", 100},
          {"mech-holes-shark", 300}, {"elephant-with-holes", 200}, {"blobby_3cc", 150}};
}

INSTANTIATE_TEST_SUITE_P(real_meshes, Repaired_dual, ::testing::ValuesIn(repair_cases()),
                         [](const ::testing::TestParamInfo<Repair_case>& info) {
                           std::string s = info.param.mesh + "_" + std::to_string(info.param.samples);
                           std::replace(s.begin(), s.end(), '-', '_');
                           return s;
                         });

SMSP::Face_location smsp_location(const Mesh& m, vertex_descriptor v)
{
  return smgd_support::smsp_vertex_location<SMSP>(m, v);
}

TEST(Geodesic_Voronoi, labels_agree_with_SMSP)
{
  for(const std::string name : {"elephant", "mech-holes-shark", "blobby_3cc"}) {
    const Mesh& m = cached_mesh(name);
    const std::vector<vertex_descriptor> s = random_samples(m, 40, 5);
    DT dt(m);
    dt.set_samples(s);
    std::vector<std::size_t> free_labels(num_vertices(m));
    SMGD::geodesic_Voronoi_labelling(m, s, CGAL::make_property_map(free_labels));
    SMSP smsp(m);
    std::map<const void*, std::size_t> index;
    for(vertex_descriptor v : s) smsp.add_source_point(smsp_location(m, v));
    std::size_t k = 0;
    for(auto it = smsp.source_points_begin(); it != smsp.source_points_end(); ++it) index[&*it] = k++;
    smsp.build_sequence_tree();
    std::size_t compared = 0, ties = 0;
    for(vertex_descriptor v : vertices(m)) {
      EXPECT_EQ(free_labels[v], dt.label(v));
      const auto ref = smsp.shortest_distance_to_source_points(v);
      if(ref.first < 0) { EXPECT_EQ(dt.label(v), DT::no_sample()); continue; }
      const std::size_t l = index.at(&*ref.second);
      ++compared;
      if(l == dt.label(v)) continue;
      // different nearest samples: only where both are as near (a tie within 1e-9 relative)
      SMSP single(m);
      single.add_source_point(smsp_location(m, s[dt.label(v)]));
      const double ours = single.shortest_distance_to_source_points(v).first;
      EXPECT_LE(std::abs(ours - ref.first), 1e-9 * ref.first) << name << " vertex " << v;
      ++ties;
    }
    EXPECT_EQ(compared, num_vertices(m));
    EXPECT_LT(ties, 10u) << name;
  }
}

// ------------------------------------------------------------------ flat square vs 2D Delaunay

TEST(Geodesic_Delaunay, flat_square_equals_the_2D_Delaunay_triangulation)
{
  const int n = 90;   // n x n jittered grid cells on [0, n]^2
  const Mesh m = smgd_support::flat_jittered_grid<Point>(n, 3);
  const std::vector<vertex_descriptor> s = random_samples(m, 60, 17);
  DT dt(m);
  dt.set_samples(s);

  typedef CGAL::Delaunay_triangulation_2<K> DT2;
  DT2 dt2;
  std::map<DT2::Vertex_handle, std::size_t> index;
  std::vector<K::Point_2> p2;
  for(std::size_t i = 0; i < s.size(); ++i) {
    p2.push_back(K::Point_2(m.point(s[i]).x(), m.point(s[i]).y()));
    index[dt2.insert(p2.back())] = i;
  }
  const double h = 1.5;   // the resolution of the vertex labelling: about a jittered cell
  auto nearest_other = [&](const K::Point_2& c, const std::array<std::size_t, 3>& t) {
    double best = std::numeric_limits<double>::infinity();
    for(std::size_t i = 0; i < p2.size(); ++i)
      if(i != t[0] && i != t[1] && i != t[2]) best = std::min(best, std::sqrt(CGAL::squared_distance(c, p2[i])));
    return best;
  };
  auto canonical = [](std::array<std::size_t, 3> t) {
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    return t;
  };
  std::set<std::array<std::size_t, 3> > ours;
  for(const DT::Triangle& t : dt.triangles()) ours.insert(canonical(t));
  std::set<std::array<std::size_t, 3> > reference;
  std::size_t stable = 0;
  for(auto f = dt2.finite_faces_begin(); f != dt2.finite_faces_end(); ++f) {
    const std::array<std::size_t, 3> t = canonical({{index[f->vertex(0)], index[f->vertex(1)], index[f->vertex(2)]}});
    reference.insert(t);
    const K::Point_2 c = CGAL::circumcenter(p2[t[0]], p2[t[1]], p2[t[2]]);
    const double r = std::sqrt(CGAL::squared_distance(c, p2[t[0]]));
    // the Voronoi vertex is inside the square and not within the resolution of a co-circular tie
    const bool inside = c.x() > h && c.y() > h && c.x() < n - h && c.y() < n - h;
    if(inside && nearest_other(c, t) > r + h) {
      ++stable;
      EXPECT_TRUE(ours.count(t)) << "2D Delaunay triangle " << t[0] << " " << t[1] << " " << t[2] << " missing";
    }
  }
  EXPECT_GT(stable, 40u);   // of about 100 triangles
  // each of our triangles is a 2D Delaunay triangle (same orientation: the square faces up) or a tie
  for(const auto& t : ours) {
    if(reference.count(t)) continue;
    const K::Point_2 c = CGAL::circumcenter(p2[t[0]], p2[t[1]], p2[t[2]]);
    const double r = std::sqrt(CGAL::squared_distance(c, p2[t[0]]));
    EXPECT_GT(nearest_other(c, t), r - h) << "triangle " << t[0] << " " << t[1] << " " << t[2] << " is not Delaunay";
  }
}

// ------------------------------------------------------------------ four cells, no three-label face

// The rule for holes (four or more cells meeting without three-label faces) on a dual with a
// hole: an octahedron without the two triangles around its edge {2, 5} (nor that pair), i.e.
// cells 0, 5, 1, 2 meeting in a cycle with no triangle.  The rule must close it into a sphere
// (chi 2, every edge in two opposite triangles), only when one closed star holds the four labels,
// and never for a 3-cycle or a cycle through a border pair.  No vertex labelling of a sampled
// mesh was found that needs it (see gd_fill_holes()): real duals must not use it.
TEST(Geodesic_Delaunay, hole_rule_triangulates_the_cyclic_order)
{
  namespace I = SMGD::internal;
  // 0 = +x, 1 = -x, 2 = +y, 3 = -y, 4 = +z, 5 = -z, faces outwards
  const std::vector<I::GD_triangle> octahedron = {{{0, 2, 4}}, {{2, 1, 4}}, {{1, 3, 4}}, {{3, 0, 4}},
                                                  {{2, 0, 5}}, {{1, 2, 5}}, {{3, 1, 5}}, {{0, 3, 5}}};
  auto dual_without = [&](const std::vector<std::size_t>& removed, bool drop_pair_25) {
    I::GD_dual d;
    for(std::size_t f = 0; f < octahedron.size(); ++f)
      if(std::find(removed.begin(), removed.end(), f) == removed.end()) d.triangles.push_back(octahedron[f]);
    for(const I::GD_triangle& t : octahedron)
      for(int k = 0; k < 3; ++k) d.pairs.push_back({{std::min(t[k], t[(k + 1) % 3]), std::max(t[k], t[(k + 1) % 3])}});
    std::sort(d.pairs.begin(), d.pairs.end());
    d.pairs.erase(std::unique(d.pairs.begin(), d.pairs.end()), d.pairs.end());
    if(drop_pair_25) d.pairs.erase(std::find(d.pairs.begin(), d.pairs.end(), std::array<std::size_t, 2>{{2, 5}}));
    d.pair_on_border.assign(d.pairs.size(), false);
    return d;
  };
  const std::vector<std::vector<std::size_t> > star = {{0, 1, 2, 5}};

  I::GD_dual d = dual_without({4, 5}, true);
  ASSERT_EQ(d.triangles.size(), 6u);
  EXPECT_EQ(I::gd_fill_holes(d, 6, star), 1u);
  EXPECT_EQ(d.filled_holes, 1u);
  ASSERT_EQ(d.triangles.size(), 8u);
  const I::GD_soup_topology t = I::gd_analyse_triangles(6, d.triangles);
  EXPECT_EQ(long(6) - long(t.edges.size()) + long(d.triangles.size()), 2);
  EXPECT_EQ(t.edges.size(), 12u);
  EXPECT_TRUE(t.border_loops.empty());
  EXPECT_EQ(t.number_of_components, 1u);
  for(std::size_t e = 0; e < t.edges.size(); ++e) {
    EXPECT_EQ(t.edge_incidences[e], 2u) << t.edges[e][0] << "-" << t.edges[e][1];
    EXPECT_TRUE(t.edge_manifold[e]) << "the fan is not oriented like its neighbours";
  }
  for(std::size_t v = 0; v < 6; ++v) EXPECT_TRUE(t.vertex_manifold[v] && t.ring_closed[v]) << v;
  // the new triangles use the hole's labels only
  for(std::size_t k = 6; k < 8; ++k)
    for(std::size_t l : d.triangles[k]) EXPECT_TRUE(l == 0 || l == 1 || l == 2 || l == 5);

  // not local: no closed star holds the four labels
  I::GD_dual far = dual_without({4, 5}, true);
  EXPECT_EQ(I::gd_fill_holes(far, 6, {{0, 1, 2, 3}}), 0u);
  EXPECT_EQ(far.triangles.size(), 6u);
  // a three-cycle is not this rule's
  I::GD_dual three = dual_without({4}, false);
  EXPECT_EQ(I::gd_fill_holes(three, 6, {{0, 1, 2, 3, 4, 5}}), 0u);
  // a cycle through a border pair is a border of the dual, not a hole
  I::GD_dual border = dual_without({4, 5}, true);
  border.pair_on_border[border.pair_index(0, 5)] = true;
  EXPECT_EQ(I::gd_fill_holes(border, 6, star), 0u);
}

// ------------------------------------------------------------------ exact edges

TEST(Geodesic_Delaunay, edge_lengths_and_polylines_are_geodesic)
{
  const Mesh& m = cached_mesh("knot1");
  const double diag = bbox_diagonal(m);
  DT dt(m);
  dt.set_samples(random_samples(m, 80, 23));
  dt.repair();
  const std::vector<DT::Edge> edges = dt.edges();
  const std::vector<double> lengths = dt.edge_lengths();
  ASSERT_EQ(lengths.size(), edges.size());
  std::vector<std::vector<Point> > lines;
  dt.edge_polylines(std::back_inserter(lines));
  ASSERT_EQ(lines.size(), edges.size());
  // an independent oracle: one exact run per first sample
  SMGD::Exact_geodesic_distances_3<Mesh> g(m);
  std::size_t checked = 0;
  for(std::size_t k = 0; k < edges.size(); ++k) {
    if(k == 0 || edges[k].first != edges[k - 1].first) { g.clear_sources(); g.add_source(dt.samples()[edges[k].first]); }
    const double d = g.distance(dt.samples()[edges[k].second]);
    EXPECT_NEAR(lengths[k], d, 1e-9 * d + 1e-12 * diag);
    EXPECT_GT(lengths[k], 0.);
    const std::vector<Point>& l = lines[k];
    ASSERT_GE(l.size(), 2u);
    double length = 0;
    for(std::size_t i = 1; i < l.size(); ++i) length += std::sqrt(CGAL::squared_distance(l[i - 1], l[i]));
    EXPECT_NEAR(length, d, 1e-9 * d + 1e-12 * diag) << "edge " << k;
    EXPECT_LT(std::sqrt(CGAL::squared_distance(l.front(), m.point(dt.samples()[edges[k].first]))), 1e-12 * diag);
    EXPECT_LT(std::sqrt(CGAL::squared_distance(l.back(), m.point(dt.samples()[edges[k].second]))), 1e-9 * diag);
    // no shorter than the straight segment
    EXPECT_GE(length, std::sqrt(CGAL::squared_distance(l.front(), l.back())) * (1 - 1e-12));
    ++checked;
  }
  EXPECT_GT(checked, 200u);
  // one edge at a time gives the same polyline
  std::vector<Point> one;
  dt.edge_polyline(7, std::back_inserter(one));
  ASSERT_EQ(one.size(), lines[7].size());
  for(std::size_t i = 0; i < one.size(); ++i) EXPECT_LT(std::sqrt(CGAL::squared_distance(one[i], lines[7][i])), 1e-12 * diag);
}

// ------------------------------------------------------------------ incremental relabelling

TEST(Geodesic_Voronoi, adding_samples_equals_relabelling_from_scratch)
{
  // (add_sample() is one incremental engine run on the current field: the old distances prune
  // the new source's windows; 300 samples on knot1 (genus 1), 290 of them added one by one,
  // exercise that pruning at every scale)
  struct Case { std::string name; std::size_t total, first; };
  for(const Case& c : {Case{"mech-holes-shark", 60, 20}, Case{"blobby_3cc", 60, 20}, Case{"knot1", 300, 10}}) {
    const std::string& name = c.name;
    const Mesh& m = cached_mesh(name);
    const double diag = bbox_diagonal(m);
    std::vector<vertex_descriptor> s = random_samples(m, c.total, 29);
    const std::vector<vertex_descriptor> first(s.begin(), s.begin() + std::ptrdiff_t(c.first));
    DT incremental(m), scratch(m);
    incremental.set_samples(first);
    incremental.add_samples(std::vector<vertex_descriptor>(s.begin() + std::ptrdiff_t(c.first), s.end()));
    scratch.set_samples(s);
    std::size_t differ = 0;
    for(vertex_descriptor v : vertices(m)) {
      const double a = incremental.distance(v), b = scratch.distance(v);
      EXPECT_NEAR(a, b, 1e-12 * diag) << name << " vertex " << v;
      if(incremental.label(v) != scratch.label(v)) ++differ;   // only at exact ties
    }
    EXPECT_LE(differ, 2u) << name;
    EXPECT_EQ(incremental.triangles().size(), scratch.triangles().size());
  }
}

TEST(Geodesic_Voronoi, moving_samples_equals_relabelling_from_scratch)
{
  // (move_samples() clears the cells of the moved samples and of the samples around them and
  // propagates those samples again on the rest of the field.  Rounds of moves to a free
  // neighbour vertex (the evolution's steps, few samples: the incremental path) and to random
  // vertices (far, across components too: large regions, and the fallback to a full run) are
  // checked against a labelling from scratch after every round.)
  struct Case { std::string name; std::size_t samples; };
  for(const Case& c : {Case{"mech-holes-shark", 120}, Case{"blobby_3cc", 90}, Case{"knot1", 300},
                       Case{"elephant", 200}}) {
    const Mesh& m = cached_mesh(c.name);
    const double diag = bbox_diagonal(m);
    std::vector<vertex_descriptor> s = random_samples(m, c.samples, 31);
    DT moving(m), scratch(m);
    moving.set_samples(s);
    CGAL::Random rnd(17);
    std::vector<char> held(num_vertices(m), 0);
    for(vertex_descriptor v : s) held[v] = 1;
    for(int round = 0; round < 8; ++round) {
      std::vector<std::pair<std::size_t, vertex_descriptor> > moves;
      const bool far = round % 4 == 3;
      const std::size_t count = far ? c.samples / 5 : std::max<std::size_t>(1, c.samples / 30);
      for(std::size_t k = 0; k < count; ++k) {
        const std::size_t i = std::size_t(rnd.get_int(0, int(s.size())));
        vertex_descriptor to;
        if(far) {
          to = vertex_descriptor(Mesh::size_type(rnd.get_int(0, int(num_vertices(m)))));
        } else {
          std::vector<vertex_descriptor> ring;
          for(vertex_descriptor w : CGAL::vertices_around_target(s[i], m)) ring.push_back(w);
          to = ring[std::size_t(rnd.get_int(0, int(ring.size())))];
        }
        if(held[to]) continue;
        held[s[i]] = 0;
        held[to] = 1;
        s[i] = to;
        moves.emplace_back(i, to);
      }
      moving.move_samples(moves);
      scratch.set_samples(s);
      ASSERT_EQ(moving.samples(), s);
      std::size_t differ = 0, unreachable = 0;
      for(vertex_descriptor v : vertices(m)) {
        const double a = CGAL::to_double(moving.distance(v)), b = CGAL::to_double(scratch.distance(v));
        if(std::isinf(b)) { ++unreachable; EXPECT_TRUE(std::isinf(a)) << c.name << " vertex " << v; continue; }
        EXPECT_NEAR(a, b, 1e-12 * diag) << c.name << " round " << round << " vertex " << v;
        if(moving.label(v) != scratch.label(v)) ++differ;   // only at exact ties
      }
      EXPECT_LE(differ, 2u) << c.name << " round " << round;
      EXPECT_EQ(moving.triangles().size(), scratch.triangles().size()) << c.name << " round " << round;
    }
  }
  // a component whose only sample leaves it is unreachable afterwards
  const Mesh& m = cached_mesh("blobby_3cc");
  std::vector<int> component(num_vertices(m), -1);
  int components = 0;
  for(vertex_descriptor root : vertices(m)) {
    if(component[root] >= 0) continue;
    std::vector<vertex_descriptor> stack{root};
    component[root] = components;
    while(!stack.empty()) {
      const vertex_descriptor v = stack.back();
      stack.pop_back();
      for(vertex_descriptor w : CGAL::vertices_around_target(v, m))
        if(component[w] < 0) { component[w] = components; stack.push_back(w); }
    }
    ++components;
  }
  ASSERT_EQ(components, 3);
  std::vector<vertex_descriptor> s;   // one sample in component 0, six in each other one
  std::vector<int> taken(3, 0);
  for(vertex_descriptor v : vertices(m)) {
    const int c = component[v];
    if(taken[c] < (c == 0 ? 1 : 6) && std::size_t(v) % 7 == 0) { s.push_back(v); ++taken[c]; }
  }
  ASSERT_EQ(s.size(), 13u);
  DT dt(m);
  dt.set_samples(s);
  std::size_t i0 = 0;
  while(component[s[i0]] != 0) ++i0;
  vertex_descriptor elsewhere = *vertices(m).begin();
  for(vertex_descriptor v : vertices(m))
    if(component[v] == 1 && std::find(s.begin(), s.end(), v) == s.end()) { elsewhere = v; break; }
  dt.move_samples(std::vector<std::pair<std::size_t, vertex_descriptor> >{{i0, elsewhere}});
  s[i0] = elsewhere;
  DT scratch(m);
  scratch.set_samples(s);
  for(vertex_descriptor v : vertices(m)) {
    if(component[v] == 0) {
      EXPECT_TRUE(std::isinf(CGAL::to_double(dt.distance(v))));
      EXPECT_EQ(dt.label(v), DT::no_sample());
    } else {
      EXPECT_NEAR(CGAL::to_double(dt.distance(v)), CGAL::to_double(scratch.distance(v)), 1e-12 * bbox_diagonal(m));
    }
  }
  EXPECT_THROW(dt.move_samples(std::vector<std::pair<std::size_t, vertex_descriptor> >{{s.size(), s[0]}}),
               std::invalid_argument);
}

// ------------------------------------------------------------------ the defect report

// A bow tie (two flat 20 x 20 grids sharing one corner, a valid halfedge structure): reported
// invalid, also after repair() (no dual of the samples can have the input's topology there),
// and still extracted as a polygon mesh; once the vertex is split, repair() makes it valid.
TEST(Geodesic_Delaunay, a_bow_tie_stays_invalid_until_split)
{
  const int n = 20;
  Mesh bow_tie;
  const vertex_descriptor corner = bow_tie.add_vertex(Point(0, 0, 0));
  for(int side : {1, -1}) {
    std::vector<vertex_descriptor> grid((n + 1) * (n + 1));
    for(int i = 0; i <= n; ++i)
      for(int j = 0; j <= n; ++j)
        grid[(n + 1) * i + j] = (i == 0 && j == 0) ? corner : bow_tie.add_vertex(Point(side * i, side * j, 0));
    auto at = [&](int i, int j) { return grid[(n + 1) * i + j]; };
    for(int i = 0; i < n; ++i)
      for(int j = 0; j < n; ++j) {
        ASSERT_NE(bow_tie.add_face(at(i, j), at(i + 1, j), at(i + 1, j + 1)), Mesh::null_face());
        ASSERT_NE(bow_tie.add_face(at(i, j), at(i + 1, j + 1), at(i, j + 1)), Mesh::null_face());
      }
  }
  ASSERT_TRUE(CGAL::is_valid_polygon_mesh(bow_tie));
  ASSERT_TRUE(CGAL::Polygon_mesh_processing::is_non_manifold_vertex(corner, bow_tie));
  const std::vector<vertex_descriptor> samples = random_samples(bow_tie, 60, 1);
  DT pinched(bow_tie);
  pinched.set_samples(samples);
  EXPECT_FALSE(pinched.is_valid());
  pinched.repair();
  EXPECT_FALSE(pinched.is_valid());
  Mesh out;
  pinched.extract(out);
  EXPECT_TRUE(CGAL::is_valid_polygon_mesh(out));
  EXPECT_GT(num_faces(out), 0u);

  Mesh split = bow_tie;
  CGAL::Polygon_mesh_processing::duplicate_non_manifold_vertices(split);
  ASSERT_EQ(num_vertices(split), num_vertices(bow_tie) + 1);
  DT two_grids(split);
  two_grids.set_samples(samples);   // (the same indices: splitting appends the new vertex)
  two_grids.repair();
  EXPECT_TRUE(two_grids.is_valid());
  ASSERT_EQ(two_grids.component_reports().size(), 2u);
  for(const auto& r : two_grids.component_reports()) EXPECT_TRUE(r.valid);
}

TEST(Geodesic_Delaunay, defects_are_reported)
{
  // one sample on a closed surface: the cell is the whole surface, not a disk
  const Mesh& knot = cached_mesh("knot1");
  DT one(knot);
  one.set_samples(std::vector<vertex_descriptor>(1, vertex_descriptor(0)));
  EXPECT_FALSE(one.is_valid());
  ASSERT_EQ(one.cell_defects().size(), 1u);
  EXPECT_EQ(one.cell_defects()[0].kind, DT::CELL_NOT_A_DISK);
  EXPECT_EQ(one.cell_defects()[0].value, 0);   // a torus
  EXPECT_TRUE(one.triangles().empty());
  EXPECT_FALSE(one.component_reports()[0].valid);

  // three samples on a torus: a triangulation of a torus needs at least 7 vertices
  DT three(knot);
  three.set_samples(random_samples(knot, 3, 3));
  EXPECT_FALSE(three.is_valid());
  EXPECT_FALSE(three.cell_defects().empty() && three.pair_defects().empty());
  const std::size_t added = three.repair();
  EXPECT_TRUE(three.is_valid());
  EXPECT_GE(three.number_of_samples(), 7u);
  EXPECT_EQ(three.number_of_samples(), 3 + added);

  // a repeated sample has an empty cell; a component without samples is reported
  const Mesh& blobby = cached_mesh("blobby_3cc");
  DT rep(blobby);
  std::vector<vertex_descriptor> s = random_samples(blobby, 50, 7);
  s.push_back(s.front());
  rep.set_samples(s);
  bool empty_found = false;
  for(const auto& d : rep.cell_defects()) empty_found = empty_found || (d.kind == DT::EMPTY_CELL && d.sample == 50);
  EXPECT_TRUE(empty_found);
  EXPECT_FALSE(rep.is_valid());

  DT partial(blobby);
  std::vector<std::size_t> fcc(num_faces(blobby));
  CGAL::Polygon_mesh_processing::connected_components(blobby, CGAL::make_property_map(fcc));
  const std::size_t c0 = fcc[std::size_t(face(halfedge(vertex_descriptor(0), blobby), blobby))];
  std::vector<vertex_descriptor> in_c0;
  for(vertex_descriptor v : random_samples(blobby, 300, 9)) {
    auto h = halfedge(v, blobby);
    if(is_border(h, blobby)) h = opposite(next(h, blobby), blobby);
    if(fcc[std::size_t(face(h, blobby))] == c0 && in_c0.size() < 60) in_c0.push_back(v);
  }
  partial.set_samples(in_c0);
  std::size_t without = 0;
  for(const auto& r : partial.component_reports()) if(r.samples == 0) { ++without; EXPECT_FALSE(r.valid); }
  EXPECT_EQ(without, 2u);
  EXPECT_EQ(partial.label(vertex_descriptor(0)) == DT::no_sample(), false);
  partial.repair();
  EXPECT_TRUE(partial.is_valid());
}

// ------------------------------------------------------------------ sampling

TEST(Geodesic_sampling, random_and_farthest_point)
{
  const Mesh& m = cached_mesh("elephant");
  const auto a = random_samples(m, 100, 1), b = random_samples(m, 100, 1), c = random_samples(m, 100, 2);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  EXPECT_EQ(std::set<vertex_descriptor>(a.begin(), a.end()).size(), 100u);

  std::vector<vertex_descriptor> f;
  SMGD::farthest_point_vertex_samples(m, 25, std::back_inserter(f), SMGD::parameters::random_seed(4u));
  ASSERT_EQ(f.size(), 25u);
  // each sample is a farthest vertex from the samples before it (exact distances)
  for(std::size_t k = 1; k < f.size(); k += 6) {
    std::vector<double> d(num_vertices(m));
    SMGD::exact_geodesic_distances(m, CGAL::make_property_map(d), std::vector<vertex_descriptor>(f.begin(), f.begin() + k));
    const double farthest = *std::max_element(d.begin(), d.end());
    EXPECT_NEAR(d[f[k]], farthest, 1e-12 * farthest) << "sample " << k;
  }
  // continuing from user samples
  std::vector<vertex_descriptor> more;
  SMGD::farthest_point_vertex_samples(m, std::vector<vertex_descriptor>(f.begin(), f.begin() + 10), 25,
                                      std::back_inserter(more));
  ASSERT_EQ(more.size(), 15u);
  EXPECT_EQ(more.front(), f[10]);
}

// ------------------------------------------------------------------ generic interfaces

TEST(Geodesic_Delaunay, free_function_and_Polyhedron)
{
  typedef CGAL::Polyhedron_3<K> Polyhedron;
  const Mesh& m = cached_mesh("mech-holes-shark");
  Polyhedron P;
  smgd_support::read_mesh("mech-holes-shark", P);
  const std::vector<vertex_descriptor> s = random_samples(m, 150, 31);
  // the same samples on the Polyhedron (vertices in file order)
  std::vector<Polyhedron::Vertex_handle> pv;
  for(auto v = P.vertices_begin(); v != P.vertices_end(); ++v) pv.push_back(v);
  std::vector<Polyhedron::Vertex_handle> ps;
  for(vertex_descriptor v : s) ps.push_back(pv[std::size_t(v)]);

  Mesh out_sm;
  std::vector<std::size_t> sites(num_vertices(m));
  std::map<vertex_descriptor, vertex_descriptor> vmap;
  const bool valid = SMGD::geodesic_Delaunay_triangulation(
    m, s, out_sm, SMGD::parameters::vertex_site_map(CGAL::make_property_map(sites)).number_of_iterations(100),
    CGAL::parameters::vertex_to_vertex_map(boost::make_assoc_property_map(vmap)));
  EXPECT_TRUE(valid);
  EXPECT_EQ(vmap.size(), num_vertices(out_sm));
  for(vertex_descriptor v : s) EXPECT_EQ(sites[v], std::size_t(std::find(s.begin(), s.end(), v) - s.begin()));

  Polyhedron out_p;
  const bool valid_p = SMGD::geodesic_Delaunay_triangulation(P, ps, out_p, CGAL::parameters::number_of_iterations(100));
  EXPECT_EQ(valid, valid_p);
  EXPECT_EQ(out_p.size_of_facets(), num_faces(out_sm));
  EXPECT_EQ(out_p.size_of_vertices(), num_vertices(out_sm));
  EXPECT_TRUE(out_p.is_valid());

  // a bad sample is refused
  DT dt(m);
  EXPECT_THROW(dt.add_sample(vertex_descriptor(Mesh::size_type(num_vertices(m) + 5))), std::invalid_argument);
}

} // namespace

namespace {

// Voronoi edges: complete (every cut mesh edge crossed, pieces ending only on face edges or in
// threes where three cells meet, no sub-triangle left out), and every point equidistant from its
// two samples (1e-9 relative, the tolerance of the SMSP comparison; the tracer locates points to
// rounding, its meeting points to 1e-13) with no sample nearer; checked with one single-source
// SMSP per sample, independent of our code.
TEST(Geodesic_Delaunay, voronoi_edge_points_are_equidistant)
{
  for(const char* name : {"knot1", "mech-holes-shark"}) {
    Mesh m;
    smgd_support::read_mesh(name, m);
    const CGAL::Bbox_3 bb = CGAL::Polygon_mesh_processing::bbox(m);
    const double diag = std::sqrt(CGAL::square(bb.xmax() - bb.xmin()) + CGAL::square(bb.ymax() - bb.ymin()) +
                                  CGAL::square(bb.zmax() - bb.zmin()));
    const std::vector<vertex_descriptor> s = random_samples(m, 25, 5);
    DT dt(m);
    dt.set_samples(s);
    std::vector<DT::Voronoi_edge_piece> pieces;
    dt.voronoi_edges(std::back_inserter(pieces));
    ASSERT_GT(pieces.size(), 25u) << name;
    // complete: every mesh edge between two cells is crossed by a piece (a point of a piece of
    // one of its faces lies on it), and in every face with three cells at its corners, three
    // pieces of the three pairs meet at one point (1e-9 in barycentric weights: the tolerance the
    // tracer chains with; distinct crossings are at least 1/64 of the face apart)
    auto same = [](const DT::Geodesic_distances::Face_location& a, const DT::Geodesic_distances::Face_location& b) {
      for(int k = 0; k < 3; ++k) if(std::abs(a.second[k] - b.second[k]) > 1e-9) return false;
      return true;
    };
    std::map<face_descriptor, std::vector<std::size_t> > by_face;
    for(std::size_t k = 0; k < pieces.size(); ++k) by_face[pieces[k].points.front().first].push_back(k);
    std::size_t cut_edges = 0, crossed = 0;
    for(auto e : edges(m)) {
      const auto h = halfedge(e, m);
      if(dt.label(source(h, m)) == dt.label(target(h, m))) continue;
      ++cut_edges;
      bool found = false;
      for(auto g : {h, opposite(h, m)}) {
        if(is_border(g, m) || found) continue;
        const face_descriptor f = face(g, m);
        // the corner of f opposite the edge
        int opp = 0;
        auto k = halfedge(f, m);
        for(int i = 0; i < 3; ++i, k = next(k, m))
          if(source(k, m) != source(g, m) && source(k, m) != target(g, m)) opp = i;
        for(std::size_t pk : by_face[f])
          for(const auto& loc : pieces[pk].points) found = found || loc.second[opp] == 0;
      }
      crossed += found;
    }
    // pieces end on the edges of their face or where three cells meet: an end inside the face
    // is the end of exactly three pieces, of three different pairs
    std::size_t inner_ends = 0, bad_ends = 0;
    for(const auto& entry : by_face) {
      const std::vector<std::size_t>& ps = entry.second;
      for(std::size_t i : ps)
        for(const auto& x : {pieces[i].points.front(), pieces[i].points.back()}) {
          if(x.second[0] == 0 || x.second[1] == 0 || x.second[2] == 0) continue;
          ++inner_ends;
          std::set<std::pair<std::size_t, std::size_t> > pairs;
          std::size_t ends = 0;
          for(std::size_t j : ps)
            for(const auto& y : {pieces[j].points.front(), pieces[j].points.back()})
              if(same(x, y)) { ++ends; pairs.insert(std::make_pair(pieces[j].first_sample, pieces[j].second_sample)); }
          if(ends != 3 || pairs.size() != 3) ++bad_ends;
        }
    }
    std::cout << name << ": " << pieces.size() << " Voronoi edge pieces; " << crossed << " of " << cut_edges
              << " cut mesh edges crossed; " << inner_ends / 3 << " three-cell points, " << bad_ends
              << " other inner ends; " << dt.number_of_unresolved_voronoi_regions() << " unresolved\n";
    EXPECT_GT(cut_edges, 300u) << name;
    EXPECT_EQ(crossed, cut_edges) << name;
    EXPECT_GT(inner_ends, 3 * 20u) << name;   // about two per sample
    EXPECT_EQ(bad_ends, 0u) << name;
    EXPECT_EQ(dt.number_of_unresolved_voronoi_regions(), 0u) << name;

    std::vector<std::unique_ptr<SMSP> > single;
    for(vertex_descriptor v : s) {
      single.emplace_back(new SMSP(m));
      single.back()->add_source_point(smsp_location(m, v));
      single.back()->build_sequence_tree();
    }
    std::size_t checked = 0, interior = 0;
    for(std::size_t k = 0; k < pieces.size(); k += 3) {   // a third of the pieces keeps the test short
      const DT::Voronoi_edge_piece& pc = pieces[k];
      ASSERT_NE(pc.first_sample, pc.second_sample);
      for(std::size_t i = 0; i < pc.points.size(); ++i) {
        const auto& loc = pc.points[i];
        const SMSP::Barycentric_coordinates w{{loc.second[0], loc.second[1], loc.second[2]}};
        const double da = single[pc.first_sample]->shortest_distance_to_source_points(loc.first, w).first;
        const double db = single[pc.second_sample]->shortest_distance_to_source_points(loc.first, w).first;
        EXPECT_NEAR(da, db, 1e-9 * da + 1e-12 * diag) << name << " piece " << k << " point " << i;
        for(std::size_t o = 0; o < s.size(); ++o)
          EXPECT_GE(single[o]->shortest_distance_to_source_points(loc.first, w).first, da - 1e-9 * da - 1e-12 * diag)
            << name << " piece " << k << " point " << i << ": sample " << o << " is nearer";
        ++checked;
        if(i > 0 && i + 1 < pc.points.size()) ++interior;
      }
    }
    EXPECT_GT(checked, 100u) << name;
    EXPECT_GT(interior, checked / 4) << name << ": few points inside the faces";
  }
}

} // namespace
