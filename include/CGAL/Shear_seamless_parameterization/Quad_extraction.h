// Copyright (c) 2026 The Shear_seamless_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Shear_seamless_parameterization team

#ifndef CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_QUAD_EXTRACTION_H
#define CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_QUAD_EXTRACTION_H

#include <CGAL/Shear_seamless_parameterization/IO/write_text_file.h>
#include <CGAL/Shear_seamless_parameterization/internal/quad_fixed_point.h>

#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <cmath>
#ifdef CGAL_SSP_QUAD_DEBUG
#include <iostream>
#endif
#include <map>
#include <sstream>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace CGAL {
namespace Shear_seamless_parameterization {

/// \ingroup PkgShearSeamlessParameterizationQuads
/// the outcome of `extract_quads()`.
enum class Quad_extraction_status
{
  Ok,                        ///< the quad mesh was built
  Not_integer_grid_map,      ///< a transition is not a quarter-turn rotation plus an integer translation, or the transitions around a vertex do not close (a cone off the integer grid)
  Flipped_triangle,          ///< a UV triangle is not positively oriented (after snapping to the fixed-point grid)
  Out_of_range,              ///< a UV coordinate is not finite or too large (|uv| >= 2^28)
  Non_manifold_input,        ///< the input mesh has a non-manifold vertex or a face that is not a triangle
  Boundary_not_on_iso_line,  ///< an iso-line leaves the surface through a boundary edge: the boundary is not on integer iso-lines
  Trace_failed,              ///< tracing an iso-line did not end at an integer point (inconsistent map)
  Invalid_quad_mesh          ///< the cells do not form a manifold polygon mesh (a cell with a repeated vertex: the grid is too coarse)
};

/// \ingroup PkgShearSeamlessParameterizationQuads
/// options of `extract_quads()`.
struct Quad_extraction_options
{
  /// the largest accepted deviation of a seam transition's translation from an integer and of
  /// a corner UV from its value propagated by the transitions, relative to `max(1, max |uv|)`;
  /// corner UVs within this of an integer are snapped to it
  double integer_tolerance = 1e-7;
};

/// \ingroup PkgShearSeamlessParameterizationQuads
/// what `extract_quads()` found and built. The quad mesh's vertices are numbered as they were
/// added (`Surface_mesh` vertex index `i` is entry `i` of the per-vertex vectors).
struct Quad_extraction_report
{
  Quad_extraction_status status = Quad_extraction_status::Ok;  ///< the outcome
  std::string message;                        ///< a sentence naming the problem (empty on success)
  std::size_t quads = 0;                      ///< faces with 4 sides
  std::size_t other_faces = 0;                ///< faces with another number of sides (none in an integer-grid map)
  std::size_t vertices = 0;                   ///< vertices of the quad mesh
  std::size_t edges = 0;                      ///< edges of the quad mesh (traced iso-line segments)
  std::size_t boundary_loops = 0;             ///< boundary cycles of the quad mesh
  std::size_t components = 0;                 ///< connected components of the quad mesh
  std::size_t seam_edges = 0;                 ///< input edges with a transition other than the identity
  std::size_t points_at_vertices = 0;         ///< quad vertices at input vertices
  std::size_t points_on_edges = 0;            ///< quad vertices inside input edges
  std::size_t points_in_faces = 0;            ///< quad vertices inside input faces
  bool closed = false;                        ///< no boundary
  bool manifold = false;                      ///< a valid manifold polygon mesh (every cell added, one fan per vertex)
  long euler_characteristic = 0;              ///< V - E + F
  long genus = -1;                            ///< from the Euler characteristic, per component summed
  int fraction_bits = 0;                      ///< bits of the fixed-point UV fraction used
  std::vector<int> valence;                   ///< per quad vertex, its number of edges
  std::vector<bool> on_boundary;              ///< per quad vertex, whether it is on the boundary
  std::vector<long> input_vertex;             ///< per quad vertex, the index (in `vertices(tm)` order) of the input vertex it is at, or -1
  std::vector<long> input_edge;               ///< per quad vertex, the index (in `edges(tm)` order) of the input edge it is inside, or -1
  std::vector<std::pair<std::size_t, int>> irregular_vertices;  ///< (quad vertex, valence) for interior vertices of valence != 4 and boundary vertices of valence != 3
  double seconds = 0.;                        ///< run time
  /// whether `status` is `Ok`
  bool ok() const { return status == Quad_extraction_status::Ok; }
};

namespace internal {

template <class TriangleMesh, class CornerUVMap, class Point_3>
class Quad_extractor
{
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef typename GT::vertex_descriptor vertex_descriptor;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;
  typedef typename GT::edge_descriptor edge_descriptor;
  typedef typename GT::face_descriptor face_descriptor;
  typedef Quad_point P;

  struct Port
  {
    std::size_t face;   // the face whose chart the direction is expressed in
    int dir;            // axis direction in that chart
    P start;            // the grid point in that chart
    long to_vertex = -1, to_port = -1;
  };
  struct Grid_vertex
  {
    int kind;           // 0 at a vertex, 1 inside an edge, 2 inside a face
    std::size_t elem;   // vertex, edge or face index
    std::size_t face;   // a face containing it ...
    P p;                // ... and its position in that face's chart
    bool boundary = false;
    P first_a, last_b;        // at a boundary point: the two boundary directions
    std::vector<Port> ports;  // counterclockwise (from the boundary for boundary points)
  };
  struct Fan
  {
    std::vector<std::size_t> corners;       // halfedges (target = the vertex), counterclockwise
    std::vector<Quad_transform> to_corner;  // chart of corner 0 -> chart of corner j
    bool boundary = false;
  };
  typedef std::tuple<int, std::size_t, Quad_fixed, Quad_fixed> Key;

public:
  Quad_extractor(const TriangleMesh& tm, CornerUVMap uv, const Quad_extraction_options& options)
    : tm(tm), uv(uv), options(options)
  {}

