// Copyright (c) 2026 The Surface_mesh_geodesic_Delaunay project contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// corpus_check: the verdict of the corpus run (run_corpus.cmake) on one output file.
//
//   corpus_check simplification INPUT OUTPUT
//       OUTPUT must be a triangle mesh with finite coordinates, an oriented 2-manifold, and have
//       the connected components of INPUT (read and repaired as isotropic_simplification reads
//       it) with the same Euler characteristic and number of border loops each.
//   corpus_check vertices INPUT
//       prints "V_REPAIRED V_FILE": the vertex counts isotropic_simplification (after repair) and
//       geodesic_distances (file order) see, 0 for a file the program refuses.
//   corpus_check distances INPUT OUTPUT SOURCES
//       OUTPUT must have one "DISTANCE SOURCE" line per vertex of INPUT: a finite distance >= 0
//       and a source in [0, SOURCES), or "inf -1".
//
// Prints "ok ..." and exits 0, or prints one line saying what is wrong and exits 1.

#include "../../examples/command_line_support.h"

#include <smgd_support/topology.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;

struct Check_failure : std::runtime_error { using std::runtime_error::runtime_error; };

// (Euler characteristic, border loops) of every connected component, sorted
void check_simplification(const std::string& input, const std::string& output)
{
  Mesh in;
  std::vector<std::vector<std::size_t> > polygons;
  smgd_cli::Read_policy policy;
  policy.repair = true;  // as isotropic_simplification reads its input
  smgd_cli::read_triangle_mesh(input, in, polygons, policy);

  std::vector<K::Point_3> points;
  std::vector<std::vector<std::size_t> > out_polygons;
  if(!CGAL::IO::read_polygon_soup(output, points, out_polygons))
    throw Check_failure("the output '" + output + "' cannot be read");
  for(const K::Point_3& p : points)
    if(!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z()))
      throw Check_failure("the output has a NaN or infinite coordinate");
  for(const auto& polygon : out_polygons)
    if(polygon.size() != 3) throw Check_failure("the output has a face that is not a triangle");
  if(!CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh(out_polygons))
    throw Check_failure("the output is not an oriented 2-manifold");
  Mesh out;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, out_polygons, out);
  for(Mesh::Vertex_index v : vertices(out))
    if(is_isolated(v, out)) throw Check_failure("the output has an isolated vertex");
  const auto t_in = smgd_support::component_topology(in);
  const auto t_out = smgd_support::component_topology(out);
  if(t_in != t_out)
    throw Check_failure("topology changed: input " + smgd_support::describe_topology(t_in) + ", output " +
                        smgd_support::describe_topology(t_out));
  std::cout << "ok vertices=" << num_vertices(out) << " faces=" << num_faces(out) << " components=" << t_out.size()
            << "\n";
}

void check_distances(const std::string& input, const std::string& output, std::size_t sources)
{
  Mesh in;
  std::vector<std::vector<std::size_t> > polygons;
  smgd_cli::read_triangle_mesh(input, in, polygons);  // as geodesic_distances reads it
  std::ifstream file(output);
  if(!file) throw Check_failure("the output '" + output + "' cannot be read");
  std::string line;
  std::size_t n = 0, unreachable = 0;
  while(std::getline(file, line)) {
    std::istringstream ls(line);
    std::string d, s, extra;
    if(!(ls >> d >> s) || (ls >> extra))
      throw Check_failure("line " + std::to_string(n + 1) + " is not 'DISTANCE SOURCE': '" + line + "'");
    if(d == "inf") {
      if(s != "-1") throw Check_failure("line " + std::to_string(n + 1) + ": unreachable with a source");
      ++unreachable;
    } else {
      const double dv = smgd_cli::parse_double(d, "distance");
      const unsigned long long sv = smgd_cli::parse_unsigned(s, "source");
      if(!(dv >= 0) || sv >= sources)
        throw Check_failure("line " + std::to_string(n + 1) + ": '" + line + "' out of range");
    }
    ++n;
  }
  if(n != num_vertices(in))
    throw Check_failure(std::to_string(n) + " lines for " + std::to_string(num_vertices(in)) + " vertices");
  if(unreachable == n) throw Check_failure("no vertex is reachable");
  std::cout << "ok vertices=" << n << " unreachable=" << unreachable << "\n";
}

template <class Read>
std::size_t vertices_or_zero(Read read)
{
  try {
    Mesh mesh;
    read(mesh);
    return num_vertices(mesh);
  } catch(const std::exception&) {
    return 0;
  }
}

void print_vertices(const std::string& input)
{
  std::vector<std::vector<std::size_t> > polygons;
  smgd_cli::Read_policy repair;
  repair.repair = true;
  std::cout << vertices_or_zero([&](Mesh& m) { smgd_cli::read_triangle_mesh(input, m, polygons, repair); }) << " "
            << vertices_or_zero([&](Mesh& m) { smgd_cli::read_triangle_mesh(input, m, polygons); }) << "\n";
}

} // namespace

int main(int argc, char** argv)
{
  try {
    const std::vector<std::string> a(argv + 1, argv + argc);
    if(a.size() == 2 && a[0] == "vertices") print_vertices(a[1]);
    else if(a.size() == 3 && a[0] == "simplification") check_simplification(a[1], a[2]);
    else if(a.size() == 4 && a[0] == "distances")
      check_distances(a[1], a[2], std::size_t(smgd_cli::parse_unsigned(a[3], "SOURCES")));
    else {
      std::cerr << "usage: corpus_check vertices INPUT | simplification INPUT OUTPUT | distances INPUT OUTPUT SOURCES\n";
      return 2;
    }
    return 0;
  } catch(const std::exception& e) {
    std::cout << "invalid: " << e.what() << "\n";
    return 1;
  }
}
