// Copyright (c) 2026 The Surface_mesh_geodesic_Delaunay project contributors.
// All rights reserved.
//
// This file is part of Surface_mesh_geodesic_Delaunay, a CGAL-style third-party package
// built on CGAL; it is not part of CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : Surface_mesh_geodesic_Delaunay developers

#ifndef SMGD_BENCHMARK_HARNESS_H
#define SMGD_BENCHMARK_HARNESS_H

// A small harness to run our code and a reference on the same input in one process.
//
//   smgd_bench::Measurement m = smgd_bench::measure([&] { ... }, repeats);
//   smgd_bench::Comparison_table table("vertex angle sums", {"V"});   // extra columns
//   table.add_row("bunny00", {"34835"}, ours, reference);
//   table.add_skipped("dragon", "mesh not found");
//   table.print(std::cout);
//
// Time: wall-clock (std::chrono::steady_clock) of each of `repeats` runs; the median is
// reported (min and max are kept too).
//
// Memory: the peak resident set size (RSS) *added* by a run, in bytes: before each run the
// harness returns freed heap memory to the system (malloc_trim), reads VmRSS from
// /proc/self/status, resets the kernel's high-water mark by writing "5" to
// /proc/self/clear_refs (Linux >= 4.0), runs, then reads VmHWM; the run's peak is
// VmHWM - VmRSS(before), maximised over the repeats.  So it counts every allocation of the run
// (heap, mmap, libraries, OpenMP stacks) that was resident at the peak, and not the memory held
// before the run (the input mesh).  Where clear_refs cannot be written, the high-water mark
// cannot be reset and the value is that of the whole process so far (`peak_is_per_run` false,
// printed with a '*').

