// Tests of the quad-mesh stage (issue 14): quad extraction from generated integer-grid maps
// (a cube with its 8 cones, tori with straight and twisted seams, planar patches with the
// boundary on integer lines, maps that are not integer-grid maps), the quad quality measures,
// and the whole chain parameterize() -> integer-grid map -> quads on small meshes.

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>

#include <CGAL/Shear_seamless_parameterization/IO/read_triangle_mesh.h>
#include <CGAL/Shear_seamless_parameterization/Integer_grid_map.h>
#include <CGAL/Shear_seamless_parameterization/Quad_extraction.h>
#include <CGAL/Shear_seamless_parameterization/Quad_quality.h>
#include <CGAL/Shear_seamless_parameterization/Quad_relaxation.h>
#include <CGAL/Shear_seamless_parameterization/parameterize.h>

#include "generated_meshes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <complex>
#include <iostream>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace {

namespace SSP = CGAL::Shear_seamless_parameterization;
typedef CGAL::Simple_cartesian<double> Kernel;
typedef Kernel::Point_3 Point_3;
typedef Kernel::Point_2 Point_2;
typedef CGAL::Surface_mesh<Point_3> Mesh;
typedef Mesh::Halfedge_index halfedge_descriptor;
typedef Mesh::Vertex_index vertex_descriptor;
typedef Mesh::Face_index face_descriptor;
typedef Mesh::Property_map<halfedge_descriptor, Point_2> UV_map;

UV_map corner_uv(Mesh& m) { return m.add_property_map<halfedge_descriptor, Point_2>("h:uv", Point_2(0, 0)).first; }

// the cone index of every vertex from its UV angle sum, in quarter turns: 4 - (angle sum) / (pi / 2)
// inside, 2 - ... on the boundary (the sign convention of "v:cone_index", the angle defect: a
// cube corner, angle 3 pi / 2, has index +1)
std::vector<int> cone_indices(const Mesh& m, UV_map uv)
{
  std::vector<int> index(m.number_of_vertices(), 0);
  for(vertex_descriptor v : m.vertices())
  {
    double sum = 0;
    for(halfedge_descriptor h : CGAL::halfedges_around_target(m.halfedge(v), m))
    {
      if(m.is_border(h)) continue;
      const Point_2 p = uv[h], a = uv[m.next(h)], b = uv[m.prev(h)];
      const auto x = a - p, y = b - p;
      sum += std::atan2(x.x() * y.y() - x.y() * y.x(), x * y);
    }
    const double full = m.is_border(v) ? M_PI : 2 * M_PI;
    index[std::size_t(v)] = int(std::lround((full - sum) / (M_PI / 2)));
  }
  return index;
}

// checks of every extraction: the report agrees with the mesh, every irregular interior vertex
// is at a cone with valence 4 - index, every cone's valence is 4 - index, no folded corner
void check_quad_mesh(const Mesh& tm, UV_map uv, const Mesh& quads, const SSP::Quad_extraction_report& r,
                     bool corners_positive = true)
{
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_TRUE(r.manifold);
  EXPECT_EQ(r.other_faces, 0u);
  EXPECT_EQ(quads.number_of_faces(), r.quads);
  EXPECT_EQ(quads.number_of_vertices(), r.vertices);
  EXPECT_EQ(quads.number_of_edges(), r.edges);
  EXPECT_TRUE(CGAL::is_valid_polygon_mesh(quads));
  EXPECT_EQ(CGAL::is_closed(quads), r.closed);
  for(auto f : quads.faces()) EXPECT_EQ(quads.degree(f), 4u);
  const std::vector<int> index = cone_indices(tm, uv);
  for(std::size_t i = 0; i < r.vertices; ++i)
  {
    EXPECT_EQ(std::size_t(r.valence[i]), quads.degree(Mesh::Vertex_index(Mesh::size_type(i))));
    if(r.on_boundary[i]) continue;
    const int cone = r.input_vertex[i] >= 0 ? index[std::size_t(r.input_vertex[i])] : 0;
    EXPECT_EQ(r.valence[i], 4 - cone) << "quad vertex " << i;
  }
  for(vertex_descriptor v : tm.vertices())
    if(index[std::size_t(v)] != 0 && !tm.is_border(v))
    {
      // a cone is an integer point, so a quad vertex
      bool found = false;
      for(std::size_t i = 0; i < r.vertices; ++i) found = found || r.input_vertex[i] == long(v);
      EXPECT_TRUE(found) << "cone " << v << " is not a quad vertex";
    }
  if(!corners_positive) return;
  const SSP::Quad_quality_statistics q = SSP::quad_quality(quads);
  EXPECT_EQ(q.non_positive_corners, 0u);
  EXPECT_GT(q.min_scaled_jacobian, 0.);
}

// the integer-grid map of the n x n cube (each face an s x s square), with each face's chart
// turned by a quarter turns and moved by an integer vector
void cube_map(Mesh& m, int n, int s, UV_map uv)
{
  ssp_test::make_cube(m, n);
  uv = corner_uv(m);
  const double F[6][9] = {{-1, -1, 1, 1, 0, 0, 0, 1, 0},  {-1, 1, -1, 1, 0, 0, 0, -1, 0},
                          {1, -1, -1, 0, 1, 0, 0, 0, 1},  {-1, -1, -1, 0, 0, 1, 0, 1, 0},
                          {-1, -1, -1, 1, 0, 0, 0, 0, 1}, {-1, 1, -1, 0, 0, 1, 1, 0, 0}};
  for(face_descriptor f : m.faces())
  {
    int which = -1;
    for(int c = 0; c < 6 && which < 0; ++c)
    {
      const double nx = F[c][4] * F[c][8] - F[c][5] * F[c][7], ny = F[c][5] * F[c][6] - F[c][3] * F[c][8],
                   nz = F[c][3] * F[c][7] - F[c][4] * F[c][6];
      bool on = true;
      for(halfedge_descriptor h : CGAL::halfedges_around_face(m.halfedge(f), m))
      {
        const Point_3 p = m.point(m.target(h));
        on = on && std::abs((p.x() - F[c][0]) * nx + (p.y() - F[c][1]) * ny + (p.z() - F[c][2]) * nz) < 1e-9;
      }
      if(on) which = c;
    }
    ASSERT_GE(which, 0);
    for(halfedge_descriptor h : CGAL::halfedges_around_face(m.halfedge(f), m))
    {
      const Point_3 p = m.point(m.target(h));
      const double* c = F[which];
      double u = ((p.x() - c[0]) * c[3] + (p.y() - c[1]) * c[4] + (p.z() - c[2]) * c[5]) * s / 2.;
      double v = ((p.x() - c[0]) * c[6] + (p.y() - c[1]) * c[7] + (p.z() - c[2]) * c[8]) * s / 2.;
      for(int k = 0; k < which; ++k)  // a quarter turn per face number
      {
        const double t = u;
        u = -v;
        v = t;
      }
      uv[h] = Point_2(u + 3 * which - 7, v - 2 * which + 5);
    }
  }
}

// a torus (nu x nv grid) with the map uv = (a u + p v, b v) (u, v in [0, 1)), seams with
// translations (a, 0) and (p, b)
void torus_map(Mesh& m, int nu, int nv, double a, double b, double p, UV_map uv)
{
  const double R = 2., r = 0.7;
  ssp_test::make_torus(m, R, r, nu, nv);
  uv = corner_uv(m);
  for(face_descriptor f : m.faces())
  {
    std::vector<std::pair<double, double>> c;
    std::vector<halfedge_descriptor> hs;
    for(halfedge_descriptor h : CGAL::halfedges_around_face(m.halfedge(f), m))
    {
      const Point_3 q = m.point(m.target(h));
      double u = std::atan2(q.y(), q.x()) / (2 * M_PI);
      const double rho = std::sqrt(q.x() * q.x() + q.y() * q.y()) - R;
      double v = std::atan2(q.z(), rho) / (2 * M_PI);
      if(u < -1e-12) u += 1;
      if(v < -1e-12) v += 1;
      u = std::round(u * nu) / nu;  // the grid's own values
      v = std::round(v * nv) / nv;
      c.emplace_back(u, v);
      hs.push_back(h);
    }
    for(int axis = 0; axis < 2; ++axis)
    {
      double mx = -1;
      for(const auto& q : c) mx = std::max(mx, axis == 0 ? q.first : q.second);
      for(auto& q : c)
      {
        double& x = axis == 0 ? q.first : q.second;
        if(mx - x > 0.5) x += 1;
      }
    }
    for(std::size_t i = 0; i < hs.size(); ++i) uv[hs[i]] = Point_2(a * c[i].first + p * c[i].second, b * c[i].second);
  }
}

TEST(QuadExtraction, CubeEightValenceThreeCones)
{
  const int cases[][2] = {{3, 4}, {4, 4}, {4, 2}, {2, 5}, {5, 3}, {1, 3}};
  for(const auto& c : cases)
  {
    const int n = c[0], s = c[1];
    SCOPED_TRACE("cube n = " + std::to_string(n) + ", s = " + std::to_string(s));
    Mesh m, quads;
    UV_map uv;
    cube_map(m, n, s, uv);
    uv = m.property_map<halfedge_descriptor, Point_2>("h:uv").first;
    const SSP::Quad_extraction_report r = SSP::extract_quads(m, uv, quads);
    check_quad_mesh(m, uv, quads, r);
    EXPECT_EQ(r.quads, std::size_t(6 * s * s));
    EXPECT_EQ(r.vertices, std::size_t(6 * s * s + 2));
    EXPECT_TRUE(r.closed);
    EXPECT_EQ(r.genus, 0);
    EXPECT_EQ(r.components, 1u);
    EXPECT_EQ(r.seam_edges, std::size_t(12 * n));
    ASSERT_EQ(r.irregular_vertices.size(), 8u);
    for(const auto& iv : r.irregular_vertices) EXPECT_EQ(iv.second, 3);
    // count_valences_off_cones(): 0 with the cube's 8 corners of index +1; a corner said to
    // be no cone, and an ordinary vertex said to be one, are 2 off
    auto cone = m.add_property_map<vertex_descriptor, int>("v:test_cone", 0).first;
    std::vector<vertex_descriptor> corners, others;
    for(vertex_descriptor v : m.vertices())
    {
      const Point_3 p = m.point(v);
      const bool corner = std::abs(std::abs(p.x()) - 1) < 1e-12 && std::abs(std::abs(p.y()) - 1) < 1e-12 && std::abs(std::abs(p.z()) - 1) < 1e-12;
      (corner ? corners : others).push_back(v);
      cone[v] = corner ? 1 : 0;
    }
    ASSERT_EQ(corners.size(), 8u);
    EXPECT_EQ(SSP::count_valences_off_cones(m, cone, r), 0u);
    cone[corners[0]] = 0;
    EXPECT_EQ(SSP::count_valences_off_cones(m, cone, r), 1u);
    std::size_t quad_vertex_others = 0;  // an ordinary input vertex that is a quad vertex (s >= n)
    for(vertex_descriptor v : others)
      for(std::size_t i = 0; i < r.vertices && quad_vertex_others == 0; ++i)
        if(r.input_vertex[i] == long(v)) { cone[v] = -1; quad_vertex_others = 1; }
    EXPECT_EQ(SSP::count_valences_off_cones(m, cone, r), 1u + quad_vertex_others);
    m.remove_property_map(cone);
    // the cells are the s x s squares of each face: scaled Jacobian 1, edge length 2 / s
    const SSP::Quad_quality_statistics q = SSP::quad_quality(quads);
    EXPECT_NEAR(q.min_scaled_jacobian, 1., 1e-9);
    EXPECT_NEAR(q.mean_edge_length, 2. / s, 1e-9);
    EXPECT_NEAR(q.fraction_within_10_degrees, 1., 1e-12);
    // positions on the cube
    for(auto v : quads.vertices())
    {
      const Point_3 p = quads.point(v);
      EXPECT_NEAR(std::max({std::abs(p.x()), std::abs(p.y()), std::abs(p.z())}), 1., 1e-9);
    }
  }
}

TEST(QuadExtraction, TorusStraightAndTwistedSeams)
{
  struct Case { int nu, nv; double a, b, p; };
  const Case cases[] = {{24, 8, 12, 4, 0}, {24, 8, 10, 3, 0}, {20, 10, 8, 4, 3}, {16, 8, 16, 8, -3}, {12, 6, 12, 6, 0}};
  for(const Case& c : cases)
  {
    SCOPED_TRACE("torus " + std::to_string(c.nu) + "x" + std::to_string(c.nv) + " map " + std::to_string(c.a) + ", " +
                 std::to_string(c.b) + ", " + std::to_string(c.p));
    Mesh m, quads;
    UV_map uv;
    torus_map(m, c.nu, c.nv, c.a, c.b, c.p, uv);
    uv = m.property_map<halfedge_descriptor, Point_2>("h:uv").first;
    const SSP::Quad_extraction_report r = SSP::extract_quads(m, uv, quads);
    check_quad_mesh(m, uv, quads, r);
    EXPECT_EQ(r.quads, std::size_t(c.a * c.b));
    EXPECT_EQ(r.vertices, std::size_t(c.a * c.b));
    EXPECT_TRUE(r.closed);
    EXPECT_EQ(r.genus, 1);
    EXPECT_TRUE(r.irregular_vertices.empty());
  }
}

