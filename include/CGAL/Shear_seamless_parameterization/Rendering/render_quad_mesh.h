// Copyright (c) 2026 The Shear_seamless_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Shear_seamless_parameterization team

#ifndef CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_RENDERING_RENDER_QUAD_MESH_H
#define CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_RENDERING_RENDER_QUAD_MESH_H

// The picture of a quad mesh: its faces shaded in the heat color of their worst corner angle,
// its edges drawn on the surface (the renderer's feature lines).

#include <CGAL/Shear_seamless_parameterization/Rendering/Render_mesh.h>
#include <CGAL/Shear_seamless_parameterization/Rendering/render_figures.h>

#include <CGAL/Surface_mesh.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <vector>

namespace CGAL {
namespace Shear_seamless_parameterization {

/// \ingroup PkgShearSeamlessParameterizationRendering
/// builds a `Render_mesh` of a polygon mesh (a quad mesh from `extract_quads()`): each face
/// fanned into triangles from its first corner, the face's sides marked as feature edges (the
/// fan's diagonals not), and as the per-face value (`Render_mesh::theta`) the face's largest
/// `|corner angle - 90|` in degrees. No UVs, no cones.
/// \tparam Point_3 the point type of the mesh
template <class Point_3>
Render_mesh make_quad_render_mesh(const CGAL::Surface_mesh<Point_3>& quads)
{
  typedef CGAL::Surface_mesh<Point_3> Mesh;
  Render_mesh r;
  std::vector<int> index(quads.number_of_vertices() + quads.number_of_removed_vertices(), -1);
  for(typename Mesh::Vertex_index v : quads.vertices())
  {
    const Point_3& p = quads.point(v);
    index[std::size_t(v)] = int(r.positions.size());
    r.positions.emplace_back(double(p.x()), double(p.y()), double(p.z()));
  }
  for(typename Mesh::Face_index f : quads.faces())
  {
    std::vector<int> c;
    for(typename Mesh::Vertex_index v : vertices_around_face(quads.halfedge(f), quads)) c.push_back(index[std::size_t(v)]);
    const std::size_t n = c.size();
    if(n < 3) continue;
    double worst = 0.;
    for(std::size_t i = 0; i < n; ++i)
    {
      const Eigen::Vector3d& p = r.positions[std::size_t(c[i])];
      const Eigen::Vector3d a = r.positions[std::size_t(c[(i + n - 1) % n])] - p, b = r.positions[std::size_t(c[(i + 1) % n])] - p;
      const double la = a.norm(), lb = b.norm();
      const double angle = la > 0. && lb > 0. ? std::acos((std::max)(-1., (std::min)(1., a.dot(b) / (la * lb)))) * 180. / M_PI : 0.;
      worst = (std::max)(worst, std::abs(angle - 90.));
    }
    for(std::size_t k = 1; k + 1 < n; ++k)
    {
      r.triangles.push_back({{c[0], c[k], c[k + 1]}});
      // sides: (c0, c1) in the first triangle, (c_k, c_k+1) in every one, (c_n-1, c0) in the last
      r.feature_edge.push_back({{k == 1, true, k + 2 == n}});
      r.theta.push_back(worst);
      const Eigen::Vector3d e1 = r.positions[std::size_t(c[k])] - r.positions[std::size_t(c[0])];
      const Eigen::Vector3d e2 = r.positions[std::size_t(c[k + 1])] - r.positions[std::size_t(c[0])];
      r.area.push_back(0.5 * e1.cross(e2).norm());
      r.uvs.push_back({{Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()}});
      r.cut_edge.push_back({{false, false, false}});
    }
  }
  return r;
}

/// \ingroup PkgShearSeamlessParameterizationRendering
/// renders a quad mesh made by `make_quad_render_mesh()`: each face in the heat color of its
/// largest `|corner angle - 90|` (0 to `o.theta_max` degrees), shaded, its edges drawn as lines
/// (`o.feature_line_width`, `o.feature_color`), with a color bar on the right
inline Rgb_image render_quad_mesh(const Render_mesh& m, const Figure_options& o = Figure_options())
{
  Figure_options q = o;
  q.mark_features = true;
  q.mark_cones = false;
  return internal::render_face_heat_map(m, q, "ANGLE");
}

} // namespace Shear_seamless_parameterization
} // namespace CGAL

#endif // CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_RENDERING_RENDER_QUAD_MESH_H
