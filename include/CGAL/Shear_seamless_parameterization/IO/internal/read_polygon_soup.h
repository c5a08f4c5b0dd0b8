// Copyright (c) 2026 The Shear_seamless_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Shear_seamless_parameterization team

#ifndef CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_IO_INTERNAL_READ_POLYGON_SOUP_H
#define CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_IO_INTERNAL_READ_POLYGON_SOUP_H

// Bounded readers for OFF (ASCII and binary), OBJ, PLY (ASCII, binary little and big endian)
// and STL (ASCII and binary) into a polygon soup. Nothing here trusts a count written in a
// file: every count is checked against the bytes that are left before anything is reserved
// (a vertex needs at least 6 bytes of text, a face at least 8; binary sizes are exact), every
// index is checked, no exception leaves, and an error names the file, the line (or byte
// offset) and what was expected.

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>

#include <sys/stat.h>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>
#include <unordered_map>
#include <vector>

namespace CGAL {
namespace Shear_seamless_parameterization {
namespace internal {

struct Polygon_soup
{
  std::string format;                                   // "OFF", "OBJ", "PLY (binary big-endian)", ...
  std::vector<std::array<double, 3>> points;            // input vertices, in input order
  std::vector<std::vector<std::size_t>> polygons;       // input faces, 0-based vertex indices
  std::vector<std::size_t> polygon_lines;               // line of each face in the file (0 if unknown)
  std::vector<std::vector<std::size_t>> polylines;      // OBJ `l` records
  std::vector<std::size_t> polyline_lines;
  std::vector<std::string> notes;                       // what was read but not kept
  // OBJ texture coordinates: the `vt` records (NaN where unreadable), their lines, and per
  // polygon corner the 0-based vt index or `no_texture` (`polygon_texture` is empty for other
  // formats). Problems with them are only errors when the caller keeps them: the first one is
  // described in `texture_error` ("line 12: ...").
  static constexpr std::size_t no_texture = std::size_t(-1);
  std::vector<std::array<double, 2>> texture_coordinates;
  std::vector<std::size_t> texture_lines;
  std::vector<std::vector<std::size_t>> polygon_texture;
  std::string texture_error;
  std::size_t normals = 0;                              // OBJ `vn` records (ignored)
  std::size_t parameter_vertices = 0;                   // OBJ `vp` records (ignored)
};

// ---------------------------------------------------------------------------------------------
// helpers

inline std::string soup_quote(std::string_view s)
{
  std::string r;
  for(char c : s.substr(0, 40))
    r += (static_cast<unsigned char>(c) >= 32 && static_cast<unsigned char>(c) < 127) ? c : '?';
  if(s.size() > 40) r += "...";
  return "'" + r + "'";
}

inline std::string soup_bytes(unsigned long long n)
{
  std::ostringstream o;
  o << n << " byte" << (n == 1 ? "" : "s");
  return o.str();
}

inline bool soup_parse_double(std::string_view t, double& x)
{
  if(!t.empty() && t.front() == '+') t.remove_prefix(1);
  if(t.empty()) return false;
  const auto r = std::from_chars(t.data(), t.data() + t.size(), x);
  return r.ec == std::errc() && r.ptr == t.data() + t.size();
}

inline bool soup_parse_integer(std::string_view t, long long& x)
{
  if(!t.empty() && t.front() == '+') t.remove_prefix(1);
  if(t.empty()) return false;
  const auto r = std::from_chars(t.data(), t.data() + t.size(), x);
  return r.ec == std::errc() && r.ptr == t.data() + t.size();
}

inline bool soup_iequals(std::string_view a, std::string_view b)
{
  if(a.size() != b.size()) return false;
  for(std::size_t i = 0; i < a.size(); ++i)
    if(std::tolower(static_cast<unsigned char>(a[i])) != std::tolower(static_cast<unsigned char>(b[i]))) return false;
  return true;
}

// Whitespace-separated tokens of a text, with the line number of the current position; '#'
// starts a comment to the end of the line when `comments` is set.
class Text_cursor
{
public:
  Text_cursor(const char* begin, const char* end, bool comments) : m_p(begin), m_end(end), m_comments(comments) {}

  // skips white space (and comments) and returns the next token, empty at the end
  std::string_view next()
  {
    skip_space();
    const char* start = m_p;
    while(m_p != m_end && !is_space(*m_p) && !(m_comments && *m_p == '#')) ++m_p;
    return std::string_view(start, std::size_t(m_p - start));
  }
  // the next token if it is on the current line, otherwise empty (nothing consumed)
  std::string_view next_on_line()
  {
    while(m_p != m_end && is_space(*m_p) && *m_p != '\n') ++m_p;
    if(m_p == m_end || *m_p == '\n' || (m_comments && *m_p == '#')) return std::string_view();
    return next();
  }
  // moves past the end of the current line
  void skip_line()
  {
    while(m_p != m_end && *m_p != '\n') ++m_p;
    if(m_p != m_end)
    {
      ++m_p;
      ++m_line;
    }
  }
  void skip_space()
  {
    while(m_p != m_end)
    {
      if(*m_p == '\n')
      {
        ++m_line;
        ++m_p;
      }
      else if(is_space(*m_p))
        ++m_p;
      else if(m_comments && *m_p == '#')
      {
        while(m_p != m_end && *m_p != '\n') ++m_p;
      }
      else
        break;
    }
  }
  bool at_end()
  {
    skip_space();
    return m_p == m_end;
  }
  std::size_t line() const { return m_line; }
  const char* position() const { return m_p; }
  std::size_t remaining() const { return std::size_t(m_end - m_p); }
  void restore(const char* p, std::size_t line)
  {
    m_p = p;
    m_line = line;
  }

private:
  static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v'; }
  const char* m_p;
  const char* m_end;
  bool m_comments;
  std::size_t m_line = 1;
};

// Binary values at a byte offset, either endianness.
class Binary_cursor
{
public:
  Binary_cursor(const char* begin, const char* end, bool big_endian)
    : m_p(begin), m_begin(begin), m_end(end), m_swap(big_endian != host_is_big_endian()) {}

