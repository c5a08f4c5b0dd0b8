// Copyright (c) 2026 The Shear_seamless_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Shear_seamless_parameterization team

#ifndef CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_SEAMLESS_PROBLEM_H
#define CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_SEAMLESS_PROBLEM_H

#include <CGAL/Shear_seamless_parameterization/Energies/Energy_element.h>
#include <CGAL/Shear_seamless_parameterization/Fixed_pattern_assembler.h>
#include <CGAL/Shear_seamless_parameterization/Seamless_space.h>
#include <CGAL/Shear_seamless_parameterization/Triangle_jacobian.h>
#include <CGAL/Shear_seamless_parameterization/internal/mesh_indexing.h>

#include <array>
#include <cmath>
#include <memory>
#include <mutex>
#include <vector>

namespace CGAL {
namespace Shear_seamless_parameterization {

/// \ingroup PkgShearSeamlessParameterizationOptimizer
/// The data of the discrete objective of eq. 13 over the free unknowns `y` of a
/// `Seamless_space`: per face the chain rule `J = Q P^-1` (`Triangle_jacobian`), its three
/// wedges, its target frame and its weight `A_f / A`; for hinge energies (smoothness) the
/// interior edges with their connection and matching (eq. 12). It is immutable once built and
/// knows no energy: `Seamless_objective` binds it to an energy (and assembles with a
/// `Fixed_pattern_assembler` into the problem's one `Assembly_pattern`), `max_injective_step()` (Line_search.h) bounds a step and
/// `count_flipped_faces()` / `check_layout()` (Layout_check.h) check a map.
template <class TriangleMesh>
class Seamless_problem
{
public:
  /// the matrix type of the Hessian in `y`
  typedef Eigen::SparseMatrix<double> Matrix;

  /// One interior edge of the mesh as a hinge energy sees it.
  struct Hinge
  {
    std::size_t f1 = 0;      ///< index of the face of `halfedge(e)`
    std::size_t f2 = 0;      ///< index of the other face
    Hinge_data data;         ///< the connection and the matching across the edge
    double weight = 0.;      ///< `(A_f1 + A_f2) / A`
  };

  /// builds it for `tm` with its points and its seamless space; `with_hinges` adds the interior
  /// edges for hinge energies (smoothness), whose Hessian couples the two faces of an edge: a
  /// denser pattern, so only when such an energy will be used
  Seamless_problem(const TriangleMesh& tm, const Seamless_space<TriangleMesh>& space, bool with_hinges = false)
    : Seamless_problem(tm, space, get(CGAL::vertex_point, tm), with_hinges)
  {}

  /// same with the points of a vertex point map
  /// \tparam VertexPointMap a `ReadablePropertyMap` from vertices to 3D points
  template <class VertexPointMap>
  Seamless_problem(const TriangleMesh& tm, const Seamless_space<TriangleMesh>& space, VertexPointMap vpm,
                   bool with_hinges)
    : m_space(space)
  {
    const auto& faces = space.faces_in_order();
    m_total_area = 0.;
    for(std::size_t i = 0; i < faces.size(); ++i)
    {
      const auto h = halfedge(faces[i], tm);
      m_triangles.emplace_back(get(vpm, source(h, tm)), get(vpm, target(h, tm)), get(vpm, target(next(h, tm), tm)));
      m_wedges.push_back({space.wedge(prev(h, tm)), space.wedge(h), space.wedge(next(h, tm))});
      m_total_area += m_triangles.back().area();
    }
    for(const auto& t : m_triangles) m_weights.push_back(t.area() / m_total_area);
    // Hinges (interior edges) for the smoothness energy: J2 is brought into face 1's frame by
    // R_kappa = R(-transport) and the seam rotation R_m (paper, Appendix C).
    if(with_hinges)
    {
      internal::Mesh_indexing<TriangleMesh> idx(tm);
      internal::Face_geometry<TriangleMesh, VertexPointMap> geo(idx, vpm);
      auto face_index = get(CGAL::dynamic_face_property_t<std::size_t>(), tm);
      for(std::size_t i = 0; i < faces.size(); ++i) put(face_index, faces[i], i);
      for(std::size_t ei = 0; ei < idx.edge_list.size(); ++ei)
      {
        const auto e = idx.edge_list[ei];
        if(is_border(e, tm)) continue;
        const auto h = halfedge(e, tm);
        Hinge hg;
        hg.f1 = get(face_index, face(h, tm));
        hg.f2 = get(face_index, face(opposite(h, tm), tm));
        const double t = geo.transport[idx.h(h)];
        hg.data.R_kappa << std::cos(t), std::sin(t), -std::sin(t), std::cos(t);  // R(-t)
        hg.data.R_m = quarter_turn_rotation(space.seam_rotation(e));
        hg.weight = (m_triangles[hg.f1].area() + m_triangles[hg.f2].area()) / m_total_area;
        m_hinges.push_back(hg);
      }
    }
  }

