// Copyright (c) 2026 The Surface_mesh_geodesic_Delaunay project contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// geodesic_distances: exact geodesic distances and nearest sources of every
// vertex of a triangle mesh (multi-source Xin-Wang).
//
//   geodesic_distances INPUT (--sources FILE | --source-vertices I,J,... |
//                             --random-sources N [--seed S])
//                      [--output FILE] [--max-distance R]
//
// Vertex and face numbers are 0-based, in the order of the input file.
// Sources file: one source a line, "v I" or "f I b0 b1 b2"; '#' starts a comment.
// Output: one line per vertex, "DISTANCE SOURCE" (17 significant digits;
// unreachable: "inf -1").  Summary on stdout as key=value pairs.

#include <CGAL/Surface_mesh_geodesic_Delaunay/exact_geodesic_distances.h>

#include "command_line_support.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Random.h>
#include <CGAL/Surface_mesh.h>

#include <array>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>


namespace {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef CGAL::Surface_mesh_geodesic_Delaunay::Exact_geodesic_distances_3<Mesh> Geodesics;

using smgd_cli::Input_error;
using smgd_cli::Usage_error;
using smgd_cli::parse_double;
using smgd_cli::parse_unsigned;

const char* const usage =
  "usage: geodesic_distances INPUT (--sources FILE | --source-vertices I,J,... | "
  "--random-sources N [--seed S]) [--output FILE] [--max-distance R]";

std::vector<Geodesics::Face_location> read_sources_file(const std::string& path, const Mesh& mesh,
                                                         const std::vector<std::vector<std::size_t> >& polygons,
                                                         std::vector<Mesh::Vertex_index>& vertex_sources,
                                                         std::vector<bool>& is_vertex)
{
  std::ifstream in(path);
  if(!in) throw Input_error("cannot open the sources file '" + path + "'");
  return smgd_cli::read_sources<Geodesics::Face_location>(in, "sources file '" + path + "'", mesh, polygons,
                                                          vertex_sources, is_vertex);
}

} // namespace

