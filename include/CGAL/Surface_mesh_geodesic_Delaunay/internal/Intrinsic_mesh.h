// Copyright (c) 2026 The CGAL Surface_mesh_geodesic_Delaunay project authors.
// This file is part of the CGAL Surface_mesh_geodesic_Delaunay package.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Surface_mesh_geodesic_Delaunay developers

#ifndef CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_INTERNAL_INTRINSIC_MESH_H
#define CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_INTERNAL_INTRINSIC_MESH_H

#include <CGAL/Surface_mesh_geodesic_Delaunay/internal/Prefaulted_array.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Surface_mesh_geodesic_Delaunay {
namespace internal {

using Index = std::uint32_t;
constexpr Index null_index = std::numeric_limits<Index>::max();

/*
 * Compact, intrinsic view of a triangle mesh: everything the geodesic code
 * reads is a function of the edge lengths alone (so point input and edge-length
 * input give the same answers).
 *
 * Halfedge `h = 3f + i` runs inside face `f` from its corner `i` to its corner
 * `i+1 (mod 3)`; face `f` lies to its left.  Each halfedge has a local 2D frame:
 * its source at (0,0), its target at (length(h),0), and the third corner of
 * its face (the "apex") at (apex_x(h), apex_y(h)) with apex_y(h) >= 0.
 */
class Intrinsic_mesh
{
public:
  enum Vertex_flag : unsigned char {
    BORDER = 1,   // incident to a border edge
    SADDLE = 2,   // shortest paths may bend here (angle sum > 2 pi, reflex border, degenerate)
    ISOLATED = 4, // no incident face
    MULTI_FAN = 8 // its faces form several fans: its star is a list (see for_each_outgoing())
  };

  Intrinsic_mesh() = default;

  /// `corners[f]` are the three vertices of face `f` in counterclockwise order,
  /// `opposite[3f+i]` the halfedge on the other side of halfedge `3f+i` (or
  /// `null_index` on the border), `length[3f+i]` its length (an edge's two
  /// halfedges must agree; the one with the smaller index gives the length).
  void build(std::size_t number_of_vertices,
             const std::vector<std::array<Index, 3> >& corners,
             const std::vector<Index>& opposite,
             const std::vector<double>& length)
  {
    const std::size_t nf = corners.size();
    if(opposite.size() != 3 * nf || length.size() != 3 * nf)
      throw std::invalid_argument("Intrinsic_mesh::build: inconsistent array sizes");
    start_build(number_of_vertices, nf, false);
    for(std::size_t f = 0; f < nf; ++f)
      for(int i = 0; i < 3; ++i) {
        const Index h = Index(3 * f + i);
        set_source(h, corners[f][i]);
        set_opposite(h, opposite[h]);
        set_length(h, length[h]);
      }
    finish_build();
  }

  /// Building in place (what build() does): `start_build()`, then the source,
  /// opposite and length of every halfedge (lengths of interior edges: on
  /// either halfedge), then `finish_build()`, which checks them and computes
  /// the frames, flags and vertex stars.
  ///
  /// `checked_topology`: the caller guarantees vertex indices in range, opposite
  /// halfedges that are each other's, the same length given to both halfedges of
  /// each interior edge and every halfedge given a source and a length exactly once
  /// (the face graph reader does); those checks (random accesses) are skipped, and
  /// a halfedge left without a source is still reported.
  void start_build(std::size_t number_of_vertices, std::size_t number_of_faces, bool checked_topology)
  {
    if(3 * number_of_faces >= std::size_t(null_index) || number_of_vertices >= std::size_t(null_index))
      throw std::length_error("Intrinsic_mesh::build: mesh too large for 32-bit indices");
    m_nv = number_of_vertices;
    m_checked_topology = checked_topology;
    assign_prefaulted(m_he, 3 * number_of_faces, Halfedge_record());
    assign_prefaulted(m_first_out, m_nv, null_index);
    if(checked_topology) std::vector<char>().swap(m_length_set);
    else m_length_set.assign(3 * number_of_faces, 0);
  }
  /// Scratch memory for a builder, between `start_build()` and `finish_build()`, which gives
  /// its pages back but keeps the block: a large temporary freed before the propagation
  /// allocates would raise glibc's dynamic mmap threshold, and the propagation's blocks would
  /// then come from the heap and stay resident (measured with a freed temporary: +0.7 MB and
  /// +15 ms for 2,000 sources on bunny00).
  std::vector<Index>& build_scratch() { return m_scratch; }
  void set_source(Index h, Index v)
  {
    m_he[h].source = v;
  }
  void set_opposite(Index h, Index o) { m_he[h].opposite = o; }
  void set_length(Index h, double l)
  {
    m_he[h].length = l;
    if(!m_checked_topology) m_length_set[h] = 1;
  }

