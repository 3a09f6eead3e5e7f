// Copyright (c) 2026 The Surface_mesh_geodesic_Delaunay project contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// geodesic_delaunay: the exact geodesic Voronoi diagram of vertex samples on a
// triangle mesh and its dual, the geodesic Delaunay triangulation.
//
//   geodesic_delaunay INPUT --samples N [--seed S] [--sampling random|farthest]
//                     [--sample-file FILE] [--repair] [--voronoi OUT.ply]
//                     [--delaunay OUT.off] [--delaunay-edges OUT.txt]
//                     [--voronoi-edges OUT.txt]
//
// Samples: N vertices drawn at random by area (--sampling random, the default)
// or by geodesic farthest-point sampling (--sampling farthest), seeded by
// --seed (default 0).  --sample-file FILE lists user samples, one 0-based
// vertex number a line ('#' starts a comment); with it --samples N is the
// total (default: the file's count) and the sampling adds the missing ones.
// --repair inserts samples until the dual is valid (at most 100 rounds).
// Outputs (each written atomically: temporary file, then rename):
//   --voronoi         the input with a colour per vertex by cell (PLY, ASCII);
//                     neighbouring cells get different colours
//   --delaunay        the dual mesh, in any format CGAL writes (by extension)
//   --delaunay-edges  one exact geodesic polyline a line, "x y z" triples
//   --voronoi-edges   the Voronoi boundary, one polyline a line and a face:
//                     points on the exact geodesic bisectors (hyperbola arcs of
//                     the windows' pseudo-sources), see DT::voronoi_edges()
// Summary on stdout as key=value pairs.  Errors: one line on stderr, exit 2
// for a usage error, 1 for bad input; no output file is written then.

#include <CGAL/Surface_mesh_geodesic_Delaunay/Geodesic_Delaunay_triangulation_3.h>
#include <CGAL/Surface_mesh_geodesic_Delaunay/geodesic_sampling.h>

#include "command_line_support.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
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
typedef Mesh::Vertex_index vertex_descriptor;
typedef CGAL::Surface_mesh_geodesic_Delaunay::Geodesic_Delaunay_triangulation_3<Mesh> DT;
namespace SMGD = CGAL::Surface_mesh_geodesic_Delaunay;

using smgd_cli::Input_error;
using smgd_cli::Usage_error;
using smgd_cli::parse_unsigned;
using smgd_cli::write_atomically;

const char* const usage =
  "usage: geodesic_delaunay INPUT --samples N [--seed S] [--sampling random|farthest] [--sample-file FILE] "
  "[--repair] [--voronoi OUT.ply] [--delaunay OUT.off] [--delaunay-edges OUT.txt] [--voronoi-edges OUT.txt]";

// vertex i is the i-th point of the file; polygons are triangulated (and said so)
void read_mesh(const std::string& path, Mesh& mesh)
{
  std::vector<std::vector<std::size_t> > polygons;
  const smgd_cli::Read_report read = smgd_cli::read_triangle_mesh(path, mesh, polygons);
  const std::string note = read.note(path, num_vertices(mesh), polygons.size());
  if(!note.empty()) std::cerr << "geodesic_delaunay: note: " << note << "\n";
}

