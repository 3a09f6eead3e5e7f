// Copyright (c) 2026 The Surface_mesh_geodesic_Delaunay project contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// make_figures: draws the figures of the README and the user manual (doc/fig/*.png) from
// CGAL's meshes, with the package and the rasteriser of raster.h; headless, no display.
//
//   make_figures OUTPUT_DIRECTORY [--quick]
//
// The pictures depend only on the data and the code (fixed seeds, one thread for the
// simplifications); the plot of time against mesh size is measured on the machine that runs
// it (one run per point), so it changes a little from run to run.  --quick skips the slow
// points of that plot (SMSP beyond 10,000 vertices, the subdivided meshes).
// `cmake --build build --target figures` builds it and writes into doc/fig of the source tree.

#include <CGAL/Surface_mesh_geodesic_Delaunay/exact_geodesic_distances.h>
#include <CGAL/Surface_mesh_geodesic_Delaunay/geodesic_Voronoi_labelling.h>
#include <CGAL/Surface_mesh_geodesic_Delaunay/isotropic_simplification.h>

#include "raster.h"
#include "mesh_quality.h"   // benchmark/: Q and the Hausdorff distance, as in the benchmark tables

#include <smgd_support/data.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Subdivision_method_3/subdivision_methods_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_shortest_path.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Count_stop_predicate.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/LindstromTurk_cost.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/LindstromTurk_placement.h>
#include <CGAL/Surface_mesh_simplification/edge_collapse.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef Mesh::Vertex_index vertex_descriptor;
namespace SMGD = CGAL::Surface_mesh_geodesic_Delaunay;
namespace PMP = CGAL::Polygon_mesh_processing;
namespace SMS = CGAL::Surface_mesh_simplification;
using namespace smgd_fig;

const Rgb ink{{0.1, 0.1, 0.1}};
const int panel = 330;   // side of a square panel, pixels

double seconds_since(std::chrono::steady_clock::time_point t0)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::string with_thousands(std::size_t n)
{
  std::string s = std::to_string(n);
  for(int i = int(s.size()) - 3; i > 0; i -= 3) s.insert(std::size_t(i), ",");
  return s;
}

Drawable drawable(const Mesh& m)
{
  Drawable d;
  std::map<vertex_descriptor, std::size_t> index;
  for(vertex_descriptor v : vertices(m)) {
    index[v] = d.points.size();
    const K::Point_3& p = m.point(v);
    d.points.push_back({{p.x(), p.y(), p.z()}});
  }
  for(auto f : faces(m)) {
    std::array<std::size_t, 3> t;
    int k = 0;
    for(vertex_descriptor v : vertices_around_face(halfedge(f, m), m)) if(k < 3) t[k++] = index[v];
    d.triangles.push_back(t);
  }
  return d;
}

// a panel: the drawing, then a caption in its top left corner (a second line if not empty)
Image panel_image(const Drawable& d, const View& view, const std::vector<Vec3>& fit, const std::string& caption,
                  const std::string& second_line = std::string())
{
  const int band = second_line.empty() ? 22 : 40;   // the caption's band above the drawing
  Renderer r(panel, panel - band);
  r.draw(d, view, &fit);
  Image img(panel, panel, Rgb{{1, 1, 1}});
  img.paste(r.image(), 0, band);
  draw_text(img, caption, 6, 5, 2, ink);
  if(!second_line.empty()) draw_text(img, second_line, 6, 23, 2, ink);
  return img;
}

// "Qavg 0.894 Hausdorff 0.92%", with the measures of benchmark/mesh_quality.h
std::string quality_line(const Mesh& output, const Mesh& input)
{
  const smgd_bench::Mesh_quality q = smgd_bench::mesh_quality(output, input);
  char line[64];
  std::snprintf(line, sizeof line, "Qavg %.3f Hausdorff %.2f%%", q.q_avg, q.hausdorff_percent_of_diagonal);
  return line;
}

void save(const Image& img, const std::string& dir, const std::string& name)
{
  write_png(dir + "/" + name, img);
  std::cout << "wrote " << dir << "/" << name << " (" << img.width() << "x" << img.height() << ")\n";
}

