// Copyright (c) 2026 The Shear_seamless_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Shear_seamless_parameterization team

#ifndef CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_INTERNAL_QUAD_FIXED_POINT_H
#define CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_INTERNAL_QUAD_FIXED_POINT_H

#include <cmath>
#include <cstdint>

namespace CGAL {
namespace Shear_seamless_parameterization {
namespace internal {

// Exact arithmetic for quad extraction: UV coordinates as fixed-point integers (|x| < 2^60,
// `unit` = 2^S is one UV unit), products in 128 bits. Integer grid points, rotations by
// quarter turns and integer translations are exact, so every predicate of the tracing
// (orientation, side of an iso-line) is decided without round-off.
typedef long long Quad_fixed;
typedef __int128 Quad_wide;

struct Quad_point
{
  Quad_fixed x = 0, y = 0;
  bool operator==(const Quad_point& o) const { return x == o.x && y == o.y; }
  bool operator!=(const Quad_point& o) const { return !(*this == o); }
};

inline Quad_point quad_add(const Quad_point& a, const Quad_point& b) { return {a.x + b.x, a.y + b.y}; }
inline Quad_point quad_sub(const Quad_point& a, const Quad_point& b) { return {a.x - b.x, a.y - b.y}; }

// multiplication by i^k (a rotation by k quarter turns)
inline Quad_point quad_rotate(const Quad_point& p, int k)
{
  switch(((k % 4) + 4) % 4)
  {
    case 0: return p;
    case 1: return {-p.y, p.x};
    case 2: return {-p.x, -p.y};
    default: return {p.y, -p.x};
  }
}

// the unit vector of axis direction d (0: +u, 1: +v, 2: -u, 3: -v), scaled by s
inline Quad_point quad_axis(int d, Quad_fixed s) { return quad_rotate(Quad_point{s, 0}, d); }

inline int quad_mod4(int k) { return ((k % 4) + 4) % 4; }

// cross(a, b) and dot(a, b) of two difference vectors, exact
inline Quad_wide quad_cross(const Quad_point& a, const Quad_point& b)
{
  return Quad_wide(a.x) * b.y - Quad_wide(a.y) * b.x;
}
inline Quad_wide quad_dot(const Quad_point& a, const Quad_point& b)
{
  return Quad_wide(a.x) * b.x + Quad_wide(a.y) * b.y;
}
inline int quad_sign(Quad_wide v) { return (v > 0) - (v < 0); }

// x -> i^k x + t
struct Quad_transform
{
  int k = 0;
  Quad_point t;
  Quad_point apply(const Quad_point& p) const { return quad_add(quad_rotate(p, k), t); }
  int apply_direction(int d) const { return quad_mod4(d + k); }
  Quad_transform inverse() const { return Quad_transform{quad_mod4(-k), quad_rotate(Quad_point{-t.x, -t.y}, -k)}; }
  // (*this) o (first)
  Quad_transform after(const Quad_transform& first) const
  {
    return Quad_transform{quad_mod4(k + first.k), quad_add(quad_rotate(first.t, k), t)};
  }
  bool is_identity() const { return k == 0 && t.x == 0 && t.y == 0; }
};

// whether axis direction d lies in the sector swept counterclockwise from vector a to vector b
// (a corner of a positive triangle, or a half-plane when b = -a): half-open [a, b), closed
// [a, b] when `closed` (the last sector at a boundary).
inline bool quad_in_sector(const Quad_point& a, const Quad_point& b, int d, bool closed)
{
  const Quad_point dv = quad_axis(d, 1);
  const int ca = quad_sign(quad_cross(a, dv)), cb = quad_sign(quad_cross(dv, b));
  const int ab = quad_sign(quad_cross(a, b));
  const bool along_a = ca == 0 && quad_dot(a, dv) > 0, along_b = cb == 0 && quad_dot(b, dv) > 0;
  if(along_a) return true;
  if(along_b) return closed;
  if(ab > 0) return ca > 0 && cb > 0;
  if(ab == 0 && quad_dot(a, b) < 0) return ca > 0;  // half-plane
  return false;  // reflex sectors do not occur (triangles are positive)
}

// the counterclockwise angle from vector a to axis direction d, in [0, 2 pi): orders the
// directions of one sector (their membership was decided exactly)
inline double quad_angle_from(const Quad_point& a, int d)
{
  const Quad_point dv = quad_axis(d, 1);
  double ang = std::atan2(double(quad_cross(a, dv)), double(quad_dot(a, dv)));
  if(ang < 0) ang += 2 * M_PI;
  return ang;
}

} // namespace internal
} // namespace Shear_seamless_parameterization
} // namespace CGAL

#endif // CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_INTERNAL_QUAD_FIXED_POINT_H
