// Copyright (c) 2026 The Surface_mesh_geodesic_Delaunay project contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Generated meshes for tests whose answer is known in closed form.

#ifndef SMGD_SUPPORT_GENERATED_MESHES_H
#define SMGD_SUPPORT_GENERATED_MESHES_H

#include <CGAL/Random.h>
#include <CGAL/Surface_mesh.h>

#include <vector>

namespace smgd_support {

/// The square [0,n]^2 in the plane z = 0, cut into n x n cells whose inner grid
/// points are jittered by up to 0.3 and whose diagonals are chosen at random:
/// a flat, convex, irregularly triangulated domain (geodesics are straight).
template <class Point>
CGAL::Surface_mesh<Point> flat_jittered_grid(int n, unsigned seed)
{
  typedef CGAL::Surface_mesh<Point> Mesh;
  typedef typename Mesh::Vertex_index vertex_descriptor;
  Mesh m;
  CGAL::Random rnd(seed);
  std::vector<vertex_descriptor> v((n + 1) * (n + 1));
  for(int j = 0; j <= n; ++j)
    for(int i = 0; i <= n; ++i) {
      double x = i, y = j;
      if(i > 0 && i < n) x += rnd.get_double(-0.3, 0.3);
      if(j > 0 && j < n) y += rnd.get_double(-0.3, 0.3);
      v[j * (n + 1) + i] = m.add_vertex(Point(x, y, 0));
    }
  for(int j = 0; j < n; ++j)
    for(int i = 0; i < n; ++i) {
      const vertex_descriptor a = v[j * (n + 1) + i], b = v[j * (n + 1) + i + 1],
                              c = v[(j + 1) * (n + 1) + i + 1], d = v[(j + 1) * (n + 1) + i];
      if(rnd.get_bool()) { m.add_face(a, b, c); m.add_face(a, c, d); }
      else { m.add_face(a, b, d); m.add_face(b, c, d); }
    }
  return m;
}

} // namespace smgd_support

#endif // SMGD_SUPPORT_GENERATED_MESHES_H