Image row_of(const std::vector<Image>& panels)
{
  Image row(int(panels.size()) * panel, panel, Rgb{{1, 1, 1}});
  for(std::size_t i = 0; i < panels.size(); ++i) row.paste(panels[i], int(i) * panel, 0);
  for(std::size_t i = 1; i < panels.size(); ++i)
    for(int y = 0; y < panel; ++y) row.at(int(i) * panel, y) = Rgb{{0.85, 0.85, 0.85}};
  return row;
}

// greedy colouring of the cells: neighbouring cells (joined by a mesh edge) differ
std::vector<std::size_t> cell_colours(const Mesh& m, const std::vector<std::size_t>& label, std::size_t cells)
{
  std::vector<std::vector<std::size_t> > adj(cells);
  for(auto e : edges(m)) {
    const std::size_t a = label[source(halfedge(e, m), m)], b = label[target(halfedge(e, m), m)];
    if(a != b && a < cells && b < cells) { adj[a].push_back(b); adj[b].push_back(a); }
  }
  std::vector<std::size_t> colour(cells, std::size_t(-1));
  for(std::size_t s = 0; s < cells; ++s) {
    std::vector<bool> used(64, false);
    for(std::size_t t : adj[s]) if(colour[t] < used.size()) used[colour[t]] = true;
    std::size_t c = (s * 5) % 12;   // start at varying colours, so the palette is used evenly
    for(std::size_t k = 0; k < 64 && used[c]; ++k) c = (c + 1) % 64;
    colour[s] = c;
  }
  return colour;
}

// ---- CGAL's remeshers at a given vertex count ------------------------------------------------

Mesh remeshed(const Mesh& input, std::size_t target, std::string& note)
{
  double length = std::sqrt(2. * PMP::area(input) / (std::sqrt(3.) * double(target)));
  Mesh best;
  double best_error = 1e300;
  for(int tries = 0; tries < 6; ++tries) {
    Mesh out = input;
    PMP::isotropic_remeshing(faces(out), length, out, CGAL::parameters::number_of_iterations(5));
    out.collect_garbage();
    const double count = double(num_vertices(out));
    const double error = std::abs(count - double(target)) / double(target);
    if(error < best_error) { best_error = error; best = out; }
    if(error <= 0.03) break;
    length *= std::sqrt(count / double(target));
  }
  note = "L = " + std::to_string(length);
  return best;
}

Mesh collapsed(const Mesh& input, std::size_t target)
{
  long threshold = long(num_edges(input)) - 3 * (long(num_vertices(input)) - long(target));
  Mesh out;
  for(int tries = 0; tries < 4 && threshold > 0; ++tries) {
    out = input;
    SMS::Count_stop_predicate<Mesh> stop((std::size_t(threshold)));
    SMS::edge_collapse(out, stop, CGAL::parameters::get_cost(SMS::LindstromTurk_cost<Mesh>())
                                    .get_placement(SMS::LindstromTurk_placement<Mesh>()));
    out.collect_garbage();
    const long off = long(num_vertices(out)) - long(target);
    if(std::abs(off) <= long(target) / 200) break;
    threshold -= 3 * off;
  }
  return out;
}

// ---- plots -------------------------------------------------------------------------------------

struct Series
{
  std::string name;
  std::vector<std::pair<double, double> > points;
  Rgb colour;
  bool dashed = false;
};

std::string tick_label(double v)
{
  std::ostringstream s;
  if(v >= 1000000) s << std::lround(v / 1000000) << "M";
  else if(v >= 1000) s << std::lround(v / 1000) << "K";
  else s << v;
  return s.str();
}

