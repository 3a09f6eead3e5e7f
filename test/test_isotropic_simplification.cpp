// Copyright (c) 2026 The Surface_mesh_geodesic_Delaunay project contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Isotropic simplification by evolving the geodesic Delaunay triangulation: topology kept on
// real meshes (genus 0 and > 0, borders, several components), the paper's rule checked by brute
// force against CGAL's Surface_mesh_shortest_path, convergence, determinism and thread-count
// invariance, the visitor, bad input.

#include <smgd_support/data.h>
#include <smgd_support/geometry.h>
#include <smgd_support/smsp_sources.h>
#include <smgd_support/topology.h>

#include "mesh_quality.h"   // benchmark/: the shape figures of the benchmark tables

#include <CGAL/Surface_mesh_geodesic_Delaunay/isotropic_simplification.h>
#include <CGAL/Surface_mesh_geodesic_Delaunay/internal/Best_iterate.h>
#include <CGAL/Surface_mesh_geodesic_Delaunay/internal/Label_pair_counts.h>
#include <CGAL/Surface_mesh_geodesic_Delaunay/internal/Spatial_renumbering.h>
#include <CGAL/Surface_mesh_geodesic_Delaunay/Geodesic_Delaunay_triangulation_3.h>
#include <CGAL/Surface_mesh_geodesic_Delaunay/geodesic_sampling.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/distance.h>
#include <CGAL/Polygon_mesh_processing/manifoldness.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Polygon_mesh_processing/shape_predicates.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Random.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_shortest_path.h>
#include <CGAL/boost/graph/generators.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>
#include <CGAL/boost/graph/helpers.h>

#include <boost/property_map/function_property_map.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <numeric>
#include <random>
#include <set>
#include <string>
#include <vector>

namespace {

namespace SMGD = CGAL::Surface_mesh_geodesic_Delaunay;
namespace P = SMGD::parameters;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;
typedef Mesh::Vertex_index vertex_descriptor;
typedef SMGD::Geodesic_Delaunay_triangulation_3<Mesh> DT;
typedef CGAL::Surface_mesh_shortest_path<CGAL::Surface_mesh_shortest_path_traits<K, Mesh> > SMSP;

const Mesh& cached_mesh(const std::string& name)
{
  static std::map<std::string, Mesh> cache;
  auto it = cache.find(name);
  if(it == cache.end()) it = cache.emplace(name, smgd_support::load_mesh<Mesh>(name)).first;
  return it->second;
}

using smgd_support::component_topology;

// the distance from p to the nearest border edge of m
double distance_to_the_border(const Mesh& m, const Point& p)
{
  double nearest = std::numeric_limits<double>::infinity();
  for(auto h : halfedges(m))
    if(is_border(h, m))
      nearest = (std::min)(nearest, CGAL::squared_distance(p, K::Segment_3(m.point(source(h, m)), m.point(target(h, m)))));
  return std::sqrt(nearest);
}

// how far a point interpolated on an edge of m may be off it: 1e-12 of the diagonal plus the
// largest coordinate (the rounding of the interpolation grows with the coordinates)
double border_tolerance(const Mesh& m)
{
  double largest = 0;
  for(auto v : vertices(m))
    for(int d = 0; d < 3; ++d) largest = (std::max)(largest, std::abs(m.point(v)[d]));
  return 1e-12 * (smgd_bench::bounding_box_diagonal(m) + largest);
}

// the number of output border loops whose vertices do not go once round an input border loop
// in its order, at distinct places (each vertex placed by arc length at its nearest input
// border edge)
std::size_t border_loops_out_of_order(const Mesh& m, const Mesh& out)
{
  struct Place { std::size_t loop; double s; };
  std::vector<std::vector<Point> > loops;
  std::vector<std::vector<double> > arcs;
  std::set<Mesh::Halfedge_index> seen;
  for(auto h0 : halfedges(m)) {
    if(!is_border(h0, m) || seen.count(h0)) continue;
    loops.emplace_back();
    arcs.emplace_back(1, 0.);
    auto h = h0;
    do {
      seen.insert(h);
      loops.back().push_back(m.point(source(h, m)));
      arcs.back().push_back(arcs.back().back() + std::sqrt(CGAL::squared_distance(m.point(source(h, m)), m.point(target(h, m)))));
      h = next(h, m);
    } while(h != h0);
  }
  auto place_of = [&](const Point& p) {
    Place best{0, 0};
    double nearest = std::numeric_limits<double>::infinity();
    for(std::size_t l = 0; l < loops.size(); ++l)
      for(std::size_t i = 0; i < loops[l].size(); ++i) {
        const Point& a = loops[l][i];
        const Point& b = loops[l][(i + 1) % loops[l].size()];
        const double d = CGAL::squared_distance(p, K::Segment_3(a, b));
        if(d < nearest) {
          nearest = d;
          const double t = (std::max)(0., (std::min)(1., ((p - a) * (b - a)) / (b - a).squared_length()));
          best = Place{l, arcs[l][i] + t * (arcs[l][i + 1] - arcs[l][i])};
        }
      }
    return best;
  };
  std::size_t wrong = 0;
  std::set<Mesh::Halfedge_index> done;
  for(auto h0 : halfedges(out)) {
    if(!is_border(h0, out) || done.count(h0)) continue;
    std::vector<Place> cycle;
    auto h = h0;
    do { done.insert(h); cycle.push_back(place_of(out.point(source(h, out)))); h = next(h, out); } while(h != h0);
    const double length = arcs[cycle[0].loop].back();
    double turn = 0;
    bool ok = true;
    for(std::size_t i = 0; i < cycle.size(); ++i) {
      const Place& a = cycle[i];
      const Place& b = cycle[(i + 1) % cycle.size()];
      double gap = std::fmod(b.s - a.s, length);
      if(gap < 0) gap += length;
      ok = ok && a.loop == cycle[0].loop && gap > 0;
      turn += gap;
    }
    if(!ok || std::abs(turn - length) > 1e-9 * length) ++wrong;
  }
  return wrong;
}

struct Topology_case { std::string mesh; std::size_t vertices; };

class Simplified : public ::testing::TestWithParam<Topology_case> {};

// the output is a valid, consistently oriented 2-manifold triangle mesh with the input's
// Euler characteristic and border loops on every component, and the asked vertex count
TEST_P(Simplified, keeps_the_topology_and_the_vertex_count)
{
  const Topology_case c = GetParam();
  const Mesh& m = cached_mesh(c.mesh);
  Mesh out;
  std::map<vertex_descriptor, vertex_descriptor> to_input;
  const SMGD::Isotropic_simplification_result r = SMGD::isotropic_simplification(
    m, out, P::number_of_vertices(c.vertices).random_seed(3),
    CGAL::parameters::vertex_to_vertex_map(boost::make_assoc_property_map(to_input)));
  ASSERT_TRUE(r.valid);
  EXPECT_TRUE(CGAL::is_valid_polygon_mesh(out));
  EXPECT_TRUE(CGAL::is_triangle_mesh(out));
  EXPECT_EQ(num_vertices(out), c.vertices + r.samples_added_by_repair);
  EXPECT_LE(r.samples_added_by_repair, c.vertices / 5) << "repair should be the exception";
  EXPECT_EQ(r.self_intersecting, CGAL::Polygon_mesh_processing::does_self_intersect(out));
  EXPECT_EQ(component_topology(out), component_topology(m));
  for(auto v : vertices(out)) {
    const Point& p = out.point(v);
    EXPECT_TRUE(std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z()));
  }
  // border loops are kept by samples on the border: every output border vertex comes from an
  // input border vertex and lies on the input's border (it may slide along it: see
  // border_tolerance()), and each output border loop goes once round an input border loop in
  // its order.  Samples inserted by the repair are farthest vertices of failing cells, which
  // may lie off the border.
  if(r.samples_added_by_repair == 0) {
    EXPECT_EQ(border_loops_out_of_order(m, out), 0u);
  }
  for(auto h : halfedges(out)) {
    if(r.samples_added_by_repair > 0) break;
    if(!is_border(h, out)) continue;
    const vertex_descriptor v = target(h, out);
    ASSERT_TRUE(to_input.count(v));
    EXPECT_TRUE(CGAL::is_border(to_input[v], m));
    EXPECT_LE(distance_to_the_border(m, out.point(v)), border_tolerance(m));
  }
  // the history has one entry per iteration, and ends no worse than it started
  ASSERT_EQ(r.max_relative_deviation.size(), r.iterations + 1);
  ASSERT_EQ(r.moved_samples.size(), r.iterations);
  ASSERT_EQ(r.seconds_per_iteration.size(), r.iterations);
  EXPECT_GE(r.iterations, 1u);
  // the output iterate is better than the start, in the largest and the mean deviation, and it
  // is the iterate of smallest mean deviation among those whose largest deviation is within 5 %
  // of the run's smallest
  ASSERT_LE(r.output_iteration, r.iterations);
  EXPECT_GT(r.output_iteration, 0u);
  EXPECT_LT(r.max_relative_deviation[r.output_iteration], r.max_relative_deviation.front());
  EXPECT_LT(r.mean_relative_deviation[r.output_iteration], r.mean_relative_deviation.front());
  const double smallest_max = *std::min_element(r.max_relative_deviation.begin(), r.max_relative_deviation.end());
  EXPECT_LE(r.max_relative_deviation[r.output_iteration], 1.05 * smallest_max);
  for(std::size_t i = 0; i <= r.iterations; ++i) {
    if(!(r.max_relative_deviation[i] <= 1.05 * smallest_max)) continue;
    EXPECT_GE(r.mean_relative_deviation[i], r.mean_relative_deviation[r.output_iteration]) << "iterate " << i;
    if(r.mean_relative_deviation[i] == r.mean_relative_deviation[r.output_iteration]) {
      EXPECT_LE(i, r.output_iteration);
    }
  }
}

std::vector<Topology_case> topology_cases()
{
  // elephant: closed, Euler characteristic -4; knot1: a torus knot (genus 1); handle: genus 1;
  // elephant-with-holes (106 border loops: at least 3 samples each) and mech-holes-shark:
  // borders; blobby_3cc: three components
  return {{"elephant", 300}, {"knot1", 300}, {"handle", 150}, {"elephant-with-holes", 800},
          {"mech-holes-shark", 400}, {"blobby_3cc", 200}};
}

INSTANTIATE_TEST_SUITE_P(real_meshes, Simplified, ::testing::ValuesIn(topology_cases()),
                         [](const ::testing::TestParamInfo<Topology_case>& info) {
                           std::string s = info.param.mesh + "_" + std::to_string(info.param.vertices);
                           std::replace(s.begin(), s.end(), '-', '_');
                           return s;
                         });

// ------------------------------------------------------------------ the paper's rule


