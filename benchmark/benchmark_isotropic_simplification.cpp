// Copyright (c) 2026 The Surface_mesh_geodesic_Delaunay project contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Isotropic simplification by evolving the geodesic Delaunay triangulation (issue 5), two tables:
//
//   benchmark_isotropic_simplification [--large | --large-only] [--table-a | --table-b]
//                                      [--paper-mode-only] [--threads T] [--iterations K]
//                                      [--remeshing-iterations K] [--ours-only]
//   benchmark_isotropic_simplification --hausdorff-study
//
// (a) The paper's Table I on this machine: armadillo (26K) with 600 samples, refined_elephant
//     (44K) with 1,800, armadillo after one Loop subdivision (104K) with 2,500; --large adds
//     refined_elephant after two Loop subdivisions (711K) with 10,000, 5,000 and 2,800
//     (--large-only: those rows alone, table (a) only).  Ours in
//     the paper's mode (Evolution_mode::PAPER) and in the default mode, iterations until our
//     stopping rule (the library's default tolerance and iteration cap, or a cap of K with
//     --iterations), T threads (default 2); --paper-mode-only leaves out the default mode.
//     Each of our rows is printed beside the row of the paper's Table I nearest in size and
//     sample count (smallest |log(V/Vp)| + |log(S/Sp)|), with the ratio paper / ours of the time
//     per iteration (the paper: one Xeon 2.66 GHz workstation, 2012).
// (b) Quality at equal vertex count against CGAL 5.5: bunny00, armadillo, refined_elephant to
//     2,000 vertices, bunny00 to 5,000, and stanford-bunny (the 35K scan with 5 holes of
//     ../shared/meshes, issue 5's "bunny 35K"; skipped with a message where it is missing) to
//     5,000.  Ours (default and paper modes),
//     PMP::isotropic_remeshing (target edge length tuned by a secant on log(count) against
//     log(length) until the count is within 3 % of the target; K iterations, default 5: on
//     bunny00 -> 2,000 it gives the Qavg 0.91 / Qmin 0.62 quoted in issue 5), and
//     Surface_mesh_simplification::edge_collapse with Lindstrom-Turk and with Garland-Heckbert
//     (GarlandHeckbert_plane_policies: 5.5's GarlandHeckbert_policies is a deprecated alias of
//     it), both stopped by Count_stop_predicate at the edge count of the target vertex count
//     (Euler: 3 edges per interior collapse; re-run with a corrected count if the vertex count
//     is off).  The figures are those of mesh_quality.h (the Hausdorff distance certified to
//     within 0.01 % of the diagonal; until 2026-12-25 sampled, which can miss the farthest
//     point).  "time" is the median of the final run
//     (SMGD_BENCHMARK_REPEATS, default 3; ours runs once when a run takes over 5 s); "time incl.
//     tuning" adds the tuning runs of the reference (one run each).  CGAL's functions run on one
//     thread, ours on T.
//     --ours-only: only the rows of ours in the default mode (no paper mode, no CGAL rows; the
//     Qavg target is then not compared with the remeshing's).
//
// A mesh that cannot be found skips its rows with a message.

// GCC 12 reports a maybe-uninitialized Eigen 4x4 matrix in Eigen's PlainObjectBase.h when
// GarlandHeckbert_plane_policies fills its quadric property map (CGAL and Eigen code inlined
// into this file; a false positive).  The diagnostic state that counts is the one at the Eigen
// header's line, so it is switched off before any include, for this file only.
#if defined(__GNUC__) && !defined(__clang__)
#  pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

#include <CGAL/Surface_mesh_geodesic_Delaunay/isotropic_simplification.h>

#include "benchmark_harness.h"
#include "mesh_quality.h"
#include "../examples/command_line_support.h"   // the command-line programs' reader (with repair)

#include <smgd_support/data.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Subdivision_method_3/subdivision_methods_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Count_stop_predicate.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/GarlandHeckbert_plane_policies.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/LindstromTurk_cost.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/LindstromTurk_placement.h>
#include <CGAL/Surface_mesh_simplification/edge_collapse.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <limits>
#include <numeric>
#include <sstream>
#include <string>
#include <vector>