  Quad_extraction_report run(CGAL::Surface_mesh<Point_3>& out)
  {
    const auto t0 = std::chrono::steady_clock::now();
    out.clear();
    report = Quad_extraction_report();
    if(index_mesh() && compute_transitions() && build_corner_charts() && find_grid_points() && build_ports() &&
       trace_all())
      build_mesh(out);
    report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return report;
  }

private:
  const TriangleMesh& tm;
  CornerUVMap uv;
  Quad_extraction_options options;
  Quad_extraction_report report;

  std::vector<vertex_descriptor> vlist;
  std::vector<halfedge_descriptor> hlist;
  std::vector<edge_descriptor> elist;
  std::vector<face_descriptor> flist;
  typename boost::property_map<TriangleMesh, CGAL::dynamic_vertex_property_t<std::size_t>>::const_type vindex;
  typename boost::property_map<TriangleMesh, CGAL::dynamic_halfedge_property_t<std::size_t>>::const_type hindex;
  typename boost::property_map<TriangleMesh, CGAL::dynamic_edge_property_t<std::size_t>>::const_type eindex;
  typename boost::property_map<TriangleMesh, CGAL::dynamic_face_property_t<std::size_t>>::const_type findex;

  std::vector<std::array<std::size_t, 3>> face_halfedges;  // halfedge(f), next, next-next
  std::vector<long> h_next, h_prev, h_opp, h_face, h_target;  // -1 for border faces
  std::vector<Quad_transform> transition;  // per halfedge: chart of face(h) -> chart of face(opposite(h))
  std::vector<P> corner;                   // per halfedge: fixed-point UV of target(h) in face(h)
  std::vector<Fan> fans;
  std::vector<long> fan_position;          // per halfedge: its position in its target's fan
  std::vector<Grid_vertex> grid;
  std::map<Key, std::size_t> grid_index;
  Quad_fixed unit = 1;
  double scale = 1.;  // max(1, max |uv|)

  bool fail(Quad_extraction_status s, const std::string& msg)
  {
    report.status = s;
    report.message = msg;
    return false;
  }

  bool index_mesh()
  {
    vindex = get(CGAL::dynamic_vertex_property_t<std::size_t>(), tm);
    hindex = get(CGAL::dynamic_halfedge_property_t<std::size_t>(), tm);
    eindex = get(CGAL::dynamic_edge_property_t<std::size_t>(), tm);
    findex = get(CGAL::dynamic_face_property_t<std::size_t>(), tm);
    for(auto v : vertices(tm)) { put(vindex, v, vlist.size()); vlist.push_back(v); }
    for(auto h : halfedges(tm)) { put(hindex, h, hlist.size()); hlist.push_back(h); }
    for(auto e : edges(tm)) { put(eindex, e, elist.size()); elist.push_back(e); }
    for(auto f : faces(tm)) { put(findex, f, flist.size()); flist.push_back(f); }
    const std::size_t nh = hlist.size();
    h_next.assign(nh, -1); h_prev.assign(nh, -1); h_opp.assign(nh, -1); h_face.assign(nh, -1); h_target.assign(nh, -1);
    for(std::size_t i = 0; i < nh; ++i)
    {
      const halfedge_descriptor h = hlist[i];
      h_opp[i] = long(get(hindex, opposite(h, tm)));
      h_target[i] = long(get(vindex, target(h, tm)));
      if(is_border(h, tm)) continue;
      h_next[i] = long(get(hindex, next(h, tm)));
      h_prev[i] = long(get(hindex, prev(h, tm)));
      h_face[i] = long(get(findex, face(h, tm)));
    }
    face_halfedges.resize(flist.size());
    for(std::size_t f = 0; f < flist.size(); ++f)
    {
      const halfedge_descriptor h = halfedge(flist[f], tm);
      if(next(next(next(h, tm), tm), tm) != h)
        return fail(Quad_extraction_status::Non_manifold_input, "a face is not a triangle");
      face_halfedges[f] = {get(hindex, h), get(hindex, next(h, tm)), get(hindex, next(next(h, tm), tm))};
    }
    double m = 1.;
    for(std::size_t i = 0; i < nh; ++i)
    {
      if(h_face[i] < 0) continue;
      const auto q = get(uv, hlist[i]);
      const double x = double(q.x()), y = double(q.y());
      if(!std::isfinite(x) || !std::isfinite(y))
        return fail(Quad_extraction_status::Out_of_range, "a corner UV is not finite");
      m = (std::max)(m, (std::max)(std::abs(x), std::abs(y)));
    }
    if(m >= double(1 << 28))
      return fail(Quad_extraction_status::Out_of_range, "a corner UV is too large (|uv| >= 2^28)");
    scale = m;
    // |fixed| < 2^60 for every point of a trace in any chart (|uv| <= m, translations <= 2 m):
    // fraction bits S with 4 (m + 2) 2^S <= 2^60
    int bits = 0;
    while(double(1LL << bits) < 4. * (m + 2.)) ++bits;
    report.fraction_bits = 60 - bits;
    unit = Quad_fixed(1) << report.fraction_bits;
    return true;
  }

  bool is_interior_halfedge(std::size_t h) const { return h_face[h] >= 0 && h_face[std::size_t(h_opp[h])] >= 0; }

  std::pair<double, double> uv_of(std::size_t h) const
  {
    const auto q = get(uv, hlist[h]);
    return {double(q.x()), double(q.y())};
  }

