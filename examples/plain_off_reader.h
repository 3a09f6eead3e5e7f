// Copyright (c) 2026 The Surface_mesh_geodesic_Delaunay project contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A fast path for the commonest input of the command-line programs: a text OFF file in its
// plainest form.  CGAL 5.5's reader parses numbers through iostreams, 2-3 s of a 711K-vertex
// file; this reads the same file in a fraction of that.  It accepts only what it is sure to
// read as CGAL does and returns false on anything else (comments, colours, normals, other
// keywords, a count that does not match, an index out of range, a number in another form),
// so that the caller reads the file with CGAL instead.  Not part of the package's API.

#ifndef SMGD_EXAMPLES_PLAIN_OFF_READER_H
#define SMGD_EXAMPLES_PLAIN_OFF_READER_H

#include <charconv>
#include <cstddef>
#include <cstring>
#include <fstream>
#include <string>
#include <system_error>
#include <vector>

namespace smgd_cli {

namespace plain_off_detail {

// The lines of a text, `\n` or `\r\n` ended, blank lines skipped; each split into tokens at
// spaces and tabs.
class Line_reader
{
  const char* m_at;
  const char* m_end;

public:
  Line_reader(const char* begin, const char* end) : m_at(begin), m_end(end) {}

  // the next non-blank line's tokens as [begin, end) pairs, at most `max` of them (one more
  // is reported as max + 1: the caller only needs to know that there are too many); false at
  // the end of the text
  bool next(std::size_t max, const char** begin, const char** end, std::size_t& count)
  {
    for(;;) {
      if(m_at >= m_end) return false;
      const char* line_end = static_cast<const char*>(std::memchr(m_at, '\n', std::size_t(m_end - m_at)));
      if(line_end == nullptr) line_end = m_end;
      const char* p = m_at;
      m_at = line_end < m_end ? line_end + 1 : m_end;
      const char* stop = line_end;
      if(stop > p && stop[-1] == '\r') --stop;
      count = 0;
      while(p < stop) {
        while(p < stop && (*p == ' ' || *p == '\t')) ++p;
        if(p == stop) break;
        const char* t = p;
        while(p < stop && *p != ' ' && *p != '\t') ++p;
        if(count == max) { ++count; break; }
        begin[count] = t;
        end[count] = p;
        ++count;
      }
      if(count > 0) return true;
    }
  }
};

template <class T>
bool whole_token(const char* begin, const char* end, T& value)
{
  const std::from_chars_result r = std::from_chars(begin, end, value);
  return r.ec == std::errc() && r.ptr == end;
}

// a decimal number as iostreams read it: digits, an optional fraction and exponent, an
// optional leading minus (from_chars takes no '+', hexadecimal or "inf": those fall back)
inline bool decimal_token(const char* begin, const char* end, double& value)
{
  for(const char* p = begin; p < end; ++p) {
    const char c = *p;
    if(!((c >= '0' && c <= '9') || c == '.' || c == '-' || c == '+' || c == 'e' || c == 'E')) return false;
  }
  return whole_token(begin, end, value);
}

} // namespace plain_off_detail

/// Reads `path` if it is a text OFF file whose first line is `OFF` alone, then a line of
/// three counts (vertices, faces, edges), one line of three coordinates per vertex,
/// one line `n i_1 ... i_n` (n >= 3, every index a vertex) per face and nothing after; no
/// comments.  On any other file returns false, with `points` and `polygons` cleared.
template <class Point>
bool read_plain_text_off(const std::string& path, std::vector<Point>& points,
                         std::vector<std::vector<std::size_t> >& polygons)
{
  namespace D = plain_off_detail;
  points.clear();
  polygons.clear();
  auto give_up = [&]() { points.clear(); polygons.clear(); return false; };
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if(!in) return false;
  const std::streamoff size = in.tellg();
  if(size <= 0) return false;
  std::string text(std::size_t(size), '\0');
  in.seekg(0);
  if(!in.read(&text[0], size)) return false;
  if(text.find('#') != std::string::npos) return false;   // comments: CGAL's reader knows their rules
  D::Line_reader lines(text.data(), text.data() + text.size());
  const std::size_t max_tokens = 16;
  const char* b[max_tokens];
  const char* e[max_tokens];
  std::size_t n = 0;
  if(!lines.next(max_tokens, b, e, n) || n != 1 || std::string(b[0], e[0]) != "OFF") return false;
  // three counts, each an int: CGAL reads three ints whatever the line holds (with two, the
  // third is taken from the first vertex line) and fails on a count beyond an int
  unsigned long long nv = 0, nf = 0, ne = 0;
  if(!lines.next(max_tokens, b, e, n) || n != 3) return false;
  if(!D::whole_token(b[0], e[0], nv) || !D::whole_token(b[1], e[1], nf) || !D::whole_token(b[2], e[2], ne))
    return false;
  const unsigned long long int_max = 2147483647ull;
  if(nv > int_max || nf > int_max || ne > int_max) return false;
  if(nv == 0 || nf == 0) return false;   // (CGAL's reader then decides what to report)
  // every vertex and face needs a line of at least 6 and 8 bytes: counts beyond that are not
  // allocated for (a forged header must not ask for gigabytes)
  if(nv > text.size() / 6 || nf > text.size() / 8) return false;
  points.reserve(std::size_t(nv));
  for(unsigned long long i = 0; i < nv; ++i) {
    double x, y, z;
    if(!lines.next(max_tokens, b, e, n) || n != 3) return give_up();
    if(!D::decimal_token(b[0], e[0], x) || !D::decimal_token(b[1], e[1], y) || !D::decimal_token(b[2], e[2], z))
      return give_up();
    points.emplace_back(x, y, z);
  }
  polygons.resize(std::size_t(nf));
  for(unsigned long long j = 0; j < nf; ++j) {
    unsigned long long size = 0;
    // (n == max_tokens + 1: too many tokens to hold, a polygon of 16 or more: CGAL reads it)
    if(!lines.next(max_tokens, b, e, n) || n < 4 || n > max_tokens || !D::whole_token(b[0], e[0], size) || size != n - 1)
      return give_up();
    std::vector<std::size_t>& polygon = polygons[std::size_t(j)];
    polygon.resize(std::size_t(size));
    for(std::size_t k = 0; k < std::size_t(size); ++k) {
      unsigned long long index = 0;
      if(!D::whole_token(b[k + 1], e[k + 1], index) || index >= nv) return give_up();
      polygon[k] = std::size_t(index);
    }
  }
  if(lines.next(max_tokens, b, e, n)) return give_up();   // something after the faces
  return true;
}

} // namespace smgd_cli

#endif // SMGD_EXAMPLES_PLAIN_OFF_READER_H
