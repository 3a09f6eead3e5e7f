// Copyright (c) 2026 The Surface_mesh_geodesic_Delaunay project contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Fuzz target (libFuzzer) for what the command-line programs parse: mesh files, sources files,
// numbers in arguments.  The first byte of an input chooses what the rest is:
//   0-3   a mesh file (.off .obj .ply .stl), read as the programs read it (file order, and with
//         repair); a mesh that is read and small then goes through exact_geodesic_distances and
//         isotropic_simplification, whose outputs must be finite
//   4     a sources file, against a fixed 3 x 3 grid
//   5     a number argument (parse_unsigned, parse_double)
// Built with clang and -fsanitize=fuzzer (CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_BUILD_FUZZERS);
// in the normal build the same code is linked with a main() that replays files (the
// regression inputs of test/fuzz/regressions and the seeds), as a ctest.

#include "../../examples/command_line_support.h"

#include <CGAL/Surface_mesh_geodesic_Delaunay/exact_geodesic_distances.h>
#include <CGAL/Surface_mesh_geodesic_Delaunay/isotropic_simplification.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/generators.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

namespace {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace SMGD = CGAL::Surface_mesh_geodesic_Delaunay;

// a broken promise of the library: abort, so that the fuzzer keeps the input
void require(bool ok, const char* what)
{
  if(!ok) {
    std::fprintf(stderr, "fuzz_command_line_input: %s\n", what);
    std::abort();
  }
}

void exercise_mesh(const Mesh& mesh)
{
  if(num_vertices(mesh) < 3 || num_vertices(mesh) > 200) return;
  std::vector<double> d(num_vertices(mesh));
  SMGD::exact_geodesic_distances(mesh, CGAL::make_property_map(d), *vertices(mesh).begin());
  for(double x : d) require(!std::isnan(x) && x >= 0, "a NaN or negative distance");
  Mesh out;
  const SMGD::Isotropic_simplification_result r = SMGD::isotropic_simplification(
    mesh, out, SMGD::parameters::number_of_vertices(std::max<std::size_t>(1, num_vertices(mesh) / 2))
                 .number_of_iterations(2));
  if(r.valid)
    for(auto v : vertices(out)) {
      const K::Point_3& p = out.point(v);
      require(std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z()), "a non-finite output point");
    }
}

void fuzz_mesh_file(const std::uint8_t* data, std::size_t size, const char* extension)
{
  const std::string path = "/tmp/smgd_fuzz_" + std::to_string(::getpid()) + extension;
  {
    std::ofstream f(path, std::ios::binary);
    f.write(reinterpret_cast<const char*>(data), std::streamsize(size));
  }
  for(bool repair : {false, true}) {
    Mesh mesh;
    std::vector<std::vector<std::size_t> > polygons;
    smgd_cli::Read_policy policy;
    policy.repair = repair;
    try {
      smgd_cli::read_triangle_mesh(path, mesh, polygons, policy);
    } catch(const smgd_cli::Input_error&) {
      continue;  // a clear refusal is a correct answer
    }
    {
      // the file-order reading keeps isolated points (as unreachable vertices): judge the rest
      Mesh faces_only = mesh;
      for(auto v : vertices(faces_only))
        if(faces_only.is_isolated(v)) faces_only.remove_vertex(v);
      faces_only.collect_garbage();
      require(CGAL::is_valid_polygon_mesh(faces_only) && CGAL::is_triangle_mesh(faces_only),
              "an invalid mesh was accepted");
    }
    try {
      exercise_mesh(mesh);
    } catch(const std::invalid_argument&) {
      // the library's documented refusals
    }
  }
  std::remove(path.c_str());
}

void fuzz_sources_file(const std::uint8_t* data, std::size_t size)
{
  static const Mesh grid = [] {
    Mesh m;
    CGAL::make_grid(3, 3, m, true);
    return m;
  }();
  std::vector<std::vector<std::size_t> > polygons;
  for(auto f : faces(grid)) {
    polygons.emplace_back();
    for(auto v : CGAL::vertices_around_face(halfedge(f, grid), grid)) polygons.back().push_back(std::size_t(v));
  }
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  std::vector<Mesh::Vertex_index> vertex_sources;
  std::vector<bool> is_vertex;
  typedef SMGD::Exact_geodesic_distances_3<Mesh>::Face_location Face_location;
  try {
    const std::vector<Face_location> fs =
      smgd_cli::read_sources<Face_location>(in, "sources", grid, polygons, vertex_sources, is_vertex);
    require(fs.size() + vertex_sources.size() == is_vertex.size(), "sources lost");
    for(const Face_location& l : fs) {
      require(std::size_t(l.first) < num_faces(grid), "a face out of range");
      double sum = 0;
      for(double w : l.second) { require(w >= 0, "a negative weight"); sum += w; }
      require(std::abs(sum - 1) <= 1e-9, "weights that do not sum to 1");
    }
    for(auto v : vertex_sources) require(std::size_t(v) < num_vertices(grid), "a vertex out of range");
    std::vector<double> d(num_vertices(grid));
    SMGD::Exact_geodesic_distances_3<Mesh> g(grid);
    g.add_sources(vertex_sources);
    g.add_sources(fs);
    for(auto v : vertices(grid)) require(std::isfinite(double(g.distance(v))), "an unreachable grid vertex");
  } catch(const smgd_cli::Input_error&) {
  } catch(const smgd_cli::Usage_error&) {
  }
}

void fuzz_number(const std::uint8_t* data, std::size_t size)
{
  const std::string s(reinterpret_cast<const char*>(data), size);
  try {
    const unsigned long long v = smgd_cli::parse_unsigned(s, "n");
    require(std::to_string(v) == s || s.find_first_not_of("0123456789") == std::string::npos, "a number misread");
  } catch(const smgd_cli::Usage_error&) {
  }
  try {
    require(std::isfinite(smgd_cli::parse_double(s, "x")), "a non-finite number accepted");
  } catch(const smgd_cli::Usage_error&) {
  }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  if(size == 0) return 0;
  static const char* const extensions[] = {".off", ".obj", ".ply", ".stl"};
  const std::uint8_t kind = data[0] % 6;
  if(kind < 4) fuzz_mesh_file(data + 1, size - 1, extensions[kind]);
  else if(kind == 4) fuzz_sources_file(data + 1, size - 1);
  else fuzz_number(data + 1, size - 1);
  return 0;
}

#ifndef SMGD_LIBFUZZER
// replays the files given as arguments (the regression inputs and the seeds)
int main(int argc, char** argv)
{
  int replayed = 0;
  for(int i = 1; i < argc; ++i) {
    std::ifstream f(argv[i], std::ios::binary);
    if(!f) { std::fprintf(stderr, "cannot open %s\n", argv[i]); return 1; }
    const std::string bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
    ++replayed;
  }
  std::printf("replayed %d inputs\n", replayed);
  return replayed > 0 ? 0 : 1;
}
#endif
