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

#include <array>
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
#include <vector>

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

// ---- issue 13, part 2: reducing the shear of a given map ----------------------------------

namespace {

struct Reduced
{
  SSP::Parameterization_report report;
  SSP::Distortion_report before;
  Edge_set seams;
  std::map<std::size_t, int> cones;
  std::size_t welded = 0;
};

// reads `obj` with its vt (welding vertices at the same position if `weld`), and reduces the
// shear of its map: E_frame + 10 E_shear from the map itself
Reduced reduce(const std::string& obj, bool weld, SSP::Regularizer reg = SSP::Regularizer::Frame_alignment)
{
  Reduced out;
  Mesh m;
  SSP::Read_options ro = with_uv();
  ro.weld_vertices = weld;
  SSP::Read_report read;
  std::string msg;
  EXPECT_EQ(SSP::read_triangle_mesh(obj, m, ro, &read, &msg), SSP::OK) << msg;
  out.welded = read.welded_vertices;
  const auto given = m.property_map<halfedge_descriptor, Kernel::Point_2>("h:input_uv");
  EXPECT_TRUE(given.second) << msg;
  if(!given.second) return out;
  out.before = SSP::measure_corner_uv_distortion(m, given.first);
  auto uv = m.add_property_map<halfedge_descriptor, Kernel::Point_2>("h:uv").first;
  SSP::Parameterization_options o;
  o.regularizer = reg;
  SSP::parameterize(m, uv, SSP::Stage_maps<>().start_uv_map(given.first), o, &out.report);
  const auto seam = m.property_map<edge_descriptor, bool>("e:on_seam");
  const auto cone = m.property_map<vertex_descriptor, int>("v:cone_index");
  if(seam.second) out.seams = edges_by_input_index(m, seam.first);
  if(cone.second) out.cones = cones_by_input_index(m, cone.first);
  return out;
}

// `file` parameterized with iso alone (shear weight 0), written as OBJ with per-corner vt
struct Iso_map
{
  std::string obj;
  SSP::Parameterization_report report;
  Edge_set seams;
  std::map<std::size_t, int> cones;
  Mesh m;
  Mesh::Property_map<halfedge_descriptor, Kernel::Point_2> uv;
};

void make_iso_map(const std::string& file, const std::string& tag, Iso_map& out)
{
  SSP::Read_report report;
  std::string msg;
  ASSERT_EQ(SSP::read_triangle_mesh(file, out.m, SSP::Read_options(), &report, &msg), SSP::OK) << msg;
  out.uv = out.m.add_property_map<halfedge_descriptor, Kernel::Point_2>("h:uv").first;
  SSP::Parameterization_options o;
  o.shear_weight = 0.;
  ASSERT_EQ(SSP::parameterize(out.m, out.uv, o, &out.report), SSP::OK) << out.report.message;
  const auto seam = out.m.property_map<edge_descriptor, bool>("e:on_seam").first;
  out.seams = edges_by_input_index(out.m, seam);
  out.cones = cones_by_input_index(out.m, out.m.property_map<vertex_descriptor, int>("v:cone_index").first);
  out.obj = ::testing::TempDir() + "/reduce_" + tag + ".obj";
  auto corner = [&](halfedge_descriptor h) { return get(out.uv, h); };
  ASSERT_EQ(SSP::write_obj_with_uv(out.obj, out.m, out.m.points(), corner, seam, &report, &msg), SSP::OK) << msg;
}

// the same map in the layout "one vt per v, vertices duplicated along the seams": every
// (vertex, UV) pair is a vertex of its own; the first copy of each vertex comes in the mesh's
// order, the other copies after them; `transform` is applied to the UVs
template <class Transform>
void write_duplicated_layout(const Iso_map& g, const std::string& obj, Transform transform)
{
  std::ostringstream o;
  o << std::setprecision(17);
  std::map<std::pair<std::size_t, std::pair<double, double>>, std::size_t> id;
  std::vector<std::pair<std::size_t, Kernel::Point_2>> copies;  // vertex, uv
  std::vector<char> first_seen(num_vertices(g.m), 0);
  std::vector<std::size_t> first_copy(num_vertices(g.m), 0);
  // the first copy of every vertex: the UV of one of its corners
  for(vertex_descriptor v : vertices(g.m))
  {
    const halfedge_descriptor h = halfedge(v, g.m);  // a halfedge into v
    const halfedge_descriptor c = is_border(h, g.m) ? opposite(next(h, g.m), g.m) : h;
    const Kernel::Point_2 p = get(g.uv, c);
    id[std::make_pair(std::size_t(v), std::make_pair(p.x(), p.y()))] = copies.size();
    copies.push_back(std::make_pair(std::size_t(v), p));
  }
  std::vector<std::array<std::size_t, 3>> tris;
  for(face_descriptor f : faces(g.m))
  {
    std::array<std::size_t, 3> t;
    int k = 0;
    for(halfedge_descriptor h : CGAL::halfedges_around_face(halfedge(f, g.m), g.m))
    {
      const Kernel::Point_2 p = get(g.uv, h);
      const auto key = std::make_pair(std::size_t(target(h, g.m)), std::make_pair(p.x(), p.y()));
      auto it = id.find(key);
      if(it == id.end())
      {
        it = id.emplace(key, copies.size()).first;
        copies.push_back(std::make_pair(std::size_t(target(h, g.m)), p));
      }
      t[k++] = it->second + 1;
    }
    tris.push_back(t);
  }
  for(const auto& c : copies)
  {
    const auto& p = g.m.point(vertex_descriptor(Mesh::size_type(c.first)));
    o << "v " << p.x() << " " << p.y() << " " << p.z() << "\n";
  }
  for(const auto& c : copies)
  {
    const Kernel::Point_2 q = transform(c.second);
    o << "vt " << q.x() << " " << q.y() << "\n";
  }
  for(const auto& t : tris) o << "f " << t[0] << "/" << t[0] << " " << t[1] << "/" << t[1] << " " << t[2] << "/" << t[2] << "\n";
  std::ofstream(obj) << o.str();
}

} // namespace

