// Copyright (c) 2026 The Shear_seamless_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Shear_seamless_parameterization team

#ifndef CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_IO_INTERNAL_PROCESS_POLYGON_SOUP_H
#define CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_IO_INTERNAL_PROCESS_POLYGON_SOUP_H

// From a polygon soup as read from a file to an oriented, manifold triangle soup that
// CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh() accepts: degenerate polygons,
// non-manifold edges and vertices and orientation are checked (and repaired on request),
// polygons are triangulated without new vertices. Everything keeps track of input vertex and
// face numbers.

#include <CGAL/Shear_seamless_parameterization/Error_code.h>
#include <CGAL/Shear_seamless_parameterization/IO/Read_report.h>
#include <CGAL/Shear_seamless_parameterization/IO/internal/read_polygon_soup.h>
#include <CGAL/Shear_seamless_parameterization/internal/union_find.h>

#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numeric>
#include <sstream>
#include <string>
#include <unordered_set>
#include <utility>
#include <vector>

namespace CGAL {
namespace Shear_seamless_parameterization {
namespace internal {

// "1 face", "2 faces"
inline std::string count_of(std::size_t n, const char* one, const char* many)
{
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

inline std::string repair_hint()
{
  return " (to repair it: Read_options::repair, --repair in ssp_parameterize)";
}

struct Soup_state
{
  std::vector<std::array<double, 3>> points;      // input points, then copies made by repairs
  std::vector<std::size_t> point_input;           // input index of each point
  std::vector<std::vector<std::size_t>> polygons;
  std::vector<std::size_t> polygon_input;         // input face of each polygon
  std::vector<char> reversed;                     // polygon reversed with respect to the input
  std::vector<std::size_t> polygon_lines;         // line of the input face in the file (0: unknown)
  // texture coordinate index of each polygon corner, kept aligned with `polygons` through every
  // step (empty: not tracked)
  std::vector<std::vector<std::size_t>> polygon_texture;
  // after triangulation
  std::vector<std::array<std::size_t, 3>> triangles;
  std::vector<std::size_t> triangle_input;
  std::vector<std::array<std::size_t, 3>> triangle_texture;  // (if tracked) per triangle corner

  bool has_texture() const { return !polygon_texture.empty(); }
  void reverse_polygon(std::size_t p)
  {
    std::reverse(polygons[p].begin(), polygons[p].end());
    if(has_texture()) std::reverse(polygon_texture[p].begin(), polygon_texture[p].end());
  }
};

inline std::string face_name(const Soup_state& s, std::size_t input_face)
{
  std::string r = "face " + std::to_string(input_face);
  if(input_face < s.polygon_lines.size() && s.polygon_lines[input_face] != 0)
    r += " (line " + std::to_string(s.polygon_lines[input_face]) + ")";
  return r;
}

inline std::string vertex_name(const Soup_state& s, std::size_t v)
{
  return "vertex " + std::to_string(s.point_input[v]);
}

// ---------------------------------------------------------------------------------------------
// Degenerate polygons: fewer than three vertices, a repeated vertex, duplicates.

inline Error_code clean_polygons(Soup_state& s, bool repair, Read_report& report, std::string& error)
{
  if(!repair)
  {
    for(std::size_t p = 0; p < s.polygons.size(); ++p)
    {
      const auto& poly = s.polygons[p];
      if(poly.size() < 3)
      {
        error = face_name(s, s.polygon_input[p]) + " has " + std::to_string(poly.size()) + " vertices" + repair_hint();
        return ERROR_DEGENERATE_FACE;
      }
      std::vector<std::size_t> sorted(poly);
      std::sort(sorted.begin(), sorted.end());
      const auto d = std::adjacent_find(sorted.begin(), sorted.end());
      if(d != sorted.end())
      {
        error = face_name(s, s.polygon_input[p]) + " has a repeated vertex (" + vertex_name(s, *d) + ")" + repair_hint();
        return ERROR_DEGENERATE_FACE;
      }
    }
    return OK;
  }
  // 1. points with identical coordinates become one (CGAL::Polygon_mesh_processing::
  //    merge_duplicate_points_in_polygon_soup() does the same, but renumbers everything)
  {
    std::vector<std::size_t> order(s.points.size());
    std::iota(order.begin(), order.end(), std::size_t(0));
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return s.points[a] < s.points[b] || (s.points[a] == s.points[b] && a < b);
    });
    std::vector<std::size_t> representative(s.points.size());
    for(std::size_t i = 0; i < order.size(); ++i)
      representative[order[i]] = (i > 0 && s.points[order[i]] == s.points[order[i - 1]])
                                     ? representative[order[i - 1]] : order[i];
    std::vector<char> merged(s.points.size(), 0);
    for(auto& poly : s.polygons)
      for(auto& v : poly)
        if(representative[v] != v)
        {
          merged[v] = 1;
          v = representative[v];
        }
    const std::size_t n = std::size_t(std::count(merged.begin(), merged.end(), char(1)));
    if(n > 0)
    {
      report.merged_vertices += n;
      report.notes.push_back("repair: " + count_of(n, "vertex", "vertices") + " merged with a vertex at the same position");
    }
  }
  // 2. consecutive repeats removed, polygons pinched at a repeated vertex split, polygons
  //    with fewer than three vertices removed (as CGAL's repair_polygon_soup() does)
  std::size_t simplified = 0, split = 0, removed = 0;
  {
    // the corners are handled as positions in the input polygon, so that the texture
    // coordinates of the corners follow
    std::vector<std::vector<std::size_t>> polygons, textures;
    std::vector<std::size_t> input;
    std::vector<char> reversed;
    polygons.reserve(s.polygons.size());
    for(std::size_t p = 0; p < s.polygons.size(); ++p)
    {
      const std::vector<std::size_t>& in = s.polygons[p];
      std::vector<std::size_t> poly;  // positions in `in`
      for(std::size_t i = 0; i < in.size(); ++i)
        if(poly.empty() || in[poly.back()] != in[i]) poly.push_back(i);
      while(poly.size() > 1 && in[poly.front()] == in[poly.back()]) poly.pop_back();
      if(poly.size() != in.size()) ++simplified;
      // split at repeated vertices: the loop between two occurrences becomes its own polygon
      std::vector<std::vector<std::size_t>> parts;
      std::vector<std::vector<std::size_t>> todo{poly};
      bool was_split = false;
      while(!todo.empty())
      {
        std::vector<std::size_t> q = std::move(todo.back());
        todo.pop_back();
        bool found = false;
        for(std::size_t i = 0; i < q.size() && !found; ++i)
          for(std::size_t j = i + 1; j < q.size() && !found; ++j)
            if(in[q[i]] == in[q[j]])
            {
              found = true;
              std::vector<std::size_t> a(q.begin() + std::ptrdiff_t(i), q.begin() + std::ptrdiff_t(j));
              std::vector<std::size_t> b(q.begin(), q.begin() + std::ptrdiff_t(i));
              b.insert(b.end(), q.begin() + std::ptrdiff_t(j), q.end());
              todo.push_back(std::move(a));
              todo.push_back(std::move(b));
            }
        if(found)
          was_split = true;
        else
          parts.push_back(std::move(q));
      }
      if(was_split) ++split;
      bool kept = false;
      for(auto& q : parts)
        if(q.size() >= 3)
        {
          std::vector<std::size_t> vertices, texture;
          for(std::size_t i : q)
          {
            vertices.push_back(in[i]);
            if(s.has_texture()) texture.push_back(s.polygon_texture[p][i]);
          }
          polygons.push_back(std::move(vertices));
          textures.push_back(std::move(texture));
          input.push_back(s.polygon_input[p]);
          reversed.push_back(s.reversed[p]);
          kept = true;
        }
      if(!kept) ++removed;
    }
    s.polygons.swap(polygons);
    s.polygon_input.swap(input);
    s.reversed.swap(reversed);
    if(s.has_texture()) s.polygon_texture.swap(textures);
  }
  // 3. duplicate polygons (same vertices in the same cyclic order, either direction)
  std::size_t duplicates = 0;
  {
    std::vector<std::vector<std::size_t>> keys(s.polygons.size());
    for(std::size_t p = 0; p < s.polygons.size(); ++p)
    {
      const auto& q = s.polygons[p];
      const std::size_t m = std::size_t(std::min_element(q.begin(), q.end()) - q.begin());
      std::vector<std::size_t> fwd, bwd;
      for(std::size_t i = 0; i < q.size(); ++i)
      {
        fwd.push_back(q[(m + i) % q.size()]);
        bwd.push_back(q[(m + q.size() - i) % q.size()]);
      }
      keys[p] = std::min(fwd, bwd);
    }
    std::vector<std::size_t> order(s.polygons.size());
    std::iota(order.begin(), order.end(), std::size_t(0));
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return keys[a] < keys[b] || (keys[a] == keys[b] && a < b); });
    std::vector<char> drop(s.polygons.size(), 0);
    for(std::size_t i = 1; i < order.size(); ++i)
      if(keys[order[i]] == keys[order[i - 1]])
      {
        drop[order[i]] = 1;
        ++duplicates;
      }
    if(duplicates > 0)
    {
      std::size_t k = 0;
      for(std::size_t p = 0; p < s.polygons.size(); ++p)
        if(!drop[p])
        {
          if(k != p) s.polygons[k] = std::move(s.polygons[p]);
          if(k != p && s.has_texture()) s.polygon_texture[k] = std::move(s.polygon_texture[p]);
          s.polygon_input[k] = s.polygon_input[p];
          s.reversed[k] = s.reversed[p];
          ++k;
        }
      s.polygons.resize(k);
      if(s.has_texture()) s.polygon_texture.resize(k);
      s.polygon_input.resize(k);
      s.reversed.resize(k);
    }
  }
  if(simplified > 0)
    report.notes.push_back("repair: " + count_of(simplified, "face", "faces") + " lost a repeated consecutive vertex");
  if(split > 0)
    report.notes.push_back("repair: " + count_of(split, "face", "faces") + " pinched at a repeated vertex split in two or more");
  if(removed > 0)
    report.notes.push_back("repair: " + count_of(removed, "face", "faces") + " with fewer than three distinct vertices removed");
  if(duplicates > 0)
    report.notes.push_back("repair: " + count_of(duplicates, "duplicate face", "duplicate faces") + " removed");
  report.removed_faces += removed + duplicates;
  report.split_faces += split;
  report.repaired += simplified + split + removed + duplicates;
  if(s.polygons.empty())
  {
    error = "no face is left after removing the degenerate ones";
    return ERROR_EMPTY_MESH;
  }
  return OK;
}

