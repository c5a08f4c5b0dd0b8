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
#include <cstddef>
#include <initializer_list>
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
  /// draw the feature edges of the mesh (`Render_mesh::feature_edge`, e.g. the feature curves
  /// made iso-lines, paper Figs. 9-10) as lines of `feature_color` on the surface
  bool mark_features = true;
  double feature_line_width = 2.;  ///< width of the feature lines in output pixels
  Rgb feature_color = Rgb(235, 120, 0);   ///< color of the feature lines
  bool shading = true;             ///< Lambert shading with a light near the viewer
  std::optional<Orthographic_view> view;  ///< the camera; empty = `Orthographic_view::fitting()`
  /// the supersampled picture is drawn in horizontal strips of whole output rows, each of at
  /// most this many samples (but at least one output row), and each box-filtered into the
  /// output before the next is drawn; 0 = all in one strip. The picture is the same for every
  /// value; memory is the output plus about 11 bytes per sample of a strip.
  std::size_t max_strip_samples = std::size_t(1) << 18;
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

// Why strips: the supersampled picture is never held whole. At 8192 x 8192 pixels with 2 x 2
// supersampling it has 268 M samples, and full-frame buffers of them (face, depth, barycentric
// coordinates, colors) took 6 GB. It is drawn in horizontal strips of whole output rows instead;
// each strip is shaded, gets its overlays (cone marks, seam lines) clipped to its rows, and is
// box-filtered into the 8-bit output before the next is drawn, so memory is the output image plus
// one strip (`Figure_options::max_strip_samples`), and no page of a huge buffer is touched.
class Image_strip
{
public:
  Image_strip(int width, int row_begin, int row_end, Rgb background)
    : m_row_begin(row_begin), m_row_end(row_end), m_pixels(width, row_end - row_begin, background) {}
  int width() const { return m_pixels.width(); }
  int row_begin() const { return m_row_begin; }
  int row_end() const { return m_row_end; }
  // `y` is a row of the whole picture
  Rgb& operator()(int x, int y) { return m_pixels(x, y - m_row_begin); }
  const Rgb& operator()(int x, int y) const { return m_pixels(x, y - m_row_begin); }
  // the pixels of the disk / line of the whole picture that are in this strip
  void fill_disk(double cx, double cy, double radius, Rgb c)
  {
    disk_pixels(cx, cy, radius, width(), m_row_begin, m_row_end, [&](int x, int y) { (*this)(x, y) = c; });
  }
  void draw_line(double x0, double y0, double x1, double y1, double line_width, Rgb c)
  {
    line_pixels(x0, y0, x1, y1, line_width, width(), m_row_begin, m_row_end, [&](int x, int y) { (*this)(x, y) = c; });
  }
  // moves to other rows (at most as many as at construction), filled with `background`
  void reset(int row_begin, int row_end, Rgb background)
  {
    m_row_begin = row_begin;
    m_row_end = row_end;
    for(int y = row_begin; y < row_end; ++y)
      for(int x = 0; x < width(); ++x) (*this)(x, y) = background;
  }

private:
  int m_row_begin, m_row_end;
  Rgb_image m_pixels;
};

