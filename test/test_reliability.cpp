// Copyright (c) 2026 The Surface_mesh_geodesic_Delaunay project contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Reliability (issue 6): randomised small meshes (bumpy jittered grids with a border, convex
// hulls of random points, random tori) through the exact distances against CGAL's
// Surface_mesh_shortest_path and through the Delaunay and simplification checks; the same
// simplification at 1e-6 and 1e6 scale; the library called from several threads at once.
//
// A failure names its family and seed; replay one mesh with
//   SMGD_REPLAY_SEED=<seed> build/bin/test_isotropic_simplification --gtest_filter='Randomised.*'

#include <smgd_support/smsp_sources.h>
#include <smgd_support/data.h>
#include <smgd_support/geometry.h>

#include <CGAL/Surface_mesh_geodesic_Delaunay/exact_geodesic_distances.h>
#include <CGAL/Surface_mesh_geodesic_Delaunay/Geodesic_Delaunay_triangulation_3.h>
#include <CGAL/Surface_mesh_geodesic_Delaunay/isotropic_simplification.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Aff_transformation_3.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Random.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_shortest_path.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/convex_hull_3.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <string>
#include <thread>
#include <vector>

namespace {

namespace SMGD = CGAL::Surface_mesh_geodesic_Delaunay;
namespace P = SMGD::parameters;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;
typedef Mesh::Vertex_index vertex_descriptor;
typedef Mesh::Face_index face_descriptor;
typedef CGAL::Surface_mesh_shortest_path<CGAL::Surface_mesh_shortest_path_traits<K, Mesh> > SMSP;
typedef SMGD::Exact_geodesic_distances_3<Mesh>::Face_location Face_location;

// --- the three families ------------------------------------------------------------------------

// an n x m grid over [0,n] x [0,m], inner points jittered, random diagonals, heights from a few
// random bumps: not flat, one border loop
Mesh bumpy_grid(CGAL::Random& rnd)
{
  const int n = rnd.get_int(3, 11), m = rnd.get_int(3, 11);
  const double amplitude = rnd.get_double(0, 2);
  const double cx = rnd.get_double(0, n), cy = rnd.get_double(0, m), width = rnd.get_double(0.5, 3);
  Mesh mesh;
  std::vector<vertex_descriptor> v((n + 1) * (m + 1));
  for(int j = 0; j <= m; ++j)
    for(int i = 0; i <= n; ++i) {
      double x = i, y = j;
      if(i > 0 && i < n) x += rnd.get_double(-0.35, 0.35);
      if(j > 0 && j < m) y += rnd.get_double(-0.35, 0.35);
      const double r2 = ((x - cx) * (x - cx) + (y - cy) * (y - cy)) / (width * width);
      v[j * (n + 1) + i] = mesh.add_vertex(Point(x, y, amplitude * std::exp(-r2) + rnd.get_double(-0.05, 0.05)));
    }
  for(int j = 0; j < m; ++j)
    for(int i = 0; i < n; ++i) {
      const vertex_descriptor a = v[j * (n + 1) + i], b = v[j * (n + 1) + i + 1],
                              c = v[(j + 1) * (n + 1) + i + 1], d = v[(j + 1) * (n + 1) + i];
      if(rnd.get_bool()) { mesh.add_face(a, b, c); mesh.add_face(a, c, d); }
      else { mesh.add_face(a, b, d); mesh.add_face(b, c, d); }
    }
  return mesh;
}

// the convex hull of 12 to 150 random points in a random box: closed, genus 0, often with
// thin triangles
Mesh random_hull(CGAL::Random& rnd)
{
  const int n = rnd.get_int(12, 151);
  const double sx = rnd.get_double(0.2, 3), sy = rnd.get_double(0.2, 3), sz = rnd.get_double(0.2, 3);
  std::vector<Point> points;
  for(int i = 0; i < n; ++i)
    points.emplace_back(sx * rnd.get_double(-1, 1), sy * rnd.get_double(-1, 1), sz * rnd.get_double(-1, 1));
  Mesh mesh;
  CGAL::convex_hull_3(points.begin(), points.end(), mesh);
  return mesh;
}

// a torus with random radii and resolution, vertices jittered: closed, genus 1, saddles
Mesh random_torus(CGAL::Random& rnd)
{
  const int nu = rnd.get_int(6, 19), nv = rnd.get_int(4, 11);
  const double R = rnd.get_double(1, 3), r = R * rnd.get_double(0.15, 0.7);
  const double jitter = rnd.get_double(0, 0.3);
  Mesh mesh;
  std::vector<vertex_descriptor> v(nu * nv);
  for(int i = 0; i < nu; ++i)
    for(int j = 0; j < nv; ++j) {
      const double u = 2 * CGAL_PI * (i + jitter * rnd.get_double(-0.5, 0.5)) / nu;
      const double w = 2 * CGAL_PI * (j + jitter * rnd.get_double(-0.5, 0.5)) / nv;
      v[i * nv + j] = mesh.add_vertex(Point((R + r * std::cos(w)) * std::cos(u),
                                            (R + r * std::cos(w)) * std::sin(u), r * std::sin(w)));
    }
  for(int i = 0; i < nu; ++i)
    for(int j = 0; j < nv; ++j) {
      const vertex_descriptor a = v[i * nv + j], b = v[((i + 1) % nu) * nv + j],
                              c = v[((i + 1) % nu) * nv + (j + 1) % nv], d = v[i * nv + (j + 1) % nv];
      if(rnd.get_bool()) { mesh.add_face(a, b, c); mesh.add_face(a, c, d); }
      else { mesh.add_face(a, b, d); mesh.add_face(b, c, d); }
    }
  return mesh;
}

struct Family { const char* name; std::function<Mesh(CGAL::Random&)> make; long chi; std::size_t loops; };

std::vector<Family> families()
{
  return {{"bumpy_grid", bumpy_grid, 1, 1}, {"convex_hull", random_hull, 2, 0}, {"torus", random_torus, 0, 0}};
}

// seeds 1..count, or only $SMGD_REPLAY_SEED
std::vector<unsigned> seeds(unsigned count)
{
  if(const char* s = std::getenv("SMGD_REPLAY_SEED")) return {unsigned(std::strtoul(s, nullptr, 10))};
  std::vector<unsigned> out;
  for(unsigned i = 1; i <= count; ++i) out.push_back(i);
  return out;
}

using smgd_support::bbox_diagonal;

std::pair<long, std::size_t> topology(const Mesh& m)
{
  std::vector<Mesh::Halfedge_index> cycles;
  CGAL::Polygon_mesh_processing::extract_boundary_cycles(m, std::back_inserter(cycles));
  return {long(num_vertices(m)) - long(num_edges(m)) + long(num_faces(m)), cycles.size()};
}

// --- exact distances against SMSP -----------------------------------------------------------------

// Two vertex sources and one face source; the oracle is the minimum over one SMSP run per
// source (SMSP with several sources can miss the nearest one, see test_exact_geodesic).
// Tolerance as in test_exact_geodesic: 1e-9 relative with a floor of 1e-12 of the diagonal.
TEST(Randomised, exact_distances_match_SMSP_on_300_random_meshes)
{
  std::size_t meshes = 0, compared = 0;
  for(const Family& family : families())
    for(unsigned seed : seeds(100)) {
      CGAL::Random rnd(seed);
      const Mesh m = family.make(rnd);
      SCOPED_TRACE(std::string("family ") + family.name + ", seed " + std::to_string(seed) +
                   " (replay: SMGD_REPLAY_SEED=" + std::to_string(seed) + ")");
      ASSERT_TRUE(CGAL::is_valid_polygon_mesh(m));
      ASSERT_EQ(topology(m), std::make_pair(family.chi, family.loops));
      const vertex_descriptor s0(Mesh::size_type(rnd.get_int(0, int(num_vertices(m)))));
      const vertex_descriptor s1(Mesh::size_type(rnd.get_int(0, int(num_vertices(m)))));
      const face_descriptor f(Mesh::size_type(rnd.get_int(0, int(num_faces(m)))));
      double a = rnd.get_double(), b = rnd.get_double();
      if(a + b > 1) { a = 1 - a; b = 1 - b; }
      const Face_location fl(f, {{1 - a - b, a, b}});

      SMGD::Exact_geodesic_distances_3<Mesh> ours(m);
      ours.add_source(s0);
      ours.add_source(s1);
      ours.add_source(fl);
      std::vector<SMSP::Face_location> oracle_sources = {smgd_support::smsp_vertex_location<SMSP>(m, s0),
                                                         smgd_support::smsp_vertex_location<SMSP>(m, s1),
                                                         SMSP::Face_location(f, {{1 - a - b, a, b}})};
      std::vector<double> ref(num_vertices(m), std::numeric_limits<double>::infinity());
      for(const SMSP::Face_location& l : oracle_sources) {
        SMSP smsp(m);
        smsp.add_source_point(l);
        for(vertex_descriptor v : vertices(m)) ref[v] = std::min(ref[v], smsp.shortest_distance_to_source_points(v).first);
      }
      const double diag = bbox_diagonal(m);
      std::size_t bad = 0;
      for(vertex_descriptor v : vertices(m)) {
        const double d = ours.distance(v);
        if(!(std::abs(d - ref[v]) <= 1e-9 * std::abs(ref[v]) + 1e-12 * diag)) {
          if(++bad <= 3) ADD_FAILURE() << "vertex " << v << ": ours " << d << ", SMSP " << ref[v];
        }
        ++compared;
      }
      EXPECT_EQ(bad, 0u);
      ++meshes;
    }
  if(!std::getenv("SMGD_REPLAY_SEED")) { EXPECT_EQ(meshes, 300u); }
  EXPECT_GT(compared, 10000u);
}

// --- Delaunay and simplification -----------------------------------------------------------------

// random samples (a fifth of the vertices, at least 4), repaired: a valid dual with the mesh's
// Euler characteristic and border loops; then a simplification to a quarter of the vertices:
// valid, the asked count plus what the repair added, the same topology
TEST(Randomised, Delaunay_and_simplification_keep_the_topology_on_150_random_meshes)
{
  std::size_t meshes = 0;
  for(const Family& family : families())
    for(unsigned seed : seeds(50)) {
      CGAL::Random rnd(1000 + seed);
      const Mesh m = family.make(rnd);
      SCOPED_TRACE(std::string("family ") + family.name + ", seed " + std::to_string(seed) +
                   " (replay: SMGD_REPLAY_SEED=" + std::to_string(seed) + ")");
      const std::size_t n = std::max<std::size_t>(4, num_vertices(m) / 5);
      std::vector<vertex_descriptor> samples;
      std::vector<bool> taken(num_vertices(m), false);
      while(samples.size() < n) {
        const vertex_descriptor v(Mesh::size_type(rnd.get_int(0, int(num_vertices(m)))));
        if(!taken[v]) { taken[v] = true; samples.push_back(v); }
      }
      SMGD::Geodesic_Delaunay_triangulation_3<Mesh> dt(m);
      dt.set_samples(samples);
      if(!dt.is_valid()) dt.repair();
      ASSERT_TRUE(dt.is_valid());
      Mesh dual;
      ASSERT_TRUE(dt.extract(dual));
      EXPECT_TRUE(CGAL::is_valid_polygon_mesh(dual));
      EXPECT_EQ(topology(dual), topology(m));

      Mesh out;
      const std::size_t target = std::max<std::size_t>(4, num_vertices(m) / 4);
      const SMGD::Isotropic_simplification_result r =
        SMGD::isotropic_simplification(m, out, P::number_of_vertices(target).random_seed(seed));
      ASSERT_TRUE(r.valid);
      EXPECT_EQ(num_vertices(out), target + r.samples_added_by_repair);
      EXPECT_TRUE(CGAL::is_valid_polygon_mesh(out));
      EXPECT_EQ(topology(out), topology(m));
      for(vertex_descriptor v : vertices(out)) {
        const Point& p = out.point(v);
        ASSERT_TRUE(std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z()));
      }
      ++meshes;
    }
  if(!std::getenv("SMGD_REPLAY_SEED")) { EXPECT_EQ(meshes, 150u); }
}

