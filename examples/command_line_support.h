// Copyright (c) 2026 The Surface_mesh_geodesic_Delaunay project contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What the command-line programs share: error kinds, strict number parsing,
// reading a triangle mesh in file order, and atomic output files.  Not part
// of the package's API.

#ifndef SMGD_EXAMPLES_COMMAND_LINE_SUPPORT_H
#define SMGD_EXAMPLES_COMMAND_LINE_SUPPORT_H

#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include <unistd.h>

namespace smgd_cli {

/// bad arguments: the program prints its usage too (exit 2)
struct Usage_error : std::runtime_error { using std::runtime_error::runtime_error; };
/// bad input or unwritable output (exit 1)
struct Input_error : std::runtime_error { using std::runtime_error::runtime_error; };

inline unsigned long long parse_unsigned(const std::string& s, const std::string& what)
{
  if(s.empty() || s[0] == '-' || s[0] == '+')
    throw Usage_error(what + ": '" + s + "' is not a non-negative integer");
  errno = 0;
  char* end = nullptr;
  const unsigned long long v = std::strtoull(s.c_str(), &end, 10);
  if(errno != 0 || end == s.c_str() || *end != '\0')
    throw Usage_error(what + ": '" + s + "' is not a non-negative integer");
  return v;
}

inline double parse_double(const std::string& s, const std::string& what)
{
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if(s.empty() || errno != 0 || end == s.c_str() || *end != '\0' || !std::isfinite(v))
    throw Usage_error(what + ": '" + s + "' is not a finite number");
  return v;
}

/// Reads `path` as a polygon soup so that vertex i and face j of `mesh` are the
/// i-th point and the j-th polygon of the file; `polygons` keeps the file's
/// vertex order of each face.  Refuses, with a message, what is not an
/// oriented 2-manifold triangle mesh with finite coordinates.
template <class Mesh>
void read_triangle_mesh_in_file_order(const std::string& path, Mesh& mesh,
                                      std::vector<std::vector<std::size_t> >& polygons)
{
  typedef typename boost::property_traits<
    typename boost::property_map<Mesh, CGAL::vertex_point_t>::type>::value_type Point;
  std::ifstream probe(path);
  if(!probe) throw Input_error("cannot open '" + path + "'");
  probe.close();
  std::vector<Point> points;
  polygons.clear();
  if(!CGAL::IO::read_polygon_soup(path, points, polygons))
    throw Input_error("cannot read '" + path + "' (unknown extension or malformed file)");
  if(polygons.empty()) throw Input_error("'" + path + "' has no face");
  for(const Point& p : points)
    if(!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z()))
      throw Input_error("'" + path + "' has a vertex with a NaN or infinite coordinate");
  for(std::size_t j = 0; j < polygons.size(); ++j) {
    if(polygons[j].size() != 3)
      throw Input_error("face " + std::to_string(j) + " of '" + path + "' has " +
                        std::to_string(polygons[j].size()) +
                        " vertices: only triangle meshes are supported (triangulate first)");
    for(std::size_t i : polygons[j])
      if(i >= points.size()) throw Input_error("face " + std::to_string(j) + " refers to a missing vertex");
  }
  if(!CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh(polygons))
    throw Input_error("'" + path + "' is not an oriented 2-manifold triangle mesh "
                      "(non-manifold edges or vertices, or inconsistent orientation)");
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, polygons, mesh);
  if(num_vertices(mesh) != points.size() || num_faces(mesh) != polygons.size())
    throw Input_error("'" + path + "': the mesh could not be built in file order");
}

/// a temporary name beside `path`, keeping its extension (CGAL's writers pick the format by it)
inline std::string temporary_name(const std::string& path)
{
  const std::size_t slash = path.find_last_of('/');
  const std::size_t dot = path.find_last_of('.');
  const std::string tag = ".tmp" + std::to_string(::getpid());
  if(dot == std::string::npos || (slash != std::string::npos && dot < slash)) return path + tag;
  return path.substr(0, dot) + tag + path.substr(dot);
}

/// writes with `write(temporary path)`, then renames it to `path`: a failed run
/// leaves no file behind; throws `Input_error` on failure
inline void write_atomically(const std::string& path, const std::function<bool(const std::string&)>& write)
{
  const std::string tmp = temporary_name(path);
  {
    // check first, so that CGAL's writers print nothing of their own
    FILE* probe = std::fopen(tmp.c_str(), "w");
    if(!probe) throw Input_error("cannot write '" + path + "'");
    std::fclose(probe);
  }
  bool ok = false;
  try { ok = write(tmp); } catch(...) { ok = false; }
  if(!ok) { std::remove(tmp.c_str()); throw Input_error("cannot write '" + path + "'"); }
  if(std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw Input_error("cannot write '" + path + "'");
  }
}

} // namespace smgd_cli

#endif // SMGD_EXAMPLES_COMMAND_LINE_SUPPORT_H