// Draws the `width` x `height` picture seen by `r` (a frame of `ss` times that size, supersampled)
// into `out` with its top-left corner at `(x0, y0)`, strip by strip: `shade(face, x, y)` colors the
// covered samples, `overlay(strip)` draws over a strip's samples, then each output pixel is the
// mean of its `ss` x `ss` samples.
template <class Shade, class Overlay>
void render_in_strips(Rgb_image& out, int x0, int y0, int width, int height, int ss, std::size_t max_strip_samples,
                      Rasterizer& r, Rgb background, Shade shade, Overlay overlay)
{
  if(width <= 0 || height <= 0) return;
  const std::size_t row_samples = std::size_t(width) * std::size_t(ss) * std::size_t(ss);
  const int rows = max_strip_samples == 0 ? height
                                          : int((std::max)(std::size_t(1), (std::min)(std::size_t(height), max_strip_samples / row_samples)));
  Image_strip strip(width * ss, 0, rows * ss, background);
  const int n = ss * ss;
  for(int y_out = 0; y_out < height; y_out += rows)
  {
    const int rows_here = (std::min)(rows, height - y_out);
    r.rasterize_rows(y_out * ss, (y_out + rows_here) * ss);
    strip.reset(y_out * ss, (y_out + rows_here) * ss, background);
    for(int y = strip.row_begin(); y < strip.row_end(); ++y)
      for(int x = 0; x < strip.width(); ++x)
      {
        const int f = r.face(x, y);
        if(f >= 0) strip(x, y) = shade(f, x, y);
      }
    overlay(strip);
    for(int j = 0; j < rows_here; ++j)
      for(int i = 0; i < width; ++i)
      {
        int s[3] = {0, 0, 0};
        for(int b = 0; b < ss; ++b)
          for(int a = 0; a < ss; ++a)
          {
            const Rgb& p = strip(i * ss + a, (y_out + j) * ss + b);
            s[0] += p.r;
            s[1] += p.g;
            s[2] += p.b;
          }
        // the mean rounded half up, in integers: the same as rounding s / n in floating point
        // (a quotient of integers is either exactly half-way or at least 1 / (2n) from it)
        Rgb mean;
        mean.r = std::uint8_t((2 * s[0] + n) / (2 * n));
        mean.g = std::uint8_t((2 * s[1] + n) / (2 * n));
        mean.b = std::uint8_t((2 * s[2] + n) / (2 * n));
        out.set(x0 + i, y0 + y_out + j, mean);
      }
  }
}

