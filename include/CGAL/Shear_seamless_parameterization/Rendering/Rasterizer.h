// Copyright (c) 2026 The Shear_seamless_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Shear_seamless_parameterization team

#ifndef CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_RENDERING_RASTERIZER_H
#define CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_RENDERING_RASTERIZER_H

#include <CGAL/Shear_seamless_parameterization/Rendering/Image.h>
#include <CGAL/Shear_seamless_parameterization/Rendering/Render_mesh.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace CGAL {
namespace Shear_seamless_parameterization {

/// \ingroup PkgShearSeamlessParameterizationRendering
/// An orthographic camera: an orthonormal basis (`right`, `up`, and `direction`, the viewing
/// direction, `right x up = -direction`) and the point the image is centered on. Points
/// project to `((p - center) . right, (p - center) . up)`; depth is `(p - center) . direction`
/// (smaller is closer).
struct Orthographic_view
{
  Eigen::Vector3d right = Eigen::Vector3d::UnitX();      ///< image x axis
  Eigen::Vector3d up = Eigen::Vector3d::UnitY();         ///< image y axis (upwards)
  Eigen::Vector3d direction = -Eigen::Vector3d::UnitZ(); ///< viewing direction
  Eigen::Vector3d center = Eigen::Vector3d::Zero();      ///< center of the image

  /// the view looking along `direction` with `up` as close to the image's up as possible
  static Orthographic_view looking_along(const Eigen::Vector3d& direction, const Eigen::Vector3d& up,
                                         const Eigen::Vector3d& center)
  {
    Orthographic_view v;
    v.direction = direction.normalized();
    Eigen::Vector3d u = up - up.dot(v.direction) * v.direction;
    if(u.norm() < 1e-9 * up.norm() || !(u.norm() > 0.))
      u = v.direction.unitOrthogonal();
    v.up = u.normalized();
    v.right = v.up.cross(-v.direction);
    v.center = center;
    return v;
  }

  /// A default view of a shape: it looks along the axis of least extent (principal axes of the
  /// area-weighted face centroids), so the silhouette is as large as possible, with the axis of
  /// second-largest extent up; then turned by `yaw` about the up axis and tilted by `pitch`
  /// (degrees) for a three-dimensional impression.
  static Orthographic_view fitting(const Render_mesh& m, double yaw = 25., double pitch = 20.)
  {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    double total = 0.;
    std::vector<Eigen::Vector3d> centroids;
    for(std::size_t f = 0; f < m.triangles.size(); ++f)
    {
      const auto& t = m.triangles[f];
      centroids.push_back((m.positions[std::size_t(t[0])] + m.positions[std::size_t(t[1])] + m.positions[std::size_t(t[2])]) / 3.);
      c += m.area[f] * centroids.back();
      total += m.area[f];
    }
    if(total > 0.) c /= total;
    Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
    for(std::size_t f = 0; f < centroids.size(); ++f)
      C += m.area[f] * (centroids[f] - c) * (centroids[f] - c).transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(C);  // ascending eigenvalues
    Eigen::Vector3d dir = es.eigenvectors().col(0), up = es.eigenvectors().col(1);
    // a deterministic sign: look "down" the axis, up pointing to positive coordinates
    if(dir.sum() > 0.) dir = -dir;
    if(up.sum() < 0.) up = -up;
    const double a = yaw * M_PI / 180., b = pitch * M_PI / 180.;
    const Eigen::Vector3d right0 = up.cross(-dir).normalized();
    Eigen::Vector3d d = std::cos(a) * dir + std::sin(a) * right0;  // yaw about up
    d = std::cos(b) * d - std::sin(b) * up;                         // pitch: look down a bit
    return looking_along(d, up, c);
  }
};

/// \ingroup PkgShearSeamlessParameterizationRendering
/// A z-buffered triangle rasterizer with an orthographic view that fits the whole mesh in the
/// image (with a margin). For each covered pixel (sampled at its center) it keeps the nearest
/// face and the barycentric coordinates of the sample, so shading is done once per pixel.
class Rasterizer
{
public:
  /// rasterizes `m` seen through `view` into a `width` x `height` frame, keeping `margin`
  /// (a fraction of the size) free on each side
  Rasterizer(const Render_mesh& m, const Orthographic_view& view, int width, int height, double margin = 0.05)
    : m_width(width), m_height(height), m_view(view),
      m_face(std::size_t((std::max)(width, 0)) * std::size_t((std::max)(height, 0)), -1),
      m_depth(m_face.size(), std::numeric_limits<double>::infinity()), m_bary(m_face.size())
  {
    // fit: the projected bounding box into the image, aspect preserved
    double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
    for(const auto& p : m.positions)
    {
      const Eigen::Vector3d q = p - view.center;
      x0 = (std::min)(x0, q.dot(view.right));
      x1 = (std::max)(x1, q.dot(view.right));
      y0 = (std::min)(y0, q.dot(view.up));
      y1 = (std::max)(y1, q.dot(view.up));
    }
    const double w = (std::max)(x1 - x0, 1e-300), h = (std::max)(y1 - y0, 1e-300);
    m_scale = (std::min)(width * (1. - 2. * margin) / w, height * (1. - 2. * margin) / h);
    m_offset_x = 0.5 * width - m_scale * 0.5 * (x0 + x1);
    m_offset_y = 0.5 * height + m_scale * 0.5 * (y0 + y1);
    for(std::size_t f = 0; f < m.triangles.size(); ++f) draw(m, int(f));
  }

