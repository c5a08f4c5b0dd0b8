// Small meshes generated in code for the tests: a subdivided cube, a torus of revolution,
// a flat square, a cylinder. Every face is counterclockwise seen from outside.
#ifndef SSP_TEST_GENERATED_MESHES_H
#define SSP_TEST_GENERATED_MESHES_H

#include <CGAL/Surface_mesh.h>

#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <vector>

namespace ssp_test {

template <class Mesh>
void make_grid(Mesh& m, int nu, int nv, bool wrap_u, bool wrap_v,
               const std::function<typename Mesh::Point(double, double)>& position)
{
  typedef typename Mesh::Vertex_index V;
  m.clear();
  const int cu = wrap_u ? nu : nu + 1, cv = wrap_v ? nv : nv + 1;
  std::vector<V> vs;
  for(int j = 0; j < cv; ++j)
    for(int i = 0; i < cu; ++i) vs.push_back(m.add_vertex(position(double(i) / nu, double(j) / nv)));
  auto at = [&](int i, int j) { return vs[(j % cv) * cu + (i % cu)]; };
  for(int j = 0; j < nv; ++j)
    for(int i = 0; i < nu; ++i)
    {
      // alternate the diagonal so the mesh has no preferred direction
      if((i + j) % 2 == 0)
      {
        m.add_face(at(i, j), at(i + 1, j), at(i + 1, j + 1));
        m.add_face(at(i, j), at(i + 1, j + 1), at(i, j + 1));
      }
      else
      {
        m.add_face(at(i, j), at(i + 1, j), at(i, j + 1));
        m.add_face(at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
      }
    }
}

template <class Mesh>
void make_torus(Mesh& m, double R, double r, int nu, int nv)
{
  typedef typename Mesh::Point P;
  make_grid<Mesh>(m, nu, nv, true, true, [&](double u, double v) {
    const double a = 2 * M_PI * u, b = 2 * M_PI * v;
    return P((R + r * std::cos(b)) * std::cos(a), (R + r * std::cos(b)) * std::sin(a), r * std::sin(b));
  });
}

template <class Mesh>
void make_square(Mesh& m, int n, double size = 1.)
{
  typedef typename Mesh::Point P;
  make_grid<Mesh>(m, n, n, false, false, [&](double u, double v) { return P(size * u, size * v, 0.); });
}

template <class Mesh>
void make_cylinder(Mesh& m, int nu, int nv, double radius = 1., double height = 2.)
{
  typedef typename Mesh::Point P;
  make_grid<Mesh>(m, nu, nv, true, false, [&](double u, double v) {
    return P(radius * std::cos(2 * M_PI * u), radius * std::sin(2 * M_PI * u), height * v);
  });
}

// A cube [-1,1]^3 whose faces are n x n grids, welded along its edges.
template <class Mesh>
void make_cube(Mesh& m, int n)
{
  typedef typename Mesh::Point P;
  typedef typename Mesh::Vertex_index V;
  m.clear();
  std::map<std::array<long, 3>, V> weld;
  auto vertex = [&](double x, double y, double z) {
    const std::array<long, 3> key = {std::lround(x * n * 2), std::lround(y * n * 2), std::lround(z * n * 2)};
    auto it = weld.find(key);
    if(it != weld.end()) return it->second;
    const V v = m.add_vertex(P(x, y, z));
    weld[key] = v;
    return v;
  };
  // each face: origin o, axes a, b with a x b pointing outwards
  const double F[6][9] = {{-1, -1, 1, 1, 0, 0, 0, 1, 0},  {-1, 1, -1, 1, 0, 0, 0, -1, 0},
                          {1, -1, -1, 0, 1, 0, 0, 0, 1},  {-1, -1, -1, 0, 0, 1, 0, 1, 0},
                          {-1, -1, -1, 1, 0, 0, 0, 0, 1}, {-1, 1, -1, 0, 0, 1, 1, 0, 0}};
  for(const auto& f : F)
  {
    auto p = [&](int i, int j) {
      const double s = 2. * i / n, t = 2. * j / n;
      return vertex(f[0] + s * f[3] + t * f[6], f[1] + s * f[4] + t * f[7], f[2] + s * f[5] + t * f[8]);
    };
    for(int j = 0; j < n; ++j)
      for(int i = 0; i < n; ++i)
      {
        m.add_face(p(i, j), p(i + 1, j), p(i + 1, j + 1));
        m.add_face(p(i, j), p(i + 1, j + 1), p(i, j + 1));
      }
  }
}

// A spindle: two cones of radius 1 and height `height` glued at their bases, `segments` vertices
// per ring and `rings` rings from the rim to each tip. A tall one (height about 4) has tips of
// angle sum near pi/2: cones of index 3 in a cross field (spikes, as in sh1.stl).
template <class Mesh>
void make_spindle(Mesh& m, int segments, int rings, double height)
{
  typedef typename Mesh::Point P;
  typedef typename Mesh::Vertex_index V;
  m.clear();
  const V bottom = m.add_vertex(P(0, 0, -height));
  std::vector<std::vector<V>> ring;
  for(int k = 1; k < 2 * rings; ++k)
  {
    const double t = double(k) / rings - 1.;  // -1 (bottom tip) to 1 (top tip)
    const double r = 1. - std::abs(t);
    std::vector<V> vs;
    for(int i = 0; i < segments; ++i)
    {
      const double a = 2 * M_PI * (i + 0.5 * (k % 2)) / segments;
      vs.push_back(m.add_vertex(P(r * std::cos(a), r * std::sin(a), t * height)));
    }
    ring.push_back(vs);
  }
  const V top = m.add_vertex(P(0, 0, height));
  for(int i = 0; i < segments; ++i)
  {
    const int j = (i + 1) % segments;
    m.add_face(bottom, ring.front()[j], ring.front()[i]);
    m.add_face(top, ring.back()[i], ring.back()[j]);
  }
  for(std::size_t k = 0; k + 1 < ring.size(); ++k)
    for(int i = 0; i < segments; ++i)
    {
      const int j = (i + 1) % segments;
      m.add_face(ring[k][i], ring[k][j], ring[k + 1][j]);
      m.add_face(ring[k][i], ring[k + 1][j], ring[k + 1][i]);
    }
}

// A closed cylinder of radius 1 and height `height`, `segments` vertices per ring and `rings`
// rows of quads (split into triangles), whose planar caps are fans around a centre vertex, as
// CAD meshes triangulate them (sh1.stl's): a field aligned with the sharp rims turns a full turn
// around each centre (index 4 there, at a flat vertex). With `uneven`, the rim vertex i is at
// the azimuth 2 pi (i / segments)^2 instead of 2 pi i / segments (fan angles from 0.1 to 28
// degrees at 24 segments).
template <class Mesh>
void make_capped_cylinder(Mesh& m, int segments, int rings, double height = 2., bool uneven = false)
{
  typedef typename Mesh::Point P;
  typedef typename Mesh::Vertex_index V;
  m.clear();
  std::vector<std::vector<V>> ring(rings + 1);
  for(int k = 0; k <= rings; ++k)
    for(int i = 0; i < segments; ++i)
    {
      const double t = double(i) / segments, a = 2 * M_PI * (uneven ? t * t : t);
      ring[k].push_back(m.add_vertex(P(std::cos(a), std::sin(a), height * k / rings)));
    }
  const V bottom = m.add_vertex(P(0, 0, 0)), top = m.add_vertex(P(0, 0, height));
  for(int i = 0; i < segments; ++i)
  {
    const int j = (i + 1) % segments;
    m.add_face(bottom, ring[0][j], ring[0][i]);
    m.add_face(top, ring[rings][i], ring[rings][j]);
    for(int k = 0; k < rings; ++k)
    {
      m.add_face(ring[k][i], ring[k][j], ring[k + 1][j]);
      m.add_face(ring[k][i], ring[k + 1][j], ring[k + 1][i]);
    }
  }
}

} // namespace ssp_test

#endif
