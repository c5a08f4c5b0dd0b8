// Copyright (c) 2026 The Shear_seamless_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Shear_seamless_parameterization team

#ifndef CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_RENDERING_RENDER_FIGURES_H
#define CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_RENDERING_RENDER_FIGURES_H

#include <CGAL/Shear_seamless_parameterization/Rendering/Image.h>
#include <CGAL/Shear_seamless_parameterization/Rendering/Rasterizer.h>
#include <CGAL/Shear_seamless_parameterization/Rendering/Render_mesh.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Shear_seamless_parameterization {

/// \ingroup PkgShearSeamlessParameterizationRendering
/// Options of the figures.
struct Figure_options
{
  int width = 800;                 ///< image width in pixels
  int height = 800;                ///< image height in pixels
  int supersampling = 2;           ///< samples per pixel along each axis (anti-aliasing); 1 = none
  double checker_size = 0.;        ///< edge length of a checker square in UV units; 0 = from `checker_squares`
  double checker_squares = 1000.;  ///< with `checker_size == 0`: about this many squares on the whole surface
  double theta_max = 20.;          ///< theta (degrees) at the top of the heat color scale
  bool mark_cones = true;          ///< draw the cones (red: positive index, blue: negative)
  bool shading = true;             ///< Lambert shading with a light near the viewer
  std::optional<Orthographic_view> view;  ///< the camera; empty = `Orthographic_view::fitting()`
  Rgb background = Rgb(255, 255, 255);    ///< background color
  Rgb checker_light = Rgb(245, 245, 245); ///< light squares
  Rgb checker_dark = Rgb(70, 110, 185);   ///< dark squares
};

namespace internal {

inline Eigen::Vector3d face_normal(const Render_mesh& m, int f)
{
  const auto& t = m.triangles[std::size_t(f)];
  const Eigen::Vector3d n = (m.positions[std::size_t(t[1])] - m.positions[std::size_t(t[0])])
                                .cross(m.positions[std::size_t(t[2])] - m.positions[std::size_t(t[0])]);
  const double l = n.norm();
  return l > 0. ? Eigen::Vector3d(n / l) : Eigen::Vector3d::Zero();
}

// Renders `m` with `color(face, barycentric)` per pixel, shaded, cones marked, supersampled.
template <class ColorOf>
Rgb_image render_surface(const Render_mesh& m, const Figure_options& o, int width, int height, ColorOf color)
{
  const int ss = (std::max)(o.supersampling, 1);
  const Orthographic_view view = o.view ? *o.view : Orthographic_view::fitting(m);
  const Rasterizer r(m, view, width * ss, height * ss);
  // headlight from the upper left of the viewer; two-sided (open meshes show their back)
  const Eigen::Vector3d light = (-view.direction + 0.35 * view.up - 0.25 * view.right).normalized();
  std::vector<double> lambert(m.triangles.size(), 1.);
  if(o.shading)
    for(std::size_t f = 0; f < m.triangles.size(); ++f)
      lambert[f] = 0.3 + 0.7 * std::abs(face_normal(m, int(f)).dot(light));
  Rgb_image big(width * ss, height * ss, o.background);
  for(int y = 0; y < big.height(); ++y)
    for(int x = 0; x < big.width(); ++x)
    {
      const int f = r.face(x, y);
      if(f >= 0) big(x, y) = color(f, r.barycentric(x, y)).scaled(lambert[std::size_t(f)]);
    }
  if(o.mark_cones && !m.positions.empty())
  {
    double diag = 0.;
    Eigen::Vector3d lo = m.positions[0], hi = m.positions[0];
    for(const auto& p : m.positions) { lo = lo.cwiseMin(p); hi = hi.cwiseMax(p); }
    diag = (hi - lo).norm();
    const double radius = 0.006 * (std::min)(big.width(), big.height()) + 1.;
    for(std::size_t k = 0; k < m.cone_vertices.size(); ++k)
    {
      const Eigen::Vector3d q = r.project(m.positions[std::size_t(m.cone_vertices[k])]);
      const int px = int(q.x()), py = int(q.y());
      if(px < 0 || py < 0 || px >= big.width() || py >= big.height()) continue;
      if(!(q.z() <= r.depth(px, py) + 0.01 * diag)) continue;  // hidden
      big.fill_disk(q.x(), q.y(), radius + ss, Rgb(0, 0, 0));
      big.fill_disk(q.x(), q.y(), radius, m.cone_indices[k] > 0 ? Rgb(230, 30, 30) : Rgb(30, 80, 230));
    }
  }
  return big.downsampled(ss);
}

inline std::string format_fixed(double v, int digits)
{
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << v;
  return s.str();
}

} // namespace internal

