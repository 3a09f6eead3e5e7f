// Copyright (c) 2026 The Surface_mesh_geodesic_Delaunay project contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The same algorithms on CGAL::Polyhedron_3 instead of CGAL::Surface_mesh: any model of
// FaceListGraph works.  Polyhedron_3 with the default items has no vertex indices, so results
// go to maps keyed by vertex handle; the package builds the index maps it needs itself.
//
//   polyhedron_example [mesh] [vertices] [output.off]   (default: CGAL's elephant, 300, polyhedron_out.off)

#include <CGAL/Surface_mesh_geodesic_Delaunay/exact_geodesic_distances.h>
#include <CGAL/Surface_mesh_geodesic_Delaunay/isotropic_simplification.h>

#include <smgd_support/data.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>
#include <CGAL/boost/graph/properties_Polyhedron_3.h>

#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <map>
#include <string>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Polyhedron_3<K> Polyhedron;
typedef boost::graph_traits<Polyhedron>::vertex_descriptor vertex_descriptor;   // Polyhedron::Vertex_handle
namespace SMGD = CGAL::Surface_mesh_geodesic_Delaunay;

int main(int argc, char** argv)
{
  Polyhedron poly;
  try {
    smgd_support::read_mesh(argc > 1 ? argv[1] : "elephant", poly);
  } catch(const std::exception& e) {
    std::cerr << e.what() << "\n";
    return EXIT_FAILURE;
  }
  const std::size_t n = argc > 2 ? std::stoul(argv[2]) : 300;
  const std::string output = argc > 3 ? argv[3] : "polyhedron_out.off";

  // Distances from the first vertex into a std::map, wrapped as a property map.
  std::map<vertex_descriptor, double> distance;
  const vertex_descriptor source = *vertices(poly).begin();
  SMGD::exact_geodesic_distances(poly, boost::make_assoc_property_map(distance), source);
  double farthest = 0;
  for(const auto& vd : distance) farthest = (std::max)(farthest, vd.second);
  std::cout << "farthest vertex from the first one: " << farthest << " (" << distance.size() << " vertices)\n";

  // Simplification from a Polyhedron_3 into a Polyhedron_3.
  Polyhedron out;
  const SMGD::Isotropic_simplification_result r =
    SMGD::isotropic_simplification(poly, out, SMGD::parameters::number_of_vertices(n).random_seed(1));
  std::cout << "simplified: " << num_vertices(out) << " vertices, " << num_faces(out) << " faces, "
            << (r.valid ? "valid" : "NOT valid") << "\n";
  if(!CGAL::IO::write_polygon_mesh(output, out, CGAL::parameters::stream_precision(17))) {
    std::cerr << "cannot write " << output << "\n";
    return EXIT_FAILURE;
  }
  return r.valid ? EXIT_SUCCESS : EXIT_FAILURE;
}