// ---------------------------------------------------------------------------------------------
// Edges, orientation, manifoldness

struct Soup_edges
{
  // for each polygon corner (offset[p] + i, the edge from corner i to i+1): the corner across
  // the edge in the other polygon (same edge) or -1 if none / non-manifold
  std::vector<std::size_t> offset;
  std::vector<std::size_t> across;
  std::vector<char> same_direction;   // the other polygon runs the edge in the same direction
  std::size_t boundary_edges = 0;
  std::size_t non_manifold_edges = 0;
  std::pair<std::size_t, std::size_t> first_non_manifold{0, 0};
  std::size_t first_non_manifold_faces = 0;

  std::size_t polygon_of(std::size_t corner) const
  {
    return std::size_t(std::upper_bound(offset.begin(), offset.end(), corner) - offset.begin()) - 1;
  }
};

template <class Polygons>
void build_soup_edges(const Polygons& polygons, Soup_edges& e)
{
  const std::size_t none = std::size_t(-1);
  e = Soup_edges();
  e.offset.resize(polygons.size() + 1, 0);
  for(std::size_t p = 0; p < polygons.size(); ++p) e.offset[p + 1] = e.offset[p] + polygons[p].size();
  const std::size_t n = e.offset.back();
  struct Rec { std::size_t a, b, corner; };
  std::vector<Rec> recs;
  recs.reserve(n);
  for(std::size_t p = 0; p < polygons.size(); ++p)
  {
    const std::size_t m = polygons[p].size();
    for(std::size_t i = 0; i < m; ++i)
    {
      const std::size_t u = polygons[p][i], v = polygons[p][(i + 1) % m];
      recs.push_back(Rec{(std::min)(u, v), (std::max)(u, v), e.offset[p] + i});
    }
  }
  std::sort(recs.begin(), recs.end(), [](const Rec& x, const Rec& y) {
    return x.a < y.a || (x.a == y.a && (x.b < y.b || (x.b == y.b && x.corner < y.corner)));
  });
  e.across.assign(n, none);
  e.same_direction.assign(n, 0);
  auto tail = [&](std::size_t corner) {
    const std::size_t p = e.polygon_of(corner);
    return polygons[p][corner - e.offset[p]];
  };
  for(std::size_t i = 0; i < recs.size();)
  {
    std::size_t j = i + 1;
    while(j < recs.size() && recs[j].a == recs[i].a && recs[j].b == recs[i].b) ++j;
    const std::size_t k = j - i;
    if(k == 1) ++e.boundary_edges;
    else if(k == 2)
    {
      const std::size_t c0 = recs[i].corner, c1 = recs[i + 1].corner;
      e.across[c0] = c1;
      e.across[c1] = c0;
      const char same = tail(c0) == tail(c1) ? 1 : 0;
      e.same_direction[c0] = e.same_direction[c1] = same;
    }
    else
    {
      if(e.non_manifold_edges++ == 0)
      {
        e.first_non_manifold = std::make_pair(recs[i].a, recs[i].b);
        e.first_non_manifold_faces = k;
      }
    }
    i = j;
  }
}

