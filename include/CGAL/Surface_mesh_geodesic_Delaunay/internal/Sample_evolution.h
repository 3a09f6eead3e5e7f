// Copyright (c) 2026 The Surface_mesh_geodesic_Delaunay project contributors.
// All rights reserved.
//
// This file is part of Surface_mesh_geodesic_Delaunay, a CGAL-style third-party package
// built on CGAL; it is not part of CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : Surface_mesh_geodesic_Delaunay developers

#ifndef CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_INTERNAL_SAMPLE_EVOLUTION_H
#define CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_INTERNAL_SAMPLE_EVOLUTION_H

#include <CGAL/Surface_mesh_geodesic_Delaunay/internal/Geodesic_Delaunay_combinatorics.h>
#include <CGAL/Surface_mesh_geodesic_Delaunay/internal/Intrinsic_mesh.h>
#include <CGAL/Surface_mesh_geodesic_Delaunay/internal/Label_pair_counts.h>
#include <CGAL/Surface_mesh_geodesic_Delaunay/internal/Xin_Wang_propagation.h>

#include <CGAL/assertions.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <cmath>
#include <functional>
#include <cstddef>
#include <limits>
#include <memory>
#include <numeric>
#include <utility>
#include <vector>

#ifdef CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_USE_OPENMP
#include <omp.h>
#endif

namespace CGAL {
namespace Surface_mesh_geodesic_Delaunay {
namespace internal {

// The vertex 1-rings of the input (CSR), with, per ring entry, whether the edge is a border
// edge.  Built from the FaceGraph by the caller, in the vertex indices of the intrinsic mesh.
struct Vertex_rings
{
  std::vector<std::size_t> begin;   // size nv + 1
  std::vector<Index> ring;
  std::vector<char> border_edge;    // per ring entry
  std::vector<double> length;       // per ring entry: the edge's length
  std::vector<char> border_vertex;  // per vertex
  // per vertex x, y, z, or empty: straight-line distances that bound the geodesic ones from
  // below (vertex_points(); only where the geodesics use the points' own edge lengths)
  std::vector<double> point;

  std::size_t number_of_vertices() const { return begin.empty() ? 0 : begin.size() - 1; }
};

// How a sample scores and picks its candidate positions.
struct Evolution_rule
{
  int ring_depth = 1;          // candidates: vertices within this many edges of the sample
  double length_pull = 0;      // weight of (mean - target length)^2 beside the variance
  bool independent_moves = false;  // two Delaunay neighbours never move in the same step
};

/*
 * One step of the evolution of the samples of a geodesic Delaunay triangulation (paper,
 * Section III-D).  For every sample i with Delaunay neighbours N(i), each candidate position c
 * (i's vertex and the vertices around it that no other sample holds; border samples stay on
 * border edges, interior samples off the border) is scored with the exact geodesic distances
 * d(c, s_j), j in N(i).  Those come from one propagation per sample j, from j's vertex, stopped
 * as soon as every candidate of every neighbour of j is final (a target set), so a run covers
 * about the disk of j's Delaunay edges.  A run is reused in the next step when j did not move
 * and every vertex it must serve was settled by it, and waits while the candidates it misses
 * cannot win (see run_all() and score_candidates()).  Runs and scores are independent per
 * sample: OpenMP over samples, one propagation engine per thread, results written per sample,
 * hence independent of the number of threads.
 */
class Sample_evolution
{
public:
  struct Step
  {
    std::vector<double> relative_deviation;  // per sample, at its current position (0: < 2 neighbours)
    std::vector<Index> proposal;             // per sample, the best candidate (may be its vertex)
    std::vector<double> gain;                // per sample, score(current) - score(proposal) >= 0
    double max_relative_deviation = 0, mean_relative_deviation = 0;
    double mean_edge_length = 0;
    std::size_t runs = 0, reused = 0;
    // runs that missed only some candidates of a neighbour: done because a decision needed them,
    // or left (the candidates they miss cannot win)
    std::size_t deferred_runs_done = 0, deferred_runs_left = 0;
    // runs of an unmoved sample to the targets its kept run misses, bounded (extend_run())
    std::size_t extended_runs = 0;
  };

  // `component`: per vertex, its connected component in [0, number_of_components), or
  // gd_none for a vertex of no face (the triangulation's, kept alive by the caller)
  Sample_evolution(const Intrinsic_mesh& mesh, const Vertex_rings& rings, unsigned threads,
                   const std::vector<std::size_t>& component, std::size_t number_of_components)
    : m_mesh(mesh), m_rings(rings), m_threads(std::max(1u, threads)),
      m_mark(rings.number_of_vertices(), 0), m_component(component),
      m_number_of_components(number_of_components)
  {}

