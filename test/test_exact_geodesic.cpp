// Copyright (c) 2026 The Surface_mesh_geodesic_Delaunay project contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Exact geodesic distances: against CGAL's Surface_mesh_shortest_path (SMSP,
// itself an exact Chen-Han/Xin-Wang implementation) on real meshes, and
// oracle-free properties (flat domains, bounds, metric axioms, invariances,
// intrinsic input, traced paths, bounded runs, bad input).
//
// Tolerance: the issue asks every vertex distance to be within 1e-9 relative
// with an absolute floor of 1e-12 x the bounding-box diagonal.  Both codes
// compute in double precision along different window sequences, so they
// differ by rounding only (observed: <= 1e-12 relative).

#include <smgd_support/data.h>
#include <smgd_support/geometry.h>
#include <smgd_support/smsp_sources.h>
#include <smgd_support/generated_meshes.h>

#include <CGAL/Surface_mesh_geodesic_Delaunay/exact_geodesic_distances.h>
#include <CGAL/Surface_mesh_geodesic_Delaunay/internal/Chunked_buckets.h>
#include <CGAL/Surface_mesh_geodesic_Delaunay/internal/Prefaulted_array.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Random.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_shortest_path.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/generators.h>

#include <gtest/gtest.h>

#include <boost/property_map/function_property_map.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <iostream>
#include <map>
#include <limits>
#include <queue>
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
typedef SMGD::Exact_geodesic_distances_3<Mesh> Geodesics;
typedef Geodesics::Face_location Face_location;
typedef CGAL::Surface_mesh_shortest_path_traits<K, Mesh> SMSP_traits;
typedef CGAL::Surface_mesh_shortest_path<SMSP_traits> SMSP;

const double inf = std::numeric_limits<double>::infinity();

using smgd_support::bbox_diagonal;

bool close(double ours, double ref, double diag)
{
  return std::abs(ours - ref) <= 1e-9 * std::abs(ref) + 1e-12 * diag;
}

const Mesh& cached_mesh(const std::string& name)
{
  static std::map<std::string, Mesh> cache;
  auto it = cache.find(name);
  if(it == cache.end()) it = cache.emplace(name, smgd_support::load_mesh<Mesh>(name)).first;
  return it->second;
}

// the intrinsic mesh of `m` with its edges' straight-line lengths
void build_euclidean_intrinsic_mesh(const Mesh& m, SMGD::internal::Intrinsic_mesh& im)
{
  SMGD::internal::build_intrinsic_mesh(m, get(CGAL::vertex_index, m), get(CGAL::face_index, m),
                                       [&](Mesh::Halfedge_index h) {
                                         return std::sqrt(CGAL::squared_distance(m.point(source(h, m)), m.point(target(h, m))));
                                       }, im);
}

std::vector<vertex_descriptor> random_vertices(const Mesh& m, std::size_t n, unsigned seed,
                                               bool interior_only = false)
{
  CGAL::Random rnd(seed);
  std::set<vertex_descriptor> chosen;
  std::vector<vertex_descriptor> out;
  std::size_t candidates = 0;
  for(vertex_descriptor v : vertices(m)) if(!interior_only || !CGAL::is_border(v, m)) ++candidates;
  n = std::min<std::size_t>(n, candidates);
  while(out.size() < n) {
    vertex_descriptor v(rnd.get_int(0, int(num_vertices(m))));
    if(interior_only && CGAL::is_border(v, m)) continue;
    if(chosen.insert(v).second) out.push_back(v);
  }
  return out;
}

std::vector<Face_location> random_face_points(const Mesh& m, std::size_t n, unsigned seed)
{
  CGAL::Random rnd(seed);
  std::vector<Face_location> out;
  for(std::size_t i = 0; i < n; ++i) {
    face_descriptor f(rnd.get_int(0, int(num_faces(m))));
    double a = rnd.get_double(), b = rnd.get_double();
    if(a + b > 1) { a = 1 - a; b = 1 - b; }
    out.push_back(Face_location(f, {{1 - a - b, a, b}}));
  }
  return out;
}

// ------------------------------------------------------------------ SMSP oracle

struct Oracle_case
{
  std::string mesh;
  std::size_t sources;
  bool face_sources;
};

std::ostream& operator<<(std::ostream& os, const Oracle_case& c)
{
  return os << c.mesh << "/" << c.sources << (c.face_sources ? "/face" : "/vertex");
}

// SMSP's add_source_point(vertex) uses the face of halfedge(v), which is the
// null face for some border vertices (an assertion fails inside SMSP); give it
// the vertex as a corner of an incident face instead.
// the corners of a face in the order of barycentric coordinates (PMP/SMSP):
// source(halfedge(f)), target(halfedge(f)), target(next(halfedge(f)))
std::array<vertex_descriptor, 3> corners(const Mesh& m, face_descriptor f)
{
  const auto h = halfedge(f, m);
  return {{source(h, m), target(h, m), target(next(h, m), m)}};
}

SMSP::Face_location smsp_vertex_location(const Mesh& m, vertex_descriptor v)
{
  return smgd_support::smsp_vertex_location<SMSP>(m, v);
}

void add_smsp_source(SMSP& smsp, const Mesh& m, bool face_sources, const std::vector<vertex_descriptor>& vs,
                     const std::vector<Face_location>& fs, std::size_t i)
{
  if(face_sources)
    smsp.add_source_point(fs[i].first, SMSP::Barycentric_coordinates{{fs[i].second[0], fs[i].second[1], fs[i].second[2]}});
  else
    smsp.add_source_point(smsp_vertex_location(m, vs[i]));
}

class Against_SMSP : public ::testing::TestWithParam<Oracle_case> {};

