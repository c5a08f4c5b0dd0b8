// Copyright (c) 2026 The Shear_seamless_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Shear_seamless_parameterization team

#ifndef CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_SEAMLESS_SPACE_H
#define CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_SEAMLESS_SPACE_H

#include <CGAL/Shear_seamless_parameterization/Error_code.h>
#include <CGAL/Shear_seamless_parameterization/Linear_subspace.h>
#include <CGAL/Shear_seamless_parameterization/internal/mesh_indexing.h>
#include <CGAL/Shear_seamless_parameterization/internal/union_find.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <Eigen/Dense>
#include <Eigen/Sparse>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <complex>
#include <numeric>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Shear_seamless_parameterization {

/// \ingroup PkgShearSeamlessParameterizationCutting
/// The space of seamless maps of a mesh cut along a seam (paper, Sec. 3; Bommes et al. 2009),
/// parametrized without constraints: every `y` gives a seamless map `x = T y`.
///
/// The unknowns `x` are the UVs of the *wedges*: the corners of a vertex between two seam (or
/// boundary) edges, which are exactly the vertices of the `CGAL::Seam_mesh` of the cut. Across a
/// seam edge with corners `p1, q1` on one side and `p2, q2` on the other, seamlessness says
/// `uv(q2) - uv(p2) = R^k (uv(q1) - uv(p1))`, `R` the rotation by 90 degrees and `k` the seam's
/// rotation from the field's matchings. These homogeneous linear constraints are eliminated
/// exactly, in complex arithmetic (a rotation by `k` quarter turns is a multiplication by
/// `i^k`), arc by arc along the cut, as `uv(q2) = R^k uv(q1) + t_a` with one translation
/// unknown `t_a` per arc of the cut (a chain of seam edges between two nodes), so that each
/// wedge is a short combination of a few free unknowns: `uv = R^k uv_master + t_a` along an
/// arc. Constraints around cones fix the cone points in terms of the translations of the arcs
/// at the cone, and constraints around the other branch points of the cut make translations
/// dependent; both come out of the same elimination. One wedge is pinned at the origin to
/// remove the global translation. The free unknowns `y` are the free wedges' UVs, then the
/// free translations.
///
/// The field enters through the matchings and per-face angles: faces are *combed* (each gets a
/// number `r_f` of quarter turns so that the combed crosses agree across every non-seam edge),
/// which gives each face its target frame `A_f` (the rotation that maps the combed cross
/// direction to the U axis) and each seam its rotation.
///
/// Coordinates: `x` has `2 n` entries (u, v of wedge `i` at `2i, 2i+1`); `y` has `2 m`.
template <class TriangleMesh>
class Seamless_space
{
public:
  /// the mesh type
  typedef TriangleMesh Triangle_mesh;
  /// halfedge descriptor of the mesh
  typedef typename boost::graph_traits<TriangleMesh>::halfedge_descriptor halfedge_descriptor;
  /// face descriptor of the mesh
  typedef typename boost::graph_traits<TriangleMesh>::face_descriptor face_descriptor;
  /// the real sparse matrix type of `T`
  typedef Eigen::SparseMatrix<double> Sparse_matrix;

  /// One seam edge as seen by the constraints.
  struct Seam_edge
  {
    std::size_t p1;  ///< wedge at the source of the edge on the first side
    std::size_t q1;  ///< wedge at the target of the edge on the first side
    std::size_t p2;  ///< wedge at the source of the edge on the second side
    std::size_t q2;  ///< wedge at the target of the edge on the second side
    int rotation;        ///< `k` in 0..3: `uv(q2) - uv(p2) = R^k (uv(q1) - uv(p1))`
    std::size_t arc = 0;  ///< the arc of the cut (a chain of seam edges between two nodes) it belongs to
  };