  // `samples`: vertex per sample (distinct); `pairs`: the Delaunay neighbour pairs
  Step evaluate(const std::vector<Index>& samples,
                const std::vector<std::pair<std::size_t, std::size_t> >& pairs,
                const Evolution_rule& rule)
  {
    // (score_candidates()' bound needs a convex score)
    CGAL_precondition(rule.length_pull >= 0);
    const std::size_t m = samples.size();
    Step step;
    step.relative_deviation.assign(m, 0.);
    step.proposal = samples;
    step.gain.assign(m, 0.);
    build_neighbours(m, pairs);
    build_candidates(samples, rule.ring_depth);
    build_targets(m);

    // the target length for the pull: the mean of the current geodesic edge lengths, known only
    // after the runs; the runs do not depend on it
    run_all(samples, step);

    double sum_lengths = 0;
    std::size_t count_lengths = 0;
    for(std::size_t i = 0; i < m; ++i)
      for(std::size_t k = m_nbr_begin[i]; k < m_nbr_begin[i + 1]; ++k) {
        const std::size_t j = m_nbr[k];
        if(j < i) continue;
        const double d = lookup(j, samples[i]);
        if(std::isfinite(d)) { sum_lengths += d; ++count_lengths; }
      }
    step.mean_edge_length = count_lengths ? sum_lengths / double(count_lengths) : 0.;
    const double target = step.mean_edge_length;

    // every sample's relative deviation at its current position
    for_each_in_parallel(m, [&](std::size_t i, Xin_Wang_propagation&) {
      std::vector<double> values;
      for(std::size_t k = m_nbr_begin[i]; k < m_nbr_begin[i + 1]; ++k) values.push_back(lookup(m_nbr[k], samples[i]));
      step.relative_deviation[i] = relative_deviation(values);
    }, 64);

    // the candidates' scores; a sample left undecided by a deferred run (see run_all()) is
    // scored again once the runs its decision needs are done
    std::vector<std::vector<std::size_t> > wanted(m);
    std::vector<std::size_t> undecided(m);
    std::iota(undecided.begin(), undecided.end(), std::size_t(0));
    while(!undecided.empty()) {
      for_each_in_parallel(undecided.size(), [&](std::size_t u, Xin_Wang_propagation&) {
        const std::size_t i = undecided[u];
        wanted[i].clear();
        score_candidates(i, samples, target, rule, step, wanted[i]);
      }, 16);
      std::vector<std::size_t> jobs, still;
      for(std::size_t i : undecided) {
        if(wanted[i].empty()) continue;
        still.push_back(i);
        for(std::size_t k : wanted[i])
          if(m_deferred[k]) { m_deferred[k] = 0; jobs.push_back(k); }
      }
      std::sort(jobs.begin(), jobs.end());
      run_jobs(samples, jobs);
      step.runs += jobs.size();
      step.deferred_runs_done += jobs.size();
      undecided.swap(still);
    }
    // a run that waits is reused, unless prefetch() ran it in this step (a run, counted as such)
    const bool prefetched = m_prefetched.size() == m;
    for(std::size_t j = 0; j < m; ++j)
      if(m_deferred[j]) {
        ++step.deferred_runs_left;
        if(!(prefetched && m_prefetched[j])) ++step.reused;
      }
    m_prefetched.clear();
    for(std::size_t j = 0; j < m; ++j) step.extended_runs += std::size_t(m_extended[j]);
    m_extended.clear();

    double mx = 0, sum = 0;
    std::size_t counted = 0;
    for(std::size_t i = 0; i < m; ++i) {
      if(m_nbr_begin[i + 1] - m_nbr_begin[i] < 2) continue;
      mx = std::max(mx, step.relative_deviation[i]);
      sum += step.relative_deviation[i];
      ++counted;
    }
    step.max_relative_deviation = mx;
    step.mean_relative_deviation = counted ? sum / double(counted) : 0.;
    return step;
  }

  // The runs the next `evaluate()` will most likely need, done while `concurrent()` (the new
  // labelling, which gives the new Delaunay pairs) runs on the first thread: they are planned
  // with the old pairs `old_pairs` and the new positions, so they miss only where a sample's
  // neighbours change; `evaluate()` then runs what is still missing (a kept run that may wait,
  // see run_all(), is not run here either).  A run's distances hardly
  // depend on its targets (exact either way; where the run stops changes which windows prune
  // which, hence at most the rounding of a tie), so the scores and the output stay the same
  // (bunny00 -> 2,000: byte-identical with and without prefetching); the job list does not
  // depend on the number of threads, so neither does the output.
  // Returns the wall time spent after `concurrent()` returned.
  template <class Concurrent>
  double prefetch(const std::vector<Index>& samples,
                  const std::vector<std::pair<std::size_t, std::size_t> >& old_pairs,
                  const Evolution_rule& rule, Concurrent concurrent)
  {
    const std::size_t m = samples.size();
    build_neighbours(m, old_pairs);
    build_candidates(samples, rule.ring_depth);
    build_targets(m);
    prepare_runs(m);
    std::vector<char> needed(m, 0);
    for_each_in_parallel(m, [&](std::size_t j, Xin_Wang_propagation&) {
      needed[j] = !m_targets[j].empty() && !serves(m_cache[j], samples[j], m_targets[j]) && !may_defer(samples, j);
    }, 64);
    std::vector<std::size_t> jobs;
    for(std::size_t j = 0; j < m; ++j)
      if(needed[j]) jobs.push_back(j);
    m_prefetched.assign(m, 0);
    for(std::size_t j : jobs) m_prefetched[j] = 1;
    const std::vector<Extension> plans = plan_extensions(samples, jobs);
    std::atomic<std::size_t> next(0);
    std::exception_ptr failure;
    std::chrono::steady_clock::time_point concurrent_end = std::chrono::steady_clock::now();
    std::atomic<bool> work_failed(false);
    std::exception_ptr work_failure;
    auto work = [&](Xin_Wang_propagation& engine) {
      try {
        for(std::size_t k = next++; k < jobs.size(); k = next++) run_or_extend(samples, jobs[k], plans[k], engine);
      } catch(...) {   // (none may leave the OpenMP region)
        if(!work_failed.exchange(true)) work_failure = std::current_exception();
        next = jobs.size();
      }
    };
#ifdef CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_USE_OPENMP
#pragma omp parallel num_threads(m_threads)
    {
      const std::size_t t = std::size_t(omp_get_thread_num());
      if(t == 0) {
        try { concurrent(); } catch(...) { failure = std::current_exception(); next = jobs.size(); }
        concurrent_end = std::chrono::steady_clock::now();
      }
      work(*m_engines[t]);
    }
#else
    concurrent();
    concurrent_end = std::chrono::steady_clock::now();
    work(*m_engines[0]);
#endif
    if(failure) std::rethrow_exception(failure);
    if(work_failure) std::rethrow_exception(work_failure);
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - concurrent_end).count();
  }

