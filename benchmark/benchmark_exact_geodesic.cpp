// Copyright (c) 2026 The Surface_mesh_geodesic_Delaunay project contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Exact geodesic distances, ours against CGAL's Surface_mesh_shortest_path
// (SMSP), on the same mesh and the same random vertex sources, in one process.
//
//   benchmark_exact_geodesic [--large] [--large-smsp]
//
// Rows: bunny00, armadillo, refined_elephant with 1, 100 and 2000 sources.
// --large adds refined_elephant after two Loop subdivisions (711K vertices)
// with 10000 and 2800 sources, ours only; --large-smsp also runs SMSP there
// (about a minute and several GB per row).  --large also adds one source on
// armadillo after one Loop subdivision (104K vertices) and on the 711K mesh,
// ours only, and prints our one-source times beside VTP's (Qin et al. 2016, the
// fastest public exact code), as issue 3 gives them for this machine class:
// VTP is not in this repository, so those are quoted figures, not a run.
// Both sides compute every vertex's distance: ours through
// exact_geodesic_distances() (with nearest sources), SMSP through
// build_sequence_tree() and one shortest_distance_to_source_points() per vertex.
// "edge Dijkstra" is the floor: a multi-source Dijkstra along the mesh edges
// on compact arrays (not exact: an upper bound), to show the room left.
// "max rel diff" compares ours with SMSP (SMSP with many sources sometimes
// misses the nearest source, see test_exact_geodesic.cpp: a large value there
// is investigated by the tests, not here).
// SMGD_BENCHMARK_REPEATS sets the repeats (default 3; SMSP runs once when a
// single run of it takes more than 5 s).  Where SMSP is repeated, the two run
// in turns (ours, SMSP, ours, ...: this machine's speed drifts by tens of
// percent within minutes), and "time ratio in turns" is the median of the
// pairs' ours / SMSP.

#include <CGAL/Surface_mesh_geodesic_Delaunay/exact_geodesic_distances.h>

#include "benchmark_harness.h"

#include <smgd_support/data.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Random.h>
#include <CGAL/Subdivision_method_3/subdivision_methods_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_shortest_path.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <iomanip>
#include <iostream>
#include <queue>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef Mesh::Vertex_index vertex_descriptor;
typedef CGAL::Surface_mesh_shortest_path<CGAL::Surface_mesh_shortest_path_traits<K, Mesh> > SMSP;
namespace SMGD = CGAL::Surface_mesh_geodesic_Delaunay;

std::vector<vertex_descriptor> random_vertices(const Mesh& m, std::size_t n, unsigned seed)
{
  CGAL::Random rnd(seed);
  std::set<vertex_descriptor> chosen;
  std::vector<vertex_descriptor> out;
  while(out.size() < std::min<std::size_t>(n, num_vertices(m))) {
    vertex_descriptor v(Mesh::size_type(rnd.get_int(0, int(num_vertices(m)))));
    if(chosen.insert(v).second) out.push_back(v);
  }
  return out;
}

// the floor: multi-source Dijkstra along edges, on CSR arrays built outside the timing
struct Edge_graph
{
  std::vector<std::size_t> begin;
  std::vector<std::pair<std::size_t, double> > arcs;
  explicit Edge_graph(const Mesh& m) : begin(num_vertices(m) + 1, 0)
  {
    for(auto h : halfedges(m)) ++begin[std::size_t(source(h, m)) + 1];
    for(std::size_t v = 0; v < num_vertices(m); ++v) begin[v + 1] += begin[v];
    arcs.resize(begin.back());
    std::vector<std::size_t> fill(begin.begin(), begin.end() - 1);
    for(auto h : halfedges(m))
      arcs[fill[source(h, m)]++] = std::make_pair(std::size_t(target(h, m)),
        std::sqrt(CGAL::squared_distance(m.point(source(h, m)), m.point(target(h, m)))));
  }
  double run(const std::vector<vertex_descriptor>& sources, std::vector<double>& d) const
  {
    d.assign(begin.size() - 1, std::numeric_limits<double>::infinity());
    typedef std::pair<double, std::size_t> E;
    std::priority_queue<E, std::vector<E>, std::greater<E> > q;
    for(vertex_descriptor s : sources) { d[s] = 0; q.push(E(0., std::size_t(s))); }
    while(!q.empty()) {
      const E e = q.top(); q.pop();
      if(e.first > d[e.second]) continue;
      for(std::size_t k = begin[e.second]; k < begin[e.second + 1]; ++k) {
        const double nd = e.first + arcs[k].second;
        if(nd < d[arcs[k].first]) { d[arcs[k].first] = nd; q.push(E(nd, arcs[k].first)); }
      }
    }
    return d[0];
  }
};

} // namespace