TEST_P(Against_SMSP, distances_and_labels)
{
  const Oracle_case c = GetParam();
  const Mesh& m = cached_mesh(c.mesh);
  const double diag = bbox_diagonal(m);
  const unsigned seed = unsigned(c.sources * 7919 + (c.face_sources ? 1 : 0));

  Geodesics ours(m);
  SMSP smsp(m);
  std::vector<vertex_descriptor> vs;
  std::vector<Face_location> fs;
  if(c.face_sources) {
    fs = random_face_points(m, c.sources, seed);
    ours.add_sources(fs);
  } else {
    // With many sources, SMSP fails an internal assertion (!node->is_null_face(),
    // Surface_mesh_shortest_path.h:1473) when some source vertices lie on the
    // border (mech-holes-shark, blobby_3cc with 100+ sources): the oracle gets
    // interior source vertices; border sources are compared below 100 sources.
    vs = random_vertices(m, c.sources, seed, c.sources >= 100);
    ours.add_sources(vs);
  }
  for(std::size_t i = 0; i < c.sources; ++i) add_smsp_source(smsp, m, c.face_sources, vs, fs, i);
  smsp.build_sequence_tree();

  // SMSP reports its nearest source as an iterator; map it to the position in our list
  std::map<const void*, std::size_t> smsp_index;
  std::size_t k = 0;
  for(auto it = smsp.source_points_begin(); it != smsp.source_points_end(); ++it, ++k)
    smsp_index[&*it] = k;

  // SMSP is an upper bound built from real paths, but with many sources it
  // sometimes misses the nearest one (seen on elephant with 1000 face sources:
  // SMSP alone from source 150 gives 0.01205 at vertex 572, SMSP with all
  // 1000 sources 0.02382).  Where our distance is smaller, it must equal SMSP
  // run from our nearest source alone; where our label differs at equal
  // distance, that source must be as near (a tie).  Both checks group the
  // vertices by our label, one single-source SMSP run per label.
  std::size_t wrong_distance = 0, reached = 0;
  std::map<std::size_t, std::vector<vertex_descriptor> > to_confirm;
  std::size_t smsp_misses = 0;
  for(vertex_descriptor v : vertices(m)) {
    const auto ref = smsp.shortest_distance_to_source_points(v);
    const double d = ours.distance(v);
    if(ref.first < 0) {  // SMSP: unreachable
      EXPECT_EQ(d, inf) << "vertex " << std::size_t(v);
      EXPECT_EQ(ours.nearest_source(v), Geodesics::no_source());
      continue;
    }
    ++reached;
    if(close(d, ref.first, diag)) {
      if(ours.nearest_source(v) != smsp_index.at(&*ref.second)) to_confirm[ours.nearest_source(v)].push_back(v);
    } else if(d < ref.first && ours.nearest_source(v) != Geodesics::no_source()) {
      ++smsp_misses;
      to_confirm[ours.nearest_source(v)].push_back(v);
    } else if(++wrong_distance <= 5) {
      ADD_FAILURE() << "vertex " << std::size_t(v) << ": ours " << d << ", SMSP " << ref.first;
    }
  }
  EXPECT_EQ(wrong_distance, 0u);
  EXPECT_GT(reached, 0u);
  // one single-source SMSP run per label to confirm: bounded so that the test stays fast
  const std::size_t max_runs = num_vertices(m) < 10000 ? 200 : 40;
  EXPECT_LE(to_confirm.size(), max_runs) << "too many disagreements with SMSP to confirm one by one";
  std::size_t confirmed = 0;
  for(const auto& entry : to_confirm) {
    if(confirmed++ == max_runs) break;
    SMSP single(m);
    add_smsp_source(single, m, c.face_sources, vs, fs, entry.first);
    for(vertex_descriptor v : entry.second) {
      const double alone = single.shortest_distance_to_source_points(v).first;
      EXPECT_TRUE(close(ours.distance(v), alone, diag))
        << "vertex " << std::size_t(v) << ": ours " << ours.distance(v) << " from source " << entry.first
        << ", SMSP from that source alone " << alone;
    }
  }
  if(smsp_misses > 0)
    std::cout << "note: SMSP with all sources missed the nearest source at " << smsp_misses
              << " vertices; confirmed by single-source SMSP runs\n";
}

// 8 real meshes from CGAL's data set: genus 0, genus 1 (knot1, handle),
// borders (mech-holes-shark, elephant-with-holes), 3 components (blobby_3cc),
// 1.2K to 38K vertices.
std::vector<Oracle_case> oracle_cases()
{
  std::vector<Oracle_case> cases;
  for(const char* name : {"elephant", "knot1", "cow", "mech-holes-shark", "blobby_3cc",
                          "elephant-with-holes", "handle"})
    for(std::size_t n : {1, 10, 100, 1000})
      for(bool face : {false, true})
        cases.push_back(Oracle_case{name, n, face});
  cases.push_back(Oracle_case{"armadillo", 1, false});
  cases.push_back(Oracle_case{"armadillo", 2000, true});
  cases.push_back(Oracle_case{"bunny00", 100, false});
  cases.push_back(Oracle_case{"bunny00", 10, true});
  // axis-aligned cylinder (one border loop): vertices in line with window ends (regression)
  cases.push_back(Oracle_case{"cylinder", 1, false});
  cases.push_back(Oracle_case{"cylinder", 10, false});
  cases.push_back(Oracle_case{"cylinder", 10, true});
  return cases;
}

INSTANTIATE_TEST_SUITE_P(real_meshes, Against_SMSP, ::testing::ValuesIn(oracle_cases()),
                         [](const ::testing::TestParamInfo<Oracle_case>& info) {
                           std::string s = info.param.mesh + "_" + std::to_string(info.param.sources) +
                                           (info.param.face_sources ? "_face" : "_vertex");
                           std::replace(s.begin(), s.end(), '-', '_');
                           return s;
                         });

// The arrays of a run are mapped ahead of their writes (madvise MADV_POPULATE_WRITE on Linux): a
// hint that must leave what memory holds as it is, whatever the range's alignment and size.
TEST(Prefaulted_arrays, mapping_ahead_keeps_the_contents)
{
  namespace I = SMGD::internal;
  for(std::size_t n : {std::size_t(0), std::size_t(1), std::size_t(8191), std::size_t(8192), std::size_t(100003)}) {
    std::vector<double> v;
    I::assign_prefaulted(v, n, 2.5);
    ASSERT_EQ(v.size(), n);
    for(double x : v) ASSERT_EQ(x, 2.5);
    // a smaller assignment reuses the storage, a larger one allocates again
    I::assign_prefaulted(v, n / 2, -1.);
    ASSERT_EQ(v.size(), n / 2);
    for(double x : v) ASSERT_EQ(x, -1.);
    I::assign_prefaulted(v, 2 * n + 1, 7.);
    ASSERT_EQ(v.size(), 2 * n + 1);
    for(double x : v) ASSERT_EQ(x, 7.);
  }
  // written memory, mapped again from an unaligned address: the values stay
  std::vector<std::uint32_t> w(300000);
  for(std::size_t i = 0; i < w.size(); ++i) w[i] = std::uint32_t(i * 2654435761u);
  I::prefault_for_writing(w.data() + 3, (w.size() - 5) * sizeof(std::uint32_t));
  I::prefault_for_writing(nullptr, 1 << 20);
  for(std::size_t i = 0; i < w.size(); ++i) ASSERT_EQ(w[i], std::uint32_t(i * 2654435761u)) << i;
}