  void finish_build()
  {
    const std::size_t nh = m_he.size();
    for(std::size_t h = 0; h < nh && !m_checked_topology; ++h) {
      if(m_he[h].source >= m_nv)
        throw std::invalid_argument("Intrinsic_mesh::build: vertex index out of range");
      const Index o = m_he[h].opposite;
      if(o != null_index && (o >= nh || m_he[o].opposite != Index(h)))
        throw std::invalid_argument("Intrinsic_mesh::build: inconsistent opposite halfedges");
      // one length per edge (the propagation reads a child's edge length from
      // the face it leaves, not from the halfedge across): the halfedge with
      // the smaller index gives it, if it was set
      if(o != null_index && m_length_set[o] && (o < h || !m_length_set[h])) m_he[h].length = m_he[o].length;
      else if(!m_length_set[h])
        throw std::invalid_argument("Intrinsic_mesh::build: an edge has no length");
    }
    std::vector<char>().swap(m_length_set);
    compute_face_and_vertex_data();
    release_pages_of(m_scratch);
  }

  std::size_t number_of_vertices() const { return m_nv; }
  std::size_t number_of_faces() const { return m_he.size() / 3; }
  std::size_t number_of_halfedges() const { return m_he.size(); }

  // (computed without a test, which cachegrind found mispredicted in the propagation's loops;
  // GCC turns `h - 1 + 3 * (h % 3 == 0)` back into a branch.  Alone, no measurable change)
  static Index next(Index h) { return h - h % 3 + (h + 1) % 3; }
  static Index prev(Index h) { return h - h % 3 + (h + 2) % 3; }
  static Index face(Index h) { return h / 3; }
  static Index halfedge(Index f, int i) { return 3 * f + Index(i); }

  Index source(Index h) const { return m_he[h].source; }
  Index target(Index h) const { return m_he[next(h)].source; }
  Index apex(Index h) const { return m_he[prev(h)].source; }
  Index opposite(Index h) const { return m_he[h].opposite; }
  double length(Index h) const { return m_he[h].length; }
  /// the apex of `h`'s face in `h`'s frame, computed from the face's three
  /// lengths (not stored: 16-byte halfedge records, one cache line per face)
  void apex_frame(Index h, double& x, double& y) const
  {
    const double a = m_he[h].length;         // base
    const double b = m_he[prev(h)].length;   // apex -> source(h)
    const double c = m_he[next(h)].length;   // target(h) -> apex
    if(!(a > 0)) { x = 0; y = 0; return; }
    x = (a * a + b * b - c * c) / (2 * a);
    const double y2 = b * b - x * x;
    y = y2 > 0 ? std::sqrt(y2) : 0.;
  }
  double apex_x(Index h) const { double x, y; apex_frame(h, x, y); return x; }
  double apex_y(Index h) const { double x, y; apex_frame(h, x, y); return y; }
  /// true if face `f` has a (numerically) zero-length edge or breaks the
  /// triangle inequality: windows never cross it, its vertices are saddles.
  bool is_degenerate_face(Index f) const { return m_degenerate_face[f] != 0; }

  /// the sum of the corner angles at `v` (computed on demand: acos per corner)
  double angle_sum(Index v) const
  {
    double sum = 0;
    for_each_outgoing(v, [&](Index h) {
      sum += corner_angle(m_he[next(h)].length, m_he[h].length, m_he[prev(h)].length);
    });
    return sum;
  }
  bool is_border(Index v) const { return (m_vflags[v] & BORDER) != 0; }
  bool is_saddle(Index v) const { return (m_vflags[v] & SADDLE) != 0; }

  /// the corner angle at source(h) in h's face, within 2e-5 (approximate_angle()); NaN in a
  /// degenerate face
  float corner_angle_at(Index h) const { return m_corner_angle[h]; }
  /// an interior saddle with one fan, where a shortest path bends only with at least pi on both
  /// sides (see Xin_Wang_propagation::emit_from_vertex())
  bool is_interior_saddle(Index v) const
  {
    return (m_vflags[v] & (BORDER | SADDLE | ISOLATED | MULTI_FAN)) == SADDLE;
  }