std::vector<vertex_descriptor> read_sample_file(const std::string& path, const Mesh& mesh)
{
  std::ifstream in(path);
  if(!in) throw Input_error("cannot open the sample file '" + path + "'");
  std::vector<vertex_descriptor> out;
  std::set<std::size_t> seen;
  std::string line;
  std::size_t line_no = 0;
  while(std::getline(in, line)) {
    ++line_no;
    const std::size_t hash = line.find('#');
    if(hash != std::string::npos) line.erase(hash);
    std::istringstream ls(line);
    std::string tok, extra;
    if(!(ls >> tok)) continue;
    const std::string where = "sample file '" + path + "', line " + std::to_string(line_no);
    if(ls >> extra) throw Input_error(where + ": expected one vertex number");
    unsigned long long i = 0;
    try { i = parse_unsigned(tok, where); } catch(const Usage_error& e) { throw Input_error(e.what()); }
    if(i >= num_vertices(mesh))
      throw Input_error(where + ": vertex " + tok + " is out of range (the mesh has " +
                        std::to_string(num_vertices(mesh)) + " vertices)");
    if(!seen.insert(std::size_t(i)).second) throw Input_error(where + ": vertex " + tok + " is listed twice");
    out.push_back(vertex_descriptor(Mesh::size_type(i)));
  }
  if(out.empty()) throw Input_error("the sample file '" + path + "' lists no sample");
  return out;
}

bool write_polylines(const std::string& path, const std::vector<std::vector<K::Point_3> >& lines)
{
  FILE* f = std::fopen(path.c_str(), "w");
  if(!f) return false;
  bool ok = true;
  for(const auto& l : lines) {
    for(std::size_t i = 0; i < l.size(); ++i)
      ok = std::fprintf(f, "%s%.17g %.17g %.17g", i ? " " : "", l[i].x(), l[i].y(), l[i].z()) > 0 && ok;
    ok = std::fprintf(f, "\n") > 0 && ok;
  }
  return (std::fclose(f) == 0) && ok;
}

// greedy colouring of the neighbour graph: neighbouring cells never share a colour
std::vector<std::array<unsigned char, 3> > cell_colours(DT& dt)
{
  static const unsigned char palette[][3] = {
    {230, 25, 75}, {60, 180, 75}, {255, 225, 25}, {0, 130, 200}, {245, 130, 48}, {145, 30, 180},
    {70, 240, 240}, {240, 50, 230}, {210, 245, 60}, {250, 190, 212}, {0, 128, 128}, {170, 110, 40},
    {128, 0, 0}, {170, 255, 195}, {128, 128, 0}, {0, 0, 128}, {128, 128, 128}, {255, 255, 255}};
  const std::size_t n = dt.number_of_samples();
  std::vector<std::vector<std::size_t> > adj(n);
  for(const auto& e : dt.edges()) { adj[e.first].push_back(e.second); adj[e.second].push_back(e.first); }
  std::vector<std::size_t> colour(n, std::size_t(-1));
  std::vector<std::array<unsigned char, 3> > out(n);
  for(std::size_t s = 0; s < n; ++s) {
    std::vector<bool> used(adj[s].size() + 1, false);
    for(std::size_t t : adj[s]) if(colour[t] < used.size()) used[colour[t]] = true;
    std::size_t c = 0;
    while(used[c]) ++c;
    colour[s] = c;
    if(c < sizeof(palette) / sizeof(palette[0])) out[s] = {{palette[c][0], palette[c][1], palette[c][2]}};
    else out[s] = {{(unsigned char)(37 * c), (unsigned char)(91 * c), (unsigned char)(157 * c)}};  // beyond the palette
  }
  return out;
}

bool write_voronoi_ply(const std::string& path, const Mesh& mesh, DT& dt)
{
  const auto colours = cell_colours(dt);
  FILE* f = std::fopen(path.c_str(), "w");
  if(!f) return false;
  bool ok = std::fprintf(f, "ply\nformat ascii 1.0\nelement vertex %zu\nproperty double x\nproperty double y\n"
                            "property double z\nproperty uchar red\nproperty uchar green\nproperty uchar blue\n"
                            "element face %zu\nproperty list uchar int vertex_indices\nend_header\n",
                         std::size_t(num_vertices(mesh)), std::size_t(num_faces(mesh))) > 0;
  for(vertex_descriptor v : vertices(mesh)) {
    const K::Point_3& p = mesh.point(v);
    const std::size_t l = dt.label(v);
    const std::array<unsigned char, 3> c = l < colours.size() ? colours[l] : std::array<unsigned char, 3>{{0, 0, 0}};
    ok = std::fprintf(f, "%.17g %.17g %.17g %d %d %d\n", p.x(), p.y(), p.z(), c[0], c[1], c[2]) > 0 && ok;
  }
  for(auto fd : faces(mesh)) {
    auto h = halfedge(fd, mesh);
    ok = std::fprintf(f, "3 %u %u %u\n", unsigned(source(h, mesh)), unsigned(target(h, mesh)),
                      unsigned(target(next(h, mesh), mesh))) > 0 && ok;
  }
  return (std::fclose(f) == 0) && ok;
}

