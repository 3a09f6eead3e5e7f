// Copyright (c) 2026 The Surface_mesh_geodesic_Delaunay project contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A small software rasteriser for the manual's figures: z-buffered triangles with flat Lambert
// shading, per-vertex or per-corner ("nearest corner": Voronoi cells) colours, a wireframe
// overlay, dots, 2D lines and a 5x7 bitmap font for plots, supersampling, and a PNG writer
// (zlib).  Headless and deterministic: the same input gives the same bytes.

#ifndef SMGD_FIGURES_RASTER_H
#define SMGD_FIGURES_RASTER_H

#include <zlib.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace smgd_fig {

typedef std::array<double, 3> Vec3;
typedef std::array<double, 3> Rgb;   // components in [0, 1]

inline Vec3 sub(const Vec3& a, const Vec3& b) { return {{a[0] - b[0], a[1] - b[1], a[2] - b[2]}}; }
inline Vec3 cross(const Vec3& a, const Vec3& b)
{
  return {{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}};
}
inline double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Vec3 normalized(const Vec3& a)
{
  const double l = std::sqrt(dot(a, a));
  return l > 0 ? Vec3{{a[0] / l, a[1] / l, a[2] / l}} : Vec3{{0, 0, 1}};
}
inline Rgb mix(const Rgb& a, const Rgb& b, double t)
{
  return {{a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t, a[2] + (b[2] - a[2]) * t}};
}

// a colour per label: hues spread by the golden ratio, pastel
inline Rgb label_colour(std::size_t label)
{
  const double h = std::fmod(0.618033988749895 * double(label) + 0.1, 1.) * 6.;
  const double x = 1. - std::abs(std::fmod(h, 2.) - 1.);
  const double rgb[6][3] = {{1, x, 0}, {x, 1, 0}, {0, 1, x}, {0, x, 1}, {x, 0, 1}, {1, 0, x}};
  const double* c = rgb[int(h) % 6];
  const double light = (label * 7 % 3) * 0.08;   // vary the lightness a little too
  return {{0.30 + 0.62 * c[0] + light, 0.30 + 0.62 * c[1] + light, 0.30 + 0.62 * c[2] + light}};
}

// An RGB image with a depth buffer.
class Image
{
public:
  Image(int width, int height, const Rgb& background)
    : m_w(width), m_h(height), m_rgb(std::size_t(width) * height, background),
      m_depth(std::size_t(width) * height, std::numeric_limits<double>::infinity())
  {}
  int width() const { return m_w; }
  int height() const { return m_h; }
  Rgb& at(int x, int y) { return m_rgb[std::size_t(y) * m_w + x]; }
  const Rgb& at(int x, int y) const { return m_rgb[std::size_t(y) * m_w + x]; }
  double& depth(int x, int y) { return m_depth[std::size_t(y) * m_w + x]; }
  bool inside(int x, int y) const { return x >= 0 && y >= 0 && x < m_w && y < m_h; }

  void blend(int x, int y, const Rgb& c, double alpha)
  {
    if(inside(x, y)) at(x, y) = mix(at(x, y), c, std::clamp(alpha, 0., 1.));
  }

  // box filter by an integer factor
  Image downsampled(int f) const
  {
    Image out(m_w / f, m_h / f, Rgb{{1, 1, 1}});
    for(int y = 0; y < out.m_h; ++y)
      for(int x = 0; x < out.m_w; ++x) {
        Rgb s{{0, 0, 0}};
        for(int j = 0; j < f; ++j)
          for(int i = 0; i < f; ++i)
            for(int k = 0; k < 3; ++k) s[k] += at(x * f + i, y * f + j)[k];
        for(int k = 0; k < 3; ++k) s[k] /= double(f * f);
        out.at(x, y) = s;
      }
    return out;
  }

  // copies `other` with its top left corner at (x0, y0)
  void paste(const Image& other, int x0, int y0)
  {
    for(int y = 0; y < other.m_h; ++y)
      for(int x = 0; x < other.m_w; ++x)
        if(inside(x0 + x, y0 + y)) at(x0 + x, y0 + y) = other.at(x, y);
  }

private:
  int m_w, m_h;
  std::vector<Rgb> m_rgb;
  std::vector<double> m_depth;
};