  // moves the samples to their proposals; a proposal already held (by a sample that stays, or
  // by an earlier sample's move) is refused, so samples never merge; with independent moves a
  // sample moves only if no Delaunay neighbour with a larger gain (ties: smaller index) moves.
  // Returns the number of samples moved.
  std::size_t apply(std::vector<Index>& samples, const Step& step, bool independent_moves)
  {
    const std::size_t m = samples.size();
    std::vector<std::size_t> order;
    for(std::size_t i = 0; i < m; ++i) if(step.proposal[i] != samples[i]) order.push_back(i);
    if(independent_moves) {
      std::stable_sort(order.begin(), order.end(),
                       [&](std::size_t a, std::size_t b) { return step.gain[a] > step.gain[b]; });
      std::vector<char> moving(m, 0);
      std::vector<std::size_t> kept;
      for(std::size_t i : order) {
        bool free = true;
        for(std::size_t k = m_nbr_begin[i]; k < m_nbr_begin[i + 1] && free; ++k)
          if(moving[m_nbr[k]]) free = false;
        if(free) { moving[i] = 1; kept.push_back(i); }
      }
      std::sort(kept.begin(), kept.end());
      order.swap(kept);
    }
    for(Index v : samples) m_mark[v] = 1;
    std::size_t moved = 0;
    for(std::size_t i : order) {
      const Index to = step.proposal[i];
      if(m_mark[to]) continue;
      m_mark[to] = 1;   // the old vertex stays marked: nobody moves onto it in this step
      samples[i] = to;
      ++moved;
    }
    std::fill(m_mark.begin(), m_mark.end(), 0);
    return moved;
  }