// the exact Voronoi edges, one piece a face, as 3D polylines
std::vector<std::vector<K::Point_3> > voronoi_edges(DT& dt)
{
  std::vector<DT::Voronoi_edge_piece> pieces;
  dt.voronoi_edges(std::back_inserter(pieces));
  std::vector<std::vector<K::Point_3> > lines;
  for(const DT::Voronoi_edge_piece& pc : pieces) {
    lines.emplace_back();
    for(const auto& loc : pc.points) lines.back().push_back(dt.geodesic_distances().point(loc));
  }
  return lines;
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
    std::string input, sampling = "random", sample_file, voronoi, delaunay, delaunay_edges, voronoi_edges_file;
    long long samples = -1;
    unsigned seed = 0;
    bool repair = false;
    for(std::size_t i = 0; i < args.size(); ++i) {
      const std::string& a = args[i];
      auto value = [&](const char* name) -> std::string {
        if(i + 1 >= args.size()) throw Usage_error(std::string(name) + " needs a value");
        return args[++i];
      };
      if(a == "--samples") {
        const unsigned long long n = parse_unsigned(value("--samples"), "--samples");
        if(n == 0) throw Usage_error("--samples: at least one sample is needed");
        samples = (long long)std::min<unsigned long long>(n, (unsigned long long)std::numeric_limits<long long>::max());
      }
      else if(a == "--seed") seed = unsigned(parse_unsigned(value("--seed"), "--seed"));
      else if(a == "--sampling") {
        sampling = value("--sampling");
        if(sampling != "random" && sampling != "farthest")
          throw Usage_error("--sampling: '" + sampling + "' is neither 'random' nor 'farthest'");
      }
      else if(a == "--sample-file") sample_file = value("--sample-file");
      else if(a == "--repair") repair = true;
      else if(a == "--voronoi") voronoi = value("--voronoi");
      else if(a == "--delaunay") delaunay = value("--delaunay");
      else if(a == "--delaunay-edges") delaunay_edges = value("--delaunay-edges");
      else if(a == "--voronoi-edges") voronoi_edges_file = value("--voronoi-edges");
      else if(!a.empty() && a[0] == '-') throw Usage_error("unknown option '" + a + "'");
      else if(input.empty()) input = a;
      else throw Usage_error("unexpected argument '" + a + "'");
    }
    if(input.empty()) throw Usage_error("no input mesh given");
    if(samples < 0 && sample_file.empty()) throw Usage_error("--samples N is required (or --sample-file FILE)");
    {
      std::set<std::string> outs;
      for(const std::string* o : {&voronoi, &delaunay, &delaunay_edges, &voronoi_edges_file}) {
        if(o->empty()) continue;
        if(*o == input) throw Usage_error("an output file must not be the input file");
        if(!outs.insert(*o).second) throw Usage_error("two outputs go to the same file '" + *o + "'");
      }
    }
    if(!voronoi.empty() && (voronoi.size() < 4 || voronoi.substr(voronoi.size() - 4) != ".ply"))
      throw Usage_error("--voronoi: the output must be a .ply file");

    Mesh mesh;
    read_mesh(input, mesh);
    std::vector<vertex_descriptor> chosen;
    if(!sample_file.empty()) chosen = read_sample_file(sample_file, mesh);
    if(samples < 0) samples = (long long)chosen.size();
    if((unsigned long long)samples > num_vertices(mesh))
      throw Input_error("--samples: " + std::to_string(samples) + " samples asked, the mesh has only " +
                        std::to_string(num_vertices(mesh)) + " vertices");
    if(std::size_t(samples) < chosen.size())
      throw Input_error("--samples: " + std::to_string(samples) + " is fewer than the " +
                        std::to_string(chosen.size()) + " samples of the sample file");

    const auto t0 = std::chrono::steady_clock::now();
    const auto np = SMGD::parameters::random_seed(seed);
    if(sampling == "farthest") {
      SMGD::farthest_point_vertex_samples(mesh, chosen, std::size_t(samples), std::back_inserter(chosen), np);
    } else if(chosen.size() < std::size_t(samples)) {
      std::set<vertex_descriptor> have(chosen.begin(), chosen.end());
      std::vector<vertex_descriptor> all;
      SMGD::random_vertex_samples(mesh, num_vertices(mesh), std::back_inserter(all), np);   // a random order
      for(vertex_descriptor v : all) {
        if(chosen.size() == std::size_t(samples)) break;
        if(have.insert(v).second) chosen.push_back(v);
      }
    }
    const auto t1 = std::chrono::steady_clock::now();
    DT dt(mesh);
    dt.set_samples(chosen);
    const bool valid_before = dt.is_valid();
    const auto t2 = std::chrono::steady_clock::now();
    const std::size_t added = repair ? dt.repair() : 0;
    const bool valid = dt.is_valid();
    const auto t3 = std::chrono::steady_clock::now();

    std::size_t bad_cells = 0;
    {
      std::set<std::size_t> cells;
      for(const auto& d : dt.cell_defects()) cells.insert(d.sample);
      bad_cells = cells.size();
    }
    if(!delaunay.empty()) {
      Mesh out;
      dt.extract(out);
      write_atomically(delaunay, [&](const std::string& tmp) {
        return CGAL::IO::write_polygon_mesh(tmp, out, CGAL::parameters::stream_precision(17));
      });
    }
    if(!voronoi.empty()) write_atomically(voronoi, [&](const std::string& tmp) { return write_voronoi_ply(tmp, mesh, dt); });
    if(!delaunay_edges.empty()) {
      std::vector<std::vector<K::Point_3> > lines;
      dt.edge_polylines(std::back_inserter(lines));
      write_atomically(delaunay_edges, [&](const std::string& tmp) { return write_polylines(tmp, lines); });
    }
    if(!voronoi_edges_file.empty()) {
      const auto lines = voronoi_edges(dt);
      write_atomically(voronoi_edges_file, [&](const std::string& tmp) { return write_polylines(tmp, lines); });
    }
    const auto t4 = std::chrono::steady_clock::now();
    auto s = [](std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
      return std::chrono::duration<double>(b - a).count();
    };
    std::cout << "vertices=" << num_vertices(mesh) << " faces=" << num_faces(mesh)
              << " samples=" << dt.number_of_samples() << " delaunay_edges=" << dt.edges().size()
              << " triangles=" << dt.triangles().size() << " valid=" << (valid ? "yes" : "no")
              << " valid_before_repair=" << (valid_before ? "yes" : "no")
              << " bad_cells=" << bad_cells << " bad_pairs=" << dt.pair_defects().size()
              << " samples_added=" << added << " sampling_s=" << s(t0, t1) << " delaunay_s=" << s(t1, t2)
              << " repair_s=" << s(t2, t3) << " output_s=" << s(t3, t4) << "\n";
    return 0;
  } catch(const Usage_error& e) {
    std::cerr << "geodesic_delaunay: " << e.what() << "\n" << usage << "\n";
    return 2;
  } catch(const std::exception& e) {
    std::cerr << "geodesic_delaunay: " << e.what() << "\n";
    return 1;
  }
}
