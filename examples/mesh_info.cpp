// Copyright (c) 2026 The Surface_mesh_geodesic_Delaunay project contributors.
// All rights reserved.
//
// This file is part of Surface_mesh_geodesic_Delaunay, a CGAL-style third-party package
// built on CGAL; it is not part of CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : Surface_mesh_geodesic_Delaunay developers

// mesh_info [mesh]
//
// Reads a triangle mesh (a file, or a name such as `bunny00` looked up in CGAL's data set) and
// prints its size and topology (connected components, border loops, Euler characteristic,
// genus) and, through `CGAL::Surface_mesh_geodesic_Delaunay::vertex_angle_sums()`, its vertex
// angle sums: how many vertices are saddles (where geodesics can bend) and the discrete
// Gauss-Bonnet check.

#include <CGAL/Surface_mesh_geodesic_Delaunay/vertex_angle_sums.h>

#include <smgd_support/data.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Real_timer.h>
#include <CGAL/Surface_mesh.h>

#include <cmath>
#include <cstdlib>
#include <exception>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3>                      Mesh;
typedef Mesh::Vertex_index                                  vertex_descriptor;
typedef Mesh::Halfedge_index                                halfedge_descriptor;
typedef Mesh::Face_index                                    face_descriptor;

namespace PMP = CGAL::Polygon_mesh_processing;
namespace SMGD = CGAL::Surface_mesh_geodesic_Delaunay;

namespace {

struct Component
{
  long vertices = 0, edges = 0, faces = 0, border_loops = 0;
  long euler_characteristic() const { return vertices - edges + faces; }
  // for an orientable connected surface: chi = 2 - 2 genus - border loops
  long genus() const { return (2 - euler_characteristic() - border_loops) / 2; }
};

int run(const std::string& name)
{
  CGAL::Real_timer timer;
  timer.start();
  Mesh mesh;
  const std::string path = smgd_support::read_mesh(name, mesh);
  std::cout << "mesh_info: read " << path << " (" << timer.time() << " s)\n";

  // connected components of faces; vertices and edges belong to the component of their faces
  auto component_of = mesh.add_property_map<face_descriptor, std::size_t>("f:component", 0).first;
  const std::size_t number_of_components = PMP::connected_components(mesh, component_of);
  std::vector<Component> components(number_of_components);
  auto face_component = [&](halfedge_descriptor h) {
    return component_of[face(is_border(h, mesh) ? opposite(h, mesh) : h, mesh)];
  };
  long isolated_vertices = 0;
  for(vertex_descriptor v : vertices(mesh))
  {
    if(halfedge(v, mesh) == Mesh::null_halfedge())
      ++isolated_vertices;
    else
      ++components[face_component(halfedge(v, mesh))].vertices;
  }
  for(auto e : edges(mesh))
    ++components[face_component(halfedge(e, mesh))].edges;
  for(face_descriptor f : faces(mesh))
    ++components[component_of[f]].faces;

  auto visited = mesh.add_property_map<halfedge_descriptor, bool>("h:visited", false).first;
  long border_edges = 0;
  for(halfedge_descriptor h : halfedges(mesh))
  {
    if(!is_border(h, mesh))
      continue;
    ++border_edges;
    if(visited[h])
      continue;
    ++components[face_component(h)].border_loops;
    for(halfedge_descriptor g : CGAL::halfedges_around_face(h, mesh))
      visited[g] = true;
  }

  long total_border_loops = 0, total_genus = 0;
  for(const Component& c : components)
  {
    total_border_loops += c.border_loops;
    total_genus += c.genus();
  }
  const long chi = long(num_vertices(mesh)) - long(num_edges(mesh)) + long(num_faces(mesh));
  const CGAL::Bbox_3 box = PMP::bbox(mesh);

  std::cout << "  vertices              " << num_vertices(mesh);
  if(isolated_vertices > 0)
    std::cout << " (" << isolated_vertices << " isolated)";
  std::cout << "\n  edges                 " << num_edges(mesh)
            << "\n  faces                 " << num_faces(mesh) << " triangles"
            << "\n  connected components  " << number_of_components
            << "\n  border loops          " << total_border_loops << " (" << border_edges << " border edges)"
            << "\n  Euler characteristic  " << chi
            << "\n  genus                 " << total_genus << " (sum over the components of (2 - chi - border loops) / 2)"
            << "\n  bounding box          [" << box.xmin() << ", " << box.xmax() << "] x ["
            << box.ymin() << ", " << box.ymax() << "] x [" << box.zmin() << ", " << box.zmax() << "]\n";

  timer.reset();
  auto angle_sum = mesh.add_property_map<vertex_descriptor, double>("v:angle_sum", 0.).first;
  SMGD::vertex_angle_sums(mesh, angle_sum);
  const double seconds = timer.time();

  const double two_pi = 2. * CGAL_PI, flat_tolerance = 1e-6;
  long interior = 0, saddles = 0, flat = 0, border = 0;
  double curvature = 0.;
  for(vertex_descriptor v : vertices(mesh))
  {
    if(halfedge(v, mesh) == Mesh::null_halfedge())
      continue;
    if(is_border(v, mesh))
    {
      ++border;
      curvature += CGAL_PI - angle_sum[v];
      continue;
    }
    ++interior;
    curvature += two_pi - angle_sum[v];
    if(std::abs(angle_sum[v] - two_pi) <= flat_tolerance)
      ++flat;
    else if(angle_sum[v] > two_pi)
      ++saddles;
  }
  std::cout << "  vertex angle sums     computed in " << seconds << " s by "
               "CGAL::Surface_mesh_geodesic_Delaunay::vertex_angle_sums()\n"
            << "    interior vertices   " << interior << ": " << saddles
            << " saddles (angle sum > 2 pi), " << flat << " flat (within " << flat_tolerance
            << " of 2 pi), " << interior - saddles - flat << " convex\n"
            << "    border vertices     " << border << "\n"
            << "    Gauss-Bonnet        total discrete curvature / 2 pi = " << std::setprecision(12)
            << curvature / two_pi << " (Euler characteristic " << chi << ")\n";
  return std::abs(curvature / two_pi - double(chi)) < 1e-6 ? EXIT_SUCCESS : EXIT_FAILURE;
}

} // namespace

int main(int argc, char** argv)
{
  if(argc > 2)
  {
    std::cerr << "usage: " << argv[0] << " [mesh file or name, default bunny00]\n";
    return EXIT_FAILURE;
  }
  try
  {
    return run(argc > 1 ? argv[1] : "bunny00");
  }
  catch(const std::exception& e)
  {
    std::cerr << "mesh_info: " << e.what() << "\n";
    return EXIT_FAILURE;
  }
}
