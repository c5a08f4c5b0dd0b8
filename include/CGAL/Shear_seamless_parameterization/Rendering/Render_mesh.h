// Copyright (c) 2026 The Shear_seamless_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Shear_seamless_parameterization team

#ifndef CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_RENDERING_RENDER_MESH_H
#define CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_RENDERING_RENDER_MESH_H

#include <CGAL/Shear_seamless_parameterization/Triangle_jacobian.h>
#include <CGAL/Shear_seamless_parameterization/distortion.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>

#include <Eigen/Dense>

#include <array>
#include <cmath>
#include <vector>

namespace CGAL {
namespace Shear_seamless_parameterization {

/// \ingroup PkgShearSeamlessParameterizationRendering
/// What the renderer draws, taken out of a mesh and its parametrization once: positions,
/// triangles, the UVs of every face corner, the shear distortion theta of every face (degrees),
/// and the cones. Independent of the mesh data structure.
struct Render_mesh
{
  std::vector<Eigen::Vector3d> positions;           ///< vertex positions
  std::vector<std::array<int, 3>> triangles;        ///< vertex indices per face
  std::vector<std::array<Eigen::Vector2d, 3>> uvs;  ///< UV of each corner, per face
  std::vector<double> theta;                        ///< shear distortion per face, degrees
  std::vector<double> area;                         ///< surface area per face
  std::vector<int> cone_vertices;                   ///< vertices with a non-zero cone index
  std::vector<int> cone_indices;                    ///< their indices (quarter turns)
  /// UV edges on the border of the cut mesh (seam and mesh border), per face: corner `k` to `k+1`
  std::vector<std::array<bool, 3>> cut_edge;
  /// feature edges per face (corner `k` to `k+1`), drawn as lines by the figures
  /// (`Figure_options::mark_features`); empty: none (`set_feature_edges()` fills it)
  std::vector<std::array<bool, 3>> feature_edge;

  /// the total surface area
  double total_area() const
  {
    double a = 0.;
    for(double x : area) a += x;
    return a;
  }
  /// the total UV area (signed)
  double total_uv_area() const
  {
    double a = 0.;
    for(const auto& t : uvs)
    {
      const Eigen::Vector2d e1 = t[1] - t[0], e2 = t[2] - t[0];
      a += 0.5 * (e1.x() * e2.y() - e1.y() * e2.x());
    }
    return a;
  }
};

/// \ingroup PkgShearSeamlessParameterizationRendering
/// builds a `Render_mesh` from a triangle mesh, its corner UVs (as `parameterize()` writes
/// them: `get(corner_uv, h)` is the UV of the corner at `target(h)` in `face(h)`) and its
/// cone indices. A UV edge is a cut edge when the two faces of the edge give its ends
/// different UVs, or when it is on the mesh border.
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \tparam CornerUVMap a `ReadablePropertyMap` from halfedges to a 2D point
/// \tparam VertexIndexMap a `ReadablePropertyMap` from vertices to `int` (cone indices)
template <class TriangleMesh, class CornerUVMap, class VertexIndexMap>
Render_mesh make_render_mesh(const TriangleMesh& tm, CornerUVMap corner_uv, VertexIndexMap cone_index)
{
  Render_mesh r;
  const auto vpm = get(CGAL::vertex_point, tm);
  auto vindex = get(CGAL::dynamic_vertex_property_t<int>(), tm);
  int n = 0;
  for(auto v : vertices(tm))
  {
    const auto& p = get(vpm, v);
    r.positions.emplace_back(p.x(), p.y(), p.z());
    put(vindex, v, n);
    if(get(cone_index, v) != 0)
    {
      r.cone_vertices.push_back(n);
      r.cone_indices.push_back(get(cone_index, v));
    }
    ++n;
  }
  auto uv_of = [&](typename boost::graph_traits<TriangleMesh>::halfedge_descriptor h) {
    const auto q = get(corner_uv, h);
    return Eigen::Vector2d(q.x(), q.y());
  };
  for(auto f : faces(tm))
  {
    const auto h0 = halfedge(f, tm);
    const auto h1 = next(h0, tm), h2 = next(h1, tm);
    // corner k at source of the k-th halfedge: corners at target(h2), target(h0), target(h1)
    r.triangles.push_back({get(vindex, target(h2, tm)), get(vindex, target(h0, tm)), get(vindex, target(h1, tm))});
    r.uvs.push_back({uv_of(h2), uv_of(h0), uv_of(h1)});
    const auto& t = r.triangles.back();
    const Triangle_jacobian tj(r.positions[std::size_t(t[0])], r.positions[std::size_t(t[1])], r.positions[std::size_t(t[2])]);
    const auto& u = r.uvs.back();
    const Eigen::Matrix2d J = tj.jacobian(u[0].x(), u[0].y(), u[1].x(), u[1].y(), u[2].x(), u[2].y());
    r.theta.push_back(tj.is_degenerate() ? 0. : shear_distortion(J));
    r.area.push_back(tj.area());
    // edge k goes from corner k to corner k+1: halfedges h0 (corner 0 -> 1), h1, h2
    std::array<bool, 3> cut{{false, false, false}};
    const std::array<decltype(h0), 3> hs{{h0, h1, h2}};
    for(int k = 0; k < 3; ++k)
    {
      const auto o = opposite(hs[std::size_t(k)], tm);
      if(is_border(o, tm)) { cut[std::size_t(k)] = true; continue; }
      // the same edge seen from the other face: its corners at source and target of hs[k]
      const Eigen::Vector2d a = uv_of(prev(hs[std::size_t(k)], tm)), b = uv_of(hs[std::size_t(k)]);
      const Eigen::Vector2d a2 = uv_of(o), b2 = uv_of(prev(o, tm));
      const double scale = (std::max)({a.norm(), b.norm(), 1e-300});
      cut[std::size_t(k)] = (a - a2).norm() > 1e-9 * scale || (b - b2).norm() > 1e-9 * scale;
    }
    r.cut_edge.push_back(cut);
  }
  return r;
}

/// \ingroup PkgShearSeamlessParameterizationRendering
/// sets `r.feature_edge` from the edges of `tm` marked in `feature` (`r` made by
/// `make_render_mesh()` from `tm`: its faces in the order of `faces(tm)`)
/// \tparam EdgeBoolMap a `ReadablePropertyMap` from edges to `bool`
/// \return the number of feature edges
template <class TriangleMesh, class EdgeBoolMap>
std::size_t set_feature_edges(Render_mesh& r, const TriangleMesh& tm, EdgeBoolMap feature)
{
  r.feature_edge.assign(r.triangles.size(), {{false, false, false}});
  std::size_t i = 0, count = 0;
  for(auto f : faces(tm))
  {
    if(i >= r.feature_edge.size()) break;
    const auto h0 = halfedge(f, tm);
    const std::array<decltype(h0), 3> hs{{h0, next(h0, tm), next(next(h0, tm), tm)}};
    for(int k = 0; k < 3; ++k)
      if(get(feature, edge(hs[std::size_t(k)], tm))) r.feature_edge[i][std::size_t(k)] = true;
    ++i;
  }
  for(auto e : edges(tm)) if(get(feature, e)) ++count;
  return count;
}

} // namespace Shear_seamless_parameterization
} // namespace CGAL

#endif // CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_RENDERING_RENDER_MESH_H