// Flips polygons so that neighbours agree, one component of the dual graph at a time. Returns
// the number of edges whose two polygons cannot agree (a non-orientable surface) and fills
// `flip` and `component` (per polygon) and the number of components.
template <class Polygons>
std::size_t orient_soup(const Polygons& polygons, const Soup_edges& e, std::vector<char>& flip,
                        std::vector<std::size_t>& component, std::size_t& components,
                        std::pair<std::size_t, std::size_t>& first_conflict)
{
  const std::size_t none = std::size_t(-1);
  flip.assign(polygons.size(), 0);
  component.assign(polygons.size(), none);
  components = 0;
  std::size_t conflicts = 0;
  std::vector<std::size_t> stack;
  for(std::size_t seed = 0; seed < polygons.size(); ++seed)
  {
    if(component[seed] != none) continue;
    component[seed] = components;
    stack.push_back(seed);
    while(!stack.empty())
    {
      const std::size_t p = stack.back();
      stack.pop_back();
      for(std::size_t c = e.offset[p]; c < e.offset[p + 1]; ++c)
      {
        const std::size_t o = e.across[c];
        if(o == none) continue;
        const std::size_t q = e.polygon_of(o);
        const char want = char(flip[p] ^ e.same_direction[c]);
        if(component[q] == none)
        {
          component[q] = components;
          flip[q] = want;
          stack.push_back(q);
        }
        else if(flip[q] != want && c < o)
        {
          if(conflicts++ == 0)
          {
            const std::size_t m = polygons[p].size(), i = c - e.offset[p];
            first_conflict = std::make_pair(polygons[p][i], polygons[p][(i + 1) % m]);
          }
        }
      }
    }
    ++components;
  }
  return conflicts;
}