  bool compute_transitions()
  {
    const std::size_t nh = hlist.size();
    transition.assign(nh, Quad_transform());
    const double tol = options.integer_tolerance * scale;
    for(std::size_t h = 0; h < nh; ++h)
    {
      if(!is_interior_halfedge(h)) continue;
      const std::size_t o = std::size_t(h_opp[h]);
      if(o < h) { transition[h] = transition[o].inverse(); continue; }
      // h: a -> b in f; o: b -> a in g
      const auto fa = uv_of(std::size_t(h_prev[h])), fb = uv_of(h);
      const auto ga = uv_of(o), gb = uv_of(std::size_t(h_prev[o]));
      const double ex = fb.first - fa.first, ey = fb.second - fa.second;
      const double gx = gb.first - ga.first, gy = gb.second - ga.second;
      // rotation k: g = i^k e
      const double ang = std::atan2(ex * gy - ey * gx, ex * gx + ey * gy);
      const int k = quad_mod4(int(std::lround(ang / (M_PI / 2))));
      auto rot = [](double x, double y, int r) -> std::pair<double, double> {
        switch(r) { case 0: return {x, y}; case 1: return {-y, x}; case 2: return {-x, -y}; default: return {y, -x}; }
      };
      const auto re = rot(ex, ey, k);
      const double len = std::hypot(ex, ey);
      if(!(std::hypot(re.first - gx, re.second - gy) <= 1e-6 * len + tol))
        return fail(Quad_extraction_status::Not_integer_grid_map,
                    "an edge's two UV copies differ by more than a quarter-turn rotation (not seamless)");
      const auto ra = rot(fa.first, fa.second, k), rb = rot(fb.first, fb.second, k);
      const double tx = ga.first - ra.first, ty = ga.second - ra.second;
      const double tx2 = gb.first - rb.first, ty2 = gb.second - rb.second;
      const double itx = std::round(tx), ity = std::round(ty);
      if(!(std::abs(tx - itx) <= tol && std::abs(ty - ity) <= tol && std::abs(tx2 - itx) <= tol &&
           std::abs(ty2 - ity) <= tol))
      {
        std::ostringstream s;
        s << "a seam transition's translation (" << tx << ", " << ty << ") is not an integer vector";
        return fail(Quad_extraction_status::Not_integer_grid_map, s.str());
      }
      transition[h] = Quad_transform{k, P{Quad_fixed(itx) * unit, Quad_fixed(ity) * unit}};
      if(!transition[h].is_identity()) ++report.seam_edges;
    }
    return true;
  }

  P snap(std::size_t h) const
  {
    const auto q = uv_of(h);
    auto one = [&](double x) -> Quad_fixed {
      const double r = std::round(x);
      if(std::abs(x - r) <= 1e-9 * scale) return Quad_fixed(r) * unit;
      return Quad_fixed(std::llround(std::ldexp(x, report.fraction_bits)));
    };
    return P{one(q.first), one(q.second)};
  }

  // the fans of all vertices, and the corner UVs propagated around each from one snapped corner
  bool build_corner_charts()
  {
    const std::size_t nh = hlist.size();
    corner.assign(nh, P());
    fan_position.assign(nh, -1);
    fans.assign(vlist.size(), Fan());
    std::vector<std::size_t> incoming_count(vlist.size(), 0);
    std::vector<long> start(vlist.size(), -1);
    std::vector<int> border_starts(vlist.size(), 0);
    for(std::size_t h = 0; h < nh; ++h)
    {
      if(h_face[h] < 0) continue;
      const std::size_t v = std::size_t(h_target[h]);
      ++incoming_count[v];
      const std::size_t out = std::size_t(h_next[h]);  // v -> w
      if(h_face[std::size_t(h_opp[out])] < 0) { start[v] = long(h); ++border_starts[v]; }
      else if(start[v] < 0 && border_starts[v] == 0) start[v] = long(h);
    }
    const double tol = options.integer_tolerance * scale;
    for(std::size_t v = 0; v < vlist.size(); ++v)
    {
      if(start[v] < 0) continue;  // isolated vertex
      if(border_starts[v] > 1)
        return fail(Quad_extraction_status::Non_manifold_input, "a vertex has more than one boundary fan");
      Fan& fan = fans[v];
      fan.boundary = border_starts[v] == 1;
      std::size_t h = std::size_t(start[v]);
      Quad_transform m;
      for(;;)
      {
        fan_position[h] = long(fan.corners.size());
        fan.corners.push_back(h);
        fan.to_corner.push_back(m);
        if(fan.corners.size() > incoming_count[v]) break;
        const std::size_t o = std::size_t(h_opp[h]);
        if(h_face[o] < 0) break;  // end of a boundary fan
        m = transition[h].after(m);
        h = std::size_t(h_prev[o]);
        if(h == std::size_t(start[v]))
        {
          if(!m.is_identity())
          {
            // around a cone the transitions close up to a rotation about the cone: its corner
            // must be a fixed point of that rotation, checked below after snapping
          }
          break;
        }
      }
      if(fan.corners.size() != incoming_count[v])
        return fail(Quad_extraction_status::Non_manifold_input, "a vertex is not manifold (more than one fan of faces)");
      const P c0 = snap(fan.corners[0]);
      for(std::size_t j = 0; j < fan.corners.size(); ++j)
      {
        const std::size_t hj = fan.corners[j];
        corner[hj] = fan.to_corner[j].apply(c0);
        const auto q = uv_of(hj);
        if(!(std::abs(std::ldexp(double(corner[hj].x), -report.fraction_bits) - q.first) <= tol &&
             std::abs(std::ldexp(double(corner[hj].y), -report.fraction_bits) - q.second) <= tol))
          return fail(Quad_extraction_status::Not_integer_grid_map,
                      "a corner UV differs from its copy across a seam by more than the transition");
      }
      if(!fan.boundary)
      {
        const std::size_t last = fan.corners.back();
        if(transition[last].after(fan.to_corner.back()).apply(c0) != c0)
          return fail(Quad_extraction_status::Not_integer_grid_map,
                      "the transitions around a vertex do not fix it: a cone is not at an integer point");
      }
    }
    for(std::size_t f = 0; f < flist.size(); ++f)
    {
      const auto& fh = face_halfedges[f];
      if(quad_cross(quad_sub(corner[fh[1]], corner[fh[0]]), quad_sub(corner[fh[2]], corner[fh[0]])) <= 0)
        return fail(Quad_extraction_status::Flipped_triangle, "a UV triangle is degenerate or flipped");
    }
    return true;
  }