/// \ingroup PkgShearSeamlessParameterizationRendering
/// the checker square size of `o` for `m`: `o.checker_size`, or the side of a square such that
/// about `o.checker_squares` of them cover the map's total UV area
inline double checker_size(const Render_mesh& m, const Figure_options& o)
{
  if(o.checker_size > 0.) return o.checker_size;
  const double a = std::abs(m.total_uv_area());
  return a > 0. ? std::sqrt(a / (std::max)(o.checker_squares, 1.)) : 1.;
}

/// \ingroup PkgShearSeamlessParameterizationRendering
/// renders the checkerboard of the UV map pulled back to the surface (per pixel: the UV of the
/// sample interpolated in its face), shaded, with the cones marked, as in the paper's figures
inline Rgb_image render_checkerboard(const Render_mesh& m, const Figure_options& o = Figure_options())
{
  const double s = checker_size(m, o);
  return internal::render_surface(m, o, o.width, o.height, [&](int f, const Eigen::Vector3d& b) {
    const auto& uv = m.uvs[std::size_t(f)];
    const Eigen::Vector2d p = b[0] * uv[0] + b[1] * uv[1] + b[2] * uv[2];
    const long parity = long(std::floor(p.x() / s)) + long(std::floor(p.y() / s));
    return (parity % 2 == 0) ? o.checker_light : o.checker_dark;
  });
}

/// \ingroup PkgShearSeamlessParameterizationRendering
/// draws a vertical heat color bar from 0 to `top` with its title, into an image of the
/// given size
inline Rgb_image render_color_bar(int width, int height, double top, const std::string& title, Rgb background = Rgb(255, 255, 255))
{
  Rgb_image bar(width, height, background);
  const int scale = (std::max)(1, height / 400);
  const int x0 = width / 6, x1 = x0 + (std::max)(width / 5, 8);
  const int y0 = height / 5, y1 = height - height / 5;
  for(int y = y0; y < y1; ++y) bar.fill_rectangle(x0, y, x1, y + 1, heat_color(double(y1 - 1 - y) / double(y1 - y0 - 1)));
  for(int y = y0 - 1; y <= y1; y += y1 - y0 + 1) bar.fill_rectangle(x0 - 1, y, x1 + 1, y + 1, Rgb(0, 0, 0));
  bar.fill_rectangle(x0 - 1, y0 - 1, x0, y1 + 1, Rgb(0, 0, 0));
  bar.fill_rectangle(x1, y0 - 1, x1 + 1, y1 + 1, Rgb(0, 0, 0));
  for(int k = 0; k <= 4; ++k)
  {
    const double v = top * k / 4.;
    const int y = y1 - int(std::round((y1 - y0) * k / 4.));
    bar.fill_rectangle(x1, y, x1 + 4 * scale, y + 1, Rgb(0, 0, 0));
    const std::string label = internal::format_fixed(v, v == std::floor(v) ? 0 : 1) + (k == 4 ? "+" : "");
    bar.draw_text(x1 + 6 * scale, y - Rgb_image::text_height(scale) / 2, label, scale, Rgb(0, 0, 0));
  }
  bar.draw_text((std::max)(0, (width - Rgb_image::text_width(title, scale)) / 2), y0 - 4 * Rgb_image::text_height(scale), title, scale,
                Rgb(0, 0, 0));
  return bar;
}