  /// builds the space.
  /// \tparam EdgeOnSeamMap a `ReadablePropertyMap` from edges to `bool` (interior seam edges)
  /// \tparam FaceAngleMap a `ReadablePropertyMap` from faces to `double` (cross field angles)
  /// \tparam EdgeMatchingMap a `ReadablePropertyMap` from edges to `int` (period jumps, as
  ///         written by `compute_matchings_and_cones()`)
  /// \return `OK`, `ERROR_NOT_A_TOPOLOGICAL_DISK` if the cut does not leave one disk, or
  ///         `ERROR_WRONG_PARAMETER` if the matchings are inconsistent with the cut (a cone off
  ///         the seam)
  template <class EdgeOnSeamMap, class FaceAngleMap, class EdgeMatchingMap>
  Error_code build(const TriangleMesh& tm, EdgeOnSeamMap on_seam, FaceAngleMap face_angle,
                   EdgeMatchingMap matching)
  {
    const auto t0 = std::chrono::steady_clock::now();
    m_subspace = Linear_subspace();
    internal::Mesh_indexing<TriangleMesh> idx(tm);
    const std::size_t nh = idx.halfedge_list.size(), nf = idx.face_list.size(), ne = idx.edge_list.size();
    m_faces = idx.face_list;

    // Wedges: corners (non-border halfedges, corner at the target) joined across non-seam
    // interior edges.
    internal::Union_find corners(nh);
    auto unite = [&](halfedge_descriptor a, halfedge_descriptor b) { corners.unite(idx.h(a), idx.h(b)); };
    std::vector<char> seam(ne, 0);
    std::size_t n_seam = 0;
    for(std::size_t ei = 0; ei < ne; ++ei)
    {
      const auto e = idx.edge_list[ei];
      if(is_border(e, tm)) continue;
      if(get(on_seam, e)) { seam[ei] = 1; ++n_seam; continue; }
      const auto c = halfedge(e, tm), o = opposite(c, tm);
      unite(prev(c, tm), o);
      unite(c, prev(o, tm));
    }
    m_corner_wedge.assign(nh, std::size_t(-1));
    std::vector<std::size_t> root_wedge(nh, std::size_t(-1));
    std::size_t n = 0;
    for(std::size_t hi = 0; hi < nh; ++hi)
    {
      const auto h = idx.halfedge_list[hi];
      if(is_border(h, tm)) continue;
      const std::size_t r = corners.find(hi);
      if(root_wedge[r] == std::size_t(-1)) root_wedge[r] = n++;
      m_corner_wedge[hi] = root_wedge[r];
    }
    m_wedge_count = n;
    m_corner_index = idx.hindex;

    // Topology of the cut mesh: one disk means chi = 1 and a single boundary loop.
    m_euler = int(n) - int(ne + n_seam) + int(nf);
    {
      std::size_t loops = 0;
      std::vector<char> seen(nh, 0);
      // border halfedges of the cut mesh: mesh border halfedges and both sides of seam edges,
      // walked along the cut mesh's border (next border halfedge at the same wedge)
      auto is_cut_border = [&](halfedge_descriptor h) {  // h: an interior halfedge
        return is_border(opposite(h, tm), tm) || seam[idx.e(edge(h, tm))];
      };
      for(std::size_t hi = 0; hi < nh; ++hi)
      {
        const auto h0 = idx.halfedge_list[hi];
        if(is_border(h0, tm) || !is_cut_border(h0) || seen[hi]) continue;
        // walk the border cycle of the cut mesh that uses h0's opposite side as a border
        // halfedge; represent each cut-border halfedge by the interior halfedge beside it
        ++loops;
        auto h = h0;
        do
        {
          seen[idx.h(h)] = 1;
          // next cut-border halfedge around the target, turning through interior faces
          auto g = next(h, tm);
          while(!is_cut_border(g)) g = next(opposite(g, tm), tm);
          h = g;
        } while(h != h0 && !seen[idx.h(h)]);
      }
      m_border_loops = loops;
    }
    if(m_euler != 1 || m_border_loops != 1)
    {
      m_message = "the cut leaves " + std::to_string(m_border_loops) + " border loops and Euler characteristic " +
                  std::to_string(m_euler) + " (a disk has 1 and 1)";
      return ERROR_NOT_A_TOPOLOGICAL_DISK;
    }

    // Signed matchings per halfedge (crossing from face(h) to face(opposite(h))).
    auto signed_matching = [&](halfedge_descriptor h) {
      const int m = get(matching, edge(h, tm));
      return idx.is_canonical(h) ? m : -m;
    };
    // Combing: r_g = r_f - m across non-seam edges, by BFS on the disk's dual graph.
    m_comb.assign(nf, 0);
    std::vector<char> visited(nf, 0);
    for(std::size_t start = 0; start < nf; ++start)
    {
      if(visited[start]) continue;
      visited[start] = 1;
      std::vector<std::size_t> stack(1, start);
      while(!stack.empty())
      {
        const std::size_t fi = stack.back();
        stack.pop_back();
        for(auto c : CGAL::halfedges_around_face(halfedge(idx.face_list[fi], tm), tm))
        {
          const auto o = opposite(c, tm);
          if(is_border(o, tm) || seam[idx.e(edge(c, tm))]) continue;
          const std::size_t gi = idx.f(face(o, tm));
          const int r = (((m_comb[fi] - signed_matching(c)) % 4) + 4) % 4;
          if(!visited[gi]) { visited[gi] = 1; m_comb[gi] = r; stack.push_back(gi); }
          else if(m_comb[gi] != r)
          {
            m_message = "inconsistent matchings around a vertex that is not on the seam (a cone off the cut?)";
            return ERROR_WRONG_PARAMETER;
          }
        }
      }
    }
    // Target frames: A_f = R(-(a_f + r_f pi/2)).
    m_frames.resize(nf);
    for(std::size_t fi = 0; fi < nf; ++fi)
    {
      const double beta = get(face_angle, idx.face_list[fi]) + m_comb[fi] * M_PI / 2.;
      const double c = std::cos(beta), s = std::sin(beta);
      m_frames[fi] << c, s, -s, c;
    }

    // Seam edges, ordered along the arcs of the cut (walks from the arcs' end points), so that
    // the elimination chains along each arc and expressions stay short.
    m_seams.clear();
    m_edge_rotation.assign(ne, 0);
    m_edge_index = idx.eindex;
    std::vector<int> cut_degree(idx.vertex_list.size(), 0);
    for(std::size_t ei = 0; ei < ne; ++ei)
      if(seam[ei])
      {
        const auto h = halfedge(idx.edge_list[ei], tm);
        ++cut_degree[idx.v(source(h, tm))];
        ++cut_degree[idx.v(target(h, tm))];
      }
    std::vector<char> done(ne, 0);
    m_arc_count = 0;
    auto add_seam = [&](halfedge_descriptor c) {  // c: from the arc's previous vertex to the next
      const auto o = opposite(c, tm);
      const int j = signed_matching(c) + m_comb[idx.f(face(o, tm))] - m_comb[idx.f(face(c, tm))];
      Seam_edge s;
      s.p1 = m_corner_wedge[idx.h(prev(c, tm))];
      s.q1 = m_corner_wedge[idx.h(c)];
      s.p2 = m_corner_wedge[idx.h(o)];
      s.q2 = m_corner_wedge[idx.h(prev(o, tm))];
      s.rotation = (((-j) % 4) + 4) % 4;
      s.arc = m_arc_count;
      m_seams.push_back(s);
      m_edge_rotation[idx.e(edge(c, tm))] = idx.is_canonical(c) ? s.rotation : (4 - s.rotation) % 4;
      done[idx.e(edge(c, tm))] = 1;
    };
    auto is_node = [&](std::size_t vi) {
      return cut_degree[vi] != 2 || is_border(idx.vertex_list[vi], tm);
    };
    auto walk = [&](halfedge_descriptor c) {  // c leaves a node; follow until the next node
      for(;;)
      {
        add_seam(c);
        const std::size_t wi = idx.v(target(c, tm));
        if(is_node(wi)) { ++m_arc_count; return; }
        halfedge_descriptor nextc = c;
        bool found = false;
        for(auto h : CGAL::halfedges_around_source(target(c, tm), tm))
          if(seam[idx.e(edge(h, tm))] && !done[idx.e(edge(h, tm))]) { nextc = h; found = true; break; }
        if(!found) { ++m_arc_count; return; }
        c = nextc;
      }
    };
    for(std::size_t vi = 0; vi < idx.vertex_list.size(); ++vi)
      if(cut_degree[vi] > 0 && is_node(vi))
        for(auto h : CGAL::halfedges_around_source(idx.vertex_list[vi], tm))
          if(seam[idx.e(edge(h, tm))] && !done[idx.e(edge(h, tm))]) walk(h);
    for(std::size_t ei = 0; ei < ne; ++ei)  // closed arcs without a node
      if(seam[ei] && !done[ei]) walk(halfedge(idx.edge_list[ei], tm));

    eliminate();
    m_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    m_message = get_error_message(OK);
    return OK;
  }