// Vertices whose corners form more than one fan (edge-connected through manifold, consistently
// oriented edges). Needs an oriented soup.
template <class Polygons>
std::size_t non_manifold_soup_vertices(const Polygons& polygons, const Soup_edges& e, std::size_t n_points,
                                       std::size_t& first)
{
  const std::size_t none = std::size_t(-1);
  Union_find uf(e.offset.back());
  for(std::size_t p = 0; p < polygons.size(); ++p)
  {
    const std::size_t m = polygons[p].size();
    for(std::size_t i = 0; i < m; ++i)
    {
      const std::size_t c = e.offset[p] + i, o = e.across[c];
      if(o == none || e.same_direction[c]) continue;
      // edge (a -> b) of p at corner i; the other polygon q runs b -> a from corner o
      const std::size_t q = e.polygon_of(o), mq = polygons[q].size(), j = o - e.offset[q];
      uf.unite(c, e.offset[q] + (j + 1) % mq);           // corners at a
      uf.unite(e.offset[p] + (i + 1) % m, o);            // corners at b
    }
  }
  std::vector<std::size_t> root(n_points, none);
  std::vector<char> bad(n_points, 0);
  for(std::size_t p = 0; p < polygons.size(); ++p)
    for(std::size_t i = 0; i < polygons[p].size(); ++i)
    {
      const std::size_t v = polygons[p][i], r = uf.find(e.offset[p] + i);
      if(root[v] == none) root[v] = r;
      else if(root[v] != r) bad[v] = 1;
    }
  std::size_t count = 0;
  first = none;
  for(std::size_t v = 0; v < n_points; ++v)
    if(bad[v])
    {
      if(count++ == 0) first = v;
    }
  return count;
}

inline double signed_volume(const Soup_state& s, const std::vector<std::size_t>& component_polygons,
                            const std::vector<char>& flip)
{
  double volume = 0.;
  for(std::size_t p : component_polygons)
  {
    const auto& q = s.polygons[p];
    const auto& a = s.points[q[0]];
    double v = 0.;
    for(std::size_t i = 1; i + 1 < q.size(); ++i)
    {
      const auto& b = s.points[q[i]];
      const auto& c = s.points[q[i + 1]];
      v += a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0]);
    }
    volume += flip[p] ? -v : v;
  }
  return volume;
}

struct Orientation_visitor : public CGAL::Polygon_mesh_processing::Default_orientation_visitor
{
  std::vector<char>* reversed = nullptr;
  std::vector<std::pair<std::size_t, std::size_t>>* duplicated = nullptr;
  std::vector<std::vector<std::size_t>>* texture = nullptr;  // reversed with the polygons (may be empty)
  // orient_polygon_soup() calls this just before it reverses polygon p with std::reverse()
  void polygon_orientation_reversed(std::size_t p)
  {
    (*reversed)[p] ^= 1;
    if(texture != nullptr && p < texture->size()) std::reverse((*texture)[p].begin(), (*texture)[p].end());
  }
  void duplicated_vertex(std::size_t v, std::size_t copy) { duplicated->push_back(std::make_pair(v, copy)); }
};