namespace {

typedef smgd_bench::Quality_kernel K;
typedef smgd_bench::Quality_mesh Mesh;
namespace SMGD = CGAL::Surface_mesh_geodesic_Delaunay;
namespace PMP = CGAL::Polygon_mesh_processing;
namespace SMS = CGAL::Surface_mesh_simplification;

double seconds_since(std::chrono::steady_clock::time_point t0)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::string fixed(double x, int digits)
{
  if(!std::isfinite(x) || x < -0.5)
    return "n/a";
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << x;
  return s.str();
}

std::string with_thousands(std::size_t n)
{
  std::string s = std::to_string(n);
  for(int i = int(s.size()) - 3; i > 0; i -= 3)
    s.insert(std::size_t(i), ",");
  return s;
}

// reads `name` and applies `loop` Loop subdivisions; false (with the message on stderr) if missing
bool load(const std::string& name, int loop, Mesh& mesh)
{
  try {
    smgd_support::read_mesh(name, mesh);
  } catch(const std::exception& e) {
    std::cerr << e.what() << "\n";
    return false;
  }
  if(loop > 0)
    CGAL::Subdivision_method_3::Loop_subdivision(mesh, CGAL::parameters::number_of_iterations(loop));
  return true;
}

std::string label_of(const std::string& name, int loop)
{
  return name + (loop > 0 ? " +" + std::to_string(loop) + " Loop" : "");
}

// ---- ours ---------------------------------------------------------------------------------------

struct Our_run
{
  SMGD::Isotropic_simplification_result result;
  Mesh output;
  smgd_bench::Measurement time;
};

// `iterations` 0: the library's iteration cap
Our_run run_ours(const Mesh& input, std::size_t samples, SMGD::Evolution_mode mode, int threads,
                 std::size_t iterations, std::size_t repeats)
{
  Our_run run;
  // our tags are free functions that start or append to a pack; CGAL's (random_seed,
  // number_of_iterations) chain as members
  namespace P = SMGD::parameters;
  const auto np = P::evolution_mode(P::number_of_threads(P::number_of_vertices(samples), unsigned(threads)), mode)
                    .random_seed(1u);
  auto once = [&] {
    Mesh out;
    run.result = iterations > 0
                   ? SMGD::isotropic_simplification(input, out, np.number_of_iterations(iterations))
                   : SMGD::isotropic_simplification(input, out, np);
    run.output = std::move(out);
  };
  run.time = smgd_bench::measure(once, 1);
  if(repeats > 1 && run.time.median_seconds < 5.)   // runs over 5 s are measured once
    run.time = smgd_bench::measure(once, repeats);
  run.output.collect_garbage();
  return run;
}

const char* mode_name(SMGD::Evolution_mode mode)
{
  return mode == SMGD::Evolution_mode::PAPER ? "paper" : "default";
}

// ---- table (a) ----------------------------------------------------------------------------------

struct Paper_row
{
  const char* model;
  double vertices, samples;
  int iterations;
  double seconds_per_iteration;
};

// the paper's Table I (Xeon 2.66 GHz, 4 GB), without the Moai row (10K vertices: no row of ours near)
const Paper_row paper_table[] = {
  {"ISVD", 24998, 600, 3, 0.297},        {"Dog", 50000, 1800, 4, 0.529},
  {"Decocube", 80000, 2200, 3, 0.468},   {"Dragon (12b)", 750000, 10000, 4, 19.937},
  {"Dragon (12c)", 750000, 5000, 5, 17.833}, {"Dragon (12d)", 750000, 2800, 5, 15.612},
  {"Two-kids", 130000, 2500, 5, 0.805}};

const Paper_row& nearest_paper_row(double vertices, double samples)
{
  const Paper_row* best = &paper_table[0];
  double best_d = std::numeric_limits<double>::infinity();
  for(const Paper_row& p : paper_table) {
    const double d = std::abs(std::log(vertices / p.vertices)) + std::abs(std::log(samples / p.samples));
    if(d < best_d) { best_d = d; best = &p; }
  }
  return *best;
}

void table_a(bool large, bool large_only, const std::vector<SMGD::Evolution_mode>& modes, int threads,
             std::size_t iterations, std::size_t repeats)
{
  struct Row { std::string mesh; int loop; std::vector<std::size_t> samples; };
  std::vector<Row> rows = {{"armadillo", 0, {600}}, {"refined_elephant", 0, {1800}}, {"armadillo", 1, {2500}}};
  if(large_only) rows.clear();
  if(large || large_only) rows.push_back(Row{"refined_elephant", 2, {10000, 5000, 2800}});

  smgd_bench::Table table({"input", "mode", "vertices", "samples", "iterations", "time/iteration", "total time",
                           "max rel dev (start -> end)", "paper row", "paper iterations", "paper time/iteration",
                           "paper / ours"});
  for(const Row& row : rows) {
    const std::string label = label_of(row.mesh, row.loop);
    Mesh mesh;
    if(!load(row.mesh, row.loop, mesh)) {
      table.add_note(label, "skipped: mesh not available (message above)");
      continue;
    }
    for(std::size_t n : row.samples)
      for(SMGD::Evolution_mode mode : modes) {
        const Our_run run = run_ours(mesh, n, mode, threads, iterations, repeats);
        const SMGD::Isotropic_simplification_result& r = run.result;
        const double per_iteration =
          r.seconds_per_iteration.empty()
            ? -1.
            : std::accumulate(r.seconds_per_iteration.begin(), r.seconds_per_iteration.end(), 0.) /
                double(r.seconds_per_iteration.size());
        std::string deviation = "n/a";
        if(!r.max_relative_deviation.empty())
          deviation = fixed(r.max_relative_deviation.front(), 3) + " -> " + fixed(r.max_relative_deviation[r.output_iteration], 3);
        const Paper_row& p = nearest_paper_row(double(num_vertices(mesh)), double(n));
        std::ostringstream paper_label;
        paper_label << p.model << " " << with_thousands(std::size_t(p.vertices)) << "/"
                    << with_thousands(std::size_t(p.samples));
        table.add_row({label, mode_name(mode), with_thousands(num_vertices(mesh)), with_thousands(n),
                       std::to_string(r.iterations) + (r.valid ? "" : " (invalid)"),
                       smgd_bench::format_seconds(per_iteration), smgd_bench::format_seconds(run.time.median_seconds),
                       deviation, paper_label.str(), std::to_string(p.iterations),
                       smgd_bench::format_seconds(p.seconds_per_iteration),
                       per_iteration > 0 ? fixed(p.seconds_per_iteration / per_iteration, 1) + "x" : "-"});
        std::cerr << label << " / " << n << " samples / " << mode_name(mode) << ": " << r.iterations
                  << " iterations, " << run.time.median_seconds << " s\n";
      }
  }
  std::cout << "\n== (a) the paper's Table I on this machine: ours with " << threads
            << " threads (time: median of " << repeats << " runs, 1 run when a run takes over 5 s;"
            << " time/iteration = mean of the evolution iterations) ==\n";
  table.print(std::cout);
  std::cout << "paper / ours: the paper's time per iteration over ours (issue 5 target: >= 10x on every row)\n";
}

// ---- table (b) ----------------------------------------------------------------------------------

struct Reference_run
{
  Mesh output;
  smgd_bench::Measurement time;
  double tuning_seconds = -1.;   // all runs, tuning included
  std::string note;
};

// isotropic remeshing with the target edge length tuned until the count is within 3 %
Reference_run run_isotropic_remeshing(const Mesh& input, std::size_t target, unsigned iterations,
                                      std::size_t repeats)
{
  auto remesh = [&](double length, Mesh& out) {
    out = input;
    PMP::isotropic_remeshing(faces(out), length, out, CGAL::parameters::number_of_iterations(iterations));
    out.collect_garbage();
  };
  // start: equilateral triangles covering the area, 2 triangles per vertex
  const double area = PMP::area(input);
  double length = std::sqrt(2. * area / (std::sqrt(3.) * double(target)));
  double previous_length = -1., previous_count = -1.;
  double best_error = std::numeric_limits<double>::infinity(), best_length = length;
  Reference_run run;
  const auto t0 = std::chrono::steady_clock::now();
  int tries = 0;
  for(; tries < 12; ++tries) {
    Mesh out;
    remesh(length, out);
    const double count = double(num_vertices(out));
    const double error = std::abs(count - double(target)) / double(target);
    if(error < best_error) { best_error = error; best_length = length; run.output = std::move(out); }
    if(error <= 0.03)
      break;
    // count ~ c * length^p, p ~ -2; secant on the logarithms once two points are known
    double p = -2.;
    if(previous_length > 0. && previous_count > 0. && previous_length != length && previous_count != count)
      p = std::max(-4., std::min(-1., std::log(count / previous_count) / std::log(length / previous_length)));
    previous_length = length;
    previous_count = count;
    length *= std::pow(double(target) / count, 1. / p);
  }
  const double tuning = seconds_since(t0);
  Mesh out;
  run.time = smgd_bench::measure([&] { remesh(best_length, out); }, repeats);
  run.tuning_seconds = tuning + run.time.median_seconds * double(run.time.repeats);
  std::ostringstream note;
  note << "L=" << std::setprecision(4) << best_length << ", " << (tries + 1) << " tries";
  if(best_error > 0.03) note << ", NOT within 3%";
  run.note = note.str();
  return run;
}

enum class Collapse_policy { LINDSTROM_TURK, GARLAND_HECKBERT };

Reference_run run_edge_collapse(const Mesh& input, std::size_t target, Collapse_policy policy, std::size_t repeats)
{
  auto collapse = [&](std::size_t edge_threshold, Mesh& out) {
    out = input;
    SMS::Count_stop_predicate<Mesh> stop(edge_threshold);
    if(policy == Collapse_policy::LINDSTROM_TURK) {
      SMS::edge_collapse(out, stop, CGAL::parameters::get_cost(SMS::LindstromTurk_cost<Mesh>())
                                      .get_placement(SMS::LindstromTurk_placement<Mesh>()));
    } else {
      SMS::GarlandHeckbert_plane_policies<Mesh, K> gh(out);
      SMS::edge_collapse(out, stop, CGAL::parameters::get_cost(gh.get_cost()).get_placement(gh.get_placement()));
    }
    out.collect_garbage();
  };
  const long removed = long(num_vertices(input)) - long(target);
  long threshold = long(num_edges(input)) - 3 * removed;
  Reference_run run;
  const auto t0 = std::chrono::steady_clock::now();
  int tries = 0;
  for(; tries < 4 && threshold > 0; ++tries) {
    collapse(std::size_t(threshold), run.output);
    const long off = long(num_vertices(run.output)) - long(target);
    if(std::abs(off) <= long(target) / 200)   // within 0.5 %
      break;
    threshold -= 3 * off;
  }
  const double tuning = seconds_since(t0);
  Mesh out;
  run.time = smgd_bench::measure([&] { collapse(std::size_t(std::max(threshold, 1l)), out); }, repeats);
  run.tuning_seconds = tuning + run.time.median_seconds * double(run.time.repeats);
  run.note = "edges < " + std::to_string(threshold);
  return run;
}

struct Targets
{
  double q_avg_reference = -1.;   // CGAL isotropic remeshing's Qavg on the same row
};

std::vector<std::string> quality_cells(const std::string& method, const Mesh& output, const Mesh& input,
                                       const smgd_bench::Measurement& time, double tuning_seconds,
                                       const std::string& note, smgd_bench::Mesh_quality& q)
{
  const auto t0 = std::chrono::steady_clock::now();
  q = smgd_bench::mesh_quality(output, input);
  std::cerr << "  " << method << ": " << time.median_seconds << " s (metrics " << seconds_since(t0) << " s)\n";
  std::string topology = q.topology_note;
  return {method, with_thousands(q.vertices), fixed(q.q_min, 3), fixed(q.q_avg, 3), fixed(q.min_angle_degrees, 1),
          fixed(q.percent_angles_below_30, 2), fixed(q.edge_length_cv, 3), fixed(q.percent_valence_6, 1),
          fixed(q.hausdorff_percent_of_diagonal, 3), smgd_bench::format_seconds(time.median_seconds),
          tuning_seconds >= 0. ? smgd_bench::format_seconds(tuning_seconds) : "-", topology, note};
}

void table_b(int threads, std::size_t iterations, std::size_t repeats, unsigned remeshing_iterations, bool ours_only)
{
  // `repair`: read as the command-line program reads (the scan has duplicate points that make
  // CGAL's reader's mesh invalid)
  struct Row { std::string mesh; std::size_t target; bool repair; };
  const std::vector<Row> rows = {{"bunny00", 2000, false}, {"armadillo", 2000, false}, {"refined_elephant", 2000, false},
                                 {"bunny00", 5000, false}, {"stanford-bunny", 5000, true}};

  std::cout << "\n== (b) quality at equal vertex count against CGAL " << CGAL_VERSION_STR << " ==  (time: median of "
            << repeats << " runs of the final run, 1 when it takes over 5 s; ours with " << threads << " threads, CGAL one thread;"
            << " isotropic remeshing: " << remeshing_iterations << " iterations; Hausdorff certified to within 0.01 % of the"
            << " diagonal)\n";
  std::vector<std::string> summary;
  for(const Row& row : rows) {
    const std::string label = row.mesh + " -> " + with_thousands(row.target);
    Mesh input;
    smgd_bench::Table table({"method", "vertices", "Qmin", "Qavg", "min angle", "% < 30 deg", "edge CV",
                             "% valence 6", "Hausdorff % diag", "time", "time incl. tuning", "topology", "notes"});
    bool loaded = false;
    if(row.repair) {
      try {
        smgd_cli::Read_policy policy;
        policy.repair = true;
        std::vector<std::vector<std::size_t> > polygons;
        smgd_cli::read_triangle_mesh(smgd_support::find_mesh(row.mesh), input, polygons, policy);
        loaded = true;
      } catch(const std::exception& e) {
        std::cerr << e.what() << "\n";
      }
    } else {
      loaded = load(row.mesh, 0, input);
    }
    if(!loaded) {
      std::cout << "\n" << label << ": skipped: mesh not available (message above)\n";
      continue;
    }
    std::cerr << label << " ...\n";
    smgd_bench::Mesh_quality q_ours, q_paper, q_remesh, q_lt, q_gh;

    for(SMGD::Evolution_mode mode : {SMGD::Evolution_mode::DEFAULT, SMGD::Evolution_mode::PAPER}) {
      if(ours_only && mode == SMGD::Evolution_mode::PAPER) continue;
      const Our_run run = run_ours(input, row.target, mode, threads, iterations, repeats);
      std::ostringstream note;
      note << run.result.iterations << " it, +" << run.result.samples_added_by_repair << " by repair";
      if(!run.result.max_relative_deviation.empty())
        note << ", max dev " << fixed(run.result.max_relative_deviation[run.result.output_iteration], 3);
      if(!run.result.valid) note << ", INVALID";
      table.add_row(quality_cells(std::string("ours (") + mode_name(mode) + ")", run.output, input, run.time, -1.,
                                  note.str(), mode == SMGD::Evolution_mode::DEFAULT ? q_ours : q_paper));
    }
    if(!ours_only) {
      const Reference_run run = run_isotropic_remeshing(input, row.target, remeshing_iterations, repeats);
      table.add_row(quality_cells("CGAL isotropic_remeshing", run.output, input, run.time, run.tuning_seconds,
                                  run.note, q_remesh));
    }
    if(!ours_only) {
      const Reference_run run = run_edge_collapse(input, row.target, Collapse_policy::LINDSTROM_TURK, repeats);
      table.add_row(quality_cells("CGAL edge_collapse LT", run.output, input, run.time, run.tuning_seconds, run.note,
                                  q_lt));
    }
    if(!ours_only) {
      const Reference_run run = run_edge_collapse(input, row.target, Collapse_policy::GARLAND_HECKBERT, repeats);
      table.add_row(quality_cells("CGAL edge_collapse GH", run.output, input, run.time, run.tuning_seconds, run.note,
                                  q_gh));
    }
    std::cout << "\n" << label << " (input " << with_thousands(num_vertices(input)) << " vertices, "
              << smgd_bench::topology(input).border_loops << " border loops)\n";
    table.print(std::cout);

    // issue 5's targets, checked for ours (default mode)
    auto check = [](bool ok) { return ok ? "met" : "NOT met"; };
    std::ostringstream s;
    s << label << ", ours (default): Qavg " << fixed(q_ours.q_avg, 3);
    if(!ours_only) s << " vs remeshing " << fixed(q_remesh.q_avg, 3) << " " << check(q_ours.q_avg >= q_remesh.q_avg);
    s << "; Qmin " << fixed(q_ours.q_min, 3) << " "
      << check(q_ours.q_min >= 0.6) << "; min angle " << fixed(q_ours.min_angle_degrees, 1) << " "
      << check(q_ours.min_angle_degrees >= 30.) << "; edge CV " << fixed(q_ours.edge_length_cv, 3) << " "
      << check(q_ours.edge_length_cv <= 0.10);
    if(row.target == 5000)   // the target's figure is Geogram's on the 35K bunny -> 5,000
      s << "; Hausdorff " << fixed(q_ours.hausdorff_percent_of_diagonal, 3) << " % "
        << check(q_ours.hausdorff_percent_of_diagonal <= 0.31);
    summary.push_back(s.str());
  }
  std::cout << "\nIssue 5's quality targets (ours against them):\n"
            << "  Qavg >= CGAL isotropic remeshing's on the same row; Qmin >= 0.6; smallest angle >= 30 deg;\n"
            << "  edge-length CV <= 0.10; Hausdorff <= Geogram CVT's 0.31 % of the diagonal on bunny 35K -> 5,000\n"
            << "  (Geogram: not in this repository; figure measured on this machine class, see issue 5).\n";
  for(const std::string& line : summary)
    std::cout << "  " << line << "\n";
}

// --hausdorff-study: the symmetric Hausdorff distance of CGAL's outputs at growing sampling
// densities and two seeds, to choose mesh_quality.h's default (see its header comment)
void hausdorff_study()
{
  struct Row { std::string mesh; std::size_t target; };
  const std::vector<Row> rows = {{"bunny00", 2000}, {"armadillo", 2000}, {"refined_elephant", 2000}, {"bunny00", 5000}};
  const std::size_t face_points[] = {25000, 50000, 100000, 200000, 400000, 800000};
  std::vector<std::string> header = {"input", "output"};
  for(std::size_t n : face_points)
    for(unsigned seed : {1u, 2u})
      header.push_back(std::to_string(n / 1000) + "K s" + std::to_string(seed));
  header.push_back("time at 200K");
  header.push_back("certified");   // to within mesh_quality.h's default error
  smgd_bench::Table table(header);
  for(const Row& row : rows) {
    Mesh input;
    if(!load(row.mesh, 0, input)) {
      table.add_note(row.mesh, "skipped: mesh not available (message above)");
      continue;
    }
    const double diagonal = smgd_bench::bounding_box_diagonal(input);
    std::vector<std::pair<std::string, Mesh> > outputs;
    outputs.emplace_back("ours (default)",
                         run_ours(input, row.target, SMGD::Evolution_mode::DEFAULT, 2, 0, 1).output);
    outputs.emplace_back("edge_collapse LT", run_edge_collapse(input, row.target, Collapse_policy::LINDSTROM_TURK, 1).output);
    {
      Mesh out = input;
      const double length = std::sqrt(2. * PMP::area(input) / (std::sqrt(3.) * double(row.target)));
      PMP::isotropic_remeshing(faces(out), length, out, CGAL::parameters::number_of_iterations(5));
      out.collect_garbage();
      outputs.emplace_back("isotropic_remeshing", std::move(out));
    }
    for(const auto& output : outputs) {
      std::vector<std::string> cells = {row.mesh + " -> " + with_thousands(row.target), output.first};
      double seconds_200k = -1.;
      for(std::size_t n : face_points)
        for(unsigned seed : {1u, 2u}) {
          smgd_bench::Hausdorff_sampling sampling;
          sampling.points_on_faces = n;
          sampling.points_on_edges = n / 4;
          sampling.random_seed = seed;
          const auto t0 = std::chrono::steady_clock::now();
          const double h = smgd_bench::symmetric_Hausdorff_distance(output.second, input, sampling);
          if(n == 200000 && seed == 1u) seconds_200k = seconds_since(t0);
          std::ostringstream v;
          v << std::setprecision(4) << 100. * h / diagonal;
          cells.push_back(v.str());
        }
      cells.push_back(smgd_bench::format_seconds(seconds_200k));
      {
        std::ostringstream v;
        v << std::setprecision(4)
          << 100. * smgd_bench::certified_symmetric_Hausdorff_distance(
                      output.second, input, smgd_bench::Hausdorff_sampling().certified_error * diagonal) / diagonal;
        cells.push_back(v.str());
      }
      table.add_row(cells);
      std::cerr << row.mesh << " " << output.first << " done\n";
    }
  }
  std::cout << "\n== symmetric Hausdorff distance (% of the input's bounding-box diagonal) against the number of"
               " random points on faces (edges: 1/4 of it; all vertices), two seeds ==\n";
  table.print(std::cout);
}

} // namespace