  bool is_integer(const P& p) const { return p.x % unit == 0 && p.y % unit == 0; }

  std::size_t canonical_halfedge(std::size_t e) const
  {
    std::size_t h = get(hindex, halfedge(elist[e], tm));
    if(h_face[h] < 0) h = std::size_t(h_opp[h]);
    return h;
  }
  std::size_t edge_of(std::size_t h) const { return get(eindex, edge(hlist[h], tm)); }

  std::size_t add_grid_point(int kind, std::size_t elem, std::size_t face, const P& p)
  {
    const Key key(kind, elem, kind == 0 ? 0 : p.x / unit, kind == 0 ? 0 : p.y / unit);
    grid_index.emplace(key, grid.size());
    Grid_vertex g;
    g.kind = kind;
    g.elem = elem;
    g.face = face;
    g.p = p;
    grid.push_back(g);
    return grid.size() - 1;
  }

  bool find_grid_points()
  {
    for(std::size_t v = 0; v < vlist.size(); ++v)
    {
      if(fans[v].corners.empty()) continue;
      const std::size_t h = fans[v].corners[0];
      if(is_integer(corner[h]))
      {
        add_grid_point(0, v, std::size_t(h_face[h]), corner[h]);
        ++report.points_at_vertices;
      }
    }
    for(std::size_t e = 0; e < elist.size(); ++e)
    {
      const std::size_t h = canonical_halfedge(e);
      const P a = corner[std::size_t(h_prev[h])], b = corner[h];
      const P d = quad_sub(b, a);
      auto floor_div = [](Quad_fixed x, Quad_fixed u) { return x >= 0 ? x / u : -((-x + u - 1) / u); };
      if(d.x == 0 && d.y == 0) continue;
      const bool by_x = std::abs(d.x) >= std::abs(d.y);
      // integer values of the dominant coordinate strictly between the endpoints
      const Quad_fixed lo = by_x ? (std::min)(a.x, b.x) : (std::min)(a.y, b.y);
      const Quad_fixed hi = by_x ? (std::max)(a.x, b.x) : (std::max)(a.y, b.y);
      for(Quad_fixed i = floor_div(lo, unit) + 1; i * unit < hi; ++i)
      {
        if(i * unit <= lo) continue;
        // the other coordinate at dominant coordinate i: a_o + (i unit - a_d) d_o / d_d
        const Quad_wide num = Quad_wide(i * unit - (by_x ? a.x : a.y)) * (by_x ? d.y : d.x);
        const Quad_wide den = by_x ? d.x : d.y;
        if(num % den != 0) continue;
        const Quad_wide other = Quad_wide(by_x ? a.y : a.x) + num / den;
        if(other % unit != 0) continue;
        const P p = by_x ? P{i * unit, Quad_fixed(other)} : P{Quad_fixed(other), i * unit};
        add_grid_point(1, e, std::size_t(h_face[h]), p);
        ++report.points_on_edges;
      }
    }
    for(std::size_t f = 0; f < flist.size(); ++f)
    {
      const auto& fh = face_halfedges[f];
      const P c[3] = {corner[fh[0]], corner[fh[1]], corner[fh[2]]};
      auto floor_div = [](Quad_fixed x, Quad_fixed u) { return x >= 0 ? x / u : -((-x + u - 1) / u); };
      const Quad_fixed x0 = floor_div((std::min)({c[0].x, c[1].x, c[2].x}), unit);
      const Quad_fixed x1 = floor_div((std::max)({c[0].x, c[1].x, c[2].x}), unit);
      const Quad_fixed y0 = floor_div((std::min)({c[0].y, c[1].y, c[2].y}), unit);
      const Quad_fixed y1 = floor_div((std::max)({c[0].y, c[1].y, c[2].y}), unit);
      for(Quad_fixed y = y0; y <= y1; ++y)
        for(Quad_fixed x = x0; x <= x1; ++x)
        {
          const P p{x * unit, y * unit};
          bool inside = true;
          for(int j = 0; j < 3 && inside; ++j)
            inside = quad_cross(quad_sub(c[j], c[(j + 2) % 3]), quad_sub(p, c[(j + 2) % 3])) > 0;
          if(!inside) continue;
          add_grid_point(2, f, f, p);
          ++report.points_in_faces;
        }
    }
    return true;
  }

  // the owned axis directions of a sector, counterclockwise from a
  void add_sector_ports(Grid_vertex& g, std::size_t face, const P& start, const P& a, const P& b, bool closed)
  {
    std::vector<std::pair<double, int>> dirs;
    for(int d = 0; d < 4; ++d)
      if(quad_in_sector(a, b, d, closed)) dirs.emplace_back(quad_angle_from(a, d), d);
    std::sort(dirs.begin(), dirs.end());
    for(const auto& d : dirs)
    {
      Port port;
      port.face = face;
      port.dir = d.second;
      port.start = start;
      g.ports.push_back(port);
    }
  }