// a line plot; log axes put ticks at 1, 2, 5 times powers of ten
Image plot(const std::vector<Series>& series, const std::string& title, const std::string& xlabel,
           const std::string& ylabel, bool logx, bool logy, int legend_place, int width = 600, int height = 400)
{
  const int ss = 3;
  Image img(width * ss, height * ss, Rgb{{1, 1, 1}});
  const int left = 78 * ss, right = 14 * ss, top = 34 * ss, bottom = 52 * ss;
  double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
  for(const Series& s : series)
    for(const auto& p : s.points) {
      lo[0] = std::min(lo[0], p.first); hi[0] = std::max(hi[0], p.first);
      lo[1] = std::min(lo[1], p.second); hi[1] = std::max(hi[1], p.second);
    }
  auto tr = [](double v, bool lg) { return lg ? std::log10(v) : v; };
  double a0 = tr(lo[0], logx), a1 = tr(hi[0], logx), b0 = tr(lo[1], logy), b1 = tr(hi[1], logy);
  if(logx) { a0 = std::floor(a0); a1 = std::ceil(a1); } else { const double m = 0.04 * (a1 - a0); a0 -= m; a1 += m; }
  if(logy) { b0 = std::floor(b0); b1 = std::ceil(b1); } else { const double m = 0.08 * (b1 - b0); b0 = std::max(0., b0 - m); b1 += m; }
  const double pw = img.width() - left - right, ph = img.height() - top - bottom;
  auto X = [&](double v) { return left + pw * (tr(v, logx) - a0) / (a1 - a0); };
  auto Y = [&](double v) { return top + ph * (1 - (tr(v, logy) - b0) / (b1 - b0)); };
  const Rgb grid{{0.88, 0.88, 0.88}};
  auto ticks = [](double t0, double t1, bool lg) {
    std::vector<double> t;
    if(lg) {
      for(int e = int(t0); e <= int(t1); ++e)
        for(double m : {1., 2., 5.}) {
          const double v = m * std::pow(10., e);
          if(std::log10(v) <= t1 + 1e-9) t.push_back(v);
        }
    } else {
      const double raw = (t1 - t0) / 6, mag = std::pow(10., std::floor(std::log10(raw)));
      const double step = raw / mag < 2 ? 2 * mag : raw / mag < 5 ? 5 * mag : 10 * mag;
      for(double v = std::ceil(t0 / step) * step; v <= t1 + 1e-9; v += step) t.push_back(std::abs(v) < 1e-12 ? 0 : v);
    }
    return t;
  };
  for(double v : ticks(a0, a1, logx)) {
    const double x = X(v);
    draw_line(img, x, top, x, top + ph, grid, 1.0 * ss);
    const std::string l = tick_label(v);
    draw_text(img, l, int(x) - text_width(l, 2 * ss) / 2, top + int(ph) + 8 * ss, 2 * ss, ink);
  }
  for(double v : ticks(b0, b1, logy)) {
    const double y = Y(v);
    draw_line(img, left, y, left + pw, y, grid, 1.0 * ss);
    const std::string l = tick_label(v);
    draw_text(img, l, left - 6 * ss - text_width(l, 2 * ss), int(y) - 7 * ss, 2 * ss, ink);
  }
  draw_line(img, left, top + ph, left + pw, top + ph, ink, 1.5 * ss);
  draw_line(img, left, top, left, top + ph, ink, 1.5 * ss);
  draw_text(img, title, left, 8 * ss, 2 * ss, ink);
  draw_text(img, xlabel, left + int(pw) / 2 - text_width(xlabel, 2 * ss) / 2, img.height() - 20 * ss, 2 * ss, ink);
  draw_text(img, ylabel, 6 * ss, top + int(ph) / 2 + text_width(ylabel, 2 * ss) / 2, 2 * ss, ink, true);
  for(const Series& s : series) {
    for(std::size_t i = 1; i < s.points.size(); ++i) {
      const double x0 = X(s.points[i - 1].first), y0 = Y(s.points[i - 1].second);
      const double x1 = X(s.points[i].first), y1 = Y(s.points[i].second);
      if(!s.dashed) { draw_line(img, x0, y0, x1, y1, s.colour, 2.2 * ss); continue; }
      const double len = std::hypot(x1 - x0, y1 - y0), dash = 7. * ss;
      for(double t = 0; t < len; t += 2 * dash) {
        const double u = t / len, v = std::min(len, t + dash) / len;
        draw_line(img, x0 + u * (x1 - x0), y0 + u * (y1 - y0), x0 + v * (x1 - x0), y0 + v * (y1 - y0), s.colour, 2.2 * ss);
      }
    }
    for(const auto& p : s.points) {
      const double x = X(p.first), y = Y(p.second);
      for(int dy = -4 * ss; dy <= 4 * ss; ++dy)
        for(int dx = -4 * ss; dx <= 4 * ss; ++dx)
          if(dx * dx + dy * dy <= 12 * ss * ss) img.blend(int(x) + dx, int(y) + dy, s.colour, 1.);
    }
  }
  // legend: on the right at the top (0), middle (1) or bottom (2), or at the top left (3)
  const int legend_height = 20 * ss * int(series.size());
  int ly = legend_place == 2 ? top + int(ph) - 10 * ss - legend_height
         : legend_place == 1 ? top + int(ph) / 2 - legend_height / 2 : top + 10 * ss;
  int name_width = 0;
  for(const Series& t : series) name_width = std::max(name_width, text_width(t.name, 2 * ss));
  if(legend_place == 3) ly = top + 10 * ss;
  const int lx = legend_place == 3 ? left + 14 * ss : left + int(pw) - name_width - 44 * ss;
  fill_rect(img, lx - 6 * ss, ly - 6 * ss, lx + name_width + 40 * ss, ly + legend_height, Rgb{{1, 1, 1}});
  for(const Series& s : series) {
    if(s.dashed) {
      draw_line(img, lx, ly + 7 * ss, lx + 10 * ss, ly + 7 * ss, s.colour, 2.5 * ss);
      draw_line(img, lx + 18 * ss, ly + 7 * ss, lx + 28 * ss, ly + 7 * ss, s.colour, 2.5 * ss);
    } else
      draw_line(img, lx, ly + 7 * ss, lx + 28 * ss, ly + 7 * ss, s.colour, 2.5 * ss);
    draw_text(img, s.name, lx + 34 * ss, ly, 2 * ss, ink);
    ly += 20 * ss;
  }
  return img.downsampled(ss);
}

