// Copyright (c) 2026 The Surface_mesh_geodesic_Delaunay project contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Geodesic Voronoi labelling + Delaunay dual + validity check, on the meshes of
// the exact-geodesic benchmark with 600 to 10,000 random samples (by area,
// seeded), in one process.
//
//   benchmark_geodesic_Delaunay [--farthest-only] [mesh...]
//
// "ours" is the whole of Geodesic_Delaunay_triangulation_3::set_samples() and
// is_valid() (construction of the intrinsic data included); "labelling only"
// is the exact multi-source propagation of the same samples alone
// (Exact_geodesic_distances_3, construction included), so the ratio shows what
// the dual and the checks add.  Also printed: the edge lengths (one bounded run
// per sample) and the repair (rounds until valid), each timed once.
// SMGD_BENCHMARK_REPEATS sets the repeats (default 3).
// Last, farthest_point_vertex_samples() to 600 and 2000 samples from one random vertex (seed 1),
// timed once each (the sampling alone, construction included; wall and process CPU time, which
// is the figure to compare on a busy machine); `--farthest-only` runs only that.

#include <CGAL/Surface_mesh_geodesic_Delaunay/Geodesic_Delaunay_triangulation_3.h>
#include <CGAL/Surface_mesh_geodesic_Delaunay/geodesic_sampling.h>

#include "benchmark_harness.h"

#include <smgd_support/data.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <chrono>
#include <ctime>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

namespace {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef Mesh::Vertex_index vertex_descriptor;
namespace SMGD = CGAL::Surface_mesh_geodesic_Delaunay;
typedef SMGD::Geodesic_Delaunay_triangulation_3<Mesh> DT;

double seconds_since(std::chrono::steady_clock::time_point t0)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// farthest-point sampling, timed once per sample count
void farthest_point_sampling(const std::vector<std::string>& meshes)
{
  std::cout << "farthest_point_vertex_samples() from one random vertex (seed 1), one thread, timed once\n";
  for(const std::string& name : meshes) {
    Mesh mesh;
    try {
      smgd_support::read_mesh(name, mesh);
    } catch(const std::exception& e) {
      std::cout << "  " << name << ": skipped (" << e.what() << ")\n";
      continue;
    }
    for(std::size_t n : {600, 2000}) {
      std::vector<vertex_descriptor> samples;
      const auto t0 = std::chrono::steady_clock::now();
      const std::clock_t c0 = std::clock();
      SMGD::farthest_point_vertex_samples(mesh, n, std::back_inserter(samples), SMGD::parameters::random_seed(1u));
      const double cpu = double(std::clock() - c0) / CLOCKS_PER_SEC;
      const double s = seconds_since(t0);
      std::cout << "  " << name << " (" << num_vertices(mesh) << " vertices) -> " << samples.size()
                << " samples: " << smgd_bench::format_seconds(s) << " wall, " << smgd_bench::format_seconds(cpu)
                << " CPU\n";
    }
  }
}

} // namespace

int main(int argc, char** argv)
{
  std::vector<std::string> meshes(argv + 1, argv + argc);
  const bool farthest_only = !meshes.empty() && meshes.front() == "--farthest-only";
  if(farthest_only) meshes.erase(meshes.begin());
  if(meshes.empty()) meshes = {"bunny00", "armadillo", "refined_elephant"};
  if(farthest_only) { farthest_point_sampling(meshes); return EXIT_SUCCESS; }
  const std::size_t repeats = smgd_bench::repeats_from_environment(3);

  smgd_bench::Comparison_table table("geodesic Voronoi labelling + Delaunay dual + validity (one thread)",
                                     {"vertices", "samples", "edges", "triangles", "valid", "edge lengths",
                                      "repair (added)"},
                                     "ours", "labelling only");
  for(const std::string& name : meshes) {
    Mesh mesh;
    try {
      smgd_support::read_mesh(name, mesh);
    } catch(const std::exception& e) {
      std::cerr << e.what() << "\n";
      table.add_skipped(name, "mesh not available (message above)");
      continue;
    }
    for(std::size_t n : {600, 2000, 10000}) {
      std::vector<vertex_descriptor> samples;
      SMGD::random_vertex_samples(mesh, n, std::back_inserter(samples), SMGD::parameters::random_seed(unsigned(n)));
      std::size_t edges = 0, triangles = 0;
      bool valid = false;
      const smgd_bench::Measurement ours = smgd_bench::measure([&] {
        DT dt(mesh);
        dt.set_samples(samples);
        valid = dt.is_valid();
        edges = dt.edges().size();
        triangles = dt.triangles().size();
      }, repeats);
      const smgd_bench::Measurement labelling = smgd_bench::measure([&] {
        SMGD::Exact_geodesic_distances_3<Mesh> g(mesh);
        g.add_sources(samples);
        std::vector<std::size_t> l(num_vertices(mesh));
        g.nearest_sources(CGAL::make_property_map(l));
        smgd_bench::do_not_optimize(l);
      }, repeats);
      DT dt(mesh);
      dt.set_samples(samples);
      auto t0 = std::chrono::steady_clock::now();
      dt.edge_lengths();
      const double lengths_s = seconds_since(t0);
      t0 = std::chrono::steady_clock::now();
      const std::size_t added = dt.repair();
      const double repair_s = seconds_since(t0);
      const std::string repair = smgd_bench::format_seconds(repair_s) + " (" + std::to_string(added) +
                                 (dt.is_valid() ? "" : ", still invalid") + ")";
      table.add_row(name, {std::to_string(num_vertices(mesh)), std::to_string(samples.size()), std::to_string(edges),
                           std::to_string(triangles), valid ? "yes" : "no", smgd_bench::format_seconds(lengths_s), repair},
                    ours, labelling);
      std::cerr << name << " / " << n << " samples: " << ours.median_seconds << " s\n";
    }
  }
  table.print(std::cout);
  farthest_point_sampling(meshes);
  return EXIT_SUCCESS;
}
