// Copyright (c) 2026 The Shear_seamless_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Shear_seamless_parameterization team

#ifndef CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_INTERNAL_VERTEX_INDEX_H
#define CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_INTERNAL_VERTEX_INDEX_H

#include <CGAL/Shear_seamless_parameterization/internal/mesh_indexing.h>

#include <CGAL/boost/graph/iterator.h>

#include <cmath>
#include <vector>

namespace CGAL {
namespace Shear_seamless_parameterization {
namespace internal {

// The real-valued index (quarter turns) of vertex v of a field whose angle jumps across the
// halfedges, minus their matchings, are `eps` (eps[h] = a_g - a_f - transport - m pi/2 across
// edge(h) from face(h)): the angle defect minus the field's turning around v, walking the faces
// clockwise (h_{i+1} = opposite(next(h_i)), crossing next(h_i)); on the boundary from the face
// of the boundary edge ending at v to the other boundary edge. Rounding it gives the index; the
// distance to the integer is round-off (interior) or, without `face_angle`, the boundary
// alignment's residual.
// With `face_angle` (the field's angle per face index, in the basis of `geo.halfedge_angle`),
// the index of a boundary vertex is the one of a map whose two boundary edges at v are
// iso-lines on the axes nearest to them in their faces: each edge's direction is snapped to
// its nearest axis, which turns the corner by delta_in - delta_out (delta = the edge's angle
// to that axis). It is an integer (up to round-off) whatever the field's angle to the boundary,
// and the indices of each boundary loop then sum as Gauss-Bonnet says (the deltas cancel along
// the loop). Where the field is aligned with the boundary edges the term is 0; in an ear (a
// face with two boundary edges), aligned with one edge or with neither, it is the corner the
// map must make: with the cross at equal angles to both edges always a quarter turn, also at
// ears of more than 135 degrees (rounded, index 0: a flat triangle) or less than 45 (index 2).
// Returns false (and 0) for an isolated vertex.
template <class TriangleMesh, class Geometry>
bool real_vertex_index(const TriangleMesh& tm, const Mesh_indexing<TriangleMesh>& idx, const Geometry& geo,
                       const std::vector<double>& eps, typename boost::graph_traits<TriangleMesh>::vertex_descriptor v,
                       double& real_index, const std::vector<double>* face_angle = nullptr)
{
  const double quarter = M_PI / 2.;
  const bool on_border = static_cast<bool>(is_border(v, tm));
  auto start = halfedge(v, tm);  // target(start) == v
  if(on_border)
  {
    for(auto h : CGAL::halfedges_around_target(v, tm))
      if(!is_border(h, tm) && is_border(opposite(h, tm), tm)) { start = h; break; }
  }
  else if(is_border(start, tm))
    start = opposite(next(start, tm), tm);
  real_index = 0.;
  if(is_border(start, tm)) return false;  // an isolated vertex
  double angle_sum = 0., eps_cw = 0.;
  auto h = start;
  for(;;)
  {
    angle_sum += geo.corner_angle[idx.h(h)];
    const auto c = next(h, tm);
    if(is_border(opposite(c, tm), tm)) break;
    eps_cw += eps[idx.h(c)];
    h = opposite(c, tm);
    if(h == start) break;
  }
  const double defect = (on_border ? M_PI : 2. * M_PI) - angle_sum;
  real_index = (defect - eps_cw) / quarter;  // sum of eps counterclockwise = -eps_cw
  if(on_border && face_angle != nullptr)
  {
    // start: the boundary halfedge into v (first face); next(h): the one out of v (last face).
    // The corner at v is (direction in + pi) - (direction out); snapped, each direction loses delta.
    auto delta = [&](typename boost::graph_traits<TriangleMesh>::halfedge_descriptor b) {
      const double x = geo.halfedge_angle[idx.h(b)] - (*face_angle)[idx.f(face(b, tm))];
      return x - quarter * std::round(x / quarter);
    };
    real_index += (delta(start) - delta(next(h, tm))) / quarter;
  }
  return true;
}

} // namespace internal
} // namespace Shear_seamless_parameterization
} // namespace CGAL

#endif // CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_INTERNAL_VERTEX_INDEX_H