// One iteration of the paper's mode, redone by brute force: the Delaunay neighbours from our
// Delaunay structure, every candidate's distances to them from CGAL's SMSP (one full run per
// neighbour), the candidate of least standard deviation, moves applied in sample order without
// two samples on one vertex.  Where the best two candidates of a sample score within 1e-9
// (relative), either may win (the two oracles differ by ~1e-14).
TEST(Paper_rule, one_iteration_matches_a_brute_force_evaluation_with_SMSP)
{
  const Mesh& m = cached_mesh("elephant");
  std::vector<vertex_descriptor> start;
  SMGD::random_vertex_samples(m, 60, std::back_inserter(start), P::random_seed(5));

  DT dt(m);
  dt.set_samples(start);
  const std::size_t ns = start.size();
  std::vector<std::vector<std::size_t> > nbr(ns);
  for(const auto& e : dt.edges()) { nbr[e.first].push_back(e.second); nbr[e.second].push_back(e.first); }

  std::vector<std::vector<double> > dist(ns);   // SMSP distance field of every sample
  for(std::size_t j = 0; j < ns; ++j) {
    SMSP smsp(m);
    smsp.add_source_point(smgd_support::smsp_vertex_location<SMSP>(m, start[j]));
    smsp.build_sequence_tree();
    dist[j].resize(num_vertices(m));
    for(auto v : vertices(m)) dist[j][std::size_t(v)] = smsp.shortest_distance_to_source_points(v).first;
  }
  std::set<vertex_descriptor> held(start.begin(), start.end());
  std::vector<vertex_descriptor> proposal(ns);
  std::vector<bool> ambiguous(ns, false);
  for(std::size_t i = 0; i < ns; ++i) {
    std::vector<vertex_descriptor> cand(1, start[i]);
    for(auto w : CGAL::vertices_around_target(start[i], m)) if(!held.count(w)) cand.push_back(w);
    std::vector<std::pair<double, vertex_descriptor> > scored;
    for(std::size_t q = 0; q < cand.size(); ++q) {
      double mean = 0, var = 0;
      for(std::size_t j : nbr[i]) mean += dist[j][std::size_t(cand[q])];
      mean /= double(nbr[i].size());
      for(std::size_t j : nbr[i]) var += CGAL::square(dist[j][std::size_t(cand[q])] - mean);
      scored.emplace_back(var / double(nbr[i].size()), cand[q]);
    }
    const double current = scored.front().first;
    std::stable_sort(scored.begin() + 1, scored.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    proposal[i] = (scored.size() > 1 && scored[1].first < current) ? scored[1].second : start[i];
    const double best = std::min(current, scored.size() > 1 ? scored[1].first : current);
    for(std::size_t q = 0; q < scored.size(); ++q)
      if(scored[q].second != proposal[i] && std::abs(scored[q].first - best) <= 1e-9 * best) ambiguous[i] = true;
  }
  std::set<vertex_descriptor> marked(start.begin(), start.end());
  std::vector<vertex_descriptor> expected = start;
  for(std::size_t i = 0; i < ns; ++i)
    if(proposal[i] != start[i] && !marked.count(proposal[i])) { marked.insert(proposal[i]); expected[i] = proposal[i]; }

  Mesh out;
  std::map<vertex_descriptor, vertex_descriptor> to_input;
  const SMGD::Isotropic_simplification_result r = SMGD::isotropic_simplification(
    m, out,
    P::evolution_mode(P::initial_samples(start), SMGD::Evolution_mode::PAPER).number_of_iterations(std::size_t(1)),
    CGAL::parameters::vertex_to_vertex_map(boost::make_assoc_property_map(to_input)));
  ASSERT_EQ(r.iterations, 1u);
  // repair, if needed, adds samples after the iteration; the evolved ones are all there
  std::set<vertex_descriptor> got;
  for(const auto& p : to_input) got.insert(p.second);
  ASSERT_EQ(got.size(), ns + r.samples_added_by_repair);
  std::size_t moved = 0, checked = 0;
  for(std::size_t i = 0; i < ns; ++i) {
    moved += (expected[i] != start[i]);
    if(ambiguous[i]) continue;
    ++checked;
    EXPECT_TRUE(got.count(expected[i])) << "sample " << i << " should be at vertex " << expected[i];
  }
  EXPECT_EQ(r.moved_samples.front(), moved);
  EXPECT_GE(checked, ns - ns / 10);
  EXPECT_GT(moved, ns / 4) << "the check should see samples move";
  // the deviation before the move is the one of the initial triangulation, by SMSP
  double max_dev = 0;
  for(std::size_t i = 0; i < ns; ++i) {
    if(nbr[i].size() < 2) continue;
    double mean = 0, var = 0;
    for(std::size_t j : nbr[i]) mean += dist[j][std::size_t(start[i])];
    mean /= double(nbr[i].size());
    for(std::size_t j : nbr[i]) var += CGAL::square(dist[j][std::size_t(start[i])] - mean);
    max_dev = std::max(max_dev, std::sqrt(var / double(nbr[i].size())) / mean);
  }
  EXPECT_NEAR(r.max_relative_deviation.front(), max_dev, 1e-9 * max_dev);
}

// ------------------------------------------------------------------ the labelling from the runs

struct Labelling_check { bool certified; std::size_t radius_runs, label_differences; double largest_error; };

// one paper-rule step from `start`, then the labelling read from the candidates' runs, compared
// with the multi-source propagation's for the moved samples
Labelling_check labelling_after_one_step(const Mesh& m, const std::vector<vertex_descriptor>& start)
{
  namespace I = SMGD::internal;
  const std::size_t nv = num_vertices(m);
  DT dt(m);
  dt.set_samples(start);
  const I::Vertex_rings rings = I::build_vertex_rings(m, get(CGAL::vertex_index, m), nv, get(CGAL::vertex_point, m), K());
  I::Sample_evolution evolution(dt.geodesic_distances().engine().mesh(), rings, 2,
                                I::Geodesic_Delaunay_labelling_access::vertex_components(dt),
                                I::Geodesic_Delaunay_labelling_access::number_of_components(dt));
  std::vector<I::Index> samples;
  for(vertex_descriptor v : start) samples.push_back(I::Index(std::size_t(v)));
  std::vector<std::pair<std::size_t, std::size_t> > pairs;
  for(const auto& e : dt.edges()) pairs.emplace_back(std::min(e.first, e.second), std::max(e.first, e.second));
  const I::Evolution_rule rule;   // the paper's
  const I::Sample_evolution::Step step = evolution.evaluate(samples, pairs, rule);
  EXPECT_GT(evolution.apply(samples, step, false), 0u);
  evolution.prefetch(samples, pairs, rule, []() {});
  std::vector<double> distance;
  std::vector<std::size_t> label;
  Labelling_check c{evolution.label_from_runs(samples, distance, label, DT::no_sample()),
                    evolution.radius_runs_of_last_labelling(), 0, 0.};
  if(!c.certified) { EXPECT_TRUE(distance.empty()); return c; }
  std::vector<vertex_descriptor> moved;
  for(I::Index i : samples) moved.push_back(vertex_descriptor(Mesh::size_type(i)));
  DT reference(m);
  reference.set_samples(moved);
  EXPECT_EQ(distance.size(), nv);
  for(vertex_descriptor v : vertices(m)) {
    const std::size_t i = std::size_t(v);
    const double expected = CGAL::to_double(reference.distance(v));
    if(std::isinf(expected) || std::isinf(distance[i]))   // a component without samples: both unreached
      c.largest_error = (distance[i] == expected) ? c.largest_error : std::numeric_limits<double>::infinity();
    else
      c.largest_error = std::max(c.largest_error, std::abs(distance[i] - expected));
    c.label_differences += (label[i] != reference.label(v));
  }
  return c;
}

// After a move, the labelling read from the bounded candidate runs (Sample_evolution::
// label_from_runs()) is the one a multi-source propagation gives: the same nearest distances to
// 1e-12 of the bounding-box diagonal (the runs and the propagation order their arithmetic
// differently, so the last bits may differ), hence the same labels except where two samples are
// that close to equally near.  Evenly spread samples need few radius runs; a tight cluster of
// samples beside sparse ones has short runs that need them (here one, whose run happens to
// cover its cell already: the certificate is conservative); too many, and it declines.  A
// component without samples stays unreached, as after a propagation.
TEST(Labelling_from_runs, is_the_propagated_labelling_or_declines)
{
  const Mesh& m = cached_mesh("elephant");
  const double diagonal = smgd_bench::bounding_box_diagonal(m);
  {
    // nothing to read before any run
    DT dt(m);
    const SMGD::internal::Vertex_rings rings = SMGD::internal::build_vertex_rings(
      m, get(CGAL::vertex_index, m), num_vertices(m), get(CGAL::vertex_point, m), K());
    SMGD::internal::Sample_evolution evolution(
      dt.geodesic_distances().engine().mesh(), rings, 1,
      SMGD::internal::Geodesic_Delaunay_labelling_access::vertex_components(dt),
      SMGD::internal::Geodesic_Delaunay_labelling_access::number_of_components(dt));
    std::vector<double> d;
    std::vector<std::size_t> l;
    EXPECT_FALSE(evolution.label_from_runs({0, 1, 2}, d, l, DT::no_sample()));
  }
  std::vector<vertex_descriptor> even;
  SMGD::farthest_point_vertex_samples(m, std::vector<vertex_descriptor>(), 150, std::back_inserter(even), P::random_seed(3));
  const Labelling_check a = labelling_after_one_step(m, even);
  ASSERT_TRUE(a.certified) << a.radius_runs << " radius runs";
  EXPECT_LE(a.largest_error, 1e-12 * diagonal);
  EXPECT_LE(a.label_differences, num_vertices(m) / 1000);

  // sparse samples and, around one vertex, a cluster of samples: its runs stop early
  std::vector<vertex_descriptor> clustered;
  SMGD::farthest_point_vertex_samples(m, std::vector<vertex_descriptor>(), 40, std::back_inserter(clustered), P::random_seed(4));
  std::set<vertex_descriptor> taken(clustered.begin(), clustered.end());
  const vertex_descriptor centre = *std::next(vertices(m).begin(), 1000);
  if(taken.insert(centre).second) clustered.push_back(centre);
  for(auto w : CGAL::vertices_around_target(centre, m))
    if(taken.insert(w).second) clustered.push_back(w);
  const Labelling_check b = labelling_after_one_step(m, clustered);
  EXPECT_GT(b.radius_runs, 0u);
  if(b.certified) {
    EXPECT_LE(b.largest_error, 1e-12 * diagonal);
    EXPECT_LE(b.label_differences, num_vertices(m) / 1000);
  }
  // three components, samples on two of them: the third stays unlabelled
  {
    Mesh three = cached_mesh("blobby_3cc");
    std::vector<std::size_t> component(num_vertices(three));
    {
      auto fcc = three.add_property_map<Mesh::Face_index, std::size_t>("f:cc", 0).first;
      CGAL::Polygon_mesh_processing::connected_components(three, fcc);
      for(auto f : faces(three))
        for(auto v : CGAL::vertices_around_face(halfedge(f, three), three)) component[std::size_t(v)] = fcc[f];
      three.remove_property_map(fcc);
    }
    std::vector<vertex_descriptor> all, on_two;
    SMGD::farthest_point_vertex_samples(three, std::vector<vertex_descriptor>(), 90, std::back_inserter(all), P::random_seed(6));
    for(vertex_descriptor v : all) if(component[std::size_t(v)] != 0) on_two.push_back(v);
    ASSERT_LT(on_two.size(), all.size());
    const Labelling_check c = labelling_after_one_step(three, on_two);
    EXPECT_TRUE(c.certified);
    EXPECT_LE(c.largest_error, 1e-12 * smgd_bench::bounding_box_diagonal(three));
    EXPECT_LE(c.label_differences, num_vertices(three) / 1000);
  }
  std::printf("even: certified %d, %zu radius runs, largest error %.3g, %zu labels differ; clustered: certified %d, "
              "%zu radius runs, largest error %.3g, %zu labels differ\n", int(a.certified), a.radius_runs,
              a.largest_error, a.label_differences, int(b.certified), b.radius_runs, b.largest_error,
              b.label_differences);
}

// The Delaunay pairs of a labelling counted again only where labels changed
// (Label_pair_counts) equal those of a full pass over the edges, through a run of labellings
// like the evolution's: cells that grow at their borders, vertices left unlabelled, a change
// of most vertices (counted from scratch), and back.
TEST(Delaunay_pairs, counted_at_the_changed_vertices_equal_a_full_pass)
{
  for(const std::string& name : {std::string("elephant"), std::string("mech-holes-shark")}) {
    const Mesh& m = cached_mesh(name);
    const std::size_t nv = num_vertices(m);
    const SMGD::internal::Vertex_rings rings = SMGD::internal::build_vertex_rings(
      m, get(CGAL::vertex_index, m), nv, get(CGAL::vertex_point, m), K());
    std::vector<vertex_descriptor> samples;
    SMGD::farthest_point_vertex_samples(m, std::vector<vertex_descriptor>(), 200, std::back_inserter(samples), P::random_seed(5));
    DT dt(m);
    dt.set_samples(samples);
    std::vector<std::size_t> label = SMGD::internal::Geodesic_Delaunay_labelling_access::labels(dt);
    const std::size_t none = DT::no_sample();
    auto full_pass = [&]() {
      std::set<std::pair<std::size_t, std::size_t> > found;
      for(auto e : edges(m)) {
        std::size_t a = label[std::size_t(source(halfedge(e, m), m))], c = label[std::size_t(target(halfedge(e, m), m))];
        if(a == c || a == none || c == none) continue;
        found.emplace((std::min)(a, c), (std::max)(a, c));
      }
      return std::vector<std::pair<std::size_t, std::size_t> >(found.begin(), found.end());
    };
    SMGD::internal::Label_pair_counts counts;
    std::vector<std::pair<std::size_t, std::size_t> > pairs;
    CGAL::Random rnd(11);
    for(int round = 0; round < 12; ++round) {
      if(round == 6) {   // most vertices change: a count from scratch
        for(std::size_t v = 0; v < nv; ++v)
          if(rnd.get_int(0, 4) != 0) label[v] = std::size_t(rnd.get_int(0, int(samples.size())));
      } else if(round > 0) {
        // a vertex at a cell's border takes a neighbour's label; now and then one is unlabelled
        // (`none`) or labelled again
        for(int k = 0; k < int(nv) / 50; ++k) {
          const std::size_t v = std::size_t(rnd.get_int(0, int(nv)));
          const std::size_t r0 = rings.begin[v], r1 = rings.begin[v + 1];
          if(r0 == r1) continue;
          const std::size_t w = rings.ring[r0 + std::size_t(rnd.get_int(0, int(r1 - r0)))];
          label[v] = rnd.get_int(0, 20) == 0 ? none : label[w];
        }
      }
      counts.update(label, none, rings.begin, rings.ring, pairs);
      const auto expected = full_pass();
      ASSERT_EQ(pairs, expected) << name << ", labelling " << round;
      if(round == 0) { EXPECT_GT(pairs.size(), 400u) << name; }   // 200 cells: about 3 pairs each
    }
  }
}

// The bound behind the runs that wait (Sample_evolution::least_score()): the least score of a
// candidate with u distances unknown but at least r is at most the score of every completion.
// Random known values, u, r, target and the pull (0, the paper's; 1, the default; 0.5 and 2),
// against random completions and against every common value on a grid.
TEST(Deferred_runs, least_score_bounds_every_completion)
{
  typedef CGAL::Surface_mesh_geodesic_Delaunay::internal::Sample_evolution E;
  CGAL::Random rnd(11);
  auto score = [](const std::vector<double>& v, double target, double pull) {
    double mean = 0, var = 0;
    for(double x : v) mean += x;
    mean /= double(v.size());
    for(double x : v) var += (x - mean) * (x - mean);
    var /= double(v.size());
    return var + pull * (mean - target) * (mean - target);
  };
  std::size_t checked = 0;
  for(int trial = 0; trial < 400; ++trial) {
    const double pull = std::vector<double>{0., 0.5, 1., 2.}[std::size_t(trial % 4)];
    std::vector<double> known(std::size_t(rnd.get_int(0, 7)));
    for(double& x : known) x = rnd.get_double(0.5, 1.5);
    const std::size_t u = std::size_t(rnd.get_int(1, 4));
    if(known.size() + u < 2) continue;
    const double r = rnd.get_double(0.2, 2.0), target = rnd.get_double(0.5, 1.5);
    const double bound = E::least_score(known, u, r, target, pull);
    for(int c = 0; c < 200; ++c) {
      std::vector<double> v = known;
      for(std::size_t k = 0; k < u; ++k) v.push_back(r + (c % 2 ? rnd.get_double(0, 0.05) : rnd.get_double(0, 2)));
      EXPECT_LE(bound, score(v, target, pull)) << "trial " << trial;
      ++checked;
    }
    for(int g = 0; g <= 400; ++g) {
      std::vector<double> v = known;
      v.insert(v.end(), u, r + 0.005 * g);
      EXPECT_LE(bound, score(v, target, pull)) << "trial " << trial;
    }
  }
  EXPECT_GT(checked, 50000u);
}

// A sample's run that misses only some candidates of its neighbours waits (Sample_evolution::
// run_all()): a missed candidate is at least the run's radius away, which bounds its score from
// below, and the run is done only when that bound does not rule the candidate out.  The
// decisions must be the ones every run done afresh gives: over six steps of each rule (the
// default one: unmoved neighbours, cached runs; the paper's: no pull, all samples moving) on a
// real mesh, each step's proposals, gains and deviations against a Sample_evolution without
// cached runs.  Proposals equal; deviations to 1e-9 relative and gains to 1e-9 of the squared
// mean edge length, the scale of a score (two runs to different targets may round a distance
// differently in its last bits; nothing else differs).  With the default rule some runs must
// have waited and some must have been needed.
TEST(Deferred_runs, decide_as_runs_done_afresh)
{
  namespace I = SMGD::internal;
  const Mesh& m = cached_mesh("armadillo");
  const std::size_t nv = num_vertices(m);
  std::vector<vertex_descriptor> start;
  SMGD::farthest_point_vertex_samples(m, std::vector<vertex_descriptor>(), 300, std::back_inserter(start), P::random_seed(5));
  I::Vertex_rings rings = I::build_vertex_rings(m, get(CGAL::vertex_index, m), nv, get(CGAL::vertex_point, m), K());
  rings.point = I::vertex_points(m, get(CGAL::vertex_index, m), nv, get(CGAL::vertex_point, m));   // (for extend_run())
  for(bool paper : {false, true}) {
    DT dt(m);
    dt.set_samples(start);
    auto make_evolution = [&]() {
      return std::unique_ptr<I::Sample_evolution>(new I::Sample_evolution(
        dt.geodesic_distances().engine().mesh(), rings, 2, I::Geodesic_Delaunay_labelling_access::vertex_components(dt),
        I::Geodesic_Delaunay_labelling_access::number_of_components(dt)));
    };
    std::unique_ptr<I::Sample_evolution> evolution = make_evolution();
    I::Evolution_rule rule;   // the paper's
    if(!paper) {              // the default mode's
      rule.length_pull = 1;
      rule.independent_moves = true;
    }
    std::vector<I::Index> samples;
    for(vertex_descriptor v : start) samples.push_back(I::Index(std::size_t(v)));
    auto delaunay_pairs = [&]() {
      std::vector<std::pair<std::size_t, std::size_t> > pairs;
      for(const auto& e : dt.edges()) pairs.emplace_back(std::min(e.first, e.second), std::max(e.first, e.second));
      std::sort(pairs.begin(), pairs.end());
      return pairs;
    };
    std::vector<std::pair<std::size_t, std::size_t> > pairs = delaunay_pairs();
    std::size_t waited = 0, needed = 0, compared = 0, extended = 0;
    for(int iteration = 0; iteration < 6; ++iteration) {
      const I::Sample_evolution::Step step = evolution->evaluate(samples, pairs, rule);
      const I::Sample_evolution::Step fresh = make_evolution()->evaluate(samples, pairs, rule);
      waited += step.deferred_runs_left;
      needed += step.deferred_runs_done;
      extended += step.extended_runs;
      EXPECT_EQ(fresh.deferred_runs_left + fresh.deferred_runs_done, 0u);
      ASSERT_EQ(step.proposal.size(), fresh.proposal.size());
      const double score_scale = fresh.mean_edge_length * fresh.mean_edge_length;
      for(std::size_t i = 0; i < samples.size(); ++i) {
        EXPECT_EQ(step.proposal[i], fresh.proposal[i]) << (paper ? "paper" : "default") << " iteration " << iteration << ", sample " << i;
        EXPECT_NEAR(step.gain[i], fresh.gain[i], 1e-9 * score_scale);
        EXPECT_NEAR(step.relative_deviation[i], fresh.relative_deviation[i], 1e-9 * fresh.relative_deviation[i] + 1e-300);
        ++compared;
      }
      const std::vector<I::Index> before = samples;
      if(evolution->apply(samples, step, rule.independent_moves) == 0) break;
      evolution->prefetch(samples, pairs, rule, []() {});
      std::vector<std::pair<std::size_t, vertex_descriptor> > moves;
      for(std::size_t i = 0; i < samples.size(); ++i)
        if(samples[i] != before[i]) moves.emplace_back(i, vertex_descriptor(Mesh::size_type(samples[i])));
      dt.move_samples(moves);
      pairs = delaunay_pairs();
    }
    if(!paper) {
      EXPECT_GT(waited, 0u);
      EXPECT_GT(needed, 0u);
      EXPECT_GT(extended, 0u);   // (runs of unmoved samples to what they miss: extend_run())
    }
    std::printf("%s rule: %zu decisions compared; deferred runs: %zu left, %zu done; %zu extended runs\n",
                paper ? "paper" : "default", compared, waited, needed, extended);
  }
}

// ------------------------------------------------------------------ modes, determinism, threads

struct Output_points
{
  std::vector<Point> points;
  std::vector<std::size_t> faces;
  bool operator==(const Output_points& o) const { return points == o.points && faces == o.faces; }
};

Output_points snapshot(const Mesh& out)
{
  Output_points s;
  for(auto v : vertices(out)) s.points.push_back(out.point(v));
  for(auto f : faces(out))
    for(auto v : CGAL::vertices_around_face(halfedge(f, out), out)) s.faces.push_back(std::size_t(v));
  return s;
}

TEST(Determinism, same_seed_same_output_for_one_and_two_threads)
{
  const Mesh& m = cached_mesh("knot1");
  for(SMGD::Evolution_mode mode : {SMGD::Evolution_mode::PAPER, SMGD::Evolution_mode::IMPROVED}) {
    Mesh a, b, c;
    SMGD::isotropic_simplification(m, a, P::number_of_threads(P::evolution_mode(P::number_of_vertices(250), mode), 1u));
    SMGD::isotropic_simplification(m, b, P::number_of_threads(P::evolution_mode(P::number_of_vertices(250), mode), 2u));
    SMGD::isotropic_simplification(m, c, P::number_of_threads(P::evolution_mode(P::number_of_vertices(250), mode), 2u));
    EXPECT_TRUE(snapshot(a) == snapshot(b)) << "1 and 2 threads differ";
    EXPECT_TRUE(snapshot(b) == snapshot(c)) << "two runs differ";
    Mesh d;
    SMGD::isotropic_simplification(m, d, P::evolution_mode(P::number_of_vertices(250), mode).random_seed(99));
    EXPECT_FALSE(snapshot(a) == snapshot(d)) << "another seed should give another output";
  }
}

// the deviation goes down over a run
TEST(Convergence, the_improved_mode_lowers_the_deviation_more_than_the_paper)
{
  const Mesh& m = cached_mesh("elephant");
  Mesh out;
  const auto paper = SMGD::isotropic_simplification(
    m, out, P::evolution_mode(P::number_of_vertices(400), SMGD::Evolution_mode::PAPER).number_of_iterations(std::size_t(12)));
  const auto improved = SMGD::isotropic_simplification(
    m, out, P::evolution_mode(P::number_of_vertices(400), SMGD::Evolution_mode::IMPROVED).number_of_iterations(std::size_t(12)));
  // from the farthest-point start, both lower the mean deviation; the improved mode also the
  // largest (the paper's Jacobi moves make it oscillate)
  for(const auto* r : {&paper, &improved}) {
    ASSERT_GE(r->max_relative_deviation.size(), 2u);
    EXPECT_LT(r->mean_relative_deviation.back(), 0.95 * r->mean_relative_deviation.front());
  }
  EXPECT_LT(improved.max_relative_deviation[improved.output_iteration], improved.max_relative_deviation.front());
  EXPECT_EQ(paper.output_iteration, paper.iterations);
  EXPECT_LT(improved.mean_relative_deviation.back(), paper.mean_relative_deviation.back() * 1.05);
  // independent moves: fewer samples move per iteration, and the moves die out
  EXPECT_LT(improved.moved_samples.back(), paper.moved_samples.back());
}

// ------------------------------------------------------------------ interface

struct Stop_after
{
  std::size_t calls = 0, stop_at = 2;
  std::vector<std::size_t> seen;
  bool iteration_done(const SMGD::Isotropic_simplification_result& r)
  {
    ++calls;
    seen.push_back(r.iterations);
    return r.iterations < stop_at;
  }
};

// the output iterate of the improved mode, on the deviations of bunny00 -> 5,000 (CLI seed 0),
// where the largest deviation never went below the start's while the mean fell by 16 %
TEST(Best_iterate, smallest_mean_within_five_percent_of_the_smallest_largest_deviation)
{
  using SMGD::internal::Best_iterate;
  const double max_dev[] = {0.4295, 0.4532, 0.4732, 0.4631, 0.4631, 0.4631, 0.4339, 0.4339, 0.4521, 0.4339, 0.4339};
  const double mean_dev[] = {0.1881, 0.1769, 0.1694, 0.1649, 0.1623, 0.1608, 0.1600, 0.1590, 0.1585, 0.1582, 0.1581};
  Best_iterate bunny(1.05);
  for(std::size_t i = 0; i < 11; ++i) bunny.offer(i, max_dev[i], mean_dev[i], {SMGD::internal::Index(i)});
  EXPECT_EQ(bunny.chosen().iteration, 10u);
  EXPECT_EQ(bunny.chosen().samples, std::vector<SMGD::internal::Index>{10});
  Best_iterate strict(1.);  // band 1: the smallest largest deviation, the later on ties
  for(std::size_t i = 0; i < 11; ++i) strict.offer(i, max_dev[i], mean_dev[i], {});
  EXPECT_EQ(strict.chosen().iteration, 0u);

  // a low mean with a largest deviation out of the band is not taken; equal deviations: the later
  Best_iterate b(1.05);
  b.offer(0, 0.30, 0.20, {});
  b.offer(1, 0.50, 0.10, {});
  b.offer(2, 0.31, 0.15, {});
  EXPECT_EQ(b.chosen().iteration, 2u);
  b.offer(3, 0.31, 0.15, {});
  EXPECT_EQ(b.chosen().iteration, 3u);
  b.offer(4, 0.20, 0.19, {});  // the band shrinks to 0.21: only iterate 4 is in it
  EXPECT_EQ(b.chosen().iteration, 4u);
  b.offer(5, std::numeric_limits<double>::quiet_NaN(), 0.01, {});  // NaN is never better
  EXPECT_EQ(b.chosen().iteration, 4u);
  EXPECT_THROW(Best_iterate(1.05).chosen(), std::logic_error);
}

TEST(Interface, the_visitor_sees_every_iteration_and_can_stop)
{
  const Mesh& m = cached_mesh("elephant");
  Mesh out;
  Stop_after v;
  const auto r = SMGD::isotropic_simplification(m, out, P::number_of_vertices(200).visitor(std::ref(v)));
  EXPECT_EQ(v.seen, (std::vector<std::size_t>{0, 1, 2}));
  EXPECT_TRUE(r.cancelled);
  EXPECT_EQ(r.iterations, 2u);
  EXPECT_TRUE(r.valid);
  EXPECT_GE(num_vertices(out), 200u);
}

// the same file read as a Polyhedron_3 (same vertex order) gives the same samples and output
TEST(Interface, polyhedron_input_gives_the_surface_mesh_output)
{
  typedef CGAL::Polyhedron_3<K> Polyhedron;
  const Mesh& m = cached_mesh("handle");
  const Polyhedron poly = smgd_support::load_mesh<Polyhedron>("handle");
  auto sorted_points = [](const Mesh& out) {
    std::vector<Point> p;
    for(auto v : vertices(out)) p.push_back(out.point(v));
    std::sort(p.begin(), p.end());
    return p;
  };
  for(std::size_t relax : {std::size_t(0), std::size_t(3)}) {
    Mesh a, b;
    const auto ra = SMGD::isotropic_simplification(m, a, P::number_of_vertices(100).number_of_relaxation_steps(relax));
    const auto rb = SMGD::isotropic_simplification(poly, b, P::number_of_vertices(100).number_of_relaxation_steps(relax));
    EXPECT_EQ(ra.iterations, rb.iterations);
    EXPECT_EQ(ra.moved_samples, rb.moved_samples);
    EXPECT_EQ(num_faces(a), num_faces(b));
    EXPECT_TRUE(sorted_points(a) == sorted_points(b)) << relax << " relaxation steps";
  }
  // and a Polyhedron_3 output (the output optimisation and the fit to the input on another
  // mutable face graph) gives the same points
  Mesh a;
  Polyhedron c;
  SMGD::isotropic_simplification(m, a, P::number_of_vertices(100));
  const auto rc = SMGD::isotropic_simplification(m, c, P::number_of_vertices(100));
  EXPECT_GT(rc.fitted_vertices, 0u);
  std::vector<Point> pc;
  for(auto v : vertices(c)) pc.push_back(v->point());
  std::sort(pc.begin(), pc.end());
  EXPECT_TRUE(sorted_points(a) == pc);
}

TEST(Interface, bad_input_is_refused_with_a_message)
{
  const Mesh& m = cached_mesh("handle");
  Mesh out;
  auto message_of = [&](const std::function<void()>& f) {
    try { f(); } catch(const std::invalid_argument& e) { return std::string(e.what()); }
    return std::string("no exception");
  };
  EXPECT_NE(message_of([&] { SMGD::isotropic_simplification(m, out, P::number_of_vertices(0)); })
              .find("number of vertices"), std::string::npos);
  EXPECT_NE(message_of([&] { SMGD::isotropic_simplification(m, out, P::number_of_vertices(num_vertices(m) + 1)); })
              .find("number of vertices"), std::string::npos);
  EXPECT_NE(message_of([&] { SMGD::isotropic_simplification(m, out, P::tolerance(P::number_of_vertices(50), -1.)); })
              .find("tolerance"), std::string::npos);
  const std::vector<vertex_descriptor> none;
  EXPECT_NE(message_of([&] { SMGD::isotropic_simplification(m, out, P::initial_samples(none)); })
              .find("empty"), std::string::npos);
  Mesh quad;
  auto v0 = quad.add_vertex(Point(0, 0, 0)), v1 = quad.add_vertex(Point(1, 0, 0));
  auto v2 = quad.add_vertex(Point(1, 1, 0)), v3 = quad.add_vertex(Point(0, 1, 0));
  quad.add_face(v0, v1, v2, v3);
  EXPECT_NE(message_of([&] { SMGD::isotropic_simplification(quad, out, P::number_of_vertices(2)); })
              .find("triangle"), std::string::npos);
  Mesh empty;
  EXPECT_NE(message_of([&] { SMGD::isotropic_simplification(empty, out); }).find("no face"), std::string::npos);
  // a halfedge structure broken by hand (as CGAL 5.5's triangulate_faces() can leave one)
  Mesh broken;
  CGAL::make_tetrahedron(Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0), Point(0, 0, 1), broken);
  const auto h = *halfedges(broken).begin();
  broken.set_next(h, broken.next(broken.next(h)));
  EXPECT_FALSE(CGAL::is_valid_polygon_mesh(broken));
  EXPECT_NE(message_of([&] { SMGD::isotropic_simplification(broken, out, P::number_of_vertices(4)); })
              .find("not a valid polygon mesh"), std::string::npos);
  // a bow tie: two flat 4 x 4 grids sharing one corner (valid as a halfedge structure, but no
  // 2-manifold output has its topology)
  Mesh bow_tie;
  std::vector<vertex_descriptor> shared_corner(1, bow_tie.add_vertex(Point(0, 0, 0)));
  for(int side : {1, -1}) {
    std::vector<vertex_descriptor> grid(25);
    for(int i = 0; i < 5; ++i)
      for(int j = 0; j < 5; ++j)
        grid[5 * i + j] = (i == 0 && j == 0) ? shared_corner[0] : bow_tie.add_vertex(Point(side * i, side * j, 0));
    for(int i = 0; i < 4; ++i)
      for(int j = 0; j < 4; ++j) {
        ASSERT_NE(bow_tie.add_face(grid[5 * i + j], grid[5 * (i + 1) + j], grid[5 * (i + 1) + j + 1]), Mesh::null_face());
        ASSERT_NE(bow_tie.add_face(grid[5 * i + j], grid[5 * (i + 1) + j + 1], grid[5 * i + j + 1]), Mesh::null_face());
      }
  }
  ASSERT_TRUE(CGAL::is_valid_polygon_mesh(bow_tie));
  ASSERT_TRUE(CGAL::Polygon_mesh_processing::is_non_manifold_vertex(shared_corner[0], bow_tie));
  EXPECT_NE(message_of([&] { SMGD::isotropic_simplification(bow_tie, out, P::number_of_vertices(10)); })
              .find("non-manifold vertex"), std::string::npos);
  // split, it is two grids, and simplified
  CGAL::Polygon_mesh_processing::duplicate_non_manifold_vertices(bow_tie);
  const SMGD::Isotropic_simplification_result split = SMGD::isotropic_simplification(bow_tie, out, P::number_of_vertices(16));
  EXPECT_TRUE(split.valid);
  EXPECT_TRUE(CGAL::is_valid_polygon_mesh(out));
}