  /// returns the number of wedges (UV corners, vertices of the Seam_mesh): `x` has twice as many entries
  std::size_t wedge_count() const { return m_wedge_count; }
  /// returns the number of free complex unknowns: `y` has twice as many entries
  std::size_t free_count() const { return m_free_count; }
  /// returns the wedge of the corner at `target(h)` in `face(h)`
  std::size_t wedge(halfedge_descriptor h) const { return m_corner_wedge[get(m_corner_index, h)]; }
  /// returns the sparse `2n x 2m` matrix `T` with `x = T y`
  const Sparse_matrix& T() const { return m_T; }
  /// returns the target frame of the face with index `i` (in the order of `faces(tm)`), in the
  /// face's local basis (see `Triangle_jacobian`): a rotation
  const Eigen::Matrix2d& frame(std::size_t i) const { return m_frames[i]; }
  /// returns the number of quarter turns by which the face with index `i` was combed
  int comb(std::size_t i) const { return m_comb[i]; }
  /// returns the faces in index order
  const std::vector<face_descriptor>& faces_in_order() const { return m_faces; }
  /// returns the seam edges
  const std::vector<Seam_edge>& seam_edges() const { return m_seams; }
  /// returns the rotation (quarter turns) that takes the UV chart of `face(halfedge(e))` to that
  /// of the other face of `e`, for `e` as `edges(tm)` yields it: 0 unless `e` is a seam edge
  template <class EdgeDescriptor>
  int seam_rotation(EdgeDescriptor e) const { return m_edge_rotation[get(m_edge_index, e)]; }
  /// restricts the maps to a subspace `y = N z` of the free unknowns (constraints other than the
  /// seams': feature curves on iso-lines, `compute_iso_line_subspace()`); `build()` lifts it.
  /// `x = T y` stays the map; the pipeline's layout and optimizer keep `y` in the subspace.
  void restrict_to(Linear_subspace subspace) { m_subspace = std::move(subspace); }
  /// returns the subspace (the whole space unless `restrict_to()` was called)
  const Linear_subspace& subspace() const { return m_subspace; }
  /// returns whether the space is restricted to a proper subspace
  bool is_restricted() const { return !m_subspace.is_whole_space(); }
  /// returns the Euler characteristic of the cut mesh (1 for a disk)
  int euler_characteristic() const { return m_euler; }
  /// returns the number of border loops of the cut mesh (1 for a disk)
  std::size_t border_loops() const { return m_border_loops; }
  /// returns the number of seam constraints that were redundant
  std::size_t redundant_constraints() const { return m_redundant; }
  /// returns the number of non-zeros of `T`
  std::size_t nonzeros() const { return std::size_t(m_T.nonZeros()); }
  /// returns the construction time in seconds
  double seconds() const { return m_seconds; }
  /// returns a sentence about the last `build()`
  const std::string& message() const { return m_message; }