// The propagation's buckets keep their records in chunks shared by all buckets: checked against
// one vector per bucket, with pushes into buckets far ahead, buckets refilled after a drain,
// chunks reused after a clear(), and the grouped drain (a stable counting sort by digit).
TEST(Chunked_buckets, drains_what_was_pushed_in_order)
{
  namespace I = SMGD::internal;
  struct Record { std::uint32_t value, serial; };
  I::Chunked_buckets<Record> buckets;
  CGAL::Random random(20261213);
  std::vector<std::uint32_t> count(16);
  auto digit = [](const Record& r) -> std::size_t { return r.value % 16; };
  for(int round = 0; round < 3; ++round) {
    std::vector<std::vector<Record> > expected;
    std::uint32_t serial = 0;
    std::size_t drained = 0;
    for(int step = 0; step < 40000; ++step) {
      // mostly pushes, into the next few buckets and now and then far ahead
      const std::size_t b = drained + std::size_t(random.get_int(0, 4)) + (random.get_int(0, 100) == 0 ? 60 : 0);
      const Record r{std::uint32_t(random.get_int(0, 1 << 20)), serial++};
      buckets.push(b, r);
      if(b >= expected.size()) expected.resize(b + 1);
      expected[b].push_back(r);
      if(random.get_int(0, 500) != 0) continue;
      // drain the first bucket, grouped or not
      std::vector<Record> out;
      std::vector<Record> want = expected[drained];
      ASSERT_EQ(buckets.size(drained), want.size());
      if(drained % 2 == 0) {
        buckets.drain(drained, out);
      } else {
        buckets.drain_grouped(drained, out, digit, count);
        std::stable_sort(want.begin(), want.end(), [&](const Record& x, const Record& y) { return digit(x) < digit(y); });
      }
      ASSERT_EQ(out.size(), want.size());
      for(std::size_t i = 0; i < out.size(); ++i) ASSERT_EQ(out[i].serial, want[i].serial) << "bucket " << drained;
      ASSERT_TRUE(buckets.empty(drained));
      expected[drained].clear();
      if(random.get_int(0, 3) != 0) ++drained;   // else the drained bucket is filled again
    }
    ASSERT_EQ(buckets.number_of_buckets(), expected.size());
    for(std::size_t b = drained; b < expected.size(); ++b) ASSERT_EQ(buckets.size(b), expected[b].size());
    buckets.clear();
    ASSERT_EQ(buckets.number_of_buckets(), 0u);
  }
}

// ------------------------------------------------------------------ oracle-free

// On CGAL's axis-aligned cylinder every window end runs exactly through the vertices of the
// source's generator line, and the border circle develops into a straight line through the
// source: those vertices were never given a distance (49 of 1200 left at +infinity) until
// windows that graze an apex relaxed it.
TEST(Exact_geodesics, every_vertex_of_a_connected_mesh_is_reached)
{
  const Mesh& m = cached_mesh("cylinder");
  for(std::size_t s : {std::size_t(0), std::size_t(8), std::size_t(600), std::size_t(1199)}) {
    std::vector<double> d(num_vertices(m));
    SMGD::exact_geodesic_distances(m, CGAL::make_property_map(d), Mesh::Vertex_index(Mesh::size_type(s)));
    std::size_t unreached = 0;
    for(double x : d) unreached += !std::isfinite(x);
    EXPECT_EQ(unreached, 0u) << "source " << s;
  }
}

// Two fans meeting at one vertex (a bow tie: two triangles sharing only vertex 0, and the same
// with a second fan of two triangles): vertex stars are walked around each vertex, with a list
// for such vertices, and a path from one fan to the other passes through the shared vertex.
TEST(Exact_geodesics, paths_cross_a_vertex_shared_by_two_fans)
{
  Mesh m;
  const double h = std::sqrt(3.) / 2;
  const Mesh::Vertex_index v0 = m.add_vertex(Point(0, 0, 0)), v1 = m.add_vertex(Point(1, 0, 0)),
                           v2 = m.add_vertex(Point(0.5, h, 0)), v3 = m.add_vertex(Point(-1, 0, 0)),
                           v4 = m.add_vertex(Point(-0.5, -h, 0)), v5 = m.add_vertex(Point(0.5, -h, 0.3));
  ASSERT_NE(m.add_face(v0, v1, v2), Mesh::null_face());
  ASSERT_NE(m.add_face(v0, v3, v4), Mesh::null_face());
  std::vector<double> d(num_vertices(m));
  SMGD::exact_geodesic_distances(m, CGAL::make_property_map(d), v1);
  EXPECT_NEAR(d[v0], 1., 1e-15);
  EXPECT_NEAR(d[v2], 1., 1e-15);
  EXPECT_NEAR(d[v3], 2., 1e-15);   // through v0
  EXPECT_NEAR(d[v4], 2., 1e-15);
  EXPECT_TRUE(std::isinf(d[v5]));  // no face
  // the second fan grows to two triangles (v0 then has fans of 1 and 2 faces)
  ASSERT_NE(m.add_face(v0, v4, v5), Mesh::null_face());
  std::vector<double> e(num_vertices(m));
  SMGD::exact_geodesic_distances(m, CGAL::make_property_map(e), v2);
  const double d05 = std::sqrt(CGAL::squared_distance(m.point(v0), m.point(v5)));
  EXPECT_NEAR(e[v0], 1., 1e-15);
  EXPECT_NEAR(e[v3], 2., 1e-15);
  EXPECT_NEAR(e[v5], 1. + d05, 1e-15);
  // the same through the array interface, the fans given in another order
  SMGD::internal::Intrinsic_mesh im;
  const std::vector<std::array<SMGD::internal::Index, 3> > corners = {{0, 3, 4}, {0, 1, 2}};
  const SMGD::internal::Index no = SMGD::internal::null_index;
  im.build(5, corners, std::vector<SMGD::internal::Index>(6, no), std::vector<double>(6, 1.));
  SMGD::internal::Xin_Wang_propagation engine(im);
  engine.add_vertex_source(1, 0);
  engine.propagate();
  EXPECT_NEAR(engine.distance(0), 1., 1e-15);
  EXPECT_NEAR(engine.distance(3), 2., 1e-15);
  EXPECT_NEAR(engine.distance(4), 2., 1e-15);
  EXPECT_TRUE(im.is_saddle(0));
  EXPECT_FALSE(im.is_saddle(3));
}

TEST(Exact_geodesics, flat_domain_gives_euclidean_distances)
{
  const Mesh m = smgd_support::flat_jittered_grid<Point>(30, 3);
  const double diag = bbox_diagonal(m);
  Geodesics g(m);
  const vertex_descriptor s(137);
  g.add_source(s);
  for(vertex_descriptor v : vertices(m))
    ASSERT_TRUE(close(g.distance(v), std::sqrt(CGAL::squared_distance(m.point(v), m.point(s))), diag))
      << "vertex " << std::size_t(v);

  // a source inside a face, and one on an edge
  for(const std::array<double, 3>& w : {std::array<double, 3>{{0.2, 0.3, 0.5}}, std::array<double, 3>{{0.4, 0.6, 0.}}}) {
    g.clear_sources();
    const Face_location loc(face_descriptor(500), w);
    g.add_source(loc);
    const Point p = g.point(loc);
    for(vertex_descriptor v : vertices(m))
      ASSERT_TRUE(close(g.distance(v), std::sqrt(CGAL::squared_distance(m.point(v), p)), diag))
        << "vertex " << std::size_t(v);
  }
}

