// Tests added by the work on issue 11 (see the file's owner): a given map as the start.
// A seamless map computed by the pipeline, written as OBJ and read back with its vt, gives back
// its seams, cones and (by projection into the seamless space of those) itself, to round-off;
// maps that are not seamless are refused or give a residual.

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Shear_seamless_parameterization/Cross_field.h>
#include <CGAL/Shear_seamless_parameterization/IO/read_triangle_mesh.h>
#include <CGAL/Shear_seamless_parameterization/IO/write_obj_with_uv.h>
#include <CGAL/Shear_seamless_parameterization/Map_from_corner_uv.h>
#include <CGAL/Shear_seamless_parameterization/Seamless_space.h>
#include <CGAL/Shear_seamless_parameterization/parameterize.h>
#include <CGAL/Shear_seamless_parameterization/Triangle_jacobian.h>

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <utility>

namespace {

namespace SSP = CGAL::Shear_seamless_parameterization;
typedef CGAL::Simple_cartesian<double> Kernel;
typedef CGAL::Surface_mesh<Kernel::Point_3> Mesh;
typedef Mesh::Halfedge_index halfedge_descriptor;
typedef Mesh::Edge_index edge_descriptor;
typedef Mesh::Vertex_index vertex_descriptor;
typedef Mesh::Face_index face_descriptor;

const std::string demo_dir = SSP_DEMO_MESH_DIR;
const std::string shared_dir = SSP_SHARED_MESH_DIR;

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

double seconds_since(std::chrono::steady_clock::time_point t)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

typedef std::set<std::pair<std::size_t, std::size_t>> Edge_set;

// the marked edges as pairs of input vertex numbers
template <class SeamMap>
Edge_set edges_by_input_index(const Mesh& m, SeamMap seam)
{
  const auto idx = m.property_map<vertex_descriptor, std::size_t>("v:input_index").first;
  Edge_set s;
  for(edge_descriptor e : edges(m))
    if(get(seam, e))
    {
      const std::size_t a = get(idx, source(halfedge(e, m), m)), b = get(idx, target(halfedge(e, m), m));
      s.insert(std::make_pair((std::min)(a, b), (std::max)(a, b)));
    }
  return s;
}

template <class ConeMap>
std::map<std::size_t, int> cones_by_input_index(const Mesh& m, ConeMap cone)
{
  const auto idx = m.property_map<vertex_descriptor, std::size_t>("v:input_index").first;
  std::map<std::size_t, int> c;
  for(vertex_descriptor v : vertices(m))
    if(get(cone, v) != 0) c[get(idx, v)] = get(cone, v);
  return c;
}

SSP::Read_options with_uv()
{
  SSP::Read_options o;
  o.read_texture_coordinates = true;
  return o;
}

// A map read back from an OBJ, with everything derived from it.
struct Given_map
{
  Mesh m;
  SSP::Read_report read;
  Mesh::Property_map<halfedge_descriptor, Kernel::Point_2> uv;
  Mesh::Property_map<edge_descriptor, bool> seam;
  Mesh::Property_map<face_descriptor, double> angle;
  Mesh::Property_map<edge_descriptor, int> matching;
  Mesh::Property_map<vertex_descriptor, int> cone;
  SSP::Map_field_report field;
  SSP::Map_projection_report projection;
  SSP::Seamless_space<Mesh> space;
  Eigen::VectorXd y;
  std::size_t seams = 0;