// the output optimisation (flips and relaxation) keeps the topology and improves the shapes
TEST(Output_optimisation, raises_the_worst_and_mean_triangle_quality)
{
  const Mesh& m = cached_mesh("elephant");
  Mesh raw, optimised;
  SMGD::isotropic_simplification(m, raw, P::number_of_vertices(400).number_of_relaxation_steps(std::size_t(0)));
  const auto r = SMGD::isotropic_simplification(m, optimised, P::number_of_vertices(400));
  EXPECT_GT(r.flips, 0u);
  EXPECT_EQ(num_vertices(raw), num_vertices(optimised));
  EXPECT_EQ(component_topology(optimised), component_topology(m));
  EXPECT_TRUE(CGAL::is_valid_polygon_mesh(optimised));
  const smgd_bench::Mesh_quality q0 = smgd_bench::shape_quality(raw), q1 = smgd_bench::shape_quality(optimised);
  EXPECT_GT(q1.q_avg, q0.q_avg);
  EXPECT_GT(q1.q_min, q0.q_min);
}

// the treatment of the worst triangles (angle flips, then the vertices of the triangles short
// of Q 0.6 or 30 degrees moved on the input) and the last sweep, after the rounds of flips and
// relaxation: measured on elephant -> 400, the rounds alone leave a smallest angle of 14.6
// degrees (Qmin 0.35; this test fails so with the three steps switched off), the library's
// output has 32.0 degrees (Qmin 0.64); without the fit to the input its vertices stay on the
// input, the output does not self-intersect
TEST(Output_optimisation, the_worst_triangles_reach_30_degrees_on_the_input)
{
  const Mesh& m = cached_mesh("elephant");
  // the rounds of flips and relaxation alone, as the library runs them
  Mesh rounds_only;
  SMGD::isotropic_simplification(m, rounds_only, P::number_of_vertices(400).number_of_relaxation_steps(std::size_t(0)));
  {
    SMGD::internal::Projected_relaxation<Mesh, decltype(get(CGAL::vertex_point, m)), K> relaxation(m, get(CGAL::vertex_point, m));
    auto vpm = get(CGAL::vertex_point, rounds_only);
    for(int k = 0; k < 3; ++k) {
      SMGD::internal::valence_flips(rounds_only, vpm, 10, K(), [&relaxation](const Point& p) {
        return relaxation.squared_distance_to_input(p);
      });
      relaxation.step(rounds_only, vpm);
    }
  }
  Mesh out;
  SMGD::isotropic_simplification(m, out, P::fit_to_input(P::number_of_vertices(400), false));
  const smgd_bench::Mesh_quality before = smgd_bench::shape_quality(rounds_only), after = smgd_bench::shape_quality(out);
  EXPECT_LT(before.min_angle_degrees, 20.);
  EXPECT_GE(after.min_angle_degrees, 30.);
  EXPECT_GE(after.q_min, 0.6);
  EXPECT_EQ(num_vertices(out), num_vertices(rounds_only));
  EXPECT_EQ(component_topology(out), component_topology(m));
  EXPECT_FALSE(CGAL::Polygon_mesh_processing::does_self_intersect(out));
  // every output vertex is a point of the input (moves are projected onto it)
  const double diagonal2 = CGAL::square(smgd_support::bbox_diagonal(m));
  SMGD::internal::Projected_relaxation<Mesh, decltype(get(CGAL::vertex_point, m)), K> input(m, get(CGAL::vertex_point, m));
  for(auto v : vertices(out)) EXPECT_LT(input.squared_distance_to_input(out.point(v)), 1e-16 * diagonal2);
}