TEST(QuadExtraction, PlanarPatchBoundaryOnIntegerLines)
{
  struct Case { int n; double sx, sy; int turn; };
  const Case cases[] = {{6, 4, 4, 0}, {5, 3, 7, 1}, {4, 4, 2, 2}, {3, 1, 1, 3}};
  for(const Case& c : cases)
  {
    SCOPED_TRACE("square n = " + std::to_string(c.n));
    Mesh m, quads;
    ssp_test::make_square(m, c.n, 1.);
    UV_map uv = corner_uv(m);
    for(halfedge_descriptor h : m.halfedges())
    {
      if(m.is_border(h)) continue;
      const Point_3 p = m.point(m.target(h));
      double u = p.x() * c.sx, v = p.y() * c.sy;
      for(int k = 0; k < c.turn; ++k)
      {
        const double t = u;
        u = -v;
        v = t;
      }
      uv[h] = Point_2(u + 2, v - 1);
    }
    const SSP::Quad_extraction_report r = SSP::extract_quads(m, uv, quads);
    check_quad_mesh(m, uv, quads, r);
    const std::size_t nx = std::size_t(c.sx), ny = std::size_t(c.sy);
    EXPECT_EQ(r.quads, nx * ny);
    EXPECT_EQ(r.vertices, (nx + 1) * (ny + 1));
    EXPECT_FALSE(r.closed);
    EXPECT_EQ(r.boundary_loops, 1u);
    EXPECT_EQ(r.genus, 0);
    EXPECT_EQ(CGAL::is_closed(quads), false);
    // the four patch corners are the only irregular (boundary valence 2) vertices
    std::size_t corners = 0;
    for(const auto& iv : r.irregular_vertices) corners += iv.second == 2;
    EXPECT_EQ(corners, 4u);
    EXPECT_EQ(r.irregular_vertices.size(), 4u);
    const SSP::Quad_quality_statistics q = SSP::quad_quality(quads);
    EXPECT_NEAR(q.min_scaled_jacobian, 1., 1e-9);
    EXPECT_NEAR(q.mean_aspect_ratio, std::max(c.sx, c.sy) / std::min(c.sx, c.sy), 1e-9);
  }
}

TEST(QuadExtraction, RefusesMapsThatAreNotIntegerGridMaps)
{
  {  // a torus whose seam translation is not an integer
    Mesh m, quads;
    UV_map uv;
    torus_map(m, 12, 6, 7.5, 3, 0, uv);
    uv = m.property_map<halfedge_descriptor, Point_2>("h:uv").first;
    const SSP::Quad_extraction_report r = SSP::extract_quads(m, uv, quads);
    EXPECT_EQ(r.status, SSP::Quad_extraction_status::Not_integer_grid_map) << r.message;
    EXPECT_FALSE(r.message.empty());
  }
  {  // a patch whose boundary is half a unit off the integer lines
    Mesh m, quads;
    ssp_test::make_square(m, 4, 1.);
    UV_map uv = corner_uv(m);
    for(halfedge_descriptor h : m.halfedges())
      if(!m.is_border(h)) uv[h] = Point_2(3 * m.point(m.target(h)).x() + 0.5, 3 * m.point(m.target(h)).y());
    const SSP::Quad_extraction_report r = SSP::extract_quads(m, uv, quads);
    EXPECT_EQ(r.status, SSP::Quad_extraction_status::Boundary_not_on_iso_line) << r.message;
  }
  {  // a mirrored map: every triangle flipped
    Mesh m, quads;
    ssp_test::make_square(m, 4, 1.);
    UV_map uv = corner_uv(m);
    for(halfedge_descriptor h : m.halfedges())
      if(!m.is_border(h)) uv[h] = Point_2(-3 * m.point(m.target(h)).x(), 3 * m.point(m.target(h)).y());
    const SSP::Quad_extraction_report r = SSP::extract_quads(m, uv, quads);
    EXPECT_EQ(r.status, SSP::Quad_extraction_status::Flipped_triangle) << r.message;
  }
}

Mesh one_polygon(const std::vector<Point_3>& pts)
{
  Mesh m;
  std::vector<vertex_descriptor> vs;
  for(const Point_3& p : pts) vs.push_back(m.add_vertex(p));
  m.add_face(vs);
  return m;
}

