// Copyright (c) 2026 The Shear_seamless_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Shear_seamless_parameterization team

#ifndef CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_FEATURE_ISO_LINES_H
#define CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_FEATURE_ISO_LINES_H

// Feature curves mapped to iso-lines (paper, Figs. 9-10): per feature edge, the UV coordinate
// across the edge is equal at its two ends. The constraints are real (u or v, not both), so
// they are eliminated after the complex seam elimination of Seamless_space, as a subspace
// y = N z of its free unknowns (Linear_subspace).

#include <CGAL/Shear_seamless_parameterization/Error_code.h>
#include <CGAL/Shear_seamless_parameterization/Linear_subspace.h>
#include <CGAL/Shear_seamless_parameterization/Seamless_problem.h>
#include <CGAL/Shear_seamless_parameterization/internal/mesh_indexing.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <Eigen/Sparse>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <complex>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Shear_seamless_parameterization {

/// \ingroup PkgShearSeamlessParameterizationCutting
/// What `compute_iso_line_subspace()` did with the feature edges.
struct Iso_line_report
{
  std::size_t feature_edges = 0;          ///< edges marked as features
  std::size_t constrained_edges = 0;      ///< of those, the edges made iso-lines (u or v constant)
  std::size_t u_constant_edges = 0;       ///< of those, the edges along V in their face's chart (u constant)
  /// feature edges the field is not aligned with (more than `max_misalignment` degrees from
  /// both axes in an adjacent face, or the two faces disagree): not constrained
  std::size_t misaligned_edges = 0;
  /// feature edges of a face with another feature edge on the same axis (an acute feature
  /// corner inside one triangle: both on one iso-line would flatten the triangle); the better
  /// aligned edge is kept
  std::size_t corner_conflicts = 0;
  /// feature curves (chains of constrained edges between corners) whose constraints forced a
  /// triangle to zero area (e.g. a curve that folds back onto itself in UV): released
  std::size_t released_curves = 0;
  std::size_t redundant_constraints = 0;  ///< constraints implied by others (a curve along a seam, closed loops)
  std::size_t removed_unknowns = 0;       ///< `dim(y) - dim(z)`
  /// feature edges released because no locally injective initial layout was found with them
  /// (by the pipeline: first those near the faces left flipped, then all; 0 if none was)
  std::size_t released_for_layout = 0;
  double seconds = 0.;                    ///< construction time
  std::string message;                    ///< a sentence about the released curves (empty if none)
};

namespace internal {

// A sparse real row over the entries of y
typedef std::vector<std::pair<std::size_t, double>> Real_row;

// Exact elimination of homogeneous real rows (the same scheme as the complex seam elimination
// of Seamless_space: an eliminated unknown's expression references free unknowns only).
class Real_eliminator
{
public:
  explicit Real_eliminator(std::size_t n) : m_eliminated(n, 0), m_expr(n), m_dependents(n), m_acc(n, 0.) {}

  // returns false if the row is implied by the previous ones
  bool add(const Real_row& input)
  {
    for(const auto& t : input) accumulate(t.first, t.second);
    Real_row row = collect();
    if(row.empty()) return false;
    // pivot: among the entries with a coefficient at least half the largest (stable: they are
    // small rationals), the one the fewest eliminated expressions use (Markowitz: the least
    // fill). The largest coefficient alone chained the expressions of crossing feature curves
    // through the seams' translations: up to 775 terms per entry of y on cheese.off.
    double largest = 0.;
    for(const auto& t : row) largest = (std::max)(largest, std::abs(t.second));
    std::size_t p = row.front().first, fewest = std::size_t(-1);
    for(const auto& t : row)
      if(std::abs(t.second) >= 0.5 * largest && m_dependents[t.first].size() < fewest)
      {
        fewest = m_dependents[t.first].size();
        p = t.first;
      }
    double cp = 0.;
    for(const auto& t : row) if(t.first == p) cp = t.second;
    Real_row e;
    for(const auto& t : row) if(t.first != p) e.emplace_back(t.first, -t.second / cp);
    std::vector<std::size_t> deps;
    deps.swap(m_dependents[p]);
    for(std::size_t d : deps)
    {
      double cd = 0.;
      bool has = false;
      for(const auto& t : m_expr[d]) if(t.first == p) { cd = t.second; has = true; }
      if(!has) continue;
      for(const auto& t : m_expr[d]) if(t.first != p) accumulate_free(t.first, t.second);
      for(const auto& t : e) accumulate_free(t.first, cd * t.second);
      m_expr[d] = collect();
      for(const auto& t : m_expr[d]) m_dependents[t.first].push_back(d);
    }
    m_expr[p] = e;
    m_eliminated[p] = 1;
    for(const auto& t : e) m_dependents[t.first].push_back(p);
    return true;
  }