// --- scale ------------------------------------------------------------------------------------------

Mesh scaled(const Mesh& m, double s)
{
  Mesh out = m;
  for(vertex_descriptor v : vertices(out)) {
    const Point& p = out.point(v);
    out.point(v) = Point(p.x() * s, p.y() * s, p.z() * s);
  }
  return out;
}

// The simplification of a mesh scaled by 1e-6 or 1e6 is the simplification of the mesh, scaled:
// the same vertices (taken from the input, or placed by the relaxation within 1e-9 of the
// diagonal after unscaling) and the same faces.  Nothing in the method may depend on units.
TEST(Scale, simplification_at_1e_6_and_1e6_is_the_same_up_to_scale)
{
  const Mesh m = smgd_support::load_mesh<Mesh>("elephant");
  const double diag = bbox_diagonal(m);
  auto simplify = [](const Mesh& in) {
    Mesh out;
    const SMGD::Isotropic_simplification_result r =
      SMGD::isotropic_simplification(in, out, P::number_of_vertices(250).random_seed(4));
    EXPECT_TRUE(r.valid);
    return out;
  };
  const Mesh reference = simplify(m);
  for(double s : {1e-6, 1e6}) {
    SCOPED_TRACE("scale " + std::to_string(s));
    const Mesh out = simplify(scaled(m, s));
    ASSERT_EQ(num_vertices(out), num_vertices(reference));
    ASSERT_EQ(num_faces(out), num_faces(reference));
    std::size_t moved = 0;
    for(vertex_descriptor v : vertices(out)) {
      const Point& p = out.point(v);
      const Point q(p.x() / s, p.y() / s, p.z() / s);
      if(std::sqrt(CGAL::squared_distance(q, reference.point(v))) > 1e-9 * diag) ++moved;
    }
    EXPECT_EQ(moved, 0u) << "output vertices that are not the reference's, scaled";
    for(face_descriptor f : faces(out)) {
      std::vector<vertex_descriptor> a, b;
      for(vertex_descriptor v : CGAL::vertices_around_face(halfedge(f, out), out)) a.push_back(v);
      for(vertex_descriptor v : CGAL::vertices_around_face(halfedge(f, reference), reference)) b.push_back(v);
      ASSERT_EQ(a, b) << "face " << f;
    }
  }
}