// ---- the figures -------------------------------------------------------------------------------

struct Figure_mesh
{
  const char* name;
  std::size_t vertices;   // of the simplification
  View view;
};

struct Simplified
{
  Mesh output;                            // default mode
  SMGD::Isotropic_simplification_result result;
};

// input | Voronoi cells of the evolved samples | their Delaunay triangulation | output
Simplified pipeline(const Figure_mesh& fm, const std::string& dir)
{
  const Mesh input = smgd_support::load_mesh<Mesh>(fm.name);
  const Drawable in = drawable(input);
  namespace GP = SMGD::parameters;
  const auto np = GP::number_of_vertices(GP::number_of_threads(1u), fm.vertices).random_seed(1u);

  // the evolved samples: the same run without the output optimisation keeps the output's
  // vertices on the samples, i.e. on input vertices
  Mesh dual;
  SMGD::isotropic_simplification(input, dual, np.number_of_relaxation_steps(std::size_t(0)));
  std::map<K::Point_3, vertex_descriptor> vertex_at;
  for(vertex_descriptor v : vertices(input)) vertex_at.emplace(input.point(v), v);
  std::vector<vertex_descriptor> samples;
  for(vertex_descriptor v : vertices(dual)) {
    const auto it = vertex_at.find(dual.point(v));
    if(it != vertex_at.end()) samples.push_back(it->second);
  }
  std::vector<std::size_t> label(num_vertices(input));
  SMGD::geodesic_Voronoi_labelling(input, samples, CGAL::make_property_map(label));
  const std::vector<std::size_t> colour = cell_colours(input, label, samples.size());
  Drawable cells = in;
  for(vertex_descriptor v : vertices(input)) cells.vertex_labels.push_back(label[v] < samples.size() ? colour[label[v]] : 63);
  for(vertex_descriptor s : samples) cells.dots.push_back({{input.point(s).x(), input.point(s).y(), input.point(s).z()}});

  Simplified s;
  s.result = SMGD::isotropic_simplification(input, s.output, np);

  Drawable dt = drawable(dual);
  dt.wireframe = true;
  Drawable out = drawable(s.output);
  out.wireframe = true;
  const std::vector<Image> panels = {
    panel_image(in, fm.view, in.points, std::string(fm.name) + ", " + with_thousands(num_vertices(input)) + " v."),
    panel_image(cells, fm.view, in.points, with_thousands(samples.size()) + " Voronoi cells"),
    panel_image(dt, fm.view, in.points, "Delaunay triangulation"),
    panel_image(out, fm.view, in.points, "output, " + with_thousands(num_vertices(s.output)) + " v.")};
  save(row_of(panels), dir, std::string(fm.name) + "_pipeline.png");
  if(std::string(fm.name) == "elephant") {   // the reference manual's package picture
    Drawable plain = cells;
    plain.dots.clear();
    Renderer small(160, 160);
    small.draw(plain, fm.view, &in.points);
    save(small.image(), dir, "package_picture.png");
  }
  std::cout << "  " << fm.name << ": " << s.result.iterations << " iterations, valid " << s.result.valid << ", "
            << s.result.seconds_total << " s\n";
  return s;
}

