// Copyright (c) 2026 The Surface_mesh_geodesic_Delaunay project contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// isotropic_simplification: simplifies a triangle mesh to N vertices by evolving the geodesic
// Delaunay triangulation of N samples (Xin et al. 2011) and writes its straight-edge version.
//
//   isotropic_simplification INPUT OUTPUT --vertices N [--iterations K] [--tolerance T]
//                            [--seed S] [--threads T] [--mode paper|improved]
//                            [--sampling farthest|random] [--relaxation-steps K] [--no-fit]
//                            [--quiet]
//
// --mode: the evolution rule (default improved; paper = the rule of the paper as stated).
// --sampling: the initial samples (default farthest: farthest points along mesh edges).
// --relaxation-steps: rounds of output optimisation, flips and projected relaxation (default 3,
// 0 with --mode paper); after them, when K > 0, the worst triangles are treated, a last
// sweep evens out the shapes and the output is fitted to the input (its vertices moved off the
// input along their normals, so that it crosses the input: a lower Hausdorff distance).
// --no-fit: no fit to the input (every output vertex stays on the input surface).
// OUTPUT: any format CGAL writes, by extension (.off .ply .obj .stl), written atomically
// (temporary file, then rename) and never over INPUT.  Progress on stderr, one line per
// iteration (unless --quiet); a summary on stdout as key=value pairs.  Errors: one line on
// stderr, exit 2 for a usage error, 1 for bad input or a failure; no output file then.

#include <CGAL/Surface_mesh_geodesic_Delaunay/isotropic_simplification.h>

#include "command_line_support.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/Surface_mesh.h>

#include <sys/stat.h>

#include <cstdio>
#include <iostream>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace SMGD = CGAL::Surface_mesh_geodesic_Delaunay;

using smgd_cli::Input_error;
using smgd_cli::Usage_error;
using smgd_cli::parse_double;
using smgd_cli::parse_unsigned;

const char* const usage =
  "usage: isotropic_simplification INPUT OUTPUT --vertices N [--iterations K] [--tolerance T] [--seed S] "
  "[--threads T] [--mode paper|improved] [--sampling farthest|random] [--relaxation-steps K] [--no-fit] [--quiet]";

// one line per iteration on stderr
struct Progress
{
  bool quiet = false;
  bool iteration_done(const SMGD::Isotropic_simplification_result& r)
  {
    if(quiet) return true;
    const std::size_t i = r.iterations;
    if(i == 0)
      std::fprintf(stderr, "initial: max deviation %.4f, mean %.4f, %.3f s\n", r.max_relative_deviation[0],
                   r.mean_relative_deviation[0], r.seconds_initial_triangulation);
    else
      std::fprintf(stderr, "iteration %zu: max deviation %.4f, mean %.4f, moved %zu, %.3f s\n", i,
                   r.max_relative_deviation[i], r.mean_relative_deviation[i], r.moved_samples[i - 1],
                   r.seconds_per_iteration[i - 1]);
    return true;
  }
};

bool same_file(const std::string& a, const std::string& b)
{
  struct stat sa, sb;
  if(::stat(a.c_str(), &sa) != 0 || ::stat(b.c_str(), &sb) != 0) return false;
  return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
}

} // namespace