// the sweep for the mean shape (uniform tangential relaxation within a fidelity guard, then onto
// the input) raises the mean triangle quality of the raw output and leaves every vertex on the
// input; with the default guard of 0.05 mean edges the vertices drift less far than with none (a huge
// one; CGAL halves a refused move, so about as many vertices move)
TEST(Output_optimisation, the_umbrella_sweep_raises_the_mean_shape_on_the_input)
{
  const Mesh& m = cached_mesh("elephant");
  Mesh raw;
  SMGD::isotropic_simplification(m, raw, P::number_of_vertices(400).number_of_relaxation_steps(std::size_t(0)));
  SMGD::internal::Projected_relaxation<Mesh, decltype(get(CGAL::vertex_point, m)), K> input(m, get(CGAL::vertex_point, m));
  Mesh guarded = raw, unguarded = raw;
  const std::size_t moved = input.umbrella_relaxation(guarded, get(CGAL::vertex_point, guarded), 10, 0.05);
  const std::size_t moved_unguarded = input.umbrella_relaxation(unguarded, get(CGAL::vertex_point, unguarded), 10, 1e9);
  EXPECT_GT(moved, 0u);
  EXPECT_GT(moved_unguarded, 0u);
  EXPECT_TRUE(CGAL::is_valid_polygon_mesh(guarded));
  EXPECT_EQ(component_topology(guarded), component_topology(m));
  const smgd_bench::Mesh_quality q0 = smgd_bench::shape_quality(raw), q1 = smgd_bench::shape_quality(guarded);
  EXPECT_GT(q1.q_avg, q0.q_avg + 0.005);
  const double diagonal2 = CGAL::square(smgd_support::bbox_diagonal(m));
  for(auto v : vertices(guarded)) EXPECT_LT(input.squared_distance_to_input(guarded.point(v)), 1e-16 * diagonal2);
  // the farthest output vertex from its place in the raw output (a point of the input), as a
  // bound of how far the guard lets the shape drift: smaller with the guard
  auto largest_shift = [&](const Mesh& out) {
    double largest = 0;
    for(auto v : vertices(out)) largest = (std::max)(largest, CGAL::to_double(CGAL::squared_distance(out.point(v), raw.point(v))));
    return largest;
  };
  EXPECT_LT(largest_shift(guarded), largest_shift(unguarded));
}