  // The labelling of the current samples (each vertex's distance to, and index of, its nearest
  // sample), read from the bounded runs at hand instead of a multi-source propagation: the
  // nearest distance D(v) is the smallest d_j(v) over the runs that reached v.  That is exact
  // when no sample t whose run missed v is nearer; t's run reports every vertex nearer to t than
  // its settled radius r_t, so r_t >= D(v) rules t out.  Per component of the mesh, the runs
  // whose radius is under the largest D found there get a radius run to that D first (kept as
  // their runs: they settle all the shorter run did); D only decreases then, so every r_t bounds
  // every D(v) of its component and the labelling is exact.  Where two samples are exactly as
  // near, the label is one of them.  A sample alone on its component has no candidate run; it
  // gets one over its component (about what a propagation would cost there).  Vertices of a
  // component without samples keep +infinity and `no_label`, as after a propagation.  Returns
  // false, with `distance` and `label` left empty, when a vertex of a component with samples is
  // reached by no run, or when more than an eighth of the samples would need a radius run: the
  // caller then relabels by propagation.  Call after the runs for the current positions
  // (`prefetch()`).  (The two vectors are the work space: their memory is reused.)
  bool label_from_runs(const std::vector<Index>& samples, std::vector<double>& distance,
                       std::vector<std::size_t>& label, std::size_t no_label)
  {
    const std::size_t m = samples.size(), nv = m_rings.number_of_vertices();
    const double infinity = std::numeric_limits<double>::infinity();
    m_last_radius_runs = 0;
    if(m == 0 || m_cache.size() != m || m_targets.size() != m) { distance.clear(); label.clear(); return false; }
    // a sample without Delaunay neighbours is alone on its component: one run over it, kept for
    // the next steps while the sample stays
    std::vector<std::size_t> alone;
    for(std::size_t j = 0; j < m; ++j)
      if(m_cache[j].source != samples[j] && m_targets[j].empty()) alone.push_back(j);
    for_each_in_parallel(alone.size(), [&](std::size_t q, Xin_Wang_propagation& engine) {
      run_one(samples, alone[q], engine, infinity);
    });
    std::vector<double>& d = distance;
    std::vector<std::size_t>& l = label;
    d.assign(nv, infinity);
    l.assign(nv, no_label);
    auto decline = [&]() { d.clear(); l.clear(); return false; };
    // run j's distances to the vertices in [lo, hi) (its list is sorted by vertex)
    auto merge = [&](std::size_t j, Index lo, Index hi) {
      const auto& settled = m_cache[j].settled;
      auto e = std::lower_bound(settled.begin(), settled.end(), lo,
                                [](const std::pair<Index, double>& x, Index v) { return x.first < v; });
      for(; e != settled.end() && e->first < hi; ++e)
        if(e->second < d[e->first] || (e->second == d[e->first] && j < l[e->first])) { d[e->first] = e->second; l[e->first] = j; }
    };
    // by blocks of vertices over the threads (each block reads its part of every run: the
    // runs' lists are sorted by vertex); then the largest nearest distance of each component
    // with samples (a vertex of no face, even a sample's, is its own: its run reached it at
    // distance 0)
    std::vector<char> sampled(m_number_of_components, 0);
    for(Index s : samples)
      if(m_component[s] != gd_none) sampled[m_component[s]] = 1;
    const std::size_t blocks = 4 * m_threads;
    std::vector<std::vector<double> > block_largest(blocks, std::vector<double>(m_number_of_components, 0.));
    std::vector<char> unreached(blocks, 0);
    for_each_in_parallel(blocks, [&](std::size_t b, Xin_Wang_propagation&) {
      const Index lo = Index(nv * b / blocks), hi = Index(nv * (b + 1) / blocks);
      for(std::size_t j = 0; j < m; ++j)
        if(m_cache[j].source == samples[j]) merge(j, lo, hi);
      std::vector<double>& largest = block_largest[b];
      for(std::size_t v = lo; v < hi; ++v) {
        const std::size_t c = m_component[v];
        if(c == gd_none || !sampled[c]) continue;
        if(!(d[v] < infinity)) { unreached[b] = 1; return; }
        largest[c] = std::max(largest[c], d[v]);
      }
    });
    for(char u : unreached) if(u) return decline();
    std::vector<double> largest(m_number_of_components, 0.);
    for(const auto& bl : block_largest)
      for(std::size_t c = 0; c < m_number_of_components; ++c) largest[c] = std::max(largest[c], bl[c]);
    auto needed_radius = [&](std::size_t j) {
      const std::size_t c = m_component[samples[j]];
      return c == gd_none ? 0. : largest[c];
    };
    std::vector<std::size_t> short_runs;
    for(std::size_t j = 0; j < m; ++j)
      if(m_cache[j].source != samples[j] || !(m_cache[j].radius >= needed_radius(j))) short_runs.push_back(j);
    m_last_radius_runs = short_runs.size();
    if(8 * short_runs.size() > m) return decline();
    for_each_in_parallel(short_runs.size(), [&](std::size_t q, Xin_Wang_propagation& engine) {
      run_one(samples, short_runs[q], engine, needed_radius(short_runs[q]));
    });
    for(std::size_t j : short_runs) {
      if(!(m_cache[j].radius >= needed_radius(j))) return decline();
      merge(j, 0, Index(nv));
    }
    return true;
  }

  // The Delaunay neighbour pairs (a < b) of a labelling (per vertex of the rings, its sample's
  // index, or `no_label`): the labels at the two ends of a mesh edge, sorted, without repeats
  // (after the first, counted again only at the vertices whose label changed, see
  // Label_pair_counts).
  void pairs_from_labels(const std::vector<std::size_t>& label, std::size_t no_label,
                         std::vector<std::pair<std::size_t, std::size_t> >& pairs)
  {
    CGAL_precondition(label.size() == m_rings.number_of_vertices());
    m_pair_counts.update(label, no_label, m_rings.begin, m_rings.ring, pairs);
  }

  // the radius runs the last label_from_runs() did, or would have done when it declined for
  // having too many (0 when it declined before counting them)
  std::size_t radius_runs_of_last_labelling() const { return m_last_radius_runs; }

private:
  // f(k, engine) for k in [0, n), over the threads, one engine each (made here if need be)
  // (an exception in one of them, such as std::bad_alloc, is rethrown here after the others:
  // none may leave an OpenMP region)
  template <class F>
  void for_each_in_parallel(std::size_t n, F f, int chunk = 1)
  {
    const long long count = static_cast<long long>(n);
    prepare_engines();   // (a no-op once they exist, as they do in the nested case below)
#ifdef CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_USE_OPENMP
    // called inside a parallel region (prefetch()'s `concurrent()` on its first thread): on the
    // calling thread, with its own engine, which it is not using meanwhile
    if(omp_in_parallel()) {
      Xin_Wang_propagation& engine = *m_engines[std::size_t(omp_get_thread_num())];
      for(std::size_t k = 0; k < n; ++k) f(k, engine);
      return;
    }
#endif
    std::exception_ptr failure;
    std::atomic<bool> failed(false);
#ifdef CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_USE_OPENMP
#pragma omp parallel for schedule(dynamic, chunk) num_threads(m_threads)
#endif
    for(long long k = 0; k < count; ++k) {
      if(failed) continue;
      try {
#ifdef CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_USE_OPENMP
        f(std::size_t(k), *m_engines[std::size_t(omp_get_thread_num())]);
#else
        f(std::size_t(k), *m_engines[0]);
#endif
      } catch(...) {
        if(!failed.exchange(true)) failure = std::current_exception();
      }
    }
    if(failure) std::rethrow_exception(failure);
  }

