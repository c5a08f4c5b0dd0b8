// Copyright (c) 2026 The Shear_seamless_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Shear_seamless_parameterization team

#ifndef CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_QUAD_RELAXATION_H
#define CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_QUAD_RELAXATION_H

#include <CGAL/Shear_seamless_parameterization/Quad_extraction.h>
#include <CGAL/Shear_seamless_parameterization/Quad_quality.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <set>
#include <utility>
#include <vector>

namespace CGAL {
namespace Shear_seamless_parameterization {

/// \ingroup PkgShearSeamlessParameterizationQuads
/// Options of `relax_folded_quads()`.
struct Quad_relaxation_options
{
  /// rounds over the vertices of the folded quads and their neighbours; 0 switches the
  /// relaxation off (the quad vertices stay the integer points of the map)
  int max_rounds = 10;
};

/// \ingroup PkgShearSeamlessParameterizationQuads
/// What `relax_folded_quads()` did.
struct Quad_relaxation_report
{
  std::size_t folded_corners_before = 0;  ///< corners with a scaled Jacobian <= 0 before
  std::size_t folded_corners_after = 0;   ///< and after
  std::size_t moved_vertices = 0;         ///< distinct quad vertices moved
  std::size_t moves = 0;                  ///< moves accepted
  int rounds = 0;                         ///< rounds run
  double seconds = 0.;                    ///< run time
};

/// \ingroup PkgShearSeamlessParameterizationQuads
/// moves the vertices of the quads with a folded corner (scaled Jacobian <= 0, see
/// `polygon_quality()`) and of their neighbours, one at a time, to the point of the input surface
/// closest to the mean of its quad neighbours, where that makes its quads better: fewer folded
/// corners, or as many and a larger smallest scaled Jacobian; where it does not and its quads
/// fold (or, after a round that unfolded nothing, for every candidate), a compass search
/// (eight directions in the plane of its quads, steps from a quarter of the reach below down to a
/// 32nd of it, each point taken to the closest surface point) looks for a better point. Such corners sit at cones of index
/// +1 (valence 3) where the optimized map's first ring is uneven: one 90-degree sector of the
/// cone's UV angle covers up to 200 degrees of surface at quads of about the ring's size, and
/// its quad folds along a diagonal; the cone's own quad vertex may move (with the Laplacian step
/// alone, moving only its neighbours fixed none of torus.obj's, holes.off's and
/// mannequin-devil.off's folds). Never
/// moved: quad vertices on the boundary, inside sharp edges and at input vertices of a sharp
/// edge (the feature curves stay where they are). A move is refused if the closest point is on
/// a face whose normal makes more than 90 degrees with the sum of the unit (Newell) normals of
/// the vertex's quads after the move (the other side of a thin part; unit normals, so a small
/// folded quad counts as much as a large one) or if it is farther from
/// where the vertex was traced than the mean length of its quad edges there (the normal of the face the vertex was on is no
/// guard: mannequin-devil.off's folded quads wrap thin spikes, and their vertices move across
/// the tip). The mesh stays a valid polygon mesh (only
/// points change) and every moved vertex is on the input surface; it is then no longer the
/// integer point of the map it was traced at (a cone's quad vertex no longer at the cone's
/// vertex; `extraction` still says where it was traced).
/// \tparam TriangleMesh a model of `FaceListGraph` with an internal vertex point map
/// \tparam EdgeIsSharpMap a `ReadablePropertyMap` from edges of `TriangleMesh` to `bool`
/// \tparam Point_3 the point type of the quad mesh (that of `tm`)
/// \param tm the input mesh the quads were extracted from
/// \param sharp the sharp (feature) edges of `tm`
/// \param quads the quad mesh (`extract_quads()`' output), whose points are changed
/// \param extraction the report of that extraction (where each quad vertex is on `tm`)
/// \param options the number of rounds
template <class TriangleMesh, class EdgeIsSharpMap, class Point_3>
Quad_relaxation_report relax_folded_quads(const TriangleMesh& tm, EdgeIsSharpMap sharp, CGAL::Surface_mesh<Point_3>& quads,
                                          const Quad_extraction_report& extraction,
                                          const Quad_relaxation_options& options = Quad_relaxation_options())
{
  typedef CGAL::Surface_mesh<Point_3> Quads;
  typedef typename Quads::Vertex_index Qv;
  typedef typename Quads::Face_index Qf;
  typedef typename CGAL::Kernel_traits<Point_3>::Kernel K;
  typedef typename K::Vector_3 Vector_3;
  typedef CGAL::AABB_face_graph_triangle_primitive<TriangleMesh> Primitive;
  typedef CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>> Tree;
  typedef typename boost::graph_traits<TriangleMesh>::face_descriptor face_descriptor;
  const auto t0 = std::chrono::steady_clock::now();
  Quad_relaxation_report r;
  auto quality_of = [&](Qf f) {
    std::vector<Point_3> p;
    for(Qv v : CGAL::vertices_around_face(quads.halfedge(f), quads)) p.push_back(quads.point(v));
    return polygon_quality(p);
  };
  auto folded_in = [](const Quad_cell_quality& q) {
    std::size_t n = 0;
    for(double sj : q.corner_scaled_jacobians) n += !(sj > 0.);
    return n;
  };
  // the folded corners of all quads, and the quads that have one
  std::vector<Qf> folded;
  auto count_folded = [&]() {
    folded.clear();
    std::size_t total = 0;
    for(Qf f : quads.faces())
    {
      const std::size_t n = folded_in(quality_of(f));
      total += n;
      if(n > 0) folded.push_back(f);
    }
    return total;
  };
  r.folded_corners_before = r.folded_corners_after = count_folded();
  const std::size_t nq = quads.number_of_vertices();
  if(options.max_rounds <= 0 || folded.empty() || extraction.input_vertex.size() != nq ||
     extraction.input_edge.size() != nq || extraction.on_boundary.size() != nq)
  {
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return r;
  }
  std::vector<typename boost::graph_traits<TriangleMesh>::edge_descriptor> elist(edges(tm).begin(), edges(tm).end());
  std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor> vlist(vertices(tm).begin(), vertices(tm).end());
  const auto vpm = get(CGAL::vertex_point, tm);
  auto normal_of = [&](face_descriptor f) {
    const auto h = halfedge(f, tm);
    const Point_3 a = get(vpm, source(h, tm)), b = get(vpm, target(h, tm)), c = get(vpm, target(next(h, tm), tm));
    return CGAL::cross_product(b - a, c - a);
  };
  // the traced positions and the mean length of each vertex's quad edges there: a vertex never
  // ends farther than that from where it was traced (over all rounds)
  std::vector<Point_3> traced(nq);
  std::vector<double> reach(nq, 0.);
  for(Qv v : quads.vertices())
  {
    traced[std::size_t(v)] = quads.point(v);
    double length = 0.;
    std::size_t k = 0;
    for(Qv w : CGAL::vertices_around_target(quads.halfedge(v), quads))
    {
      length += std::sqrt(CGAL::squared_distance(quads.point(w), quads.point(v)));
      ++k;
    }
    reach[std::size_t(v)] = k > 0 ? length / double(k) : 0.;
  }
  std::vector<char> movable(nq, 0);
  for(std::size_t i = 0; i < nq; ++i)
  {
    if(extraction.on_boundary[i]) continue;
    if(extraction.input_edge[i] >= 0 && get(sharp, elist[std::size_t(extraction.input_edge[i])])) continue;
    if(extraction.input_vertex[i] >= 0)
    {
      // a corner of a feature curve stays (a cone is moved: its fold is at it)
      const auto w = vlist[std::size_t(extraction.input_vertex[i])];
      if(is_border(w, tm)) continue;
      bool on_feature = false;
      for(auto h : CGAL::halfedges_around_target(w, tm)) on_feature = on_feature || get(sharp, edge(h, tm));
      if(on_feature) continue;
    }
    movable[i] = 1;
  }
  Tree tree(faces(tm).first, faces(tm).second, tm);
  tree.accelerate_distance_queries();
  // the quads around v: folded corners, smallest scaled Jacobian, sum of unit normals
  struct Around
  {
    std::size_t folded = 0;
    double lowest = (std::numeric_limits<double>::max)();
    Vector_3 normal = Vector_3(0, 0, 0);
  };
  auto around = [&](Qv v) {
    Around a;
    for(Qf f : CGAL::faces_around_target(quads.halfedge(v), quads))
    {
      if(f == Quads::null_face()) continue;
      const Quad_cell_quality q = quality_of(f);
      a.folded += folded_in(q);
      a.lowest = (std::min)(a.lowest, q.min_scaled_jacobian);
      a.normal = a.normal + Vector_3(q.normal[0], q.normal[1], q.normal[2]);
    }
    return a;
  };
  auto better = [](const Around& a, const Around& b) {
    return a.folded < b.folded || (a.folded == b.folded && a.lowest > b.lowest);
  };
  std::vector<char> moved(nq, 0);
  // the compass search is for the vertices of folded quads; after a round that left as many
  // folded corners as before, for their neighbours too (room for the next round's moves:
  // cheese.off kept 1 of 207 without)
  bool widen = false;
  for(int round = 0; round < options.max_rounds && !folded.empty(); ++round)
  {
    const std::size_t folded_at_start = r.folded_corners_after;
    r.rounds = round + 1;
    std::set<std::size_t> candidates;  // (sorted: the result does not depend on the face order)
    for(Qf f : folded)
      for(Qv v : CGAL::vertices_around_face(quads.halfedge(f), quads))
      {
        candidates.insert(std::size_t(v));
        for(Qv w : CGAL::vertices_around_target(quads.halfedge(v), quads)) candidates.insert(std::size_t(w));
      }
    std::size_t accepted = 0;
    for(std::size_t i : candidates)
    {
      if(!movable[i]) continue;
      const Qv v(static_cast<typename Quads::size_type>(i));
      const Point_3 start = quads.point(v);
      Point_3 best_point = start;
      Around best = around(v);
      // moves v to the surface point closest to `wanted` if that is better than `best` (then
      // the new best), within reach of the traced position and on a face that looks the way
      // the quads there do; v is left at best_point
      auto try_point = [&](const Point_3& wanted) {
        const auto hit = tree.closest_point_and_primitive(wanted);
        if(!(CGAL::squared_distance(hit.first, traced[i]) <= reach[i] * reach[i])) return false;
        quads.point(v) = hit.first;
        const Around a = around(v);
        const bool ok = a.normal * normal_of(hit.second) > 0. && better(a, best);
        if(ok) { best = a; best_point = hit.first; }
        quads.point(v) = best_point;
        return ok;
      };
      // first the mean of its neighbours (a Laplacian step)
      Vector_3 sum(0, 0, 0);
      std::size_t k = 0;
      for(Qv w : CGAL::vertices_around_target(quads.halfedge(v), quads))
      {
        sum = sum + (quads.point(w) - CGAL::ORIGIN);
        ++k;
      }
      if(k == 0) continue;  // (no vertex of a face is isolated)
      bool improved = try_point(CGAL::ORIGIN + sum / double(k));
      // else, if one of its quads folds, a compass search on the surface: eight directions in
      // the tangent plane of the quads, steps from a quarter of the reach down to a 32nd, taking
      // the better point (horse's two cones of index 1 a tenth of a quad apart, whose quad folds
      // over the ear, need it). For the unfolded neighbours only once a round made no progress:
      // raising their smallest scaled Jacobian from the first round on moved many and made the
      // mean corner deviation worse (torus.obj 2.90 -> 2.97 degrees)
      if(!improved && (best.folded > 0 || widen))
      {
        const Vector_3 n = best.normal;
        const double nn = n * n;
        if(nn > 0.)
        {
          const Vector_3 u = std::abs(n.x()) < std::abs(n.y()) ? CGAL::cross_product(n, Vector_3(1, 0, 0))
                                                               : CGAL::cross_product(n, Vector_3(0, 1, 0));
          const Vector_3 e1 = u / std::sqrt(u * u), w = CGAL::cross_product(n / std::sqrt(nn), e1);
          double step = reach[i] / 4.;
          for(int halvings = 0, tries = 0; halvings < 4 && tries < 12;)
          {
            bool found = false;
            const Point_3 here = best_point;
            for(int d = 0; d < 8; ++d)
            {
              const double a = d * M_PI / 4.;
              found = try_point(here + step * (std::cos(a) * e1 + std::sin(a) * w)) || found;
            }
            if(found) { improved = true; ++tries; }
            else { step /= 2.; ++halvings; }
          }
        }
      }
      if(improved)
      {
        ++accepted;
        ++r.moves;
        if(!moved[i]) { moved[i] = 1; ++r.moved_vertices; }
      }
      else
        quads.point(v) = start;
    }
    r.folded_corners_after = count_folded();
    if(accepted == 0 && widen) break;
    widen = r.folded_corners_after >= folded_at_start;
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

} // namespace Shear_seamless_parameterization
} // namespace CGAL

#endif // CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_QUAD_RELAXATION_H