  SSP::Error_code read_file(const std::string& obj, std::string* msg)
  {
    const SSP::Error_code code = SSP::read_triangle_mesh(obj, m, with_uv(), &read, msg);
    if(code != SSP::OK) return code;
    uv = m.property_map<halfedge_descriptor, Kernel::Point_2>("h:input_uv").first;
    seam = m.add_property_map<edge_descriptor, bool>("e:given_seam", false).first;
    angle = m.add_property_map<face_descriptor, double>("f:given_angle", 0.).first;
    matching = m.add_property_map<edge_descriptor, int>("e:given_matching", 0).first;
    cone = m.add_property_map<vertex_descriptor, int>("v:given_cone", 0).first;
    return code;
  }
  // seams, field, space, projection; stops at the first error
  SSP::Error_code derive(std::string* msg, double tolerance = 1e-6)
  {
    SSP::Error_code code = SSP::OK;
    seams = SSP::seams_from_corner_uv(m, uv, seam, 1e-9, &code, msg);
    if(code != SSP::OK) return code;
    code = SSP::field_from_corner_uv(m, uv, seam, angle, matching, cone, tolerance, &field, msg);
    if(code != SSP::OK) return code;
    code = space.build(m, seam, angle, matching);
    if(code != SSP::OK) { *msg = space.message(); return code; }
    return SSP::project_to_seamless_space(space, m, uv, y, &projection, msg);
  }
};

// Computes a seamless map of `file` with parameterize(), writes it as OBJ, reads it back with its
// vt and checks that seams, cones and the map itself come back.
void round_trip(const std::string& file, const SSP::Parameterization_options& options, const std::string& tag)
{
  Mesh m;
  SSP::Read_report report;
  std::string msg;
  ASSERT_EQ(SSP::read_triangle_mesh(file, m, SSP::Read_options(), &report, &msg), SSP::OK) << file << ": " << msg;
  auto uv = m.add_property_map<halfedge_descriptor, Kernel::Point_2>("h:uv").first;
  auto t = std::chrono::steady_clock::now();
  SSP::Parameterization_report r;
  ASSERT_EQ(SSP::parameterize(m, uv, options, &r), SSP::OK) << file << ": " << r.message;
  const double t_param = seconds_since(t);
  const auto seam = m.property_map<edge_descriptor, bool>("e:on_seam");
  const auto cone = m.property_map<vertex_descriptor, int>("v:cone_index");
  ASSERT_TRUE(seam.second && cone.second);
  const std::string obj = ::testing::TempDir() + "/given_" + tag + ".obj";
  auto corner = [&](halfedge_descriptor h) { return get(uv, h); };
  ASSERT_EQ(SSP::write_obj_with_uv(obj, m, m.points(), corner, seam.first, &report, &msg), SSP::OK) << msg;

  t = std::chrono::steady_clock::now();
  Given_map g;
  ASSERT_EQ(g.read_file(obj, &msg), SSP::OK) << msg;
  ASSERT_TRUE(g.read.has_corner_uv) << msg;
  EXPECT_EQ(num_faces(g.m), num_faces(m));
  ASSERT_EQ(g.derive(&msg), SSP::OK) << tag << ": " << msg;
  const double t_derive = seconds_since(t);

  // the seams and cones of the run
  const Edge_set written = edges_by_input_index(m, seam.first), derived = edges_by_input_index(g.m, g.seam);
  EXPECT_EQ(derived.size(), written.size()) << tag;
  EXPECT_TRUE(derived == written) << tag << ": " << derived.size() << " derived seam edges, " << written.size() << " written";
  EXPECT_EQ(g.seams, derived.size());
  const auto run_cones = cones_by_input_index(m, cone.first), map_cones = cones_by_input_index(g.m, g.cone);
  EXPECT_TRUE(run_cones == map_cones) << tag << ": " << map_cones.size() << " cones of the map, " << run_cones.size()
                                      << " of the run";
  EXPECT_EQ(g.field.cones, r.field.cones) << tag;
  EXPECT_LT(g.field.max_index_residual, 1e-6) << tag;
  EXPECT_LT(g.field.max_transition_misfit, 1e-9) << tag;
  // compute_matchings_and_cones() on the map's angles gives the same matchings and cones,
  // except where the map's rotation jumps by more than 45 degrees between two faces (strongly
  // distorted faces: counted)
  {
    auto m2 = g.m.add_property_map<edge_descriptor, int>("e:recomputed_matching", 0).first;
    auto c2 = g.m.add_property_map<vertex_descriptor, int>("v:recomputed_cone", 0).first;
    ASSERT_EQ(SSP::compute_matchings_and_cones(g.m, g.angle, m2, c2, nullptr, false), SSP::OK);
    std::size_t differ = 0;
    for(edge_descriptor e : edges(g.m)) differ += std::size_t(get(m2, e) != get(g.matching, e));
    EXPECT_EQ(differ, g.field.edges_rounding_differently) << tag;
    if(differ == 0) EXPECT_TRUE(cones_by_input_index(g.m, c2) == map_cones) << tag;
  }
  // the combed frames of the space are the rotations of the map's Jacobians
  {
    double worst = 0.;
    std::size_t i = 0;
    for(face_descriptor f : g.space.faces_in_order())
    {
      const auto h = halfedge(f, g.m);
      const SSP::Triangle_jacobian tj(g.m.point(source(h, g.m)), g.m.point(target(h, g.m)), g.m.point(target(next(h, g.m), g.m)));
      const Kernel::Point_2 a = get(g.uv, prev(h, g.m)), b = get(g.uv, h), c = get(g.uv, next(h, g.m));
      const Eigen::Matrix2d J = tj.jacobian(a.x(), a.y(), b.x(), b.y(), c.x(), c.y());
      const double theta = std::atan2(J(1, 0) - J(0, 1), J(0, 0) + J(1, 1));
      Eigen::Matrix2d R;
      R << std::cos(theta), -std::sin(theta), std::sin(theta), std::cos(theta);
      worst = (std::max)(worst, (R - g.space.frame(i)).norm());
      EXPECT_EQ(g.space.comb(i), 0);
      ++i;
    }
    EXPECT_LT(worst, 1e-9) << tag;
  }
  // the map itself, to round-off
  EXPECT_EQ(g.projection.averaged_wedges, 0u) << tag;
  EXPECT_LT(g.projection.residual, 1e-9) << tag;
  EXPECT_LT(g.projection.max_wedge_residual, 1e-9) << tag;
  EXPECT_LT(g.space.seam_residual(g.space.T() * g.y), 1e-12) << tag;
  // the chain in one call
  {
    Mesh::Property_map<edge_descriptor, bool> s2 = g.m.add_property_map<edge_descriptor, bool>("e:s2", false).first;
    auto a2 = g.m.add_property_map<face_descriptor, double>("f:a2", 0.).first;
    auto m2 = g.m.add_property_map<edge_descriptor, int>("e:m2", 0).first;
    auto c2 = g.m.add_property_map<vertex_descriptor, int>("v:c2", 0).first;
    SSP::Seamless_space<Mesh> space;
    Eigen::VectorXd y;
    SSP::Map_start_report sr;
    EXPECT_EQ(SSP::seamless_space_from_corner_uv(g.m, g.uv, s2, a2, m2, c2, space, y, &sr, &msg), SSP::OK) << msg;
    EXPECT_EQ(sr.seam_edges, g.seams);
    EXPECT_EQ(space.free_count(), g.space.free_count());
  }
  std::printf("[given map] %s: %zu faces, %zu seam edges, %zu cones, %zu edges with angle jumps > 45 deg (max %.2f), "
              "%zu wedges -> %zu free; residual %.2e, max wedge "
              "%.2e; parameterize %.2f s, read+derive+build+project %.3f s (projection %.3f s)\n",
              tag.c_str(), std::size_t(num_faces(g.m)), g.seams, g.field.cones, g.field.edges_rounding_differently,
              g.field.max_angle_residual, g.space.wedge_count(),
              g.space.free_count(), g.projection.residual, g.projection.max_wedge_residual, t_param, t_derive,
              g.projection.seconds);
}

SSP::Parameterization_options quick()
{
  SSP::Parameterization_options o;
  o.newton.max_iterations = 20;
  return o;
}

} // namespace