int main(int argc, char** argv)
{
  bool large = false, large_only = false, run_a = true, run_b = true, ours_only = false;
  std::vector<SMGD::Evolution_mode> modes = {SMGD::Evolution_mode::PAPER, SMGD::Evolution_mode::DEFAULT};
  int threads = 2;
  unsigned remeshing_iterations = 5;
  std::size_t iterations = 0;
  for(int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if(a == "--large") large = true;
    else if(a == "--large-only") large_only = true, run_b = false;
    else if(a == "--paper-mode-only") modes = {SMGD::Evolution_mode::PAPER};
    else if(a == "--hausdorff-study") { hausdorff_study(); return EXIT_SUCCESS; }
    else if(a == "--table-a") run_b = false;
    else if(a == "--table-b") run_a = false;
    else if(a == "--ours-only") ours_only = true;
    else if(a == "--iterations" && i + 1 < argc) iterations = std::size_t(std::max(0, std::atoi(argv[++i])));
    else if(a == "--threads" && i + 1 < argc) threads = std::max(1, std::atoi(argv[++i]));
    else if(a == "--remeshing-iterations" && i + 1 < argc) remeshing_iterations = unsigned(std::max(1, std::atoi(argv[++i])));
    else {
      std::cerr << "usage: benchmark_isotropic_simplification [--large | --large-only] [--table-a | --table-b]"
                   " [--paper-mode-only] [--threads T] [--iterations K] [--remeshing-iterations K] [--ours-only]\n"
                   "       benchmark_isotropic_simplification --hausdorff-study\n";
      return EXIT_FAILURE;
    }
  }
  const std::size_t repeats = smgd_bench::repeats_from_environment(3);
  if(run_a) table_a(large, large_only, modes, threads, iterations, repeats);
  if(run_b) table_b(threads, iterations, repeats, remeshing_iterations, ours_only);
  return EXIT_SUCCESS;
}