  Linear_subspace subspace() const
  {
    const std::size_t n = m_eliminated.size();
    Linear_subspace s;
    std::vector<std::size_t> column(n, std::size_t(-1));
    for(std::size_t k = 0; k < n; ++k)
      if(!m_eliminated[k]) { column[k] = s.free.size(); s.free.push_back(Eigen::Index(k)); }
    std::vector<Eigen::Triplet<double>> triplets;
    for(std::size_t k = 0; k < n; ++k)
    {
      if(!m_eliminated[k]) triplets.emplace_back(int(k), int(column[k]), 1.);
      else for(const auto& t : m_expr[k]) triplets.emplace_back(int(k), int(column[t.first]), t.second);
    }
    s.N.resize(Eigen::Index(n), Eigen::Index(s.free.size()));
    s.N.setFromTriplets(triplets.begin(), triplets.end());
    s.N.makeCompressed();
    return s;
  }

private:
  void accumulate_free(std::size_t k, double c)
  {
    if(m_acc[k] == 0.) m_touched.push_back(k);
    m_acc[k] += c;
  }
  void accumulate(std::size_t k, double c)
  {
    if(m_eliminated[k]) for(const auto& t : m_expr[k]) accumulate_free(t.first, c * t.second);
    else accumulate_free(k, c);
  }
  Real_row collect()
  {
    Real_row row;
    std::sort(m_touched.begin(), m_touched.end());
    m_touched.erase(std::unique(m_touched.begin(), m_touched.end()), m_touched.end());
    // the coefficients are small rationals (sums of unit rotations, divided by pivots of the
    // same kind), independent of the mesh's units: an absolute threshold drops exact cancellations
    for(std::size_t k : m_touched)
    {
      if(std::abs(m_acc[k]) > 1e-9) row.emplace_back(k, m_acc[k]);
      m_acc[k] = 0.;
    }
    m_touched.clear();
    return row;
  }

  std::vector<char> m_eliminated;
  std::vector<Real_row> m_expr;
  std::vector<std::vector<std::size_t>> m_dependents;
  std::vector<double> m_acc;
  std::vector<std::size_t> m_touched;
};

// Turns off the features within `rings` vertex rings of the faces of `x` that are flipped (for a
// new attempt at a layout with fewer iso-lines); returns how many.
template <class TriangleMesh, class EdgeBoolMap>
std::size_t release_features_near_flipped_faces(const TriangleMesh& tm, const Seamless_problem<TriangleMesh>& problem,
                                                const Eigen::VectorXd& x, EdgeBoolMap features, int rings)
{
  Mesh_indexing<TriangleMesh> idx(tm);
  std::vector<char> near(idx.vertex_list.size(), 0);
  std::vector<std::size_t> front;
  for(std::size_t i = 0; i < problem.face_count(); ++i)
    if(!(problem.jacobian(i, x).determinant() > 0.))
      for(auto v : CGAL::vertices_around_face(halfedge(problem.space().faces_in_order()[i], tm), tm))
        if(!near[idx.v(v)]) { near[idx.v(v)] = 1; front.push_back(idx.v(v)); }
  for(int r = 0; r < rings; ++r)
  {
    std::vector<std::size_t> next;
    for(std::size_t vi : front)
      for(auto u : CGAL::vertices_around_target(halfedge(idx.vertex_list[vi], tm), tm))
        if(!near[idx.v(u)]) { near[idx.v(u)] = 1; next.push_back(idx.v(u)); }
    front.swap(next);
  }
  std::size_t released = 0;
  for(auto e : edges(tm))
  {
    if(!get(features, e)) continue;
    const auto h = halfedge(e, tm);
    if(near[idx.v(source(h, tm))] || near[idx.v(target(h, tm))]) { put(features, e, false); ++released; }
  }
  return released;
}

} // namespace internal

