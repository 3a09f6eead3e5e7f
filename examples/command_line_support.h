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
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/boost/graph/helpers.h>

#include <CGAL/Surface_mesh_geodesic_Delaunay/internal/Polygon_soup_check.h>

#include "plain_off_reader.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <unistd.h>

namespace smgd_cli {

/// bad arguments: the program prints its usage too (exit 2)
struct Usage_error : std::runtime_error { using std::runtime_error::runtime_error; };
/// bad input or unwritable output (exit 1)
struct Input_error : std::runtime_error { using std::runtime_error::runtime_error; };

// A number is its digits and nothing else: strtoull/strtod would also skip
// leading white space and take a sign, which a token never has.
inline bool starts_like_a_number(const std::string& s)
{
  return !s.empty() && !std::isspace(static_cast<unsigned char>(s[0]));
}

inline unsigned long long parse_unsigned(const std::string& s, const std::string& what)
{
  if(!starts_like_a_number(s) || s[0] == '-' || s[0] == '+')
    throw Usage_error(what + ": '" + s + "' is not a non-negative integer");
  errno = 0;
  char* end = nullptr;
  const unsigned long long v = std::strtoull(s.c_str(), &end, 10);
  // the whole string: a NUL inside it (possible in a file's token) is not the end
  if(errno != 0 || end == s.c_str() || end != s.c_str() + s.size())
    throw Usage_error(what + ": '" + s + "' is not a non-negative integer");
  return v;
}

inline double parse_double(const std::string& s, const std::string& what)
{
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if(!starts_like_a_number(s) || errno != 0 || end == s.c_str() || end != s.c_str() + s.size() || !std::isfinite(v))
    throw Usage_error(what + ": '" + s + "' is not a finite number");
  return v;
}

inline unsigned long long file_size_in_bytes(const std::string& path)
{
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  const std::streamoff n = in ? std::streamoff(in.tellg()) : std::streamoff(-1);
  return n < 0 ? 0 : (unsigned long long)n;
}

// Every declared element takes at least a byte of the file: CGAL 5.5's readers
// allocate for all of them before reading one (an OFF file of 50 bytes that
// declared 422 million vertices asked for 10 GB; found by the fuzz target).
inline void check_declared_count(const std::string& path, unsigned long long count, const std::string& what,
                                 unsigned long long bytes)
{
  if(count > bytes)
    throw Input_error("cannot read '" + path + "' (its header declares " + std::to_string(count) + " " + what +
                      ", more than its " + std::to_string(bytes) + " bytes can hold)");
}

/// PLY: CGAL 5.5's reader dereferences a null element when a `property` line
/// comes before any `element` line (found by the fuzz target); element counts
/// beyond the file's size.
inline void check_ply_header(const std::string& path)
{
  const unsigned long long bytes = file_size_in_bytes(path);
  std::ifstream in(path, std::ios::binary);
  std::string line;
  bool element = false;
  for(std::size_t n = 0; std::getline(in, line) && n < 100000; ++n) {
    if(!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream ls(line);
    std::string keyword;
    ls >> keyword;
    if(n == 0 && keyword != "ply") return;  // not PLY: CGAL's readers decide
    if(keyword == "end_header") return;
    if(keyword == "element") {
      element = true;
      std::string name, count;
      ls >> name >> count;
      if(!count.empty() && count.find_first_not_of("0123456789") == std::string::npos && count.size() < 20)
        check_declared_count(path, std::stoull(count), "elements '" + name + "'", bytes);
    }
    if(keyword == "property" && !element)
      throw Input_error("cannot read '" + path + "' (malformed PLY header: a property before any element)");
  }
}

/// OFF (text or binary): vertex and face counts beyond the file's size.
/// Anything this does not recognise is left to CGAL's reader.
inline void check_off_header(const std::string& path)
{
  const unsigned long long bytes = file_size_in_bytes(path);
  std::ifstream in(path, std::ios::binary);
  std::string head(4096, '\0');
  in.read(&head[0], std::streamsize(head.size()));
  head.resize(std::size_t(in.gcount()));
  std::size_t pos = 0;
  auto skip_blanks_and_comments = [&]() {  // '#' comments run to the end of the line
    for(;;) {
      while(pos < head.size() && std::isspace(static_cast<unsigned char>(head[pos]))) ++pos;
      if(pos < head.size() && head[pos] == '#') { while(pos < head.size() && head[pos] != '\n') ++pos; continue; }
      break;
    }
  };
  auto next_token = [&]() {  // white-space separated
    skip_blanks_and_comments();
    const std::size_t start = pos;
    while(pos < head.size() && !std::isspace(static_cast<unsigned char>(head[pos])) && head[pos] != '#') ++pos;
    return head.substr(start, pos - start);
  };
  // the keyword as CGAL 5.5 reads it: the first character after the comment lines and the
  // letters and digits after it; the character that ends it is consumed, so "OFF:" is "OFF"
  // (found by the fuzz target: an "OFF:" file with a vertex index -1 reached CGAL's cast)
  const std::string magic = [&]() {
    skip_blanks_and_comments();
    if(pos >= head.size()) return std::string();
    const std::size_t start = pos++;
    while(pos < head.size() && std::isalnum(static_cast<unsigned char>(head[pos]))) ++pos;
    const std::string keyword = head.substr(start, pos - start);
    if(pos < head.size()) ++pos;
    return keyword;
  }();
  if(magic.size() < 3 || magic.compare(magic.size() - 3, 3, "OFF") != 0) return;
  if(magic.find('n') != std::string::npos) next_token();  // nOFF: the dimension comes first
  unsigned long long count[2] = {0, 0};
  std::size_t line_end = head.find('\n');
  const bool binary = line_end != std::string::npos && head.substr(0, line_end).find("BINARY") != std::string::npos;
  if(binary) {  // three big-endian 32-bit integers after the header line
    pos = line_end + 1;
    if(magic.find('n') != std::string::npos) pos += 4;
    if(pos + 8 > head.size()) return;
    unsigned long long little[2] = {0, 0};
    for(int k = 0; k < 2; ++k)
      for(int b = 0; b < 4; ++b) {
        count[k] = (count[k] << 8) | static_cast<unsigned char>(head[pos + 4 * k + b]);
        little[k] |= (unsigned long long)static_cast<unsigned char>(head[pos + 4 * k + b]) << (8 * b);
      }
    if((count[0] > bytes || count[1] > bytes) && little[0] <= bytes && little[1] <= bytes)
      throw Input_error("cannot read '" + path + "' (a binary OFF file with little-endian counts, " +
                        std::to_string(little[0]) + " vertices and " + std::to_string(little[1]) +
                        " faces: the format, and CGAL's reader, are big-endian)");
  } else {
    for(int k = 0; k < 2; ++k) {
      const std::string t = next_token();
      if(t.empty() || t.size() >= 20 || t.find_first_not_of("0123456789") != std::string::npos) return;
      count[k] = std::stoull(t);
    }
  }
  check_declared_count(path, count[0], "vertices", bytes);
  check_declared_count(path, count[1], "faces", bytes);
  if(binary) return;
  // Text: each face line starts with its number of corners, which CGAL 5.5's reader takes as a
  // double and casts to size_t (undefined when negative or huge) before allocating that many
  // (found by the fuzz target).  Read the face lines as it does (a line a vertex, then a line a
  // face, comment lines and blanks skipped), in the plain layout only: "[ST][C][N]OFF", then
  // the three counts, alone on their line.
  static const char* const plain[] = {"OFF", "COFF", "NOFF", "CNOFF", "STOFF", "STCOFF", "STNOFF", "STCNOFF"};
  if(std::find_if(std::begin(plain), std::end(plain), [&](const char* m) { return magic == m; }) == std::end(plain))
    return;
  const std::string edges = next_token();
  if(edges.empty() || edges.find_first_not_of("0123456789") != std::string::npos) return;
  const std::size_t counts_end = pos;
  while(pos < head.size() && head[pos] != '\n' && std::isspace(static_cast<unsigned char>(head[pos]))) ++pos;
  if(pos >= head.size() || head[pos] != '\n') return;
  std::ifstream body(path, std::ios::binary);
  body.seekg(std::streamoff(counts_end));
  std::string line;
  auto next_line = [&]() -> bool {
    char c;
    while(body.get(c)) {
      if(std::isspace(static_cast<unsigned char>(c))) continue;
      if(c == '#') { std::getline(body, line); continue; }
      body.putback(c);
      return bool(std::getline(body, line));
    }
    return false;
  };
  for(unsigned long long v = 0; v < count[0]; ++v)
    if(!next_line()) return;
  for(unsigned long long f = 0; f < count[1]; ++f) {
    if(!next_line()) return;
    const std::size_t hash = line.find('#');
    if(hash != std::string::npos) line.erase(hash);
    // (strtod, not an istringstream a line: 14 ms instead of 50 on refined_elephant, against
    // 92 ms for CGAL's read; it also takes "inf" and "nan", which CGAL's reader fails on anyway)
    const char* cursor = line.c_str();
    auto next_number = [&cursor](double& x) {
      char* end = nullptr;
      x = std::strtod(cursor, &end);
      if(end == cursor) return false;
      cursor = end;
      return true;
    };
    double corners = 0;
    if(!next_number(corners)) return;  // the reader fails there too
    if(!(corners >= 0) || corners > double(bytes)) {
      std::ostringstream what;
      what << "cannot read '" << path << "' (face " << f << " declares " << corners << " corners, ";
      if(corners < 0) what << "a negative count)";
      else if(!(corners >= 0)) what << "not a count)";
      else what << "more than its " << bytes << " bytes can hold)";
      throw Input_error(what.str());
    }
    // the corners' vertex indices, cast the same way
    double index = 0;
    for(double k = 0; k < corners && next_number(index); ++k)
      if(!(index >= 0) || !(index < double(count[0])))
        throw Input_error("cannot read '" + path + "' (face " + std::to_string(f) +
                          " refers to a vertex that does not exist)");
  }
}

/// The smallest corner angle of the triangle abc, in radians (0 when degenerate).
template <class Point>
double smallest_corner_angle(const Point& a, const Point& b, const Point& c)
{
  const Point* p[3] = {&a, &b, &c};
  double smallest = 4;
  for(int i = 0; i < 3; ++i) {
    const Point &o = *p[i], &u = *p[(i + 1) % 3], &w = *p[(i + 2) % 3];
    const double ux = u.x() - o.x(), uy = u.y() - o.y(), uz = u.z() - o.z();
    const double wx = w.x() - o.x(), wy = w.y() - o.y(), wz = w.z() - o.z();
    const double cx = uy * wz - uz * wy, cy = uz * wx - ux * wz, cz = ux * wy - uy * wx;
    const double angle = std::atan2(std::sqrt(cx * cx + cy * cy + cz * cz), ux * wx + uy * wy + uz * wz);
    smallest = std::min(smallest, std::isfinite(angle) ? angle : 0.);
  }
  return smallest;
}

/// The polygons of more than three corners split into fans, each from the corner that gives
/// its triangles the largest smallest angle among the corners whose diagonals are not edges
/// already (then the surface stays a 2-manifold; corner 0 beyond 64 corners).  The first
/// triangle of polygon j stays at position j, because face sources name the file's faces; the
/// others are appended.  Our own, because CGAL 5.5's triangulate_faces() crashed inside its
/// constrained triangulation on a degenerate polygon and broke the halfedge structure where a
/// diagonal was already an edge (both found by the fuzz target).
template <class Point>
std::vector<std::vector<std::size_t> > fan_triangulated(const std::vector<Point>& points,
                                                        const std::vector<std::vector<std::size_t> >& polygons)
{
  typedef std::pair<std::size_t, std::size_t> Edge;
  std::vector<Edge> edges;
  for(const std::vector<std::size_t>& poly : polygons)
    for(std::size_t i = 0; i < poly.size(); ++i)
      edges.push_back(std::minmax(poly[i], poly[(i + 1) % poly.size()]));
  std::sort(edges.begin(), edges.end());
  auto is_edge = [&edges](std::size_t u, std::size_t v) {
    return std::binary_search(edges.begin(), edges.end(), Edge(std::minmax(u, v)));
  };
  std::vector<std::vector<std::size_t> > out(polygons);
  for(std::size_t j = 0; j < polygons.size(); ++j) {
    const std::vector<std::size_t>& poly = polygons[j];
    const std::size_t k = poly.size();
    if(k <= 3) continue;
    std::size_t apex = 0;
    if(k <= 64) {
      double best = -2;
      for(std::size_t a = 0; a < k; ++a) {
        bool new_diagonals = true;
        for(std::size_t i = 2; i + 1 < k && new_diagonals; ++i) new_diagonals = !is_edge(poly[a], poly[(a + i) % k]);
        double worst = 4;
        for(std::size_t i = 1; i + 1 < k; ++i)
          worst = std::min(worst, smallest_corner_angle(points[poly[a]], points[poly[(a + i) % k]],
                                                        points[poly[(a + i + 1) % k]]));
        if(!new_diagonals) worst -= 5;  // only when no corner has new diagonals only
        if(worst > best) { best = worst; apex = a; }
      }
    }
    for(std::size_t i = 1; i + 1 < k; ++i) {
      std::vector<std::size_t> triangle = {poly[apex], poly[(apex + i) % k], poly[(apex + i + 1) % k]};
      if(i == 1) out[j] = triangle;
      else out.push_back(triangle);
    }
  }
  return out;
}

/// What `read_triangle_mesh()` may change in the file's polygons.
struct Read_policy
{
  /// split polygons of more than three vertices into triangles (with
  /// `fan_triangulated()`); otherwise refuse them
  bool triangulate_polygons = true;
  /// repair the soup first: merge duplicate points, drop degenerate and
  /// duplicate polygons and isolated points, orient it consistently and split
  /// non-manifold vertices (`repair_polygon_soup()`, `orient_polygon_soup()`);
  /// vertex and face numbers then no longer follow the file
  bool repair = false;
  /// without repair: reverse polygons to orient the soup consistently when
  /// that needs no new point (the numbering stays the file's); refuse otherwise
  bool orient = true;
};

/// What `read_triangle_mesh()` changed, for a note on stderr.
struct Read_report
{
  std::size_t polygons_triangulated = 0;
  std::size_t points_before_repair = 0, polygons_before_repair = 0;
  bool repaired = false;          // the repair changed the soup
  bool orientation_changed = false; // orient_polygon_soup() had to split vertices or flip polygons
  std::size_t polygons_reversed = 0;  // without repair: polygons turned to orient the soup

  /// one line ("" when nothing changed)
  std::string note(const std::string& path, std::size_t points, std::size_t polygons) const
  {
    std::string s;
    if(repaired)
      s += "repaired '" + path + "' (" + std::to_string(points_before_repair) + " points, " +
           std::to_string(polygons_before_repair) + " polygons -> " + std::to_string(points) + " points, " +
           std::to_string(polygons) + " polygons" +
           (orientation_changed ? ", orientation fixed or non-manifold vertices split" : "") + ")";
    if(polygons_reversed > 0)
      s += std::string(s.empty() ? "" : "; ") + "reversed " + std::to_string(polygons_reversed) +
           " faces to orient the mesh consistently";
    if(polygons_triangulated > 0)
      s += std::string(s.empty() ? "" : "; ") + "triangulated " + std::to_string(polygons_triangulated) +
           " polygons of more than three vertices";
    return s;
  }
};

/// Reads `path` as a polygon soup and builds `mesh` from it.  Without repair,
/// vertex i is the i-th point of the file, face j the j-th polygon when it is a
/// triangle (the triangles of split polygons come after the file's faces), and
/// `polygons` keeps the file's vertex order of each face.  Refuses, with a
/// message, what is not an oriented 2-manifold polygon mesh with finite
/// coordinates after the changes the policy allows.
template <class Mesh>
Read_report read_triangle_mesh(const std::string& path, Mesh& mesh,
                               std::vector<std::vector<std::size_t> >& polygons,
                               const Read_policy& policy = Read_policy())
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  typedef typename boost::property_traits<
    typename boost::property_map<Mesh, CGAL::vertex_point_t>::type>::value_type Point;
  std::ifstream probe(path);
  if(!probe) throw Input_error("cannot open '" + path + "'");
  probe.close();
  std::vector<Point> points;
  polygons.clear();
  // what polygon_soup_to_polygon_mesh() needs (PMP::is_polygon_soup_a_polygon_mesh()'s answer,
  // 250-470 ms on bunny00 there, 36 ms here)
  auto manifold_soup = [](const std::vector<std::vector<std::size_t> >& soup, std::size_t n) {
    return CGAL::Surface_mesh_geodesic_Delaunay::internal::is_oriented_manifold_soup(soup, n);
  };
  check_ply_header(path);
  check_off_header(path);
  // a plain text OFF file through the fast path (what it is not sure of, CGAL reads)
  const bool off = path.size() > 4 && path.compare(path.size() - 4, 4, ".off") == 0;
  bool read = false;
  if(off)
    try { read = read_plain_text_off(path, points, polygons); } catch(...) { read = false; }
  if(!read)
    try { read = CGAL::IO::read_polygon_soup(path, points, polygons); } catch(...) { read = false; }
  if(!read) throw Input_error("cannot read '" + path + "' (unknown extension or malformed file)");
  if(points.empty()) throw Input_error("'" + path + "' has no vertex");
  if(polygons.empty()) throw Input_error("'" + path + "' has no face (a point set or polylines, not a surface)");
  for(const Point& p : points)
    if(!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z()))
      throw Input_error("'" + path + "' has a vertex with a NaN or infinite coordinate");
  for(std::size_t j = 0; j < polygons.size(); ++j) {
    if(polygons[j].size() < 3)
      throw Input_error("face " + std::to_string(j) + " of '" + path + "' has " +
                        std::to_string(polygons[j].size()) + " vertices: a face needs at least 3");
    if(polygons[j].size() > 3 && !policy.triangulate_polygons)
      throw Input_error("face " + std::to_string(j) + " of '" + path + "' has " +
                        std::to_string(polygons[j].size()) +
                        " vertices: only triangle meshes are supported (triangulate first)");
    for(std::size_t i : polygons[j])
      if(i >= points.size())
        throw Input_error("face " + std::to_string(j) + " of '" + path + "' refers to vertex " +
                          std::to_string(i) + ", which does not exist");
  }
  // CGAL 5.5's orient_polygon_soup() loops forever on a polygon that uses a vertex twice (found
  // by the corpus run): the repair removes such polygons, the file-order reading refuses them
  auto refuse_repeated_vertices = [&]() {
    for(std::size_t j = 0; j < polygons.size(); ++j) {
      std::vector<std::size_t> sorted = polygons[j];
      std::sort(sorted.begin(), sorted.end());
      const auto twice = std::adjacent_find(sorted.begin(), sorted.end());
      if(twice != sorted.end())
        throw Input_error("face " + std::to_string(j) + " of '" + path + "' uses vertex " +
                          std::to_string(*twice) + " twice");
    }
  };
  Read_report report;
  bool polygons_are_manifold = false;   // known to be, `polygons` as they are now
  if(!policy.repair) refuse_repeated_vertices();
  if(policy.repair) {
    report.points_before_repair = points.size();
    report.polygons_before_repair = polygons.size();
    PMP::repair_polygon_soup(points, polygons);
    if(polygons.empty()) throw Input_error("'" + path + "' has no face left after removing degenerate faces");
    refuse_repeated_vertices();
    // (an oriented manifold soup, the common case, is left as it is by orient_polygon_soup(),
    // which takes 170 ms on bunny00)
    polygons_are_manifold = manifold_soup(polygons, points.size());
    if(!polygons_are_manifold) {
      const std::vector<std::vector<std::size_t> > before = polygons;
      const std::size_t points_before = points.size();
      // false when points had to be duplicated (non-manifold vertices or edges)
      const bool oriented = PMP::orient_polygon_soup(points, polygons);
      report.orientation_changed = !oriented || points.size() != points_before || polygons != before;
    }
    report.repaired = report.orientation_changed || points.size() != report.points_before_repair ||
                      polygons.size() != report.polygons_before_repair;
  }
  // without repair, `polygons` stays as in the file; the mesh may be built from reversed ones
  std::vector<std::vector<std::size_t> > oriented;
  const std::vector<std::vector<std::size_t> >* faces = &polygons;
  if(!policy.repair && policy.orient) {
    polygons_are_manifold = manifold_soup(polygons, points.size());
    if(!polygons_are_manifold) {
      std::vector<Point> oriented_points = points;
      oriented = polygons;
      // orient_polygon_soup() only appends points (copies of non-manifold ones): none may come
      if(PMP::orient_polygon_soup(oriented_points, oriented) && oriented_points.size() == points.size()) {
        for(std::size_t j = 0; j < polygons.size(); ++j)
          if(oriented[j] != polygons[j]) ++report.polygons_reversed;
        faces = &oriented;
      }
    }
  }
  // (the check is linear but not free: 0.65 s at 711K vertices, most of it page faults on its
  // arrays, so not made twice)
  if(!(faces == &polygons && polygons_are_manifold) && !manifold_soup(*faces, points.size()))
    throw Input_error("'" + path + "' is not an oriented 2-manifold surface (non-manifold edges or vertices, "
                      "or faces with repeated vertices)");
  for(const auto& polygon : *faces)
    if(polygon.size() > 3) ++report.polygons_triangulated;
  std::vector<std::vector<std::size_t> > triangles;
  if(report.polygons_triangulated > 0) {
    triangles = fan_triangulated(points, *faces);
    faces = &triangles;
    if(!manifold_soup(*faces, points.size()))
      throw Input_error("'" + path + "': triangulating its polygons gave a non-manifold surface (a polygon's "
                        "diagonal is already an edge)");
  }
  PMP::polygon_soup_to_polygon_mesh(points, *faces, mesh);
  if(num_vertices(mesh) != points.size() || num_faces(mesh) != faces->size())
    throw Input_error("'" + path + "': the mesh could not be built in file order");
  return report;
}

