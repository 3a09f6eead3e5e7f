// Copyright (c) 2026 The Surface_mesh_geodesic_Delaunay project contributors.
// All rights reserved.
//
// This file is part of Surface_mesh_geodesic_Delaunay, a CGAL-style third-party package
// built on CGAL; it is not part of CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : Surface_mesh_geodesic_Delaunay developers

// The package's plumbing: our own named parameters, one generic function instantiated on
// Surface_mesh and Polyhedron_3 loaded from real meshes, and the test data helper.

#include <CGAL/Surface_mesh_geodesic_Delaunay/parameters.h>
#include <CGAL/Surface_mesh_geodesic_Delaunay/vertex_angle_sums.h>
#include <CGAL/Surface_mesh_geodesic_Delaunay/internal/Polygon_soup_check.h>

#include <smgd_support/data.h>
#include "../examples/plain_off_reader.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/polygon_mesh_to_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Random.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/generators.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/property_map.h>

#include <boost/property_map/property_map.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <type_traits>
#include <unistd.h>
#include <vector>

namespace SMGD = CGAL::Surface_mesh_geodesic_Delaunay;
namespace GP = CGAL::Surface_mesh_geodesic_Delaunay::parameters;
namespace NP = CGAL::Surface_mesh_geodesic_Delaunay::internal_np;

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3                                          Point_3;
typedef CGAL::Surface_mesh<Point_3>                         Surface_mesh;
typedef CGAL::Polyhedron_3<K>                               Polyhedron;

namespace {

const double two_pi = 2. * CGAL_PI;

// ================================================================================================
// Named parameters
// ================================================================================================

// a stand-in for any property map: the NP machinery stores values, it does not look into them
struct Fake_map { int id; };

TEST(NamedParameters, OwnTagStartsAPackThatCgalMembersExtend)
{
  const auto np = GP::nearest_source_map(Fake_map{7}).vertex_point_map(Fake_map{3});
  const Fake_map nsm = CGAL::parameters::get_parameter(np, NP::nearest_source_map);
  const Fake_map vpm = CGAL::parameters::get_parameter(np, NP::vertex_point);   // CGAL's tag
  EXPECT_EQ(nsm.id, 7);
  EXPECT_EQ(vpm.id, 3);
  static_assert(std::is_same<decltype(np)::base,
                             CGAL::internal_np::Named_params_impl<
                               Fake_map, CGAL::internal_np::vertex_point_t,
                               CGAL::Named_function_parameters<Fake_map, NP::nearest_source_map_t> > >::value,
                "CGAL's member chains onto our pack");
}

TEST(NamedParameters, OwnTagAppendsToAnExistingPack)
{
  const auto np = GP::max_distance(GP::vertex_point_map(Fake_map{4}), 2.0);
  EXPECT_EQ(CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, NP::max_distance), -1.), 2.);
  EXPECT_EQ(CGAL::parameters::get_parameter(np, NP::vertex_point).id, 4);

  // appending to default_values(), and chaining CGAL members after an appended tag
  const auto np2 = GP::tolerance(GP::default_values(), 1e-3).number_of_iterations(12);
  EXPECT_EQ(CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np2, NP::tolerance), 0.), 1e-3);
  EXPECT_EQ(CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np2, NP::number_of_iterations), 0), 12);
}

TEST(NamedParameters, DefaultsApplyWhenATagIsAbsent)
{
  const auto np = GP::number_of_threads(3);
  EXPECT_EQ(CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, NP::number_of_threads), 1), 3);
  EXPECT_EQ(CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, NP::max_distance), -1.), -1.);
  EXPECT_EQ(CGAL::parameters::choose_parameter(
              CGAL::parameters::get_parameter(GP::default_values(), NP::tolerance), 0.5), 0.5);

  typedef std::remove_const_t<decltype(np)> Np;
  static_assert(!CGAL::parameters::is_default_parameter<Np, NP::number_of_threads_t>::value, "given");
  static_assert(CGAL::parameters::is_default_parameter<Np, NP::target_vertices_t>::value, "absent");
  static_assert(CGAL::parameters::is_default_parameter<Np, NP::edge_length_map_t>::value, "absent");
  static_assert(CGAL::parameters::is_default_parameter<Np, NP::vertex_site_map_t>::value, "absent");
  static_assert(CGAL::parameters::is_default_parameter<Np, NP::vertex_point_t>::value, "absent");
}