// Renders `m` with `color(face, barycentric)` per pixel, shaded, cones marked, supersampled,
// into the `width` x `height` rectangle of `out` at `(x0, y0)`. `color` gets the barycentric
// coordinates of the sample if `uses_barycentric`, zero otherwise.
template <class ColorOf>
void render_surface(Rgb_image& out, int x0, int y0, const Render_mesh& m, const Figure_options& o, int width, int height,
                    ColorOf color, bool uses_barycentric)
{
  if(width <= 0 || height <= 0) return;
  const int ss = (std::max)(o.supersampling, 1);
  const Orthographic_view view = o.view ? *o.view : Orthographic_view::fitting(m);
  Rasterizer r(m, view, width * ss, height * ss, 0, 0);
  // headlight from the upper left of the viewer; two-sided (open meshes show their back)
  const Eigen::Vector3d light = (-view.direction + 0.35 * view.up - 0.25 * view.right).normalized();
  std::vector<double> lambert(m.triangles.size(), 1.);
  if(o.shading)
    for(std::size_t f = 0; f < m.triangles.size(); ++f)
      lambert[f] = 0.3 + 0.7 * std::abs(face_normal(m, int(f)).dot(light));
  // the cones to mark, with their visibility: the depth at the cone's pixel, from a one-row strip
  struct Cone
  {
    Eigen::Vector3d q;
    Rgb c;
  };
  std::vector<Cone> cones;
  const double radius = 0.006 * (std::min)(width * ss, height * ss) + 1.;
  if(o.mark_cones && !m.positions.empty())
  {
    double diag = 0.;
    Eigen::Vector3d lo = m.positions[0], hi = m.positions[0];
    for(const auto& p : m.positions) { lo = lo.cwiseMin(p); hi = hi.cwiseMax(p); }
    diag = (hi - lo).norm();
    for(std::size_t k = 0; k < m.cone_vertices.size(); ++k)
    {
      const Eigen::Vector3d q = r.project(m.positions[std::size_t(m.cone_vertices[k])]);
      if(!(q.x() > -1. && q.y() > -1. && q.x() < r.width() && q.y() < r.height())) continue;
      const int px = int(q.x()), py = int(q.y());  // truncated, as the marks have always been placed
      r.rasterize_rows(py, py + 1);
      if(!(q.z() <= r.depth(px, py) + 0.01 * diag)) continue;  // hidden
      cones.push_back({q, m.cone_indices[k] > 0 ? Rgb(230, 30, 30) : Rgb(30, 80, 230)});
    }
  }
  // feature lines: per face with a feature edge, the screen height of the triangle over each
  // edge (edge k from corner k to k+1), so that a sample's distance to edge k in samples is its
  // barycentric coordinate of corner k+2 times that height
  std::vector<std::array<double, 3>> feature_height;
  const double half_line = 0.5 * (std::max)(o.feature_line_width, 0.) * ss;
  if(o.mark_features && m.feature_edge.size() == m.triangles.size() && half_line > 0.)
  {
    feature_height.assign(m.triangles.size(), {{0., 0., 0.}});
    for(std::size_t f = 0; f < m.triangles.size(); ++f)
    {
      const auto& fe = m.feature_edge[f];
      if(!fe[0] && !fe[1] && !fe[2]) continue;
      Eigen::Vector2d q[3];
      for(int k = 0; k < 3; ++k) q[k] = r.project(m.positions[std::size_t(m.triangles[f][std::size_t(k)])]).head<2>();
      const Eigen::Vector2d e1 = q[1] - q[0], e2 = q[2] - q[0];
      const double twice_area = std::abs(e1.x() * e2.y() - e1.y() * e2.x());
      for(int k = 0; k < 3; ++k)
      {
        const double len = (q[(k + 1) % 3] - q[k]).norm();
        // an edge seen end-on (zero screen length) is not drawn
        if(fe[std::size_t(k)] && len > 0.) feature_height[f][std::size_t(k)] = twice_area / len;
      }
    }
  }
  auto on_feature_line = [&](int f, int x, int y) {
    if(feature_height.empty()) return false;
    const auto& h = feature_height[std::size_t(f)];
    if(h[0] == 0. && h[1] == 0. && h[2] == 0.) return false;
    const Eigen::Vector3d b = r.barycentric(x, y);
    for(int k = 0; k < 3; ++k)
      if(h[std::size_t(k)] > 0. && b[(k + 2) % 3] * h[std::size_t(k)] <= half_line) return true;
    return false;
  };
  int last_face = -1;
  Rgb last_color, last_shaded;
  render_in_strips(
      out, x0, y0, width, height, ss, o.max_strip_samples, r, o.background,
      [&](int f, int x, int y) {
        if(on_feature_line(f, x, y)) return o.feature_color;
        const Rgb c = color(f, uses_barycentric ? r.barycentric(x, y) : Eigen::Vector3d::Zero());
        if(f != last_face || !(c == last_color))  // neighbor samples mostly share face and color
        {
          last_face = f;
          last_color = c;
          last_shaded = c.scaled(lambert[std::size_t(f)]);
        }
        return last_shaded;
      },
      [&](Image_strip& strip) {
        for(const Cone& c : cones)
        {
          strip.fill_disk(c.q.x(), c.q.y(), radius + ss, Rgb(0, 0, 0));
          strip.fill_disk(c.q.x(), c.q.y(), radius, c.c);
        }
      });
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
  Rgb_image out(o.width, o.height, o.background);
  internal::render_surface(
      out, 0, 0, m, o, o.width, o.height,
      [&](int f, const Eigen::Vector3d& b) {
        const auto& uv = m.uvs[std::size_t(f)];
        const Eigen::Vector2d p = b[0] * uv[0] + b[1] * uv[1] + b[2] * uv[2];
        const long parity = long(std::floor(p.x() / s)) + long(std::floor(p.y() / s));
        return (parity % 2 == 0) ? o.checker_light : o.checker_dark;
      },
      true);
  return out;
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

namespace internal {

// the per-face values m.theta in heat colors (0 to o.theta_max), shaded, with a color bar
// titled `title` on the right
inline Rgb_image render_face_heat_map(const Render_mesh& m, const Figure_options& o, const std::string& title)
{
  const int bar_width = (std::max)(o.width / 6, 60);
  Rgb_image out(o.width, o.height, o.background);
  // the surface straight into the output (no full-size temporary), the bar pasted
  render_surface(
      out, 0, 0, m, o, o.width - bar_width, o.height,
      [&](int f, const Eigen::Vector3d&) { return heat_color(m.theta[std::size_t(f)] / o.theta_max); }, false);
  out.paste(render_color_bar(bar_width, o.height, o.theta_max, title, o.background), o.width - bar_width, 0);
  return out;
}

} // namespace internal

/// \ingroup PkgShearSeamlessParameterizationRendering
/// renders the shear distortion theta per face (degrees, heat colors from 0 to
/// `o.theta_max`, clamped), shaded, with a color bar on the right
inline Rgb_image render_theta_map(const Render_mesh& m, const Figure_options& o = Figure_options())
{
  return internal::render_face_heat_map(m, o, "THETA");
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
  Rgb_image out(o.width, o.height, o.background);
  if(o.width <= 0 || o.height <= 0) return out;
  Rasterizer r(flat, *fo.view, o.width * ss, o.height * ss, 0, 0);
  // the cut edges in the supersampled frame, drawn into each strip
  std::vector<std::array<double, 4>> lines;
  for(std::size_t f = 0; f < m.uvs.size(); ++f)
    for(int k = 0; k < 3; ++k)
      if(m.cut_edge.size() == m.uvs.size() && m.cut_edge[f][std::size_t(k)])
      {
        const Eigen::Vector3d a = r.project(flat.positions[3 * f + std::size_t(k)]);
        const Eigen::Vector3d b = r.project(flat.positions[3 * f + std::size_t((k + 1) % 3)]);
        lines.push_back({{a.x(), a.y(), b.x(), b.y()}});
      }
  internal::render_in_strips(
      out, 0, 0, o.width, o.height, ss, o.max_strip_samples, r, o.background,
      [&](int f, int, int) { return heat_color(m.theta[std::size_t(f)] / o.theta_max); },
      [&](internal::Image_strip& strip) {
        for(const auto& l : lines) strip.draw_line(l[0], l[1], l[2], l[3], 1.2 * ss, Rgb(0, 0, 0));
      });
  return out;
}

namespace internal {

template <class Images>
Rgb_image side_by_side(const Images& images, const std::vector<std::vector<std::string>>& captions, Rgb background)
{
  int width = 0, height = 0;
  const int gap = 16;
  int scale = 2;
  std::size_t lines = 0;
  for(const auto& c : captions) lines = (std::max)(lines, c.size());
  for(const Rgb_image& im : images)
  {
    width += im.width() + gap;
    height = (std::max)(height, im.height());
  }
  width = (std::max)(width - gap, 1);
  const int line_height = Rgb_image::text_height(scale) + 8;
  Rgb_image out(width, height + int(lines) * line_height + 12, background);
  int x = 0;
  std::size_t i = 0;
  for(const Rgb_image& im : images)
  {
    out.paste(im, x, 0);
    if(i < captions.size())
      for(std::size_t l = 0; l < captions[i].size(); ++l)
      {
        const std::string& t = captions[i][l];
        out.draw_text(x + (im.width() - Rgb_image::text_width(t, scale)) / 2, height + 6 + int(l) * line_height, t, scale, Rgb(0, 0, 0));
      }
    x += im.width() + gap;
    ++i;
  }
  return out;
}

} // namespace internal

/// \ingroup PkgShearSeamlessParameterizationRendering
/// puts images side by side (top-aligned, a gap between them) with a caption centered under
/// each (one line of text per entry of `captions[i]`), like the paper's Figure 1
inline Rgb_image side_by_side(const std::vector<Rgb_image>& images, const std::vector<std::vector<std::string>>& captions,
                              Rgb background = Rgb(255, 255, 255))
{
  return internal::side_by_side(images, captions, background);
}

/// \ingroup PkgShearSeamlessParameterizationRendering
/// the same for a braced list of images, e.g. `side_by_side({render_checkerboard(m, o),
/// render_theta_map(m, o)}, captions)`: the images are read where they are (a `std::vector`
/// parameter would copy each of them first)
inline Rgb_image side_by_side(std::initializer_list<Rgb_image> images, const std::vector<std::vector<std::string>>& captions,
                              Rgb background = Rgb(255, 255, 255))
{
  return internal::side_by_side(images, captions, background);
}

} // namespace Shear_seamless_parameterization
} // namespace CGAL

#endif // CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_RENDERING_RENDER_FIGURES_H