// A map made by the package without the shear term, reduced from its OBJ: theta at least 2x
// lower with the same seams and cones, flip-free; the "before" measures are the map's own. The
// duplicated-vertex layout of the same map gives the same result, and so does a copy rotated
// by a quarter turn, translated and scaled (in UV).
TEST(Given_map, shear_of_a_given_map_is_reduced_in_both_layouts_and_when_moved_scaled_or_quarter_turned)
{
  const auto t0 = std::chrono::steady_clock::now();
  Iso_map g;
  make_iso_map(demo_dir + "/elephant.off", "elephant", g);
  ASSERT_FALSE(g.obj.empty());
  // the measure of a map equals the pipeline's (the result is area-normalized)
  {
    double scale = 0.;
    const SSP::Distortion_report d = SSP::measure_corner_uv_distortion(g.m, g.uv, &scale);
    EXPECT_NEAR(scale, 1., 1e-9);
    EXPECT_NEAR(d.theta_stats.mean, g.report.distortion.theta_stats.mean, 1e-9);
    EXPECT_NEAR(d.tau_stats.mean, g.report.distortion.tau_stats.mean, 1e-9);
    EXPECT_EQ(d.flipped_faces, 0u);
  }
  const Reduced a = reduce(g.obj, false);
  ASSERT_EQ(a.report.code, SSP::OK) << a.report.message;
  EXPECT_NEAR(a.before.theta_stats.mean, g.report.distortion.theta_stats.mean, 1e-6);
  EXPECT_LE(a.report.distortion.theta_stats.mean, 0.5 * a.before.theta_stats.mean);
  EXPECT_EQ(a.report.flipped_faces, 0u);
  EXPECT_TRUE(a.seams == g.seams) << a.seams.size() << " seam edges, " << g.seams.size() << " given";
  EXPECT_TRUE(a.cones == g.cones) << a.cones.size() << " cones, " << g.cones.size() << " given";
  EXPECT_LT(a.report.start_map.residual, 1e-9);
  EXPECT_LT(a.before.xi_stats.mean, 1.);
  std::printf("[reduce] elephant: given (iso, lambda 0) theta %.3f tau %.4f k %.4f xi %.4f -> frame+shear theta %.3f tau %.4f "
              "k %.4f xi %.4f, %d iterations\n", a.before.theta_stats.mean, a.before.tau_stats.mean, a.before.k_stats.mean,
              a.before.xi_stats.mean, a.report.distortion.theta_stats.mean, a.report.distortion.tau_stats.mean,
              a.report.distortion.k_stats.mean, a.report.distortion.xi_stats.mean, a.report.newton.iterations);

  // the duplicated-vertex layout: welded back into the same mesh, the same result
  const std::string dup = ::testing::TempDir() + "/reduce_elephant_duplicated.obj";
  write_duplicated_layout(g, dup, [](const Kernel::Point_2& p) { return p; });
  {
    // without welding the file is cut open along the seams (no seam is left inside)
    Mesh open;
    SSP::Read_report read;
    std::string msg;
    ASSERT_EQ(SSP::read_triangle_mesh(dup, open, with_uv(), &read, &msg), SSP::OK) << msg;
    EXPECT_GT(num_vertices(open), num_vertices(g.m));
    EXPECT_EQ(read.welded_vertices, 0u);
  }
  const Reduced b = reduce(dup, true);
  ASSERT_EQ(b.report.code, SSP::OK) << b.report.message;
  EXPECT_GT(b.welded, 0u);
  EXPECT_EQ(b.report.topology.vertices, num_vertices(g.m));
  EXPECT_EQ(b.report.cut.seam_edges, a.report.cut.seam_edges);
  EXPECT_EQ(b.report.field.cones, a.report.field.cones);
  EXPECT_NEAR(b.report.distortion.theta_stats.mean, a.report.distortion.theta_stats.mean,
              1e-6 * a.report.distortion.theta_stats.mean);
  EXPECT_TRUE(b.cones.size() == a.cones.size());
  EXPECT_NEAR(b.before.theta_stats.mean, a.before.theta_stats.mean, 1e-9);

  // rotated by 90 degrees, translated and scaled in UV: the same result. (A rotation by another
  // angle is another map: its iso-lines make other angles, theta changes and tau does not; the
  // paper's inset of Sec. 1 shows such a rotation by 20 degrees.)
  {
    const double c = std::cos(M_PI / 6.), s = std::sin(M_PI / 6.);
    auto turned = g.m.add_property_map<halfedge_descriptor, Kernel::Point_2>("h:turned").first;
    for(halfedge_descriptor h : halfedges(g.m))
      if(!is_border(h, g.m))
        put(turned, h, Kernel::Point_2(c * get(g.uv, h).x() - s * get(g.uv, h).y(), s * get(g.uv, h).x() + c * get(g.uv, h).y()));
    const SSP::Distortion_report d = SSP::measure_corner_uv_distortion(g.m, turned);
    EXPECT_GT(std::abs(d.theta_stats.mean - a.before.theta_stats.mean), 0.1);
    EXPECT_NEAR(d.tau_stats.mean, a.before.tau_stats.mean, 1e-9);
    EXPECT_NEAR(d.xi_stats.mean, a.before.xi_stats.mean, 1e-9);
  }
  const std::string moved = ::testing::TempDir() + "/reduce_elephant_moved.obj";
  write_duplicated_layout(g, moved, [&](const Kernel::Point_2& p) {
    return Kernel::Point_2(-0.01 * p.y() + 5., 0.01 * p.x() - 3.);
  });
  const Reduced r = reduce(moved, true);
  ASSERT_EQ(r.report.code, SSP::OK) << r.report.message;
  EXPECT_NEAR(r.before.theta_stats.mean, a.before.theta_stats.mean, 1e-6);
  EXPECT_NEAR(r.before.tau_stats.mean, a.before.tau_stats.mean, 1e-6);
  EXPECT_NEAR(r.report.distortion.theta_stats.mean, a.report.distortion.theta_stats.mean,
              1e-5 * a.report.distortion.theta_stats.mean);
  EXPECT_NEAR(r.report.distortion.tau_stats.mean, a.report.distortion.tau_stats.mean, 1e-5);
  EXPECT_EQ(r.report.field.cones, a.report.field.cones);
  EXPECT_EQ(r.report.flipped_faces, 0u);
  std::printf("[reduce] moved copy: theta %.6f (per-corner layout %.6f), %.2f s in all\n", r.report.distortion.theta_stats.mean,
              a.report.distortion.theta_stats.mean, seconds_since(t0));
}