// Checks non-manifold edges, orientability and non-manifold vertices; orients the polygons
// (each component agrees with most of its input faces; a closed component faces outward);
// with `repair`, CGAL::Polygon_mesh_processing::orient_polygon_soup() first cuts the soup
// at non-manifold edges and vertices (and a non-orientable surface open).
inline Error_code orient_and_check_manifold(Soup_state& s, const Read_options& options, Read_report& report,
                                            std::string& error)
{
  const std::size_t none = std::size_t(-1);
  for(int attempt = 0; attempt < 2; ++attempt)
  {
    Soup_edges e;
    build_soup_edges(s.polygons, e);
    std::vector<char> flip;
    std::vector<std::size_t> component;
    std::size_t components = 0;
    std::pair<std::size_t, std::size_t> conflict;
    std::size_t conflicts = 0, nm_vertices = 0, first_nm_vertex = none;
    if(e.non_manifold_edges == 0)
    {
      conflicts = orient_soup(s.polygons, e, flip, component, components, conflict);
      if(conflicts == 0)
      {
        // flip a copy to test the vertices
        std::vector<std::vector<std::size_t>> oriented;
        const bool any_flip = std::find(flip.begin(), flip.end(), char(1)) != flip.end();
        if(any_flip)
        {
          oriented = s.polygons;
          for(std::size_t p = 0; p < oriented.size(); ++p)
            if(flip[p]) std::reverse(oriented[p].begin(), oriented[p].end());
          Soup_edges eo;
          build_soup_edges(oriented, eo);
          nm_vertices = non_manifold_soup_vertices(oriented, eo, s.points.size(), first_nm_vertex);
        }
        else
          nm_vertices = non_manifold_soup_vertices(s.polygons, e, s.points.size(), first_nm_vertex);
      }
    }
    const bool clean = e.non_manifold_edges == 0 && conflicts == 0 && nm_vertices == 0;
    if(!clean)
    {
      if(attempt == 1)
      {
        error = "the repair of non-manifold edges and vertices failed";
        return ERROR_NON_MANIFOLD_VERTEX;
      }
      if(!options.repair)
      {
        std::ostringstream o;
        if(e.non_manifold_edges > 0)
        {
          o << count_of(e.non_manifold_edges, "edge", "edges") << " with more than two faces, the first between vertices "
            << s.point_input[e.first_non_manifold.first] << " and " << s.point_input[e.first_non_manifold.second]
            << " (" << e.first_non_manifold_faces << " faces)" << repair_hint();
          error = o.str();
          return ERROR_NON_MANIFOLD_EDGE;
        }
        if(conflicts > 0)
        {
          o << "the surface is not orientable (a Moebius strip or Klein bottle): "
            << count_of(conflicts, "edge", "edges") << " cannot be given consistent orientations, the first between vertices "
            << s.point_input[conflict.first] << " and " << s.point_input[conflict.second]
            << " (Read_options::repair, --repair in ssp_parameterize, cuts it open)";
          error = o.str();
          return ERROR_INCONSISTENT_ORIENTATION;
        }
        o << count_of(nm_vertices, "non-manifold vertex", "non-manifold vertices")
          << " (the faces around it do not form a single fan), the first is vertex "
          << s.point_input[first_nm_vertex] << repair_hint();
        error = o.str();
        return ERROR_NON_MANIFOLD_VERTEX;
      }
      // CGAL cuts the soup where needed
      Orientation_visitor visitor;
      std::vector<std::pair<std::size_t, std::size_t>> duplicated;
      visitor.reversed = &s.reversed;
      visitor.duplicated = &duplicated;
      visitor.texture = &s.polygon_texture;
      const std::size_t nm_edges = e.non_manifold_edges;
      CGAL::Polygon_mesh_processing::orient_polygon_soup(s.points, s.polygons,
                                                         CGAL::parameters::visitor(visitor));
      for(const auto& d : duplicated)
      {
        if(s.point_input.size() <= d.second) s.point_input.resize(d.second + 1, none);
        s.point_input[d.second] = s.point_input[d.first];
      }
      s.point_input.resize(s.points.size(), none);
      std::ostringstream o;
      o << "repair: the faces were cut apart at " << count_of(nm_edges, "non-manifold edge", "non-manifold edges")
        << ", " << count_of(nm_vertices, "non-manifold vertex", "non-manifold vertices")
        << (conflicts > 0 ? " and where the surface was not orientable" : "")
        << " (CGAL::Polygon_mesh_processing::orient_polygon_soup(): "
        << count_of(duplicated.size(), "vertex", "vertices") << " duplicated)";
      report.notes.push_back(o.str());
      report.duplicated_vertices += duplicated.size();
      report.repaired += nm_edges + nm_vertices + conflicts;
      continue;
    }
    // consistent: choose each component's orientation
    if(!options.orient)
    {
      const std::size_t n = std::size_t(std::count(flip.begin(), flip.end(), char(1)));
      if(n > 0)
      {
        // report the first edge whose faces disagree
        for(std::size_t c = 0; c < e.across.size(); ++c)
          if(e.across[c] != none && e.same_direction[c])
          {
            const std::size_t p = e.polygon_of(c), m = s.polygons[p].size(), i = c - e.offset[p];
            error = "neighbouring faces have opposite orientations, the first edge between vertices " +
                    std::to_string(s.point_input[s.polygons[p][i]]) + " and " +
                    std::to_string(s.point_input[s.polygons[p][(i + 1) % m]]) + " (Read_options::orient is off)";
            return ERROR_INCONSISTENT_ORIENTATION;
          }
      }
    }
    std::vector<std::vector<std::size_t>> members(components);
    for(std::size_t p = 0; p < s.polygons.size(); ++p) members[component[p]].push_back(p);
    std::vector<char> closed(components, 1);
    for(std::size_t c = 0; c < e.across.size(); ++c)
      if(e.across[c] == none) closed[component[e.polygon_of(c)]] = 0;
    std::size_t outward = 0;
    for(std::size_t k = 0; k < components; ++k)
    {
      // faces that would differ from the input with the flips as they are, and with all inverted
      std::size_t differ = 0;
      for(std::size_t p : members[k]) differ += std::size_t((flip[p] ^ s.reversed[p]) != 0);
      bool invert = false;
      if(differ != 0)
      {
        if(closed[k])
        {
          invert = signed_volume(s, members[k], flip) < 0.;
          if(invert != (differ > members[k].size() - differ)) ++outward;
        }
        else
          invert = differ > members[k].size() - differ;
      }
      for(std::size_t p : members[k])
      {
        if(invert) flip[p] ^= 1;
        if(flip[p])
        {
          s.reverse_polygon(p);
          s.reversed[p] ^= 1;
        }
      }
    }
    report.reoriented_faces = 0;
    {
      // count input faces (a split face counts once)
      std::vector<std::size_t> faces;
      for(std::size_t p = 0; p < s.polygons.size(); ++p)
        if(s.reversed[p]) faces.push_back(s.polygon_input[p]);
      std::sort(faces.begin(), faces.end());
      report.reoriented_faces = std::size_t(std::unique(faces.begin(), faces.end()) - faces.begin());
    }
    if(report.reoriented_faces > 0)
      report.notes.push_back(count_of(report.reoriented_faces, "face", "faces") + " reoriented to agree with their neighbours" +
                             (outward > 0 ? " (closed components face outward)" : ""));
    report.components = components;
    return OK;
  }
  return OK;
}