// ours | CGAL isotropic_remeshing | CGAL edge_collapse (Lindstrom-Turk), same vertex count
void comparison(const Figure_mesh& fm, const Mesh& ours, const std::string& dir, const View* close_up)
{
  const Mesh input = smgd_support::load_mesh<Mesh>(fm.name);
  std::string note;
  const Mesh remesh = remeshed(input, num_vertices(ours), note);
  const Mesh collapse = collapsed(input, num_vertices(ours));
  const Drawable in = drawable(input);
  auto wire = [](const Mesh& m) { Drawable d = drawable(m); d.wireframe = true; return d; };
  const View& view = close_up ? *close_up : fm.view;
  std::vector<Vec3> fit = in.points;
  if(close_up) {   // the upper half of the model only: zoom on the head
    double ymin = 1e300, ymax = -1e300;
    for(const Vec3& p : in.points) { ymin = std::min(ymin, p[1]); ymax = std::max(ymax, p[1]); }
    fit.clear();
    for(const Vec3& p : in.points) if(p[1] > ymin + 0.55 * (ymax - ymin)) fit.push_back(p);
  }
  const std::vector<Image> panels = {
    panel_image(wire(ours), view, fit, "ours, " + with_thousands(num_vertices(ours)) + " v.", quality_line(ours, input)),
    panel_image(wire(remesh), view, fit, "isotropic_remeshing, " + with_thousands(num_vertices(remesh)),
                quality_line(remesh, input)),
    panel_image(wire(collapse), view, fit, "edge_collapse LT, " + with_thousands(num_vertices(collapse)),
                quality_line(collapse, input))};
  save(row_of(panels), dir, std::string(fm.name) + "_comparison.png");
}

void deviation_plot(const std::string& dir)
{
  const Mesh input = smgd_support::load_mesh<Mesh>("bunny00");
  std::vector<Series> series;
  const struct { SMGD::Evolution_mode mode; const char* name; Rgb colour; } modes[] = {
    {SMGD::Evolution_mode::IMPROVED, "default", Rgb{{0.10, 0.35, 0.75}}},
    {SMGD::Evolution_mode::PAPER, "paper", Rgb{{0.85, 0.35, 0.10}}}};
  for(const auto& m : modes) {
    Mesh out;
    const auto r = SMGD::isotropic_simplification(
      input, out,
      SMGD::parameters::evolution_mode(SMGD::parameters::number_of_vertices(SMGD::parameters::number_of_threads(1u),
                                                                            std::size_t(2000)),
                                       m.mode)
        .random_seed(1u).number_of_iterations(std::size_t(15)));
    Series mx{std::string(m.name) + ", max", {}, m.colour, false}, mean{std::string(m.name) + ", mean", {}, m.colour, true};
    for(std::size_t i = 0; i < r.max_relative_deviation.size(); ++i) {
      mx.points.emplace_back(double(i), r.max_relative_deviation[i]);
      mean.points.emplace_back(double(i), r.mean_relative_deviation[i]);
    }
    series.push_back(mx);
    series.push_back(mean);
  }
  save(plot(series, "bunny00 to 2,000 vertices", "iteration",
            "deviation (std / mean)", false, false, 1), dir, "deviation_per_iteration.png");
}