// Read_options::weld_vertices: vertices at the same position (to the relative tolerance) are
// welded, the corner UVs stay per corner; 0 welds identical coordinates only; off, nothing.
TEST(Given_map, vertices_at_the_same_position_are_welded_with_their_uvs_kept)
{
  // two triangles of a square, cut apart along the diagonal (4 + 2 vertices), the copies of
  // the diagonal's ends moved by 1e-12
  const std::string obj = ::testing::TempDir() + "/weld_square.obj";
  std::ofstream(obj) << "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 1.000000000001 1 0\nv 0 0 1e-12\n"
                        "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvt 2 2\nvt 3 3\n"
                        "f 1/1 2/2 3/3\nf 6/6 5/5 4/4\nl 1 3\n";
  for(double tolerance : {1e-9, 0.})
  {
    Mesh m;
    SSP::Read_options ro = with_uv();
    ro.weld_vertices = true;
    ro.weld_tolerance = tolerance;
    SSP::Read_report read;
    std::string msg;
    ASSERT_EQ(SSP::read_triangle_mesh(obj, m, ro, &read, &msg), SSP::OK) << msg;
    if(tolerance > 0.)
    {
      EXPECT_EQ(read.welded_vertices, 2u);
      EXPECT_EQ(num_vertices(m), 4u);
      EXPECT_EQ(read.components, 1u);
      EXPECT_EQ(read.vertices_not_in_mesh.size(), 2u);  // they keep their numbers in the OBJ output
      EXPECT_EQ(read.feature_edges, 1u);                // the polyline along the diagonal
      bool noted = false;
      for(const std::string& n : read.notes) noted = noted || contains(n, "welded");
      EXPECT_TRUE(noted) << msg;
      // the corners keep their own UVs: the diagonal is a seam of the map
      const auto uv = m.property_map<halfedge_descriptor, Kernel::Point_2>("h:input_uv").first;
      auto seam = m.add_property_map<edge_descriptor, bool>("e:s", false).first;
      EXPECT_EQ(SSP::seams_from_corner_uv(m, uv, seam), 1u);
      std::set<std::pair<double, double>> seen;
      for(halfedge_descriptor h : halfedges(m))
        if(!is_border(h, m)) seen.insert(std::make_pair(get(uv, h).x(), get(uv, h).y()));
      EXPECT_EQ(seen.size(), 6u);
    }
    else
    {
      EXPECT_EQ(read.welded_vertices, 0u);
      EXPECT_EQ(num_vertices(m), 6u);
      EXPECT_EQ(read.components, 2u);
    }
  }
  Mesh m;
  SSP::Read_report read;
  std::string msg;
  ASSERT_EQ(SSP::read_triangle_mesh(obj, m, with_uv(), &read, &msg), SSP::OK) << msg;
  EXPECT_EQ(num_vertices(m), 6u);
}