  bool build_ports()
  {
    for(Grid_vertex& g : grid)
    {
      if(g.kind == 0)
      {
        const Fan& fan = fans[g.elem];
        g.boundary = fan.boundary;
        for(std::size_t j = 0; j < fan.corners.size(); ++j)
        {
          const std::size_t h = fan.corners[j];
          const P c = corner[h];
          const P a = quad_sub(corner[std::size_t(h_next[h])], c), b = quad_sub(corner[std::size_t(h_prev[h])], c);
          if(j == 0) g.first_a = a;
          g.last_b = b;
          add_sector_ports(g, std::size_t(h_face[h]), c, a, b, fan.boundary && j + 1 == fan.corners.size());
        }
      }
      else if(g.kind == 1)
      {
        const std::size_t h = canonical_halfedge(g.elem), o = std::size_t(h_opp[h]);
        g.boundary = h_face[o] < 0;
        const P a = quad_sub(corner[h], corner[std::size_t(h_prev[h])]);
        g.first_a = a;
        g.last_b = P{-a.x, -a.y};
        add_sector_ports(g, std::size_t(h_face[h]), g.p, a, P{-a.x, -a.y}, g.boundary);
        if(!g.boundary)
        {
          const P ao = quad_sub(corner[o], corner[std::size_t(h_prev[o])]);
          add_sector_ports(g, std::size_t(h_face[o]), transition[h].apply(g.p), ao, P{-ao.x, -ao.y}, false);
        }
      }
      else
      {
        for(int d = 0; d < 4; ++d)
        {
          Port port;
          port.face = g.face;
          port.dir = d;
          port.start = g.p;
          g.ports.push_back(port);
        }
      }
      if(g.boundary)
      {
        // the boundary runs along iso-lines: the first and last directions are the boundary's
        auto along = [](const P& v, int d) {
          const P dv = quad_axis(d, 1);
          return quad_cross(v, dv) == 0 && quad_dot(v, dv) > 0;
        };
        if(g.ports.size() < 2 || !along(g.first_a, g.ports.front().dir) || !along(g.last_b, g.ports.back().dir))
          return fail(Quad_extraction_status::Boundary_not_on_iso_line,
                      "the boundary is not on integer iso-lines at an integer point of it");
      }
    }
    return true;
  }

  // the port of grid vertex gi for direction d in the chart of face f (a direction in the
  // closed sector of f at the point), or -1
  long find_port(std::size_t gi, std::size_t f, int d) const
  {
    const Grid_vertex& g = grid[gi];
    for(std::size_t i = 0; i < g.ports.size(); ++i)
      if(g.ports[i].face == f && g.ports[i].dir == d) return long(i);
    // along the sector's closing edge: owned by the face across it
    const auto& fh = face_halfedges[f];
    for(int j = 0; j < 3; ++j)
    {
      const std::size_t h = fh[std::size_t(j)];
      bool crossing = false;
      if(g.kind == 0) crossing = std::size_t(h_target[h]) == g.elem;  // closing edge of the corner at target(h)
      else if(g.kind == 1) crossing = edge_of(h) == g.elem;
      if(!crossing || !is_interior_halfedge(h)) continue;
      const std::size_t f2 = std::size_t(h_face[std::size_t(h_opp[h])]);
      const int d2 = transition[h].apply_direction(d);
      for(std::size_t i = 0; i < g.ports.size(); ++i)
        if(g.ports[i].face == f2 && g.ports[i].dir == d2) return long(i);
    }
    return -1;
  }

  // locates integer point t of face f's closed triangle as a grid vertex
  long locate(std::size_t f, const P& t) const
  {
    const auto& fh = face_halfedges[f];
    for(int j = 0; j < 3; ++j)
      if(corner[fh[std::size_t(j)]] == t)
      {
        const auto it = grid_index.find(Key(0, std::size_t(h_target[fh[std::size_t(j)]]), 0, 0));
        return it == grid_index.end() ? -1 : long(it->second);
      }
    for(int j = 0; j < 3; ++j)
    {
      const std::size_t h = fh[std::size_t(j)];
      const P a = corner[std::size_t(h_prev[h])];
      if(quad_cross(quad_sub(corner[h], a), quad_sub(t, a)) != 0) continue;
      const std::size_t e = edge_of(h);
      const P tc = canonical_halfedge(e) == h ? t : transition[h].apply(t);
      const auto it = grid_index.find(Key(1, e, tc.x / unit, tc.y / unit));
      return it == grid_index.end() ? -1 : long(it->second);
    }
    const auto it = grid_index.find(Key(2, f, t.x / unit, t.y / unit));
    return it == grid_index.end() ? -1 : long(it->second);
  }