  /// atan2(s, c) for s >= 0, within 2e-5 (Abramowitz and Stegun's polynomial 4.4.49 for atan
  /// on [0, 1], 1e-5, and the rounding).  Every corner of the mesh gets one when it is built:
  /// +8 ms on 104K vertices, +35 ms on 437K (a 100-source run there: -25 %, see the sectors)
  static double approximate_angle(double c, double s)
  {
    const double pi = 3.14159265358979323846;
    const double ac = std::abs(c);
    if(!(s > 0) && !(ac > 0)) return 0.;
    const bool steep = s > ac;
    const double t = steep ? ac / s : s / ac, t2 = t * t;
    double a = t * (0.9998660 + t2 * (-0.3302995 + t2 * (0.1801410 + t2 * (-0.0851330 + t2 * 0.0208351))));
    if(steep) a = 0.5 * pi - a;
    return c < 0 ? pi - a : a;
  }

  bool is_isolated(Index v) const { return (m_vflags[v] & ISOLATED) != 0; }

  /// calls `f(h)` for every halfedge `h` whose source is `v`: around `v` by `opposite(prev(h))`
  /// from its first one, no list kept (4 bytes a halfedge less), unless `v` has several fans
  template <class F>
  void for_each_outgoing(Index v, F&& f) const
  {
    const Index first = m_first_out[v];
    if(first == null_index) return;
    if(m_vflags[v] & MULTI_FAN) {
      for(Index k = m_fan_begin[first]; k < m_fan_begin[first + 1]; ++k) f(m_fan_out[k]);
      return;
    }
    Index h = first;
    do {
      f(h);
      h = m_he[prev(h)].opposite;
    } while(h != null_index && h != first);
  }

  /// hint to the processor that the records of `h`'s face will be read soon
  /// (always inlined: GCC drops calls to a function that only prefetches)
#if defined(__GNUC__) || defined(__clang__)
  __attribute__((always_inline))
#endif
  inline void prefetch(Index h) const
  {
#if defined(__GNUC__) || defined(__clang__)
    // the whole face (48 bytes, maybe on two cache lines): frames need its three lengths
    const Index f0 = 3 * face(h);
    __builtin_prefetch(m_he.data() + f0);
    __builtin_prefetch(m_he.data() + f0 + 2);
#else
    (void)h;
#endif
  }

  /// a length scale of the mesh (mean edge length), for relative tolerances
  double mean_edge_length() const { return m_mean_length; }

private:
  static double corner_angle(double opposite_len, double adj1, double adj2)
  {
    if(!(adj1 > 0) || !(adj2 > 0)) return 0.;
    double c = (adj1 * adj1 + adj2 * adj2 - opposite_len * opposite_len) / (2 * adj1 * adj2);
    c = c < -1 ? -1 : (c > 1 ? 1 : c);
    return std::acos(c);
  }

  // Angle sums without acos: the corners' unit complex numbers (cos, sin) are
  // multiplied around each vertex, counting the turns completed (each corner
  // adds an angle in [0, pi], so a turn is completed exactly when the product
  // goes from the lower half-plane [pi, 2 pi) to the upper one [0, pi)).  The
  // sines come from the face area (Kahan's formula), accurate for thin corners.
  struct Angle_accumulator
  {
    double x = 1, y = 0;
    int turns = 0;
    static bool upper(double x, double y) { return y > 0 || (y == 0 && x > 0); }
    void add(double c, double s)
    {
      const bool was_upper = upper(x, y);
      const double nx = x * c - y * s, ny = x * s + y * c;
      x = nx; y = ny;
      if(!was_upper && upper(x, y)) ++turns;
    }
    // is the sum below `eps` (tiny)?
    bool below(double eps) const { return turns == 0 && x > 0 && y >= 0 && y < eps * x; }
    // is the angle of (x, y), in the upper half-plane, larger than `eps` (tiny)?
    static bool upper_exceeds(double x, double y, double eps) { return x > 0 ? y > eps * x : true; }
    // is the sum larger than k pi (1 + 1e-12), for k = 1 or 2?
    bool exceeds(int k) const
    {
      const double pi = 3.14159265358979323846;
      if(k == 2) {  // 2 pi
        if(turns != 1) return turns > 1;
        return upper(x, y) ? upper_exceeds(x, y, 2 * pi * 1e-12) : true;
      }
      // pi
      if(turns != 0) return true;
      if(upper(x, y)) return false;
      return upper_exceeds(-x, -y, pi * 1e-12);  // the angle beyond pi
    }
  };