int main(int argc, char** argv)
{
  try {
    std::vector<std::string> args(argv + 1, argv + argc);
    if(args.empty() || args[0] == "-h" || args[0] == "--help") {
      std::cerr << usage << "\n";
      return args.empty() ? 2 : 0;
    }
    std::string input, sources_file, source_list, output;
    long long random_sources = -1;
    unsigned seed = 0;
    bool seed_given = false;
    double max_distance = std::numeric_limits<double>::infinity();
    for(std::size_t i = 0; i < args.size(); ++i) {
      const std::string& a = args[i];
      auto value = [&](const char* name) -> std::string {
        if(i + 1 >= args.size()) throw Usage_error(std::string(name) + " needs a value");
        return args[++i];
      };
      if(a == "--sources") sources_file = value("--sources");
      else if(a == "--source-vertices") source_list = value("--source-vertices");
      else if(a == "--random-sources") {
        const unsigned long long n = parse_unsigned(value("--random-sources"), "--random-sources");
        if(n == 0) throw Usage_error("--random-sources: at least one source is needed");
        random_sources = (long long)std::min<unsigned long long>(n, (unsigned long long)std::numeric_limits<long long>::max());
      }
      else if(a == "--seed") { seed = unsigned(parse_unsigned(value("--seed"), "--seed")); seed_given = true; }
      else if(a == "--output") output = value("--output");
      else if(a == "--max-distance") {
        max_distance = parse_double(value("--max-distance"), "--max-distance");
        if(max_distance < 0) throw Usage_error("--max-distance must be >= 0");
      }
      else if(!a.empty() && a[0] == '-') throw Usage_error("unknown option '" + a + "'");
      else if(input.empty()) input = a;
      else throw Usage_error("unexpected argument '" + a + "'");
    }
    if(input.empty()) throw Usage_error("no input mesh given");
    const int modes = int(!sources_file.empty()) + int(!source_list.empty()) + int(random_sources >= 0);
    if(modes != 1) throw Usage_error("give exactly one of --sources, --source-vertices, --random-sources");
    if(seed_given && random_sources < 0) throw Usage_error("--seed only applies to --random-sources");
    if(!output.empty() && output == input) throw Usage_error("the output file must not be the input file");

    Mesh mesh;
    std::vector<std::vector<std::size_t> > polygons;
    // vertex i stays the i-th point of the file; polygons are triangulated (their triangles
    // come after the file's faces)
    const smgd_cli::Read_report read = smgd_cli::read_triangle_mesh(input, mesh, polygons);
    const std::string note = read.note(input, num_vertices(mesh), polygons.size());
    if(!note.empty()) std::cerr << "geodesic_distances: note: " << note << "\n";

    std::vector<Mesh::Vertex_index> vertex_sources;
    std::vector<Geodesics::Face_location> face_sources;
    std::vector<bool> is_vertex;  // order of the sources as given
    if(!sources_file.empty()) {
      face_sources = read_sources_file(sources_file, mesh, polygons, vertex_sources, is_vertex);
    } else if(!source_list.empty()) {
      std::stringstream ss(source_list);
      std::string item;
      while(std::getline(ss, item, ',')) {
        // "1, 2" is a list a person types: blanks around an item are allowed
        const std::size_t first = item.find_first_not_of(" \t"), last = item.find_last_not_of(" \t");
        item = first == std::string::npos ? std::string() : item.substr(first, last - first + 1);
        const unsigned long long i = parse_unsigned(item, "--source-vertices");
        if(i >= num_vertices(mesh))
          throw Input_error("--source-vertices: vertex " + item + " is out of range (the mesh has " +
                            std::to_string(num_vertices(mesh)) + " vertices)");
        vertex_sources.push_back(Mesh::Vertex_index(Mesh::size_type(i)));
        is_vertex.push_back(true);
      }
      if(is_vertex.empty()) throw Usage_error("--source-vertices: empty list");
    } else {
      if((unsigned long long)random_sources > num_vertices(mesh))
        throw Input_error("--random-sources: " + std::to_string(random_sources) + " sources asked, the mesh has only " +
                          std::to_string(num_vertices(mesh)) + " vertices");
      CGAL::Random rnd(seed);
      std::set<std::size_t> chosen;
      while(chosen.size() < std::size_t(random_sources)) {
        const std::size_t v = std::size_t(rnd.get_int(0, int(num_vertices(mesh))));
        if(chosen.insert(v).second) { vertex_sources.push_back(Mesh::Vertex_index(Mesh::size_type(v))); is_vertex.push_back(true); }
      }
    }

    Geodesics geodesics(mesh);
    std::size_t next_vertex = 0, next_face = 0;
    for(bool v : is_vertex) {
      if(v) geodesics.add_source(vertex_sources[next_vertex++]);
      else geodesics.add_source(face_sources[next_face++]);
    }
    if(std::isfinite(max_distance)) geodesics.set_max_distance(max_distance);

    const auto t0 = std::chrono::steady_clock::now();
    geodesics.propagate();
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    std::size_t reached = 0;
    double farthest = 0;
    for(auto v : vertices(mesh)) {
      const double d = geodesics.distance(v);
      if(std::isfinite(d)) { ++reached; farthest = std::max(farthest, d); }
    }

    if(!output.empty())
      smgd_cli::write_atomically(output, [&](const std::string& tmp) {
        FILE* f = std::fopen(tmp.c_str(), "w");
        if(!f) return false;
        bool ok = true;
        for(auto v : vertices(mesh)) {
          const double d = geodesics.distance(v);
          if(std::isfinite(d)) ok = std::fprintf(f, "%.17g %zu\n", d, geodesics.nearest_source(v)) > 0 && ok;
          else ok = std::fprintf(f, "inf -1\n") > 0 && ok;
        }
        return (std::fclose(f) == 0) && ok;
      });

    const auto& st = geodesics.statistics();
    std::cout << "vertices=" << num_vertices(mesh) << " faces=" << num_faces(mesh)
              << " sources=" << is_vertex.size() << " reached=" << reached
              << " max_distance_found=" << farthest << " windows=" << st.windows_created
              << " time_s=" << seconds;
    if(!output.empty()) std::cout << " output=" << output;
    std::cout << "\n";
    return 0;
  } catch(const Usage_error& e) {
    std::cerr << "geodesic_distances: " << e.what() << "\n" << usage << "\n";
    return 2;
  } catch(const std::exception& e) {
    std::cerr << "geodesic_distances: " << e.what() << "\n";
    return 1;
  }
}