  // standard deviation over mean (0 for fewer than two values; +infinity if one is unknown)
  static double relative_deviation(const std::vector<double>& values)
  {
    if(values.size() < 2) return 0.;
    double mean, var;
    mean_and_variance(values, mean, var);
    if(!std::isfinite(mean)) return std::numeric_limits<double>::infinity();
    return mean > 0 ? std::sqrt(var) / mean : 0.;
  }

  // a candidate's score: the variance of its distances plus pull (mean - target)^2
  static double score_of(const std::vector<double>& values, double target, double pull)
  {
    double mean, var;
    mean_and_variance(values, mean, var);
    return var + pull * (mean - target) * (mean - target);
  }

  // the mean and the population variance (two passes)
  static void mean_and_variance(const std::vector<double>& values, double& mean, double& var)
  {
    mean = 0;
    for(double v : values) mean += v;
    mean /= double(values.size());
    var = 0;
    for(double v : values) var += (v - mean) * (v - mean);
    var /= double(values.size());
  }

  struct Cached_run
  {
    Index source = null_index;
    std::vector<std::pair<Index, double> > settled;   // sorted by vertex
    double radius = 0;   // every vertex nearer than this to the source is in `settled`
  };

  void build_neighbours(std::size_t m, const std::vector<std::pair<std::size_t, std::size_t> >& pairs)
  {
    m_nbr_begin.assign(m + 1, 0);
    for(const auto& p : pairs) { ++m_nbr_begin[p.first + 1]; ++m_nbr_begin[p.second + 1]; }
    for(std::size_t i = 0; i < m; ++i) m_nbr_begin[i + 1] += m_nbr_begin[i];
    m_nbr.assign(m_nbr_begin.back(), 0);
    std::vector<std::size_t> fill(m_nbr_begin.begin(), m_nbr_begin.end() - 1);
    for(const auto& p : pairs) { m_nbr[fill[p.first]++] = p.second; m_nbr[fill[p.second]++] = p.first; }
    for(std::size_t i = 0; i < m; ++i) std::sort(m_nbr.begin() + m_nbr_begin[i], m_nbr.begin() + m_nbr_begin[i + 1]);
  }

  // may a sample at `from` move along the ring entry k (to ring[k])?
  bool allowed_step(Index from, std::size_t k) const
  {
    const Index to = m_rings.ring[k];
    if(m_rings.border_vertex[from]) return m_rings.border_edge[k] != 0;  // along its border loop
    return !m_rings.border_vertex[to];
  }

  void build_candidates(const std::vector<Index>& samples, int depth)
  {
    const std::size_t m = samples.size();
    for(Index v : samples) m_mark[v] = 2;   // held by a sample
    m_cand_begin.assign(m + 1, 0);
    m_cand.clear();
    std::vector<Index> frontier, next, seen;
    for(std::size_t i = 0; i < m; ++i) {
      const Index s = samples[i];
      m_cand.push_back(s);   // the current position first (ties keep it)
      frontier.assign(1, s);
      seen.clear();
      for(int d = 0; d < depth; ++d) {
        next.clear();
        for(Index v : frontier)
          for(std::size_t k = m_rings.begin[v]; k < m_rings.begin[v + 1]; ++k) {
            const Index w = m_rings.ring[k];
            if(m_mark[w] != 0 || !allowed_step(v, k)) continue;
            m_mark[w] = 1;
            seen.push_back(w);
            next.push_back(w);
          }
        frontier.swap(next);
      }
      std::sort(seen.begin(), seen.end());
      for(Index w : seen) { m_cand.push_back(w); m_mark[w] = 0; }
      m_cand_begin[i + 1] = m_cand.size();
    }
    for(Index v : samples) m_mark[v] = 0;
  }

  // targets of the run from sample j: the candidates of its neighbours
  void build_targets(std::size_t m)
  {
    m_targets.assign(m, std::vector<Index>());
    for_each_in_parallel(m, [&](std::size_t j, Xin_Wang_propagation&) {
      std::vector<Index>& t = m_targets[j];
      for(std::size_t k = m_nbr_begin[j]; k < m_nbr_begin[j + 1]; ++k) {
        const std::size_t i = m_nbr[k];
        t.insert(t.end(), m_cand.begin() + m_cand_begin[i], m_cand.begin() + m_cand_begin[i + 1]);
      }
      std::sort(t.begin(), t.end());
      t.erase(std::unique(t.begin(), t.end()), t.end());
    }, 64);
  }

  bool serves(const Cached_run& run, Index source, const std::vector<Index>& targets) const
  {
    if(run.source != source) return false;
    auto it = run.settled.begin();
    for(Index t : targets) {   // both sorted
      while(it != run.settled.end() && it->first < t) ++it;
      if(it == run.settled.end() || it->first != t) return false;
    }
    return true;
  }