// ---------------------------------------------------------------------------------------------
// Triangulation of polygons without new vertices, in the plane of the polygon's Newell normal:
// the triangulation with the best worst triangle (dynamic programming) up to 100 vertices, ear
// clipping up to 1000, a fan beyond; diagonals that are edges already are avoided when possible.

struct Edge_key_hash
{
  std::size_t operator()(const std::pair<std::size_t, std::size_t>& e) const
  {
    return std::hash<std::size_t>()(e.first * 0x9E3779B97F4A7C15ull ^ e.second);
  }
};
typedef std::unordered_set<std::pair<std::size_t, std::size_t>, Edge_key_hash> Edge_set;

inline std::pair<std::size_t, std::size_t> edge_key(std::size_t a, std::size_t b)
{
  return std::make_pair((std::min)(a, b), (std::max)(a, b));
}

// returns false if the polygon was cut as a fan from its first vertex (no normal, or more than
// 1000 vertices: ear clipping is quadratic to cubic)
inline bool triangulate_polygon(const std::vector<std::array<double, 3>>& points, const std::vector<std::size_t>& poly,
                                const Edge_set& edges, std::vector<std::array<std::size_t, 3>>& out)
{
  const std::size_t n = poly.size();
  typedef std::array<double, 3> V;
  auto sub = [](const V& a, const V& b) { return V{a[0] - b[0], a[1] - b[1], a[2] - b[2]}; };
  auto cross = [](const V& a, const V& b) {
    return V{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
  };
  auto dot = [](const V& a, const V& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; };
  V normal = {0., 0., 0.};
  for(std::size_t i = 0; i < n; ++i)
  {
    const V& a = points[poly[i]];
    const V& b = points[poly[(i + 1) % n]];
    normal[0] += (a[1] - b[1]) * (a[2] + b[2]);
    normal[1] += (a[2] - b[2]) * (a[0] + b[0]);
    normal[2] += (a[0] - b[0]) * (a[1] + b[1]);
  }
  const double nn = std::sqrt(dot(normal, normal));
  if(!(nn > 0.) || n > 1000)
  {
    for(std::size_t i = 1; i + 1 < n; ++i) out.push_back({poly[0], poly[i], poly[i + 1]});
    return false;
  }
  for(double& x : normal) x /= nn;
  V u = std::abs(normal[0]) < 0.6 ? V{1., 0., 0.} : V{0., 1., 0.};
  u = cross(normal, u);
  const double un = std::sqrt(dot(u, u));
  for(double& x : u) x /= un;
  const V w = cross(normal, u);
  std::vector<std::array<double, 2>> q(n);
  for(std::size_t i = 0; i < n; ++i)
  {
    const V& p = points[poly[i]];
    q[i] = {dot(p, u), dot(p, w)};  // u x w = normal: the polygon is counterclockwise in (u, w)
  }
  auto orient = [&](std::size_t a, std::size_t b, std::size_t c) {
    return (q[b][0] - q[a][0]) * (q[c][1] - q[a][1]) - (q[b][1] - q[a][1]) * (q[c][0] - q[a][0]);
  };
  auto quality = [&](std::size_t a, std::size_t b, std::size_t c) {
    const V& pa = points[poly[a]];
    const V& pb = points[poly[b]];
    const V& pc = points[poly[c]];
    const V ab = sub(pb, pa), bc = sub(pc, pb), ca = sub(pa, pc);
    const double s = dot(ab, ab) + dot(bc, bc) + dot(ca, ca);
    const V cr = cross(ab, sub(pc, pa));
    return s > 0. ? std::sqrt(dot(cr, cr)) / s : 0.;
  };
  // Polygons of up to 100 vertices: the triangulation whose worst triangle is best (dynamic
  // programming over the diagonals inside the polygon, O(n^3)), so that collinear vertices of
  // CAD polygons do not end up in flat triangles when that can be avoided.
  if(n <= 100)
  {
    auto left = [&](std::size_t a, std::size_t b, std::size_t c) { return orient(a, b, c) > 0.; };
    auto left_on = [&](std::size_t a, std::size_t b, std::size_t c) { return orient(a, b, c) >= 0.; };
    auto in_cone = [&](std::size_t a, std::size_t b) {
      const std::size_t a0 = (a + n - 1) % n, a1 = (a + 1) % n;
      if(left_on(a, a1, a0)) return left(a, b, a0) && left(b, a, a1);
      return !(left_on(a, b, a1) && left_on(b, a, a0));
    };
    auto between = [&](std::size_t a, std::size_t b, std::size_t c) {  // c on segment ab (collinear)
      if(q[a][0] != q[b][0])
        return (q[a][0] <= q[c][0] && q[c][0] <= q[b][0]) || (q[a][0] >= q[c][0] && q[c][0] >= q[b][0]);
      return (q[a][1] <= q[c][1] && q[c][1] <= q[b][1]) || (q[a][1] >= q[c][1] && q[c][1] >= q[b][1]);
    };
    auto intersect = [&](std::size_t a, std::size_t b, std::size_t c, std::size_t d) {
      const double o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a), o4 = orient(c, d, b);
      if(((o1 > 0. && o2 < 0.) || (o1 < 0. && o2 > 0.)) && ((o3 > 0. && o4 < 0.) || (o3 < 0. && o4 > 0.))) return true;
      return (o1 == 0. && between(a, b, c)) || (o2 == 0. && between(a, b, d)) || (o3 == 0. && between(c, d, a)) ||
             (o4 == 0. && between(c, d, b));
    };
    auto is_side = [&](std::size_t a, std::size_t b) { return b == a + 1 || (a == 0 && b == n - 1); };
    std::vector<char> chord(n * n, 0);  // a < b: a side, or a diagonal inside the polygon
    for(std::size_t a = 0; a < n; ++a)
      for(std::size_t b = a + 1; b < n; ++b)
      {
        if(is_side(a, b))
        {
          chord[a * n + b] = 1;
          continue;
        }
        if(poly[a] == poly[b] || !in_cone(a, b) || !in_cone(b, a)) continue;
        bool ok = true;
        for(std::size_t c = 0; c < n && ok; ++c)
        {
          const std::size_t d = (c + 1) % n;
          if(c == a || c == b || d == a || d == b) continue;
          if(intersect(a, b, c, d)) ok = false;
        }
        chord[a * n + b] = ok ? 1 : 0;
      }
    const double unset = -1e300, side = 1e300;
    std::vector<double> score(n * n, unset);
    std::vector<std::size_t> split(n * n, 0);
    for(std::size_t a = 0; a + 1 < n; ++a) score[a * n + a + 1] = side;
    for(std::size_t len = 2; len < n; ++len)
      for(std::size_t a = 0; a + len < n; ++a)
      {
        const std::size_t b = a + len;
        if(!chord[a * n + b]) continue;
        for(std::size_t k = a + 1; k < b; ++k)
        {
          if(!chord[a * n + k] || !chord[k * n + b] || score[a * n + k] == unset || score[k * n + b] == unset) continue;
          if(!(orient(a, k, b) > 0.)) continue;
          double t = quality(a, k, b);
          if(!is_side(a, k) && edges.count(edge_key(poly[a], poly[k])) != 0) t -= 1.;  // an edge already
          if(!is_side(k, b) && edges.count(edge_key(poly[k], poly[b])) != 0) t -= 1.;
          const double s = (std::min)({t, score[a * n + k], score[k * n + b]});
          if(s > score[a * n + b])
          {
            score[a * n + b] = s;
            split[a * n + b] = k;
          }
        }
      }
    if(score[n - 1] != unset)
    {
      std::vector<std::pair<std::size_t, std::size_t>> todo{{0, n - 1}};
      while(!todo.empty())
      {
        const std::size_t a = todo.back().first, b = todo.back().second;
        todo.pop_back();
        if(b == a + 1) continue;
        const std::size_t k = split[a * n + b];
        out.push_back({poly[a], poly[k], poly[b]});
        todo.emplace_back(a, k);
        todo.emplace_back(k, b);
      }
      return true;
    }
  }
  // larger polygons (or no triangulation found): ear clipping, the best ear first
  std::vector<std::size_t> ring(n);
  std::iota(ring.begin(), ring.end(), std::size_t(0));
  std::size_t start = 0;
  while(ring.size() > 3)
  {
    const std::size_t m = ring.size();
    double best = -2.;
    std::size_t best_i = 0;
    for(std::size_t t = 0; t < m; ++t)
    {
      const std::size_t i = (start + t) % m;
      const std::size_t a = ring[(i + m - 1) % m], b = ring[i], c = ring[(i + 1) % m];
      if(!(orient(a, b, c) > 0.)) continue;
      bool empty = true;
      for(std::size_t k = 0; k < m && empty; ++k)
      {
        const std::size_t d = ring[k];
        if(d == a || d == b || d == c || poly[d] == poly[a] || poly[d] == poly[b] || poly[d] == poly[c]) continue;
        if(orient(a, b, d) >= 0. && orient(b, c, d) >= 0. && orient(c, a, d) >= 0.) empty = false;
      }
      if(!empty) continue;
      double score = quality(a, b, c);
      if(edges.count(edge_key(poly[a], poly[c])) != 0) score -= 1.;  // an edge already: last resort
      if(score > best)
      {
        best = score;
        best_i = i;
      }
      if(m > 32 && score > 0.05) break;  // large polygons: the first good ear (equilateral: 0.29)
    }
    if(best == -2.)
    {
      // no ear (numerical trouble): the most convex corner
      double most = -1e300;
      for(std::size_t i = 0; i < m; ++i)
      {
        const double o = orient(ring[(i + m - 1) % m], ring[i], ring[(i + 1) % m]);
        if(o > most)
        {
          most = o;
          best_i = i;
        }
      }
    }
    out.push_back({poly[ring[(best_i + m - 1) % m]], poly[ring[best_i]], poly[ring[(best_i + 1) % m]]});
    ring.erase(ring.begin() + std::ptrdiff_t(best_i));
    start = best_i % ring.size();
  }
  out.push_back({poly[ring[0]], poly[ring[1]], poly[ring[2]]});
  return true;
}