/// Reads `path` keeping the file's numbering (vertex i = the i-th point): as
/// `read_triangle_mesh()` without repair and without triangulation.
template <class Mesh>
void read_triangle_mesh_in_file_order(const std::string& path, Mesh& mesh,
                                      std::vector<std::vector<std::size_t> >& polygons)
{
  Read_policy policy;
  policy.triangulate_polygons = false;
  read_triangle_mesh(path, mesh, polygons, policy);
}

/// Reads a sources list (one source a line: `v I` for vertex I, `f I b0 b1 b2` for face I
/// with barycentric weights in the file's vertex order of the face; `#` starts a comment)
/// from `in`; `name` names it in messages.  Vertex sources go to `vertex_sources` and face
/// sources are returned; `is_vertex` records the kinds in the order given.  Vertex and face
/// numbers are those of the file (`polygons` as `read_triangle_mesh()` returns them).
template <class Face_location, class Mesh>
std::vector<Face_location>
read_sources(std::istream& in, const std::string& name, const Mesh& mesh,
             const std::vector<std::vector<std::size_t> >& polygons,
             std::vector<typename boost::graph_traits<Mesh>::vertex_descriptor>& vertex_sources,
             std::vector<bool>& is_vertex)
{
  const auto vertex_index = get(CGAL::vertex_index, mesh);
  std::vector<Face_location> faces_out;
  std::string line;
  std::size_t line_no = 0;
  while(std::getline(in, line)) {
    ++line_no;
    const std::size_t hash = line.find('#');
    if(hash != std::string::npos) line.erase(hash);
    std::istringstream ls(line);
    std::string kind;
    if(!(ls >> kind)) continue;
    const std::string where = name + ", line " + std::to_string(line_no);
    std::vector<std::string> tok;
    std::string t;
    while(ls >> t) tok.push_back(t);
    if(kind == "v") {
      if(tok.size() != 1) throw Input_error(where + ": expected 'v I'");
      const unsigned long long i = parse_unsigned(tok[0], where);
      if(i >= num_vertices(mesh))
        throw Input_error(where + ": vertex " + tok[0] + " is out of range (the mesh has " +
                          std::to_string(num_vertices(mesh)) + " vertices)");
      vertex_sources.push_back(*std::next(vertices(mesh).begin(), std::ptrdiff_t(i)));
      is_vertex.push_back(true);
    } else if(kind == "f") {
      if(tok.size() != 4) throw Input_error(where + ": expected 'f I b0 b1 b2'");
      const unsigned long long f = parse_unsigned(tok[0], where);
      if(f >= polygons.size())
        throw Input_error(where + ": face " + tok[0] + " is out of range (the mesh has " +
                          std::to_string(polygons.size()) + " faces)");
      if(polygons[f].size() != 3)
        throw Input_error(where + ": face " + tok[0] + " has " + std::to_string(polygons[f].size()) +
                          " vertices (it was triangulated on reading): face sources need a triangle");
      std::array<double, 3> b;
      for(int k = 0; k < 3; ++k) b[k] = parse_double(tok[k + 1], where);
      if(b[0] < 0 || b[1] < 0 || b[2] < 0 || std::abs(b[0] + b[1] + b[2] - 1) > 1e-9)
        throw Input_error(where + ": barycentric weights must be non-negative and sum to 1");
      // the weights follow the file's vertex order of the face; ours follow
      // source(halfedge(f)), target(halfedge(f)), target(next(halfedge(f)))
      const typename boost::graph_traits<Mesh>::face_descriptor fd =
        *std::next(faces(mesh).begin(), std::ptrdiff_t(f));
      const auto h = halfedge(fd, mesh);
      const std::array<std::size_t, 3> c = {{std::size_t(get(vertex_index, source(h, mesh))),
                                             std::size_t(get(vertex_index, target(h, mesh))),
                                             std::size_t(get(vertex_index, target(next(h, mesh), mesh)))}};
      std::array<double, 3> w = {{0, 0, 0}};
      for(int k = 0; k < 3; ++k)
        for(int j = 0; j < 3; ++j)
          if(polygons[f][j] == c[k]) w[k] = b[j];
      b = w;
      faces_out.push_back(Face_location(fd, b));
      is_vertex.push_back(false);
    } else {
      throw Input_error(where + ": a source line starts with 'v' or 'f', not '" + kind + "'");
    }
  }
  if(is_vertex.empty()) throw Input_error("the " + name + " lists no source");
  return faces_out;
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