  void prepare_runs(std::size_t m)
  {
    if(m_cache.size() != m) m_cache.assign(m, Cached_run());
    if(m_extended.size() != m) m_extended.assign(m, 0);
    prepare_engines();
  }

  // one engine per thread (for_each_in_parallel() hands them out)
  void prepare_engines()
  {
    while(m_engines.size() < m_threads) {
      m_engines.emplace_back(new Xin_Wang_propagation(m_mesh));
      // small runs stop at the first bucket past their targets: finer buckets overshoot less
      // (bunny00, 2000 samples: 0.80 -> 0.72 ms a run)
      m_engines.back()->set_bucket_width_factor(0.5);
    }
  }

  // the run from sample j to its targets, kept in j's cache entry; with a finite `radius`, the
  // run to that distance instead (for the labelling, label_from_runs())
  void run_one(const std::vector<Index>& samples, std::size_t j, Xin_Wang_propagation& engine,
               double radius = std::numeric_limits<double>::infinity())
  {
    engine.clear();
    engine.add_vertex_source(samples[j], 0);
    if(radius < std::numeric_limits<double>::infinity()) engine.set_max_distance(radius);
    else engine.set_target_vertices(m_targets[j]);
    engine.propagate();
    Cached_run& run = m_cache[j];
    run.source = samples[j];
    run.settled.clear();
    for(Index v : engine.touched_vertices()) {
      const double d = engine.distance(v);
      if(std::isfinite(d)) run.settled.emplace_back(v, d);
    }
    std::sort(run.settled.begin(), run.settled.end());
    run.settled.erase(std::unique(run.settled.begin(), run.settled.end()), run.settled.end());
    run.radius = engine.settled_radius();
  }

  // The runs the scores need: a run whose source moved, or that misses the vertex of one of its
  // neighbours (the current edge lengths), is done now; one that misses only some candidates of
  // its neighbours is deferred (m_deferred): a candidate it misses is at least the run's radius
  // away from its sample, which bounds that candidate's score from below, and the run is done
  // only if that bound does not rule the candidate out (score_candidates()).
  void run_all(const std::vector<Index>& samples, Step& step)
  {
    const std::size_t m = samples.size();
    prepare_runs(m);
    m_deferred.assign(m, 0);
    std::vector<char> ran(m, 0);
    for_each_in_parallel(m, [&](std::size_t j, Xin_Wang_propagation&) {
      if(m_targets[j].empty() || serves(m_cache[j], samples[j], m_targets[j])) return;
      if(may_defer(samples, j)) m_deferred[j] = 1;
      else ran[j] = 1;
    }, 64);
    std::vector<std::size_t> jobs;
    for(std::size_t j = 0; j < m; ++j)
      if(ran[j]) jobs.push_back(j);
    run_jobs(samples, jobs);
    // the runs done ahead (prefetch()) are runs, not reuses (and count twice if run again)
    const bool prefetched = m_prefetched.size() == m;
    for(std::size_t j = 0; j < m; ++j) {
      const bool ahead = prefetched && m_prefetched[j];
      step.runs += std::size_t(ran[j]) + std::size_t(ahead);
      if(!ran[j] && !ahead && !m_targets[j].empty() && !m_deferred[j]) ++step.reused;
    }
  }

  void run_jobs(const std::vector<Index>& samples, const std::vector<std::size_t>& jobs)
  {
    const std::vector<Extension> plans = plan_extensions(samples, jobs);
    for_each_in_parallel(jobs.size(), [&](std::size_t q, Xin_Wang_propagation& engine) {
      run_or_extend(samples, jobs[q], plans[q], engine);
    });
  }

  // what extend_run() needs: the targets a kept run misses and an upper bound of their distances
  // (+infinity: no extension)
  struct Extension
  {
    std::vector<Index> missing;
    double bound = std::numeric_limits<double>::infinity();
  };

  // The extensions of the jobs whose kept run has the right source, planned before any of the
  // jobs runs: a plan reads the kept runs of the sample's neighbours, which their own jobs
  // rewrite (and reading them while they do would also make the bound depend on timing).
  std::vector<Extension> plan_extensions(const std::vector<Index>& samples, const std::vector<std::size_t>& jobs)
  {
    std::vector<Extension> plans(jobs.size());
    if(m_rings.point.size() != 3 * m_rings.number_of_vertices()) return plans;
    for_each_in_parallel(jobs.size(), [&](std::size_t q, Xin_Wang_propagation&) {
      if(m_cache[jobs[q]].source == samples[jobs[q]]) plans[q] = plan_extension(jobs[q]);
    }, 8);
    return plans;
  }

  // the run sample j needs: extend_run() when planned, else run_one()
  void run_or_extend(const std::vector<Index>& samples, std::size_t j, const Extension& plan, Xin_Wang_propagation& engine)
  {
    m_extended[j] = 0;
    if(std::isfinite(plan.bound) && extend_run(j, plan, engine)) { m_extended[j] = 1; return; }
    run_one(samples, j, engine);
  }