TEST(QuadQuality, KnownValues)
{
  {  // unit square
    const SSP::Quad_quality_statistics s = SSP::quad_quality(one_polygon({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}));
    EXPECT_EQ(s.faces, 1u);
    EXPECT_EQ(s.corners, 4u);
    EXPECT_NEAR(s.min_scaled_jacobian, 1., 1e-12);
    EXPECT_NEAR(s.mean_angle_deviation, 0., 1e-9);
    EXPECT_NEAR(s.mean_aspect_ratio, 1., 1e-12);
    EXPECT_NEAR(s.fraction_within_10_degrees, 1., 1e-12);
    EXPECT_NEAR(s.edge_length_deviation, 0., 1e-9);
  }
  {  // rhombus with angles 60 and 120 degrees, in a tilted plane
    const double c = 0.5, sn = std::sqrt(3.) / 2;
    auto tilt = [](double x, double y) { return Point_3(x, y * std::cos(0.3), y * std::sin(0.3)); };
    std::vector<SSP::Quad_cell_quality> per_face;
    const SSP::Quad_quality_statistics s =
      SSP::quad_quality(one_polygon({tilt(0, 0), tilt(1, 0), tilt(1 + c, sn), tilt(c, sn)}), &per_face);
    ASSERT_EQ(per_face.size(), 1u);
    EXPECT_NEAR(s.min_scaled_jacobian, sn, 1e-12);
    ASSERT_EQ(per_face[0].corner_angles.size(), 4u);
    EXPECT_NEAR(per_face[0].corner_angles[0], 60., 1e-9);
    EXPECT_NEAR(per_face[0].corner_angles[1], 120., 1e-9);
    EXPECT_NEAR(per_face[0].corner_angles[2], 60., 1e-9);
    EXPECT_NEAR(per_face[0].corner_angles[3], 120., 1e-9);
    EXPECT_NEAR(s.mean_angle_deviation, 30., 1e-9);
    EXPECT_NEAR(s.fraction_within_10_degrees, 0., 1e-12);
    EXPECT_NEAR(s.mean_aspect_ratio, 1., 1e-12);
  }
  {  // 2 x 1 rectangle, and a non-convex quad (a folded corner)
    const SSP::Quad_quality_statistics r = SSP::quad_quality(one_polygon({{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {0, 1, 0}}));
    EXPECT_NEAR(r.mean_aspect_ratio, 2., 1e-12);
    EXPECT_NEAR(r.min_scaled_jacobian, 1., 1e-12);
    const SSP::Quad_quality_statistics d =
      SSP::quad_quality(one_polygon({{0, 0, 0}, {2, 0, 0}, {0.5, 0.5, 0}, {0, 2, 0}}));
    EXPECT_EQ(d.non_positive_corners, 1u);
    EXPECT_LT(d.min_scaled_jacobian, 0.);
    const std::string json = d.to_json();
    EXPECT_NE(json.find("\"min_scaled_jacobian\": -"), std::string::npos) << json;
    EXPECT_NE(json.find("\"fraction_within_10_deg\""), std::string::npos);
  }
}

// the seamless space of a parameterize() run, from the maps it leaves on the mesh
SSP::Error_code space_of_run(const Mesh& m, SSP::Seamless_space<Mesh>& space)
{
  return space.build(m, m.property_map<Mesh::Edge_index, bool>("e:on_seam").first,
                     m.property_map<face_descriptor, double>("f:frame_angle").first,
                     m.property_map<Mesh::Edge_index, int>("e:matching").first);
}

// parameterize() -> compute_integer_grid_map() -> extract_quads(), with the checks of every
// extraction and the cones of the run ("v:cone_index": valence 4 - index)
struct Chain
{
  SSP::Integer_grid_report grid;
  SSP::Quad_extraction_report extraction;
  SSP::Quad_quality_statistics quality;
  Mesh quads;
  double parameterize_seconds = 0.;
};

// irregular vertices exactly at the cones of the field ("v:cone_index"), inside and on the
// boundary: every quad vertex at an input vertex has valence 4 - index inside, 3 - index on the
// boundary (a corner of 90 degrees, index 1, valence 2), and the irregular vertices are as many
// as the cones; returns the number of boundary cones
std::size_t expect_valences_at_cones(const Mesh& m, const SSP::Quad_extraction_report& q, const std::string& tag)
{
  const auto cone = m.property_map<vertex_descriptor, int>("v:cone_index");
  EXPECT_TRUE(cone.second) << tag;
  if(!cone.second) return 0;
  std::size_t seen = 0, boundary_cones = 0, cones = 0;
  for(std::size_t i = 0; i < q.vertices; ++i)
  {
    if(q.input_vertex[i] < 0) continue;
    const vertex_descriptor v(Mesh::size_type(q.input_vertex[i]));
    const int index = cone.first[v];
    seen += index != 0;
    EXPECT_EQ(bool(q.on_boundary[i]), m.is_border(v)) << tag << ": quad vertex " << i;
    EXPECT_EQ(q.valence[i], (q.on_boundary[i] ? 3 : 4) - index) << tag << ": quad vertex " << i << " at input vertex " << v;
  }
  for(vertex_descriptor v : m.vertices())
  {
    cones += cone.first[v] != 0;
    boundary_cones += cone.first[v] != 0 && m.is_border(v);
  }
  EXPECT_EQ(seen, cones) << tag << ": a cone that is no quad vertex";
  EXPECT_EQ(q.irregular_vertices.size(), cones) << tag;
  return boundary_cones;
}

void run_chain(Mesh& m, double shear_weight, std::size_t target_quads, Chain& c, const std::string& tag,
               bool corners_positive = true)
{
  SSP::Parameterization_options options;
  options.shear_weight = shear_weight;
  UV_map uv = corner_uv(m);
  const auto t0 = std::chrono::steady_clock::now();
  SSP::Parameterization_report pr;
  ASSERT_EQ(SSP::parameterize(m, uv, options, &pr), SSP::OK) << tag << ": " << pr.message;
  c.parameterize_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  SSP::Integer_grid_options go;
  go.target_quads = target_quads;
  c.grid = SSP::quad_mesh_from_seamless_map(m, uv, c.quads, go, &c.extraction);
  ASSERT_TRUE(c.grid.ok) << tag << ": " << c.grid.message;
  EXPECT_EQ(c.grid.unsatisfiable, 0u);
  EXPECT_EQ(c.grid.flipped_faces, 0u);
  // the extraction's checks on the integer-grid map that was extracted
  Mesh copy = m;
  UV_map guv = corner_uv(copy);
  {
    Mesh tmp;
    SSP::Seamless_space<Mesh> space;
    ASSERT_EQ(space_of_run(m, space), SSP::OK);
    SSP::Integer_grid_options again = go;
    again.quad_size = c.grid.quad_size;
    again.max_refinements = 0;
    const SSP::Integer_grid_report r2 = SSP::compute_integer_grid_map(m, space, uv, guv, again);
    ASSERT_TRUE(r2.ok) << r2.message;
    const SSP::Quad_extraction_report q2 = SSP::extract_quads(copy, guv, tmp);
    check_quad_mesh(copy, guv, tmp, q2, corners_positive);
    EXPECT_EQ(q2.quads, c.extraction.quads);
  }
  const SSP::Quad_extraction_report& q = c.extraction;
  EXPECT_TRUE(q.manifold);
  EXPECT_TRUE(q.closed == CGAL::is_closed(m));
  expect_valences_at_cones(m, q, tag);
  EXPECT_EQ(c.grid.valences_off_cones, 0u) << tag;
  c.quality = SSP::quad_quality(c.quads);
  // (corners_positive is about the extraction alone: the quads written are relaxed)
  EXPECT_EQ(c.quality.non_positive_corners, 0u) << tag;
  EXPECT_EQ(c.grid.relaxation.folded_corners_after, 0u) << tag;
  std::cout << tag << ": " << pr.field.cones << " cones, h " << c.grid.quad_size << ", " << q.quads << " quads, "
            << q.irregular_vertices.size() << " irregular, genus " << q.genus << ", parameterize "
            << c.parameterize_seconds << " s, quantize+extract " << c.grid.seconds << " s (extract " << q.seconds
            << " s), rounded " << c.grid.rounded << " implied " << c.grid.implied << ", quality " << c.quality.to_json()
            << std::endl;
}

TEST(QuadPipeline, GeneratedCubeAndTorus)
{
  {
    Mesh m;
    ssp_test::make_cube(m, 6);
    Chain c;
    run_chain(m, 10., 150, c, "cube");
    EXPECT_EQ(c.extraction.genus, 0);
    EXPECT_TRUE(c.extraction.closed);
  }
  {
    Mesh m;
    ssp_test::make_torus(m, 2., 0.7, 36, 12);
    Chain c;
    run_chain(m, 10., 200, c, "torus");
    EXPECT_EQ(c.extraction.genus, 1);
    EXPECT_TRUE(c.extraction.closed);
  }
}

TEST(QuadPipeline, DemoEightIsoAgainstIsoShear)
{
  Mesh m;
  SSP::Read_report rr;
  std::string msg;
  ASSERT_EQ(SSP::read_triangle_mesh(std::string(SSP_DEMO_MESH_DIR) + "/eight.off", m, SSP::Read_options(), &rr, &msg), SSP::OK)
    << msg;
  Mesh m2 = m;
  Chain iso, shear;
  run_chain(m, 0., 400, iso, "eight iso");
  run_chain(m2, 10., 400, shear, "eight iso+shear");
  EXPECT_EQ(iso.extraction.genus, 2);
  EXPECT_EQ(shear.extraction.genus, 2);
}

// elephant.off (102 cones, many of them +1/-1 pairs on adjacent vertices): a valid quad mesh
// with a cone at every irregular vertex; the constraint-by-constraint rounding (its repairs
// cycling on the cones' parities) ran for minutes here
void read_demo(const std::string& name, Mesh& m)
{
  std::string msg;
  ASSERT_EQ(SSP::read_triangle_mesh(std::string(SSP_DEMO_MESH_DIR) + "/" + name, m, SSP::Read_options(), nullptr, &msg), SSP::OK)
    << msg;
}

// CGAL's demo mesh `name` read into `m` and parameterized with `options` (`pr.code` says
// whether it worked); returns the map ("h:uv")
UV_map parameterize_demo(const std::string& name, const SSP::Parameterization_options& options, Mesh& m,
                         SSP::Parameterization_report& pr)
{
  read_demo(name, m);
  UV_map uv = corner_uv(m);
  pr.code = SSP::parameterize(m, uv, options, &pr);
  return uv;
}

TEST(QuadPipeline, DemoElephantClosedGenusThree)
{
  Mesh m;
  read_demo("elephant.off", m);
  Chain c;
  // corners: a few quads of the extraction are not convex on the surface (at +1 cones); the
  // relaxation unfolds them (run_chain checks the quads written)
  run_chain(m, 10., 1000, c, "elephant iso+shear", false);
  EXPECT_EQ(c.extraction.genus, 3);
  EXPECT_TRUE(c.extraction.closed);
  EXPECT_EQ(c.grid.cones, 102u);
}

// Integer_grid_options::relaxation (relax_folded_quads()): on CGAL's holes.off with the options
// for quads, a quad at a cone of index +1 folds (its corner's scaled Jacobian <= 0: the
// optimized map's first ring around the cone is uneven, one 90-degree sector of UV covers most
// of the surface angle). The relaxation moves a few vertices (the cone's among them) onto the
// surface where that unfolds them; 0 rounds keep the extraction's points. Checked: no folded
// corner after, the same mesh (counts, faces), every moved vertex on the input surface and
// within a quad edge of where it was traced, the boundary vertices and those on sharp edges
// unmoved.
TEST(QuadPipeline, RelaxationUnfoldsTheQuadsAtCones)
{
  Mesh m;
  read_demo("holes.off", m);
  SSP::Integer_grid_options go;
  const SSP::Parameterization_options options = SSP::parameterization_options_for_quads(m, go);
  UV_map uv = corner_uv(m);
  SSP::Parameterization_report pr;
  ASSERT_EQ(SSP::parameterize(m, uv, options, &pr), SSP::OK) << pr.message;
  SSP::Integer_grid_options off = go;
  off.relaxation.max_rounds = 0;
  Mesh q0, q1;
  SSP::Quad_extraction_report x0, x1;
  const SSP::Integer_grid_report g0 = SSP::quad_mesh_from_seamless_map(m, uv, q0, off, &x0);
  const SSP::Integer_grid_report g1 = SSP::quad_mesh_from_seamless_map(m, uv, q1, go, &x1);
  ASSERT_TRUE(g0.ok) << g0.message;
  ASSERT_TRUE(g1.ok) << g1.message;
  const SSP::Quad_quality_statistics s0 = SSP::quad_quality(q0), s1 = SSP::quad_quality(q1);
  std::cout << "holes.off: folded corners " << s0.non_positive_corners << " -> " << s1.non_positive_corners << ", "
            << g1.relaxation.moved_vertices << " vertices moved in " << g1.relaxation.rounds << " rounds; min scaled Jacobian "
            << s0.min_scaled_jacobian << " -> " << s1.min_scaled_jacobian << std::endl;
  EXPECT_GT(s0.non_positive_corners, 0u);
  EXPECT_EQ(g0.relaxation.moved_vertices, 0u);
  EXPECT_EQ(g0.relaxation.folded_corners_before, s0.non_positive_corners);
  EXPECT_EQ(g1.relaxation.folded_corners_before, s0.non_positive_corners);
  EXPECT_EQ(g1.relaxation.folded_corners_after, 0u);
  EXPECT_EQ(s1.non_positive_corners, 0u);
  EXPECT_GT(s1.min_scaled_jacobian, 0.);
  EXPECT_GT(g1.relaxation.moved_vertices, 0u);
  // the same mesh, only points moved
  ASSERT_EQ(q1.number_of_vertices(), q0.number_of_vertices());
  ASSERT_EQ(q1.number_of_faces(), q0.number_of_faces());
  EXPECT_TRUE(CGAL::is_valid_polygon_mesh(q1));
  for(auto f : q0.faces())
  {
    std::vector<std::size_t> a, b;
    for(auto v : CGAL::vertices_around_face(q0.halfedge(f), q0)) a.push_back(std::size_t(v));
    for(auto v : CGAL::vertices_around_face(q1.halfedge(f), q1)) b.push_back(std::size_t(v));
    EXPECT_EQ(a, b);
  }
  // moved vertices are on the surface, near where they were; boundary and sharp ones stay
  const auto sharp = m.property_map<Mesh::Edge_index, bool>("e:sharp");
  ASSERT_TRUE(sharp.second);
  std::vector<Mesh::Edge_index> elist(m.edges().begin(), m.edges().end());
  std::size_t moved = 0, cones_moved = 0;
  for(auto v : q1.vertices())
  {
    const std::size_t i = std::size_t(v);
    const double d = std::sqrt(CGAL::squared_distance(q0.point(v), q1.point(v)));
    if(d == 0.) continue;
    ++moved;
    EXPECT_FALSE(x1.on_boundary[i]) << "quad vertex " << i;
    if(x1.input_edge[i] >= 0) EXPECT_FALSE(sharp.first[elist[std::size_t(x1.input_edge[i])]]) << "quad vertex " << i;
    if(x1.input_vertex[i] >= 0) ++cones_moved;
    double mean = 0.;
    std::size_t k = 0;
    for(auto w : CGAL::vertices_around_target(q0.halfedge(v), q0)) { mean += std::sqrt(CGAL::squared_distance(q0.point(v), q0.point(w))); ++k; }
    EXPECT_LE(d, mean / double(k) * (1. + 1e-12)) << "quad vertex " << i;
    double nearest = 1e300;
    for(auto f : m.faces())
    {
      const auto h = m.halfedge(f);
      const Kernel::Triangle_3 t(m.point(m.source(h)), m.point(m.target(h)), m.point(m.target(m.next(h))));
      nearest = (std::min)(nearest, CGAL::squared_distance(q1.point(v), t));
    }
    const CGAL::Bbox_3 box = CGAL::Polygon_mesh_processing::bbox(m);
    const double diagonal = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) + CGAL::square(box.zmax() - box.zmin()));
    EXPECT_LT(std::sqrt(nearest), 1e-9 * diagonal) << "quad vertex " << i << " is off the surface";
  }
  EXPECT_EQ(moved, g1.relaxation.moved_vertices);
  EXPECT_GT(cones_moved, 0u);  // the fold is at the cone: its quad vertex moves
  EXPECT_GE(g1.relaxation.moves, g1.relaxation.moved_vertices);
  EXPECT_GE(g1.relaxation.rounds, 1);
  // with every input edge sharp only the quad vertices inside faces may move: the cone's
  // stays (the vertices that move are all inside faces); the compass search unfolds holes.off's
  // quad by moving them alone (with the Laplacian step alone the fold stayed)
  Mesh q2 = q0;
  const auto all_sharp = CGAL::Constant_property_map<Mesh::Edge_index, bool>(true);
  const SSP::Quad_relaxation_report r2 = SSP::relax_folded_quads(m, all_sharp, q2, x0);
  EXPECT_EQ(r2.folded_corners_before, s0.non_positive_corners);
  EXPECT_EQ(r2.folded_corners_after, 0u);
  EXPECT_GT(r2.moved_vertices, 0u);
  for(auto v : q2.vertices())
    if(q2.point(v) != q0.point(v))
    {
      EXPECT_LT(x0.input_vertex[std::size_t(v)], 0);
      EXPECT_LT(x0.input_edge[std::size_t(v)], 0);
    }
  // one round at most (Quad_relaxation_options::max_rounds)
  Mesh q3 = q0;
  SSP::Quad_relaxation_options one;
  one.max_rounds = 1;
  const SSP::Quad_relaxation_report r3 = SSP::relax_folded_quads(m, sharp.first, q3, x0, one);
  EXPECT_EQ(r3.rounds, 1);
}

// The compass search of relax_folded_quads(): three quads around a valence-3 vertex v of a
// plane, the six other vertices on the boundary (they stay). v is at the mean of its
// neighbours a, b, c, so the Laplacian step cannot move it, and there the quad (v, a, d, b)
// folds (d is beyond the line ab but off to a's side: the diagonal vd misses the edge ab). The
// search finds a point where no corner folds, within a quad edge of v, on the plane; the normal
// of each cell (Quad_cell_quality::normal) is the plane's.
TEST(QuadPipeline, RelaxationSearchesWhereTheMeanCannotUnfold)
{
  Mesh plane;
  ssp_test::make_square(plane, 4, 6.);  // [0, 6]^2, z = 0, facing +z
  auto sharp = plane.add_property_map<Mesh::Edge_index, bool>("e:sharp", false).first;
  Mesh quads;
  auto at = [&](double x, double y) { return quads.add_vertex(Point_3(3. + x, 3. + y, 0.)); };
  const vertex_descriptor v = at(0., 0.), a = at(0., 1.), b = at(-0.87, -0.5), c = at(0.87, -0.5);
  const vertex_descriptor d = at(0.2, 1.8), e = at(0., -1.2), f = at(0.9, 0.6);
  quads.add_face(v, a, d, b);
  quads.add_face(v, b, e, c);
  quads.add_face(v, c, f, a);
  ASSERT_EQ(quads.number_of_faces(), 3u);
  SSP::Quad_extraction_report x;
  x.vertices = quads.number_of_vertices();
  x.input_vertex.assign(x.vertices, -1);
  x.input_edge.assign(x.vertices, -1);
  x.on_boundary.assign(x.vertices, true);
  x.on_boundary[std::size_t(v)] = false;
  const Mesh before = quads;
  const SSP::Quad_quality_statistics s0 = SSP::quad_quality(before);
  EXPECT_EQ(s0.non_positive_corners, 1u);
  SSP::Quad_relaxation_options off;
  off.max_rounds = 0;
  Mesh q0 = before;
  EXPECT_EQ(SSP::relax_folded_quads(plane, sharp, q0, x, off).moves, 0u);
  EXPECT_EQ(q0.point(v), before.point(v));
  const SSP::Quad_relaxation_report r = SSP::relax_folded_quads(plane, sharp, quads, x);
  std::vector<SSP::Quad_cell_quality> cells;
  const SSP::Quad_quality_statistics s1 = SSP::quad_quality(quads, &cells);
  std::cout << "star: v moved to " << quads.point(v) << ", min scaled Jacobian " << s0.min_scaled_jacobian << " -> "
            << s1.min_scaled_jacobian << " in " << r.moves << " moves" << std::endl;
  EXPECT_EQ(r.folded_corners_before, 1u);
  EXPECT_EQ(r.folded_corners_after, 0u);
  EXPECT_EQ(s1.non_positive_corners, 0u);
  EXPECT_EQ(r.moved_vertices, 1u);
  EXPECT_NEAR(quads.point(v).z(), 0., 1e-12);
  double reach = 0.;  // the mean length of v's edges
  for(vertex_descriptor w : {a, b, c}) reach += std::sqrt(CGAL::squared_distance(before.point(v), before.point(w))) / 3.;
  EXPECT_LE(std::sqrt(CGAL::squared_distance(quads.point(v), before.point(v))), reach * (1. + 1e-12));
  for(vertex_descriptor w : {a, b, c, d, e, f}) EXPECT_EQ(quads.point(w), before.point(w));
  ASSERT_EQ(cells.size(), 3u);
  for(const SSP::Quad_cell_quality& q : cells)
  {
    EXPECT_NEAR(q.normal[0], 0., 1e-12);
    EXPECT_NEAR(q.normal[1], 0., 1e-12);
    EXPECT_NEAR(q.normal[2], 1., 1e-12);
  }
}