  // Each vertex's walk from its first outgoing halfedge; a halfedge no walk reaches belongs to
  // a vertex with several fans (faces around it that do not share edges, or two openings on
  // the border), whose stars are kept as lists.
  void build_fans()
  {
    const std::size_t nh = m_he.size();
    std::vector<std::uint64_t> reached((nh + 63) / 64, 0);
    auto is_reached = [&](Index h) { return (reached[h >> 6] >> (h & 63)) & 1u; };
    for(std::size_t v = 0; v < m_nv; ++v) {
      const Index first = m_first_out[v];
      if(first == null_index) continue;
      Index h = first;
      do {
        reached[h >> 6] |= std::uint64_t(1) << (h & 63);
        h = m_he[prev(h)].opposite;
      } while(h != null_index && !is_reached(h));
    }
    // (a path from one fan to another passes through the vertex: it is a saddle)
    for(std::size_t h = 0; h < nh; ++h)
      if(!is_reached(Index(h))) m_vflags[m_he[h].source] |= MULTI_FAN | SADDLE;
    m_fan_begin.assign(1, 0);
    m_fan_out.clear();
    for(std::size_t v = 0; v < m_nv; ++v)
      if(m_vflags[v] & MULTI_FAN) { m_first_out[v] = Index(m_fan_begin.size() - 1); m_fan_begin.push_back(0); }
    release_temporary(reached);
    if(m_fan_begin.size() == 1) return;
    for(std::size_t h = 0; h < nh; ++h) {
      const Index v = m_he[h].source;
      if(m_vflags[v] & MULTI_FAN) ++m_fan_begin[m_first_out[v] + 1];
    }
    for(std::size_t k = 1; k < m_fan_begin.size(); ++k) m_fan_begin[k] += m_fan_begin[k - 1];
    m_fan_out.resize(m_fan_begin.back());
    std::vector<Index> fill(m_fan_begin.begin(), m_fan_begin.end() - 1);
    for(std::size_t h = 0; h < nh; ++h) {
      const Index v = m_he[h].source;
      if(m_vflags[v] & MULTI_FAN) m_fan_out[fill[m_first_out[v]]++] = Index(h);
    }
  }