// ---- PNG ------------------------------------------------------------------------------------

namespace detail {
inline void put_u32(std::vector<unsigned char>& b, std::uint32_t v)
{
  for(int s = 24; s >= 0; s -= 8) b.push_back((unsigned char)(v >> s));
}
inline void put_chunk(std::FILE* f, const char* type, const std::vector<unsigned char>& data)
{
  std::vector<unsigned char> b;
  put_u32(b, std::uint32_t(data.size()));
  b.insert(b.end(), type, type + 4);
  b.insert(b.end(), data.begin(), data.end());
  const uLong crc = crc32(crc32(0L, Z_NULL, 0), b.data() + 4, uInt(b.size() - 4));
  put_u32(b, std::uint32_t(crc));
  std::fwrite(b.data(), 1, b.size(), f);
}
inline unsigned char paeth(int a, int b, int c)
{
  const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
  return (unsigned char)(pa <= pb && pa <= pc ? a : pb <= pc ? b : c);
}
} // namespace detail

namespace detail {
// filters every row with the filter of smallest sum of absolute values, then deflates
inline std::vector<unsigned char> filtered_and_deflated(const std::vector<unsigned char>& raw, int stride, int h,
                                                         int bytes_per_pixel)
{
  std::vector<unsigned char> filtered;
  filtered.reserve(std::size_t(stride + 1) * h);
  std::vector<unsigned char> row(stride), best(stride);
  for(int y = 0; y < h; ++y) {
    const unsigned char* cur = &raw[std::size_t(y) * stride];
    const unsigned char* up = y > 0 ? &raw[std::size_t(y - 1) * stride] : nullptr;
    long best_score = -1;
    int best_type = 0;
    for(int type = 0; type < 5; ++type) {
      long score = 0;
      for(int i = 0; i < stride; ++i) {
        const int a = i >= bytes_per_pixel ? cur[i - bytes_per_pixel] : 0, b = up ? up[i] : 0;
        const int c = (up && i >= bytes_per_pixel) ? up[i - bytes_per_pixel] : 0;
        int p = 0;
        switch(type) {
          case 1: p = a; break;
          case 2: p = b; break;
          case 3: p = (a + b) / 2; break;
          case 4: p = paeth(a, b, c); break;
          default: break;
        }
        row[i] = (unsigned char)(cur[i] - p);
        score += row[i] < 128 ? row[i] : 256 - row[i];
      }
      if(best_score < 0 || score < best_score) { best_score = score; best_type = type; best = row; }
    }
    filtered.push_back((unsigned char)best_type);
    filtered.insert(filtered.end(), best.begin(), best.end());
  }
  uLongf size = compressBound(uLong(filtered.size()));
  std::vector<unsigned char> z(size);
  if(compress2(z.data(), &size, filtered.data(), uLong(filtered.size()), 9) != Z_OK)
    throw std::runtime_error("write_png: zlib failed");
  z.resize(size);
  return z;
}
} // namespace detail