  // traces the iso-line of one port to the next integer point
  bool trace(std::size_t gi, std::size_t pi)
  {
    Port& port = grid[gi].ports[pi];
    std::size_t f = port.face;
    int d = port.dir;
    P t = quad_add(port.start, quad_axis(d, unit));
    const std::size_t max_steps = 4 * flist.size() + 16;
    for(std::size_t step = 0; step < max_steps; ++step)
    {
      const auto& fh = face_halfedges[f];
      const P c[3] = {corner[fh[0]], corner[fh[1]], corner[fh[2]]};
      bool inside = true;
      for(int j = 0; j < 3 && inside; ++j)
        inside = quad_cross(quad_sub(c[j], c[(j + 2) % 3]), quad_sub(t, c[(j + 2) % 3])) >= 0;
      if(inside)
      {
        const long to = locate(f, t);
        if(to < 0) return fail(Quad_extraction_status::Trace_failed, "an iso-line ends at an unknown integer point");
        const long tp = find_port(std::size_t(to), f, quad_mod4(d + 2));
        if(tp < 0)
          return fail(Quad_extraction_status::Trace_failed, "an iso-line arrives at an integer point from no direction of it");
        port.to_vertex = to;
        port.to_port = tp;
        return true;
      }
      const P dv = quad_axis(d, 1);
      int side[3];
      for(int i = 0; i < 3; ++i) side[i] = quad_sign(quad_cross(dv, quad_sub(c[i], t)));
      const int zeros = (side[0] == 0) + (side[1] == 0) + (side[2] == 0);
      int exit_vertex = -1, exit_edge = -1;  // corner index / edge index j (halfedge fh[j], from c[j-1] to c[j])
      auto leaving = [&](int j) { return quad_sign(quad_cross(quad_sub(c[j], c[(j + 2) % 3]), dv)) < 0; };
      if(zeros == 2)
      {
        int a = -1, b = -1;
        for(int i = 0; i < 3; ++i)
          if(side[i] == 0) (a < 0 ? a : b) = i;
        exit_vertex = quad_dot(dv, quad_sub(c[a], c[b])) > 0 ? a : b;
      }
      else if(zeros == 1)
      {
        const int k = side[0] == 0 ? 0 : (side[1] == 0 ? 1 : 2);
        const int a = (k + 1) % 3, b = (k + 2) % 3;
        if(side[a] == side[b])
          return fail(Quad_extraction_status::Trace_failed, "an iso-line touches a triangle at a vertex only");
        const int j = (k + 2) % 3;  // the edge from c[k+1] to c[k+2]
        if(leaving(j)) exit_edge = j;
        else exit_vertex = k;
      }
      else if(zeros == 0)
      {
        for(int j = 0; j < 3; ++j)
          if(side[(j + 2) % 3] != side[j] && leaving(j)) exit_edge = j;
      }
      if(exit_edge >= 0)
      {
        const std::size_t h = fh[std::size_t(exit_edge)];
        if(!is_interior_halfedge(h))
          return fail(Quad_extraction_status::Boundary_not_on_iso_line,
                      "an iso-line leaves the surface through the boundary: the boundary is not on integer iso-lines");
        t = transition[h].apply(t);
        d = transition[h].apply_direction(d);
        f = std::size_t(h_face[std::size_t(h_opp[h])]);
        continue;
      }
      if(exit_vertex < 0) return fail(Quad_extraction_status::Trace_failed, "an iso-line misses a triangle");
      // through a vertex: on to the face of its fan whose sector holds the direction
      const std::size_t hv = fh[std::size_t(exit_vertex)];
      const Fan& fan = fans[std::size_t(h_target[hv])];
      const std::size_t j0 = std::size_t(fan_position[hv]);
      const Quad_transform back = fan.to_corner[j0].inverse();
      bool found = false;
      for(std::size_t j = 0; j < fan.corners.size() && !found; ++j)
      {
        if(j == j0) continue;
        const Quad_transform m = fan.to_corner[j].after(back);
        const int dj = m.apply_direction(d);
        const std::size_t h = fan.corners[j];
        const P cj = corner[h];
        if(!quad_in_sector(quad_sub(corner[std::size_t(h_next[h])], cj), quad_sub(corner[std::size_t(h_prev[h])], cj), dj,
                           fan.boundary && j + 1 == fan.corners.size()))
          continue;
        t = m.apply(t);
        d = dj;
        f = std::size_t(h_face[h]);
        found = true;
      }
      if(!found && fan.boundary)
        return fail(Quad_extraction_status::Boundary_not_on_iso_line,
                    "an iso-line leaves the surface at a boundary vertex: the boundary is not on integer iso-lines");
      if(!found) return fail(Quad_extraction_status::Trace_failed, "an iso-line through a vertex finds no face to go on in");
    }
    return fail(Quad_extraction_status::Trace_failed, "an iso-line does not end (a map that is not locally injective?)");
  }

  bool trace_all()
  {
    for(std::size_t gi = 0; gi < grid.size(); ++gi)
      for(std::size_t pi = 0; pi < grid[gi].ports.size(); ++pi)
        if(!trace(gi, pi)) return false;
    for(std::size_t gi = 0; gi < grid.size(); ++gi)
      for(std::size_t pi = 0; pi < grid[gi].ports.size(); ++pi)
      {
        const Port& p = grid[gi].ports[pi];
        const Port& q = grid[std::size_t(p.to_vertex)].ports[std::size_t(p.to_port)];
        if(q.to_vertex != long(gi) || q.to_port != long(pi))
          return fail(Quad_extraction_status::Trace_failed, "the iso-lines traced from both ends of a segment disagree");
      }
    return true;
  }

  Point_3 position(const Grid_vertex& g) const
  {
    if(g.kind == 0) return get(CGAL::vertex_point, tm, vlist[g.elem]);
    const auto& fh = face_halfedges[g.face];
    double x[3], y[3];
    for(int i = 0; i < 3; ++i)
    {
      x[i] = double(corner[fh[std::size_t(i)]].x - g.p.x);
      y[i] = double(corner[fh[std::size_t(i)]].y - g.p.y);
    }
    // barycentric weight of corner i: area of the triangle (p, c[i+1], c[i+2])
    double w[3], sum = 0.;
    for(int i = 0; i < 3; ++i)
    {
      const int a = (i + 1) % 3, b = (i + 2) % 3;
      w[i] = (std::max)(0., x[a] * y[b] - y[a] * x[b]);
      sum += w[i];
    }
    double px = 0, py = 0, pz = 0;
    for(int i = 0; i < 3; ++i)
    {
      const auto q = get(CGAL::vertex_point, tm, vlist[std::size_t(h_target[fh[std::size_t(i)]])]);
      const double wi = sum > 0 ? w[i] / sum : 1. / 3.;
      px += wi * double(q.x());
      py += wi * double(q.y());
      pz += wi * double(q.z());
    }
    return Point_3(px, py, pz);
  }

