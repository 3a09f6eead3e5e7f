// Copyright (c) 2026 The Surface_mesh_geodesic_Delaunay project contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The geodesic Delaunay triangulation of vertex samples: first with the free function
// geodesic_Delaunay_triangulation() (one call, repair included), then with the class
// Geodesic_Delaunay_triangulation_3, which reports why a triangulation is not valid.
//
//   delaunay_triangulation_example [mesh] [samples] [output.off]
//                                  (default: CGAL's elephant, 200, delaunay.off)

#include <CGAL/Surface_mesh_geodesic_Delaunay/Geodesic_Delaunay_triangulation_3.h>
#include <CGAL/Surface_mesh_geodesic_Delaunay/geodesic_Delaunay_triangulation.h>
#include <CGAL/Surface_mesh_geodesic_Delaunay/geodesic_sampling.h>

#include <smgd_support/data.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/Surface_mesh.h>

#include <cstdlib>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef Mesh::Vertex_index vertex_descriptor;
namespace SMGD = CGAL::Surface_mesh_geodesic_Delaunay;

int main(int argc, char** argv)
{
  Mesh mesh;
  try {
    smgd_support::read_mesh(argc > 1 ? argv[1] : "elephant", mesh);
  } catch(const std::exception& e) {
    std::cerr << e.what() << "\n";
    return EXIT_FAILURE;
  }
  const std::size_t n = argc > 2 ? std::stoul(argv[2]) : 200;
  const std::string output = argc > 3 ? argv[3] : "delaunay.off";

  // Random samples, by area: too few or badly placed samples make cells that are not disks.
  std::vector<vertex_descriptor> samples;
  SMGD::random_vertex_samples(mesh, n, std::back_inserter(samples), SMGD::parameters::random_seed(3));

  // 1. The free function: the dual of the exact geodesic Voronoi diagram, with straight edges.
  //    number_of_iterations(k) allows k rounds of repair (samples inserted where the
  //    closed-ball property fails); the result tells whether the dual is valid.
  Mesh dual;
  const bool valid = SMGD::geodesic_Delaunay_triangulation(mesh, samples, dual,
                                                           SMGD::parameters::number_of_iterations(10));
  std::cout << "Delaunay triangulation: " << num_vertices(dual) << " vertices, " << num_faces(dual)
            << " faces, " << (valid ? "valid" : "not valid") << "\n";
  if(!CGAL::IO::write_polygon_mesh(output, dual, CGAL::parameters::stream_precision(17))) {
    std::cerr << "cannot write " << output << "\n";
    return EXIT_FAILURE;
  }

  // 2. The class: the same samples without repair, the failing cells, then the repair.
  SMGD::Geodesic_Delaunay_triangulation_3<Mesh> dt(mesh);
  dt.set_samples(samples);
  std::cout << "without repair: " << dt.edges().size() << " Delaunay edges, " << dt.triangles().size()
            << " triangles, " << dt.cell_defects().size() << " cells fail the closed-ball checks\n";
  const std::size_t added = dt.repair(10);
  std::cout << "repair added " << added << " samples; valid: " << (dt.is_valid() ? "yes" : "no") << "\n";

  // Exact geodesic lengths of the Delaunay edges (one bounded propagation per sample).
  const auto& lengths = dt.edge_lengths();
  double sum = 0;
  for(double l : lengths) sum += l;
  std::cout << "mean geodesic edge length: " << sum / double(lengths.size()) << "\n";
  return EXIT_SUCCESS;
}