// writes an 8-bit PNG: grayscale when every pixel is gray, else indexed colour with a palette
// of the 256 most frequent colours (rounded to 5 bits a channel; every pixel takes the nearest
// entry: the figures are flat-shaded, so few colours carry almost all pixels), else RGB when
// `allow_palette` is false
inline void write_png(const std::string& path, const Image& img, bool allow_palette = true)
{
  const int w = img.width(), h = img.height();
  const std::size_t n = std::size_t(w) * h;
  std::vector<unsigned char> rgb(3 * n);
  bool gray = true;
  for(int y = 0; y < h; ++y)
    for(int x = 0; x < w; ++x) {
      unsigned char* p = &rgb[(std::size_t(y) * w + x) * 3];
      for(int k = 0; k < 3; ++k) p[k] = (unsigned char)std::lround(255. * std::clamp(img.at(x, y)[k], 0., 1.));
      gray = gray && p[0] == p[1] && p[1] == p[2];
    }
  int colour_type = 2, channels = 3;
  std::vector<unsigned char> raw, palette;
  if(gray) {
    colour_type = 0; channels = 1;
    raw.resize(n);
    for(std::size_t i = 0; i < n; ++i) raw[i] = rgb[3 * i];
  } else if(allow_palette) {
    colour_type = 3; channels = 1;
    std::vector<std::array<double, 4> > bins(32768, std::array<double, 4>{{0, 0, 0, 0}});   // sums and count
    for(std::size_t i = 0; i < n; ++i) {
      auto& b = bins[(rgb[3 * i] >> 3) << 10 | (rgb[3 * i + 1] >> 3) << 5 | (rgb[3 * i + 2] >> 3)];
      for(int k = 0; k < 3; ++k) b[k] += rgb[3 * i + k];
      b[3] += 1;
    }
    std::vector<int> order(bins.size());
    for(int i = 0; i < int(order.size()); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return bins[a][3] > bins[b][3]; });
    std::vector<std::array<int, 3> > entries;
    for(int i = 0; i < 256 && bins[order[i]][3] > 0; ++i) {
      const auto& b = bins[order[i]];
      entries.push_back({{int(std::lround(b[0] / b[3])), int(std::lround(b[1] / b[3])), int(std::lround(b[2] / b[3]))}});
    }
    std::vector<int> nearest_of_bin(bins.size(), -1);
    raw.resize(n);
    for(std::size_t i = 0; i < n; ++i) {
      const int bin = (rgb[3 * i] >> 3) << 10 | (rgb[3 * i + 1] >> 3) << 5 | (rgb[3 * i + 2] >> 3);
      if(nearest_of_bin[bin] < 0) {
        long best = -1;
        for(std::size_t e = 0; e < entries.size(); ++e) {
          long d = 0;
          for(int k = 0; k < 3; ++k) d += long(entries[e][k] - rgb[3 * i + k]) * (entries[e][k] - rgb[3 * i + k]);
          if(best < 0 || d < best) { best = d; nearest_of_bin[bin] = int(e); }
        }
      }
      raw[i] = (unsigned char)nearest_of_bin[bin];
    }
    for(const auto& e : entries)
      for(int k = 0; k < 3; ++k) palette.push_back((unsigned char)e[k]);
  } else {
    raw = rgb;
  }
  const std::vector<unsigned char> z = detail::filtered_and_deflated(raw, channels * w, h, colour_type == 3 ? 1 : channels);
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if(!f) throw std::runtime_error("write_png: cannot open " + path);
  static const unsigned char signature[8] = {137, 80, 78, 71, 13, 10, 26, 10};
  std::fwrite(signature, 1, 8, f);
  std::vector<unsigned char> ihdr;
  detail::put_u32(ihdr, std::uint32_t(w));
  detail::put_u32(ihdr, std::uint32_t(h));
  ihdr.insert(ihdr.end(), {8, (unsigned char)colour_type, 0, 0, 0});   // 8 bits, deflate, adaptive filters
  detail::put_chunk(f, "IHDR", ihdr);
  if(colour_type == 3) detail::put_chunk(f, "PLTE", palette);
  detail::put_chunk(f, "IDAT", z);
  detail::put_chunk(f, "IEND", {});
  if(std::fclose(f) != 0) throw std::runtime_error("write_png: cannot write " + path);
}

// ---- 3D -------------------------------------------------------------------------------------

// A triangle mesh to draw: positions, triangles, and how to colour them.
struct Drawable
{
  std::vector<Vec3> points;
  std::vector<std::array<std::size_t, 3> > triangles;
  std::vector<Rgb> vertex_colours;        // empty: `colour` everywhere
  std::vector<std::size_t> vertex_labels; // non-empty: each pixel takes its nearest corner's label colour
  Rgb colour{{0.80, 0.80, 0.80}};
  bool wireframe = false;
  Rgb wire_colour{{0.12, 0.12, 0.12}};
  double wire_width = 1.0;                // in final pixels
  Rgb boundary_colour{{0.10, 0.10, 0.10}}; // between labels
  int shade_levels = 16;                  // flat shades rounded to this many levels (0: exact); smaller PNGs
  std::vector<Vec3> dots;                 // small discs (samples), drawn when visible
  Rgb dot_colour{{0.05, 0.05, 0.05}};
  double dot_radius = 1.2;                // in final pixels
};