  /// returns the number of faces
  std::size_t face_count() const { return m_triangles.size(); }
  /// returns the number of hinges (interior edges; 0 unless built `with_hinges`)
  std::size_t hinge_count() const { return m_hinges.size(); }
  /// returns the number of unknowns (entries of `y`)
  std::size_t dimension() const { return 2 * m_space.free_count(); }
  /// returns the total surface area
  double total_area() const { return m_total_area; }
  /// returns the chain rule of face `i`
  const Triangle_jacobian& triangle(std::size_t i) const { return m_triangles[i]; }
  /// returns the target frame of face `i` (in its local basis)
  const Eigen::Matrix2d& frame(std::size_t i) const { return m_space.frame(i); }
  /// returns the weight `A_f / A` of face `i`
  double weight(std::size_t i) const { return m_weights[i]; }
  /// returns the wedges of face `i` (corners at source, target and opposite vertex of `halfedge(f)`)
  const std::array<std::size_t, 3>& wedges(std::size_t i) const { return m_wedges[i]; }
  /// returns hinge `k`
  const Hinge& hinge(std::size_t k) const { return m_hinges[k]; }
  /// returns the wedges of hinge `k`: those of its first face, then those of its second
  std::array<std::size_t, 6> hinge_wedges(std::size_t k) const
  {
    const auto& a = m_wedges[m_hinges[k].f1];
    const auto& b = m_wedges[m_hinges[k].f2];
    return {a[0], a[1], a[2], b[0], b[1], b[2]};
  }
  /// returns the seamless space
  const Seamless_space<TriangleMesh>& space() const { return m_space; }

  /// returns what an energy may use of face `i` to make its per-face data
  Face_context face_context(std::size_t i) const
  {
    Face_context c;
    c.index = i;
    c.frame = frame(i);
    c.area = m_triangles[i].area();
    c.rest_edges = m_triangles[i].P();
    return c;
  }
  /// returns what an energy may use of hinge `k` to make its per-hinge data
  Hinge_context hinge_context(std::size_t k) const
  {
    Hinge_context c;
    c.index = k;
    c.face1 = m_hinges[k].f1;
    c.face2 = m_hinges[k].f2;
    c.geometry = m_hinges[k].data;
    return c;
  }

  /// returns the wedge UVs `x = T y`
  Eigen::VectorXd x(const Eigen::VectorXd& y) const { return m_space.T() * y; }

  /// returns the Jacobian of face `i` for wedge UVs `x`
  Eigen::Matrix2d jacobian(std::size_t i, const Eigen::VectorXd& x) const
  {
    const auto& w = m_wedges[i];
    return m_triangles[i].jacobian(x[2 * w[0]], x[2 * w[0] + 1], x[2 * w[1]], x[2 * w[1] + 1],
                                   x[2 * w[2]], x[2 * w[2] + 1]);
  }

  /// returns the Hessian's sparsity pattern with the positions of the elements' entries in it
  /// (`Assembly_pattern`), built on the first call and shared by every `Seamless_objective`
  /// on this problem (and on its copies: the problem is immutable). Thread-safe.
  std::shared_ptr<const Assembly_pattern> assembly_pattern() const
  {
    if(!m_pattern_cache) return Assembly_pattern::build(*this);  // a moved-from problem
    std::lock_guard<std::mutex> lock(m_pattern_cache->mutex);
    if(!m_pattern_cache->pattern) m_pattern_cache->pattern = Assembly_pattern::build(*this);
    return m_pattern_cache->pattern;
  }

private:
  struct Pattern_cache
  {
    std::mutex mutex;
    std::shared_ptr<const Assembly_pattern> pattern;
  };

  const Seamless_space<TriangleMesh>& m_space;
  std::shared_ptr<Pattern_cache> m_pattern_cache = std::make_shared<Pattern_cache>();
  std::vector<Triangle_jacobian> m_triangles;
  std::vector<std::array<std::size_t, 3>> m_wedges;
  std::vector<double> m_weights;
  double m_total_area = 0.;
  std::vector<Hinge> m_hinges;
};

} // namespace Shear_seamless_parameterization
} // namespace CGAL

#endif // CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_SEAMLESS_PROBLEM_H