  void compute_face_and_vertex_data()
  {
    const std::size_t nh = m_he.size(), nf = nh / 3;
    assign_prefaulted(m_degenerate_face, nf, char(0));
    assign_prefaulted(m_vflags, m_nv, (unsigned char)(0));
    std::vector<Angle_accumulator> angles;
    assign_prefaulted(angles, m_nv, Angle_accumulator());
    assign_prefaulted(m_corner_angle, m_he.size(), std::numeric_limits<float>::quiet_NaN());
    double sum = 0;
    for(std::size_t f = 0; f < nf; ++f) {
      Halfedge_record* r = &m_he[3 * f];
      const double l[3] = {r[0].length, r[1].length, r[2].length};
      for(int i = 0; i < 3; ++i) {
        if(r[i].source >= m_nv)  // (a face index map that is not one-to-one leaves some unset)
          throw std::invalid_argument("Intrinsic_mesh::build: a halfedge has no source (face index map not one-to-one?)");
        if(!(l[i] >= 0) || !std::isfinite(l[i]))
          throw std::invalid_argument("Intrinsic_mesh::build: edge length is negative, infinite or NaN");
        // a first outgoing halfedge: one on the border if there is one (a fan open on a
        // border starts there)
        if(r[i].opposite == null_index || m_first_out[r[i].source] == null_index) m_first_out[r[i].source] = Index(3 * f + i);
      }
      sum += l[0]; sum += l[1]; sum += l[2];
      // Degenerate when an edge is negligible against the longest one or the
      // triangle inequality fails beyond rounding.  Zero-height faces with
      // proper edges (needles, caps) are not degenerate: windows cross them as
      // the limit of thin triangles.
      const double lmax = std::max(l[0], std::max(l[1], l[2]));
      const double lmin = std::min(l[0], std::min(l[1], l[2]));
      const bool degenerate = !(lmin > 1e-12 * lmax) || lmax > (l[0] + l[1] + l[2] - lmax) * (1 + 1e-12);
      m_degenerate_face[f] = degenerate ? 1 : 0;
      for(int i = 0; i < 3; ++i) {
        if(r[i].opposite == null_index) {
          m_vflags[r[i].source] |= BORDER;
          m_vflags[r[(i + 1) % 3].source] |= BORDER;
        }
        if(degenerate) m_vflags[r[i].source] |= SADDLE;  // (the angles do not matter then)
      }
      if(degenerate) continue;
      // twice the area, Kahan's formula with p >= q >= t
      // (the sort without branches: they mispredict, and this runs once per face)
      const double hi = std::max(l[0], l[1]), lo = std::min(l[0], l[1]);
      const double p = std::max(hi, l[2]), t = std::min(lo, l[2]), q = std::max(lo, std::min(hi, l[2]));
      const double k = (p + (q + t)) * (t - (p - q)) * (t + (p - q)) * (p + (q - t));
      const double twice_area = k > 0 ? 0.5 * std::sqrt(k) : 0.;
      for(int i = 0; i < 3; ++i) {
        // the corner at source(3f+i), between its halfedge and the previous one
        const double adj1 = l[i], adj2 = l[(i + 2) % 3], opp = l[(i + 1) % 3];
        const double inv = 1 / (adj1 * adj2);
        double cs = (adj1 * adj1 + adj2 * adj2 - opp * opp) * 0.5 * inv;
        cs = cs < -1 ? -1 : (cs > 1 ? 1 : cs);
        angles[r[i].source].add(cs, twice_area * inv);
        m_corner_angle[3 * f + i] = float(approximate_angle(cs, twice_area * inv));
      }
    }
    m_mean_length = nh ? sum / double(nh) : 0.;

    build_fans();

    // An interior vertex of (almost) no total angle is a cone so sharp that a
    // window passing it winds around it about pi / angle times, each turn one
    // face crossing (a pillow of two zero-height faces: forever).  Its faces
    // are treated as degenerate: paths reach across them through their
    // vertices only.  1e-4 rad keeps the winding under ~3e4 crossings; such a
    // spike is narrower than 1e-5 rad, a defect rather than a shape.
    bool sharp_cone = false;
    for(std::size_t v = 0; v < m_nv; ++v)
      if(!(m_vflags[v] & BORDER) && m_first_out[v] != null_index && angles[v].below(1e-4)) {
        sharp_cone = true;
        for_each_outgoing(Index(v), [&](Index h) { m_degenerate_face[face(h)] = 1; });
      }
    if(sharp_cone)
      for(std::size_t f = 0; f < nf; ++f)
        if(m_degenerate_face[f])
          for(int i = 0; i < 3; ++i) m_vflags[m_he[3 * f + i].source] |= SADDLE;

    for(std::size_t v = 0; v < m_nv; ++v) {
      if(m_first_out[v] == null_index) { m_vflags[v] |= ISOLATED; continue; }
      // A shortest path can pass through a vertex only where the total angle on
      // at least one side exceeds pi: interior vertices with angle sum above
      // 2 pi, border vertices above pi.  Flat vertices (2 pi up to rounding) are
      // not saddles: windows sweep straight across them.
      const bool border = (m_vflags[v] & BORDER) != 0;
      if(angles[v].exceeds(border ? 1 : 2)) m_vflags[v] |= SADDLE;
    }
    release_temporary(angles);
  }

  // The pages of a temporary about to be freed are given back first: freed inside a heap that
  // has free space (after an earlier large computation) the block stays resident, and the
  // arrays allocated next go elsewhere in the heap (measured: a 2,000-source run of armadillo
  // after one of CGAL's Surface_mesh_shortest_path peaked 0.6 MB higher, the size of `angles`).
  template <class T>
  static void release_temporary(std::vector<T>& v)
  {
    release_pages_of(v);
    std::vector<T>().swap(v);
  }

  std::size_t m_nv = 0;
  bool m_checked_topology = false;  // while building
  // everything per halfedge in one 16-byte record: the propagation reads a
  // halfedge's length, opposite and source together (and the face's other
  // lengths for its frame), and the three halfedges of a face are adjacent
  struct Halfedge_record
  {
    double length = 0;
    Index source = null_index, opposite = null_index;
  };
  std::vector<Halfedge_record> m_he;
  std::vector<char> m_degenerate_face;
  std::vector<unsigned char> m_vflags;
  std::vector<float> m_corner_angle;   // per halfedge, see corner_angle_at()
  std::vector<char> m_length_set;   // while building
  std::vector<Index> m_first_out;              // per vertex, or its slot in m_fan_begin (MULTI_FAN)
  std::vector<Index> m_fan_begin, m_fan_out;   // the stars of the MULTI_FAN vertices
  std::vector<Index> m_scratch;                // the builder's (see build_scratch())
  double m_mean_length = 0;
};

} // namespace internal
} // namespace Surface_mesh_geodesic_Delaunay
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_INTERNAL_INTRINSIC_MESH_H