// an output of an input with borders: the input's topology, its border loops in their order, no
// self-intersection, and a worst triangle of at least `min_angle` degrees and Q `min_q`
void expect_sound_border_output(const Mesh& m, const Mesh& out, double min_angle, double min_q)
{
  EXPECT_EQ(component_topology(out), component_topology(m));
  const smgd_bench::Mesh_quality q = smgd_bench::shape_quality(out);
  EXPECT_GE(q.min_angle_degrees, min_angle);
  EXPECT_GE(q.q_min, min_q);
  EXPECT_EQ(border_loops_out_of_order(m, out), 0u);
  EXPECT_FALSE(CGAL::Polygon_mesh_processing::does_self_intersect(out));
}

// the output's border vertices slide along the input's border loops for the triangles against
// the border: measured on mech-holes-shark -> 400, with them held on the input border
// vertices (before the slides) the smallest angle was 18.5 degrees and Qmin 0.359, with the
// slides 29.3 degrees and 0.511; the border vertices stay on the input's border, in its order,
// the border loops stay, and the output does not intersect itself
TEST(Output_optimisation, border_vertices_slide_along_the_input_border)
{
  const Mesh& m = cached_mesh("mech-holes-shark");
  Mesh out;
  const SMGD::Isotropic_simplification_result r = SMGD::isotropic_simplification(m, out, P::number_of_vertices(400));
  ASSERT_TRUE(r.valid);
  EXPECT_GT(r.border_slides, 0u);
  expect_sound_border_output(m, out, 25., 0.45);
  std::size_t off_their_input_vertex = 0;
  for(auto v : vertices(out)) {
    if(!CGAL::is_border(v, out)) continue;
    EXPECT_LE(distance_to_the_border(m, out.point(v)), border_tolerance(m));
    bool at_a_vertex = false;
    for(auto w : vertices(m)) at_a_vertex = at_a_vertex || m.point(w) == out.point(v);
    if(!at_a_vertex) ++off_their_input_vertex;
  }
  EXPECT_GT(off_their_input_vertex, 0u);
}

// The needle pass after the worst-triangle passes (angle flips of edges of triangles under 15
// degrees, with a 5 % fidelity guard, then those passes again): measured on mech-holes-shark ->
// 300, without it a needle at a hole was left (smallest angle 13.4 degrees, Qmin 0.261), with it
// 30.5 degrees and Qmin 0.608, the Hausdorff distance the same (2.346 % of the diagonal).
TEST(Output_optimisation, the_needle_pass_opens_the_needles_left_at_holes)
{
  const Mesh& m = cached_mesh("mech-holes-shark");
  Mesh out;
  const SMGD::Isotropic_simplification_result r = SMGD::isotropic_simplification(m, out, P::number_of_vertices(300));
  ASSERT_TRUE(r.valid);
  expect_sound_border_output(m, out, 25., 0.5);
}

// Border_tracks::border_error() sees both ways: an output of two triangles (b, v, w), (v, a, w)
// in the plane z = 0 on an input loop v, q, b, w, a whose point q between v and b lies inside
// the triangle (b, v, w).  The input's border points are all on the output (0 that way), but the
// border edge vb passes over the bay v-q-b: its midpoint (1, 0) is 1/sqrt(5) from the loop there
// (the largest of the seven points sampled on the edge; the edge va runs along the loop).
TEST(Output_optimisation, the_border_error_measures_border_edges_across_a_bay)
{
  Mesh out;
  const vertex_descriptor b = out.add_vertex(Point(0, 0, 0)), v = out.add_vertex(Point(2, 0, 0)),
                          a = out.add_vertex(Point(4, 0, 0)), w = out.add_vertex(Point(2, 2, 0));
  ASSERT_NE(out.add_face(b, v, w), Mesh::null_face());
  ASSERT_NE(out.add_face(v, a, w), Mesh::null_face());
  SMGD::internal::Border_tracks<K, Mesh> tracks;
  // the output's border runs v -> b -> w -> a (border halfedges' order), and so does the loop
  tracks.add_loop({Point(2, 0, 0), Point(1, 0.5, 0), Point(0, 0, 0), Point(2, 2, 0), Point(4, 0, 0)});
  tracks.attach(v, 0, 0);
  tracks.attach(b, 0, 2);
  tracks.attach(w, 0, 3);
  tracks.attach(a, 0, 4);
  tracks.finish(out);
  double back = 0, forward = 0;
  ASSERT_TRUE(tracks.range(v, back, forward));
  EXPECT_NEAR(tracks.border_error(out, out.points(), v, out.point(v)), 1 / std::sqrt(5.), 1e-12);
  // a's border edges, va and aw, both run along the loop
  EXPECT_NEAR(tracks.border_error(out, out.points(), a, out.point(a)), 0., 1e-12);
}

// internal::closest_point_in_triangle() against CGAL's point-triangle distance, on random points
// around random triangles (some nearly degenerate): the same squared distance up to 1e-12
// relative, weights in [0, 1] summing to 1
TEST(Output_optimisation, closest_point_in_a_triangle_matches_CGAL)
{
  CGAL::Random rnd(7);
  auto coordinate = [&](double s) { return rnd.get_double(-s, s); };
  for(int t = 0; t < 2000; ++t) {
    double a[3], b[3], c[3], p[3], w[3];
    const double thin = (t % 4 == 0) ? 1e-6 : 1.;
    for(int k = 0; k < 3; ++k) { a[k] = coordinate(1); b[k] = coordinate(1); p[k] = coordinate(3); }
    for(int k = 0; k < 3; ++k) c[k] = 0.5 * (a[k] + b[k]) + thin * coordinate(1);
    const double d = SMGD::internal::closest_point_in_triangle(p, a, b, c, w);
    const K::Triangle_3 tri(Point(a[0], a[1], a[2]), Point(b[0], b[1], b[2]), Point(c[0], c[1], c[2]));
    const double expected = CGAL::squared_distance(Point(p[0], p[1], p[2]), tri);
    ASSERT_NEAR(d, expected, 1e-12 * (std::max)(1., expected)) << "triangle " << t;
    for(int k = 0; k < 3; ++k) { EXPECT_GE(w[k], 0.); EXPECT_LE(w[k], 1.); }
    EXPECT_NEAR(w[0] + w[1] + w[2], 1., 1e-12);
  }
}

// The fit to the input (last step of the output optimisation: the moves along the normals, then
// the local moves that lower the largest distances) keeps the faces: the same faces as without
// it, most vertices off the input, no self-intersection, the shape targets kept, and the output
// closer to the input.  Measured on bunny00 -> 2,000 (seed 1): symmetric Hausdorff distance
// 0.92 % of the diagonal without the fit, 0.665 % with the normal moves only, 0.37 % with the
// peaks lowered; asserted: below 0.5 times the unfitted one (the normal moves alone fail it).
TEST(Output_optimisation, the_fit_to_the_input_lowers_the_Hausdorff_distance)
{
  const Mesh& m = cached_mesh("bunny00");
  Mesh on, fitted;
  const auto r_on = SMGD::isotropic_simplification(m, on, P::fit_to_input(P::number_of_vertices(2000).random_seed(1u), false));
  const auto r = SMGD::isotropic_simplification(m, fitted, P::number_of_vertices(2000).random_seed(1u));
  EXPECT_EQ(r_on.fitted_vertices, 0u);
  EXPECT_GT(r.fitted_vertices, 1000u);
  ASSERT_EQ(num_vertices(on), num_vertices(fitted));
  ASSERT_EQ(num_faces(on), num_faces(fitted));
  for(auto f : faces(on)) {
    std::vector<std::size_t> a, b;
    for(auto v : CGAL::vertices_around_face(halfedge(f, on), on)) a.push_back(std::size_t(v));
    for(auto v : CGAL::vertices_around_face(halfedge(f, fitted), fitted)) b.push_back(std::size_t(v));
    ASSERT_EQ(a, b) << "face " << std::size_t(f);
  }
  std::size_t off = 0;
  SMGD::internal::Projected_relaxation<Mesh, decltype(get(CGAL::vertex_point, m)), K> input(m, get(CGAL::vertex_point, m));
  const smgd_bench::Mesh_quality q_on = smgd_bench::mesh_quality(on, m, smgd_bench::Hausdorff_sampling(), true);
  const smgd_bench::Mesh_quality q = smgd_bench::mesh_quality(fitted, m, smgd_bench::Hausdorff_sampling(), true);
  const double diagonal = q.hausdorff_percent_of_diagonal > 0 ? q.hausdorff / q.hausdorff_percent_of_diagonal * 100 : 1;
  for(auto v : vertices(fitted))
    if(input.squared_distance_to_input(fitted.point(v)) > CGAL::square(1e-6 * diagonal)) ++off;
  EXPECT_GT(off, num_vertices(fitted) / 2);
  EXPECT_FALSE(q.topology.self_intersecting);
  EXPECT_GE(q.q_min, 0.6);
  EXPECT_GE(q.min_angle_degrees, 30.);
  EXPECT_LT(q.hausdorff_percent_of_diagonal, 0.5 * q_on.hausdorff_percent_of_diagonal);
  EXPECT_GT(r.peak_moves, 0u);
  EXPECT_EQ(r_on.peak_moves, 0u);
}