// multi-source Dijkstra along the edges: an upper bound of the geodesic distance
std::vector<double> edge_path_distances(const Mesh& m, const std::vector<vertex_descriptor>& sources)
{
  std::vector<double> d(num_vertices(m), inf);
  typedef std::pair<double, vertex_descriptor> E;
  std::priority_queue<E, std::vector<E>, std::greater<E> > q;
  for(vertex_descriptor s : sources) { d[s] = 0; q.push(E(0, s)); }
  while(!q.empty()) {
    E e = q.top(); q.pop();
    if(e.first > d[e.second]) continue;
    for(auto h : CGAL::halfedges_around_target(e.second, m)) {
      vertex_descriptor u = source(h, m);
      const double nd = e.first + std::sqrt(CGAL::squared_distance(m.point(u), m.point(e.second)));
      if(nd < d[u]) { d[u] = nd; q.push(E(nd, u)); }
    }
  }
  return d;
}

TEST(Exact_geodesics, between_straight_line_and_edge_paths)
{
  for(const char* name : {"knot1", "mech-holes-shark"}) {
    const Mesh& m = cached_mesh(name);
    const double diag = bbox_diagonal(m);
    const std::vector<vertex_descriptor> src = random_vertices(m, 1, 11);
    Geodesics g(m);
    g.add_sources(src);
    const std::vector<double> upper = edge_path_distances(m, src);
    std::size_t strictly_shorter = 0;
    for(vertex_descriptor v : vertices(m)) {
      const double d = g.distance(v);
      const double lower = std::sqrt(CGAL::squared_distance(m.point(v), m.point(src[0])));
      EXPECT_GE(d, lower - 1e-12 * diag) << name << " vertex " << std::size_t(v);
      EXPECT_LE(d, upper[v] + 1e-12 * diag) << name << " vertex " << std::size_t(v);
      if(d < upper[v] * (1 - 1e-6)) ++strictly_shorter;
    }
    // geodesics cut across faces: most vertices are strictly nearer than along edges
    EXPECT_GT(strictly_shorter, num_vertices(m) / 2) << name;
  }
}

TEST(Exact_geodesics, symmetric_and_triangle_inequality)
{
  const Mesh& m = cached_mesh("knot1");
  const double diag = bbox_diagonal(m);
  const std::vector<vertex_descriptor> pts = random_vertices(m, 12, 5);
  Geodesics g(m);
  std::vector<std::vector<double> > d(pts.size(), std::vector<double>(pts.size()));
  for(std::size_t i = 0; i < pts.size(); ++i) {
    g.clear_sources();
    g.add_source(pts[i]);
    for(std::size_t j = 0; j < pts.size(); ++j) d[i][j] = g.distance(pts[j]);
  }
  for(std::size_t i = 0; i < pts.size(); ++i)
    for(std::size_t j = 0; j < pts.size(); ++j) {
      EXPECT_TRUE(close(d[i][j], d[j][i], diag)) << i << " " << j << ": " << d[i][j] << " vs " << d[j][i];
      for(std::size_t k = 0; k < pts.size(); ++k)
        EXPECT_LE(d[i][k], d[i][j] + d[j][k] + 1e-12 * diag);
    }
}

TEST(Exact_geodesics, invariant_under_rigid_motion_and_scaling)
{
  const Mesh& base = cached_mesh("elephant");
  const std::vector<vertex_descriptor> src = random_vertices(base, 5, 17);
  Geodesics g0(base);
  g0.add_sources(src);
  const double c = std::cos(0.7), s = std::sin(0.7);
  // (1e-40 and 1e40 lie beyond float range: the propagation's float bounds are relative to the
  // mesh's size)
  for(double scale : {1e-40, 1e-6, 1.0, 1e6, 1e40}) {
    Mesh m = base;
    for(vertex_descriptor v : vertices(m)) {
      const Point& p = base.point(v);
      // rotation about z, then about x, scaling, translation
      const double x = c * p.x() - s * p.y(), y = s * p.x() + c * p.y(), z = p.z();
      const double y2 = c * y - s * z, z2 = s * y + c * z;
      m.point(v) = Point(scale * x + 3 * scale, scale * y2 - 7 * scale, scale * z2 + 0.5 * scale);
    }
    Geodesics g(m);
    g.add_sources(src);
    for(vertex_descriptor v : vertices(m)) {
      ASSERT_NEAR(g.distance(v) / scale, g0.distance(v), 1e-9 * g0.distance(v) + 1e-12 * bbox_diagonal(base))
        << "scale " << scale << " vertex " << std::size_t(v);
      ASSERT_EQ(g.nearest_source(v), g0.nearest_source(v));
    }
  }
}

TEST(Exact_geodesics, intrinsic_input_equals_point_input)
{
  const Mesh& m = cached_mesh("mech-holes-shark");
  std::vector<double> len(num_edges(m));
  for(auto e : edges(m))
    len[e] = std::sqrt(CGAL::squared_distance(m.point(source(e, m)), m.point(target(e, m))));
  auto elm_by_edge = boost::make_function_property_map<Mesh::Edge_index>(
    [&](Mesh::Edge_index e) { return len[std::size_t(e)]; });
  const std::vector<vertex_descriptor> src = random_vertices(m, 20, 23);

  std::vector<double> d_points(num_vertices(m)), d_lengths(num_vertices(m));
  std::vector<std::size_t> l_points(num_vertices(m)), l_lengths(num_vertices(m));
  SMGD::exact_geodesic_distances(m, CGAL::make_property_map(d_points), src,
                                 SMGD::parameters::nearest_source_map(CGAL::make_property_map(l_points)));
  SMGD::exact_geodesic_distances(
    m, CGAL::make_property_map(d_lengths), src,
    SMGD::parameters::edge_length_map(SMGD::parameters::nearest_source_map(CGAL::make_property_map(l_lengths)),
                                      elm_by_edge));
  for(vertex_descriptor v : vertices(m)) {
    EXPECT_EQ(d_points[v], d_lengths[v]);
    EXPECT_EQ(l_points[v], l_lengths[v]);
    EXPECT_LT(l_points[v], src.size());
  }
}

// the faces a location belongs to: one inside a face, two on an edge, all around a vertex
std::set<face_descriptor> faces_containing(const Mesh& m, const Face_location& l)
{
  const auto corner = corners(m, l.first);
  std::vector<int> nonzero;
  for(int i = 0; i < 3; ++i) if(l.second[i] > 1e-14) nonzero.push_back(i);
  std::set<face_descriptor> out;
  if(nonzero.size() == 1) {
    for(auto f : CGAL::faces_around_target(halfedge(corner[nonzero[0]], m), m))
      if(f != Mesh::null_face()) out.insert(f);
  } else if(nonzero.size() == 2) {
    auto h = CGAL::halfedge(corner[nonzero[0]], corner[nonzero[1]], m);
    out.insert(l.first);
    if(h.second) {
      if(!is_border(h.first, m)) out.insert(face(h.first, m));
      if(!is_border(opposite(h.first, m), m)) out.insert(face(opposite(h.first, m), m));
    }
  } else {
    out.insert(l.first);
  }
  return out;
}