int main(int argc, char** argv)
{
  try {
    std::vector<std::string> args(argv + 1, argv + argc);
    std::vector<std::string> positional;
    long long vertices = -1, iterations = -1, seed = 0, threads = -1, relaxation_steps = -1;
    double tolerance = 0;
    bool quiet = false, fit = true;
    SMGD::Evolution_mode mode = SMGD::Evolution_mode::DEFAULT;
    SMGD::Sampling_strategy sampling = SMGD::Sampling_strategy::FARTHEST_POINT;
    for(std::size_t i = 0; i < args.size(); ++i) {
      const std::string& a = args[i];
      auto value = [&]() -> const std::string& {
        if(i + 1 >= args.size()) throw Usage_error(a + " needs a value");
        return args[++i];
      };
      if(a == "--vertices") vertices = (long long)parse_unsigned(value(), "--vertices");
      else if(a == "--iterations") iterations = (long long)parse_unsigned(value(), "--iterations");
      else if(a == "--seed") {
        const unsigned long long s = parse_unsigned(value(), "--seed");
        if(s > std::numeric_limits<unsigned int>::max()) throw Usage_error("--seed: too large");
        seed = (long long)s;
      }
      else if(a == "--threads") {
        threads = (long long)parse_unsigned(value(), "--threads");
        if(threads < 1 || threads > 1024) throw Usage_error("--threads: expected 1 to 1024");
      }
      else if(a == "--tolerance") {
        tolerance = parse_double(value(), "--tolerance");
        if(!(tolerance >= 0)) throw Usage_error("--tolerance: expected a number >= 0");
      }
      else if(a == "--mode") {
        const std::string& m = value();
        if(m == "paper") mode = SMGD::Evolution_mode::PAPER;
        else if(m == "improved") mode = SMGD::Evolution_mode::IMPROVED;
        else throw Usage_error("--mode: expected paper or improved, got '" + m + "'");
      }
      else if(a == "--sampling") {
        const std::string& m = value();
        if(m == "random") sampling = SMGD::Sampling_strategy::RANDOM;
        else if(m == "farthest") sampling = SMGD::Sampling_strategy::FARTHEST_POINT;
        else throw Usage_error("--sampling: expected random or farthest, got '" + m + "'");
      }
      else if(a == "--relaxation-steps") relaxation_steps = (long long)parse_unsigned(value(), "--relaxation-steps");
      else if(a == "--no-fit") fit = false;
      else if(a == "--quiet") quiet = true;
      else if(a == "--help" || a == "-h") { std::cout << usage << "\n"; return 0; }
      else if(!a.empty() && a[0] == '-') throw Usage_error("unknown option '" + a + "'");
      else positional.push_back(a);
    }
    if(positional.size() != 2) throw Usage_error("expected INPUT and OUTPUT");
    if(vertices < 0) throw Usage_error("--vertices N is required");
    const std::string& input = positional[0];
    const std::string& output = positional[1];
    if(input == output || same_file(input, output))
      throw Usage_error("the output '" + output + "' is the input: refusing to overwrite it");

    {
      // fail before the work, not after it, when the output cannot be written
      const std::string probe = smgd_cli::temporary_name(output);
      FILE* f = std::fopen(probe.c_str(), "w");
      if(!f) throw Input_error("cannot write '" + output + "'");
      std::fclose(f);
      std::remove(probe.c_str());
    }
    Mesh mesh;
    std::vector<std::vector<std::size_t> > polygons;
    // the output is a new mesh, so the input may be repaired: duplicate points merged,
    // degenerate faces dropped, orientation fixed, non-manifold vertices split, polygons
    // triangulated; each change is said on stderr
    smgd_cli::Read_policy policy;
    policy.repair = true;
    const smgd_cli::Read_report read = smgd_cli::read_triangle_mesh(input, mesh, polygons, policy);
    const std::string note = read.note(input, num_vertices(mesh), polygons.size());
    if(!note.empty() && !quiet) std::cerr << "isotropic_simplification: note: " << note << "\n";
    if(vertices < 1 || std::size_t(vertices) > num_vertices(mesh))
      throw Input_error("--vertices " + std::to_string(vertices) + ": expected 1 to the input's " +
                        std::to_string(num_vertices(mesh)) + " vertices");

    Progress progress;
    progress.quiet = quiet;
    Mesh out;
    // our tags are free functions that append to a pack; CGAL's own tags chain as members
    namespace P = SMGD::parameters;
    auto np = P::fit_to_input(P::sampling_strategy(
                P::tolerance(P::evolution_mode(P::number_of_vertices(std::size_t(vertices)), mode), tolerance), sampling), fit)
                .random_seed((unsigned int)seed)
                .visitor(std::ref(progress))
                .number_of_relaxation_steps(relaxation_steps >= 0 ? std::size_t(relaxation_steps)
                                            : std::size_t(mode == SMGD::Evolution_mode::PAPER ? 0 : 3));
    SMGD::Isotropic_simplification_result r;
    if(iterations >= 0 && threads > 0)
      r = SMGD::isotropic_simplification(
        mesh, out, P::number_of_threads(np.number_of_iterations(std::size_t(iterations)), (unsigned)threads));
    else if(iterations >= 0)
      r = SMGD::isotropic_simplification(mesh, out, np.number_of_iterations(std::size_t(iterations)));
    else if(threads > 0)
      r = SMGD::isotropic_simplification(mesh, out, P::number_of_threads(np, (unsigned)threads));
    else
      r = SMGD::isotropic_simplification(mesh, out, np);
    if(!r.valid)
      throw Input_error("no valid geodesic Delaunay triangulation was found (even after inserting " +
                        std::to_string(r.samples_added_by_repair) + " samples): nothing written");
    smgd_cli::write_atomically(output, [&](const std::string& tmp) {
      return CGAL::IO::write_polygon_mesh(tmp, out, CGAL::parameters::stream_precision(17));
    });
    std::printf("vertices=%zu faces=%zu iterations=%zu output_iteration=%zu max_deviation=%.6g mean_deviation=%.6g "
                "samples_added_by_repair=%zu valid=%d time_s=%.4g sampling_s=%.4g initial_s=%.4g "
                "labelling_s=%.4g candidates_s=%.4g repair_s=%.4g extraction_s=%.4g relaxation_s=%.4g "
                "propagations=%zu reused=%zu flips=%zu border_slides=%zu fitted=%zu peak_moves=%zu labellings_from_runs=%zu "
                "degenerate_faces=%zu self_intersecting=%d\n",
                std::size_t(num_vertices(out)), std::size_t(num_faces(out)), r.iterations, r.output_iteration,
                r.max_relative_deviation[r.output_iteration], r.mean_relative_deviation[r.output_iteration],
                r.samples_added_by_repair,
                int(r.valid), r.seconds_total, r.seconds_sampling, r.seconds_initial_triangulation,
                r.seconds_labelling, r.seconds_candidates, r.seconds_repair, r.seconds_extraction,
                r.seconds_relaxation, r.propagations, r.reused_propagations, r.flips, r.border_slides, r.fitted_vertices,
                r.peak_moves, r.labellings_from_runs, r.degenerate_faces, int(r.self_intersecting));
    if(r.self_intersecting && !quiet)
      std::cerr << "isotropic_simplification: warning: the output self-intersects (" << r.degenerate_faces
                << " degenerate faces; straight edges can cut through thin parts of the input: try more"
                   " vertices)\n";
    return 0;
  } catch(const Usage_error& e) {
    std::cerr << "isotropic_simplification: " << e.what() << " (" << usage << ")\n";
    return 2;
  } catch(const std::exception& e) {
    std::cerr << "isotropic_simplification: " << e.what() << "\n";
    return 1;
  }
}