TEST(Given_map, round_trip_genus_2)
{
  round_trip(demo_dir + "/eight.off", quick(), "eight");
}

TEST(Given_map, round_trip_genus_3)
{
  round_trip(demo_dir + "/elephant.off", quick(), "elephant");
}

TEST(Given_map, round_trip_disk)
{
  round_trip(demo_dir + "/mushroom.off", quick(), "mushroom");
}

TEST(Given_map, shared_round_trip_open_and_closed)
{
  if(!std::ifstream(shared_dir + "/README.md").good()) GTEST_SKIP() << "shared meshes not found at " << shared_dir;
  // no OBJ there has vt: the maps are made by the pipeline
  round_trip(shared_dir + "/hand_lowres.obj", quick(), "hand_lowres");
  round_trip(shared_dir + "/spot_low_resolution.obj", quick(), "spot");
}

// A seamless map moved on one side of a seam is no longer seamless: refused with the edge and
// the misfit named, or (with a loose tolerance) projected with a residual of the size of the move.
TEST(Given_map, map_that_is_not_seamless)
{
  Mesh m;
  SSP::Read_report report;
  std::string msg;
  ASSERT_EQ(SSP::read_triangle_mesh(demo_dir + "/eight.off", m, SSP::Read_options(), &report, &msg), SSP::OK) << msg;
  auto uv = m.add_property_map<halfedge_descriptor, Kernel::Point_2>("h:uv").first;
  SSP::Parameterization_report r;
  ASSERT_EQ(SSP::parameterize(m, uv, quick(), &r), SSP::OK) << r.message;
  const auto seam = m.property_map<edge_descriptor, bool>("e:on_seam").first;
  const std::string obj = ::testing::TempDir() + "/given_eight_moved.obj";
  auto corner = [&](halfedge_descriptor h) { return get(uv, h); };
  ASSERT_EQ(SSP::write_obj_with_uv(obj, m, m.points(), corner, seam, &report, &msg), SSP::OK) << msg;
  Given_map g;
  ASSERT_EQ(g.read_file(obj, &msg), SSP::OK) << msg;
  ASSERT_EQ(g.derive(&msg), SSP::OK) << msg;
  // move every corner of one wedge on the seam (the seams stay the same)
  halfedge_descriptor moved;
  for(halfedge_descriptor h : halfedges(g.m))
    if(!is_border(h, g.m) && get(g.seam, edge(next(h, g.m), g.m)) && get(g.cone, target(h, g.m)) == 0)
    {
      moved = h;
      break;
    }
  ASSERT_TRUE(moved != Mesh::null_halfedge());
  double extent = 0.;
  {
    double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
    for(halfedge_descriptor h : halfedges(g.m))
      if(!is_border(h, g.m))
      {
        const auto p = get(g.uv, h);
        x0 = (std::min)(x0, p.x()); x1 = (std::max)(x1, p.x()); y0 = (std::min)(y0, p.y()); y1 = (std::max)(y1, p.y());
      }
    extent = std::hypot(x1 - x0, y1 - y0);
  }
  const std::size_t w = g.space.wedge(moved);
  const double delta = 1e-3 * extent;
  std::size_t corners = 0;
  for(halfedge_descriptor h : halfedges(g.m))
    if(!is_border(h, g.m) && g.space.wedge(h) == w)
    {
      const auto p = get(g.uv, h);
      put(g.uv, h, Kernel::Point_2(p.x() + delta, p.y()));
      ++corners;
    }
  EXPECT_GT(corners, 0u);
  auto s2 = g.m.add_property_map<edge_descriptor, bool>("e:s2", false).first;
  EXPECT_EQ(SSP::seams_from_corner_uv(g.m, g.uv, s2), g.seams);
  auto a2 = g.m.add_property_map<face_descriptor, double>("f:a2", 0.).first;
  auto m2 = g.m.add_property_map<edge_descriptor, int>("e:m2", 0).first;
  auto c2 = g.m.add_property_map<vertex_descriptor, int>("v:c2", 0).first;
  SSP::Map_field_report fr;
  EXPECT_EQ(SSP::field_from_corner_uv(g.m, g.uv, s2, a2, m2, c2, 1e-6, &fr, &msg), SSP::ERROR_INVALID_START_MAP);
  EXPECT_TRUE(contains(msg, "is a seam whose two sides are not related by a rotation")) << msg;
  EXPECT_TRUE(contains(msg, "the edge between vertices")) << msg;
  // the one-call chain says the same
  {
    SSP::Seamless_space<Mesh> space;
    Eigen::VectorXd y;
    EXPECT_EQ(SSP::seamless_space_from_corner_uv(g.m, g.uv, s2, a2, m2, c2, space, y, nullptr, &msg),
              SSP::ERROR_INVALID_START_MAP);
  }
  // a loose tolerance: the field is found, the projection leaves a residual of the move's size
  ASSERT_EQ(SSP::field_from_corner_uv(g.m, g.uv, s2, a2, m2, c2, 0.1, &fr, &msg), SSP::OK) << msg;
  EXPECT_GT(fr.max_transition_misfit, 1e-4);
  SSP::Seamless_space<Mesh> space;
  ASSERT_EQ(space.build(g.m, s2, a2, m2), SSP::OK) << space.message();
  Eigen::VectorXd y;
  SSP::Map_projection_report pr;
  ASSERT_EQ(SSP::project_to_seamless_space(space, g.m, g.uv, y, &pr, &msg), SSP::OK) << msg;
  EXPECT_GT(pr.max_wedge_residual, 1e-5);
  EXPECT_LT(pr.max_wedge_residual, 2e-3);
  EXPECT_GT(pr.residual, 1e-7);
  // one corner alone moved: a corner of a wedge that disagrees with the others is averaged
  put(g.uv, moved, Kernel::Point_2(get(g.uv, moved).x() + delta, get(g.uv, moved).y()));
  ASSERT_EQ(SSP::project_to_seamless_space(space, g.m, g.uv, y, &pr, &msg), SSP::OK) << msg;
  EXPECT_GE(pr.averaged_wedges, 1u);
  EXPECT_GT(pr.max_corner_spread, 1e-5);
  // and the derived seams now run around it (its corners disagree across non-seam edges)
  EXPECT_GT(SSP::seams_from_corner_uv(g.m, g.uv, s2), g.seams);
  // non-finite UVs
  put(g.uv, moved, Kernel::Point_2(std::nan(""), 0.));
  SSP::Error_code code = SSP::OK;
  EXPECT_EQ(SSP::seams_from_corner_uv(g.m, g.uv, s2, 1e-9, &code, &msg), 0u);
  EXPECT_EQ(code, SSP::ERROR_INVALID_START_MAP);
  EXPECT_TRUE(contains(msg, "not a finite number")) << msg;
  EXPECT_EQ(SSP::field_from_corner_uv(g.m, g.uv, g.seam, a2, m2, c2, 1e-6, &fr, &msg), SSP::ERROR_INVALID_START_MAP);
  EXPECT_EQ(SSP::project_to_seamless_space(space, g.m, g.uv, y, &pr, &msg), SSP::ERROR_INVALID_START_MAP);
}