  static bool host_is_big_endian()
  {
    const std::uint16_t one = 1;
    unsigned char c;
    std::memcpy(&c, &one, 1);
    return c == 0;
  }
  std::size_t remaining() const { return std::size_t(m_end - m_p); }
  std::size_t offset() const { return std::size_t(m_p - m_begin); }
  bool skip(std::size_t n)
  {
    if(remaining() < n) return false;
    m_p += n;
    return true;
  }
  template <class T>
  bool read(T& x)
  {
    if(remaining() < sizeof(T)) return false;
    unsigned char b[sizeof(T)];
    std::memcpy(b, m_p, sizeof(T));
    if(m_swap) std::reverse(b, b + sizeof(T));
    std::memcpy(&x, b, sizeof(T));
    m_p += sizeof(T);
    return true;
  }

private:
  const char* m_p;
  const char* m_begin;
  const char* m_end;
  bool m_swap;
};

// Welds identical points (STL stores every triangle with its own three points).
class Point_welder
{
public:
  explicit Point_welder(std::vector<std::array<double, 3>>& points) : m_points(points) {}
  std::size_t index(std::array<double, 3> p)
  {
    for(double& x : p)
      if(x == 0.) x = 0.;  // -0 and +0 are one point
    const auto it = m_map.emplace(p, m_points.size());
    if(it.second) m_points.push_back(p);
    return it.first->second;
  }

private:
  struct Hash
  {
    std::size_t operator()(const std::array<double, 3>& p) const
    {
      std::uint64_t h = 1469598103934665603ull;
      for(double x : p)
      {
        std::uint64_t b;
        std::memcpy(&b, &x, sizeof b);
        h = (h ^ b) * 1099511628211ull;
        h ^= h >> 29;
      }
      return std::size_t(h);
    }
  };
  std::vector<std::array<double, 3>>& m_points;
  std::unordered_map<std::array<double, 3>, std::size_t, Hash> m_map;
};

inline bool soup_point_is_finite(const std::array<double, 3>& p)
{
  return std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]);
}

// Checks a header's counts against the bytes left: `count * min_bytes <= available`.
inline bool soup_count_fits(unsigned long long count, unsigned long long min_bytes, unsigned long long& budget)
{
  if(min_bytes == 0) return true;
  if(count > budget / min_bytes) return false;
  budget -= count * min_bytes;
  return true;
}

// ---------------------------------------------------------------------------------------------
// OFF

inline bool read_off_soup(const std::string& data, Polygon_soup& soup, std::string& error)
{
  const char* const begin = data.data();
  const char* const end = begin + data.size();
  Text_cursor in(begin, end, true);
  std::string_view t = in.next();
  bool binary = false;
  int dimension = 3;
  bool homogeneous = false;
  if(t.empty())
  {
    error = "the file is empty";
    return false;
  }
  long long dummy;
  if(!soup_parse_integer(t, dummy))
  {
    // [ST][C][N][4][n]OFF
    std::string_view k = t;
    // texture coordinates, colors and normals follow the coordinates on a vertex's line: skipped
    if(k.size() >= 2 && k.substr(0, 2) == "ST") k.remove_prefix(2);
    if(!k.empty() && k.front() == 'C') k.remove_prefix(1);
    if(!k.empty() && k.front() == 'N') k.remove_prefix(1);
    if(!k.empty() && k.front() == '4') { homogeneous = true; k.remove_prefix(1); }
    bool n_dim = false;
    if(!k.empty() && k.front() == 'n') { n_dim = true; k.remove_prefix(1); }
    if(k != "OFF")
    {
      error = "line " + std::to_string(in.line()) + ": expected the keyword OFF or the vertex and face counts, found " +
              soup_quote(t);
      return false;
    }
    soup.format = std::string(t);
    if(n_dim)
    {
      const std::string_view d = in.next();
      long long n;
      if(!soup_parse_integer(d, n) || n < 3 || n > 16)
      {
        error = "line " + std::to_string(in.line()) + ": expected the dimension (3 or more) of nOFF, found " + soup_quote(d);
        return false;
      }
      dimension = int(n);
    }
    if(homogeneous) ++dimension;
    // "OFF BINARY" on the keyword line
    const char* save = in.position();
    const std::size_t save_line = in.line();
    if(in.next_on_line() == "BINARY")
      binary = true;
    else
      in.restore(save, save_line);
    if(!binary) t = in.next();
  }
  else
    soup.format = "OFF";

  if(binary)
  {
    soup.format += " (binary)";
    // the binary part starts after the end of the keyword line
    const char* p = in.position();
    while(p != end && *p != '\n') ++p;
    if(p != end) ++p;
    Binary_cursor bin(p, end, true);
    std::int32_t nv, nf, ne;
    if(!bin.read(nv) || !bin.read(nf) || !bin.read(ne) || nv < 0 || nf < 0)
    {
      error = "binary OFF: the vertex, face and edge counts (3 x 4 bytes) are missing or negative";
      return false;
    }
    unsigned long long budget = bin.remaining();
    const unsigned long long vertex_bytes = 4ull * (unsigned long long)dimension;
    if(!soup_count_fits((unsigned long long)nv, vertex_bytes, budget) || !soup_count_fits((unsigned long long)nf, 16, budget))
    {
      error = "the header claims " + std::to_string(nv) + " vertices and " + std::to_string(nf) +
              " faces, which need at least " + soup_bytes(vertex_bytes * (unsigned long long)nv + 16ull * (unsigned long long)nf) +
              " of binary data, but the file has " + soup_bytes(bin.remaining()) + " after the header";
      return false;
    }
    soup.points.resize(std::size_t(nv));
    for(std::size_t i = 0; i < std::size_t(nv); ++i)
    {
      float c[17];
      for(int k = 0; k < dimension; ++k) bin.read(c[k]);
      std::array<double, 3> q = {double(c[0]), double(c[1]), double(c[2])};
      if(homogeneous)
      {
        const double w = double(c[dimension - 1]);
        for(double& x : q) x /= w;
      }
      soup.points[i] = q;
    }
    soup.polygons.reserve(std::size_t(nf));
    for(std::size_t f = 0; f < std::size_t(nf); ++f)
    {
      std::int32_t n;
      if(!bin.read(n) || n < 0 || (unsigned long long)n * 4ull > bin.remaining())
      {
        error = "binary OFF, face " + std::to_string(f) + " (byte " + std::to_string(bin.offset()) +
                "): its vertex count is missing, negative or larger than the rest of the file";
        return false;
      }
      std::vector<std::size_t> poly(static_cast<std::size_t>(n));
      for(auto& v : poly)
      {
        std::int32_t i = -1;
        bin.read(i);
        if(i < 0 || i >= nv)
        {
          error = "binary OFF, face " + std::to_string(f) + " refers to vertex " + std::to_string(i) +
                  ", but the file has " + std::to_string(nv) + " vertices";
          return false;
        }
        v = std::size_t(i);
      }
      std::int32_t ncolors;
      if(!bin.read(ncolors) || ncolors < 0 || ncolors > 4 || !bin.skip(4 * std::size_t(ncolors)))
      {
        error = "binary OFF, face " + std::to_string(f) + ": bad color count";
        return false;
      }
      soup.polygons.push_back(std::move(poly));
      soup.polygon_lines.push_back(0);
    }
    return true;
  }

  long long nv, nf, ne = 0;
  const std::size_t count_line = in.line();
  if(!soup_parse_integer(t, nv))
  {
    error = "line " + std::to_string(count_line) + ": expected the number of vertices, found " + soup_quote(t);
    return false;
  }
  const std::string_view tf = in.next();
  if(!soup_parse_integer(tf, nf))
  {
    error = "line " + std::to_string(in.line()) + ": expected the number of faces, found " + soup_quote(tf);
    return false;
  }
  {
    const std::string_view te = in.next_on_line();
    if(!te.empty() && !soup_parse_integer(te, ne))
    {
      error = "line " + std::to_string(in.line()) + ": expected the number of edges, found " + soup_quote(te);
      return false;
    }
  }
  if(nv < 0 || nf < 0)
  {
    error = "line " + std::to_string(count_line) + ": negative vertex or face count";
    return false;
  }
  in.skip_line();
  // a vertex needs at least "0 0 0\n" (6 bytes), a face "3 0 1 2\n" (8 bytes)
  {
    unsigned long long budget = (unsigned long long)in.remaining() + 1;
    const unsigned long long vb = 2ull * (unsigned long long)dimension;
    if(!soup_count_fits((unsigned long long)nv, vb, budget) || !soup_count_fits((unsigned long long)nf, 8, budget))
    {
      error = "line " + std::to_string(count_line) + ": the header claims " + std::to_string(nv) + " vertices and " +
              std::to_string(nf) + " faces, which need at least " +
              soup_bytes((unsigned long long)nv * vb + 8ull * (unsigned long long)nf - 1) + ", but only " +
              soup_bytes(in.remaining()) + " follow the header (file size " + soup_bytes(data.size()) + ")";
      return false;
    }
  }
  soup.points.resize(std::size_t(nv));
  for(std::size_t i = 0; i < std::size_t(nv); ++i)
  {
    double c[17];
    for(int k = 0; k < dimension; ++k)
    {
      const std::string_view x = in.next();
      if(!soup_parse_double(x, c[k]))
      {
        error = "line " + std::to_string(in.line()) + ": vertex " + std::to_string(i) + " of " + std::to_string(nv) +
                ": expected coordinate " + std::to_string(k + 1) + ", found " +
                (x.empty() ? std::string("the end of the file") : soup_quote(x));
        return false;
      }
    }
    std::array<double, 3> q = {c[0], c[1], c[2]};
    if(homogeneous)
      for(double& x : q) x /= c[dimension - 1];
    soup.points[i] = q;
    in.skip_line();  // colors, normals, texture coordinates
  }
  soup.polygons.reserve(std::size_t(nf));
  soup.polygon_lines.reserve(std::size_t(nf));
  for(std::size_t f = 0; f < std::size_t(nf); ++f)
  {
    const std::string_view tn = in.next();
    const std::size_t line = in.line();
    long long n;
    if(!soup_parse_integer(tn, n) || n < 0)
    {
      error = "line " + std::to_string(line) + ": face " + std::to_string(f) + " of " + std::to_string(nf) +
              ": expected its number of vertices, found " + (tn.empty() ? std::string("the end of the file") : soup_quote(tn));
      return false;
    }
    if((unsigned long long)n > (in.remaining() + 1) / 2)
    {
      error = "line " + std::to_string(line) + ": face " + std::to_string(f) + " claims " + std::to_string(n) +
              " vertices, more than the " + soup_bytes(in.remaining()) + " left in the file can hold";
      return false;
    }
    std::vector<std::size_t> poly(static_cast<std::size_t>(n));
    for(auto& v : poly)
    {
      const std::string_view ti = in.next();
      long long i;
      if(!soup_parse_integer(ti, i) || i < 0)
      {
        error = "line " + std::to_string(in.line()) + ": face " + std::to_string(f) +
                ": expected a vertex index, found " + (ti.empty() ? std::string("the end of the file") : soup_quote(ti));
        return false;
      }
      v = (unsigned long long)i >= (unsigned long long)nv ? std::size_t(nv) + 1 : std::size_t(i);
      if((unsigned long long)i >= (unsigned long long)nv)
      {
        error = "line " + std::to_string(in.line()) + ": face " + std::to_string(f) + " refers to vertex " +
                std::to_string(i) + ", but the file has " + std::to_string(nv) + " vertices";
        return false;
      }
    }
    in.skip_line();  // face colors
    soup.polygons.push_back(std::move(poly));
    soup.polygon_lines.push_back(line);
  }
  if(!in.at_end()) soup.notes.push_back("text after the last face (line " + std::to_string(in.line()) + ") ignored");
  return true;
}

// ---------------------------------------------------------------------------------------------
// OBJ

inline bool read_obj_soup(const std::string& data, Polygon_soup& soup, std::string& error)
{
  soup.format = "OBJ";
  const char* p = data.data();
  const char* const end = p + data.size();
  std::size_t line_number = 0;
  std::size_t vn = 0, vp = 0, points = 0, ignored_groups = 0, unknown = 0, known = 0;
  std::string first_unknown;
  std::string joined;
  auto resolve = [&](std::string_view token, std::size_t& index, std::string& why) {
    const std::size_t slash = token.find('/');
    const std::string_view v = token.substr(0, slash);
    long long i;
    if(!soup_parse_integer(v, i) || i == 0)
    {
      why = "expected a vertex index (1-based, or negative: relative), found " + soup_quote(token);
      return false;
    }
    const long long n = (long long)soup.points.size();
    if(i < 0)
    {
      if(-i > n)
      {
        why = "the relative vertex index " + std::to_string(i) + " goes before the first vertex (" +
              std::to_string(n) + " vertices so far)";
        return false;
      }
      index = std::size_t(n + i);
    }
    else
      index = std::size_t(i - 1);  // checked against the vertex count at the end (forward references)
    return true;
  };
  // the texture coordinate index of a corner token (`v/vt`, `v/vt/vn`): no_texture if none
  // (`v`, `v//vn`); a malformed one is remembered in soup.texture_error
  auto resolve_texture = [&](std::string_view token, std::size_t& index, std::string& why) {
    index = Polygon_soup::no_texture;
    const std::size_t slash = token.find('/');
    if(slash == std::string_view::npos) return true;
    std::string_view t = token.substr(slash + 1);
    t = t.substr(0, t.find('/'));
    if(t.empty()) return true;
    long long i;
    if(!soup_parse_integer(t, i) || i == 0)
    {
      why = "expected a texture coordinate index (1-based, or negative: relative), found " + soup_quote(token);
      return false;
    }
    const long long n = (long long)soup.texture_coordinates.size();
    if(i < 0)
    {
      if(-i > n)
      {
        why = "the relative texture coordinate index " + std::to_string(i) +
              " goes before the first texture coordinate (" + std::to_string(n) + " vt so far)";
        return false;
      }
      index = std::size_t(n + i);
    }
    else
      index = std::size_t(i - 1);  // checked against the vt count at the end
    return true;
  };
  std::vector<std::string_view> tokens;
  while(p != end)
  {
    // one logical line ('\' at the end continues it)
    ++line_number;
    const std::size_t first_line = line_number;
    const char* q = p;
    while(q != end && *q != '\n') ++q;
    std::string_view line(p, std::size_t(q - p));
    p = (q == end) ? end : q + 1;
    if(!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if(!line.empty() && line.back() == '\\')
    {
      joined.assign(line.data(), line.size() - 1);
      while(p != end)
      {
        ++line_number;
        const char* r = p;
        while(r != end && *r != '\n') ++r;
        std::string_view more(p, std::size_t(r - p));
        p = (r == end) ? end : r + 1;
        if(!more.empty() && more.back() == '\r') more.remove_suffix(1);
        const bool again = !more.empty() && more.back() == '\\';
        joined += ' ';
        joined.append(more.data(), more.size() - (again ? 1 : 0));
        if(!again) break;
      }
      line = joined;
    }
    const std::size_t hash = line.find('#');
    if(hash != std::string_view::npos) line = line.substr(0, hash);
    tokens.clear();
    {
      std::size_t i = 0;
      while(i < line.size())
      {
        while(i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r' || line[i] == '\f' || line[i] == '\v')) ++i;
        const std::size_t s = i;
        while(i < line.size() && !(line[i] == ' ' || line[i] == '\t' || line[i] == '\r' || line[i] == '\f' || line[i] == '\v')) ++i;
        if(i > s) tokens.push_back(line.substr(s, i - s));
      }
    }
    if(tokens.empty()) continue;
    const std::string_view key = tokens[0];
    const std::string where = "line " + std::to_string(first_line);
    // the vertex indices of a face or polyline record (what: "face" or "polyline", its number)
    auto resolve_all = [&](const char* what, std::size_t number, std::vector<std::size_t>& list) {
      list.reserve(tokens.size() - 1);
      for(std::size_t k = 1; k < tokens.size(); ++k)
      {
        std::size_t index;
        std::string why;
        if(!resolve(tokens[k], index, why))
        {
          error = where + ": " + what + " " + std::to_string(number) + ": " + why;
          return false;
        }
        list.push_back(index);
      }
      return true;
    };
    if(key == "v")
    {
      ++known;
      std::array<double, 3> c;
      for(int k = 0; k < 3; ++k)
        if(tokens.size() < std::size_t(k + 2) || !soup_parse_double(tokens[std::size_t(k) + 1], c[std::size_t(k)]))
        {
          error = where + ": a vertex needs three coordinates, found " +
                  (tokens.size() < std::size_t(k + 2) ? std::string("only ") + std::to_string(k)
                                                        : soup_quote(tokens[std::size_t(k) + 1]));
          return false;
        }
      soup.points.push_back(c);
    }
    else if(key == "f" || key == "fo")
    {
      ++known;
      std::vector<std::size_t> poly;
      if(!resolve_all("face", soup.polygons.size(), poly)) return false;
      std::vector<std::size_t> texture(poly.size(), Polygon_soup::no_texture);
      for(std::size_t k = 1; k < tokens.size(); ++k)
      {
        std::string why;
        if(!resolve_texture(tokens[k], texture[k - 1], why) && soup.texture_error.empty())
          soup.texture_error = where + ": face " + std::to_string(soup.polygons.size()) + ": " + why;
      }
      soup.polygon_texture.push_back(std::move(texture));
      soup.polygons.push_back(std::move(poly));
      soup.polygon_lines.push_back(first_line);
    }
    else if(key == "l")
    {
      ++known;
      std::vector<std::size_t> polyline;
      if(!resolve_all("polyline", soup.polylines.size(), polyline)) return false;
      soup.polylines.push_back(std::move(polyline));
      soup.polyline_lines.push_back(first_line);
    }
    else if(key == "vt")
    {
      ++known;
      // u [v [w]]: v defaults to 0, w is ignored
      std::array<double, 2> t{{std::numeric_limits<double>::quiet_NaN(), 0.}};
      std::string why;
      if(tokens.size() < 2) why = "a texture coordinate (vt) needs at least one number";
      else if(!soup_parse_double(tokens[1], t[0]) || (tokens.size() > 2 && !soup_parse_double(tokens[2], t[1])))
        why = "a texture coordinate (vt) needs numbers, found " + soup_quote(line.substr(line.find("vt") + 2));
      else if(!std::isfinite(t[0]) || !std::isfinite(t[1]))
        why = "texture coordinate " + std::to_string(soup.texture_coordinates.size() + 1) +
              " (vt, 1-based) is not a finite number";
      if(!why.empty())
      {
        t[0] = std::numeric_limits<double>::quiet_NaN();
        if(soup.texture_error.empty()) soup.texture_error = where + ": " + why;
      }
      soup.texture_coordinates.push_back(t);
      soup.texture_lines.push_back(first_line);
    }
    else if(key == "vn") ++vn, ++known;
    else if(key == "vp") ++vp, ++known;
    else if(key == "p") ++points, ++known;
    else if(key == "o" || key == "g" || key == "s" || key == "usemtl" || key == "mtllib" || key == "usemap" ||
            key == "maplib" || key == "mg" || key == "lod" || key == "shadow_obj" || key == "trace_obj" ||
            key == "bevel" || key == "c_interp" || key == "d_interp")
      ++ignored_groups, ++known;
    else
    {
      if(unknown++ == 0) first_unknown = where + " (" + soup_quote(key) + ")";
    }
  }
  if(known == 0)
  {
    error = unknown > 0 ? "no OBJ record (v, f, ...) in the file; the first line is " + first_unknown
                        : std::string("the file has no vertex and no face");
    return false;
  }
  // indices (forward references are allowed by many writers: check at the end)
  for(std::size_t f = 0; f < soup.polygons.size(); ++f)
    for(std::size_t v : soup.polygons[f])
      if(v >= soup.points.size())
      {
        error = "line " + std::to_string(soup.polygon_lines[f]) + ": face " + std::to_string(f) + " refers to vertex " +
                std::to_string(v + 1) + " (1-based), but the file has " + std::to_string(soup.points.size()) + " vertices";
        return false;
      }
  for(std::size_t l = 0; l < soup.polylines.size(); ++l)
    for(std::size_t v : soup.polylines[l])
      if(v >= soup.points.size())
      {
        error = "line " + std::to_string(soup.polyline_lines[l]) + ": polyline " + std::to_string(l) +
                " refers to vertex " + std::to_string(v + 1) + " (1-based), but the file has " +
                std::to_string(soup.points.size()) + " vertices";
        return false;
      }
  for(std::size_t f = 0; f < soup.polygon_texture.size() && soup.texture_error.empty(); ++f)
    for(std::size_t t : soup.polygon_texture[f])
      if(t != Polygon_soup::no_texture && t >= soup.texture_coordinates.size())
      {
        soup.texture_error = "line " + std::to_string(soup.polygon_lines[f]) + ": face " + std::to_string(f) +
                             " refers to texture coordinate " + std::to_string(t + 1) + " (vt, 1-based), but the file has " +
                             std::to_string(soup.texture_coordinates.size());
        break;
      }
  // the note on vt, vn and vp is written by read_triangle_mesh(), which knows whether vt are kept
  soup.normals = vn;
  soup.parameter_vertices = vp;
  if(points > 0) soup.notes.push_back(std::to_string(points) + " point records (p) ignored");
  if(unknown > 0)
    soup.notes.push_back(std::to_string(unknown) + " unknown OBJ records ignored, the first at " + first_unknown);
  (void)ignored_groups;
  return true;
}

// ---------------------------------------------------------------------------------------------
// PLY

struct Ply_property
{
  std::string name;
  int type = 0;        // byte size of the value type; negative for signed, 0x100 bit set for float
  bool is_list = false;
  int count_type = 0;  // for lists
};

struct Ply_element
{
  std::string name;
  unsigned long long count = 0;
  std::vector<Ply_property> properties;
};

// encodes a PLY type as (size, kind): kind 0 unsigned, 1 signed, 2 float
inline bool ply_type(std::string_view t, int& size, int& kind)
{
  struct T { const char* a; const char* b; int size, kind; };
  static const T types[] = {{"char", "int8", 1, 1},    {"uchar", "uint8", 1, 0},   {"short", "int16", 2, 1},
                            {"ushort", "uint16", 2, 0}, {"int", "int32", 4, 1},     {"uint", "uint32", 4, 0},
                            {"float", "float32", 4, 2}, {"double", "float64", 8, 2}};
  for(const T& x : types)
    if(t == x.a || t == x.b)
    {
      size = x.size;
      kind = x.kind;
      return true;
    }
  return false;
}

inline int ply_encode(int size, int kind) { return size | (kind << 8); }
inline int ply_size(int code) { return code & 0xff; }
inline int ply_kind(int code) { return code >> 8; }

inline bool ply_read_binary(Binary_cursor& in, int code, double& x)
{
  switch(code)
  {
  case 1 | (0 << 8): { std::uint8_t v; if(!in.read(v)) return false; x = v; return true; }
  case 1 | (1 << 8): { std::int8_t v; if(!in.read(v)) return false; x = v; return true; }
  case 2 | (0 << 8): { std::uint16_t v; if(!in.read(v)) return false; x = v; return true; }
  case 2 | (1 << 8): { std::int16_t v; if(!in.read(v)) return false; x = v; return true; }
  case 4 | (0 << 8): { std::uint32_t v; if(!in.read(v)) return false; x = v; return true; }
  case 4 | (1 << 8): { std::int32_t v; if(!in.read(v)) return false; x = v; return true; }
  case 4 | (2 << 8): { float v; if(!in.read(v)) return false; x = double(v); return true; }
  case 8 | (2 << 8): { double v; if(!in.read(v)) return false; x = v; return true; }
  default: return false;
  }
}

inline bool read_ply_soup(const std::string& data, Polygon_soup& soup, std::string& error)
{
  const char* const begin = data.data();
  const char* const end = begin + data.size();
  // header: lines up to "end_header"
  const char* p = begin;
  std::size_t line_number = 0;
  int format = -1;  // 0 ascii, 1 binary little endian, 2 binary big endian
  std::vector<Ply_element> elements;
  bool ended = false;
  while(p != end && !ended)
  {
    ++line_number;
    const char* q = p;
    while(q != end && *q != '\n') ++q;
    std::string_view line(p, std::size_t(q - p));
    p = (q == end) ? end : q + 1;
    if(!line.empty() && line.back() == '\r') line.remove_suffix(1);
    std::vector<std::string_view> tok;
    {
      std::size_t i = 0;
      while(i < line.size())
      {
        while(i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
        const std::size_t s = i;
        while(i < line.size() && !(line[i] == ' ' || line[i] == '\t')) ++i;
        if(i > s) tok.push_back(line.substr(s, i - s));
      }
    }
    const std::string where = "line " + std::to_string(line_number);
    if(line_number == 1)
    {
      if(tok.size() != 1 || tok[0] != "ply")
      {
        error = "line 1: expected 'ply', found " + soup_quote(line);
        return false;
      }
      continue;
    }
    if(tok.empty()) continue;
    if(tok[0] == "comment" || tok[0] == "obj_info") continue;
    if(tok[0] == "format")
    {
      if(tok.size() < 2)
      {
        error = where + ": incomplete format line";
        return false;
      }
      if(tok[1] == "ascii") format = 0;
      else if(tok[1] == "binary_little_endian") format = 1;
      else if(tok[1] == "binary_big_endian") format = 2;
      else
      {
        error = where + ": unknown PLY format " + soup_quote(tok[1]);
        return false;
      }
    }
    else if(tok[0] == "element")
    {
      long long n;
      if(tok.size() != 3 || !soup_parse_integer(tok[2], n) || n < 0)
      {
        error = where + ": expected 'element NAME COUNT', found " + soup_quote(line);
        return false;
      }
      elements.push_back(Ply_element{std::string(tok[1]), (unsigned long long)n, {}});
    }
    else if(tok[0] == "property")
    {
      if(elements.empty())
      {
        error = where + ": a property before any element";
        return false;
      }
      Ply_property prop;
      int size, kind;
      if(tok.size() == 5 && tok[1] == "list")
      {
        int csize, ckind;
        if(!ply_type(tok[2], csize, ckind) || ckind == 2 || !ply_type(tok[3], size, kind))
        {
          error = where + ": bad list property " + soup_quote(line);
          return false;
        }
        prop.is_list = true;
        prop.count_type = ply_encode(csize, ckind);
        prop.type = ply_encode(size, kind);
        prop.name = std::string(tok[4]);
      }
      else if(tok.size() == 3 && ply_type(tok[1], size, kind))
      {
        prop.type = ply_encode(size, kind);
        prop.name = std::string(tok[2]);
      }
      else
      {
        error = where + ": bad property " + soup_quote(line);
        return false;
      }
      elements.back().properties.push_back(prop);
    }
    else if(tok[0] == "end_header")
      ended = true;
    else
    {
      error = where + ": unknown PLY header line " + soup_quote(line);
      return false;
    }
  }
  if(!ended)
  {
    error = "the PLY header has no end_header line";
    return false;
  }
  if(format < 0)
  {
    error = "the PLY header has no format line";
    return false;
  }
  soup.format = format == 0 ? "PLY (ASCII)" : (format == 1 ? "PLY (binary little-endian)" : "PLY (binary big-endian)");
  // counts against the size of the body
  {
    unsigned long long budget = (unsigned long long)(end - p) + 1;
    for(const Ply_element& e : elements)
    {
      unsigned long long min_bytes = 0;
      for(const Ply_property& prop : e.properties)
        min_bytes += format == 0 ? 2 : (unsigned long long)ply_size(prop.is_list ? prop.count_type : prop.type);
      if(min_bytes == 0 && e.count > 0)
      {
        // an element without properties takes no bytes: its count could be anything
        error = "the header claims " + std::to_string(e.count) + " " + e.name + " elements without properties";
        return false;
      }
      if(!soup_count_fits(e.count, min_bytes, budget))
      {
        error = "the header claims " + std::to_string(e.count) + " " + e.name + " elements, which need at least " +
                soup_bytes(e.count * min_bytes) + (e.count > 0 && min_bytes > ~0ull / e.count ? " (overflow)" : "") +
                ", but the file has " + soup_bytes((unsigned long long)(end - p)) + " after the header (file size " +
                soup_bytes(data.size()) + ")";
        return false;
      }
    }
  }
  const Ply_element* vertex_element = nullptr;
  const Ply_element* face_element = nullptr;
  int xyz[3] = {-1, -1, -1};
  int face_list = -1;
  for(const Ply_element& e : elements)
  {
    if(e.name == "vertex" && vertex_element == nullptr)
    {
      vertex_element = &e;
      for(std::size_t i = 0; i < e.properties.size(); ++i)
        for(int k = 0; k < 3; ++k)
          if(!e.properties[i].is_list && e.properties[i].name == std::string(1, char('x' + k))) xyz[k] = int(i);
    }
    if(e.name == "face" && face_element == nullptr)
    {
      face_element = &e;
      for(std::size_t i = 0; i < e.properties.size(); ++i)
        if(e.properties[i].is_list && (e.properties[i].name == "vertex_indices" || e.properties[i].name == "vertex_index"))
          face_list = int(i);
      if(face_list < 0)
        for(std::size_t i = 0; i < e.properties.size(); ++i)
          if(e.properties[i].is_list && ply_kind(e.properties[i].type) != 2)
          {
            face_list = int(i);
            break;
          }
    }
  }
  if(vertex_element == nullptr || xyz[0] < 0 || xyz[1] < 0 || xyz[2] < 0)
  {
    error = "the PLY header has no vertex element with properties x, y and z";
    return false;
  }
  if(face_element != nullptr && face_list < 0)
  {
    error = "the PLY face element has no vertex_indices list";
    return false;
  }
  soup.points.reserve(std::size_t(vertex_element->count));
  if(face_element != nullptr) soup.polygons.reserve(std::size_t(face_element->count));
  std::vector<std::string> skipped;
  Text_cursor text(p, end, false);
  Binary_cursor bin(p, end, format == 2);
  const std::size_t body_line = line_number;
  for(const Ply_element& e : elements)
  {
    const bool is_vertex = &e == vertex_element, is_face = &e == face_element;
    if(!is_vertex && !is_face && e.count > 0) skipped.push_back(std::to_string(e.count) + " " + e.name);
    for(unsigned long long i = 0; i < e.count; ++i)
    {
      std::array<double, 3> c = {0., 0., 0.};
      std::vector<std::size_t> poly;
      for(std::size_t k = 0; k < e.properties.size(); ++k)
      {
        const Ply_property& prop = e.properties[k];
        auto fail = [&](const std::string& what) {
          error = (format == 0 ? "line " + std::to_string(body_line + text.line()) : "byte " + std::to_string(bin.offset())) +
                  ": " + e.name + " " + std::to_string(i) + ", property " + prop.name + ": " + what;
          return false;
        };
        auto value = [&](int code, double& x) {
          if(format == 0)
          {
            const std::string_view t = text.next();
            if(!soup_parse_double(t, x))
              return fail("expected a number, found " + (t.empty() ? std::string("the end of the file") : soup_quote(t)));
            (void)code;
            return true;
          }
          if(!ply_read_binary(bin, code, x)) return fail("the file ends");
          return true;
        };
        if(prop.is_list)
        {
          double n;
          if(!value(prop.count_type, n)) return false;
          const unsigned long long left = format == 0 ? (text.remaining() + 1) / 2 : bin.remaining() / std::size_t(ply_size(prop.type));
          if(!(n >= 0) || n != std::floor(n) || n > double(left))
            return fail("the list length " + std::to_string(n) + " is negative or larger than the rest of the file");
          const std::size_t m = std::size_t(n);
          if(is_face && int(k) == face_list) poly.resize(m);
          for(std::size_t j = 0; j < m; ++j)
          {
            double x;
            if(!value(prop.type, x)) return false;
            if(is_face && int(k) == face_list)
            {
              if(!(x >= 0) || x != std::floor(x) || x >= double(vertex_element->count))
                return fail("vertex index " + std::to_string(x) + " is not one of the " +
                            std::to_string(vertex_element->count) + " vertices");
              poly[j] = std::size_t(x);
            }
          }
        }
        else
        {
          double x;
          if(!value(prop.type, x)) return false;
          if(is_vertex)
            for(int d = 0; d < 3; ++d)
              if(int(k) == xyz[d]) c[std::size_t(d)] = x;
        }
      }
      if(is_vertex) soup.points.push_back(c);
      if(is_face)
      {
        soup.polygons.push_back(std::move(poly));
        soup.polygon_lines.push_back(format == 0 ? body_line + text.line() : 0);
      }
    }
  }
  if(!skipped.empty())
  {
    std::string s;
    for(std::size_t i = 0; i < skipped.size(); ++i) s += (i ? ", " : "") + skipped[i];
    soup.notes.push_back("PLY elements ignored: " + s);
  }
  return true;
}

// ---------------------------------------------------------------------------------------------
// STL

inline bool read_stl_binary(const std::string& data, Polygon_soup& soup, std::string& error)
{
  Point_welder weld(soup.points);
  const unsigned long long size = data.size();
  soup.format = "STL (binary)";
  if(size < 84)
  {
    error = "a binary STL file has at least 84 bytes (header and triangle count), this one " + soup_bytes(size);
    return false;
  }
  std::uint32_t n = 0;
  {
    Binary_cursor b(data.data() + 80, data.data() + data.size(), false);
    b.read(n);
  }
  if(84ull + 50ull * n > size)
  {
    error = "the binary STL header claims " + std::to_string(n) + " triangles, which need " +
            soup_bytes(84ull + 50ull * n) + ", but the file has " + soup_bytes(size);
    return false;
  }
  if(84ull + 50ull * n < size)
    soup.notes.push_back(soup_bytes(size - 84ull - 50ull * n) + " after the last STL triangle ignored");
  Binary_cursor b(data.data() + 84, data.data() + data.size(), false);
  soup.polygons.reserve(n);
  for(std::uint32_t f = 0; f < n; ++f)
  {
    float v[12];
    for(float& x : v) b.read(x);
    b.skip(2);
    std::vector<std::size_t> tri(3);
    for(int k = 0; k < 3; ++k)
      tri[std::size_t(k)] = weld.index({double(v[3 + 3 * k]), double(v[4 + 3 * k]), double(v[5 + 3 * k])});
    soup.polygons.push_back(std::move(tri));
    soup.polygon_lines.push_back(0);
  }
  return true;
}

inline bool read_stl_ascii(const std::string& data, Polygon_soup& soup, std::string& error)
{
  Point_welder weld(soup.points);
  soup.format = "STL (ASCII)";
  Text_cursor in(data.data(), data.data() + data.size(), false);
  auto expect = [&](std::string_view word) {
    const std::string_view t = in.next();
    if(soup_iequals(t, word)) return true;
    error = "line " + std::to_string(in.line()) + ": expected '" + std::string(word) + "', found " +
            (t.empty() ? std::string("the end of the file") : soup_quote(t));
    return false;
  };
  std::size_t solids = 0;
  while(!in.at_end())
  {
    if(!expect("solid")) return false;
    ++solids;
    in.skip_line();  // the solid's name
    for(;;)
    {
      const std::string_view t = in.next();
      const std::size_t line = in.line();
      if(soup_iequals(t, "endsolid"))
      {
        in.skip_line();
        break;
      }
      if(!soup_iequals(t, "facet"))
      {
        error = "line " + std::to_string(line) + ": expected 'facet' or 'endsolid', found " +
                (t.empty() ? std::string("the end of the file") : soup_quote(t));
        return false;
      }
      in.skip_line();  // normal
      if(!expect("outer") || !expect("loop")) return false;
      std::vector<std::size_t> poly;
      for(;;)
      {
        const std::string_view w = in.next();
        if(soup_iequals(w, "endloop")) break;
        if(!soup_iequals(w, "vertex"))
        {
          error = "line " + std::to_string(in.line()) + ": expected 'vertex' or 'endloop', found " +
                  (w.empty() ? std::string("the end of the file") : soup_quote(w));
          return false;
        }
        std::array<double, 3> c;
        for(double& x : c)
        {
          const std::string_view v = in.next();
          if(!soup_parse_double(v, x))
          {
            error = "line " + std::to_string(in.line()) + ": expected a coordinate, found " +
                    (v.empty() ? std::string("the end of the file") : soup_quote(v));
            return false;
          }
        }
        if(!soup_point_is_finite(c))
        {
          error = "line " + std::to_string(in.line()) + ": a vertex has a coordinate that is not finite";
          return false;
        }
        poly.push_back(weld.index(c));
      }
      if(!expect("endfacet")) return false;
      soup.polygons.push_back(std::move(poly));
      soup.polygon_lines.push_back(line);
    }
  }
  if(solids > 1) soup.notes.push_back(std::to_string(solids) + " STL solids read as one mesh");
  return true;
}

inline bool read_stl_soup(const std::string& data, Polygon_soup& soup, std::string& error)
{
  // binary if the size is the one its triangle count gives, or if it does not start with "solid"
  std::uint32_t n = 0;
  if(data.size() >= 84)
  {
    Binary_cursor b(data.data() + 80, data.data() + data.size(), false);
    b.read(n);
  }
  std::size_t start = 0;
  while(start < data.size() && std::isspace(static_cast<unsigned char>(data[start]))) ++start;
  const bool says_solid = data.compare(start, 5, "solid") == 0;
  const bool binary_size_matches = data.size() >= 84 && data.size() == 84ull + 50ull * n;
  if(binary_size_matches || !says_solid) return read_stl_binary(data, soup, error);
  if(read_stl_ascii(data, soup, error)) return true;
  // a binary file whose header starts with "solid" (some exporters write that) and whose count is wrong
  const std::size_t nul = data.find('\0');
  if(nul == std::string::npos || nul > 4096) return false;
  const std::string ascii_error = error;
  soup = Polygon_soup();
  if(read_stl_binary(data, soup, error)) return true;
  error += " (read as ASCII: " + ascii_error + ")";
  return false;
}

// ---------------------------------------------------------------------------------------------

inline std::string soup_lower_extension(const std::string& filename)
{
  const std::size_t dot = filename.find_last_of('.');
  const std::size_t slash = filename.find_last_of('/');
  if(dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string e = filename.substr(dot + 1);
  for(char& c : e) c = char(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

// Reads `filename` (OFF, OBJ, PLY or STL by its extension) into `soup`. On failure returns false
// and `error` says why (without the file name).
inline bool read_polygon_soup_file(const std::string& filename, Polygon_soup& soup, std::string& error)
{
  const std::string ext = soup_lower_extension(filename);
  if(ext != "off" && ext != "obj" && ext != "ply" && ext != "stl")
  {
    error = "unknown extension '" + ext + "' (OFF, OBJ, PLY and STL are read)";
    return false;
  }
  std::string data;
  {
    // only regular files: a folder makes tellg() meaningless, a FIFO blocks the open
    struct stat st;
    if(::stat(filename.c_str(), &st) != 0)
    {
      error = "cannot be opened";
      return false;
    }
    if(!S_ISREG(st.st_mode))
    {
      error = S_ISDIR(st.st_mode) ? "is a folder, not a mesh file" : "is not a regular file (FIFO, device or socket)";
      return false;
    }
    std::ifstream in(filename, std::ios::binary);
    if(!in)
    {
      error = "cannot be opened";
      return false;
    }
    in.seekg(0, std::ios::end);
    const std::streamoff size = in.tellg();
    if(size < 0)
    {
      error = "cannot be read (not a regular file?)";
      return false;
    }
    in.seekg(0, std::ios::beg);
    data.resize(std::size_t(size));
    if(size > 0 && !in.read(&data[0], size))
    {
      error = "cannot be read";
      return false;
    }
  }
  bool ok = false;
  try
  {
    if(ext == "off") ok = read_off_soup(data, soup, error);
    else if(ext == "obj") ok = read_obj_soup(data, soup, error);
    else if(ext == "ply") ok = read_ply_soup(data, soup, error);
    else ok = read_stl_soup(data, soup, error);
  }
  catch(const std::bad_alloc&)
  {
    error = "not enough memory";
    ok = false;
  }
  catch(const std::exception& e)
  {
    error = e.what();
    ok = false;
  }
  if(!ok) return false;
  for(std::size_t i = 0; i < soup.points.size(); ++i)
    if(!soup_point_is_finite(soup.points[i]))
    {
      error = "vertex " + std::to_string(i) + " has a coordinate that is not a finite number";
      return false;
    }
  if(soup.polygon_lines.size() != soup.polygons.size()) soup.polygon_lines.resize(soup.polygons.size(), 0);
  // every reader checks its indices; this is the guard of the steps that follow
  for(std::size_t f = 0; f < soup.polygons.size(); ++f)
    for(std::size_t v : soup.polygons[f])
      if(v >= soup.points.size())
      {
        error = "face " + std::to_string(f) + " refers to vertex " + std::to_string(v) + ", but the file has " +
                std::to_string(soup.points.size()) + " vertices";
        return false;
      }
  for(const auto& line : soup.polylines)
    for(std::size_t v : line)
      if(v >= soup.points.size())
      {
        error = "a polyline refers to vertex " + std::to_string(v) + ", but the file has " +
                std::to_string(soup.points.size()) + " vertices";
        return false;
      }
  return true;
}

} // namespace internal
} // namespace Shear_seamless_parameterization
} // namespace CGAL

#endif // CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_IO_INTERNAL_READ_POLYGON_SOUP_H