TEST(Exact_geodesics, traced_paths_have_the_geodesic_length)
{
  const Mesh& m = cached_mesh("knot1");
  const double diag = bbox_diagonal(m);
  Geodesics g(m);
  const std::vector<Face_location> src = random_face_points(m, 3, 29);
  g.add_sources(src);
  g.add_source(vertex_descriptor(77));
  std::vector<Face_location> queries = random_face_points(m, 40, 31);
  // vertices, as corners of faces
  for(vertex_descriptor v : random_vertices(m, 40, 37)) {
    const face_descriptor f = face(halfedge(v, m), m);
    Face_location q(f, {{0, 0, 0}});
    const auto c = corners(m, f);
    for(int i = 0; i < 3; ++i) if(c[i] == v) q.second[i] = 1;
    queries.push_back(q);
  }
  for(const Face_location& q : queries) {
    const auto dn = g.distance_and_nearest_source(q);
    std::vector<Face_location> path;
    g.shortest_path_locations(q, std::back_inserter(path));
    ASSERT_GE(path.size(), 2u);
    // the polyline through the 3D points has the geodesic length
    double length = 0;
    for(std::size_t i = 1; i < path.size(); ++i) {
      length += std::sqrt(CGAL::squared_distance(g.point(path[i - 1]), g.point(path[i])));
      // consecutive points lie in a common face: each segment is on the surface
      const std::set<face_descriptor> a = faces_containing(m, path[i - 1]), b = faces_containing(m, path[i]);
      bool share = false;
      for(face_descriptor f : a) share = share || b.count(f) > 0;
      EXPECT_TRUE(share) << "path step " << i << " jumps between faces that do not touch";
    }
    EXPECT_TRUE(close(length, dn.first, diag)) << "path length " << length << " vs distance " << dn.first;
    // starts at the query and ends at the nearest source
    EXPECT_LT(CGAL::squared_distance(g.point(path.front()), g.point(q)), CGAL::square(1e-12 * diag));
    const Point end = g.point(path.back());
    const Point expected = dn.second < src.size() ? g.point(src[dn.second]) : m.point(vertex_descriptor(77));
    EXPECT_LT(std::sqrt(CGAL::squared_distance(end, expected)), 1e-9 * diag);
  }
}

TEST(Exact_geodesics, vertex_paths_end_at_the_nearest_source)
{
  const Mesh& m = cached_mesh("mech-holes-shark");
  const double diag = bbox_diagonal(m);
  const std::vector<vertex_descriptor> src = random_vertices(m, 4, 59);
  Geodesics g(m);
  g.add_sources(src);
  for(vertex_descriptor v : random_vertices(m, 60, 61)) {
    std::vector<Point> pts;
    g.shortest_path_points(v, std::back_inserter(pts));
    ASSERT_GE(pts.size(), 1u);
    double length = 0;
    for(std::size_t i = 1; i < pts.size(); ++i) length += std::sqrt(CGAL::squared_distance(pts[i - 1], pts[i]));
    EXPECT_TRUE(close(length, g.distance(v), diag)) << length << " vs " << g.distance(v);
    EXPECT_LT(std::sqrt(CGAL::squared_distance(pts.front(), m.point(v))), 1e-12 * diag);
    EXPECT_LT(std::sqrt(CGAL::squared_distance(pts.back(), m.point(src[g.nearest_source(v)]))), 1e-9 * diag);
  }
}

TEST(Exact_geodesics, point_queries_match_SMSP)
{
  const Mesh& m = cached_mesh("mech-holes-shark");
  const double diag = bbox_diagonal(m);
  const std::vector<vertex_descriptor> src = random_vertices(m, 7, 41);
  Geodesics g(m);
  g.add_sources(src);
  SMSP smsp(m);
  for(vertex_descriptor v : src) smsp.add_source_point(v);
  for(const Face_location& q : random_face_points(m, 300, 43)) {
    const double ref = smsp.shortest_distance_to_source_points(
      q.first, SMSP::Barycentric_coordinates{{q.second[0], q.second[1], q.second[2]}}).first;
    EXPECT_TRUE(close(g.distance_and_nearest_source(q).first, ref, diag));
  }
}

TEST(Exact_geodesics, stop_radius_and_targets)
{
  const Mesh& m = cached_mesh("elephant");
  const std::vector<vertex_descriptor> src = random_vertices(m, 3, 47);
  Geodesics full(m);
  full.add_sources(src);
  full.propagate();
  const std::size_t full_windows = full.statistics().windows_created;
  std::vector<double> all;
  for(vertex_descriptor v : vertices(m)) all.push_back(full.distance(v));
  std::vector<double> sorted = all;
  std::sort(sorted.begin(), sorted.end());
  const double radius = sorted[sorted.size() / 4];

  std::vector<double> d(num_vertices(m));
  std::vector<std::size_t> l(num_vertices(m));
  SMGD::exact_geodesic_distances(m, CGAL::make_property_map(d), src,
                                 SMGD::parameters::max_distance(
                                   SMGD::parameters::nearest_source_map(CGAL::make_property_map(l)), radius));
  std::size_t inside = 0;
  for(vertex_descriptor v : vertices(m)) {
    if(all[v] <= radius) { EXPECT_EQ(d[v], all[v]); EXPECT_EQ(l[v], full.nearest_source(v)); ++inside; }
    else { EXPECT_EQ(d[v], inf); EXPECT_EQ(l[v], std::size_t(-1)); }
  }
  EXPECT_GT(inside, 0u);

  Geodesics bounded(m);
  bounded.add_sources(src);
  bounded.set_max_distance(radius);
  bounded.propagate();
  // the run costs only what the radius covers
  EXPECT_LT(bounded.statistics().windows_created, full_windows / 2);
  // point queries beyond the radius are unreached, those within it final (face centroids)
  std::size_t within = 0;
  for(auto f : faces(m)) {
    const Face_location c(f, {{1. / 3, 1. / 3, 1. / 3}});
    const double dp = bounded.distance_and_nearest_source(c).first;
    const double full_dp = full.distance_and_nearest_source(c).first;
    if(dp == inf) { EXPECT_GT(full_dp, radius * (1 - 1e-12)); continue; }
    ++within;
    EXPECT_NEAR(dp, full_dp, 1e-12 * full_dp);
  }
  EXPECT_GT(within, 0u);

  // targets: exact where asked, and the run stops early
  const std::vector<vertex_descriptor> targets = random_vertices(m, 3, 53);
  Geodesics t(m);
  t.add_sources(src);
  t.set_target_vertices(targets);
  for(vertex_descriptor v : targets) EXPECT_EQ(t.distance(v), all[v]);
  EXPECT_LT(t.statistics().windows_created, full_windows);

  // targets next to a source: the run stops long before the full propagation
  Geodesics near(m);
  near.add_source(src[0]);
  std::vector<vertex_descriptor> ring;
  for(auto h : CGAL::halfedges_around_target(src[0], m)) ring.push_back(source(h, m));
  near.set_target_vertices(ring);
  for(vertex_descriptor v : ring) EXPECT_GT(near.distance(v), 0.);
  Geodesics one(m);
  one.add_source(src[0]);
  one.propagate();
  EXPECT_LT(near.statistics().windows_created * 20, one.statistics().windows_created);
  for(vertex_descriptor v : ring) EXPECT_EQ(near.distance(v), one.distance(v));
  for(vertex_descriptor v : vertices(m)) {
    const double dv = t.distance(v);
    EXPECT_TRUE(dv == inf || dv == all[v]) << "a reported distance must be final";
  }
}