int main(int argc, char** argv)
{
  bool large = false, large_smsp = false;
  for(int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if(a == "--large") large = true;
    else if(a == "--large-smsp") large = large_smsp = true;
    else { std::cerr << "usage: benchmark_exact_geodesic [--large] [--large-smsp]\n"; return EXIT_FAILURE; }
  }
  const std::size_t repeats = smgd_bench::repeats_from_environment(3);

  struct Row { std::string mesh; int loop; std::vector<std::size_t> sources; bool smsp; };
  // VTP's one-source times quoted by issue 3 (measured on a machine like ours), by row label
  const std::vector<std::pair<std::string, double> > vtp_seconds = {
    {"bunny00", 0.28}, {"refined_elephant", 0.27}, {"armadillo +1 Loop", 1.25}, {"refined_elephant +2 Loop", 23.}};
  std::vector<std::pair<std::string, double> > one_source_seconds;   // ours, by row label
  std::vector<Row> rows = {{"bunny00", 0, {1, 100, 2000}, true},
                           {"armadillo", 0, {1, 100, 2000}, true},
                           {"refined_elephant", 0, {1, 100, 2000}, true}};
  if(large) {
    rows.push_back(Row{"refined_elephant", 2, {10000, 2800, 1}, large_smsp});
    rows.push_back(Row{"armadillo", 1, {1}, false});
  }

  smgd_bench::Comparison_table table("exact geodesic distances, all vertices (one thread)",
                                     {"vertices", "sources", "windows", "max rel diff", "edge Dijkstra", "time ratio in turns"},
                                     "ours", "SMSP");
  for(const Row& row : rows) {
    const std::string label = row.mesh + (row.loop ? " +" + std::to_string(row.loop) + " Loop" : "");
    Mesh mesh;
    try {
      smgd_support::read_mesh(row.mesh, mesh);
    } catch(const std::exception& e) {
      std::cerr << e.what() << "\n";
      table.add_skipped(label, "mesh not available (message above)");
      continue;
    }
    if(row.loop > 0)
      CGAL::Subdivision_method_3::Loop_subdivision(mesh, CGAL::parameters::number_of_iterations(row.loop));
    const Edge_graph graph(mesh);

    for(std::size_t n : row.sources) {
      const std::vector<vertex_descriptor> sources = random_vertices(mesh, n, unsigned(n));
      std::vector<double> ours_d(num_vertices(mesh)), smsp_d(num_vertices(mesh)), floor_d;
      std::vector<std::size_t> ours_l(num_vertices(mesh));
      std::size_t windows = 0;

      auto ours_run = [&] {
        SMGD::Exact_geodesic_distances_3<Mesh> g(mesh);
        g.add_sources(sources);
        g.distances(CGAL::make_property_map(ours_d));
        g.nearest_sources(CGAL::make_property_map(ours_l));
        windows = g.statistics().windows_created;
      };
      // (SMSP from one source on the 711K mesh would take tens of minutes: never run)
      const bool smsp_here = row.smsp && !(row.loop > 0 && n == 1);

      smgd_bench::Measurement ours, reference;
      double paired_ratio = -1;
      std::string diff = "-";
      if(smsp_here) {
        auto smsp_run = [&] {
          SMSP smsp(mesh);
          for(vertex_descriptor v : sources) smsp.add_source_point(v);
          smsp.build_sequence_tree();
          for(vertex_descriptor v : vertices(mesh)) smsp_d[v] = smsp.shortest_distance_to_source_points(v).first;
        };
        const auto t0 = std::chrono::steady_clock::now();
        reference = smgd_bench::measure(smsp_run, 1);
        const double once = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        if(once < 5 && repeats > 1) {
          // in turns, so that both sides of the ratio run in the same minutes
          const smgd_bench::Interleaved_measurement both = smgd_bench::measure_interleaved(ours_run, smsp_run, repeats);
          ours = both.ours;
          reference = both.reference;
          paired_ratio = both.median_pair_ratio;
        } else {
          ours = smgd_bench::measure(ours_run, repeats);
        }
        double max_rel = 0;
        for(vertex_descriptor v : vertices(mesh))
          if(smsp_d[v] > 0) max_rel = std::max(max_rel, std::abs(ours_d[v] - smsp_d[v]) / smsp_d[v]);
        std::ostringstream s;
        s.precision(2);
        s << std::scientific << max_rel;
        diff = s.str();
      } else {
        ours = smgd_bench::measure(ours_run, repeats);
        reference.median_seconds = -1;
        reference.peak_bytes = -1;
      }
      const smgd_bench::Measurement floor = smgd_bench::measure([&] { graph.run(sources, floor_d); }, repeats);
      if(n == 1) one_source_seconds.emplace_back(label, ours.median_seconds);
      table.add_row(label, {std::to_string(num_vertices(mesh)), std::to_string(n), std::to_string(windows), diff,
                            smgd_bench::format_seconds(floor.median_seconds),
                            paired_ratio > 0 ? smgd_bench::format_ratio(paired_ratio, 1.) : "-"},
                    ours, reference);
      std::cerr << label << " / " << n << " sources: ours " << ours.median_seconds << " s\n";
    }
  }
  table.print(std::cout);
  std::cout << "\none source, ours beside VTP (Qin et al. 2016; VTP's times as issue 3 quotes them for "
               "this machine class, not run here)\n";
  for(const auto& vtp : vtp_seconds)
    for(const auto& ours : one_source_seconds)
      if(ours.first == vtp.first)
        std::cout << "  " << std::left << std::setw(26) << vtp.first << " ours " << smgd_bench::format_seconds(ours.second)
                  << "   VTP " << smgd_bench::format_seconds(vtp.second) << "   VTP / ours "
                  << std::fixed << std::setprecision(2) << vtp.second / ours.second << "x\n" << std::defaultfloat;
  return EXIT_SUCCESS;
}