// An orthographic camera: rotation about the vertical axis (yaw), then about the horizontal
// one (pitch), in degrees; the view fits the bounding box of the projected points.
struct View
{
  double yaw = 0, pitch = 0, roll = 0;
  Vec3 up_axis{{0, 1, 0}};   // the model axis that points up before the rotations
};

class Renderer
{
public:
  Renderer(int width, int height, int supersampling = 3)
    : m_ss(supersampling), m_img(width * supersampling, height * supersampling, Rgb{{1, 1, 1}})
  {}

  // draws `d` so that `fit_points` (default: d.points) fill the image with a margin
  void draw(const Drawable& d, const View& view, const std::vector<Vec3>* fit_points = nullptr)
  {
    setup_view(view, fit_points ? *fit_points : d.points);
    std::vector<Vec3> s(d.points.size());
    for(std::size_t i = 0; i < s.size(); ++i) s[i] = to_screen(d.points[i]);
    const Vec3 light = normalized(Vec3{{-0.35, -0.45, -1.0}});   // towards the viewer, from the top left
    const double wire = d.wire_width * m_ss * 0.5;
    for(const auto& t : d.triangles) {
      const Vec3 &a = s[t[0]], &b = s[t[1]], &c = s[t[2]];
      const double area = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
      if(std::abs(area) < 1e-12) continue;
      const Vec3 n = normalized(cross(sub(d.points[t[1]], d.points[t[0]]), sub(d.points[t[2]], d.points[t[0]])));
      const Vec3 nv = rotate(n);
      const double lambert = std::abs(dot(nv, light));
      double shade = 0.30 + 0.70 * lambert;
      if(d.shade_levels > 0) shade = std::round(shade * d.shade_levels) / d.shade_levels;
      // gradients of the barycentric coordinates in pixels, to draw lines of constant width
      const double g[3] = {std::hypot(b[1] - c[1], c[0] - b[0]) / std::abs(area),
                           std::hypot(c[1] - a[1], a[0] - c[0]) / std::abs(area),
                           std::hypot(a[1] - b[1], b[0] - a[0]) / std::abs(area)};
      const int x0 = std::max(0, int(std::floor(std::min({a[0], b[0], c[0]}))));
      const int x1 = std::min(m_img.width() - 1, int(std::ceil(std::max({a[0], b[0], c[0]}))));
      const int y0 = std::max(0, int(std::floor(std::min({a[1], b[1], c[1]}))));
      const int y1 = std::min(m_img.height() - 1, int(std::ceil(std::max({a[1], b[1], c[1]}))));
      for(int y = y0; y <= y1; ++y)
        for(int x = x0; x <= x1; ++x) {
          const double px = x + 0.5, py = y + 0.5;
          double w[3] = {((b[0] - px) * (c[1] - py) - (b[1] - py) * (c[0] - px)) / area,
                         ((c[0] - px) * (a[1] - py) - (c[1] - py) * (a[0] - px)) / area, 0};
          w[2] = 1 - w[0] - w[1];
          if(w[0] < -1e-9 || w[1] < -1e-9 || w[2] < -1e-9) continue;
          const double z = w[0] * a[2] + w[1] * b[2] + w[2] * c[2];
          if(z >= m_img.depth(x, y)) continue;
          m_img.depth(x, y) = z;
          Rgb col = d.colour;
          if(!d.vertex_labels.empty()) {
            int k = 0;
            for(int i = 1; i < 3; ++i) if(w[i] > w[k]) k = i;
            col = label_colour(d.vertex_labels[t[k]]);
            // distance in pixels to the border of the corner's region, towards a corner of another label
            double edge = std::numeric_limits<double>::infinity();
            for(int i = 0; i < 3; ++i)
              if(i != k && d.vertex_labels[t[i]] != d.vertex_labels[t[k]]) {
                const double gx = grad_x(a, b, c, area, k) - grad_x(a, b, c, area, i);
                const double gy = grad_y(a, b, c, area, k) - grad_y(a, b, c, area, i);
                edge = std::min(edge, (w[k] - w[i]) / std::max(1e-12, std::hypot(gx, gy)));
              }
            if(edge < 0.35 * m_ss) col = d.boundary_colour;
          } else if(!d.vertex_colours.empty()) {
            col = Rgb{{0, 0, 0}};
            for(int i = 0; i < 3; ++i)
              for(int k = 0; k < 3; ++k) col[k] += w[i] * d.vertex_colours[t[i]][k];
          }
          for(int k = 0; k < 3; ++k) col[k] *= shade;
          if(d.wireframe) {
            const double e = std::min({w[0] / g[0], w[1] / g[1], w[2] / g[2]});
            if(e < wire) col = mix(col, d.wire_colour, std::clamp(1.5 - e / wire, 0., 0.85));
          }
          m_img.at(x, y) = col;
        }
    }
    // dots: discs in front of the surface (a depth tolerance of 1 % of the depth range)
    const double radius = d.dot_radius * m_ss;
    for(const Vec3& p3 : d.dots) {
      const Vec3 p = to_screen(p3);
      for(int y = int(p[1] - radius); y <= int(p[1] + radius); ++y)
        for(int x = int(p[0] - radius); x <= int(p[0] + radius); ++x) {
          if(!m_img.inside(x, y) || std::hypot(x + 0.5 - p[0], y + 0.5 - p[1]) > radius) continue;
          if(p[2] > m_img.depth(x, y) + 0.01 * m_depth_range) continue;
          m_img.at(x, y) = d.dot_colour;
        }
    }
  }