// The peaks pass measures the input inside its faces too.  The input: the plane z = 0 on a 4 x 4
// grid whose middle cell [-1, 1]^2 is two triangles with their common edge through the origin,
// and, apart, the upper 70 % of a tent of height 0.3 over that cell; the output: the grid with
// the whole tent in the middle cell.  Every input vertex lies on the output and every output
// point is within 0.075 of the input, but the origin is 0.287 from the tent: only a point inside
// an input face sees that.  Measured (certified to 1e-5): with the inner points the pass takes
// the apex down, symmetric Hausdorff distance 0.287 -> 0.162; with the input's vertices alone
// (inner share infinite) 0.235.  Asserted: under 0.2 with them, over 0.22 without.
TEST(Output_optimisation, the_peaks_pass_measures_the_input_inside_its_faces)
{
  const double h = 0.3, upper = 0.7, xs[4] = {-2, -1, 1, 2};
  Mesh in, grid;
  vertex_descriptor g[4][4], o[4][4];
  for(int i = 0; i < 4; ++i)
    for(int j = 0; j < 4; ++j) {
      g[i][j] = in.add_vertex(Point(xs[i], xs[j], 0));
      o[i][j] = grid.add_vertex(Point(xs[i], xs[j], 0));
    }
  const vertex_descriptor apex = grid.add_vertex(Point(0, 0, h));
  for(int i = 0; i < 3; ++i)
    for(int j = 0; j < 3; ++j) {
      ASSERT_NE(in.add_face(g[i][j], g[i + 1][j], g[i + 1][j + 1]), Mesh::null_face());
      ASSERT_NE(in.add_face(g[i][j], g[i + 1][j + 1], g[i][j + 1]), Mesh::null_face());
      if(i == 1 && j == 1) {
        const vertex_descriptor c[4] = {o[1][1], o[2][1], o[2][2], o[1][2]};
        for(int k = 0; k < 4; ++k) ASSERT_NE(grid.add_face(c[k], c[(k + 1) % 4], apex), Mesh::null_face());
      } else {
        ASSERT_NE(grid.add_face(o[i][j], o[i + 1][j], o[i + 1][j + 1]), Mesh::null_face());
        ASSERT_NE(grid.add_face(o[i][j], o[i + 1][j + 1], o[i][j + 1]), Mesh::null_face());
      }
    }
  const vertex_descriptor top = in.add_vertex(Point(0, 0, h));
  const double cx[4] = {-1, 1, 1, -1}, cy[4] = {-1, -1, 1, 1};
  vertex_descriptor ring[4];
  for(int k = 0; k < 4; ++k) ring[k] = in.add_vertex(Point(upper * cx[k], upper * cy[k], (1 - upper) * h));
  for(int k = 0; k < 4; ++k) ASSERT_NE(in.add_face(ring[k], ring[(k + 1) % 4], top), Mesh::null_face());

  namespace PMP = CGAL::Polygon_mesh_processing;
  auto symmetric_distance = [&](const Mesh& out) {
    return (std::max)(PMP::bounded_error_Hausdorff_distance<CGAL::Sequential_tag>(in, out, 1e-5),
                      PMP::bounded_error_Hausdorff_distance<CGAL::Sequential_tag>(out, in, 1e-5));
  };
  EXPECT_NEAR(symmetric_distance(grid), h / std::sqrt(1 + h * h), 1e-4);
  SMGD::internal::Projected_relaxation<Mesh, decltype(get(CGAL::vertex_point, in)), K> input(in, get(CGAL::vertex_point, in));
  // the input points (the input's vertices, by index) and the output vertex each walk starts from
  std::vector<Point> points;
  std::vector<vertex_descriptor> start;
  for(vertex_descriptor v : vertices(in)) {
    points.push_back(in.point(v));
    start.push_back(std::size_t(v) < 16 ? o[std::size_t(v) / 4][std::size_t(v) % 4] : apex);
  }
  std::vector<std::array<std::size_t, 3> > triangles;
  for(auto f : faces(in)) {
    const auto e = halfedge(f, in);
    triangles.push_back({std::size_t(source(e, in)), std::size_t(target(e, in)), std::size_t(target(next(e, in), in))});
  }
  auto lowered = [&](double inner_share) {
    Mesh out = grid;
    SMGD::internal::Border_tracks<K, Mesh> no_tracks;
    no_tracks.finish(out);
    const std::size_t moves = SMGD::internal::lower_deviation_peaks(out, get(CGAL::vertex_point, out), K(), points, start, triangles,
                                                                    input, no_tracks, 1, 0.8, 4, 1.1, 0.25, inner_share);
    EXPECT_GT(moves, 0u);
    EXPECT_TRUE(CGAL::is_valid_polygon_mesh(out));
    return symmetric_distance(out);
  };
  EXPECT_LT(lowered(0.5), 0.2);
  EXPECT_GT(lowered(std::numeric_limits<double>::infinity()), 0.22);
}

// walk_to_nearest_face() over the input, as lower_deviation_peaks() walks: from the face of the
// input nearest to an output vertex, to a point of an output face near that corner.  Off the
// surface, a face's nearest point is often a corner, which its edge neighbours share: without
// the faces around that corner the walk stops there, short of the nearest face.  On the output
// of bunny00 -> 2,000 (seed 1), the 4 points of each face a quarter of the way from a corner to
// the other two, to the centroid and to the opposite edge's midpoint; measured: 546 of 15,984
// stop short without (up to 610 times the distance), 2 with (549, 4,217 times, and 2 on the
// output of session 25).  Asserted: with the corners, at
// most 1 % stop short, and at most a fifth as many as without.
TEST(Output_optimisation, walks_through_corners_reach_the_nearest_input_face)
{
  const Mesh& m = cached_mesh("bunny00");
  Mesh out;
  SMGD::isotropic_simplification(m, out, P::number_of_vertices(2000).random_seed(1u));
  typedef SMGD::internal::Projected_relaxation<Mesh, decltype(get(CGAL::vertex_point, m)), K> Input;
  const Input input(m, get(CGAL::vertex_point, m));
  const double diagonal = smgd_support::bbox_diagonal(m);
  std::size_t trials = 0, short_with = 0, short_without = 0;
  double worst_ratio = 1;
  for(auto f : faces(out)) {
    std::vector<Point> corner;
    for(auto v : CGAL::vertices_around_face(halfedge(f, out), out)) corner.push_back(out.point(v));
    const Point centroid = CGAL::centroid(corner[0], corner[1], corner[2]);
    const Mesh::Face_index start = input.closest_point_and_face(corner[0]).second;
    for(const Point& towards : {corner[1], corner[2], centroid, CGAL::midpoint(corner[1], corner[2])}) {
      const Point q = corner[0] + 0.25 * (towards - corner[0]);
      const double exact = CGAL::squared_distance(q, input.closest_point_and_face(q).first);
      Mesh::Face_index at = start;
      const double with = CGAL::squared_distance(q, input.closest_point_near(q, at, true));
      at = start;
      const double without = CGAL::squared_distance(q, input.closest_point_near(q, at, false));
      ++trials;
      // (the walk and the tree find the foot by different formulas in double: within rounding of
      // each other, a few ulps of the coordinates; 1e-12 of the diagonal bounds that with a wide
      // margin, far below the shortfalls counted here.  Seen: a point 1.1e-7 from the input, its
      // two squared distances 1.29162e-14 apart by more than 1e-9 of themselves)
      EXPECT_GE(std::sqrt(with), std::sqrt(exact) - 1e-12 * diagonal);
      if(with > exact * (1 + 1e-6) + 1e-30) ++short_with;
      if(without > exact * (1 + 1e-6) + 1e-30) {
        ++short_without;
        worst_ratio = (std::max)(worst_ratio, std::sqrt(without / (std::max)(exact, 1e-300)));
      }
    }
  }
  RecordProperty("trials", int(trials));
  RecordProperty("short_with", int(short_with));
  RecordProperty("short_without", int(short_without));
  RecordProperty("worst_ratio_without", std::to_string(worst_ratio));
  std::printf("walks: %zu trials, %zu short with corners, %zu without (worst %.1f times the distance)\n",
              trials, short_with, short_without, worst_ratio);
  EXPECT_LE(short_with, trials / 100);
  EXPECT_LE(5 * short_with, short_without);
}

// A flip's guards see its own two triangles: on armadillo -> 2,000 with seed 2 a valence flip
// in a thin part crossed another sheet, and the later steps made a fold of it (Q 0.38).  Flips
// whose triangles cross another part of the output are undone.
TEST(Output_optimisation, flips_that_cross_another_part_are_undone)
{
  const Mesh& m = cached_mesh("armadillo");
  Mesh out;
  const auto r = SMGD::isotropic_simplification(m, out, P::number_of_vertices(2000).random_seed(2u));
  EXPECT_GT(r.flips, 0u);
  EXPECT_FALSE(CGAL::Polygon_mesh_processing::does_self_intersect(out));
  EXPECT_EQ(component_topology(out), component_topology(m));
  EXPECT_GE(smgd_bench::shape_quality(out).q_min, 0.5);
}

// The output's own defects are reported, as CGAL's checks find them: anchor.off to 100 vertices
// without the output optimisation self-intersects (straight edges through its thin parts), with
// it the output does not.
TEST(Output_report, self_intersections_and_degenerate_faces_as_CGAL_finds_them)
{
  const Mesh& m = cached_mesh("anchor");
  for(std::size_t steps : {std::size_t(0), std::size_t(3)}) {
    Mesh out;
    const auto r = SMGD::isotropic_simplification(m, out, P::number_of_vertices(100).number_of_relaxation_steps(steps));
    std::size_t degenerate = 0;
    for(auto f : faces(out))
      if(CGAL::Polygon_mesh_processing::is_degenerate_triangle_face(f, out)) ++degenerate;
    EXPECT_EQ(r.degenerate_faces, degenerate) << steps << " steps";
    EXPECT_EQ(r.self_intersecting, CGAL::Polygon_mesh_processing::does_self_intersect(out)) << steps << " steps";
    if(steps == 0) {
      EXPECT_TRUE(r.self_intersecting) << "the case this test needs";
    } else {
      EXPECT_FALSE(r.self_intersecting);
    }
  }
}

// valence_3_flips(): a vertex put at the centroid of a triangle of a flat grid (a star of three
// triangles with angles 30-30-120, the best a flat star of three can do) gets a fourth edge, and
// then a position where its star is good; the same star lifted into a tip (a corner of a regular tetrahedron:
// valence 3 is right there) is left alone
TEST(Output_optimisation, a_flat_star_of_three_gets_a_fourth_edge_a_tip_does_not)
{
  Mesh grid;
  CGAL::make_grid(6, 6, grid, [](std::size_t i, std::size_t j) {
    return Point(double(i) + 0.5 * double(j), 0.8660254037844386 * double(j), 0.);   // equilateral
  }, true);
  ASSERT_TRUE(CGAL::is_triangle_mesh(grid));
  // an interior face: every vertex of it off the border
  Mesh::Face_index inner;
  for(auto f : faces(grid)) {
    bool interior = true;
    for(auto v : CGAL::vertices_around_face(halfedge(f, grid), grid)) interior = interior && !CGAL::is_border(v, grid);
    if(interior) { inner = f; break; }
  }
  ASSERT_TRUE(inner.is_valid());
  const auto h = CGAL::Euler::add_center_vertex(halfedge(inner, grid), grid);
  const vertex_descriptor c = target(h, grid);
  Point sum(0, 0, 0);
  for(auto v : CGAL::vertices_around_target(h, grid)) sum = sum + (grid.point(v) - CGAL::ORIGIN) / 3.;
  grid.point(c) = sum;
  ASSERT_EQ(CGAL::halfedges_around_target(c, grid).size(), 3u);
  Mesh tip = grid;   // (for the second case; a copy keeps the indices)
  auto worst_around = [](const Mesh& m, vertex_descriptor v) {
    double w = 1;
    for(auto g : CGAL::halfedges_around_target(v, m))
      w = (std::min)(w, SMGD::internal::triangle_quality<K>(m.point(source(g, m)), m.point(v), m.point(target(next(g, m), m))));
    return w;
  };
  const double before = worst_around(grid, c);
  EXPECT_NEAR(before, 0.464, 0.001);   // 2 sqrt(3) inradius / longest edge of a 30-30-120 triangle
  auto on_plane = [](const Point& p) { return CGAL::square(CGAL::to_double(p.z())); };
  EXPECT_EQ(SMGD::internal::valence_3_flips(grid, get(CGAL::vertex_point, grid), K(), on_plane), 1u);
  EXPECT_EQ(CGAL::halfedges_around_target(c, grid).size(), 4u);
  EXPECT_TRUE(CGAL::is_valid_polygon_mesh(grid));
  // with four edges the star can be made good, which no position of a star of three allows: at
  // the mean of its neighbours (the middle of the rhombus) its triangles are 30-60-90 ones
  Point mean(0, 0, 0);
  for(auto v : CGAL::vertices_around_target(c, grid)) mean = mean + (grid.point(v) - CGAL::ORIGIN) / 4.;
  grid.point(c) = mean;
  EXPECT_GT(worst_around(grid, c), 0.6);

  // the same star lifted into a tip, a corner of a regular tetrahedron over the face (its three
  // triangles equilateral): not flipped, though its neighbours have valence 7
  tip.point(c) = Point(sum.x(), sum.y(), std::sqrt(2. / 3.));
  EXPECT_NEAR(worst_around(tip, c), 1., 1e-9);
  auto on_tip = [](const Point&) { return 0.; };
  EXPECT_EQ(SMGD::internal::valence_3_flips(tip, get(CGAL::vertex_point, tip), K(), on_tip), 0u);
}