inline Error_code triangulate_soup(Soup_state& s, const Read_options& options, Read_report& report, std::string& error)
{
  Edge_set edges;
  std::size_t polygons = 0, largest = 0;
  for(const auto& poly : s.polygons)
    if(poly.size() > 3)
    {
      ++polygons;
      largest = (std::max)(largest, poly.size());
    }
  if(polygons > 0)
    for(const auto& poly : s.polygons)
      for(std::size_t i = 0; i < poly.size(); ++i) edges.insert(edge_key(poly[i], poly[(i + 1) % poly.size()]));
  if(polygons > 0 && !options.triangulate)
  {
    for(std::size_t p = 0; p < s.polygons.size(); ++p)
      if(s.polygons[p].size() > 3)
      {
        error = face_name(s, s.polygon_input[p]) + " has " + std::to_string(s.polygons[p].size()) +
                " vertices (Read_options::triangulate is off)";
        return ERROR_NON_TRIANGLE_FACE;
      }
  }
  s.triangles.clear();
  s.triangle_input.clear();
  s.triangle_texture.clear();
  s.triangles.reserve(s.polygons.size());
  // the texture coordinate of vertex v in polygon p (the vertices of a polygon are distinct here)
  auto texture_of = [&](std::size_t p, std::size_t v) {
    const auto& poly = s.polygons[p];
    for(std::size_t i = 0; i < poly.size(); ++i)
      if(poly[i] == v) return s.polygon_texture[p][i];
    return std::size_t(-1);
  };
  std::vector<std::array<std::size_t, 3>> tris;
  std::size_t fans = 0;
  for(std::size_t p = 0; p < s.polygons.size(); ++p)
  {
    const auto& poly = s.polygons[p];
    if(poly.size() == 3)
    {
      s.triangles.push_back({poly[0], poly[1], poly[2]});
      s.triangle_input.push_back(s.polygon_input[p]);
      if(s.has_texture())
        s.triangle_texture.push_back({s.polygon_texture[p][0], s.polygon_texture[p][1], s.polygon_texture[p][2]});
      continue;
    }
    tris.clear();
    if(!triangulate_polygon(s.points, poly, edges, tris)) ++fans;
    for(const auto& t : tris)
    {
      s.triangles.push_back(t);
      s.triangle_input.push_back(s.polygon_input[p]);
      if(s.has_texture()) s.triangle_texture.push_back({texture_of(p, t[0]), texture_of(p, t[1]), texture_of(p, t[2])});
      edges.insert(edge_key(t[0], t[2]));
      edges.insert(edge_key(t[0], t[1]));
      edges.insert(edge_key(t[1], t[2]));
    }
  }
  if(polygons > 0)
  {
    report.triangulated_faces = polygons;
    std::ostringstream o;
    o << (largest == 4 ? count_of(polygons, "quad", "quads")
                       : count_of(polygons, "polygon", "polygons") + " (up to " + std::to_string(largest) + " vertices)")
      << " triangulated (no vertex added)";
    report.notes.push_back(o.str());
    if(fans > 0)
      report.notes.push_back(count_of(fans, "polygon", "polygons") +
                             " without a normal or with more than 1000 vertices cut as fans (they may overlap)");
    // a diagonal can meet an edge of other faces: check again
    Soup_edges e;
    build_soup_edges(s.triangles, e);
    if(e.non_manifold_edges > 0)
    {
      error = "triangulating the polygons made " + count_of(e.non_manifold_edges, "edge", "edges") +
              " with more than two faces, the first between vertices " +
              std::to_string(s.point_input[e.first_non_manifold.first]) + " and " +
              std::to_string(s.point_input[e.first_non_manifold.second]) +
              " (a diagonal of a polygon is an edge of other faces)";
      return ERROR_NON_MANIFOLD_EDGE;
    }
  }
  return OK;
}

} // namespace internal
} // namespace Shear_seamless_parameterization
} // namespace CGAL

#endif // CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_IO_INTERNAL_PROCESS_POLYGON_SOUP_H