TEST(NamedParameters, EveryTagRoundTrips)
{
  const std::vector<int> targets{1, 2, 3};
  const auto np = GP::vertex_site_map(Fake_map{1})
                    .geom_traits(K());
  const auto all = GP::target_vertices(GP::edge_length_map(GP::nearest_source_map(np, Fake_map{2}), Fake_map{3}),
                                       targets);
  EXPECT_EQ(CGAL::parameters::get_parameter(all, NP::vertex_site_map).id, 1);
  EXPECT_EQ(CGAL::parameters::get_parameter(all, NP::nearest_source_map).id, 2);
  EXPECT_EQ(CGAL::parameters::get_parameter(all, NP::edge_length_map).id, 3);
  EXPECT_EQ(CGAL::parameters::get_parameter(all, NP::target_vertices), targets);
}

TEST(NamedParameters, LastDuplicateWins)
{
  const auto np = GP::tolerance(GP::tolerance(1.0), 2.0);
  EXPECT_EQ(CGAL::parameters::get_parameter(np, NP::tolerance), 2.0);
}

// Our tag names must not exist in CGAL: `cgal_pack.X(v)` would then compile and produce CGAL's
// tag, a different type that our functions silently ignore.  Re-checked at every CGAL upgrade.
#define SMGD_TEST_DETECT_CGAL_MEMBER(TAG, NAME)                                                \
  template <typename P, typename = void> struct Cgal_has_##NAME : std::false_type {};          \
  template <typename P>                                                                        \
  struct Cgal_has_##NAME<P, std::void_t<decltype(std::declval<const P&>().NAME(0))> >          \
    : std::true_type {};                                                                       \
  static_assert(!Cgal_has_##NAME<CGAL::parameters::Default_named_parameters>::value,           \
                "CGAL now has a named parameter '" #NAME "': rename ours");
CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_TAG_LIST(SMGD_TEST_DETECT_CGAL_MEMBER)
#undef SMGD_TEST_DETECT_CGAL_MEMBER

template <typename P, typename = void> struct Cgal_has_vertex_point_map : std::false_type {};
template <typename P>
struct Cgal_has_vertex_point_map<P, std::void_t<decltype(std::declval<const P&>().vertex_point_map(0))> >
  : std::true_type {};

TEST(NamedParameters, TagNamesDoNotCollideWithCgal)
{
  // the detector used by the static_asserts above does find CGAL's own members
  EXPECT_TRUE(Cgal_has_vertex_point_map<CGAL::parameters::Default_named_parameters>::value);
  EXPECT_FALSE(Cgal_has_max_distance<CGAL::parameters::Default_named_parameters>::value);
}

// ================================================================================================
// vertex_angle_sums(): the same generic function on Surface_mesh and Polyhedron_3
// ================================================================================================

TEST(CornerAngle, FromLengthsIsAccurateAndClamped)
{
  using SMGD::internal::corner_angle_from_lengths;
  EXPECT_NEAR(corner_angle_from_lengths(3., 4., 5.), CGAL_PI / 2., 1e-15);
  EXPECT_NEAR(corner_angle_from_lengths(1., 1., 1.), CGAL_PI / 3., 1e-15);
  // a needle: the law of cosines with acos would lose about half the digits here
  const double tiny = 1e-9;
  EXPECT_NEAR(corner_angle_from_lengths(1., 1., tiny) / tiny, 1., 1e-12);
  EXPECT_EQ(corner_angle_from_lengths(1., 1., 3.), CGAL_PI);     // opposite side too long
  EXPECT_EQ(corner_angle_from_lengths(1., 3., 1.), 0.);          // opposite side too short
  EXPECT_EQ(corner_angle_from_lengths(0., 1., 1.), 0.);          // zero-length side
}

template <typename Mesh>
std::vector<double> angle_sums_in_vertex_order(const Mesh& mesh)
{
  typedef typename boost::graph_traits<Mesh>::vertex_descriptor vertex_descriptor;
  std::map<vertex_descriptor, double> sums;
  SMGD::vertex_angle_sums(mesh, boost::make_assoc_property_map(sums));
  std::vector<double> result;
  for(vertex_descriptor v : vertices(mesh))
    result.push_back(sums.at(v));
  return result;
}

template <typename Mesh>
std::vector<Point_3> points_in_vertex_order(const Mesh& mesh)
{
  std::vector<Point_3> result;
  for(auto v : vertices(mesh))
    result.push_back(get(CGAL::vertex_point, mesh, v));
  return result;
}

// the discrete Gauss-Bonnet theorem: sum over interior vertices of (2 pi - angle sum) plus sum
// over border vertices of (pi - angle sum) is 2 pi times the Euler characteristic
template <typename Mesh, typename AngleSums>
void expect_gauss_bonnet(const Mesh& mesh, const AngleSums& sums)
{
  double curvature = 0.;
  std::size_t i = 0;
  for(auto v : vertices(mesh))
    curvature += (CGAL::is_border(v, mesh) ? CGAL_PI : two_pi) - sums[i++];
  const double chi = double(num_vertices(mesh)) - double(num_edges(mesh)) + double(num_faces(mesh));
  EXPECT_NEAR(curvature, two_pi * chi, 1e-9 * double(num_vertices(mesh)));
}

TEST(VertexAngleSums, SurfaceMeshAndPolyhedronAgreeOnBunny)
{
  const Surface_mesh sm = smgd_support::load_mesh<Surface_mesh>("bunny00");
  const Polyhedron p = smgd_support::load_mesh<Polyhedron>("bunny00");
  ASSERT_EQ(num_vertices(sm), num_vertices(p));
  ASSERT_EQ(num_faces(sm), num_faces(p));
  ASSERT_GT(num_vertices(sm), 10000u);
  // both were read in file order, so vertex i is the same point in both
  ASSERT_EQ(points_in_vertex_order(sm), points_in_vertex_order(p));

  const std::vector<double> sm_sums = angle_sums_in_vertex_order(sm);
  const std::vector<double> p_sums = angle_sums_in_vertex_order(p);   // dynamic index map
  ASSERT_EQ(sm_sums.size(), p_sums.size());
  for(std::size_t i = 0; i < sm_sums.size(); ++i)
    ASSERT_DOUBLE_EQ(sm_sums[i], p_sums[i]) << "vertex " << i;
  expect_gauss_bonnet(sm, sm_sums);

  // a closed scan has no degenerate corner: every angle sum is positive and finite
  for(double s : sm_sums)
    ASSERT_TRUE(std::isfinite(s) && s > 0.);
}

TEST(VertexAngleSums, UsesTheGivenVertexIndexAndPointMaps)
{
  const Polyhedron p = smgd_support::load_mesh<Polyhedron>("bunny00");
  typedef boost::graph_traits<Polyhedron>::vertex_descriptor vertex_descriptor;

  // indices in reverse vertex order: a correct function gives the same sums through any index map
  std::map<vertex_descriptor, std::size_t> index;
  std::size_t i = num_vertices(p);
  for(vertex_descriptor v : vertices(p))
    index[v] = --i;
  // points scaled by 2: angles do not change
  std::map<vertex_descriptor, Point_3> scaled;
  for(vertex_descriptor v : vertices(p))
    scaled[v] = CGAL::ORIGIN + 2. * (v->point() - CGAL::ORIGIN);

  std::map<vertex_descriptor, double> sums;
  SMGD::vertex_angle_sums(p, boost::make_assoc_property_map(sums),
                          GP::vertex_index_map(boost::make_assoc_property_map(index))
                            .vertex_point_map(boost::make_assoc_property_map(scaled))
                            .geom_traits(K()));
  const std::vector<double> reference = angle_sums_in_vertex_order(p);
  std::size_t j = 0;
  for(vertex_descriptor v : vertices(p))
  {
    EXPECT_NEAR(sums.at(v), reference[j], 1e-12) << "vertex " << j;
    ++j;
  }
}

TEST(VertexAngleSums, GaussBonnetHoldsOnMeshesWithBordersAndHandles)
{
  for(const char* name : {"elephant-with-holes", "eight", "mech-holes-shark"})
  {
    SCOPED_TRACE(name);
    const Surface_mesh sm = smgd_support::load_mesh<Surface_mesh>(name);
    expect_gauss_bonnet(sm, angle_sums_in_vertex_order(sm));
  }
}

TEST(VertexAngleSums, IntrinsicEdgeLengthsGiveTheSameAngles)
{
  Surface_mesh sm = smgd_support::load_mesh<Surface_mesh>("bunny00");
  typedef boost::graph_traits<Surface_mesh>::edge_descriptor edge_descriptor;

  auto length = sm.add_property_map<edge_descriptor, double>("e:length", 0.).first;
  auto scaled_length = sm.add_property_map<edge_descriptor, double>("e:scaled", 0.).first;
  for(edge_descriptor e : edges(sm))
  {
    const double l = std::sqrt(CGAL::squared_distance(sm.point(source(e, sm)), sm.point(target(e, sm))));
    put(length, e, l);
    put(scaled_length, e, 3. * l);
  }

  auto from_points = sm.add_property_map<Surface_mesh::Vertex_index, double>("v:a", -1.).first;
  auto from_lengths = sm.add_property_map<Surface_mesh::Vertex_index, double>("v:b", -1.).first;
  auto from_scaled = sm.add_property_map<Surface_mesh::Vertex_index, double>("v:c", -1.).first;
  SMGD::vertex_angle_sums(sm, from_points);
  SMGD::vertex_angle_sums(sm, from_lengths, GP::edge_length_map(length));
  SMGD::vertex_angle_sums(sm, from_scaled, GP::edge_length_map(scaled_length));
  for(auto v : vertices(sm))
  {
    ASSERT_NEAR(from_lengths[v], from_points[v], 1e-9) << v;
    ASSERT_NEAR(from_scaled[v], from_lengths[v], 1e-12) << v;
  }
}

TEST(VertexAngleSums, IntrinsicInputIgnoresThePositions)
{
  // an irregular tetrahedron, but with all six edge lengths declared 1: a regular one, whose
  // vertices each see three angles of pi/3
  Polyhedron p;
  CGAL::make_tetrahedron(Point_3(0, 0, 0), Point_3(5, 0, 0), Point_3(0, 1, 0), Point_3(0, 0, 2), p);
  typedef boost::graph_traits<Polyhedron> GT;
  std::map<GT::vertex_descriptor, double> sums;
  SMGD::vertex_angle_sums(p, boost::make_assoc_property_map(sums),
                          GP::edge_length_map(CGAL::Constant_property_map<GT::edge_descriptor, double>(1.)));
  ASSERT_EQ(sums.size(), 4u);
  for(const auto& s : sums)
    EXPECT_NEAR(s.second, CGAL_PI, 1e-14);

  // and from the positions, Gauss-Bonnet for a sphere: total curvature 4 pi
  std::map<GT::vertex_descriptor, double> geometric;
  SMGD::vertex_angle_sums(p, boost::make_assoc_property_map(geometric));
  double total = 0.;
  for(const auto& s : geometric)
    total += two_pi - s.second;
  EXPECT_NEAR(total, 2. * two_pi, 1e-12);
}

// ================================================================================================
// The test data helper
// ================================================================================================

// a scratch directory, removed at the end of the test
struct Scratch_directory
{
  std::filesystem::path path;
  Scratch_directory()
  {
    const testing::TestInfo* info = testing::UnitTest::GetInstance()->current_test_info();
    path = std::filesystem::temp_directory_path() /
           ("smgd_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    std::filesystem::create_directories(path);
  }
  ~Scratch_directory() { std::error_code e; std::filesystem::remove_all(path, e); }
  std::string write(const std::string& name, const std::string& contents) const
  {
    const std::string file = (path / name).string();
    std::ofstream(file) << contents;
    return file;
  }
};

// sets an environment variable for the duration of a scope
struct Scoped_environment
{
  std::string name;
  std::string old;
  bool had;
  Scoped_environment(const std::string& n, const std::string& value) : name(n)
  {
    const char* o = std::getenv(n.c_str());
    had = (o != nullptr);
    if(had)
      old = o;
    ::setenv(n.c_str(), value.c_str(), 1);
  }
  ~Scoped_environment()
  {
    if(had)
      ::setenv(name.c_str(), old.c_str(), 1);
    else
      ::unsetenv(name.c_str());
  }
};

const char* const tetrahedron_off = "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n"
                                    "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";

TEST(MeshData, FindsCgalMeshesByName)
{
  const std::string path = smgd_support::find_mesh("bunny00");
  EXPECT_EQ(path, smgd_support::data_directory() + "/meshes/bunny00.off");
  EXPECT_TRUE(std::filesystem::is_regular_file(path));
  EXPECT_EQ(smgd_support::find_mesh("bunny00.off"), path);
  EXPECT_EQ(smgd_support::find_mesh(path), path);   // an existing path is taken as is
}

TEST(MeshData, MissingMeshNamesTheDebianPackage)
{
  try
  {
    smgd_support::find_mesh("no_such_mesh_anywhere");
    FAIL() << "no exception";
  }
  catch(const smgd_support::Missing_data_error& e)
  {
    const std::string message = e.what();
    EXPECT_NE(message.find("no_such_mesh_anywhere"), std::string::npos) << message;
    EXPECT_NE(message.find("libcgal-demo"), std::string::npos) << message;
    EXPECT_NE(message.find(smgd_support::data_directory()), std::string::npos) << message;
  }
  EXPECT_THROW(smgd_support::load_mesh<Surface_mesh>("no_such_mesh_anywhere"),
               smgd_support::Missing_data_error);
  try
  {
    smgd_support::find_mesh("/no/such/dir/bunny00.off");   // a path is not searched for
    FAIL() << "no exception";
  }
  catch(const smgd_support::Missing_data_error& e)
  {
    EXPECT_NE(std::string(e.what()).find("'/no/such/dir/bunny00.off' does not exist"), std::string::npos)
      << e.what();
  }
}

TEST(MeshData, SearchesTheExtraDirectoriesFirst)
{
  const Scratch_directory first, second;
  second.write("smgd_tiny_tetrahedron.off", tetrahedron_off);
  const std::string shadow = first.write("bunny00.off", tetrahedron_off);
  const Scoped_environment env("SMGD_EXTRA_MESH_DIRS",
                               "/nonexistent/dir::" + first.path.string() + ":" + second.path.string());

  EXPECT_EQ(smgd_support::find_mesh("smgd_tiny_tetrahedron"),
            (second.path / "smgd_tiny_tetrahedron.off").string());
  EXPECT_EQ(smgd_support::find_mesh("bunny00"), shadow);   // explicit directories come first
  const std::vector<std::string> dirs = smgd_support::mesh_search_directories();
  ASSERT_GE(dirs.size(), 4u);
  EXPECT_EQ(dirs[0], "/nonexistent/dir");
  EXPECT_EQ(dirs[3], smgd_support::data_directory() + "/meshes");

  const Surface_mesh sm = smgd_support::load_mesh<Surface_mesh>("smgd_tiny_tetrahedron");
  EXPECT_EQ(num_vertices(sm), 4u);
  EXPECT_EQ(num_faces(sm), 4u);
  const Polyhedron p = smgd_support::load_mesh<Polyhedron>("smgd_tiny_tetrahedron");
  EXPECT_EQ(num_faces(p), 4u);
}

TEST(MeshData, UnreadableAndNonTriangleFilesGiveClearErrors)
{
  const Scratch_directory dir;
  const std::string garbage = dir.write("garbage.off", "this is not an OFF file\n");
  const std::string quad = dir.write("quad.off", "OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n");
  const std::string empty = dir.write("empty.off", "OFF\n0 0 0\n");

  Surface_mesh sm;
  try
  {
    smgd_support::read_mesh(garbage, sm);
    FAIL() << "no exception";
  }
  catch(const smgd_support::Mesh_read_error& e)
  {
    EXPECT_NE(std::string(e.what()).find(garbage), std::string::npos) << e.what();
  }
  EXPECT_THROW(smgd_support::read_mesh(empty, sm), smgd_support::Mesh_read_error);
  try
  {
    smgd_support::read_mesh(quad, sm);
    FAIL() << "no exception";
  }
  catch(const smgd_support::Mesh_read_error& e)
  {
    EXPECT_NE(std::string(e.what()).find("not a triangle mesh"), std::string::npos) << e.what();
  }
  EXPECT_EQ(smgd_support::read_mesh(quad, sm, /*require_triangle_mesh=*/false), quad);
  EXPECT_EQ(num_faces(sm), 1u);
}

} // namespace

// ================================================================================================
// Polygon soups
// ================================================================================================

// internal::is_oriented_manifold_soup() gives CGAL's answer (is_polygon_soup_a_polygon_mesh())
// on real soups and on soups broken in each way the check knows: a reversed or repeated
// polygon, a vertex used twice, an edge of three polygons, two fans at a vertex, and random
// subsets of a mesh's faces (which pinch vertices and leave strips).
TEST(PolygonSoup, ManifoldCheckAgreesWithCgal)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  typedef std::vector<std::vector<std::size_t> > Polygons;
  std::size_t true_cases = 0, false_cases = 0;
  auto agree = [&](const Polygons& polygons, std::size_t points, const std::string& what) {
    const bool cgal = PMP::is_polygon_soup_a_polygon_mesh(polygons);
    EXPECT_EQ(SMGD::internal::is_oriented_manifold_soup(polygons, points), cgal) << what;
    ++(cgal ? true_cases : false_cases);
  };
  for(const std::string name : {"elephant", "mech-holes-shark", "blobby_3cc", "knot1"}) {
    Surface_mesh m;
    smgd_support::read_mesh(name, m);
    std::vector<Point_3> points;
    Polygons polygons;
    PMP::polygon_mesh_to_polygon_soup(m, points, polygons);
    const std::size_t n = points.size();
    agree(polygons, n, name);
    Polygons reversed = polygons;
    std::reverse(reversed[7].begin(), reversed[7].end());
    agree(reversed, n, name + ", a polygon reversed");
    Polygons repeated = polygons;
    repeated.push_back(polygons[3]);
    agree(repeated, n, name + ", a polygon twice");
    Polygons twice = polygons;
    twice[5][1] = twice[5][0];
    agree(twice, n, name + ", a vertex twice in a polygon");
    Polygons third = polygons;   // a third polygon on the edge (0, 1) of polygon 0, to a new point
    third.push_back({polygons[0][1], polygons[0][0], n});
    agree(third, n + 1, name + ", an edge of three polygons");
    Polygons pinned = polygons;  // a separate triangle through vertex 0: two fans there
    pinned.push_back({polygons[0][0], n, n + 1});
    agree(pinned, n + 2, name + ", a second fan at a vertex");
    Polygons quad = polygons;
    quad.push_back({n, n + 1, n + 2, n + 3});
    agree(quad, n + 5, name + ", a separate quad and an isolated point");
    CGAL::Random random(11);
    for(int trial = 0; trial < 20; ++trial) {
      Polygons part;
      const double keep = random.get_double(0.3, 0.99);
      for(const auto& polygon : polygons)
        if(random.get_double() < keep) part.push_back(polygon);
      agree(part, n, name + ", random faces " + std::to_string(trial));
    }
  }
  agree(Polygons(), 0, "empty");
  agree(Polygons(1, std::vector<std::size_t>{0, 1}), 2, "a polygon of two vertices");
  // both answers occur (else the comparison proves little)
  EXPECT_GE(true_cases, 8u);
  EXPECT_GE(false_cases, 24u);
}