  // the targets sample j's kept run misses, and an upper bound of their distances from j: through
  // a ring neighbour the kept run settled (upper_distance()), or for a target j's run did not come
  // near, through a vertex both j's and a neighbour's runs settled, then the neighbour's run
  Extension plan_extension(std::size_t j) const
  {
    Extension plan;
    double bound = 0;
    // (meeting[k]: an upper bound of the distance from j to its k-th neighbour, once needed)
    std::vector<double> meeting(m_nbr_begin[j + 1] - m_nbr_begin[j], -1.);
    for(Index t : m_targets[j]) {
      if(std::isfinite(lookup(j, t))) continue;
      plan.missing.push_back(t);
      double u = upper_distance(j, t);
      for(std::size_t k = m_nbr_begin[j]; k < m_nbr_begin[j + 1] && !std::isfinite(u); ++k) {
        const std::size_t i = m_nbr[k];
        const double to_t = lookup(i, t);
        if(!std::isfinite(to_t)) continue;
        double& meet = meeting[k - m_nbr_begin[j]];
        if(meet < 0) meet = meeting_distance(j, i);
        u = std::min(u, meet + to_t);
      }
      bound = std::max(bound, u);
    }
    plan.bound = bound;
    return plan;
  }

  // Sample j's kept run has the right source but misses some of its targets (a neighbour moved,
  // or is new): a run to those alone (`plan`, plan_extension()), bounded
  // (Xin_Wang_propagation::set_target_pruning()) by the straight-line distance to them and by
  // the plan's upper bound of their distances.  It explores about the thin region between j and
  // them instead of the disk around j.  Their exact distances join the kept run, whose radius
  // and other vertices stay as they were.  False (nothing changed) if a target was not reached
  // (not with a true bound).
  bool extend_run(std::size_t j, const Extension& plan, Xin_Wang_propagation& engine)
  {
    Cached_run& run = m_cache[j];
    const std::vector<Index>& missing = plan.missing;
    if(missing.empty()) return true;
    const double* p = m_rings.point.data();
    const std::function<double(Index)> to_missing = [&](Index v) {
      double least = std::numeric_limits<double>::infinity();
      for(Index t : missing) {
        const double dx = p[3 * v] - p[3 * t], dy = p[3 * v + 1] - p[3 * t + 1], dz = p[3 * v + 2] - p[3 * t + 2];
        least = std::min(least, dx * dx + dy * dy + dz * dz);
      }
      return std::sqrt(least);
    };
    engine.clear();
    engine.add_vertex_source(run.source, 0);
    engine.set_target_vertices(missing);
    // (the bound with room for rounding: pruning less is always exact)
    engine.set_target_pruning(&to_missing, plan.bound * (1 + 1e-9) + 1e-12 * m_mesh.mean_edge_length());
    engine.propagate();
    std::vector<std::pair<Index, double> > found;
    for(Index t : missing) {
      const double d = engine.distance(t);
      if(!std::isfinite(d)) return false;
      found.emplace_back(t, d);
    }
    const std::size_t old_size = run.settled.size();
    run.settled.insert(run.settled.end(), found.begin(), found.end());
    std::inplace_merge(run.settled.begin(), run.settled.begin() + std::ptrdiff_t(old_size), run.settled.end());
    return true;
  }

  // an upper bound of the distance between the vertices of samples j and i: the shortest
  // d_j(w) + d_i(w) over the vertices w both runs settled (+infinity if none)
  double meeting_distance(std::size_t j, std::size_t i) const
  {
    const auto& a = m_cache[j].settled;
    const auto& b = m_cache[i].settled;
    double u = std::numeric_limits<double>::infinity();
    for(auto p = a.begin(), q = b.begin(); p != a.end() && q != b.end(); ) {   // both sorted
      if(p->first < q->first) ++p;
      else if(q->first < p->first) ++q;
      else { u = std::min(u, p->second + q->second); ++p; ++q; }
    }
    return u;
  }

  // an upper bound of the distance from sample j's vertex to v: through a ring neighbour of v
  // that j's run settled (+infinity if none)
  double upper_distance(std::size_t j, Index v) const
  {
    double u = std::numeric_limits<double>::infinity();
    for(std::size_t k = m_rings.begin[v]; k < m_rings.begin[v + 1]; ++k)
      u = std::min(u, lookup(j, m_rings.ring[k]) + m_rings.length[k]);
    return u;
  }