// A closed cylinder with fan caps (sh1.stl's caps): with parameterization_options_for_quads()
// each fan centre keeps index 1 and three rim vertices get the rest (see Cross_field's
// flat_fan_centre test); the quad mesh then has valence 4 - index at every cone and no folded
// corner even before the relaxation (it had two, 180-degree corners at valence-2 vertices, when
// the centres kept index 2).
TEST(QuadPipeline, FanCapsGiveQuadsWithoutFoldedCorners)
{
  Mesh m;
  ssp_test::make_capped_cylinder(m, 24, 6);
  SSP::Integer_grid_options go;
  go.target_quads = 300;
  const SSP::Parameterization_options options = SSP::parameterization_options_for_quads(m, go);
  UV_map uv = corner_uv(m);
  SSP::Parameterization_report pr;
  ASSERT_EQ(SSP::parameterize(m, uv, options, &pr), SSP::OK) << pr.message;
  EXPECT_EQ(pr.flipped_faces, 0u);
  EXPECT_EQ(pr.field.cones, 8u);
  Mesh quads;
  SSP::Quad_extraction_report qr;
  const SSP::Integer_grid_report g = SSP::quad_mesh_from_seamless_map(m, uv, quads, go, &qr);
  ASSERT_TRUE(g.ok) << g.message;
  EXPECT_TRUE(qr.manifold);
  EXPECT_TRUE(qr.closed);
  EXPECT_EQ(qr.genus, 0);
  expect_valences_at_cones(m, qr, "capped cylinder");
  EXPECT_EQ(qr.irregular_vertices.size(), 8u);
  EXPECT_EQ(g.relaxation.folded_corners_before, 0u);
  EXPECT_EQ(SSP::quad_quality(quads).non_positive_corners, 0u);
}

// Parameterization_options::max_cone_index on a spindle whose tips have angle sums near pi/2
// (spikes, like sh1.stl's): the field gives them index 3, a quad vertex of valence 1 that no
// polygon mesh holds, and the quantization refuses such a map naming it (it used to go through
// every grid size and report "a cell with a repeated vertex"); with max_cone_index = 2 (what
// ssp_parameterize --quads sets) a quarter turn moves from each tip to a neighbour, the map is
// flip-free and its quad mesh valid, with valence 4 - index at every cone (2 at the tips)
TEST(QuadPipeline, MaxConeIndexTwoGivesQuadsAtSpikes)
{
  for(int max_index : {3, 2})
  {
    Mesh m;
    ssp_test::make_spindle(m, 16, 8, 4.);
    SSP::Parameterization_options options;
    options.max_cone_index = max_index;
    UV_map uv = corner_uv(m);
    SSP::Parameterization_report pr;
    ASSERT_EQ(SSP::parameterize(m, uv, options, &pr), SSP::OK) << pr.message;
    EXPECT_EQ(pr.flipped_faces, 0u);
    const auto cone = m.property_map<vertex_descriptor, int>("v:cone_index").first;
    int largest = 0, sum = 0;
    for(vertex_descriptor v : m.vertices()) { largest = (std::max)(largest, cone[v]); sum += cone[v]; }
    EXPECT_EQ(sum, 8);  // 4 chi
    EXPECT_EQ(largest, max_index);
    const vertex_descriptor tip(0);  // make_spindle's bottom tip
    EXPECT_EQ(cone[tip], max_index);
    EXPECT_EQ(cone_indices(m, uv)[0], max_index);  // the map realizes it
    Mesh quads;
    SSP::Integer_grid_options go;
    go.target_quads = 300;
    SSP::Quad_extraction_report qr;
    const SSP::Integer_grid_report g = SSP::quad_mesh_from_seamless_map(m, uv, quads, go, &qr);
    if(max_index == 3)
    {
      EXPECT_FALSE(g.ok);
      EXPECT_EQ(g.attempts, 0);  // refused before any quantization
      EXPECT_NE(g.message.find("cone of index 3"), std::string::npos) << g.message;
      EXPECT_NE(g.message.find("max_cone_index = 2"), std::string::npos) << g.message;
      EXPECT_EQ(quads.number_of_faces(), 0u);
      continue;
    }
    ASSERT_TRUE(g.ok) << g.message;
    EXPECT_TRUE(qr.manifold);
    EXPECT_TRUE(qr.closed);
    EXPECT_EQ(qr.genus, 0);
    EXPECT_TRUE(CGAL::is_valid_polygon_mesh(quads));
    std::size_t at_tip = 0;
    for(std::size_t i = 0; i < qr.vertices; ++i)
    {
      if(qr.input_vertex[i] < 0) continue;
      const vertex_descriptor v(Mesh::size_type(qr.input_vertex[i]));
      EXPECT_EQ(qr.valence[i], 4 - cone[v]) << "quad vertex " << i;
      at_tip += v == tip && qr.valence[i] == 2;
    }
    EXPECT_EQ(at_tip, 1u);
  }
  // out of range
  Mesh m;
  ssp_test::make_spindle(m, 16, 8, 4.);
  SSP::Parameterization_options options;
  options.max_cone_index = 4;
  UV_map uv = corner_uv(m);
  EXPECT_EQ(SSP::parameterize(m, uv, options), SSP::ERROR_WRONG_PARAMETER);
}

// Integer_grid_options::max_stiffening_rounds and stiffening_factor at one grid size where the
// rounded map flips faces: no rounds, rounds with factor 1 (the same map again) and with the
// default factor, which must leave fewer flipped faces. At that (coarse) size adjacent cones
// fall on one grid point and are separated (repairs).
TEST(QuadPipeline, StiffeningRoundsAndFactor)
{
  Mesh m;
  SSP::Parameterization_report pr;
  UV_map uv = parameterize_demo("elephant.off", SSP::Parameterization_options(), m, pr);
  ASSERT_EQ(pr.code, SSP::OK) << pr.message;
  auto run = [&](int rounds, double factor, int untangling = 0) {
    SSP::Integer_grid_options go;
    go.max_refinements = 0;
    go.fallback_displacement_smoothness = 0.;  // (one quadratic: no redone quantization)
    go.max_stiffening_rounds = rounds;
    go.stiffening_factor = factor;
    go.max_untangling_rounds = untangling;
    go.max_homotopy_steps = 0;  // the stiffening alone
    go.consistent_rounding = false;  // and the cones' separation (repairs) as it was
    go.max_rounding_moves = 0;
    Mesh quads;
    return SSP::quad_mesh_from_seamless_map(m, uv, quads, go);
  };
  const SSP::Integer_grid_report none = run(0, 8.), same = run(4, 1.), stiff = run(4, 8.);
  std::cout << "flipped faces: no stiffening " << none.flipped_faces << ", factor 1 " << same.flipped_faces
            << ", factor 8 " << stiff.flipped_faces << " (best round " << stiff.stiffening_rounds << ")" << std::endl;
  ASSERT_GT(none.flipped_faces, 0u);
  EXPECT_FALSE(none.ok);
  EXPECT_EQ(none.stiffening_rounds, 0);
  EXPECT_GT(none.repairs, 0u);
  EXPECT_EQ(same.flipped_faces, none.flipped_faces);
  EXPECT_EQ(same.stiffening_rounds, 0);  // no round improves on the first
  EXPECT_LT(stiff.flipped_faces, none.flipped_faces);
  EXPECT_GT(stiff.stiffening_rounds, 0);
  EXPECT_EQ(stiff.attempts, 1);
}

// the boundary edges of `m` whose image under `uv` is axis-aligned (u or v constant, to
// round-off); `boundary` receives the number of boundary edges
std::size_t axis_aligned_boundary_edges(const Mesh& m, const UV_map& uv, std::size_t& boundary)
{
  std::size_t aligned = 0;
  boundary = 0;
  for(halfedge_descriptor h : m.halfedges())
  {
    if(!m.is_border(m.opposite(h)) || m.is_border(h)) continue;
    ++boundary;
    const Point_2 a = uv[m.prev(h)], b = uv[h];
    const double du = std::abs(b.x() - a.x()), dv = std::abs(b.y() - a.y());
    aligned += (std::min)(du, dv) <= 1e-9 * (std::max)(du, dv) ? 1 : 0;
  }
  return aligned;
}

// Parameterization_options::boundary_iso_lines on CGAL's holes.off (boundaries of several
// holes): with it every boundary edge is an iso-line of the map (u or v constant), and the
// quantization keeps each on one integer line (an equality of its ends), so an open quad mesh
// comes out; without it the boundary is not on iso-lines and the quads are refused
TEST(QuadPipeline, BoundaryIsoLinesGiveQuadsOnAnOpenMesh)
{
  for(bool on : {false, true})
  {
    Mesh m;
    SSP::Parameterization_options options;
    options.boundary_iso_lines = on;
    SSP::Parameterization_report pr;
    UV_map uv = parameterize_demo("holes.off", options, m, pr);
    ASSERT_EQ(pr.code, SSP::OK) << pr.message;
    EXPECT_EQ(pr.flipped_faces, 0u);
    std::size_t boundary = 0;
    const std::size_t aligned = axis_aligned_boundary_edges(m, uv, boundary);
    ASSERT_GT(boundary, 0u);
    Mesh quads;
    SSP::Quad_extraction_report qr;
    const SSP::Integer_grid_report g = SSP::quad_mesh_from_seamless_map(m, uv, quads, SSP::Integer_grid_options(), &qr);
    std::cout << "holes, boundary iso-lines " << on << ": " << aligned << " of " << boundary << " boundary edges axis-aligned; "
              << (g.ok ? "quads " + std::to_string(qr.quads) : "refused: " + g.message) << std::endl;
    if(!on)
    {
      EXPECT_LT(aligned, boundary / 2);
      EXPECT_FALSE(g.ok);
      continue;
    }
    EXPECT_EQ(aligned, boundary);
    ASSERT_TRUE(g.ok) << g.message;
    EXPECT_TRUE(qr.manifold);
    EXPECT_FALSE(qr.closed);
    EXPECT_EQ(qr.genus, 0);
    EXPECT_GT(qr.quads, 500u);
    EXPECT_TRUE(CGAL::is_valid_polygon_mesh(quads));
    for(auto f : quads.faces()) EXPECT_EQ(quads.degree(f), 4u);
  }
}