  /// projects a 3D point to image coordinates `(x, y, depth)`
  Eigen::Vector3d project(const Eigen::Vector3d& p) const
  {
    const Eigen::Vector3d q = p - m_view.center;
    return {m_offset_x + m_scale * q.dot(m_view.right), m_offset_y - m_scale * q.dot(m_view.up), q.dot(m_view.direction)};
  }
  /// the nearest face at pixel `(x, y)`, -1 if none
  int face(int x, int y) const { return m_face[index(x, y)]; }
  /// the depth at pixel `(x, y)` (infinity if no face)
  double depth(int x, int y) const { return m_depth[index(x, y)]; }
  /// the barycentric coordinates of the pixel's sample in its face
  const Eigen::Vector3d& barycentric(int x, int y) const { return m_bary[index(x, y)]; }
  /// pixels per model unit
  double scale() const { return m_scale; }
  /// the view
  const Orthographic_view& view() const { return m_view; }

private:
  std::size_t index(int x, int y) const { return std::size_t(y) * std::size_t(m_width) + std::size_t(x); }

  void draw(const Render_mesh& m, int f)
  {
    const auto& t = m.triangles[std::size_t(f)];
    const Eigen::Vector3d a = project(m.positions[std::size_t(t[0])]), b = project(m.positions[std::size_t(t[1])]),
                          c = project(m.positions[std::size_t(t[2])]);
    const double area = (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
    if(!(std::abs(area) > 1e-12)) return;  // edge-on or degenerate: covers no pixel center reliably
    const int xmin = (std::max)(0, int(std::floor((std::min)({a.x(), b.x(), c.x()}))));
    const int xmax = (std::min)(m_width - 1, int(std::ceil((std::max)({a.x(), b.x(), c.x()}))));
    const int ymin = (std::max)(0, int(std::floor((std::min)({a.y(), b.y(), c.y()}))));
    const int ymax = (std::min)(m_height - 1, int(std::ceil((std::max)({a.y(), b.y(), c.y()}))));
    for(int y = ymin; y <= ymax; ++y)
      for(int x = xmin; x <= xmax; ++x)
      {
        const double px = x + 0.5, py = y + 0.5;
        const double w0 = ((b.x() - px) * (c.y() - py) - (b.y() - py) * (c.x() - px)) / area;
        const double w1 = ((c.x() - px) * (a.y() - py) - (c.y() - py) * (a.x() - px)) / area;
        const double w2 = 1. - w0 - w1;
        if(w0 < 0. || w1 < 0. || w2 < 0.) continue;
        const double z = w0 * a.z() + w1 * b.z() + w2 * c.z();
        const std::size_t k = index(x, y);
        if(z < m_depth[k])
        {
          m_depth[k] = z;
          m_face[k] = f;
          m_bary[k] = Eigen::Vector3d(w0, w1, w2);
        }
      }
  }

  int m_width, m_height;
  Orthographic_view m_view;
  double m_scale = 1., m_offset_x = 0., m_offset_y = 0.;
  std::vector<int> m_face;
  std::vector<double> m_depth;
  std::vector<Eigen::Vector3d> m_bary;
};

} // namespace Shear_seamless_parameterization
} // namespace CGAL

#endif // CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_RENDERING_RASTERIZER_H