// The valence flips' crease guard (internal::flip_adds_no_crease()), on a quad whose diagonal ab
// is a ridge line: a short ridge ab flipped to the long diagonal cd across it makes the crease
// sharper (twice atan(t) between the new triangles' normals against twice atan(t / 2)), a long
// ridge flipped to the short diagonal makes it flatter.  Refused where the new crease is over
// 20 degrees and sharper than the old one, taken otherwise
TEST(Flip_guards, a_valence_flip_makes_no_sharper_crease)
{
  const double max_crease = 20 * std::acos(-1.) / 180;
  auto short_ridge = [](double t) {   // a, b on the ridge (2 apart), c, d below it, 4 apart
    return std::array<Point, 4>{Point(2, 1, 0), Point(2, -1, 0), Point(0, 0, -t), Point(4, 0, -t)};
  };
  auto flip_guard = [&](const std::array<Point, 4>& q) {
    return SMGD::internal::flip_adds_no_crease<K>(q[0], q[1], q[2], q[3], max_crease);
  };
  // the quads are oriented as the guards expect: (a, b, c) and (b, a, d) face the same way
  for(double t : {0.1, 0.3})
    ASSERT_TRUE((SMGD::internal::flip_keeps_orientation<K>(short_ridge(t)[0], short_ridge(t)[1], short_ridge(t)[2], short_ridge(t)[3])));
  EXPECT_TRUE(flip_guard(short_ridge(0.1)));    // 5.7 -> 11.4 degrees: under 20
  EXPECT_FALSE(flip_guard(short_ridge(0.3)));   // 17.1 -> 33.4 degrees
  // the other way round: the long ridge (c, d) flipped to the short diagonal is always taken
  const std::array<Point, 4> q = short_ridge(0.3);
  EXPECT_TRUE(flip_guard({q[2], q[3], q[1], q[0]}));
  // a flat quad: no crease either way
  EXPECT_TRUE(flip_guard({Point(0, 0, 0), Point(2, 0, 0), Point(1, 1, 0), Point(1, -1, 0)}));
}

// the interior edges of `out` whose two faces are more than 150 degrees apart (folds), counted
// with PMP's face normals, independently of the library's guards
std::size_t number_of_folds(const Mesh& out)
{
  std::size_t n = 0;
  for(auto e : edges(out)) {
    const auto h = halfedge(e, out);
    if(CGAL::is_border_edge(h, out)) continue;
    const auto n1 = CGAL::Polygon_mesh_processing::compute_face_normal(face(h, out), out);
    const auto n2 = CGAL::Polygon_mesh_processing::compute_face_normal(face(opposite(h, out), out), out);
    if(n1 * n2 < -0.866) ++n;   // cos 150 degrees
  }
  return n;
}

typedef SMGD::internal::Projected_relaxation<Mesh, boost::property_map<Mesh, CGAL::vertex_point_t>::const_type, K> Relaxation;

// a run of the simplification: CGAL's mesh `mesh` to `vertices` with `seed`
struct Run_case
{
  const char* mesh;
  std::size_t vertices;
  unsigned seed;
  std::string name() const { return std::string(mesh) + " -> " + std::to_string(vertices) + " seed " + std::to_string(seed); }
};

// the raw output of the run c on m, then the library's three rounds of valence flips and
// relaxation steps (without the undoing of flips that make the output intersect itself); the
// number_of_folds() before and after each step go to `folds_around_steps` if given
Mesh after_the_relaxation_rounds(const Run_case& c, const Mesh& m, const Relaxation& relaxation,
                                 std::vector<std::pair<std::size_t, std::size_t> >* folds_around_steps = nullptr)
{
  Mesh out;
  SMGD::isotropic_simplification(m, out, P::number_of_vertices(c.vertices).random_seed(c.seed).number_of_relaxation_steps(std::size_t(0)));
  auto vpm = get(CGAL::vertex_point, out);
  for(int k = 0; k < 3; ++k) {
    SMGD::internal::valence_flips(out, vpm, 10, K(), [&relaxation](const Point& p) {
      return relaxation.squared_distance_to_input(p);
    });
    const std::size_t before = folds_around_steps ? number_of_folds(out) : 0;
    relaxation.step(out, vpm);
    if(folds_around_steps) folds_around_steps->emplace_back(before, number_of_folds(out));
  }
  return out;
}

// Relaxation steps fold no triangle onto a neighbour: keeps_facing() sees each triangle of a
// moving vertex's star alone, so a triangle could tilt by almost 90 degrees and close onto the
// face beyond its rim (measured without internal::folds_onto_neighbours() in step(): the interior
// edges whose faces are more than 150 degrees apart went 0 -> 1 in the first step on elephant ->
// 600 seed 3, 0 -> 1 in the second on elephant -> 1,000 seed 2, 6 -> 8 in the first on cow ->
// 2,000 seed 1).  The rounds of valence flips and steps, as the library runs them (without the
// undoing of flips that make the output intersect itself), from the raw output
TEST(Output_optimisation, relaxation_steps_fold_no_triangle_onto_a_neighbour)
{
  for(const Run_case c : {Run_case{"elephant", 600, 3u}, Run_case{"elephant", 1000, 2u}, Run_case{"cow", 2000, 1u}}) {
    SCOPED_TRACE(c.name());
    const Mesh& m = cached_mesh(c.mesh);
    const Relaxation relaxation(m, get(CGAL::vertex_point, m));
    std::vector<std::pair<std::size_t, std::size_t> > folds;
    after_the_relaxation_rounds(c, m, relaxation, &folds);
    ASSERT_EQ(folds.size(), 3u);
    for(int k = 0; k < 3; ++k) EXPECT_LE(folds[k].second, folds[k].first) << "step " << k;
  }
}

// The fold guard of the moves (internal::star_stays_unfolded()) on two triangles (a, v, b) and
// (a, b, x) across the edge ab, the x axis: with v at angle psi about that axis and x at phi
// (both measured from the plane z = 0, on either side), the faces' normals are psi + phi apart.
// At phi = 120 degrees, v turned 40 degrees towards x folds the star onto (a, b, x) (160 degrees)
// though each triangle keeps facing its way (keeps_facing(): 40 < 90 degrees); turned away it
// does not; a star folded already may move if it makes no new fold
TEST(Fold_guards, a_move_may_not_fold_a_triangle_onto_its_neighbour)
{
  const double degree = std::acos(-1.) / 180;
  auto v_at = [&](double psi) { return Point(0.5, 0.8 * std::cos(psi * degree), 0.8 * std::sin(psi * degree)); };
  Mesh two;
  const vertex_descriptor a = two.add_vertex(Point(0, 0, 0)), b = two.add_vertex(Point(1, 0, 0));
  const vertex_descriptor v = two.add_vertex(v_at(0));
  const vertex_descriptor x = two.add_vertex(Point(0.5, -0.8 * std::cos(120 * degree), 0.8 * std::sin(120 * degree)));
  ASSERT_TRUE(two.add_face(a, v, b).is_valid());
  ASSERT_TRUE(two.add_face(a, b, x).is_valid());
  auto vpm = get(CGAL::vertex_point, two);
  auto angle_between_faces = [&](const Point& p) {
    const K::Vector_3 n1 = CGAL::cross_product(p - two.point(a), two.point(b) - two.point(a));
    const K::Vector_3 n2 = CGAL::cross_product(two.point(b) - two.point(a), two.point(x) - two.point(a));
    return std::acos(n1 * n2 / std::sqrt(n1.squared_length() * n2.squared_length())) / degree;
  };
  ASSERT_NEAR(angle_between_faces(v_at(0)), 120, 1e-9);
  ASSERT_NEAR(angle_between_faces(v_at(40)), 160, 1e-9);
  ASSERT_NEAR(angle_between_faces(v_at(-40)), 80, 1e-9);
  auto guard = [&](double from, double to) {
    return SMGD::internal::star_stays_unfolded<K>(two, vpm, v, v_at(from), v_at(to));
  };
  EXPECT_TRUE((SMGD::internal::keeps_facing<K>(two.point(a), two.point(b), v_at(0), v_at(40))));
  EXPECT_FALSE(guard(0, 40));    // 120 -> 160 degrees
  EXPECT_TRUE(guard(0, 25));     // 145 degrees
  EXPECT_TRUE(guard(0, -40));    // 80 degrees
  EXPECT_TRUE(guard(40, 35));    // folded before (160 -> 155 degrees)
  EXPECT_FALSE(guard(0, 100));   // v's triangle turned by 100 degrees: over (keeps_facing())
}

// The uniform sweep refuses the moves that fold a triangle onto a neighbour, both CGAL's
// relaxation moves (allow_move_functor) and the projections onto the input after it.  Measured
// without internal::folds_onto_neighbours() in umbrella_relaxation(), after the three rounds of
// valence flips and steps: bunny00 -> 300 seed 1 went 0 -> 1 fold, cow -> 300 seed 1 4 -> 5,
// handle -> 500 seed 2 0 -> 1; with it 0, 4 and 0
TEST(Output_optimisation, the_umbrella_sweep_folds_no_triangle_onto_a_neighbour)
{
  for(const Run_case c : {Run_case{"bunny00", 300, 1u}, Run_case{"cow", 300, 1u}, Run_case{"handle", 500, 2u}}) {
    SCOPED_TRACE(c.name());
    const Mesh& m = cached_mesh(c.mesh);
    const Relaxation relaxation(m, get(CGAL::vertex_point, m));
    Mesh out = after_the_relaxation_rounds(c, m, relaxation);
    const std::size_t before = number_of_folds(out);
    EXPECT_GT(relaxation.umbrella_relaxation(out, get(CGAL::vertex_point, out), 10, 0.05), 0u);
    EXPECT_LE(number_of_folds(out), before);
  }
}

// The peaks pass (and the fit) refuse the moves that fold a triangle onto a neighbour
// (internal::star_stays_unfolded()): on armadillo -> 2,077 seed 8 such a fold at an ear tip was
// left with a thin triangle, Qmin 0.574 (session 25, and with the peaks pass's guard alone
// switched off); with the guard 0.631
TEST(Output_optimisation, the_peaks_pass_folds_no_triangle_onto_a_neighbour_at_an_ear_tip)
{
  const Mesh& m = cached_mesh("armadillo");
  Mesh out;
  const auto r = SMGD::isotropic_simplification(m, out, P::number_of_vertices(2077).random_seed(8u));
  ASSERT_TRUE(r.valid);
  EXPECT_GT(smgd_bench::shape_quality(out).q_min, 0.6);
}