/// \ingroup PkgShearSeamlessParameterizationCutting
/// makes the feature edges iso-lines of every map of `problem`'s seamless space: for a feature
/// edge whose UV image runs along U (in the chart of its face, after the face's target frame),
/// `v` is equal at its two ends, along V `u`. The axis of an edge is that of its image under the
/// target frame (the cross field aligned with the features makes it exact). The constraints are
/// eliminated exactly (no penalty): the result is a `Linear_subspace` of the space's free
/// unknowns (`Seamless_space::restrict_to()`), in which every map keeps the constraints to
/// round-off.
///
/// Edges that cannot be constrained are reported, not dropped silently: edges the field is not
/// aligned with (more than `max_misalignment` degrees), the second edge of a triangle on the same
/// axis (an acute feature corner inside one triangle), and whole feature curves whose constraints
/// would give some triangle zero area (`Iso_line_report::released_curves`, named in its message).
/// \tparam EdgeBoolMap a `ReadablePropertyMap` from edges to `bool`
/// \param tm the mesh of `problem`
/// \param problem the face problem (triangles, frames, wedges) on the space to restrict
/// \param feature the feature edges
/// \param subspace receives the subspace (the whole space's `N` if no edge is constrained)
/// \param report if not null, receives what was done
/// \param max_misalignment largest angle (degrees) between a feature edge's image and its axis
/// \param boundary_first boundary edges (those of `feature` on the border) win: each is kept
///        however far its image is from the nearer axis (at most 45 degrees), and of two edges
///        in conflict (one triangle, or one acute corner, on the same axis) the other is
///        dropped. For quad meshes, whose boundary must be made of quad edges, while an interior
///        feature that is not an iso-line costs only alignment. (A curve whose constraints
///        flatten a triangle is still released, boundary or not; so are edges the pipeline
///        releases for its layout.)
/// \return `OK`
template <class TriangleMesh, class EdgeBoolMap>
Error_code compute_iso_line_subspace(const TriangleMesh& tm, const Seamless_problem<TriangleMesh>& problem,
                                     EdgeBoolMap feature, Linear_subspace& subspace, Iso_line_report* report = nullptr,
                                     double max_misalignment = 30., bool boundary_first = false)
{
  typedef typename boost::graph_traits<TriangleMesh>::halfedge_descriptor halfedge_descriptor;
  typedef std::complex<double> Complex;
  const auto t0 = std::chrono::steady_clock::now();
  Iso_line_report rep;
  const auto& space = problem.space();
  internal::Mesh_indexing<TriangleMesh> idx(tm);
  const std::size_t nf = problem.face_count(), ne = idx.edge_list.size(), nv = idx.vertex_list.size();
  const std::size_t dim = 2 * space.free_count();
  std::vector<std::size_t> face_of(idx.face_list.size(), 0);
  {
    const auto& order = space.faces_in_order();
    for(std::size_t i = 0; i < order.size(); ++i) face_of[idx.f(order[i])] = i;
  }
  // a face's edge k (0: halfedge(f), 1: next, 2: prev): its wedges and local vector
  struct Side { std::size_t face = 0; int k = 0; };
  auto side_of = [&](halfedge_descriptor h) {
    Side s;
    s.face = face_of[idx.f(face(h, tm))];
    const auto h0 = halfedge(face(h, tm), tm);
    s.k = (h == h0) ? 0 : (h == next(h0, tm) ? 1 : 2);
    return s;
  };
  auto side_wedges = [&](const Side& s) {
    const auto& w = problem.wedges(s.face);
    return std::make_pair(w[std::size_t(s.k)], w[std::size_t((s.k + 1) % 3)]);
  };
  // the image of the edge under the face's target frame, and its axis (0: U, 1: V) and angle to it
  auto classify = [&](const Side& s, int& axis, double& angle) {
    const Eigen::Matrix2d& P = problem.triangle(s.face).P();
    const Eigen::Vector2d e = s.k == 0 ? Eigen::Vector2d(P.col(0)) : s.k == 1 ? Eigen::Vector2d(P.col(1) - P.col(0))
                                                                               : Eigen::Vector2d(-P.col(1));
    const Eigen::Vector2d d = problem.frame(s.face) * e;
    const double a = std::abs(d.x()), b = std::abs(d.y());
    axis = a >= b ? 0 : 1;
    angle = std::atan2((std::min)(a, b), (std::max)(a, b)) * 180. / M_PI;
  };

  // 1. candidate edges: aligned in every adjacent face, the faces agreeing on the axis
  // (the axis in each adjacent face's own chart is kept for the per-face rule below)
  struct Candidate { std::size_t edge; Side side; int axis; double angle; bool border; std::vector<std::pair<std::size_t, int>> faces; };
  std::vector<Candidate> candidates;
  // of two candidates in conflict, the one dropped: the worse aligned, unless only one is a
  // boundary edge and boundary_first
  auto dropped = [&](std::size_t ca, std::size_t cb) {
    if(boundary_first && candidates[ca].border != candidates[cb].border) return candidates[ca].border ? cb : ca;
    return candidates[ca].angle > candidates[cb].angle ? ca : cb;
  };
  for(std::size_t ei = 0; ei < ne; ++ei)
  {
    const auto e = idx.edge_list[ei];
    if(!get(feature, e)) continue;
    ++rep.feature_edges;
    const bool border = is_border(e, tm);
    Candidate c{ei, Side(), -1, 0., border, {}};
    const double limit = (boundary_first && border) ? 90. : max_misalignment;  // (every angle is <= 45)
    bool ok = true;
    for(halfedge_descriptor h : {halfedge(e, tm), opposite(halfedge(e, tm), tm)})
    {
      if(is_border(h, tm)) continue;
      const Side s = side_of(h);
      int axis = 0;
      double angle = 0.;
      classify(s, axis, angle);
      if(angle > limit) { ok = false; break; }
      c.faces.emplace_back(s.face, axis);
      if(c.axis < 0) { c.side = s; c.axis = axis; c.angle = angle; continue; }
      // the other side: the same axis up to the seam's rotation
      const int k = space.seam_rotation(e);
      if(((axis + k) & 1) != (c.axis & 1)) { ok = false; break; }
      c.angle = (std::max)(c.angle, angle);
    }
    if(!ok || c.axis < 0) { ++rep.misaligned_edges; continue; }
    candidates.push_back(c);
  }
  // 2. per face, at most one constrained edge per axis (in that face's chart): keep the better aligned
  std::vector<char> kept(candidates.size(), 1);
  {
    std::vector<std::vector<std::pair<std::size_t, int>>> of_face(nf);  // (candidate, axis in that face)
    for(std::size_t c = 0; c < candidates.size(); ++c)
      for(const auto& fa : candidates[c].faces) of_face[fa.first].emplace_back(c, fa.second);
    for(std::size_t f = 0; f < nf; ++f)
      for(std::size_t a = 0; a < of_face[f].size(); ++a)
        for(std::size_t b = a + 1; b < of_face[f].size(); ++b)
        {
          const std::size_t ca = of_face[f][a].first, cb = of_face[f][b].first;
          if(!kept[ca] || !kept[cb] || of_face[f][a].second != of_face[f][b].second) continue;
          const std::size_t drop = dropped(ca, cb);
          kept[drop] = 0;
          ++rep.corner_conflicts;
        }
  }
  // 2b. per vertex, no two constrained edges that are neighbours around it at an acute angle on
  // the surface (below 90 degrees) and on the same axis: they would leave the vertex in the same
  // direction (the triangles between them fold; the opposite direction is too far from the
  // surface's angle). The axes are compared in one chart: the faces between the two edges are
  // walked in order; only the parity of the seam rotations crossed matters (U and V swap).
  {
    std::vector<std::size_t> candidate_of_edge(ne, std::size_t(-1));
    std::vector<std::size_t> kept_at_vertex(nv, 0);
    for(std::size_t c = 0; c < candidates.size(); ++c)
      if(kept[c])
      {
        candidate_of_edge[candidates[c].edge] = c;
        const auto h = halfedge(idx.edge_list[candidates[c].edge], tm);
        ++kept_at_vertex[idx.v(source(h, tm))];
        ++kept_at_vertex[idx.v(target(h, tm))];
      }
    auto local = [&](halfedge_descriptor g) {
      const Side s = side_of(g);
      const Eigen::Matrix2d& P = problem.triangle(s.face).P();
      return s.k == 0 ? Eigen::Vector2d(P.col(0)) : s.k == 1 ? Eigen::Vector2d(P.col(1) - P.col(0)) : Eigen::Vector2d(-P.col(1));
    };
    struct Leaving { std::size_t candidate; int axis; double position; };
    for(std::size_t vi = 0; vi < nv; ++vi)
    {
      if(kept_at_vertex[vi] < 2) continue;
      const auto v = idx.vertex_list[vi];
      // start after the border, if any, so that the walk does not jump across it
      halfedge_descriptor start = halfedge(v, tm);
      for(auto h : CGAL::halfedges_around_target(v, tm))
        if(is_border(h, tm)) { start = h; break; }
      std::vector<Leaving> out;  // in walk order: axis in the first face's chart, angle on the surface
      int parity = 0;            // of the seam rotations from the first face to the current one
      double position = 0.;
      for(auto h : CGAL::halfedges_around_target(start, tm))
      {
        if(is_border(h, tm)) continue;
        const Eigen::Vector2d a = -local(h), b = local(next(h, tm));
        const double corner = std::abs(std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b))) * 180. / M_PI;
        // the two edges of face(h) at v: h (at the corner's start) and next(h) (at its end)
        for(halfedge_descriptor g : {h, next(h, tm)})
        {
          const std::size_t c = candidate_of_edge[idx.e(edge(g, tm))];
          if(c == std::size_t(-1) || !kept[c]) continue;
          bool done = false;
          for(const auto& o : out) if(o.candidate == c) done = true;
          if(done) continue;
          int axis = 0;
          double angle = 0.;
          classify(side_of(g), axis, angle);
          out.push_back({c, (axis + parity) & 1, g == h ? position : position + corner});
        }
        position += corner;
        parity += space.seam_rotation(edge(next(h, tm), tm));
      }
      for(std::size_t a = 0; a + 1 < out.size(); ++a)
      {
        const std::size_t ca = out[a].candidate, cb = out[a + 1].candidate;
        if(!kept[ca] || !kept[cb] || out[a + 1].position - out[a].position >= 90. || out[a].axis != out[a + 1].axis) continue;
        const std::size_t drop = dropped(ca, cb);
        kept[drop] = 0;
        ++rep.corner_conflicts;
      }
    }
  }
  // feature curves: chains of kept edges through vertices where exactly two kept edges meet
  std::vector<std::size_t> curve(candidates.size(), std::size_t(-1));
  std::size_t curves = 0;
  {
    std::vector<std::vector<std::size_t>> at_vertex(nv);
    for(std::size_t c = 0; c < candidates.size(); ++c)
      if(kept[c])
      {
        const auto h = halfedge(idx.edge_list[candidates[c].edge], tm);
        at_vertex[idx.v(source(h, tm))].push_back(c);
        at_vertex[idx.v(target(h, tm))].push_back(c);
      }
    for(std::size_t c0 = 0; c0 < candidates.size(); ++c0)
    {
      if(!kept[c0] || curve[c0] != std::size_t(-1)) continue;
      std::vector<std::size_t> stack(1, c0);
      curve[c0] = curves;
      while(!stack.empty())
      {
        const std::size_t c = stack.back();
        stack.pop_back();
        const auto h = halfedge(idx.edge_list[candidates[c].edge], tm);
        for(std::size_t v : {idx.v(source(h, tm)), idx.v(target(h, tm))})
          if(at_vertex[v].size() == 2)
            for(std::size_t d : at_vertex[v])
              if(curve[d] == std::size_t(-1)) { curve[d] = curves; stack.push_back(d); }
      }
      ++curves;
    }
  }
  std::vector<char> released(curves, 0);

  // 3. eliminate; release the curves that flatten a triangle and eliminate again
  std::string first_released;
  for(int attempt = 0;; ++attempt)
  {
    internal::Real_eliminator elim(dim);
    rep.constrained_edges = rep.u_constant_edges = rep.redundant_constraints = 0;
    for(std::size_t c = 0; c < candidates.size(); ++c)
    {
      if(!kept[c] || released[curve[c]]) continue;
      const auto wedges = side_wedges(candidates[c].side);
      // uv_b - uv_a in the complex free unknowns
      std::vector<std::pair<std::size_t, Complex>> diff;
      for(const auto& t : space.terms(wedges.second)) diff.push_back(t);
      for(const auto& t : space.terms(wedges.first)) diff.emplace_back(t.first, -t.second);
      internal::Real_row row;
      for(const auto& t : diff)
      {
        // along U: Im(diff) = 0; along V: Re(diff) = 0
        const double re_coef = candidates[c].axis == 0 ? t.second.imag() : t.second.real();
        const double im_coef = candidates[c].axis == 0 ? t.second.real() : -t.second.imag();
        if(re_coef != 0.) row.emplace_back(2 * t.first, re_coef);
        if(im_coef != 0.) row.emplace_back(2 * t.first + 1, im_coef);
      }
      ++rep.constrained_edges;
      if(candidates[c].axis == 1) ++rep.u_constant_edges;
      if(!elim.add(row)) ++rep.redundant_constraints;
    }
    subspace = elim.subspace();
    // triangles flattened by the constraints: both edge vectors' u (or v) identically zero, or
    // an edge of zero length
    const Eigen::SparseMatrix<double> TN = space.T() * subspace.N;
    const Eigen::SparseMatrix<double, Eigen::RowMajor> rows(TN);
    auto difference_is_zero = [&](std::size_t a, std::size_t b) {  // rows a and b of TN equal?
      Eigen::SparseVector<double> d = rows.row(Eigen::Index(a)).transpose() - rows.row(Eigen::Index(b)).transpose();
      for(Eigen::SparseVector<double>::InnerIterator it(d); it; ++it) if(std::abs(it.value()) > 1e-9) return false;
      return true;
    };
    std::vector<std::size_t> flat_vertices;
    for(std::size_t f = 0; f < nf; ++f)
    {
      const auto& w = problem.wedges(f);
      bool du[3], dv[3];
      for(int k = 0; k < 3; ++k)
      {
        du[k] = difference_is_zero(2 * w[std::size_t((k + 1) % 3)], 2 * w[std::size_t(k)]);
        dv[k] = difference_is_zero(2 * w[std::size_t((k + 1) % 3)] + 1, 2 * w[std::size_t(k)] + 1);
      }
      const bool flat = (du[0] && du[1]) || (dv[0] && dv[1]) || (du[0] && dv[0]) || (du[1] && dv[1]) || (du[2] && dv[2]);
      if(!flat) continue;
      const auto h = halfedge(space.faces_in_order()[f], tm);
      for(auto v : {source(h, tm), target(h, tm), target(next(h, tm), tm)}) flat_vertices.push_back(idx.v(v));
    }
    if(flat_vertices.empty() || attempt > 10) break;
    std::vector<char> flat_vertex(nv, 0);
    for(std::size_t v : flat_vertices) flat_vertex[v] = 1;
    bool any = false;
    for(std::size_t c = 0; c < candidates.size(); ++c)
    {
      if(!kept[c] || released[curve[c]]) continue;
      const auto h = halfedge(idx.edge_list[candidates[c].edge], tm);
      if(flat_vertex[idx.v(source(h, tm))] || flat_vertex[idx.v(target(h, tm))])
      {
        released[curve[c]] = 1;
        ++rep.released_curves;
        any = true;
        if(first_released.empty())
          first_released = "the feature curve through edge " + std::to_string(idx.v(source(h, tm))) + "-" +
                           std::to_string(idx.v(target(h, tm)));
      }
    }
    if(!any || attempt >= 8)
    {
      // nothing left to release near the flat triangles: release every curve
      for(std::size_t k = 0; k < curves; ++k) if(!released[k]) { released[k] = 1; ++rep.released_curves; }
      if(first_released.empty()) first_released = "every feature curve";
    }
  }
  if(rep.released_curves > 0)
    rep.message = std::to_string(rep.released_curves) + " feature curve(s) cannot be iso-lines (their constraints would give a " +
                  "triangle zero area) and were left free, first " + first_released;
  rep.removed_unknowns = dim - subspace.dimension();
  rep.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if(report != nullptr) *report = rep;
  return OK;
}

} // namespace Shear_seamless_parameterization
} // namespace CGAL

#endif // CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_FEATURE_ISO_LINES_H