// boundary_iso_lines on CGAL's mech-holes-shark.off (4 holes, sharp rims): 26 of its boundary
// edges were left off the iso-lines, 18 in ears (faces with two boundary edges, fixed to the
// longer one, the other 31-44 degrees off) and 8 in conflict with a feature edge of their face.
// With the ears' crosses at equal angles to both edges (Cross_field_options::
// boundary_ear_corners, which boundary_iso_lines turns on) and the boundary edges winning the
// conflicts, every boundary edge is axis-aligned in the map, and, with the settings of
// `--quads`, an open quad mesh comes out at 3000 quads targeted: every grid size flips a few
// triangles near its 115 cones (the rounding's problem of note 36) up to h = 0.75^5 of the
// first (before session 22 the untangling with the integers fixed then succeeded there, 53k
// quads; with 8 refinements a finer grid comes first); it covers
// the surface once (the quads' area is the input's); at 1000 quads targeted not before the
// 7th grid size (Integer_grid_options::max_refinements)
TEST(QuadPipeline, BoundaryIsoLinesAtEarsAndNextToFeatureEdges)
{
  Mesh m;
  SSP::Parameterization_options options;
  options.boundary_iso_lines = true;
  options.max_cone_index = 2;  // (as ssp_parameterize --quads)
  SSP::Parameterization_report pr;
  UV_map uv = parameterize_demo("mech-holes-shark.off", options, m, pr);
  ASSERT_EQ(pr.code, SSP::OK) << pr.message;
  EXPECT_EQ(pr.flipped_faces, 0u);
  EXPECT_EQ(pr.iso_lines.misaligned_edges, 0u);
  EXPECT_EQ(pr.iso_lines.released_for_layout, 0u);
  std::size_t boundary = 0;
  const std::size_t aligned = axis_aligned_boundary_edges(m, uv, boundary);
  ASSERT_GT(boundary, 0u);
  EXPECT_EQ(aligned, boundary);
  Mesh quads;
  SSP::Quad_extraction_report qr;
  SSP::Integer_grid_options go;
  go.target_quads = 3000;
  const SSP::Integer_grid_report g = SSP::quad_mesh_from_seamless_map(m, uv, quads, go, &qr);
  ASSERT_TRUE(g.ok) << g.message;
  EXPECT_TRUE(qr.manifold);
  EXPECT_FALSE(qr.closed);
  EXPECT_EQ(qr.genus, 0);
  EXPECT_GT(qr.quads, 3000u);
  EXPECT_TRUE(CGAL::is_valid_polygon_mesh(quads));
  for(auto f : quads.faces()) EXPECT_EQ(quads.degree(f), 4u);
  // the boundary corners too: the ears of 27-44 degrees are corners of 90 (valence 2), their
  // neighbours along the shorter edge of 270 (valence 4); before, the field said 0 and -2
  const std::size_t boundary_cones = expect_valences_at_cones(m, qr, "mech-holes-shark");
  EXPECT_GT(boundary_cones, 0u);
  EXPECT_EQ(pr.field.cones, qr.irregular_vertices.size());
  EXPECT_EQ(g.valences_off_cones, 0u);
  std::size_t loops = 0;
  for(auto h : quads.halfedges())
    if(quads.is_border(h) && h == *std::min_element(CGAL::halfedges_around_face(h, quads).begin(),
                                                     CGAL::halfedges_around_face(h, quads).end()))
      ++loops;
  EXPECT_EQ(loops, 4u);  // the input's 4 boundary loops
  // the quads' area (each 0.5 |d1 x d2| of its diagonals) against the input's
  auto quad_area = [](const Mesh& q) {
    double a = 0.;
    for(auto f : q.faces())
    {
      std::vector<Point_3> p;
      for(auto v : CGAL::vertices_around_face(q.halfedge(f), q)) p.push_back(q.point(v));
      a += 0.5 * std::sqrt(CGAL::cross_product(p[2] - p[0], p[3] - p[1]).squared_length());
    }
    return a;
  };
  double input_area = 0.;
  for(auto f : m.faces())
  {
    const auto h = m.halfedge(f);
    input_area += std::sqrt(CGAL::squared_area(m.point(m.source(h)), m.point(m.target(h)), m.point(m.target(m.next(h)))));
  }
  EXPECT_NEAR(quad_area(quads), input_area, 0.01 * input_area);
  // at the default 1000 quads, every one of the first 6 grid sizes flips (and the untangling
  // does not finish): refused with max_refinements 5, valid with the default 8 at a finer grid
  SSP::Integer_grid_options six;
  six.max_refinements = 5;
  six.fallback_displacement_smoothness = 0.;  // (one quadratic: no redone quantization)
  Mesh q6;
  const SSP::Integer_grid_report g6 = SSP::quad_mesh_from_seamless_map(m, uv, q6, six);
  EXPECT_FALSE(g6.ok);
  EXPECT_EQ(g6.attempts, 6);
  Mesh q9;
  SSP::Quad_extraction_report qr9;
  const SSP::Integer_grid_report g9 = SSP::quad_mesh_from_seamless_map(m, uv, q9, SSP::Integer_grid_options(), &qr9);
  ASSERT_TRUE(g9.ok) << g9.message;
  EXPECT_GT(g9.attempts, 6);
  EXPECT_FALSE(g9.smoothness_fallback);  // the Dirichlet quadratic at a finer grid
  EXPECT_LT(g9.quad_size, g6.quad_size);
  EXPECT_TRUE(qr9.manifold);
  EXPECT_EQ(qr9.genus, 0);
  std::cout << "mech-holes-shark at 1000 quads: refused after " << g6.attempts << " grids (" << g6.message << "), valid at grid "
            << g9.attempts << ", h " << g9.quad_size << ", " << qr9.quads << " quads" << std::endl;
}