// merge_nearby_cones() on horse.ply, whose vertex 14451 (an angle defect near 2 pi) has real
// index -4 in the smooth field where compute_matchings_and_cones() gives 0: the merge's check
// compared the result's real indices with the cone indices and refused every merge on the mesh
// ("the merge of nearby cones failed", so ssp_parameterize --quads, which merges pairs within
// 1.5 quad sizes, refused horse); it now checks that each real index changes by the quarter
// turns moved to the vertex.
TEST(Given_map, shared_merge_on_horse_with_a_vertex_of_real_index_minus_four)
{
  if(!std::ifstream(shared_dir + "/README.md").good()) GTEST_SKIP() << "shared meshes not found at " << shared_dir;
  Mesh m;
  SSP::Read_report report;
  std::string msg;
  ASSERT_EQ(SSP::read_triangle_mesh(shared_dir + "/horse.ply", m, SSP::Read_options(), &report, &msg), SSP::OK) << msg;
  auto uv = m.add_property_map<halfedge_descriptor, Kernel::Point_2>("h:uv").first;
  SSP::Parameterization_options o;
  o.field.cone_merge_distance = 0.01;
  o.optimize = false;
  SSP::Parameterization_report r;
  ASSERT_EQ(SSP::parameterize(m, uv, o, &r), SSP::OK) << r.message;
  std::printf("[merge] horse: %zu pairs merged, %zu cones, %zu flipped\n", r.field.merged_cone_pairs, r.field.cones, r.flipped_faces);
  EXPECT_GT(r.field.merged_cone_pairs, 0u);
  EXPECT_EQ(r.flipped_faces, 0u);
  std::size_t cones = 0;
  const auto cone = m.property_map<vertex_descriptor, int>("v:cone_index").first;
  for(vertex_descriptor v : vertices(m)) cones += get(cone, v) != 0;
  EXPECT_EQ(cones, r.field.cones);
}

// Cross_field_options::cone_merge_distance in the pipeline: a curvature-aligned field with
// nearby cones merged has fewer cones, the layout is flip-free on it.
TEST(Given_map, pipeline_merges_nearby_cones_of_a_curvature_field)
{
  SSP::Parameterization_report r[2];
  for(int merge = 0; merge < 2; ++merge)
  {
    Mesh m;
    SSP::Read_report report;
    std::string msg;
    ASSERT_EQ(SSP::read_triangle_mesh(demo_dir + "/elephant.off", m, SSP::Read_options(), &report, &msg), SSP::OK) << msg;
    auto uv = m.add_property_map<halfedge_descriptor, Kernel::Point_2>("h:uv").first;
    SSP::Parameterization_options o;
    o.field.curvature_alignment_weight = 1.;
    o.field.cone_merge_distance = merge ? 0.05 : 0.;
    o.optimize = false;
    ASSERT_EQ(SSP::parameterize(m, uv, o, &r[merge]), SSP::OK) << r[merge].message;
    EXPECT_EQ(r[merge].flipped_faces, 0u);
    std::size_t cones = 0;
    const auto cone = m.property_map<vertex_descriptor, int>("v:cone_index").first;
    for(vertex_descriptor v : vertices(m)) cones += get(cone, v) != 0;
    EXPECT_EQ(cones, r[merge].field.cones);
  }
  EXPECT_EQ(r[0].field.merged_cone_pairs, 0u);
  EXPECT_GT(r[1].field.merged_cone_pairs, 0u);
  EXPECT_LT(r[1].field.cones, r[0].field.cones);
  std::printf("[merge] elephant pipeline: %zu cones -> %zu with merging (%zu pairs)\n", r[0].field.cones, r[1].field.cones,
              r[1].field.merged_cone_pairs);
}