/// \ingroup PkgShearSeamlessParameterizationRendering
/// renders the shear distortion theta per face (degrees, heat colors from 0 to
/// `o.theta_max`, clamped), shaded, with a color bar on the right
inline Rgb_image render_theta_map(const Render_mesh& m, const Figure_options& o = Figure_options())
{
  const int bar_width = (std::max)(o.width / 6, 60);
  const Rgb_image surface = internal::render_surface(m, o, o.width - bar_width, o.height, [&](int f, const Eigen::Vector3d&) {
    return heat_color(m.theta[std::size_t(f)] / o.theta_max);
  });
  Rgb_image out(o.width, o.height, o.background);
  out.paste(surface, 0, 0);
  out.paste(render_color_bar(bar_width, o.height, o.theta_max, "THETA", o.background), o.width - bar_width, 0);
  return out;
}

/// \ingroup PkgShearSeamlessParameterizationRendering
/// renders the UV layout in the plane: every face filled with its theta heat color, the
/// border of the cut mesh (seams and mesh border) in black
inline Rgb_image render_uv_layout(const Render_mesh& m, const Figure_options& o = Figure_options())
{
  // a planar copy of the mesh, one vertex per corner, seen from above
  Render_mesh flat;
  for(std::size_t f = 0; f < m.uvs.size(); ++f)
  {
    const int base = int(flat.positions.size());
    for(int k = 0; k < 3; ++k)
      flat.positions.emplace_back(m.uvs[f][std::size_t(k)].x(), m.uvs[f][std::size_t(k)].y(), 0.);
    flat.triangles.push_back({base, base + 1, base + 2});
    flat.area.push_back(1.);
  }
  Figure_options fo = o;
  fo.shading = false;
  fo.mark_cones = false;
  fo.view = Orthographic_view::looking_along(-Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::Zero());
  const int ss = (std::max)(o.supersampling, 1);
  const Rasterizer r(flat, *fo.view, o.width * ss, o.height * ss);
  Rgb_image big(o.width * ss, o.height * ss, o.background);
  for(int y = 0; y < big.height(); ++y)
    for(int x = 0; x < big.width(); ++x)
    {
      const int f = r.face(x, y);
      if(f >= 0) big(x, y) = heat_color(m.theta[std::size_t(f)] / o.theta_max);
    }
  for(std::size_t f = 0; f < m.uvs.size(); ++f)
    for(int k = 0; k < 3; ++k)
      if(m.cut_edge.size() == m.uvs.size() && m.cut_edge[f][std::size_t(k)])
      {
        const Eigen::Vector3d a = r.project(flat.positions[3 * f + std::size_t(k)]);
        const Eigen::Vector3d b = r.project(flat.positions[3 * f + std::size_t((k + 1) % 3)]);
        big.draw_line(a.x(), a.y(), b.x(), b.y(), 1.2 * ss, Rgb(0, 0, 0));
      }
  return big.downsampled(ss);
}

/// \ingroup PkgShearSeamlessParameterizationRendering
/// puts images side by side (top-aligned, a gap between them) with a caption centered under
/// each (one line of text per entry of `captions[i]`), like the paper's Figure 1
inline Rgb_image side_by_side(const std::vector<Rgb_image>& images, const std::vector<std::vector<std::string>>& captions,
                              Rgb background = Rgb(255, 255, 255))
{
  int width = 0, height = 0;
  const int gap = 16;
  int scale = 2;
  std::size_t lines = 0;
  for(const auto& c : captions) lines = (std::max)(lines, c.size());
  for(const auto& im : images)
  {
    width += im.width() + gap;
    height = (std::max)(height, im.height());
  }
  width = (std::max)(width - gap, 1);
  const int line_height = Rgb_image::text_height(scale) + 8;
  Rgb_image out(width, height + int(lines) * line_height + 12, background);
  int x = 0;
  for(std::size_t i = 0; i < images.size(); ++i)
  {
    out.paste(images[i], x, 0);
    if(i < captions.size())
      for(std::size_t l = 0; l < captions[i].size(); ++l)
      {
        const std::string& t = captions[i][l];
        out.draw_text(x + (images[i].width() - Rgb_image::text_width(t, scale)) / 2, height + 6 + int(l) * line_height, t, scale, Rgb(0, 0, 0));
      }
    x += images[i].width() + gap;
  }
  return out;
}

} // namespace Shear_seamless_parameterization
} // namespace CGAL

#endif // CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_RENDERING_RENDER_FIGURES_H