// A target run drops the windows and vertex events beyond the targets' distance bound once every
// target is reached, and then reports only what is nearer than the smallest key it dropped.  The
// shape the evolution asks for: one source, the vertices a few rings away as targets (several
// directions, unequal distances), on a mesh with borders and one with holes through it.
TEST(Exact_geodesics, target_runs_report_only_final_distances)
{
  for(const char* name : {"mech-holes-shark", "knot1"}) {
    const Mesh& m = cached_mesh(name);
    const std::vector<vertex_descriptor> src = random_vertices(m, 12, 61);
    for(std::size_t k = 0; k < src.size(); ++k) {
      Geodesics one(m);
      one.add_source(src[k]);
      one.propagate();
      // targets: some vertices 2 to 6 rings away (breadth-first rings)
      std::vector<int> ring(num_vertices(m), -1);
      std::vector<vertex_descriptor> layer{src[k]}, targets;
      ring[src[k]] = 0;
      for(int r = 1; r <= 6 && !layer.empty(); ++r) {
        std::vector<vertex_descriptor> next;
        for(vertex_descriptor v : layer)
          for(auto h : CGAL::halfedges_around_target(v, m)) {
            const vertex_descriptor w = source(h, m);
            if(ring[w] < 0) { ring[w] = r; next.push_back(w); }
          }
        for(std::size_t i = 0; i < next.size(); i += 3 + std::size_t(r + k) % 4)
          if(r >= 2) targets.push_back(next[i]);
        layer.swap(next);
      }
      ASSERT_FALSE(targets.empty());
      Geodesics t(m);
      t.add_source(src[k]);
      t.set_target_vertices(targets);
      for(vertex_descriptor v : targets) EXPECT_EQ(t.distance(v), one.distance(v)) << name << " source " << k;
      std::size_t reported = 0;
      for(vertex_descriptor v : vertices(m)) {
        const double dv = t.distance(v);
        if(dv != inf) ++reported;
        EXPECT_TRUE(dv == inf || dv == one.distance(v)) << name << ": a reported distance must be final";
      }
      // the run stopped near the targets: far less than the whole mesh is reported
      EXPECT_LT(reported * 4, num_vertices(m)) << name;
      EXPECT_LT(t.statistics().windows_created * 4, one.statistics().windows_created) << name;
      // and so do point queries (they keep the windows: a run of its own), at face centroids
      std::size_t finite_points = 0;
      for(auto f : faces(m)) {
        const Face_location c(f, {{1. / 3, 1. / 3, 1. / 3}});
        const double dp = t.distance_and_nearest_source(c).first;
        if(dp == inf) continue;
        ++finite_points;
        const double full = one.distance_and_nearest_source(c).first;
        EXPECT_NEAR(dp, full, 1e-12 * full) << name << ": a reported point distance must be final";
      }
      EXPECT_GT(finite_points, 0u) << name;
    }
  }
}

TEST(Exact_geodesics, polyhedron_gives_the_same_result)
{
  typedef CGAL::Polyhedron_3<K> Polyhedron;
  const Mesh& m = cached_mesh("blobby_3cc");
  Polyhedron p;
  smgd_support::read_mesh("blobby_3cc", p);
  ASSERT_EQ(num_vertices(p), num_vertices(m));
  // both read the file in order: the i-th vertex is the same point
  std::vector<Polyhedron::Vertex_handle> pv;
  for(auto v : vertices(p)) pv.push_back(v);
  std::vector<std::size_t> src_idx = {3, 500, 1200, 1700};
  std::vector<vertex_descriptor> sm_src;
  std::vector<Polyhedron::Vertex_handle> p_src;
  for(std::size_t i : src_idx) { sm_src.push_back(vertex_descriptor(i)); p_src.push_back(pv[i]); }

  std::vector<double> dm(num_vertices(m));
  SMGD::exact_geodesic_distances(m, CGAL::make_property_map(dm), sm_src);
  std::map<Polyhedron::Vertex_handle, double> dp_map;
  std::map<Polyhedron::Vertex_handle, std::size_t> lp_map;
  SMGD::exact_geodesic_distances(p, boost::make_assoc_property_map(dp_map), p_src,
                                 SMGD::parameters::nearest_source_map(boost::make_assoc_property_map(lp_map)));
  std::size_t unreachable = 0;
  for(std::size_t i = 0; i < pv.size(); ++i) {
    EXPECT_DOUBLE_EQ(dp_map[pv[i]], dm[i]) << "vertex " << i;
    if(dm[i] == inf) { ++unreachable; EXPECT_EQ(lp_map[pv[i]], std::size_t(-1)); }
  }
  EXPECT_EQ(dp_map.size(), num_vertices(p));
  // with 4 sources on 3 components all vertices are reached only if every component has one
  (void)unreachable;
}

TEST(Exact_geodesics, bad_input_is_refused_with_a_message)
{
  // a quad mesh
  Mesh quad;
  CGAL::make_grid(3, 3, quad, false);
  std::vector<double> d(num_vertices(quad));
  std::vector<vertex_descriptor> one(1, vertex_descriptor(0));
  try {
    SMGD::exact_geodesic_distances(quad, CGAL::make_property_map(d), one);
    ADD_FAILURE() << "a quad mesh was accepted";
  } catch(const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("not a triangle mesh"), std::string::npos) << e.what();
  }

  const Mesh& m = cached_mesh("elephant");
  std::vector<double> dm(num_vertices(m));
  const std::vector<vertex_descriptor> none;
  EXPECT_THROW(SMGD::exact_geodesic_distances(m, CGAL::make_property_map(dm), none), std::invalid_argument);
  const std::vector<vertex_descriptor> outside(1, vertex_descriptor(num_vertices(m) + 5));
  EXPECT_THROW(SMGD::exact_geodesic_distances(m, CGAL::make_property_map(dm), outside), std::invalid_argument);
  Geodesics g(m);
  EXPECT_THROW(g.add_source(Face_location(face_descriptor(0), {{0.5, 0.6, 0.1}})), std::invalid_argument);
  EXPECT_THROW(g.add_source(Face_location(face_descriptor(0), {{1.5, -0.5, 0.}})), std::invalid_argument);
  EXPECT_THROW(g.add_source(Face_location(face_descriptor(num_faces(m)), {{1, 0, 0}})), std::invalid_argument);
  EXPECT_THROW(g.propagate(), std::invalid_argument);  // still no source
  EXPECT_THROW(g.set_max_distance(-1.), std::invalid_argument);
}

