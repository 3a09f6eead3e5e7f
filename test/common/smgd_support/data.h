// Copyright (c) 2026 The Surface_mesh_geodesic_Delaunay project contributors.
// All rights reserved.
//
// This file is part of Surface_mesh_geodesic_Delaunay, a CGAL-style third-party package
// built on CGAL; it is not part of CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : Surface_mesh_geodesic_Delaunay developers

#ifndef SMGD_SUPPORT_DATA_H
#define SMGD_SUPPORT_DATA_H

// Finding and loading the real meshes used by the tests, examples and benchmarks of this
// project.  NOT part of the installed package: the CMake target `SMGD::support` (see the
// top-level CMakeLists.txt) puts this folder on the include path and defines
//   SMGD_DATA_DIR    the extracted CGAL data set, `<build>/data` (from Debian's libcgal-demo),
//   SMGD_SOURCE_DIR  the source tree (for `../shared/meshes` beside it).
//
// Search order of `find_mesh(name)`:
//   1. `name` itself, if it is the path of an existing file;
//   2. every directory of the environment variable SMGD_EXTRA_MESH_DIRS (colon separated);
//   3. SMGD_DATA_DIR/meshes (CGAL's data set);
//   4. SMGD_SOURCE_DIR/../shared/meshes, if it exists.
// In each directory, `name` is tried as given, then with the extensions .off, .obj, .ply, .stl.
// A `name` with a '/' is a path: it is not searched for.

#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/helpers.h>

#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#ifndef SMGD_DATA_DIR
#  error "SMGD_DATA_DIR is not defined: link the CMake target SMGD::support"
#endif
#ifndef SMGD_SOURCE_DIR
#  error "SMGD_SOURCE_DIR is not defined: link the CMake target SMGD::support"
#endif

namespace smgd_support {

/// Thrown by `find_mesh()` when no directory holds the requested mesh.
struct Missing_data_error : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

/// Thrown by `read_mesh()` when a file exists but cannot be read as a (triangle) mesh.
struct Mesh_read_error : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

namespace detail {

inline bool is_regular_file(const std::string& path)
{
  std::error_code error;
  return std::filesystem::is_regular_file(path, error);
}

inline bool is_directory(const std::string& path)
{
  std::error_code error;
  return std::filesystem::is_directory(path, error);
}

} // namespace detail

/// The directory of CGAL's extracted data set (`<build>/data`).
inline std::string data_directory() { return SMGD_DATA_DIR; }

/// The directories searched by `find_mesh()`, in order (directories that do not exist are
/// included: the error message lists them).
inline std::vector<std::string> mesh_search_directories()
{
  std::vector<std::string> dirs;
  if(const char* extra = std::getenv("SMGD_EXTRA_MESH_DIRS"))
  {
    std::stringstream list(extra);
    std::string dir;
    while(std::getline(list, dir, ':'))
      if(!dir.empty())
        dirs.push_back(dir);
  }
  dirs.push_back(data_directory() + "/meshes");
  const std::string shared = std::string(SMGD_SOURCE_DIR) + "/../shared/meshes";
  if(detail::is_directory(shared))
    dirs.push_back(shared);
  return dirs;
}

/// returns the path of the mesh called `name` (e.g. `"bunny00"` gives
/// `<build>/data/meshes/bunny00.off`); throws `Missing_data_error` naming the directories
/// searched and the Debian package `libcgal-demo` when there is none.
inline std::string find_mesh(const std::string& name)
{
  if(detail::is_regular_file(name))
    return name;

  std::ostringstream message;
  if(name.find('/') != std::string::npos)
  {
    message << "mesh file '" << name << "' does not exist";
  }
  else
  {
    static const char* const extensions[] = { "", ".off", ".obj", ".ply", ".stl" };
    const std::vector<std::string> dirs = mesh_search_directories();
    for(const std::string& dir : dirs)
      for(const char* extension : extensions)
      {
        const std::string candidate = dir + "/" + name + extension;
        if(detail::is_regular_file(candidate))
          return candidate;
      }
    message << "mesh '" << name << "' not found; searched:";
    for(const std::string& dir : dirs)
      message << " " << dir << (detail::is_directory(dir) ? "" : " (missing)") << ";";
    message << " with the extensions .off .obj .ply .stl.";
  }
  message << " CGAL's meshes come from the Debian package libcgal-demo "
             "(/usr/share/doc/libcgal-dev/data.tar.gz): run 'bash scripts/install_dependencies.sh' "
             "(or 'apt-get install libcgal-demo') and re-run cmake, which extracts them into "
          << data_directory()
          << "; other directories can be added with SMGD_EXTRA_MESH_DIRS=dir1:dir2";
  throw Missing_data_error(message.str());
}

/// reads the mesh `name_or_path` (resolved by `find_mesh()`) into `mesh` with
/// `CGAL::IO::read_polygon_mesh()`; throws `Missing_data_error` when it is not found and
/// `Mesh_read_error` when it cannot be read, is empty or (if `require_triangle_mesh`) is not a
/// triangle mesh.  Returns the path that was read.
template <typename PolygonMesh>
std::string read_mesh(const std::string& name_or_path, PolygonMesh& mesh,
                      bool require_triangle_mesh = true)
{
  const std::string path = find_mesh(name_or_path);
  CGAL::clear(mesh);
  if(!CGAL::IO::read_polygon_mesh(path, mesh))
    throw Mesh_read_error("cannot read '" + path + "' as a polygon mesh with "
                          "CGAL::IO::read_polygon_mesh (unsupported format, or the polygons "
                          "do not form an oriented 2-manifold)");
  if(faces(mesh).empty())
    throw Mesh_read_error("'" + path + "' contains no face");
  if(require_triangle_mesh && !CGAL::is_triangle_mesh(mesh))
    throw Mesh_read_error("'" + path + "' is not a triangle mesh");
  return path;
}

/// returns the mesh `name_or_path`, read by `read_mesh()`.
template <typename PolygonMesh>
PolygonMesh load_mesh(const std::string& name_or_path, bool require_triangle_mesh = true)
{
  PolygonMesh mesh;
  read_mesh(name_or_path, mesh, require_triangle_mesh);
  return mesh;
}

} // namespace smgd_support

#endif // SMGD_SUPPORT_DATA_H