  // may the run of sample j wait (see run_all())?  Its source has not moved and it settled the
  // vertices of all of j's neighbours.
  bool may_defer(const std::vector<Index>& samples, std::size_t j) const
  {
    if(m_cache[j].source != samples[j]) return false;
    for(std::size_t k = m_nbr_begin[j]; k < m_nbr_begin[j + 1]; ++k)
      if(!std::isfinite(lookup(j, samples[m_nbr[k]]))) return false;
    return true;
  }

public:
  // The least score (variance plus pull (mean - target)^2, pull >= 0) of the values `known`
  // and u more values, each at least r, less an absolute margin of 1e-12 mean^2 for rounding:
  // a lower bound of the score of every such completion.  The score is convex and symmetric in
  // the u values, so it is least where they are equal: at (S (1 - pull) + pull n T) /
  // (n - u (1 - pull)), S the sum of the known values and n their number plus u, clamped to
  // >= r; with u = n and pull = 0 every common value scores 0, and r is taken.
  static double least_score(std::vector<double> known, std::size_t u, double r, double target, double pull)
  {
    double sum = 0;
    for(double v : known) sum += v;
    const double n = double(known.size() + u), den = n - double(u) * (1 - pull);
    const double x = den > 0 ? std::max(r, (sum * (1 - pull) + pull * n * target) / den) : r;
    known.insert(known.end(), u, x);
    const double mean = std::accumulate(known.begin(), known.end(), 0.) / n;
    return score_of(known, target, pull) - 1e-12 * mean * mean;
  }

private:
  // Scores the candidates of sample i and writes its proposal and gain, or, when a candidate
  // misses a distance from a deferred run and could still win, lists those runs in `wanted`
  // (and writes nothing).  A missing distance x_k from neighbour k's run is at least that run's
  // radius r_k, hence at least r = min r_k, and least_score() bounds the candidate's score.  A
  // candidate whose bound exceeds the best exact score cannot win nor tie, so the decision is
  // the one all exact scores would give.
  void score_candidates(std::size_t i, const std::vector<Index>& samples, double target,
                        const Evolution_rule& rule, Step& step, std::vector<std::size_t>& wanted) const
  {
    const double infinity = std::numeric_limits<double>::infinity();
    std::vector<double> values;
    std::vector<std::pair<double, std::size_t> > open;   // (bound, first entry in `missing`)
    std::vector<std::size_t> missing;
    double best = infinity, current = best;
    Index best_c = samples[i];
    const std::size_t n = m_nbr_begin[i + 1] - m_nbr_begin[i];
    for(std::size_t q = m_cand_begin[i]; q < m_cand_begin[i + 1]; ++q) {
      const Index c = m_cand[q];
      values.clear();
      bool complete = true;
      const std::size_t first_missing = missing.size();
      double radius = infinity;
      for(std::size_t k = m_nbr_begin[i]; k < m_nbr_begin[i + 1]; ++k) {
        const std::size_t j = m_nbr[k];
        const double d = lookup(j, c);
        if(std::isfinite(d)) { values.push_back(d); continue; }
        if(!m_deferred[j]) { complete = false; break; }
        missing.push_back(j);
        radius = std::min(radius, m_cache[j].radius);
      }
      if(!complete || n < 2) { missing.resize(first_missing); continue; }
      if(missing.size() == first_missing) {
        const double score = score_of(values, target, rule.length_pull);
        if(c == samples[i]) current = score;
        // strict improvement: ties keep the earlier candidate (the sample's own vertex first)
        if(score < best) { best = score; best_c = c; }
        continue;
      }
      open.emplace_back(least_score(values, missing.size() - first_missing, radius, target, rule.length_pull),
                        first_missing);
    }
    for(std::size_t o = 0; o < open.size(); ++o) {
      // (least_score() is already lowered by an absolute margin; this is the relative one:
      // rounding must not rule a candidate out)
      if(open[o].first > best * (1 + 1e-9)) continue;
      const std::size_t end = o + 1 < open.size() ? open[o + 1].second : missing.size();
      for(std::size_t e = open[o].second; e < end; ++e) wanted.push_back(missing[e]);
    }
    if(!wanted.empty()) return;
    if(best_c != samples[i] && best < current * (1 - 1e-12)) {
      step.proposal[i] = best_c;
      step.gain[i] = current - best;
    }
  }

  // exact distance from sample j's vertex to v (+infinity if j's run did not settle v)
  double lookup(std::size_t j, Index v) const
  {
    // a binary search whose halving is a selection, not a branch (std::lower_bound's
    // branch mispredicted every other step; the vertices of a run are distinct and sorted)
    const auto& s = m_cache[j].settled;
    std::size_t n = s.size();
    if(n == 0) return std::numeric_limits<double>::infinity();
    const std::pair<Index, double>* base = s.data();
    while(n > 1) {
      const std::size_t half = n / 2;
      base = base[half].first <= v ? base + half : base;
      n -= half;
    }
    return base->first == v ? base->second : std::numeric_limits<double>::infinity();
  }

  const Intrinsic_mesh& m_mesh;
  const Vertex_rings& m_rings;
  unsigned m_threads;
  std::vector<char> m_mark;
  std::vector<std::size_t> m_nbr_begin, m_nbr;
  std::vector<std::size_t> m_cand_begin;
  std::vector<Index> m_cand;
  std::vector<std::vector<Index> > m_targets;
  std::vector<Cached_run> m_cache;
  std::vector<std::unique_ptr<Xin_Wang_propagation> > m_engines;
  std::vector<char> m_prefetched;   // per sample: run by prefetch() since the last evaluate()
  std::vector<char> m_deferred;     // per sample: its run misses candidates it may not need (run_all())
  std::vector<char> m_extended;     // per sample: its last run was extend_run()
  std::size_t m_last_radius_runs = 0;
  Label_pair_counts m_pair_counts;  // the Delaunay pairs of the last labelling (pairs_from_labels())
  const std::vector<std::size_t>& m_component;   // per vertex (gd_none: in no face)
  std::size_t m_number_of_components;
};

} // namespace internal
} // namespace Surface_mesh_geodesic_Delaunay
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_INTERNAL_SAMPLE_EVOLUTION_H