#include <malloc.h>

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace smgd_bench {

struct Measurement
{
  std::size_t repeats = 0;
  double median_seconds = 0.;
  double min_seconds = 0.;
  double max_seconds = 0.;
  std::int64_t peak_bytes = -1;   ///< peak RSS added by a run; -1 if unknown
  bool peak_is_per_run = true;    ///< false if the high-water mark could not be reset
};

namespace detail {

// a field of /proc/self/status in bytes ("VmRSS", "VmHWM"), or -1
inline std::int64_t proc_status_bytes(const std::string& field)
{
  std::ifstream status("/proc/self/status");
  std::string line;
  while(std::getline(status, line))
    if(line.compare(0, field.size() + 1, field + ":") == 0)
    {
      std::istringstream value(line.substr(field.size() + 1));
      std::int64_t kilobytes = -1;
      value >> kilobytes;
      return kilobytes < 0 ? -1 : kilobytes * 1024;
    }
  return -1;
}

inline bool reset_peak_rss()
{
  std::ofstream clear_refs("/proc/self/clear_refs");
  if(!clear_refs)
    return false;
  clear_refs << "5";
  clear_refs.flush();
  return bool(clear_refs);
}

} // namespace detail

/// keeps the compiler from optimising away a result that is otherwise unused
template <typename T>
inline void do_not_optimize(const T& value)
{
  asm volatile("" : : "g"(&value) : "memory");
}

/// the number of repeats: the environment variable SMGD_BENCHMARK_REPEATS, else `fallback`
inline std::size_t repeats_from_environment(std::size_t fallback)
{
  if(const char* value = std::getenv("SMGD_BENCHMARK_REPEATS"))
  {
    const long n = std::atol(value);
    if(n > 0)
      return std::size_t(n);
  }
  return fallback;
}

namespace detail {

// one timed run of `run()` whose time is appended to `seconds` and whose peak memory is
// folded into `m` (see the top of this file)
template <typename Run>
void measure_once(Run&& run, Measurement& m, std::vector<double>& seconds)
{
  ::malloc_trim(0);
  const std::int64_t before = proc_status_bytes("VmRSS");
  m.peak_is_per_run = reset_peak_rss() && m.peak_is_per_run;

  const auto start = std::chrono::steady_clock::now();
  run();
  const auto stop = std::chrono::steady_clock::now();

  const std::int64_t high_water_mark = proc_status_bytes("VmHWM");
  seconds.push_back(std::chrono::duration<double>(stop - start).count());
  if(before >= 0 && high_water_mark >= 0)
    m.peak_bytes = std::max(m.peak_bytes, std::max<std::int64_t>(high_water_mark - before, 0));
}

inline double median_of(std::vector<double> values)
{
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return (n % 2 == 1) ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

inline void summarise(Measurement& m, const std::vector<double>& seconds)
{
  m.median_seconds = median_of(seconds);
  m.min_seconds = *std::min_element(seconds.begin(), seconds.end());
  m.max_seconds = *std::max_element(seconds.begin(), seconds.end());
}

} // namespace detail

/// runs `run()` `repeats` times (at least once) and measures it (see the top of this file)
template <typename Run>
Measurement measure(Run&& run, std::size_t repeats)
{
  Measurement m;
  m.repeats = std::max<std::size_t>(repeats, 1);
  std::vector<double> seconds;
  for(std::size_t i = 0; i < m.repeats; ++i)
    detail::measure_once(run, m, seconds);
  detail::summarise(m, seconds);
  return m;
}

/// Two codes measured in turns: ours, reference, ours, reference, ... `repeats` times each.
/// On a machine whose speed drifts by tens of percent within minutes (ours does), two medians
/// taken one after the other compare two different machines; in turns, every pair of runs
/// shares the same minute.  `median_pair_ratio` is the median over the pairs of
/// ours / reference.
struct Interleaved_measurement
{
  Measurement ours, reference;
  double median_pair_ratio = -1.;
};

template <typename Ours, typename Reference>
Interleaved_measurement measure_interleaved(Ours&& ours, Reference&& reference, std::size_t repeats)
{
  Interleaved_measurement r;
  r.ours.repeats = r.reference.repeats = std::max<std::size_t>(repeats, 1);
  std::vector<double> ours_seconds, reference_seconds, ratios;
  for(std::size_t i = 0; i < r.ours.repeats; ++i)
  {
    detail::measure_once(ours, r.ours, ours_seconds);
    detail::measure_once(reference, r.reference, reference_seconds);
    if(reference_seconds.back() > 0.)
      ratios.push_back(ours_seconds.back() / reference_seconds.back());
  }
  detail::summarise(r.ours, ours_seconds);
  detail::summarise(r.reference, reference_seconds);
  if(!ratios.empty())
    r.median_pair_ratio = detail::median_of(ratios);
  return r;
}

/// "12.3 ms", "4.56 s"
inline std::string format_seconds(double s)
{
  if(s < 0)
    return "n/a";  // not measured
  std::ostringstream out;
  out << std::fixed;
  if(s < 1e-3)
    out << std::setprecision(1) << s * 1e6 << " us";
  else if(s < 1.)
    out << std::setprecision(2) << s * 1e3 << " ms";
  else
    out << std::setprecision(3) << s << " s";
  return out.str();
}

/// "12.3 MB" (10^6 bytes), "456.0 kB" below 1 MB, "n/a" when unknown; a trailing '*' marks a
/// value that is not per run (see `Measurement::peak_is_per_run`)
inline std::string format_bytes(std::int64_t bytes, bool per_run = true)
{
  if(bytes < 0)
    return "n/a";
  std::ostringstream out;
  out << std::fixed << std::setprecision(1);
  if(bytes < 1000000)
    out << double(bytes) / 1e3 << " kB";
  else
    out << double(bytes) / 1e6 << " MB";
  out << (per_run ? "" : "*");
  return out.str();
}

/// ours / reference, "2.50x"; "-" when the reference is 0 or unknown
inline std::string format_ratio(double ours, double reference)
{
  if(!(reference > 0.) || ours < 0.)
    return "-";
  std::ostringstream out;
  out << std::fixed << std::setprecision(2) << ours / reference << "x";
  return out.str();
}

/// A plain text table with aligned columns.
class Table
{
public:
  explicit Table(std::vector<std::string> header) : m_header(std::move(header)) {}

  void add_row(std::vector<std::string> cells)
  {
    cells.resize(m_header.size());
    m_rows.push_back(std::move(cells));
  }

  /// a row that only shows a message (e.g. why a benchmark was skipped)
  void add_note(const std::string& label, const std::string& note) { m_notes.push_back({m_rows.size(), label + ": " + note}); }

  void print(std::ostream& out) const
  {
    std::vector<std::size_t> width(m_header.size(), 0);
    for(std::size_t c = 0; c < m_header.size(); ++c)
    {
      width[c] = m_header[c].size();
      for(const auto& row : m_rows)
        width[c] = std::max(width[c], row[c].size());
    }
    auto print_row = [&](const std::vector<std::string>& row) {
      for(std::size_t c = 0; c < row.size(); ++c)
      {
        out << (c == 0 ? "" : "  ");
        if(c == 0)
          out << std::left << std::setw(int(width[c])) << row[c];
        else
          out << std::right << std::setw(int(width[c])) << row[c];
      }
      out << std::left << "\n";
    };
    std::size_t total = 0;
    for(std::size_t w : width)
      total += w + 2;
    print_row(m_header);
    out << std::string(total > 2 ? total - 2 : 0, '-') << "\n";
    std::size_t note = 0;
    for(std::size_t r = 0; r <= m_rows.size(); ++r)
    {
      for(; note < m_notes.size() && m_notes[note].first == r; ++note)
        out << "  (" << m_notes[note].second << ")\n";
      if(r < m_rows.size())
        print_row(m_rows[r]);
    }
  }

private:
  std::vector<std::string> m_header;
  std::vector<std::vector<std::string> > m_rows;
  std::vector<std::pair<std::size_t, std::string> > m_notes;
};

/// A table comparing our code with a reference, row by row: the caller's leading columns, then
/// median time of ours, of the reference and their ratio, then the same for the peak memory.
/// Ratios are ours / reference: below 1 means ours is faster or smaller.
class Comparison_table
{
public:
  Comparison_table(std::string title, std::vector<std::string> leading_columns,
                   std::string ours = "ours", std::string reference = "reference")
    : m_title(std::move(title)), m_table(header(leading_columns, ours, reference)),
      m_leading(leading_columns.size())
  {}

  /// `leading` has the values of the leading columns after the label
  void add_row(const std::string& label, std::vector<std::string> leading,
               const Measurement& ours, const Measurement& reference)
  {
    std::vector<std::string> cells;
    cells.push_back(label);
    leading.resize(m_leading);
    cells.insert(cells.end(), leading.begin(), leading.end());
    cells.push_back(format_seconds(ours.median_seconds));
    cells.push_back(format_seconds(reference.median_seconds));
    cells.push_back(format_ratio(ours.median_seconds, reference.median_seconds));
    cells.push_back(format_bytes(ours.peak_bytes, ours.peak_is_per_run));
    cells.push_back(format_bytes(reference.peak_bytes, reference.peak_is_per_run));
    cells.push_back(format_ratio(double(ours.peak_bytes), double(reference.peak_bytes)));
    m_repeats = std::max(m_repeats, std::max(ours.repeats, reference.repeats));
    m_table.add_row(std::move(cells));
  }

  /// a row that was not measured, with the reason (e.g. a missing mesh)
  void add_skipped(const std::string& label, const std::string& reason)
  {
    m_table.add_note(label, "skipped: " + reason);
  }

  void print(std::ostream& out) const
  {
    out << "\n== " << m_title << " ==  (median of " << m_repeats
        << " runs; memory = peak RSS added by a run; ratio = ours / reference)\n";
    m_table.print(out);
  }

private:
  static std::vector<std::string> header(const std::vector<std::string>& leading,
                                         const std::string& ours, const std::string& reference)
  {
    std::vector<std::string> h{"input"};
    h.insert(h.end(), leading.begin(), leading.end());
    for(const char* what : {"time", "memory"})
    {
      h.push_back(what + std::string(" ") + ours);
      h.push_back(what + std::string(" ") + reference);
      h.push_back("ratio");
    }
    return h;
  }

  std::string m_title;
  Table m_table;
  std::size_t m_leading;
  std::size_t m_repeats = 0;
};

} // namespace smgd_bench

#endif // SMGD_BENCHMARK_HARNESS_H