// The command-line programs' fast path for plain text OFF files: on CGAL's own meshes it reads
// exactly what CGAL's reader reads, and a file in any form it is not sure of is declined, never
// read differently.  Each variant is written to a file and read both ways: whenever the fast
// path accepts, the two must agree; when it declines, nothing may be left half-read.
TEST(PlainOffReader, ReadsWhatCgalReadsOrDeclines)
{
  typedef std::vector<std::vector<std::size_t> > Polygons;
  auto read_both = [](const std::string& path, bool& fast_accepted) {
    std::vector<Point_3> p1, p2;
    Polygons f1, f2;
    bool cgal = false;
    try { cgal = CGAL::IO::read_polygon_soup(path, p1, f1); } catch(...) { cgal = false; }
    fast_accepted = smgd_cli::read_plain_text_off(path, p2, f2);
    if(!fast_accepted) return p2.empty() && f2.empty();
    return cgal && p1 == p2 && f1 == f2;
  };
  std::size_t accepted = 0;
  std::string plain;   // the text of a real file, for the variants
  for(const std::string name : {"bunny00", "elephant", "mech-holes-shark", "knot1", "blobby_3cc"}) {
    const std::string path = smgd_support::find_mesh(name);
    bool fast = false;
    EXPECT_TRUE(read_both(path, fast)) << name;
    EXPECT_TRUE(fast) << name << " is a plain OFF file: the fast path should take it";
    accepted += fast;
    if(name == "elephant") {
      std::ifstream in(path, std::ios::binary);
      plain.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
  }
  ASSERT_EQ(plain.compare(0, 4, "OFF\n"), 0);
  // the first vertex line and the first face line of the file
  const std::size_t counts_end = plain.find('\n', 4);
  const std::size_t vertex_begin = plain.find_first_not_of(" \t\r\n", counts_end);
  const std::size_t vertex_end = plain.find('\n', vertex_begin);
  const std::size_t face_begin = plain.find("\n3 ", vertex_end) + 1;
  const std::size_t face_end = plain.find('\n', face_begin);
  ASSERT_NE(face_end, std::string::npos);
  auto with_vertex_line = [&](const std::string& line) {
    return plain.substr(0, vertex_begin) + line + plain.substr(vertex_end);
  };
  auto with_face_line = [&](const std::string& line) {
    return plain.substr(0, face_begin) + line + plain.substr(face_end);
  };
  std::string crlf;
  for(char c : plain) { if(c == '\n') crlf += '\r'; crlf += c; }
  const std::vector<std::pair<std::string, std::string> > variants = {
    {"a comment line", "# made by hand\n" + plain},
    {"a comment after the counts", plain.substr(0, counts_end) + " # counts" + plain.substr(counts_end)},
    {"COFF", "C" + plain},
    {"the counts on the keyword's line", "OFF " + plain.substr(4)},
    {"two counts", plain.substr(0, plain.find(' ', plain.find(' ', 4) + 1)) + plain.substr(counts_end)},
    {"a count beyond an int", plain.substr(0, plain.find(' ', plain.find(' ', 4) + 1)) + " 2147483648" + plain.substr(counts_end)},
    {"a vertex with a colour", with_vertex_line("0.1 0.2 0.3 255 0 0")},
    {"a vertex with two coordinates", with_vertex_line("0.1 0.2")},
    {"a coordinate with a plus sign", with_vertex_line("+0.1 0.2 0.3")},
    {"a hexadecimal coordinate", with_vertex_line("0x1p-3 0.2 0.3")},
    {"an infinite coordinate", with_vertex_line("inf 0.2 0.3")},
    {"exponents", with_vertex_line("1e-1 2.5E+0 -3e0")},
    {"a face with a colour", with_face_line("3 0 1 2 255 0 0")},
    {"a face of four", with_face_line("4 0 1 2 3")},
    {"a face of two", with_face_line("2 0 1")},
    {"a face with a negative index", with_face_line("3 -1 1 2")},
    {"a face with an index out of range", with_face_line("3 0 1 99999999")},
    {"a face whose count is too large", with_face_line("4 0 1 2")},
    {"a face of 16", with_face_line("16 0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15")},
    {"a face of 15", with_face_line("15 0 1 2 3 4 5 6 7 8 9 10 11 12 13 14")},
    {"text after the faces", plain + "3 0 1 2\n"},
    {"CRLF line ends", crlf},
    {"blank lines and tabs", "OFF\n\n" + plain.substr(4, counts_end - 4) + "\t\n" + plain.substr(counts_end)},
    {"a truncated file", plain.substr(0, plain.size() / 2)},
  };
  const std::string path = "plain_off_reader_test.off";
  std::size_t declined = 0;
  for(const auto& variant : variants) {
    { std::ofstream out(path, std::ios::binary); out << variant.second; }
    bool fast = false;
    EXPECT_TRUE(read_both(path, fast)) << variant.first << (fast ? ": read differently from CGAL" : ": left data behind");
    accepted += fast;
    declined += !fast;
  }
  std::remove(path.c_str());
  // both outcomes occur (else the comparison proves little)
  EXPECT_GE(accepted, 8u);
  EXPECT_GE(declined, 12u);
}