  /// the expression of one wedge in the free unknowns: pairs (column `j` of `y` in complex
  /// numbering, coefficient `c`): `uv_w = sum c (y_{2j} + i y_{2j+1})`
  typedef std::vector<std::pair<std::size_t, std::complex<double>>> Terms;
  /// returns the expression of wedge `w` (empty for the pinned wedge)
  const Terms& terms(std::size_t w) const { return m_terms[w]; }

  /// returns the largest seamlessness residual of `x` over all seam edges,
  /// `|uv(q2) - uv(p2) - R^k (uv(q1) - uv(p1))|`, divided by the largest `|uv|`
  double seam_residual(const Eigen::VectorXd& x) const
  {
    if(x.size() == 0) return 0.;
    const double scale = (std::max)(x.cwiseAbs().maxCoeff(), 1e-300);
    double worst = 0.;
    for(const Seam_edge& s : m_seams)
    {
      const std::complex<double> d1 = uv(x, s.q1) - uv(x, s.p1), d2 = uv(x, s.q2) - uv(x, s.p2);
      worst = (std::max)(worst, std::abs(d2 - quarter_turns(s.rotation) * d1));
    }
    return worst / scale;
  }

private:
  static std::complex<double> quarter_turns(int k)
  {
    static const std::complex<double> r[4] = {{1., 0.}, {0., 1.}, {-1., 0.}, {0., -1.}};
    return r[((k % 4) + 4) % 4];
  }
  static std::complex<double> uv(const Eigen::VectorXd& x, std::size_t w)
  {
    return {x[Eigen::Index(2 * w)], x[Eigen::Index(2 * w + 1)]};
  }