// A map with one vt per vertex (no seams) of a disk: an affine map of a planar grid; and a
// closed mesh without seams, which no seamless space has.
TEST(Given_map, per_vertex_map_of_a_disk_and_closed_mesh_without_seams)
{
  std::ostringstream o;
  o << std::setprecision(17);
  const int n = 12;
  for(int j = 0; j <= n; ++j)
    for(int i = 0; i <= n; ++i) o << "v " << i << " " << j + 0.1 * std::sin(double(i)) << " " << 0.05 * i * j << "\n";
  for(int j = 0; j <= n; ++j)
    for(int i = 0; i <= n; ++i)  // rotated, sheared, scaled, translated
      o << "vt " << 0.3 * i - 0.2 * j + 5 << " " << 0.25 * i + 0.35 * j - 3 << "\n";
  auto vid = [&](int i, int j) { return j * (n + 1) + i + 1; };
  for(int j = 0; j < n; ++j)
    for(int i = 0; i < n; ++i)
      o << "f " << vid(i, j) << "/" << vid(i, j) << " " << vid(i + 1, j) << "/" << vid(i + 1, j) << " "
        << vid(i + 1, j + 1) << "/" << vid(i + 1, j + 1) << " " << vid(i, j + 1) << "/" << vid(i, j + 1) << "\n";
  const std::string obj = ::testing::TempDir() + "/given_grid.obj";
  std::ofstream(obj) << o.str();
  Given_map g;
  std::string msg;
  ASSERT_EQ(g.read_file(obj, &msg), SSP::OK) << msg;
  EXPECT_EQ(g.read.distinct_texture_coordinates, std::size_t((n + 1) * (n + 1)));
  ASSERT_EQ(g.derive(&msg), SSP::OK) << msg;
  EXPECT_EQ(g.seams, 0u);
  EXPECT_EQ(g.field.cones, 4u);  // the corners of the square: boundary index 1
  EXPECT_EQ(g.field.index_sum, 4);
  EXPECT_EQ(g.space.wedge_count(), num_vertices(g.m));
  EXPECT_LT(g.projection.residual, 1e-12);
  EXPECT_LT(g.projection.max_wedge_residual, 1e-12);
  EXPECT_GT(std::abs(g.projection.translation_u) + std::abs(g.projection.translation_v), 1.);  // the pinned wedge

  // a tetrahedron with a UV per vertex: no seam, so no disk
  const std::string tet = ::testing::TempDir() + "/given_tet.obj";
  std::ofstream(tet) << "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nvt 0 0\nvt 1 0\nvt 0 1\nvt 0.3 0.3\n"
                        "f 1/1 3/3 2/2\nf 1/1 2/2 4/4\nf 1/1 4/4 3/3\nf 2/2 3/3 4/4\n";
  Given_map t;
  ASSERT_EQ(t.read_file(tet, &msg), SSP::OK) << msg;
  SSP::Seamless_space<Mesh> space;
  Eigen::VectorXd y;
  EXPECT_EQ(SSP::seamless_space_from_corner_uv(t.m, t.uv, t.seam, t.angle, t.matching, t.cone, space, y, nullptr, &msg),
            SSP::ERROR_NOT_A_TOPOLOGICAL_DISK);
  EXPECT_TRUE(contains(msg, "do not give a seamless space")) << msg;
}