TEST(Exact_geodesics, face_location_at_a_vertex_equals_the_vertex_source)
{
  const Mesh& m = cached_mesh("cow");
  const face_descriptor f(100);
  const vertex_descriptor v = target(halfedge(f, m), m);  // corner 1
  Geodesics a(m), b(m);
  a.add_source(v);
  b.add_source(Face_location(f, {{0, 1, 0}}));
  for(vertex_descriptor u : vertices(m)) ASSERT_EQ(a.distance(u), b.distance(u));
}

} // namespace

namespace {

// The ICH scheme (one window at a time, the paper's order) stays available as the
// reference mode of the engine, beside the batched and bucketed schemes: all
// give the distances of the default scheme, which the tests above check
// against SMSP (the labels may differ only at ties).
TEST(Exact_geodesics, all_propagation_schemes_agree)
{
  namespace I = SMGD::internal;
  typedef I::Xin_Wang_propagation P;
  for(const char* name : {"elephant", "mech-holes-shark", "handle", "blobby_3cc"}) {
    const Mesh& m = cached_mesh(name);
    const double diag = bbox_diagonal(m);
    I::Intrinsic_mesh im;
    build_euclidean_intrinsic_mesh(m, im);
    for(bool face_sources : {false, true}) {
      P reference(im), ich(im), batched(im), bucketed(im), wide(im);
      ich.set_algorithm(P::ICH);
      batched.set_algorithm(P::EDGE_BATCHED);
      bucketed.set_algorithm(P::BUCKETED);
      wide.set_algorithm(P::BUCKETED);
      wide.set_bucket_width_factor(10);
      std::vector<P*> all = {&reference, &ich, &batched, &bucketed, &wide};
      if(face_sources) {
        const std::vector<Face_location> fs = random_face_points(m, 300, 71);
        for(std::size_t i = 0; i < fs.size(); ++i)
          for(P* p : all)
            p->add_face_source(I::Index(std::size_t(fs[i].first)), fs[i].second[0], fs[i].second[1], fs[i].second[2], I::Index(i));
      } else {
        const std::vector<vertex_descriptor> vs = random_vertices(m, 30, 73);
        for(std::size_t i = 0; i < vs.size(); ++i)
          for(P* p : all) p->add_vertex_source(I::Index(std::size_t(vs[i])), I::Index(i));
      }
      for(P* p : all) p->propagate();
      for(std::size_t k = 1; k < all.size(); ++k)
        for(vertex_descriptor v : vertices(m))
          ASSERT_TRUE(close(all[k]->distance(I::Index(std::size_t(v))), reference.distance(I::Index(std::size_t(v))), diag))
            << name << " scheme " << k << " vertex " << std::size_t(v);
    }
  }
}

// A saddle vertex reached along a known direction puts windows only over the part of its
// opposite edges that its shadow sector sees (Xin_Wang_propagation::set_saddle_sectors()): faces
// outside it get none, faces partly inside a trimmed one.  The distances are those of the
// runs that emit into all its faces, with fewer windows.  Real meshes with many saddles, one
// and 30 vertex sources, the default scheme and ICH.  Tolerance: close(), 1e-9 relative (the
// two runs keep different windows, which may round a distance differently).
TEST(Exact_geodesics, saddles_emit_only_into_their_shadow_sector)
{
  namespace I = SMGD::internal;
  typedef I::Xin_Wang_propagation P;
  for(int k = 0; k <= 100000; ++k) {
    const double angle = CGAL_PI * k / 100000, r = 0.5 + (k % 7);
    EXPECT_NEAR(I::Intrinsic_mesh::approximate_angle(r * std::cos(angle), r * std::sin(angle)), angle, 2e-5) << angle;
  }
  for(const char* name : {"armadillo", "elephant", "mech-holes-shark", "knot1"}) {
    const Mesh& m = cached_mesh(name);
    const double diag = bbox_diagonal(m);
    I::Intrinsic_mesh im;
    build_euclidean_intrinsic_mesh(m, im);
    // the angles the sectors use: each corner within 2e-5 of its arc cosine
    // (Intrinsic_mesh::approximate_angle(); the sectors' margin is 1e-3), and around an
    // interior saddle more than 2 pi
    std::size_t saddles = 0;
    for(std::size_t v = 0; v < im.number_of_vertices(); ++v) {
      const I::Index vi = I::Index(v);
      if(!im.is_interior_saddle(vi)) continue;
      ++saddles;
      double sum = 0;
      std::size_t corners = 0;
      im.for_each_outgoing(vi, [&](I::Index h) {
        const double a = im.length(h), b = im.length(I::Intrinsic_mesh::prev(h)), c = im.length(I::Intrinsic_mesh::next(h));
        const double exact = std::acos(std::max(-1., std::min(1., (a * a + b * b - c * c) / (2 * a * b))));
        EXPECT_NEAR(im.corner_angle_at(h), exact, 2e-5) << name << " vertex " << v;
        sum += im.corner_angle_at(h);
        ++corners;
      });
      EXPECT_NEAR(sum, im.angle_sum(vi), 2e-5 * double(corners)) << name << " vertex " << v;
      EXPECT_GT(im.angle_sum(vi), 2 * CGAL_PI) << name << " vertex " << v;
    }
    EXPECT_GT(saddles, im.number_of_vertices() / 10) << name;
    for(P::Algorithm algorithm : {P::BUCKETED, P::ICH})
      for(std::size_t sources : {std::size_t(1), std::size_t(30)}) {
        P sector(im), all(im);
        all.set_saddle_sectors(false);
        for(P* p : {&sector, &all}) {
          p->set_algorithm(algorithm);
          const std::vector<vertex_descriptor> vs = random_vertices(m, sources, 79);
          for(std::size_t i = 0; i < vs.size(); ++i) p->add_vertex_source(I::Index(std::size_t(vs[i])), I::Index(i));
          p->propagate();
        }
        for(vertex_descriptor v : vertices(m))
          ASSERT_TRUE(close(sector.distance(I::Index(std::size_t(v))), all.distance(I::Index(std::size_t(v))), diag))
            << name << " sources " << sources << " vertex " << std::size_t(v);
        EXPECT_LT(sector.statistics().windows_created, all.statistics().windows_created) << name;
      }
  }
}

// A target run pruned by a lower bound of the distance to the targets and an upper bound of
// theirs (Xin_Wang_propagation::set_target_pruning()) gives the targets the distances of the
// same run unpruned, in every propagation scheme, and explores less.  Real meshes; per trial a
// random source and a cluster of targets (a vertex and its ring) several edges away; the lower
// bound is the straight-line distance, or the exact geodesic distance to the targets (from a
// run from all of them: the tightest there is, which leaves little more than the shortest
// paths); the upper bound is the unpruned run's largest target distance (as tight as a bound
// can be) or 1.2 times it.  Distances equal to 1e-12 relative (the pruned run keeps a subset of
// the windows, which can round a distance otherwise).
TEST(Exact_geodesics, pruned_target_runs_keep_the_target_distances)
{
  namespace I = SMGD::internal;
  typedef I::Xin_Wang_propagation P;
  std::size_t trials = 0, windows_full = 0, windows_pruned = 0;
  for(const char* name : {"armadillo", "mech-holes-shark", "handle"}) {
    const Mesh& m = cached_mesh(name);
    I::Intrinsic_mesh im;
    build_euclidean_intrinsic_mesh(m, im);
    const std::vector<vertex_descriptor> sources = random_vertices(m, 12, 91);
    const std::vector<vertex_descriptor> centres = random_vertices(m, 60, 93);
    for(P::Algorithm a : {P::ICH, P::EDGE_BATCHED, P::BUCKETED}) {
      P full(im), pruned(im);
      full.set_algorithm(a);
      pruned.set_algorithm(a);
      for(std::size_t k = 0; k < sources.size(); ++k) {
        const I::Index s = I::Index(std::size_t(sources[k]));
        // a centre 3 to 12 mean edges away
        std::vector<I::Index> targets;
        full.clear();
        full.add_vertex_source(s, 0);
        full.propagate();
        for(vertex_descriptor c : centres) {
          const double d = full.distance(I::Index(std::size_t(c)));
          if(d > 3 * im.mean_edge_length() && d < 12 * im.mean_edge_length()) {
            targets.push_back(I::Index(std::size_t(c)));
            for(vertex_descriptor w : CGAL::vertices_around_target(c, m)) targets.push_back(I::Index(std::size_t(w)));
            break;
          }
        }
        if(targets.empty()) continue;
        std::sort(targets.begin(), targets.end());
        targets.erase(std::unique(targets.begin(), targets.end()), targets.end());
        full.clear();
        full.add_vertex_source(s, 0);
        full.set_target_vertices(targets);
        full.propagate();
        double largest = 0;
        for(I::Index t : targets) largest = std::max(largest, full.distance(t));
        ASSERT_TRUE(std::isfinite(largest));
        const std::function<double(I::Index)> straight = [&](I::Index v) {
          double least = std::numeric_limits<double>::infinity();
          for(I::Index t : targets)
            least = std::min(least, CGAL::squared_distance(m.point(vertex_descriptor(v)), m.point(vertex_descriptor(t))));
          return std::sqrt(least);
        };
        P from_targets(im);
        for(I::Index t : targets) from_targets.add_vertex_source(t, 0);
        from_targets.propagate();
        const std::function<double(I::Index)> geodesic = [&](I::Index v) {
          const double d = from_targets.distance(v);
          return std::isfinite(d) ? d : 0.;   // (another component: no bound)
        };
        for(const std::function<double(I::Index)>* to_targets : {&straight, &geodesic})
          for(double slack : {1., 1.2}) {
            pruned.clear();
            pruned.add_vertex_source(s, 0);
            pruned.set_target_vertices(targets);
            pruned.set_target_pruning(to_targets, largest * slack * (1 + 1e-12));
            pruned.propagate();
            for(I::Index t : targets)
              ASSERT_NEAR(pruned.distance(t), full.distance(t), 1e-12 * full.distance(t))
                << name << " scheme " << int(a) << " source " << s << " target " << t << " slack " << slack
                << (to_targets == &straight ? " straight" : " geodesic");
            EXPECT_EQ(pruned.settled_radius(), 0.);
            if(to_targets == &straight) {
              windows_full += full.statistics().windows_created;
              windows_pruned += pruned.statistics().windows_created;
            }
            ++trials;
          }
      }
    }
  }
  EXPECT_GT(trials, 100u);
  // the point of it: a pruned run explores much less (measured with the straight-line bound:
  // 28 % of the windows)
  EXPECT_LT(double(windows_pruned), 0.8 * double(windows_full));
  std::printf("%zu pruned target runs: %zu windows against %zu unpruned\n", trials, windows_pruned, windows_full);
}

// Two faces glued along all three edges (a pillow).  With a needle the two
// sharp corners form a cone of total angle ~4 w; a window passing it winds
// ~pi / (4 w) times, so a zero-height pillow (w = 0, found by the fuzzer) ran
// forever.  Below 1e-4 rad the faces count as degenerate (paths along edges);
// above it the propagation runs and stays exact.  Expected distances: the
// pillow is flat, so they are the edge lengths.
TEST(Exact_geodesics, pillows_of_needles_and_caps_end_with_edge_distances)
{
  namespace I = SMGD::internal;
  typedef I::Xin_Wang_propagation P;
  struct Pillow { double w; bool cap; };
  for(const Pillow pillow : {Pillow{1e-10, false}, Pillow{1e-8, false}, Pillow{4e-5, false}, Pillow{1e-2, false},
                             Pillow{0., true}}) {
    Mesh m;
    // cap: the third corner on the long edge (zero height, angles 0, 0, pi)
    const vertex_descriptor a = m.add_vertex(K::Point_3(0, 0, 0));
    const vertex_descriptor b = m.add_vertex(pillow.cap ? K::Point_3(2, 0, 0) : K::Point_3(1, -pillow.w, 0));
    const vertex_descriptor c = m.add_vertex(pillow.cap ? K::Point_3(1, 0, 0) : K::Point_3(1, pillow.w, 0));
    m.add_face(a, b, c);
    m.add_face(a, c, b);
    ASSERT_EQ(m.number_of_faces(), 2u);
    I::Intrinsic_mesh im;
    build_euclidean_intrinsic_mesh(m, im);
    const vertex_descriptor corner[3] = {a, b, c};
    for(P::Algorithm algorithm : {P::ICH, P::EDGE_BATCHED, P::BUCKETED}) {
      for(int s = 0; s < 3; ++s) {
        P p(im);
        p.set_algorithm(algorithm);
        p.add_vertex_source(I::Index(std::size_t(corner[s])), 0);
        p.propagate();
        for(int t = 0; t < 3; ++t) {
          const double expected = std::sqrt(CGAL::squared_distance(m.point(corner[s]), m.point(corner[t])));
          EXPECT_NEAR(p.distance(I::Index(std::size_t(corner[t]))), expected, 1e-12)
            << "w " << pillow.w << " cap " << pillow.cap << " algorithm " << int(algorithm) << " from " << s << " to " << t;
        }
      }
    }
  }
}

} // namespace
