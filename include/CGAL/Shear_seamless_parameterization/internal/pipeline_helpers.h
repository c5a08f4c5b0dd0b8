// Copyright (c) 2026 The Shear_seamless_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Shear_seamless_parameterization team

#ifndef CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_INTERNAL_PIPELINE_HELPERS_H
#define CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_INTERNAL_PIPELINE_HELPERS_H

#include <CGAL/Shear_seamless_parameterization/Initial_layout.h>
#include <CGAL/Shear_seamless_parameterization/internal/power_of_two.h>

#include <CGAL/boost/graph/properties.h>

#include <Eigen/Dense>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace CGAL {
namespace Shear_seamless_parameterization {
namespace internal {

// printf into a std::string (the short numbers of the log lines)
template <class... Args>
std::string format(const char* pattern, Args... args)
{
  char buffer[256];
  std::snprintf(buffer, sizeof(buffer), pattern, args...);
  return buffer;
}

// One phase of the progress log: "phase ..." when it starts, "phase: what (1.234 s)" when it
// ends. Without a log it only measures the time.
class Phase_log
{
public:
  typedef std::chrono::steady_clock Clock;

  explicit Phase_log(const std::function<void(const std::string&)>& log) : m_log(log) {}

  // `detail`, if not empty, is added in parentheses to the start line
  void start(const std::string& phase, const std::string& detail = std::string())
  {
    m_phase = phase;
    if(m_log) m_log(phase + (detail.empty() ? std::string() : " (" + detail + ")") + " ...");
    m_t0 = Clock::now();
  }
  double seconds() const { return std::chrono::duration<double>(Clock::now() - m_t0).count(); }
  // logs the end of the phase and returns its time
  double end(const std::string& what)
  {
    const double s = seconds();
    if(m_log) m_log(m_phase + ": " + (what.empty() ? std::string() : what + " ") + format_seconds(s));
    return s;
  }
  bool enabled() const { return bool(m_log); }

private:
  const std::function<void(const std::string&)>& m_log;
  std::string m_phase;
  Clock::time_point m_t0 = Clock::now();
};

// The points the pipeline runs on, in the mesh's own point map for the life of the object:
// first (optionally) the points of a caller's vertex point map (`use()`: every stage reads the
// mesh's points), then moved to a normalized position (`normalize()`): the centre of the
// bounding box at the origin and the total area 1 (`p -> (p - c) / scale()`). The mesh's
// points are put back bit for bit by `restore()` or the destructor (also when an exception
// leaves the scope). Every step of the pipeline then sees the same numbers whatever the units
// and the position of the input, and none of them squares coordinates of 1e100.
template <class SurfaceMesh>
class Working_points
{
  typedef typename boost::property_map<SurfaceMesh, CGAL::vertex_point_t>::type Point_map;
  typedef typename boost::property_traits<Point_map>::value_type Point;

public:
  explicit Working_points(SurfaceMesh& tm) : m_tm(tm), m_points(get(CGAL::vertex_point, tm)) {}

  // writes the points of `vpm` into the mesh's point map (the originals are kept)
  template <class VertexPointMap>
  void use(VertexPointMap vpm)
  {
    save();
    for(auto v : vertices(m_tm))
    {
      const auto p = get(vpm, v);
      put(m_points, v, Point(double(p.x()), double(p.y()), double(p.z())));
    }
  }

  // `tm` must have passed check_input() (no degenerate face: the area is positive)
  void normalize()
  {
    SurfaceMesh& tm = m_tm;
    save();
    const double inf = std::numeric_limits<double>::infinity();
    double lo[3] = {inf, inf, inf}, hi[3] = {-inf, -inf, -inf};
    for(auto v : vertices(tm))
    {
      const Point p = get(m_points, v);
      const double c[3] = {double(p.x()), double(p.y()), double(p.z())};
      for(int k = 0; k < 3; ++k) { lo[k] = (std::min)(lo[k], c[k]); hi[k] = (std::max)(hi[k], c[k]); }
    }
    // halves first: no overflow near the largest doubles
    double half_extent = 0.;
    for(int k = 0; k < 3; ++k)
    {
      m_center[k] = 0.5 * lo[k] + 0.5 * hi[k];
      half_extent = (std::max)(half_extent, 0.5 * hi[k] - 0.5 * lo[k]);
    }
    // the area in units of a power of two of the extent (coordinates in [-1, 1]: no overflow
    // or underflow of the squares), then the unit of length that makes it 1
    const double d = power_of_two_above(half_extent);
    if(!(d > 0.) || m_original.empty()) { m_center[0] = m_center[1] = m_center[2] = 0.; return; }
    auto local = [&](const Point& p) {
      return Eigen::Vector3d((double(p.x()) - m_center[0]) / d, (double(p.y()) - m_center[1]) / d,
                             (double(p.z()) - m_center[2]) / d);
    };
    double area = 0.;
    for(auto f : faces(tm))
    {
      const auto h = halfedge(f, tm);
      const Eigen::Vector3d a = local(get(m_points, source(h, tm))), b = local(get(m_points, target(h, tm))),
                            c = local(get(m_points, target(next(h, tm), tm)));
      area += 0.5 * (b - a).cross(c - a).norm();
    }
    if(!(area > 0.) || !std::isfinite(area)) { m_center[0] = m_center[1] = m_center[2] = 0.; return; }
    m_scale = d * std::sqrt(area);
    for(auto v : vertices(tm))
    {
      const Point p = get(m_points, v);
      put(m_points, v, Point((double(p.x()) - m_center[0]) / m_scale, (double(p.y()) - m_center[1]) / m_scale,
                             (double(p.z()) - m_center[2]) / m_scale));
    }
  }
  Working_points(const Working_points&) = delete;
  Working_points& operator=(const Working_points&) = delete;
  ~Working_points() { restore(); }

  // puts the original points back (once)
  void restore()
  {
    if(!m_moved) return;
    std::size_t i = 0;
    for(auto v : vertices(m_tm)) put(m_points, v, m_original[i++]);
    m_moved = false;
  }
  // the unit of length of the normalized points, in the units of the input
  double scale() const { return m_scale; }

private:
  // keeps the mesh's own points (once)
  void save()
  {
    if(m_moved) return;
    m_original.clear();
    m_original.reserve(num_vertices(m_tm));
    for(auto v : vertices(m_tm)) m_original.push_back(get(m_points, v));
    m_moved = true;
  }

  SurfaceMesh& m_tm;
  Point_map m_points;
  std::vector<Point> m_original;
  double m_center[3] = {0., 0., 0.};
  double m_scale = 1.;
  bool m_moved = false;
};

} // namespace internal
} // namespace Shear_seamless_parameterization
} // namespace CGAL

#endif // CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_INTERNAL_PIPELINE_HELPERS_H