  Image image() const { return m_img.downsampled(m_ss); }

private:
  static double grad_x(const Vec3& a, const Vec3& b, const Vec3& c, double area, int i)
  {
    return (i == 0 ? (b[1] - c[1]) : i == 1 ? (c[1] - a[1]) : (a[1] - b[1])) / area;
  }
  static double grad_y(const Vec3& a, const Vec3& b, const Vec3& c, double area, int i)
  {
    return (i == 0 ? (c[0] - b[0]) : i == 1 ? (a[0] - c[0]) : (b[0] - a[0])) / area;
  }

  Vec3 rotate(const Vec3& p) const
  {
    return {{dot(m_r[0], p), dot(m_r[1], p), dot(m_r[2], p)}};
  }
  Vec3 to_screen(const Vec3& p) const
  {
    const Vec3 q = rotate(p);
    return {{m_cx + m_scale * (q[0] - m_mx), m_cy - m_scale * (q[1] - m_my), -q[2]}};
  }

  void setup_view(const View& v, const std::vector<Vec3>& pts)
  {
    const double d2r = 3.14159265358979323846 / 180.;
    // base frame: up_axis becomes +y
    Vec3 up = normalized(v.up_axis);
    Vec3 side = std::abs(up[0]) < 0.9 ? Vec3{{1, 0, 0}} : Vec3{{0, 0, 1}};
    Vec3 z = normalized(cross(side, up));
    Vec3 x = cross(up, z);
    std::array<Vec3, 3> base{{x, up, z}};
    auto rot = [](const std::array<Vec3, 3>& m, const std::array<Vec3, 3>& r) {   // r * m
      std::array<Vec3, 3> o;
      for(int i = 0; i < 3; ++i)
        for(int j = 0; j < 3; ++j) o[i][j] = r[i][0] * m[0][j] + r[i][1] * m[1][j] + r[i][2] * m[2][j];
      return o;
    };
    const double cy = std::cos(v.yaw * d2r), sy = std::sin(v.yaw * d2r);
    const double cp = std::cos(v.pitch * d2r), sp = std::sin(v.pitch * d2r);
    const double cr = std::cos(v.roll * d2r), sr = std::sin(v.roll * d2r);
    const std::array<Vec3, 3> yaw{{{{cy, 0, sy}}, {{0, 1, 0}}, {{-sy, 0, cy}}}};
    const std::array<Vec3, 3> pitch{{{{1, 0, 0}}, {{0, cp, -sp}}, {{0, sp, cp}}}};
    const std::array<Vec3, 3> roll{{{{cr, -sr, 0}}, {{sr, cr, 0}}, {{0, 0, 1}}}};
    m_r = rot(rot(rot(base, yaw), pitch), roll);
    double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
    for(const Vec3& p : pts) {
      const Vec3 q = rotate(p);
      for(int k = 0; k < 3; ++k) { lo[k] = std::min(lo[k], q[k]); hi[k] = std::max(hi[k], q[k]); }
    }
    m_mx = 0.5 * (lo[0] + hi[0]);
    m_my = 0.5 * (lo[1] + hi[1]);
    m_scale = 0.94 * std::min(m_img.width() / (hi[0] - lo[0]), m_img.height() / (hi[1] - lo[1]));
    m_cx = 0.5 * m_img.width();
    m_cy = 0.5 * m_img.height();
    m_depth_range = hi[2] - lo[2];
  }

