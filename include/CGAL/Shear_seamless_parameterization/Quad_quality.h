// Copyright (c) 2026 The Shear_seamless_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Shear_seamless_parameterization team

#ifndef CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_QUAD_QUALITY_H
#define CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_QUAD_QUALITY_H

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Shear_seamless_parameterization {

/// \ingroup PkgShearSeamlessParameterizationQuads
/// the quality of one quad (or polygon) of a quad mesh.
struct Quad_cell_quality
{
  /// the smallest scaled Jacobian of its corners: at corner `i` with edges `a` (to the next
  /// corner) and `b` (to the previous one), `(a x b) . n / (|a| |b|)` with `n` the unit
  /// (Newell) normal of the cell; 1 for a rectangle, `sin(angle)` for a planar convex corner,
  /// `<= 0` for a corner that folds over
  double min_scaled_jacobian = 0.;
  /// the scaled Jacobian of each corner
  std::vector<double> corner_scaled_jacobians;
  /// its corner angles, in degrees (in [0, 180]; a folded corner has a negative scaled Jacobian)
  std::vector<double> corner_angles;
  /// its longest edge over its shortest edge (1 for a square)
  double aspect_ratio = 1.;
  /// its unit Newell normal (the normal of the scaled Jacobians; 0 for a degenerate polygon)
  std::array<double, 3> normal{{0., 0., 0.}};
};

/// \ingroup PkgShearSeamlessParameterizationQuads
/// statistics over the faces of a quad mesh (see `quad_quality()`); `to_json()` writes them.
struct Quad_quality_statistics
{
  std::size_t faces = 0;                      ///< faces measured
  std::size_t corners = 0;                    ///< corners measured
  double mean_scaled_jacobian = 0.;           ///< mean over the faces of their minimum corner scaled Jacobian
  double min_scaled_jacobian = 0.;            ///< minimum over all corners
  std::size_t non_positive_corners = 0;       ///< corners with scaled Jacobian <= 0
  double mean_angle_deviation = 0.;           ///< mean of |corner angle - 90| in degrees
  double max_angle_deviation = 0.;            ///< max of |corner angle - 90| in degrees
  double fraction_within_10_degrees = 0.;     ///< fraction of corners with |angle - 90| <= 10
  double mean_aspect_ratio = 0.;              ///< mean over the faces
  double max_aspect_ratio = 0.;               ///< max over the faces
  double mean_edge_length = 0.;               ///< mean over the face sides (interior edges twice)
  double edge_length_deviation = 0.;          ///< standard deviation of the side lengths over their mean

  /// returns the statistics as one JSON object
  std::string to_json() const
  {
    std::ostringstream s;
    s.precision(10);
    s << "{\"faces\": " << faces << ", \"corners\": " << corners << ", \"mean_scaled_jacobian\": " << mean_scaled_jacobian
      << ", \"min_scaled_jacobian\": " << min_scaled_jacobian << ", \"non_positive_corners\": " << non_positive_corners
      << ", \"mean_angle_deviation_deg\": " << mean_angle_deviation << ", \"max_angle_deviation_deg\": " << max_angle_deviation
      << ", \"fraction_within_10_deg\": " << fraction_within_10_degrees << ", \"mean_aspect_ratio\": " << mean_aspect_ratio
      << ", \"max_aspect_ratio\": " << max_aspect_ratio << ", \"mean_edge_length\": " << mean_edge_length
      << ", \"edge_length_deviation\": " << edge_length_deviation << "}";
    return s.str();
  }
};

/// \ingroup PkgShearSeamlessParameterizationQuads
/// returns the quality of a polygon given by its corners in order (counterclockwise seen from
/// the side its normal points to).
/// \tparam Point_3 a 3D point type with `x()`, `y()`, `z()`
template <class Point_3>
Quad_cell_quality polygon_quality(const std::vector<Point_3>& corners)
{
  typedef std::array<double, 3> V;
  const std::size_t n = corners.size();
  auto at = [&](std::size_t i) { return V{double(corners[i % n].x()), double(corners[i % n].y()), double(corners[i % n].z())}; };
  auto sub = [](const V& a, const V& b) { return V{a[0] - b[0], a[1] - b[1], a[2] - b[2]}; };
  auto cross = [](const V& a, const V& b) { return V{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}; };
  auto dot = [](const V& a, const V& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; };
  Quad_cell_quality q;
  if(n < 3) return q;
  V normal{0, 0, 0};  // Newell
  for(std::size_t i = 0; i < n; ++i)
  {
    const V a = at(i), b = at(i + 1);
    normal[0] += (a[1] - b[1]) * (a[2] + b[2]);
    normal[1] += (a[2] - b[2]) * (a[0] + b[0]);
    normal[2] += (a[0] - b[0]) * (a[1] + b[1]);
  }
  const double nl = std::sqrt(dot(normal, normal));
  if(nl > 0)
    for(double& c : normal) c /= nl;
  q.min_scaled_jacobian = (std::numeric_limits<double>::max)();
  double lmin = (std::numeric_limits<double>::max)(), lmax = 0.;
  for(std::size_t i = 0; i < n; ++i)
  {
    const V p = at(i + n), a = sub(at(i + 1), p), b = sub(at(i + n - 1), p);
    const double la = std::sqrt(dot(a, a)), lb = std::sqrt(dot(b, b));
    lmin = (std::min)(lmin, la);
    lmax = (std::max)(lmax, la);
    const double sj = la > 0 && lb > 0 ? dot(cross(a, b), normal) / (la * lb) : 0.;
    q.min_scaled_jacobian = (std::min)(q.min_scaled_jacobian, sj);
    q.corner_scaled_jacobians.push_back(sj);
    const double c = la > 0 && lb > 0 ? (std::max)(-1., (std::min)(1., dot(a, b) / (la * lb))) : 1.;
    q.corner_angles.push_back(std::acos(c) * 180. / M_PI);
  }
  q.aspect_ratio = lmin > 0 ? lmax / lmin : std::numeric_limits<double>::infinity();
  q.normal = normal;
  return q;
}

/// \ingroup PkgShearSeamlessParameterizationQuads
/// computes the quality of every face of a polygon mesh (`extract_quads()`' output) and its
/// statistics.
/// \tparam PolygonMesh a model of `FaceListGraph` with an internal vertex point map
/// \param pm the mesh
/// \param per_face if not null, receives the quality of each face in `faces(pm)` order
/// \return the statistics
template <class PolygonMesh>
Quad_quality_statistics quad_quality(const PolygonMesh& pm, std::vector<Quad_cell_quality>* per_face = nullptr)
{
  typedef typename boost::property_traits<typename boost::property_map<PolygonMesh, CGAL::vertex_point_t>::const_type>::value_type Point;
  Quad_quality_statistics s;
  s.min_scaled_jacobian = (std::numeric_limits<double>::max)();
  double sum_sj = 0, sum_dev = 0, sum_aspect = 0, sum_l = 0, sum_l2 = 0;
  std::size_t within = 0, sides = 0;
  if(per_face != nullptr) per_face->clear();
  for(auto f : faces(pm))
  {
    std::vector<Point> corners;
    for(auto h : CGAL::halfedges_around_face(halfedge(f, pm), pm)) corners.push_back(get(CGAL::vertex_point, pm, target(h, pm)));
    const Quad_cell_quality q = polygon_quality(corners);
    for(std::size_t i = 0; i < corners.size(); ++i)
    {
      const auto& a = corners[i];
      const auto& b = corners[(i + 1) % corners.size()];
      const double dx = double(a.x() - b.x()), dy = double(a.y() - b.y()), dz = double(a.z() - b.z());
      const double l = std::sqrt(dx * dx + dy * dy + dz * dz);
      sum_l += l;
      sum_l2 += l * l;
      ++sides;
    }
    ++s.faces;
    sum_sj += q.min_scaled_jacobian;
    s.min_scaled_jacobian = (std::min)(s.min_scaled_jacobian, q.min_scaled_jacobian);
    sum_aspect += q.aspect_ratio;
    s.max_aspect_ratio = (std::max)(s.max_aspect_ratio, q.aspect_ratio);
    for(double sj : q.corner_scaled_jacobians) s.non_positive_corners += !(sj > 0.);
    const Quad_cell_quality& qq = q;
    for(double ang : qq.corner_angles)
    {
      const double dev = std::abs(ang - 90.);
      sum_dev += dev;
      s.max_angle_deviation = (std::max)(s.max_angle_deviation, dev);
      within += dev <= 10.;
      ++s.corners;
    }
    if(per_face != nullptr) per_face->push_back(q);
  }
  if(s.faces == 0)
  {
    s.min_scaled_jacobian = 0.;
    return s;
  }
  s.mean_scaled_jacobian = sum_sj / double(s.faces);
  s.mean_aspect_ratio = sum_aspect / double(s.faces);
  if(s.corners > 0)
  {
    s.mean_angle_deviation = sum_dev / double(s.corners);
    s.fraction_within_10_degrees = double(within) / double(s.corners);
  }
  if(sides > 0)
  {
    s.mean_edge_length = sum_l / double(sides);
    const double var = (std::max)(0., sum_l2 / double(sides) - s.mean_edge_length * s.mean_edge_length);
    s.edge_length_deviation = s.mean_edge_length > 0 ? std::sqrt(var) / s.mean_edge_length : 0.;
  }
  return s;
}

} // namespace Shear_seamless_parameterization
} // namespace CGAL

#endif // CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_QUAD_QUALITY_H