  void build_mesh(CGAL::Surface_mesh<Point_3>& out)
  {
    typedef typename CGAL::Surface_mesh<Point_3>::Vertex_index Out_vertex;
    std::vector<Out_vertex> ov;
    report.vertices = grid.size();
    for(const Grid_vertex& g : grid)
    {
      ov.push_back(out.add_vertex(position(g)));
      report.valence.push_back(int(g.ports.size()));
      report.on_boundary.push_back(g.boundary);
      report.input_vertex.push_back(g.kind == 0 ? long(g.elem) : -1);
      report.input_edge.push_back(g.kind == 1 ? long(g.elem) : -1);
      report.edges += g.ports.size();
    }
    report.edges /= 2;
    long valence_one = -1;  // an interior quad vertex with one edge: its cell repeats a vertex
    for(std::size_t i = 0; i < grid.size(); ++i)
    {
      const int val = report.valence[i];
      if(grid[i].boundary ? val != 3 : val != 4) report.irregular_vertices.emplace_back(i, val);
      if(!grid[i].boundary && val < 2 && valence_one < 0) valence_one = long(i);
    }
    std::vector<std::vector<char>> visited(grid.size());
    for(std::size_t i = 0; i < grid.size(); ++i) visited[i].assign(grid[i].ports.size(), 0);
    bool all_added = true;
    std::size_t faces_added = 0;
    for(std::size_t gi = 0; gi < grid.size(); ++gi)
      for(std::size_t pi = 0; pi < grid[gi].ports.size(); ++pi)
      {
        if(visited[gi][pi]) continue;
        std::vector<Out_vertex> loop;
        bool hole = false;
        std::size_t g = gi, p = pi;
        while(!visited[g][p])
        {
          visited[g][p] = 1;
          loop.push_back(ov[g]);
          const Port& port = grid[g].ports[p];
          const std::size_t g2 = std::size_t(port.to_vertex), p2 = std::size_t(port.to_port);
          if(grid[g2].boundary && p2 == 0) hole = true;
          const std::size_t n2 = grid[g2].ports.size();
          g = g2;
          p = (p2 + n2 - 1) % n2;
        }
        if(hole) { ++report.boundary_loops; continue; }
        if(loop.size() == 4) ++report.quads;
        else ++report.other_faces;
        std::vector<Out_vertex> sorted = loop;
        std::sort(sorted.begin(), sorted.end());
        if(loop.size() < 3 || std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end() ||
           out.add_face(loop) == CGAL::Surface_mesh<Point_3>::null_face())
        {
          all_added = false;
#ifdef CGAL_SSP_QUAD_DEBUG
          std::cerr << "  refused cell of " << loop.size() << " vertices"
                    << (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end() ? " (repeated)" : " (add_face)") << ":";
          for(auto v : loop)
          {
            const Grid_vertex& gv = grid[std::size_t(v)];
            std::cerr << " [" << std::size_t(v) << " kind " << gv.kind << " elem " << gv.elem << " val " << gv.ports.size() << " at " << position(gv);
            if(gv.kind == 0)
            {
              double sum = 0.;
              int nf = 0;
              for(auto hh : CGAL::halfedges_around_target(halfedge(vlist[gv.elem], tm), tm))
              {
                if(is_border(hh, tm)) continue;
                const std::size_t i0 = get(hindex, hh), i1 = get(hindex, next(hh, tm)), i2 = get(hindex, prev(hh, tm));
                const double ax = double(corner[i1].x - corner[i0].x), ay = double(corner[i1].y - corner[i0].y);
                const double bx = double(corner[i2].x - corner[i0].x), by = double(corner[i2].y - corner[i0].y);
                sum += std::atan2(ax * by - ay * bx, ax * bx + ay * by);
                ++nf;
              }
              std::cerr << " angle sum " << sum * 180. / M_PI << " over " << nf << " faces";
            }
            std::cerr << "]";
          }
          std::cerr << "\n";
#endif
        }
        else
          ++faces_added;
      }
    report.manifold = all_added;
    if(all_added)
      for(auto v : out.vertices())
        if(std::size_t(out.degree(v)) != grid[std::size_t(v)].ports.size()) report.manifold = false;
    report.closed = report.boundary_loops == 0;
    report.euler_characteristic = long(report.vertices) - long(report.edges) + long(report.quads + report.other_faces);
    // components: union over the traced edges
    std::vector<std::size_t> parent(grid.size());
    for(std::size_t i = 0; i < parent.size(); ++i) parent[i] = i;
    auto find = [&](std::size_t x) {
      while(parent[x] != x) x = parent[x] = parent[parent[x]];
      return x;
    };
    for(std::size_t gi = 0; gi < grid.size(); ++gi)
      for(const Port& p : grid[gi].ports) parent[find(gi)] = find(std::size_t(p.to_vertex));
    for(std::size_t i = 0; i < parent.size(); ++i) report.components += find(i) == i;
    const long twice_genus = 2 * long(report.components) - report.euler_characteristic - long(report.boundary_loops);
    report.genus = twice_genus % 2 == 0 ? twice_genus / 2 : -1;
    if(!report.manifold && valence_one >= 0)
    {
      const Grid_vertex& g = grid[std::size_t(valence_one)];
      std::ostringstream s;
      s << "the cells do not form a manifold polygon mesh: quad vertex " << valence_one;
      if(g.kind == 0) s << " (input vertex " << g.elem << ")";
      s << " has valence " << report.valence[std::size_t(valence_one)]
        << " (a UV angle sum of at most 90 degrees: a cone of index 3, or a one-ring the map winds otherwise than a"
           " seamless map of its cones would)";
      fail(Quad_extraction_status::Invalid_quad_mesh, s.str());
    }
    else if(!report.manifold)
      fail(Quad_extraction_status::Invalid_quad_mesh,
           "the cells do not form a manifold polygon mesh (a cell with a repeated vertex: the grid is too coarse for the surface)");
  }
};

} // namespace internal

/// \ingroup PkgShearSeamlessParameterizationQuads
/// extracts the quad mesh of an integer-grid map, after QEx \cgalCite{ebke2013qex}: its vertices
/// are the integer points of the map on the surface (at vertices, inside edges, inside faces),
/// its edges the integer iso-line segments between them, traced through the triangles and
/// across seams with the transition functions, its faces the unit cells, with 3D positions by
/// barycentric interpolation. The map must be an integer-grid map: across every edge the two
/// UV copies differ by `uv' = i^k uv + t` with integer `t` (seams are found from the UVs, no
/// seam map is needed), cones are at integer points, the boundary is on integer iso-lines and
/// every UV triangle is positively oriented. UVs are snapped to a fixed-point grid (integer
/// within `1e-9 max(1, max |uv|)`, otherwise 2^-S with S about 60 - log2(max |uv|)) and every
/// predicate is exact, so points on edges and vertices and iso-lines through vertices are
/// handled without tolerances and no cell is lost.
/// \tparam TriangleMesh a model of `FaceListGraph` and `HalfedgeListGraph` with triangle faces
///         and an internal vertex point map
/// \tparam CornerUVMap a model of `ReadablePropertyMap` with
///         `boost::graph_traits<TriangleMesh>::%halfedge_descriptor` as key type and a 2D point
///         as value type: the UV of the corner at `target(h)` in `face(h)`
/// \tparam Point_3 the point type of the quad mesh
/// \param tm the triangle mesh
/// \param uv the corner UVs, an integer-grid map
/// \param quads receives the quad mesh (cleared first), oriented like `tm`
/// \param options the tolerances
/// \return the report; on failure `quads` may hold a partial mesh
template <class TriangleMesh, class CornerUVMap, class Point_3>
Quad_extraction_report extract_quads(const TriangleMesh& tm, CornerUVMap uv, CGAL::Surface_mesh<Point_3>& quads,
                                     const Quad_extraction_options& options = Quad_extraction_options())
{
  internal::Quad_extractor<TriangleMesh, CornerUVMap, Point_3> extractor(tm, uv, options);
  return extractor.run(quads);
}

/// \ingroup PkgShearSeamlessParameterizationQuads
/// counts the quad vertices whose valence is not the one the cones ask for: at an input vertex
/// `v` `4 - index(v)` inside and `3 - index(v)` on the boundary, elsewhere 4 and 3. It is 0 for
/// the integer-grid map of a locally injective seamless map whose cones are `cone_index`; a map
/// that winds a vertex by a full turn (flip-free, not locally injective,
/// `Parameterization_report::wound_vertices`) gives that vertex and its cone other valences.
/// \tparam TriangleMesh a model of `VertexListGraph`
/// \tparam VertexIndexMap a `ReadablePropertyMap` from vertices to `int` (e.g. `"v:cone_index"`)
/// \param tm the mesh the quads were extracted from
/// \param cone_index the cones
/// \param extraction the extraction's report (valences and where the quad vertices are)
template <class TriangleMesh, class VertexIndexMap>
std::size_t count_valences_off_cones(const TriangleMesh& tm, VertexIndexMap cone_index, const Quad_extraction_report& extraction)
{
  std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor> vlist(vertices(tm).begin(), vertices(tm).end());
  std::size_t off = 0;
  for(std::size_t i = 0; i < extraction.valence.size() && i < extraction.input_vertex.size() && i < extraction.on_boundary.size(); ++i)
  {
    const long v = extraction.input_vertex[i];
    const int index = v >= 0 && std::size_t(v) < vlist.size() ? int(get(cone_index, vlist[std::size_t(v)])) : 0;
    off += extraction.valence[i] != (extraction.on_boundary[i] ? 3 : 4) - index;
  }
  return off;
}

/// \ingroup PkgShearSeamlessParameterizationQuads
/// writes a polygon mesh (the quad mesh of `extract_quads()`) as OBJ (`v` and `f` records, the
/// vertices in index order), atomically with `write_file_atomically()`.
/// \tparam Point_3 the point type of the mesh
/// \param filename the file to write
/// \param pm the mesh
/// \param message if not null, receives a sentence on failure
/// \return `OK` or `ERROR_CANNOT_WRITE_FILE`
template <class Point_3>
Error_code write_quad_mesh_obj(const std::string& filename, const CGAL::Surface_mesh<Point_3>& pm,
                               std::string* message = nullptr)
{
  return write_file_atomically(
    filename,
    [&](std::FILE* f) {
      std::vector<std::size_t> index(pm.number_of_vertices() + pm.number_of_removed_vertices(), 0);
      std::size_t next_index = 1;
      for(auto v : pm.vertices())
      {
        index[std::size_t(v)] = next_index++;
        const auto& p = pm.point(v);
        if(std::fprintf(f, "v %.17g %.17g %.17g\n", double(p.x()), double(p.y()), double(p.z())) < 0) return false;
      }
      for(auto fc : pm.faces())
      {
        if(std::fputc('f', f) == EOF) return false;
        for(auto v : CGAL::vertices_around_face(pm.halfedge(fc), pm))
          if(std::fprintf(f, " %zu", index[std::size_t(v)]) < 0) return false;
        if(std::fputc('\n', f) == EOF) return false;
      }
      return true;
    },
    message);
}

} // namespace Shear_seamless_parameterization
} // namespace CGAL

#endif // CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_QUAD_EXTRACTION_H