  int m_ss;
  Image m_img;
  std::array<Vec3, 3> m_r{};
  double m_mx = 0, m_my = 0, m_scale = 1, m_cx = 0, m_cy = 0, m_depth_range = 1;
};

// ---- 2D: lines and text -----------------------------------------------------------------------

// an anti-aliased line of width `width` pixels (distance to the segment, smoothed over one pixel)
inline void draw_line(Image& img, double x0, double y0, double x1, double y1, const Rgb& c, double width)
{
  const int xa = int(std::floor(std::min(x0, x1) - width - 1)), xb = int(std::ceil(std::max(x0, x1) + width + 1));
  const int ya = int(std::floor(std::min(y0, y1) - width - 1)), yb = int(std::ceil(std::max(y0, y1) + width + 1));
  const double dx = x1 - x0, dy = y1 - y0, l2 = dx * dx + dy * dy;
  for(int y = ya; y <= yb; ++y)
    for(int x = xa; x <= xb; ++x) {
      const double px = x + 0.5, py = y + 0.5;
      double t = l2 > 0 ? ((px - x0) * dx + (py - y0) * dy) / l2 : 0;
      t = std::clamp(t, 0., 1.);
      const double d = std::hypot(px - (x0 + t * dx), py - (y0 + t * dy));
      img.blend(x, y, c, 0.5 * width + 0.5 - d);
    }
}

inline void fill_rect(Image& img, int x0, int y0, int x1, int y1, const Rgb& c)
{
  for(int y = y0; y < y1; ++y)
    for(int x = x0; x < x1; ++x)
      if(img.inside(x, y)) img.at(x, y) = c;
}