  typedef std::complex<double> Complex;
  typedef std::vector<std::pair<std::size_t, Complex>> Expression;

  // Exact elimination of the seam constraints. Invariant: the expression of an eliminated
  // unknown (wedge or arc translation) references free unknowns only; `dependents[j]` lists
  // eliminated unknowns whose expression may reference the free unknown j (stale entries are
  // skipped).
  void eliminate()
  {
    // unknowns: the n wedges, then one translation per piece of an arc of the cut with one
    // rotation (an arc through a cone changes its rotation there): indices n + piece
    const std::size_t n = m_wedge_count;
    std::vector<std::size_t> piece(m_seams.size(), 0);
    std::vector<char> continues(m_seams.size(), 0);
    std::size_t pieces = 0;
    for(std::size_t i = 0; i < m_seams.size(); ++i)
    {
      const Seam_edge& s = m_seams[i];
      continues[i] = i > 0 && m_seams[i - 1].arc == s.arc && m_seams[i - 1].rotation == s.rotation &&
                     m_seams[i - 1].q1 == s.p1 && m_seams[i - 1].q2 == s.p2;
      piece[i] = continues[i] ? piece[i - 1] : pieces++;
    }
    const std::size_t N = n + pieces;
    std::vector<char> eliminated(N, 0);
    std::vector<Expression> expr(N);
    std::vector<std::vector<std::size_t>> dependents(N);
    m_redundant = 0;
    std::vector<Complex> acc(N, 0.);
    std::vector<std::size_t> touched;
    auto add = [&](std::size_t w, Complex c) {
      if(eliminated[w])
      {
        for(const auto& t : expr[w]) { if(acc[t.first] == Complex(0.)) touched.push_back(t.first); acc[t.first] += c * t.second; }
      }
      else
      {
        if(acc[w] == Complex(0.)) touched.push_back(w);
        acc[w] += c;
      }
    };
    auto collect = [&](Expression& row) {
      row.clear();
      std::sort(touched.begin(), touched.end());
      touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
      for(std::size_t w : touched)
      {
        // the coefficients are sums of products of unit rotations (i^k), independent of the
        // mesh's units: an absolute threshold drops exact cancellations only
        if(std::abs(acc[w]) > 1e-9) row.emplace_back(w, acc[w]);
        acc[w] = 0.;
      }
      touched.clear();
    };
    auto pivot_on = [&](const Expression& row, std::size_t p) {
      Complex cp = 0.;
      for(const auto& t : row) if(t.first == p) cp = t.second;
      Expression e;
      for(const auto& t : row) if(t.first != p) e.emplace_back(t.first, -t.second / cp);
      // substitute into the eliminated unknowns that reference p
      std::vector<std::size_t> deps;
      deps.swap(dependents[p]);
      for(std::size_t d : deps)
      {
        Complex cd = 0.;
        bool has = false;
        for(const auto& t : expr[d]) if(t.first == p) { cd = t.second; has = true; }
        if(!has) continue;
        for(const auto& t : expr[d]) if(t.first != p) add(t.first, t.second);
        for(const auto& t : e) add(t.first, cd * t.second);
        collect(expr[d]);
        for(const auto& t : e) dependents[t.first].push_back(d);
      }
      expr[p] = e;
      eliminated[p] = 1;
      for(const auto& t : e) dependents[t.first].push_back(p);
    };
    // Per seam edge, uv(q2) = R^k uv(q1) + t_arc (and the same for p at the arc's first edge;
    // later edges share p with the previous edge's q). The explicit translation t_arc keeps the
    // expressions short: a wedge along an arc is R^k (its master) + t_arc, a wedge at a cut node
    // a combination of the translations of the arcs at that node. Without it (constraints on
    // the edge differences, the translation implicit in the wedges at the arc's first node),
    // the positions chain along the cut tree: 243 terms per wedge on cheese.off (1310 cones,
    // genus 133), a Hessian with 58 blocks per row and 0.8 s per Newton step on 18k faces.
    Expression row;
    auto constrain = [&](std::size_t w2, std::size_t w1, Complex rho, std::size_t t) {
      add(w2, 1.);
      add(w1, -rho);
      add(t, -1.);
      collect(row);
      if(row.empty()) { ++m_redundant; return; }
      // pivot: the wedges of the constraint (w2 first), then its translation, then the largest
      std::size_t p = std::size_t(-1);
      for(std::size_t cand : {w2, w1, t})
        for(const auto& term : row)
          if(term.first == cand && p == std::size_t(-1)) p = cand;
      if(p == std::size_t(-1))
      {
        double best = 0.;
        for(const auto& term : row) if(std::abs(term.second) > best) { best = std::abs(term.second); p = term.first; }
      }
      pivot_on(row, p);
    };
    for(std::size_t i = 0; i < m_seams.size(); ++i)
    {
      const Seam_edge& s = m_seams[i];
      const Complex rho = quarter_turns(s.rotation);
      const std::size_t t = n + piece[i];
      if(!continues[i]) constrain(s.p2, s.p1, rho, t);
      constrain(s.q2, s.q1, rho, t);
    }
    // pin the first free wedge at the origin (the global translation)
    {
      std::size_t pin = std::size_t(-1);
      for(std::size_t w = 0; w < n && pin == std::size_t(-1); ++w)
        if(!eliminated[w]) pin = w;
      if(pin != std::size_t(-1)) pivot_on(Expression(1, std::make_pair(pin, Complex(1.))), pin);
      else
        for(std::size_t w = 0; w < n; ++w)  // every wedge depends on translations: pin wedge w
          if(!expr[w].empty()) { pivot_on(expr[w], expr[w].front().first); break; }
    }
    // number the free unknowns (wedges, then the translations that some wedge uses) and write T
    std::vector<std::size_t> column(N, std::size_t(-1));
    m_free_count = 0;
    for(std::size_t w = 0; w < n; ++w) if(!eliminated[w]) column[w] = m_free_count++;
    {
      std::vector<char> used(N, 0);
      for(std::size_t w = 0; w < n; ++w)
        if(eliminated[w]) for(const auto& t : expr[w]) used[t.first] = 1;
      for(std::size_t j = n; j < N; ++j) if(!eliminated[j] && used[j]) column[j] = m_free_count++;
    }
    std::vector<Eigen::Triplet<double>> triplets;
    auto put_block = [&](std::size_t w, std::size_t col, Complex c) {
      const int r = int(2 * w), k = int(2 * col);
      if(c.real() != 0.) { triplets.emplace_back(r, k, c.real()); triplets.emplace_back(r + 1, k + 1, c.real()); }
      if(c.imag() != 0.) { triplets.emplace_back(r, k + 1, -c.imag()); triplets.emplace_back(r + 1, k, c.imag()); }
    };
    m_terms.assign(n, Terms());
    for(std::size_t w = 0; w < n; ++w)
    {
      if(!eliminated[w]) m_terms[w].emplace_back(column[w], Complex(1.));
      else for(const auto& t : expr[w]) m_terms[w].emplace_back(column[t.first], t.second);
      for(const auto& t : m_terms[w]) put_block(w, t.first, t.second);
    }
    m_T.resize(Eigen::Index(2 * n), Eigen::Index(2 * m_free_count));
    m_T.setFromTriplets(triplets.begin(), triplets.end());
  }

  std::vector<face_descriptor> m_faces;
  std::vector<std::size_t> m_corner_wedge;
  typename boost::property_map<TriangleMesh, CGAL::dynamic_halfedge_property_t<std::size_t>>::const_type m_corner_index;
  std::size_t m_wedge_count = 0, m_free_count = 0, m_redundant = 0, m_border_loops = 0, m_arc_count = 0;
  int m_euler = 0;
  std::vector<int> m_comb;
  std::vector<Eigen::Matrix2d> m_frames;
  std::vector<Seam_edge> m_seams;
  std::vector<int> m_edge_rotation;
  typename boost::property_map<TriangleMesh, CGAL::dynamic_edge_property_t<std::size_t>>::const_type m_edge_index;
  std::vector<Terms> m_terms;
  Sparse_matrix m_T;
  Linear_subspace m_subspace;
  double m_seconds = 0.;
  std::string m_message;
};

} // namespace Shear_seamless_parameterization
} // namespace CGAL

#endif // CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_SEAMLESS_SPACE_H
