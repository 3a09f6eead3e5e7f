// Copyright (c) 2026 The Surface_mesh_geodesic_Delaunay project contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The exact geodesic Voronoi diagram of vertex samples, written as the input mesh with one
// colour per cell in a PLY file (open it in MeshLab, f3d, ParaView...).  The samples come
// from geodesic farthest-point sampling; the cells from geodesic_Voronoi_labelling().
//
//   voronoi_diagram_example [mesh] [samples] [output.ply]   (default: elephant, 50, voronoi.ply)

#include <CGAL/Surface_mesh_geodesic_Delaunay/geodesic_Voronoi_labelling.h>
#include <CGAL/Surface_mesh_geodesic_Delaunay/geodesic_sampling.h>

#include <smgd_support/data.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/Color.h>
#include <CGAL/Surface_mesh.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef Mesh::Vertex_index vertex_descriptor;
namespace SMGD = CGAL::Surface_mesh_geodesic_Delaunay;

// a colour per label: hues spread by the golden ratio, so that consecutive labels differ
CGAL::IO::Color colour_of(std::size_t label)
{
  const double h = std::fmod(0.618033988749895 * double(label), 1.) * 6.;
  const double x = 1. - std::abs(std::fmod(h, 2.) - 1.);
  const double rgb[6][3] = {{1, x, 0}, {x, 1, 0}, {0, 1, x}, {0, x, 1}, {x, 0, 1}, {1, 0, x}};
  const double* c = rgb[int(h) % 6];
  auto channel = [](double v) { return (unsigned char)(60 + 180 * v); };
  return CGAL::IO::Color(channel(c[0]), channel(c[1]), channel(c[2]));
}

int main(int argc, char** argv)
{
  Mesh mesh;
  try {
    smgd_support::read_mesh(argc > 1 ? argv[1] : "elephant", mesh);
  } catch(const std::exception& e) {
    std::cerr << e.what() << "\n";
    return EXIT_FAILURE;
  }
  const std::size_t n = argc > 2 ? std::stoul(argv[2]) : 50;
  const std::string output = argc > 3 ? argv[3] : "voronoi.ply";

  // n samples by geodesic farthest-point sampling (the first one at random, seeded).
  std::vector<vertex_descriptor> samples;
  SMGD::farthest_point_vertex_samples(mesh, n, std::back_inserter(samples),
                                      SMGD::parameters::random_seed(1));

  // The label of a vertex is the index in `samples` of its nearest sample.
  std::vector<std::size_t> label(num_vertices(mesh));
  SMGD::geodesic_Voronoi_labelling(mesh, samples, CGAL::make_property_map(label));

  // Colour the vertices by cell (samples in black) in the property "v:color", which
  // CGAL's PLY writer saves as red, green, blue.
  Mesh::Property_map<vertex_descriptor, CGAL::IO::Color> colour =
    mesh.add_property_map<vertex_descriptor, CGAL::IO::Color>("v:color").first;
  for(vertex_descriptor v : vertices(mesh))
    colour[v] = label[v] < samples.size() ? colour_of(label[v]) : CGAL::IO::Color(0, 0, 0);
  for(vertex_descriptor s : samples) colour[s] = CGAL::IO::Color(0, 0, 0);

  std::ofstream out(output);
  if(!CGAL::IO::write_PLY(out, mesh)) {
    std::cerr << "cannot write " << output << "\n";
    return EXIT_FAILURE;
  }
  std::cout << samples.size() << " Voronoi cells written to " << output << "\n";
  return EXIT_SUCCESS;
}