// valence_3_flips() takes the best flip of a star of three even when it is worse at once (by up
// to 0.2 in triangle_shape()): the worst-triangle treatment that follows can make a star of
// four good, where no position makes a flat star of three good.  A star of three at the centre
// of an equilateral triangle (worst shape 0.6), whose three corners across its edges lie 1.5
// from them: each flip gives 0.514 at once.  (The case that set it: bunny00 -> 5,110 seed 11
// kept Q 0.466 at such a star with the flip required to gain 0.1, 0.581 with -0.2; since session
// 25's valence flips no such star is left there, or in 156 runs of 13 inputs.)
TEST(Output_optimisation, a_star_of_three_is_flipped_even_when_the_flip_alone_is_worse)
{
  const double r = 1 / std::sqrt(3.), inradius = r / 2, out = 1.5;   // side 1
  std::vector<Point> points(1, Point(0, 0, 0));   // v
  const double pi = std::acos(-1.);
  for(int k = 0; k < 3; ++k) points.push_back(Point(r * std::cos(pi / 2 + 2 * pi * k / 3), r * std::sin(pi / 2 + 2 * pi * k / 3), 0));
  for(int k = 0; k < 3; ++k) {   // across the edge (k, k + 1): on the ray through its midpoint
    const double angle = pi / 2 + 2 * pi * k / 3 + pi / 3;
    points.push_back(Point((inradius + out) * std::cos(angle), (inradius + out) * std::sin(angle), 0));
  }
  Mesh star;
  std::vector<vertex_descriptor> vs;
  for(const Point& p : points) vs.push_back(star.add_vertex(p));
  for(int k = 0; k < 3; ++k) {
    const vertex_descriptor a = vs[1 + k], b = vs[1 + (k + 1) % 3];
    ASSERT_TRUE(star.add_face(a, b, vs[0]).is_valid());
    ASSERT_TRUE(star.add_face(b, a, vs[4 + k]).is_valid());
  }
  auto shape = [&](vertex_descriptor x, vertex_descriptor y, vertex_descriptor z) {
    return SMGD::internal::triangle_shape<K>(star.point(x), star.point(y), star.point(z));
  };
  EXPECT_NEAR(shape(vs[1], vs[2], vs[0]), 0.6, 1e-9);
  // the flip of the first edge, (v, x, b) and (x, v, a), as the function would make it
  EXPECT_NEAR((std::min)(shape(vs[0], vs[4], vs[2]), shape(vs[4], vs[0], vs[1])), 0.514, 0.001);
  auto on_plane = [](const Point& p) { return CGAL::square(CGAL::to_double(p.z())); };
  EXPECT_EQ(SMGD::internal::valence_3_flips(star, get(CGAL::vertex_point, star), K(), on_plane), 1u);
  EXPECT_EQ(CGAL::halfedges_around_target(vs[0], star).size(), 4u);
  EXPECT_TRUE(CGAL::is_valid_polygon_mesh(star));
}

// The valence flips' 5 % fidelity guard with the crease guard (internal::valence_flips()), against
// the 1 % one: over 12 runs of bunny00 -> 5,000-5,121 the mean Qavg went from 0.9022-0.9054 to
// 0.9114-0.9149; this run (bunny00 -> 5,110 seed 11), 0.9049 -> 0.9132, asserted above 0.909.
// Its Qmin, 0.466 before session 24 (a star of three, above), 0.581 with session 24's valence-3
// flips, is 0.660 now: asserted above 0.55
TEST(Output_optimisation, valence_flips_where_the_surface_curves_raise_the_mean_shape)
{
  const Mesh& m = cached_mesh("bunny00");
  Mesh out;
  const auto r = SMGD::isotropic_simplification(m, out, P::number_of_vertices(5110).random_seed(11u));
  ASSERT_TRUE(r.valid);
  const smgd_bench::Mesh_quality q = smgd_bench::shape_quality(out);
  EXPECT_GT(q.q_avg, 0.909);
  EXPECT_GT(q.q_min, 0.55);
}

// The internal renumbering (faces along a Morton curve, vertices by first use) is a permutation of
// the faces and of the vertices, and it brings the two ends of an edge near in index: measured by
// the share of the edges whose ends are at most 1 % of the vertex count apart (for the faces, the
// two faces of an edge), against the file's own order and against a random permutation (where
// it is about 2 %).  Measured: armadillo (a scan's order, partly local) vertices 0.33 in file
// order, 0.92 renumbered, faces 0.28 and 0.96; mech-holes-shark 0.43 and 0.84, faces 0.90 and
// 0.90; 0.019 shuffled; the same from the shuffled order.  (With the faces sorted by the low half
// of the codes only, armadillo gives 0.17 and 0.22: the test fails.)
TEST(Spatial_renumbering, is_a_permutation_that_brings_the_ends_of_edges_together)
{
  for(const std::string name : {"armadillo", "mech-holes-shark"}) {
    SCOPED_TRACE(name);
    const Mesh& m = cached_mesh(name);
    const std::size_t nv = num_vertices(m), nf = num_faces(m);
    // the same mesh through index maps in a random order
    std::vector<std::size_t> vertex_order(nv), face_order(nf);
    std::iota(vertex_order.begin(), vertex_order.end(), std::size_t(0));
    std::iota(face_order.begin(), face_order.end(), std::size_t(0));
    std::mt19937 rnd(7);
    std::shuffle(vertex_order.begin(), vertex_order.end(), rnd);
    std::shuffle(face_order.begin(), face_order.end(), rnd);
    auto shuffled_vim = boost::make_function_property_map<vertex_descriptor, std::size_t>(
      [&](vertex_descriptor v) { return vertex_order[std::size_t(v)]; });
    auto shuffled_fim = boost::make_function_property_map<Mesh::Face_index, std::size_t>(
      [&](Mesh::Face_index f) { return face_order[std::size_t(f)]; });
    // the share of the edges whose ends' indices (index_of) are at most 1 % of the vertices apart,
    // and of the interior edges whose two faces' indices are at most 1 % of the faces apart
    auto vertex_share = [&](auto index_of) {
      std::size_t near = 0;
      for(auto e : edges(m)) {
        const auto h = halfedge(e, m);
        if(std::abs(double(index_of(source(h, m))) - double(index_of(target(h, m)))) <= 0.01 * double(nv)) ++near;
      }
      return double(near) / double(num_edges(m));
    };
    auto face_share = [&](auto index_of) {
      std::size_t near = 0, interior = 0;
      for(auto e : edges(m)) {
        const auto h = halfedge(e, m);
        if(is_border_edge(h, m)) continue;
        ++interior;
        if(std::abs(double(index_of(face(h, m))) - double(index_of(face(opposite(h, m), m)))) <= 0.01 * double(nf)) ++near;
      }
      return double(near) / double(interior);
    };
    auto is_permutation = [](const std::vector<SMGD::internal::Index>& rank) {
      std::vector<char> seen(rank.size(), 0);
      for(SMGD::internal::Index r : rank) {
        if(r >= rank.size() || seen[r]) return false;
        seen[r] = 1;
      }
      return true;
    };
    const double file_share = vertex_share([](vertex_descriptor v) { return std::size_t(v); });
    const double shuffled_share = vertex_share([&](vertex_descriptor v) { return vertex_order[std::size_t(v)]; });
    EXPECT_LT(shuffled_share, 0.05);
    const auto in_file_order = SMGD::internal::spatial_renumbering(
      m, get(CGAL::vertex_index, m), get(CGAL::face_index, m), SMGD::internal::vertex_points(m, get(CGAL::vertex_index, m), nv, m.points()));
    const auto from_shuffled = SMGD::internal::spatial_renumbering(
      m, shuffled_vim, shuffled_fim, SMGD::internal::vertex_points(m, shuffled_vim, nv, m.points()));
    for(const auto* r : {&in_file_order, &from_shuffled}) {
      ASSERT_EQ(r->vertex_rank.size(), nv);
      ASSERT_EQ(r->face_rank.size(), nf);
      EXPECT_TRUE(is_permutation(r->vertex_rank));
      EXPECT_TRUE(is_permutation(r->face_rank));
    }
    const double renumbered_share = vertex_share([&](vertex_descriptor v) { return in_file_order.vertex_rank[std::size_t(v)]; });
    const double from_shuffled_share = vertex_share([&](vertex_descriptor v) {
      return from_shuffled.vertex_rank[vertex_order[std::size_t(v)]]; });
    const double faces_file_share = face_share([](Mesh::Face_index f) { return std::size_t(f); });
    const double faces_renumbered_share = face_share([&](Mesh::Face_index f) { return in_file_order.face_rank[std::size_t(f)]; });
    const double faces_from_shuffled_share = face_share([&](Mesh::Face_index f) {
      return from_shuffled.face_rank[face_order[std::size_t(f)]]; });
    std::printf("%s, edges with near ends: vertices %.3f in file order, %.3f shuffled, %.3f renumbered, %.3f renumbered "
                "from shuffled; faces %.3f in file order, %.3f renumbered, %.3f from shuffled\n", name.c_str(), file_share,
                shuffled_share, renumbered_share, from_shuffled_share, faces_file_share, faces_renumbered_share,
                faces_from_shuffled_share);
    EXPECT_GT(renumbered_share, 0.8);
    EXPECT_GT(from_shuffled_share, 0.8);
    EXPECT_GE(renumbered_share, file_share);
    EXPECT_GT(faces_renumbered_share, 0.8);
    EXPECT_GT(faces_from_shuffled_share, 0.8);
  }
  // an index out of range is refused (std::invalid_argument)
  const Mesh& m = cached_mesh("armadillo");
  auto out_of_range = boost::make_function_property_map<vertex_descriptor, std::size_t>(
    [&](vertex_descriptor v) { return std::size_t(v) + 1; });
  EXPECT_THROW(SMGD::internal::spatial_renumbering(m, out_of_range, get(CGAL::face_index, m),
                                                  std::vector<double>(3 * num_vertices(m), 0.)),
               std::invalid_argument);
  EXPECT_THROW(SMGD::internal::vertex_points(m, out_of_range, num_vertices(m), m.points()), std::invalid_argument);
}

// The caller's index maps, composed with the renumbering inside: with both maps reversed and the
// same initial samples, the simplification is valid and starts from the same deviations, up to
// rounding (the internal order differs within the curve's cells, so the runs' sums may round
// otherwise; the exact distances agree to ~1e-15).  (Without given samples the seed's draw
// follows the caller's vertex indices, so the samples would differ.)
TEST(Spatial_renumbering, the_callers_index_maps_are_composed_with_it)
{
  const Mesh& m = cached_mesh("elephant");
  const std::size_t nv = num_vertices(m), nf = num_faces(m);
  auto reversed_vim = boost::make_function_property_map<vertex_descriptor, std::size_t>(
    [nv](vertex_descriptor v) { return nv - 1 - std::size_t(v); });
  auto reversed_fim = boost::make_function_property_map<Mesh::Face_index, std::size_t>(
    [nf](Mesh::Face_index f) { return nf - 1 - std::size_t(f); });
  std::vector<vertex_descriptor> start;
  for(vertex_descriptor v : vertices(m))
    if(std::size_t(v) % 9 == 0) start.push_back(v);
  Mesh own, reversed;
  const SMGD::Isotropic_simplification_result a = SMGD::isotropic_simplification(m, own, P::initial_samples(start));
  const SMGD::Isotropic_simplification_result b = SMGD::isotropic_simplification(
    m, reversed, P::initial_samples(start).vertex_index_map(reversed_vim).face_index_map(reversed_fim));
  EXPECT_TRUE(a.valid);
  EXPECT_TRUE(b.valid);
  EXPECT_TRUE(CGAL::is_valid_polygon_mesh(reversed));
  EXPECT_GE(num_vertices(reversed), start.size());
  ASSERT_FALSE(a.max_relative_deviation.empty());
  ASSERT_FALSE(b.max_relative_deviation.empty());
  EXPECT_NEAR(b.max_relative_deviation.front(), a.max_relative_deviation.front(), 1e-9);
  EXPECT_NEAR(b.mean_relative_deviation.front(), a.mean_relative_deviation.front(), 1e-9);
  std::printf("own maps: %zu vertices, deviation %.6f -> %.6f; reversed: %zu vertices, %.6f -> %.6f\n",
              std::size_t(num_vertices(own)), a.max_relative_deviation.front(), a.max_relative_deviation.back(),
              std::size_t(num_vertices(reversed)), b.max_relative_deviation.front(), b.max_relative_deviation.back());
}

} // namespace