// The affine subspace of the re-optimization: {y : R y = R y0}, y = N z + offset. Every point
// keeps R y = R y0, every direction N p is in the kernel of R, and z = y[free] is exact.
TEST(QuadPipeline, AffineSubspaceKeepsTheFixedValues)
{
  const int n = 9;
  std::vector<Eigen::Triplet<double>> t = {{0, 1, 1.}, {1, 2, 1.}, {1, 4, -1.}, {2, 3, 0.5}, {2, 5, 0.5}, {2, 7, -1.},
                                           {3, 2, 2.}, {3, 4, -2.}};  // row 3 = 2 row 1: implied
  Eigen::SparseMatrix<double, Eigen::RowMajor> R(4, n);
  R.setFromTriplets(t.begin(), t.end());
  Eigen::VectorXd y0(n);
  for(int i = 0; i < n; ++i) y0[i] = std::sin(1.7 * i + 0.3) * 3.;
  const SSP::Linear_subspace s = SSP::internal::affine_subspace_through(R, y0);
  EXPECT_TRUE(s.is_affine());
  EXPECT_EQ(s.dimension(), std::size_t(n - 3));
  EXPECT_LT((s.y(s.z(y0)) - y0).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT(s.residual(y0), 1e-12);
  for(std::size_t k = 0; k < s.free.size(); ++k) EXPECT_EQ(s.offset[s.free[k]], 0.);
  Eigen::VectorXd z(Eigen::Index(s.dimension()));
  for(Eigen::Index i = 0; i < z.size(); ++i) z[i] = std::cos(0.9 * double(i)) * 5.;
  EXPECT_LT((R * s.y(z) - R * y0).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((R * s.direction(z)).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_GT((s.y(z) - s.direction(z)).cwiseAbs().maxCoeff(), 0.1);  // the offset: a point is not a direction
  // the linear subspace through 0 of the same rows: no offset
  SSP::Linear_subspace lin = s;
  lin.offset.resize(0);
  EXPECT_FALSE(lin.is_affine());
  EXPECT_LT((lin.y(z) - lin.direction(z)).cwiseAbs().maxCoeff(), 1e-15);
}

// Integer_grid_options::optimization: the rounded map re-optimized with its integers fixed, on
// CGAL's eight.off (iso+shear), at one grid size. With it the energy decreases, the integers
// stay (the quads are extracted from the re-optimized map: a valid quad mesh, cones at the
// irregular vertices), and the quads are closer to square (measured: mean |angle - 90| 4.77 ->
// 4.37 degrees at 1000 quads); max_iterations 0 writes the rounded map; the shear weight and
// the regularizer are the energy's (the same start: its energy tells which one ran).
TEST(QuadPipeline, ReoptimizationWithIntegersFixed)
{
  Mesh m;
  SSP::Parameterization_report pr;
  UV_map uv = parameterize_demo("eight.off", SSP::Parameterization_options(), m, pr);
  ASSERT_EQ(pr.code, SSP::OK) << pr.message;
  double h = 0.;
  auto run = [&](int iterations, double shear_weight, SSP::Regularizer regularizer, SSP::Quad_quality_statistics* quality) {
    SSP::Integer_grid_options go;
    go.target_quads = 1000;
    go.quad_size = h;
    go.optimization.max_iterations = iterations;
    go.optimization.shear_weight = shear_weight;
    go.optimization.regularizer = regularizer;
    Mesh quads;
    SSP::Quad_extraction_report qr;
    const SSP::Integer_grid_report g = SSP::quad_mesh_from_seamless_map(m, uv, quads, go, &qr);
    EXPECT_TRUE(g.ok) << g.message;
    EXPECT_TRUE(qr.ok()) << qr.message;
    EXPECT_TRUE(qr.manifold && qr.closed);
    EXPECT_EQ(qr.genus, 2);
    EXPECT_EQ(qr.irregular_vertices.size(), std::size_t(pr.field.cones));
    if(quality != nullptr) *quality = SSP::quad_quality(quads);
    return g;
  };
  SSP::Quad_quality_statistics rounded_q, optimized_q;
  const SSP::Integer_grid_report rounded = run(0, 10., SSP::Regularizer::Symmetric_Dirichlet, &rounded_q);
  h = rounded.quad_size;
  EXPECT_FALSE(rounded.optimization.ran);
  EXPECT_FALSE(rounded.optimization.kept);
  EXPECT_EQ(rounded.optimization.iterations, 0);
  const SSP::Integer_grid_report optimized = run(30, 10., SSP::Regularizer::Symmetric_Dirichlet, &optimized_q);
  std::cout << "eight, integers fixed: energy " << optimized.optimization.initial_energy << " -> "
            << optimized.optimization.final_energy << " in " << optimized.optimization.iterations << " iterations ("
            << optimized.optimization.fixed_unknowns << " unknowns fixed), mean |angle - 90| "
            << rounded_q.mean_angle_deviation << " -> " << optimized_q.mean_angle_deviation << std::endl;
  EXPECT_EQ(optimized.quad_size, h);
  EXPECT_TRUE(optimized.optimization.ran);
  EXPECT_TRUE(optimized.optimization.kept);
  EXPECT_GT(optimized.optimization.iterations, 0);
  EXPECT_LE(optimized.optimization.iterations, 30);
  EXPECT_LT(optimized.optimization.final_energy, optimized.optimization.initial_energy);
  EXPECT_GT(optimized.optimization.fixed_unknowns, 20u);
  EXPECT_LT(optimized_q.mean_angle_deviation, rounded_q.mean_angle_deviation - 0.1);
  // one iteration: less decrease than thirty
  const SSP::Integer_grid_report one = run(1, 10., SSP::Regularizer::Symmetric_Dirichlet, nullptr);
  EXPECT_EQ(one.optimization.iterations, 1);
  EXPECT_GT(one.optimization.final_energy, optimized.optimization.final_energy);
  // the energy: without the shear term the start's energy is lower (E_shear > 0); MIPS is below
  // the symmetric Dirichlet energy for every J (|J|^2 / det J < |J|^2 (1 + 1 / det^2 J))
  const SSP::Integer_grid_report no_shear = run(30, 0., SSP::Regularizer::Symmetric_Dirichlet, nullptr);
  const SSP::Integer_grid_report mips = run(30, 10., SSP::Regularizer::MIPS, nullptr);
  const SSP::Integer_grid_report smooth = run(30, 10., SSP::Regularizer::Smoothness, nullptr);
  EXPECT_LT(no_shear.optimization.initial_energy, optimized.optimization.initial_energy - 1e-3);
  EXPECT_LT(mips.optimization.initial_energy, optimized.optimization.initial_energy - 1.);
  for(const SSP::Integer_grid_report* g : {&no_shear, &mips, &smooth})
  {
    EXPECT_TRUE(g->optimization.kept);
    EXPECT_LT(g->optimization.final_energy, g->optimization.initial_energy);
  }
  EXPECT_NE(smooth.optimization.initial_energy, optimized.optimization.initial_energy);
  // write_quads_of_seamless_map(): the same chain to an OBJ file, its summary naming the
  // re-optimization
  SSP::Quad_mesh_output output;
  std::string message;
  const std::string file = ::testing::TempDir() + "ssp_test_quads_eight.obj";
  SSP::Integer_grid_options go;
  go.quad_size = h;
  ASSERT_TRUE(SSP::write_quads_of_seamless_map(m, uv, file, go, output, message)) << message;
  EXPECT_TRUE(output.grid.optimization.kept);
  EXPECT_EQ(output.quality.faces, output.extraction.quads);
  EXPECT_DOUBLE_EQ(output.quality.mean_angle_deviation, optimized_q.mean_angle_deviation);
  EXPECT_NE(output.summary().find("integers    fixed"), std::string::npos) << output.summary();
  EXPECT_EQ(std::remove(file.c_str()), 0);
}

// Integer_grid_options::max_untangling_rounds: on CGAL's holes.off (boundary iso-lines) at 1000
// quads, one grid size, the greedy integers' map (no rounding moves) still flips after the
// stiffening; untangled with its
// integers fixed it is flip-free at that size but winds vertices a full turn (UV angle sums
// changed by 2 pi: why its cells were not all quads), which compute_integer_grid_map() refuses
// (Integer_grid_report::wound_vertices, named in the message; the untangling runs only when
// every grid size flipped, so there is no finer grid to go on to); one round is not enough to
// untangle it. (No shared or demo mesh was found whose untangled map winds nothing.) With the
// rounding moves (the default) the integers of that grid size give a valid map at once.
TEST(QuadPipeline, UntanglingWithIntegersFixed)
{
  Mesh m;
  SSP::Parameterization_options options;
  options.boundary_iso_lines = true;
  SSP::Parameterization_report pr;
  UV_map uv = parameterize_demo("holes.off", options, m, pr);
  ASSERT_EQ(pr.code, SSP::OK) << pr.message;
  SSP::Seamless_space<Mesh> space;
  ASSERT_EQ(space_of_run(m, space), SSP::OK);
  auto run = [&](int rounds, int moves = 0) {
    SSP::Integer_grid_options go;
    go.max_refinements = 0;
    go.fallback_displacement_smoothness = 0.;  // (one quadratic: no redone quantization)
    go.max_untangling_rounds = rounds;
    go.max_homotopy_steps = 0;  // the untangling alone
    go.max_rounding_moves = moves;  // and the greedy integers
    UV_map grid = m.add_property_map<halfedge_descriptor, Point_2>("h:grid_test", Point_2(0, 0)).first;
    const SSP::Integer_grid_report g = SSP::compute_integer_grid_map(m, space, uv, grid, go);
    m.remove_property_map(grid);
    return g;
  };
  const SSP::Integer_grid_report none = run(0), one = run(1), untangled = run(30);
  std::cout << "holes at 1000 quads: " << none.flipped_faces << " flipped after the stiffening; untangled in "
            << untangled.untangling_rounds << " rounds: " << (untangled.ok ? "ok" : untangled.message) << std::endl;
  EXPECT_FALSE(none.ok);
  EXPECT_GT(none.flipped_faces, 0u);
  EXPECT_FALSE(none.untangled);
  EXPECT_EQ(none.untangling_rounds, 0);
  EXPECT_FALSE(one.ok);
  EXPECT_EQ(one.untangling_rounds, 1);
  EXPECT_FALSE(untangled.ok);
  EXPECT_TRUE(untangled.untangled);
  EXPECT_EQ(untangled.flipped_faces, 0u);
  EXPECT_GT(untangled.wound_vertices, 0u);
  EXPECT_NE(untangled.message.find("winds " + std::to_string(untangled.wound_vertices) + " vertices"), std::string::npos)
    << untangled.message;
  EXPECT_GT(untangled.untangling_rounds, 1);
  EXPECT_LE(untangled.untangling_rounds, 30);
  EXPECT_EQ(untangled.attempts, 1);
  EXPECT_EQ(untangled.quad_size, none.quad_size);
  // the integers changed by the rounding moves (Integer_grid_options::max_rounding_moves, on by
  // default) admit a flip-free map at this grid size: no untangling, nothing wound
  const SSP::Integer_grid_report moved = run(0, SSP::Integer_grid_options().max_rounding_moves);
  std::cout << "with the rounding moves: " << moved.rounding_moves << " moves, " << (moved.ok ? "ok" : moved.message) << std::endl;
  EXPECT_TRUE(moved.ok) << moved.message;
  EXPECT_GT(moved.rounding_moves, 0);
  EXPECT_EQ(moved.flipped_faces, 0u);
  EXPECT_EQ(moved.wound_vertices, 0u);
  EXPECT_FALSE(moved.untangled);
  EXPECT_EQ(moved.quad_size, none.quad_size);
}

// Integer_grid_options::max_homotopy_steps and homotopy_iterations at one grid size where the
// rounded couplingdown map (genus 9) flips faces after the stiffening: without the homotopy
// (the default) the attempt fails; with it the map is carried from the input to the integers
// without a flip, at the same quad size, the cones on integer points and the re-optimized
// energy reported; without the recentring Newton iterations between the steps it needs more
// steps or does not get there.
TEST(QuadPipeline, HomotopyFromTheInputToTheIntegers)
{
  Mesh m;
  SSP::Parameterization_report pr;
  UV_map uv = parameterize_demo("couplingdown.off", SSP::Parameterization_options(), m, pr);
  ASSERT_EQ(pr.code, SSP::OK) << pr.message;
  SSP::Seamless_space<Mesh> space;
  ASSERT_EQ(space_of_run(m, space), SSP::OK);
  EXPECT_EQ(SSP::Integer_grid_options().max_homotopy_steps, 0);
  EXPECT_EQ(SSP::Integer_grid_options().homotopy_iterations, 4);
  auto run = [&](int steps, int iterations) {
    SSP::Integer_grid_options go;
    go.quad_size = 0.0336;
    // the nearest integers: the consistent rounding keeps two ring neighbours of one vertex
    // apart here (a cone rounded to the next integer), and the homotopy does not reach those
    // integers at any h tried (0.031 to 0.07: it stalls with 2 to 46 flipped faces)
    go.consistent_rounding = false;
    go.max_refinements = 0;
    go.fallback_displacement_smoothness = 0.;  // (one quadratic: no redone quantization)
    go.max_untangling_rounds = 0;
    go.max_rounding_moves = 0;  // the greedy integers (the moves change them: their own test)
    go.max_homotopy_steps = steps;
    go.homotopy_iterations = iterations;
    UV_map grid = m.add_property_map<halfedge_descriptor, Point_2>("h:grid_test", Point_2(0, 0)).first;
    const SSP::Integer_grid_report g = SSP::compute_integer_grid_map(m, space, uv, grid, go);
    if(g.ok)
    {
      std::size_t flipped = 0, off_grid = 0;
      for(face_descriptor f : m.faces())
      {
        const halfedge_descriptor h = m.halfedge(f);
        flipped += CGAL::orientation(grid[h], grid[m.next(h)], grid[m.next(m.next(h))]) != CGAL::LEFT_TURN;
      }
      // the cones (angle sum off 2 pi by a multiple of pi / 2) on integer points
      std::map<vertex_descriptor, double> angle;
      for(halfedge_descriptor h : m.halfedges())
      {
        if(m.is_border(h)) continue;
        const Point_2 a = grid[h], b = grid[m.next(h)], c = grid[m.next(m.next(h))];
        angle[m.target(h)] += std::abs(std::atan2(CGAL::cross_product(CGAL::Vector_3<Kernel>(b.x() - a.x(), b.y() - a.y(), 0),
                                                                     CGAL::Vector_3<Kernel>(c.x() - a.x(), c.y() - a.y(), 0)).z(),
                                                  (b - a) * (c - a)));
        (void)c;
      }
      for(halfedge_descriptor h : m.halfedges())
        if(!m.is_border(h) && std::abs(angle[m.target(h)] - 2 * CGAL_PI) > 0.1)
          off_grid += std::abs(grid[h].x() - std::round(grid[h].x())) > 1e-6 || std::abs(grid[h].y() - std::round(grid[h].y())) > 1e-6;
      EXPECT_EQ(flipped, 0u);
      EXPECT_EQ(off_grid, 0u);
    }
    m.remove_property_map(grid);
    return g;
  };
  const SSP::Integer_grid_report none = run(0, 4), carried = run(40, 4), bare = run(40, 0);
  std::cout << "couplingdown at h 0.0336: " << none.flipped_faces << " flipped after the stiffening; homotopy: "
            << (carried.ok ? "ok" : carried.message) << " in " << carried.homotopy_steps << " steps (without recentring: "
            << (bare.ok ? "ok" : bare.message) << " in " << bare.homotopy_steps << " steps)" << std::endl;
  EXPECT_FALSE(none.ok);
  EXPECT_GT(none.flipped_faces, 0u);
  EXPECT_EQ(none.homotopy_steps, 0);
  EXPECT_FALSE(none.continued);
  ASSERT_TRUE(carried.ok) << carried.message;
  EXPECT_TRUE(carried.continued);
  EXPECT_FALSE(carried.untangled);
  EXPECT_GT(carried.homotopy_steps, 0);
  EXPECT_LE(carried.homotopy_steps, 40);
  EXPECT_EQ(carried.attempts, 1);
  EXPECT_EQ(carried.quad_size, none.quad_size);
  // the last step's Newton run is the re-optimization: it ran and lowered the energy
  EXPECT_TRUE(carried.optimization.ran);
  EXPECT_TRUE(carried.optimization.kept);
  EXPECT_TRUE(std::isfinite(carried.optimization.final_energy));
  EXPECT_GT(carried.optimization.final_energy, 0.);
  EXPECT_LE(carried.optimization.final_energy, carried.optimization.initial_energy);
  EXPECT_GT(carried.optimization.fixed_unknowns, 0u);
  EXPECT_TRUE(!bare.ok || bare.homotopy_steps > carried.homotopy_steps);
}

// Integer_grid_options::consistent_rounding on elephant.off at the default 1000 quads: the
// nearest integers make faces degenerate or clockwise by the integers alone (cones of one
// triangle, lines through one triangle), which no map can undo, and the grid is refined; with
// the next integers tried there (on by default) a coarser grid is kept, nearer the target.
TEST(QuadPipeline, ConsistentRoundingKeepsACoarserGrid)
{
  Mesh m;
  SSP::Parameterization_report pr;
  UV_map uv = parameterize_demo("elephant.off", SSP::Parameterization_options(), m, pr);
  ASSERT_EQ(pr.code, SSP::OK) << pr.message;
  EXPECT_TRUE(SSP::Integer_grid_options().consistent_rounding);
  auto run = [&](bool consistent, SSP::Quad_extraction_report& q) {
    SSP::Integer_grid_options go;
    go.consistent_rounding = consistent;
    // the rounding alone: with the rounding moves both take 4 grid sizes here (5619 / 5544 quads)
    go.max_rounding_moves = 0;
    Mesh quads;
    return SSP::quad_mesh_from_seamless_map(m, uv, quads, go, &q);
  };
  SSP::Quad_extraction_report qn, qc;
  const SSP::Integer_grid_report nearest = run(false, qn), consistent = run(true, qc);
  std::cout << "elephant at 1000 quads: nearest integers " << nearest.attempts << " quantizations, " << qn.quads
            << " quads; consistent " << consistent.attempts << " quantizations, " << qc.quads << " quads, "
            << consistent.consistent_roundings << " farther roundings" << std::endl;
  ASSERT_TRUE(nearest.ok) << nearest.message;
  ASSERT_TRUE(consistent.ok) << consistent.message;
  EXPECT_EQ(nearest.consistent_roundings, 0u);
  EXPECT_LT(consistent.attempts, nearest.attempts);
  EXPECT_GT(consistent.quad_size, nearest.quad_size);
  EXPECT_LT(qc.quads, qn.quads);
  EXPECT_EQ(qc.genus, 3);
  EXPECT_TRUE(qc.closed);
}

// Integer_grid_options::max_rounding_moves and rounding_candidates at one grid size of
// elephant.off (1000 quads) where the greedy rounding's integers flip triangles: without the
// stiffening and the untangling, the moves of single integers by +-1 lower the number of
// flipped faces; 0 moves leave the greedy integers, and one candidate per move (the largest
// gradient entry only) is a narrower search than eight.
TEST(QuadPipeline, RoundingMovesLowerTheFlipsOfTheGreedyIntegers)
{
  Mesh m;
  SSP::Parameterization_report pr;
  UV_map uv = parameterize_demo("elephant.off", SSP::Parameterization_options(), m, pr);
  ASSERT_EQ(pr.code, SSP::OK) << pr.message;
  SSP::Seamless_space<Mesh> space;
  ASSERT_EQ(space_of_run(m, space), SSP::OK);
  EXPECT_EQ(SSP::Integer_grid_options().max_rounding_moves, 100);
  EXPECT_EQ(SSP::Integer_grid_options().rounding_candidates, 8);
  auto run = [&](int moves, int candidates) {
    SSP::Integer_grid_options go;
    go.max_refinements = 0;
    go.fallback_displacement_smoothness = 0.;  // (one quadratic: no redone quantization)
    go.max_stiffening_rounds = 0;
    go.max_untangling_rounds = 0;
    go.max_rounding_moves = moves;
    go.rounding_candidates = candidates;
    UV_map grid = m.add_property_map<halfedge_descriptor, Point_2>("h:grid_test", Point_2(0, 0)).first;
    const SSP::Integer_grid_report g = SSP::compute_integer_grid_map(m, space, uv, grid, go);
    m.remove_property_map(grid);
    return g;
  };
  const SSP::Integer_grid_report off = run(0, 8), one = run(100, 1), on = run(100, 8), few = run(1, 8);
  std::cout << "elephant at 1000 quads, greedy integers: " << off.flipped_faces << " flipped; 1 candidate: "
            << one.rounding_moves << " moves, " << one.flipped_faces << " flipped; 8 candidates: " << on.rounding_moves
            << " moves, " << on.flipped_faces << " flipped; at most 1 move: " << few.flipped_faces << std::endl;
  ASSERT_GT(off.flipped_faces, 0u);
  EXPECT_EQ(off.rounding_moves, 0);
  EXPECT_GT(on.rounding_moves, 0);
  EXPECT_LT(on.flipped_faces, off.flipped_faces);
  EXPECT_EQ(few.rounding_moves, 1);
  EXPECT_LE(on.flipped_faces, few.flipped_faces);
  EXPECT_LT(few.flipped_faces, off.flipped_faces);
  EXPECT_LT(on.flipped_faces, one.flipped_faces);  // the wider search goes further here
  for(const SSP::Integer_grid_report* g : {&off, &one, &on, &few}) EXPECT_EQ(g->quad_size, off.quad_size);
}

// Integer_grid_options::displacement_smoothness on CGAL's elephant.off (86 cones, seams of
// every rotation): the Laplacian of a displacement is taken per vertex of the uncut mesh, each
// face's differences carried over the seams by their rotations. Applied to the input map
// itself (near-harmonic, seam-consistent) its rows nearly cancel at the vertices a seam passes
// as elsewhere (a wrong turn at a seam would leave a quarter of the ring's terms); and the
// option changes the quantization's quadratic: with it, the rounded map's displacement has a
// lower bi-Laplacian energy.
TEST(QuadPipeline, DisplacementSmoothnessCarriesDifferencesOverTheSeams)
{
  Mesh m;
  SSP::Parameterization_report pr;
  // the input map of the pipeline without cg_negative_curvature_extension (design note 52): the
  // greedy rounding's outcome is chaotic in the input map. With that option's map (its
  // energy within 1e-6) the Dirichlet quadratic's rounded map is the same (bi-Laplacian energy
  // 448.8, 42 flipped) but the smoothness term's rounded map differs: 357.6 and 48 flipped
  // against 58.1 and 42 (noticed, not investigated)
  SSP::Parameterization_options po;
  po.newton.cg_negative_curvature_extension = 0.;
  UV_map uv = parameterize_demo("elephant.off", po, m, pr);
  ASSERT_EQ(pr.code, SSP::OK) << pr.message;
  SSP::Seamless_space<Mesh> space;
  ASSERT_EQ(space_of_run(m, space), SSP::OK);
  EXPECT_EQ(SSP::Integer_grid_options().displacement_smoothness, 0.);
  typedef std::complex<double> C;
  SSP::Integer_grid_options go;
  go.max_refinements = 0;
  go.max_stiffening_rounds = 0;
  go.max_untangling_rounds = 0;
  go.max_rounding_moves = 0;
  SSP::internal::Integer_grid_quantizer<Mesh, UV_map> plain(m, space, uv, go);
  std::string message;
  ASSERT_TRUE(plain.read_input(message)) << message;
  std::vector<double> mass;
  const Eigen::SparseMatrix<double, Eigen::RowMajor> G(plain.displacement_laplacian(mass));
  ASSERT_GT(mass.size(), std::size_t(m.number_of_vertices()) / 2);
  ASSERT_EQ(G.rows(), Eigen::Index(2 * mass.size()));
  // which wedges lie on a seam of a nonzero rotation
  std::vector<char> turned(space.wedge_count(), 0);
  for(const auto& se : space.seam_edges())
    if(se.rotation % 4 != 0)
      for(std::size_t w : {se.p1, se.p2, se.q1, se.q2}) turned[w] = 1;
  Eigen::VectorXd x(2 * space.wedge_count());
  for(std::size_t w = 0; w < space.wedge_count(); ++w)
  {
    x[Eigen::Index(2 * w)] = plain.x0[w].real();
    x[Eigen::Index(2 * w + 1)] = plain.x0[w].imag();
  }
  const Eigen::VectorXd gx = G * x;
  // each row's cancellation: |sum_j c_j x_j| against l sum_j |c_j| over the ring's wedges (not
  // the vertex's own, the one of largest |c|), l the mean edge length of the map (within faces:
  // a difference across a seam would hold its translation)
  double l = 0.;
  std::size_t edges = 0;
  for(halfedge_descriptor hh : m.halfedges())
    if(!m.is_border(hh))
    {
      l += std::abs(plain.x0[space.wedge(hh)] - plain.x0[space.wedge(m.next(hh))]);
      ++edges;
    }
  l /= double(edges);
  double worst_turned = 0., mean_turned = 0., mean_other = 0.;
  std::size_t n_turned = 0, n_other = 0;
  for(Eigen::Index i = 0; i < G.rows(); i += 2)
  {
    std::vector<std::pair<std::size_t, C>> c;  // wedge -> complex coefficient (from the real row)
    for(Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(G, i); it; ++it)
    {
      const std::size_t w = std::size_t(it.col() / 2);
      if(c.empty() || c.back().first != w) c.emplace_back(w, C(0, 0));
      if(it.col() % 2 == 0) c.back().second += C(it.value(), 0);
      else c.back().second += C(0, -it.value());
    }
    std::size_t own = c[0].first;
    double biggest = 0.;
    for(const auto& e : c)
      if(std::abs(e.second) > biggest) { biggest = std::abs(e.second); own = e.first; }
    const bool on_turned_seam = turned[own] != 0;  // the vertex itself on such a seam
    double terms = 0.;
    for(const auto& e : c)
      if(e.first != own) terms += std::abs(e.second) * l;
    ASSERT_GT(terms, 0.);
    const double ratio = std::abs(C(gx[i], gx[i + 1])) / terms;
    if(on_turned_seam) { worst_turned = (std::max)(worst_turned, ratio); mean_turned += ratio; ++n_turned; }
    else { mean_other += ratio; ++n_other; }
  }
  ASSERT_GT(n_turned, 20u);
  mean_turned /= double(n_turned);
  mean_other /= double(n_other);
  std::cout << "elephant: Laplacian of the input map, |L x| / sum |terms|: mean " << mean_other << " at " << n_other
            << " vertices off the seams that turn, " << mean_turned << " (worst " << worst_turned << ") at " << n_turned
            << " on them" << std::endl;
  // (a ring half turned by a quarter or half turn would leave about half its terms)
  EXPECT_LT(mean_other, 0.1);
  EXPECT_LT(mean_turned, 0.1);  // (0.20 with the rotations' directions swapped)

  // the option's effect on the rounded map's displacement d = x - x0 / h
  const double h = std::sqrt(std::abs(plain.uv_area) / 1000.);
  const SSP::Integer_grid_report r0 = plain.run(h);
  SSP::Integer_grid_options smooth_options = go;
  smooth_options.displacement_smoothness = 1.;
  SSP::internal::Integer_grid_quantizer<Mesh, UV_map> smooth(m, space, uv, smooth_options);
  ASSERT_TRUE(smooth.read_input(message)) << message;
  const SSP::Integer_grid_report r1 = smooth.run(h);
  EXPECT_EQ(r0.unsatisfiable, 0u);
  EXPECT_EQ(r1.unsatisfiable, 0u);
  auto bilaplacian_energy = [&](const std::vector<C>& xg) {
    Eigen::VectorXd d(2 * space.wedge_count());
    for(std::size_t w = 0; w < space.wedge_count(); ++w)
    {
      const C dw = xg[w] - plain.x0[w] / h;
      d[Eigen::Index(2 * w)] = dw.real();
      d[Eigen::Index(2 * w + 1)] = dw.imag();
    }
    const Eigen::VectorXd gd = G * d;
    double e = 0.;
    for(std::size_t i = 0; i < mass.size(); ++i)
      e += (gd[Eigen::Index(2 * i)] * gd[Eigen::Index(2 * i)] + gd[Eigen::Index(2 * i + 1)] * gd[Eigen::Index(2 * i + 1)]) / mass[i];
    return e;
  };
  const double e0 = bilaplacian_energy(plain.x), e1 = bilaplacian_energy(smooth.x);
  std::cout << "elephant at h " << h << ": bi-Laplacian energy of the displacement " << e0 << " (Dirichlet alone, "
            << r0.flipped_faces << " flipped) -> " << e1 << " (displacement_smoothness 1, " << r1.flipped_faces << " flipped)" << std::endl;
  EXPECT_LT(e1, 0.5 * e0);
}

// parameterization_options_for_quads() and Cross_field_options::cone_merge_length on CGAL's
// mannequin-devil.off: its smooth field has 156 cones (157 with the ear corners of --quads),
// many in +1/-1 pairs a fraction of a grid unit apart at 1000 quads, which the rounding puts on integer points in an order no
// injective map keeps (refused down to h / 4). The options for quads cancel the pairs within
// 1.5 quad sizes (as cone_merge_distance would at the same length relative to the diagonal),
// and the quad mesh comes out, with valence 4 - index at the remaining interior cones.
TEST(QuadPipeline, OptionsForQuadsMergeConesAtTheQuadScale)
{
  Mesh m;
  read_demo("mannequin-devil.off", m);
  SSP::Integer_grid_options go;  // 1000 quads
  double area = 0.;
  for(face_descriptor f : m.faces())
  {
    const halfedge_descriptor h = m.halfedge(f);
    area += std::sqrt(CGAL::squared_area(m.point(m.source(h)), m.point(m.target(h)), m.point(m.target(m.next(h)))));
  }
  const double h = SSP::initial_quad_size(m, go);
  EXPECT_NEAR(h, std::sqrt(area / 1000.), 1e-9 * h);
  SSP::Integer_grid_options sized = go;
  sized.quad_size = 0.7;
  EXPECT_EQ(SSP::initial_quad_size(m, sized), 0.7);
  const SSP::Parameterization_options q = SSP::parameterization_options_for_quads(m, go);
  EXPECT_TRUE(q.boundary_iso_lines);
  EXPECT_EQ(q.max_cone_index, 2);
  EXPECT_DOUBLE_EQ(q.field.cone_merge_length, 1.5 * h);
  EXPECT_DOUBLE_EQ(SSP::parameterization_options_for_quads(m, sized).field.cone_merge_length, 1.05);
  EXPECT_EQ(SSP::parameterization_options_for_quads(m, go, SSP::Parameterization_options(), 0.).field.cone_merge_length, 0.);
  SSP::Parameterization_options merging;
  merging.field.cone_merge_distance = 0.02;
  EXPECT_EQ(SSP::parameterization_options_for_quads(m, go, merging).field.cone_merge_length, 0.);
  EXPECT_EQ(SSP::parameterization_options_for_quads(m, go, merging).field.cone_merge_distance, 0.02);

  // the length against the same distance relative to the bounding box diagonal (field only)
  const CGAL::Bbox_3 box = CGAL::Polygon_mesh_processing::bbox(m);
  const double diagonal = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                                    CGAL::square(box.zmax() - box.zmin()));
  auto field_only = [&](double length, double distance) {
    Mesh copy = m;
    SSP::Parameterization_options o = q;
    o.optimize = false;
    o.feature_iso_lines = false;
    o.boundary_iso_lines = false;
    o.field.cone_merge_length = length;
    o.field.cone_merge_distance = distance;
    UV_map cuv = corner_uv(copy);
    SSP::Parameterization_report r;
    r.code = SSP::parameterize(copy, cuv, o, &r);
    return r;
  };
  const SSP::Parameterization_report by_length = field_only(1.5 * h, 0.), by_distance = field_only(0., 1.5 * h / diagonal),
                                     none = field_only(0., 0.), bad = field_only(-1., 0.);
  ASSERT_EQ(by_length.code, SSP::OK) << by_length.message;
  ASSERT_EQ(by_distance.code, SSP::OK) << by_distance.message;
  ASSERT_EQ(none.code, SSP::OK) << none.message;
  EXPECT_EQ(bad.code, SSP::ERROR_WRONG_PARAMETER);
  std::cout << "mannequin-devil: " << none.field.cones << " cones; pairs within 1.5 h = " << 1.5 * h << " cancelled: "
            << by_length.field.merged_cone_pairs << ", " << by_length.field.cones << " cones" << std::endl;
  EXPECT_GT(none.field.cones, 150u);
  EXPECT_EQ(none.field.merged_cone_pairs, 0u);
  EXPECT_GT(by_length.field.merged_cone_pairs, 20u);
  EXPECT_EQ(by_length.field.merged_cone_pairs, by_distance.field.merged_cone_pairs);
  EXPECT_EQ(by_length.field.cones, by_distance.field.cones);
  EXPECT_LT(by_length.field.cones + 40, none.field.cones);

  // the whole run with the options for quads: a valid quad mesh
  SSP::Parameterization_report pr;
  UV_map uv = corner_uv(m);
  ASSERT_EQ(SSP::parameterize(m, uv, q, &pr), SSP::OK) << pr.message;
  EXPECT_GT(pr.field.merged_cone_pairs, 20u);  // (the ear corners of boundary_iso_lines may move a cone)
  Mesh quads;
  SSP::Quad_extraction_report qe;
  const SSP::Integer_grid_report g = SSP::quad_mesh_from_seamless_map(m, uv, quads, go, &qe);
  std::cout << "quads: " << (g.ok ? "ok" : g.message) << ", " << qe.quads << " quads at h " << g.quad_size << " ("
            << g.attempts << " quantizations), genus " << qe.genus << std::endl;
  ASSERT_TRUE(g.ok) << g.message;
  EXPECT_TRUE(qe.manifold);
  EXPECT_EQ(qe.genus, 0);
  EXPECT_FALSE(qe.closed);
  EXPECT_GT(qe.quads, 900u);
  const auto cone = m.property_map<vertex_descriptor, int>("v:cone_index").first;
  for(std::size_t i = 0; i < qe.vertices; ++i)
  {
    if(qe.input_vertex[i] < 0 || qe.on_boundary[i]) continue;
    EXPECT_EQ(qe.valence[i], 4 - cone[vertex_descriptor(Mesh::size_type(qe.input_vertex[i]))]) << "quad vertex " << i;
  }
  EXPECT_FALSE(g.smoothness_fallback);  // the Dirichlet quadratic did it (at the 2nd grid size)

  // Integer_grid_options::displacement_smoothness and fallback_displacement_smoothness at one
  // grid size alone (no refinement, no untangling), h = 1.4 (measured, design note 51: until
  // then the map's 2nd grid, where the Dirichlet quadratic's rounded map flipped and the one with
  // the bi-Laplacian did not; the merge paths of note 51 changed the map, which now comes out at
  // the 2nd grid with the Dirichlet quadratic, and no grid tried shows that contrast): the
  // Dirichlet quadratic's rounded map flips 15 triangles there, the one with the bi-Laplacian
  // of the displacement (0.1) 8, and the fallback redoes the first with the second's term
  EXPECT_EQ(SSP::Integer_grid_options().fallback_displacement_smoothness, 0.1);
  SSP::Integer_grid_options second = go;
  second.quad_size = 1.4;
  second.max_refinements = 0;
  second.max_untangling_rounds = 0;
  SSP::Integer_grid_options dirichlet = second, smooth = second;
  dirichlet.fallback_displacement_smoothness = 0.;
  smooth.displacement_smoothness = 0.1;
  smooth.fallback_displacement_smoothness = 0.;
  Mesh q1, q2, q3;
  SSP::Quad_extraction_report e3;
  const SSP::Integer_grid_report g1 = SSP::quad_mesh_from_seamless_map(m, uv, q1, dirichlet);
  const SSP::Integer_grid_report g2 = SSP::quad_mesh_from_seamless_map(m, uv, q2, smooth);
  const SSP::Integer_grid_report g3 = SSP::quad_mesh_from_seamless_map(m, uv, q3, second, &e3);
  std::cout << "at h " << second.quad_size << ": Dirichlet " << (g1.ok ? "ok" : g1.message) << "; with the bi-Laplacian "
            << (g2.ok ? "ok" : g2.message) << "; with the fallback " << (g3.ok ? "ok" : g3.message) << std::endl;
  EXPECT_FALSE(g1.ok);
  EXPECT_GT(g1.flipped_faces, 0u);
  EXPECT_FALSE(g1.smoothness_fallback);
  EXPECT_LT(g2.flipped_faces, g1.flipped_faces);  // the term changes the rounded map
  EXPECT_FALSE(g2.smoothness_fallback);
  EXPECT_TRUE(g3.smoothness_fallback);            // tried because the first pass failed
  EXPECT_EQ(g3.flipped_faces, g2.flipped_faces);  // and reports the redo
  EXPECT_EQ(g3.first_pass_attempts, 1);
  EXPECT_EQ(g1.first_pass_attempts, 0);
  EXPECT_NE(g3.message.find("redone with the bi-Laplacian"), std::string::npos) << g3.message;
}

} // namespace

// Consistent rounding in the one-ring of an ordinary vertex, on CGAL's armadillo.off with the
// options for 1000 quads (99 cones): the greedy rounding put two cones two edges apart on one
// grid point, and a cone on the point of the wedge the space pins (the global translation, an
// integer unknown), seen across a seam of a half turn; no injective map has such integers
// (the untangling stopped at 2 flipped faces at every grid size, and the map was refused).
// Now two pinned corners in the ring of a vertex that is no cone are kept apart, as those of a
// face are: at the finest grid the map comes out, and its rounded integers alone (no
// stiffening, untangling or re-optimization) put no two ring neighbours of an ordinary
// vertex on one grid point.
TEST(QuadPipeline, DemoArmadilloRingNeighboursOnDistinctGridPoints)
{
  Mesh m;
  read_demo("armadillo.off", m);
  SSP::Integer_grid_options go;  // 1000 quads
  const SSP::Parameterization_options options = SSP::parameterization_options_for_quads(m, go);
  UV_map uv = corner_uv(m);
  SSP::Parameterization_report pr;
  ASSERT_EQ(SSP::parameterize(m, uv, options, &pr), SSP::OK) << pr.message;
  Mesh quads;
  SSP::Quad_extraction_report q;
  const SSP::Integer_grid_report g = SSP::quad_mesh_from_seamless_map(m, uv, quads, go, &q);
  std::cout << "armadillo: " << pr.field.cones << " cones, h " << g.quad_size << " after " << g.attempts << " quantizations, "
            << q.quads << " quads, genus " << q.genus << std::endl;
  ASSERT_TRUE(g.ok) << g.message;
  EXPECT_TRUE(q.manifold);
  EXPECT_TRUE(q.closed);
  EXPECT_EQ(q.genus, 0);
  const auto cone = m.property_map<vertex_descriptor, int>("v:cone_index").first;
  std::size_t interior_cones = 0;
  for(vertex_descriptor v : m.vertices()) interior_cones += cone[v] != 0;
  EXPECT_EQ(q.irregular_vertices.size(), interior_cones);

  // the rounded integers at that grid size and their rounding moves, no stiffening, untangling
  // or re-optimization (the quantizer itself: compute_integer_grid_map() writes no map that flips)
  SSP::Seamless_space<Mesh> space;
  ASSERT_EQ(space_of_run(m, space), SSP::OK);
  SSP::Integer_grid_options rounded = go;
  rounded.max_stiffening_rounds = 0;
  SSP::internal::Integer_grid_quantizer<Mesh, UV_map> quantizer(m, space, uv, rounded);
  std::string message;
  ASSERT_TRUE(quantizer.read_input(message)) << message;
  const SSP::Integer_grid_report r = quantizer.run(g.quad_size);
  EXPECT_EQ(r.unsatisfiable, 0u);
  EXPECT_GT(r.flipped_faces, 0u);  // what the untangling then removes
  typedef std::complex<double> C;
  const std::vector<C>& x = quantizer.x;
  auto on_grid = [](C p) { return std::abs(p.real() - std::round(p.real())) < 1e-9 && std::abs(p.imag() - std::round(p.imag())) < 1e-9; };
  auto quarter_turns = [](int k) { const C t[4] = {C(1, 0), C(0, 1), C(-1, 0), C(0, -1)}; return t[((k % 4) + 4) % 4]; };
  // a seam through an ordinary vertex: the rotation taking its side-1 wedge to its side-2 wedge
  std::map<std::pair<std::size_t, std::size_t>, int> seam_rotation;
  for(const auto& se : space.seam_edges())
  {
    seam_rotation[{se.p1, se.p2}] = se.rotation;
    seam_rotation[{se.q1, se.q2}] = se.rotation;
  }
  std::size_t checked = 0, across = 0, coincident = 0;
  for(vertex_descriptor v : m.vertices())
  {
    if(m.is_border(v) || cone[v] != 0) continue;
    std::vector<halfedge_descriptor> around;
    std::vector<std::size_t> wedges;
    for(halfedge_descriptor hh : CGAL::halfedges_around_target(m.halfedge(v), m))
    {
      around.push_back(hh);
      if(std::find(wedges.begin(), wedges.end(), space.wedge(hh)) == wedges.end()) wedges.push_back(space.wedge(hh));
    }
    if(wedges.size() > 2) continue;
    // every ring corner in the chart of the side-2 wedge: x -> R^k x + t from side 1, with
    // t = x(w2) - R^k x(w1) at the vertex itself
    std::size_t side2 = wedges[0];
    C rot(1, 0), t(0, 0);
    if(wedges.size() == 2)
    {
      auto it = seam_rotation.find({wedges[0], wedges[1]});
      if(it == seam_rotation.end()) { it = seam_rotation.find({wedges[1], wedges[0]}); std::swap(wedges[0], wedges[1]); }
      ASSERT_TRUE(it != seam_rotation.end()) << "vertex " << std::size_t(v) << ": two wedges, no seam edge between them";
      side2 = wedges[1];
      rot = quarter_turns(it->second);
      t = x[wedges[1]] - rot * x[wedges[0]];
    }
    std::vector<C> ring;
    std::vector<char> carried;
    for(halfedge_descriptor hh : around)
    {
      const C p = x[space.wedge(m.next(hh))];
      const bool other = space.wedge(hh) != side2;
      ring.push_back(other ? rot * p + t : p);
      carried.push_back(other);
    }
    const std::size_t d = ring.size();
    for(std::size_t i = 0; i < d; ++i)
      for(std::size_t j = i + 2; j < d; ++j)
      {
        if(i == 0 && j == d - 1) continue;
        if(!on_grid(ring[i]) || !on_grid(ring[j])) continue;
        ++checked;
        across += carried[i] != carried[j];
        coincident += std::abs(ring[i] - ring[j]) < 1e-9;
      }
  }
  std::cout << "armadillo at h " << g.quad_size << ", the rounded integers: " << r.flipped_faces << " flipped faces, "
            << checked << " pairs of ring neighbours on grid points (" << across << " across a seam), " << coincident
            << " on one point" << std::endl;
  EXPECT_GT(checked, 10u);
  EXPECT_GT(across, 0u);
  EXPECT_EQ(coincident, 0u);
}

// cheese.off (genus 133, nearly every face next to a feature edge) with the options for quads:
// its initial layout wound two vertices a full turn wrong (a -2 cone and an ordinary vertex
// five edges away; 2 quad vertices with a valence other than their cone's) while
// merge_nearby_cones() let two paths cross one edge between fixed faces (78 edges where the
// field was 180 degrees off its matching). With one path per such edge (design note 51) the
// layout keeps every winding; with the default options too. Counted from the corner UVs written
// (Parameterization_report::wound_vertices is checked against such a count on man.off,
// Initial_layout.untangling_mu_keeps_the_windings).
TEST(QuadPipeline, CheeseKeepsItsWindingsWithTheQuadOptions)
{
  Mesh m;
  read_demo("cheese.off", m);
  // the number of interior vertices whose angle sum is not the one of "v:cone_index"
  // (call it after an ASSERT that the pipeline wrote "v:cone_index")
  auto wound = [](const Mesh& mesh, UV_map uv) {
    const auto cones = mesh.property_map<vertex_descriptor, int>("v:cone_index");
    const std::vector<int> index = cone_indices(mesh, uv);
    std::size_t n = 0;
    for(vertex_descriptor v : mesh.vertices())
      if(!mesh.is_border(v) && index[std::size_t(v)] != cones.first[v]) ++n;
    return n;
  };
  SSP::Parameterization_options options = SSP::parameterization_options_for_quads(m, SSP::Integer_grid_options());
  options.optimize = false;  // the Newton phase keeps the windings of its start
  Mesh merged = m;
  const UV_map uv = corner_uv(merged);
  SSP::Parameterization_report report;
  ASSERT_EQ(SSP::parameterize(merged, uv, options, &report), SSP::OK) << report.message;
  EXPECT_GT(report.field.merged_cone_pairs, 100u);
  EXPECT_EQ(report.flipped_faces, 0u);
  EXPECT_EQ(report.wound_vertices, 0u);
  ASSERT_TRUE((merged.property_map<vertex_descriptor, int>("v:cone_index").second));
  EXPECT_EQ(wound(merged, uv), 0u);
  std::printf("cheese.off, options for quads: %zu cones (%zu pairs merged), %zu wound vertices\n", report.field.cones,
              report.field.merged_cone_pairs, report.wound_vertices);
  // the default options
  SSP::Parameterization_options plain;
  plain.optimize = false;
  Mesh all = m;
  const UV_map uv2 = corner_uv(all);
  SSP::Parameterization_report report2;
  ASSERT_EQ(SSP::parameterize(all, uv2, plain, &report2), SSP::OK) << report2.message;
  EXPECT_EQ(report2.wound_vertices, 0u);
  ASSERT_TRUE((all.property_map<vertex_descriptor, int>("v:cone_index").second));
  EXPECT_EQ(wound(all, uv2), 0u);
}