// --- concurrency --------------------------------------------------------------------------------------

// The library keeps no global state: two threads simplifying and measuring different meshes at
// once give exactly what one thread gives alone (run three times to catch races that are rare).
TEST(Concurrency, calls_from_two_threads_on_different_meshes_equal_the_serial_results)
{
  const Mesh a = smgd_support::load_mesh<Mesh>("knot1");
  const Mesh b = smgd_support::load_mesh<Mesh>("elephant");
  struct Run { std::vector<Point> points; std::vector<double> distances; };
  auto work = [](const Mesh& m, Run& run) {
    Mesh out;
    SMGD::isotropic_simplification(m, out, P::number_of_threads(P::number_of_vertices(200), 1u).random_seed(2));
    run.points.assign(out.points().begin(), out.points().end());
    std::vector<vertex_descriptor> sources;
    for(std::size_t i = 0; i < 50; ++i) sources.push_back(vertex_descriptor(Mesh::size_type(i * 37 % num_vertices(m))));
    run.distances.assign(num_vertices(m), 0);
    SMGD::exact_geodesic_distances(m, CGAL::make_property_map(run.distances), sources);
  };
  Run serial_a, serial_b;
  work(a, serial_a);
  work(b, serial_b);
  ASSERT_FALSE(serial_a.points.empty());
  for(int round = 0; round < 3; ++round) {
    Run ra, rb;
    std::thread ta([&] { work(a, ra); });
    std::thread tb([&] { work(b, rb); });
    ta.join();
    tb.join();
    EXPECT_EQ(ra.points, serial_a.points) << "round " << round;
    EXPECT_EQ(rb.points, serial_b.points) << "round " << round;
    EXPECT_EQ(ra.distances, serial_a.distances) << "round " << round;
    EXPECT_EQ(rb.distances, serial_b.distances) << "round " << round;
  }
}

} // namespace