namespace detail {
// 5x7 glyphs, one string of 7 rows of 5 characters ('#' set), for the characters the figures use
struct Glyph { char c; const char* rows; };
inline const char* glyph_rows(char ch)
{
  static const Glyph glyphs[] = {
    {' ', ".................................. "},
    {'0', ".###.#...##..###.#.###..##...#.###."}, {'1', "..#...##....#....#....#....#...###."},
    {'2', ".###.#...#....#...#...#...#...#####"}, {'3', "#####...#...#.....#.....##...#.###."},
    {'4', "...#...##..#.#.#..#.#####...#....#."}, {'5', "######....####.....#....##...#.###."},
    {'6', "..##..#...#....####.#...##...#.###."}, {'7', "#####....#...#...#...#....#....#..."},
    {'8', ".###.#...##...#.###.#...##...#.###."}, {'9', ".###.#...##...#.####....#...#..##.."},
    {'.', "..........................##...##.."}, {',', ".....................##...#...#...."},
    {'-', "...............###................."}, {'+', ".......#....#..#####..#....#......."},
    {'%', "##...##..#...#...#...#...#..##...##"}, {'/', ".....#...#...#...#...#...#........."},
    {'(', "...#...#...#....#....#.....#.....#."}, {')', ".#.....#.....#....#....#...#...#..."},
    {':', ".......##...##........##...##......"}, {'=', "..........#####.....#####.........."},
    {'>', ".#.....#.....#.....#...#...#...#..."}, {'<', "...#...#...#...#.....#.....#.....#."},
    {'_', "..............................#####"}, {'\'', "..#....#...#......................."},
    {'A', ".###.#...##...#######...##...##...#"}, {'B', "####.#...##...#####.#...##...#####."},
    {'C', ".###.#...##....#....#....#...#.###."}, {'D', "###..#..#.#...##...##...##..#.###.."},
    {'E', "######....#....####.#....#....#####"}, {'F', "######....#....####.#....#....#...."},
    {'G', ".###.#...##....#.####...##...#.####"}, {'H', "#...##...##...#######...##...##...#"},
    {'I', ".###...#....#....#....#....#...###."}, {'J', "..###...#....#....#....#.#..#..##.."},
    {'K', "#...##..#.#.#..##...#.#..#..#.#...#"}, {'L', "#....#....#....#....#....#....#####"},
    {'M', "#...###.###.#.##...##...##...##...#"}, {'N', "#...##...###..##.#.##..###...##...#"},
    {'O', ".###.#...##...##...##...##...#.###."}, {'P', "####.#...##...#####.#....#....#...."},
    {'Q', ".###.#...##...##...##.#.##..#..##.#"}, {'R', "####.#...##...#####.#.#..#..#.#...#"},
    {'S', ".####.....#.....###.....#....#####."}, {'T', "#####..#....#....#....#....#....#.."},
    {'U', "#...##...##...##...##...##...#.###."}, {'V', "#...##...##...##...##...#.#.#...#.."},
    {'W', "#...##...##...##.#.##.#.##.#.#.#.#."}, {'X', "#...##...#.#.#...#...#.#.#...##...#"},
    {'Y', "#...##...##...#.#.#...#....#....#.."}, {'Z', "#####....#...#...#...#...#....#####"},
    {'a', "...........###.....#.#####...#.####"}, {'b', "#....#....#.##.##..##...##...#####."},
    {'c', "...........###.#....#....#...#.###."}, {'d', "....#....#.##.##..###...##...#.####"},
    {'e', "...........###.#...#######.....###."}, {'f', "..##..#..#.#....###...#....#....#.."},
    {'g', ".#####...##...##...#.####....#.###."}, {'h', "#....#....#.##.##..##...##...##...#"},
    {'i', "..#........##....#....#....#...###."}, {'j', "...#.......##....#....#.#..#..##..."},
    {'k', "#....#....#..#.#.#..##...#.#..#..#."}, {'l', ".##....#....#....#....#....#...###."},
    {'m', "..........##.#.#.#.##.#.##...##...#"}, {'n', "..........#.##.##..##...##...##...#"},
    {'o', "...........###.#...##...##...#.###."}, {'p', "####.#...##...##...#####.#....#...."},
    {'q', ".#####...##...##...#.####....#....#"}, {'r', "..........#.##.##...#....#....#...."},
    {'s', "..........####.#.....###.....#####."}, {'t', ".#....#...###...#....#....#..#..##."},
    {'u', "..........#...##...##...##..##.##.#"}, {'v', "..........#...##...##...#.#.#...#.."},
    {'w', "..........#...##...##.#.##.#.#.#.#."}, {'x', "..........#...#.#.#...#...#.#.#...#"},
    {'y', "#...##...##...##...#.####....#.###."}, {'z', "..........#####...#...#...#...#####"},
  };
  for(const Glyph& g : glyphs)
    if(g.c == ch) return g.rows;
  return "#####.....#####.....#####.....#####";   // unknown: stripes
}
} // namespace detail

// the width in pixels of `text` at `scale` (6 columns a character)
inline int text_width(const std::string& text, int scale) { return int(text.size()) * 6 * scale - scale; }

// draws `text` with its top left corner at (x, y); `vertical` turns it 90 degrees counterclockwise
inline void draw_text(Image& img, const std::string& text, int x, int y, int scale, const Rgb& c, bool vertical = false)
{
  for(std::size_t i = 0; i < text.size(); ++i) {
    const char* rows = detail::glyph_rows(text[i]);
    const std::string r(rows);
    // g, p, q and y are drawn two rows lower: their last two rows are the descender
    const int drop = (text[i] == 'g' || text[i] == 'p' || text[i] == 'q' || text[i] == 'y') ? 2 * scale : 0;
    for(int row = 0; row < 7; ++row)
      for(int col = 0; col < 5; ++col) {
        const std::size_t k = std::size_t(row * 5 + col);
        if(k >= r.size() || r[k] != '#') continue;
        for(int sy = 0; sy < scale; ++sy)
          for(int sx = 0; sx < scale; ++sx) {
            const int gx = int(i) * 6 * scale + col * scale + sx, gy = row * scale + sy + drop;
            if(vertical) img.blend(x + gy, y - gx, c, 1.);
            else img.blend(x + gx, y + gy, c, 1.);
          }
      }
  }
}

} // namespace smgd_fig

#endif // SMGD_FIGURES_RASTER_H
