// Copyright (c) 2026 The Shear_seamless_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Shear_seamless_parameterization team

#ifndef CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_LAYOUT_CHECK_H
#define CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_LAYOUT_CHECK_H

#include <CGAL/Shear_seamless_parameterization/Seamless_problem.h>
#include <CGAL/Shear_seamless_parameterization/internal/power_of_two.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cmath>

namespace CGAL {
namespace Shear_seamless_parameterization {

/// \ingroup PkgShearSeamlessParameterizationLayout
/// returns the number of faces of `problem` with `det J <= 0` (or not finite) for the wedge UVs `x`
/// (the fast floating-point test of the optimizer; `check_layout()` is the exact one).
template <class TriangleMesh>
std::size_t count_flipped_faces(const Seamless_problem<TriangleMesh>& problem, const Eigen::VectorXd& x)
{
  std::size_t n = 0;
  for(std::size_t i = 0; i < problem.face_count(); ++i) n += !(problem.jacobian(i, x).determinant() > 0.);
  return n;
}

/// \ingroup PkgShearSeamlessParameterizationLayout
/// What `check_layout()` found.
struct Layout_check
{
  std::size_t flipped_faces = 0;         ///< UV triangles not strictly counterclockwise (exact predicate)
  std::size_t angle_sum_failures = 0;    ///< interior vertices whose UV angle sum is not 2 pi (1 - index/4)
  double max_angle_sum_error = 0.;       ///< largest deviation of an interior vertex's angle sum, radians
};

/// \ingroup PkgShearSeamlessParameterizationLayout
/// checks a layout: every UV triangle counterclockwise by the exact orientation predicate of
/// `CGAL::Epick`, and at every interior vertex the sum of its UV corner angles equal to
/// `2 pi (1 - index/4)` (up to `1e-6`). `det J > 0` alone misses vertices whose faces wrap
/// around them more than once.
/// \tparam VertexIndexMap a `ReadablePropertyMap` from vertices to `int` (cone indices)
template <class TriangleMesh, class VertexIndexMap>
Layout_check check_layout(const TriangleMesh& tm, const Seamless_problem<TriangleMesh>& problem,
                          const Eigen::VectorXd& x, VertexIndexMap cone_index)
{
  typedef CGAL::Exact_predicates_inexact_constructions_kernel Epick;
  Layout_check c;
  const auto& space = problem.space();
  auto uv = [&](std::size_t w) { return Epick::Point_2(x[Eigen::Index(2 * w)], x[Eigen::Index(2 * w + 1)]); };
  for(std::size_t i = 0; i < problem.face_count(); ++i)
  {
    const auto& w = problem.wedges(i);
    if(CGAL::orientation(uv(w[0]), uv(w[1]), uv(w[2])) != CGAL::LEFT_TURN) ++c.flipped_faces;
  }
  for(auto v : vertices(tm))
  {
    if(is_border(v, tm)) continue;
    double sum = 0.;
    for(auto h : CGAL::halfedges_around_target(v, tm))
    {
      // corner at v = target(h) in face(h); its neighbours in the face
      const Epick::Point_2 p = uv(space.wedge(h)), a = uv(space.wedge(prev(h, tm))), b = uv(space.wedge(next(h, tm)));
      double ux = b.x() - p.x(), uy = b.y() - p.y(), vx = a.x() - p.x(), vy = a.y() - p.y();
      // in units of a power of two of the corner's size (exact): the products below neither
      // overflow nor underflow at any scale of the UVs, and the angle does not change
      const double s = internal::power_of_two_above((std::max)({std::abs(ux), std::abs(uy), std::abs(vx), std::abs(vy)}));
      if(s > 0.) { ux /= s; uy /= s; vx /= s; vy /= s; }
      sum += std::atan2(ux * vy - uy * vx, ux * vx + uy * vy);  // signed angle from (next) to (prev)
    }
    const double expected = 2. * M_PI * (1. - get(cone_index, v) / 4.);
    const double err = std::abs(sum - expected);
    c.max_angle_sum_error = (std::max)(c.max_angle_sum_error, err);
    if(err > 1e-6) ++c.angle_sum_failures;
  }
  return c;
}

} // namespace Shear_seamless_parameterization
} // namespace CGAL

#endif // CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_LAYOUT_CHECK_H