void timing_plot(const std::string& dir, bool quick)
{
  typedef CGAL::Surface_mesh_shortest_path<CGAL::Surface_mesh_shortest_path_traits<K, Mesh> > SMSP;
  struct Input { const char* name; int loop; };
  std::vector<Input> inputs = {{"elephant", 0}, {"knot2", 0}, {"armadillo", 0}, {"bunny00", 0},
                               {"refined_elephant", 0}};
  if(!quick) { inputs.push_back({"armadillo", 1}); inputs.push_back({"refined_elephant", 1}); }
  Series ours{"ours, 1 source", {}, Rgb{{0.10, 0.35, 0.75}}}, smsp_series{"SMSP, 1 source", {}, Rgb{{0.85, 0.35, 0.10}}};
  Series simp{"simplification to V/20", {}, Rgb{{0.15, 0.60, 0.25}}};
  for(const Input& in : inputs) {
    Mesh m = smgd_support::load_mesh<Mesh>(in.name);
    if(in.loop > 0) CGAL::Subdivision_method_3::Loop_subdivision(m, CGAL::parameters::number_of_iterations(in.loop));
    const double nv = double(num_vertices(m));
    const vertex_descriptor src = *vertices(m).begin();
    std::vector<double> d(num_vertices(m));
    auto t0 = std::chrono::steady_clock::now();
    SMGD::exact_geodesic_distances(m, CGAL::make_property_map(d), src);
    ours.points.emplace_back(nv, seconds_since(t0));
    if(nv <= (quick ? 10000 : 30000)) {
      t0 = std::chrono::steady_clock::now();
      SMSP smsp(m);
      smsp.add_source_point(src);
      smsp.build_sequence_tree();
      double sum = 0;
      for(vertex_descriptor v : vertices(m)) sum += smsp.shortest_distance_to_source_points(v).first;
      smsp_series.points.emplace_back(nv, seconds_since(t0));
      (void)sum;
    }
    Mesh out;
    t0 = std::chrono::steady_clock::now();
    SMGD::isotropic_simplification(m, out, SMGD::parameters::number_of_vertices(num_vertices(m) / 20).random_seed(1));
    simp.points.emplace_back(nv, seconds_since(t0));
    std::cout << "  timing " << in.name << (in.loop ? " +Loop" : "") << ": " << nv << " vertices\n";
  }
  save(plot({ours, smsp_series, simp}, "time against mesh size (one run each)", "vertices", "seconds",
            true, true, 3), dir, "time_against_size.png");
}

} // namespace

int main(int argc, char** argv)
{
  if(argc < 2) {
    std::cerr << "usage: make_figures OUTPUT_DIRECTORY [--quick]\n";
    return 2;
  }
  const std::string dir = argv[1];
  const bool quick = argc > 2 && std::string(argv[2]) == "--quick";
  if(argc > 6 && std::string(argv[2]) == "--view") {   // --view NAME x|y|z YAW PITCH: one pipeline, to try views
    View v;
    const char a = argv[4][0];
    v.up_axis = a == 'x' ? Vec3{{1, 0, 0}} : a == 'z' ? Vec3{{0, 0, 1}} : a == 'Z' ? Vec3{{0, 0, -1}} : Vec3{{0, 1, 0}};
    v.yaw = std::atof(argv[5]);
    v.pitch = std::atof(argv[6]);
    pipeline(Figure_mesh{argv[3], 500, v}, dir);
    return EXIT_SUCCESS;
  }
  const auto t0 = std::chrono::steady_clock::now();
  try {
    View bunny;   // bunny00: y up, looking down -z
    View armadillo;
    armadillo.yaw = 180;
    View elephant;   // genus 3: the trunk touches the head
    const Figure_mesh meshes[] = {{"bunny00", 2000, bunny}, {"armadillo", 2000, armadillo}, {"elephant", 500, elephant}};
    for(const Figure_mesh& fm : meshes) {
      const Simplified s = pipeline(fm, dir);
      if(std::string(fm.name) != "elephant") comparison(fm, s.output, dir, nullptr);
    }
    deviation_plot(dir);
    timing_plot(dir, quick);
  } catch(const std::exception& e) {
    std::cerr << "make_figures: " << e.what() << "\n";
    return EXIT_FAILURE;
  }
  std::cout << "figures done in " << seconds_since(t0) << " s\n";
  return EXIT_SUCCESS;
}
