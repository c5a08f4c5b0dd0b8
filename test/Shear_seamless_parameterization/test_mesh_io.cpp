// Reading, checking and writing meshes: real shared meshes, bad input with clear errors.

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Shear_seamless_parameterization/IO/png.h>
#include <CGAL/Shear_seamless_parameterization/IO/read_triangle_mesh.h>
#include <CGAL/Shear_seamless_parameterization/Rendering/render_figures.h>
#include <CGAL/Shear_seamless_parameterization/IO/write_obj_with_uv.h>
#include <CGAL/Shear_seamless_parameterization/check_input.h>
#include <CGAL/Shear_seamless_parameterization/distortion.h>

#include <gtest/gtest.h>

#include "generated_meshes.h"

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

namespace SSP = CGAL::Shear_seamless_parameterization;
typedef CGAL::Simple_cartesian<double> Kernel;
typedef CGAL::Surface_mesh<Kernel::Point_3> Mesh;

namespace {

const std::string shared_dir = SSP_SHARED_MESH_DIR;

bool exists(const std::string& f) { return std::ifstream(f).good(); }

std::string write_temp(const std::string& name, const std::string& content)
{
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream(path) << content;
  return path;
}

const char* kTetrahedron =
    "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";

} // namespace

TEST(Read_triangle_mesh, tetrahedron_and_topology)
{
  Mesh m;
  std::string msg;
  SSP::Mesh_topology t;
  ASSERT_EQ(SSP::read_triangle_mesh(write_temp("tet.off", kTetrahedron), m, &msg, &t), SSP::OK) << msg;
  EXPECT_EQ(t.vertices, 4u);
  EXPECT_EQ(t.faces, 4u);
  EXPECT_EQ(t.euler_characteristic, 2);
  EXPECT_EQ(t.genus, 0);
  EXPECT_EQ(t.boundary_loops, 0u);
}

TEST(Read_triangle_mesh, rejects_bad_input_with_named_problems)
{
  struct Case { const char* name; const char* content; SSP::Error_code code; const char* says; };
  const Case cases[] = {
    {"quad.off", "OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n", SSP::ERROR_NON_TRIANGLE_FACE, "face 0 has 4 vertices"},
    {"collinear.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n2 0 0\n3 0 1 2\n", SSP::ERROR_DEGENERATE_FACE, "face 0"},
    {"repeated.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n2 0 0\n3 0 1 1\n", SSP::ERROR_DEGENERATE_FACE, "repeated vertex"},
    {"fin.off", "OFF\n5 3 0\n0 0 0\n1 0 0\n0 1 0\n0 -1 0\n0 0 1\n3 0 1 2\n3 1 0 3\n3 0 1 4\n",
     SSP::ERROR_NON_MANIFOLD_EDGE, "between vertices 0 and 1"},
    {"flipped.off", "OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n3 0 1 2\n3 1 2 3\n",
     SSP::ERROR_INCONSISTENT_ORIENTATION, "between vertices 1 and 2"},
    {"bowtie.off", "OFF\n5 2 0\n0 0 0\n1 0 0\n0 1 0\n-1 0 0\n0 -1 0\n3 0 1 2\n3 0 3 4\n",
     SSP::ERROR_NON_MANIFOLD_VERTEX, "vertex"},
    {"two.off", "OFF\n6 2 0\n0 0 0\n1 0 0\n0 1 0\n5 0 0\n6 0 0\n5 1 0\n3 0 1 2\n3 3 4 5\n",
     SSP::ERROR_MULTIPLE_COMPONENTS, "2 components"},
    {"garbage.off", "this is not a mesh\n", SSP::ERROR_CANNOT_READ_FILE, "not a readable mesh"},
    {"empty.off", "OFF\n0 0 0\n", SSP::ERROR_EMPTY_MESH, "no face"},
  };
  for(const Case& c : cases)
  {
    Mesh m;
    std::string msg;
    EXPECT_EQ(SSP::read_triangle_mesh(write_temp(c.name, c.content), m, &msg), c.code) << c.name << ": " << msg;
    EXPECT_NE(msg.find(c.says), std::string::npos) << c.name << ": " << msg;
    EXPECT_EQ(num_faces(m), 0u) << c.name;
  }
  Mesh m;
  std::string msg;
  EXPECT_EQ(SSP::read_triangle_mesh("/nonexistent/x.off", m, &msg), SSP::ERROR_CANNOT_READ_FILE);
  EXPECT_NE(msg.find("/nonexistent/x.off"), std::string::npos) << msg;
}

TEST(Read_triangle_mesh, drops_unreferenced_vertices_and_keeps_input_indices)
{
  // vertex 2 is referenced by no face
  const char* off = "OFF\n5 2 0\n0 0 0\n1 0 0\n9 9 9\n0 1 0\n1 1 0\n3 0 1 3\n3 1 4 3\n";
  Mesh m;
  ASSERT_EQ(SSP::read_triangle_mesh(write_temp("unref.off", off), m), SSP::OK);
  EXPECT_EQ(num_vertices(m), 4u);
  auto idx = m.property_map<Mesh::Vertex_index, std::size_t>("v:input_index").first;
  const std::size_t expected[] = {0, 1, 3, 4};
  const double xs[] = {0, 1, 0, 1};
  int i = 0;
  for(auto v : vertices(m))
  {
    EXPECT_EQ(get(idx, v), expected[i]);
    EXPECT_EQ(m.point(v).x(), xs[i]);
    ++i;
  }
}

TEST(Read_triangle_mesh, nonmanifold_shared_mesh_is_rejected)
{
  const std::string f = shared_dir + "/nonmanifold/dragon_vrip_res4.ply";
  if(!exists(f)) GTEST_SKIP() << "shared meshes not found at " << shared_dir;
  Mesh m;
  std::string msg;
  EXPECT_EQ(SSP::read_triangle_mesh(f, m, &msg), SSP::ERROR_NON_MANIFOLD_EDGE) << msg;
  EXPECT_NE(msg.find("803 edges"), std::string::npos) << msg;  // the README counts 803
}

TEST(Read_triangle_mesh, every_shared_manifold_mesh_reads_with_its_documented_topology)
{
  if(!exists(shared_dir + "/README.md")) GTEST_SKIP() << "shared meshes not found at " << shared_dir;
  struct Row { const char* file; std::size_t V, F; int genus; std::size_t loops; };
  // from ../shared/data/meshes/README.md
  const Row rows[] = {
    {"eight.off", 315, 634, 2, 0}, {"helmet.off", 496, 1000, 3, 0}, {"hand_lowres.obj", 810, 1602, 0, 1},
    {"spot_low_resolution.obj", 829, 1654, 0, 0}, {"sh1.stl", 1643, 3290, 2, 0},
    {"couplingdown.off", 1841, 3714, 9, 0}, {"torus.obj", 2304, 4608, 1, 0},
    {"rocker-arm2500.obj", 2500, 5000, 1, 0}, {"elephant.off", 2775, 5558, 3, 0},
    {"knot1.off", 3200, 6400, 1, 0}, {"holes.off", 4291, 8288, 0, 7}, {"fertility.off", 4494, 9000, 4, 0},
    {"mech-holes-shark.off", 5246, 10192, 0, 4}, {"decimated-max.obj", 5272, 10540, 0, 0},
    {"fandisk.off", 6475, 12946, 0, 0}, {"cheese.off", 8629, 17786, 133, 0},
    {"cup_input_simple_10000.off", 10000, 20004, 2, 0}, {"camelhead.off", 11381, 22704, 0, 1},
    {"mannequin-devil.off", 12977, 25888, 0, 1}, {"holes3.obj", 15370, 30748, 3, 0},
    {"beetle.off", 19887, 38656, 0, 11}, {"boot.obj", 19931, 39906, 12, 0},
    {"mountain.obj", 25600, 50562, 0, 1}, {"armadillo.off", 26002, 52000, 0, 0},
    {"bunny00.off", 37706, 75408, 0, 0}, {"botijo.obj", 41158, 82332, 5, 0},
    {"refined_elephant.off", 44460, 88928, 3, 0}, {"horse.ply", 48485, 96966, 0, 0}};
  for(const Row& r : rows)
  {
    Mesh m;
    std::string msg;
    SSP::Mesh_topology t;
    ASSERT_EQ(SSP::read_triangle_mesh(shared_dir + "/" + r.file, m, &msg, &t), SSP::OK) << r.file << ": " << msg;
    EXPECT_EQ(t.vertices, r.V) << r.file;
    EXPECT_EQ(t.faces, r.F) << r.file;
    EXPECT_EQ(t.genus, r.genus) << r.file;
    EXPECT_EQ(t.boundary_loops, r.loops) << r.file;
  }
}

TEST(Write_obj_with_uv, per_corner_uvs_and_no_half_written_file)
{
  Mesh m;
  ASSERT_EQ(SSP::read_triangle_mesh(write_temp("tet2.off", kTetrahedron), m), SSP::OK);
  const std::string out = ::testing::TempDir() + "/tet_uv.obj";
  std::remove(out.c_str());
  int corner = 0;
  auto uv = [&](Mesh::Halfedge_index) { ++corner; return Kernel::Point_2(corner, -corner); };
  ASSERT_EQ(SSP::write_obj_with_uv(out, m, m.points(), uv), SSP::OK);
  std::ifstream in(out);
  std::string line;
  int v = 0, vt = 0, f = 0;
  while(std::getline(in, line))
  {
    if(line.rfind("v ", 0) == 0) ++v;
    if(line.rfind("vt ", 0) == 0) ++vt;
    if(line.rfind("f ", 0) == 0)
    {
      ++f;
      EXPECT_NE(line.find('/'), std::string::npos);
    }
  }
  EXPECT_EQ(v, 4);
  EXPECT_EQ(vt, 12);
  EXPECT_EQ(f, 4);
  EXPECT_FALSE(exists(out + ".tmp"));
  // an unwritable target leaves nothing behind
  const std::string bad = "/nonexistent_dir/x.obj";
  EXPECT_EQ(SSP::write_obj_with_uv(bad, m, m.points(), uv), SSP::ERROR_CANNOT_WRITE_FILE);
  EXPECT_FALSE(exists(bad));
}

TEST(Face_jacobians, identity_map_of_a_planar_mesh)
{
  const char* off = "OFF\n4 2 0\n0 0 0\n2 0 0\n0 1 0\n2 1 0\n3 0 1 2\n3 1 3 2\n";
  Mesh m;
  ASSERT_EQ(SSP::read_triangle_mesh(write_temp("plane.off", off), m), SSP::OK);
  auto uv = m.add_property_map<Mesh::Vertex_index, Kernel::Point_2>("v:uv").first;
  for(auto v : vertices(m)) put(uv, v, Kernel::Point_2(m.point(v).x(), m.point(v).y()));
  std::vector<Eigen::Matrix2d> J;
  std::vector<double> areas;
  SSP::face_jacobians(m, m.points(), uv, J, areas);
  ASSERT_EQ(J.size(), 2u);
  for(std::size_t i = 0; i < 2; ++i)
  {
    // J maps the face basis to UV; for the identity map it is a rotation
    EXPECT_NEAR((J[i].transpose() * J[i] - Eigen::Matrix2d::Identity()).norm(), 0, 1e-12);
    EXPECT_NEAR(J[i].determinant(), 1, 1e-12);
    EXPECT_NEAR(areas[i], 1.0, 1e-12);
    EXPECT_NEAR(SSP::shear_distortion(J[i]), 0.0, 1e-6);  // rotation: no shear... of the axes
  }
}

// ---------------------------------------------------------------------------------------------
// Pictures: PNG round trip, and what the renderer draws on maps whose picture is known.

namespace {

typedef boost::graph_traits<Mesh>::halfedge_descriptor halfedge_descriptor;

// The unit square (n x n grid, z = 0) with the UV map uv(x, y) = (x + shear * y, y) per corner.
SSP::Render_mesh planar_render_mesh(int n, double shear, Mesh& m)
{
  ssp_test::make_square(m, n);
  auto uv = m.add_property_map<halfedge_descriptor, Kernel::Point_2>("h:uv").first;
  auto cone = m.add_property_map<Mesh::Vertex_index, int>("v:cone", 0).first;
  for(auto h : halfedges(m))
    if(!is_border(h, m))
    {
      const auto& p = m.point(target(h, m));
      put(uv, h, Kernel::Point_2(p.x() + shear * p.y(), p.y()));
    }
  return SSP::make_render_mesh(m, uv, cone);
}

SSP::Figure_options straight_on(int size)
{
  SSP::Figure_options o;
  o.width = o.height = size;
  o.supersampling = 1;
  o.shading = false;
  o.mark_cones = false;
  o.view = SSP::Orthographic_view::looking_along(-Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitY(), Eigen::Vector3d(0.5, 0.5, 0.));
  return o;
}

// 4-connected regions of pixels of class `c` (class 0 = background, skipped), with their sizes
std::vector<int> region_sizes(const SSP::Rgb_image& im, const std::function<int(const SSP::Rgb&)>& cls)
{
  std::vector<int> label(std::size_t(im.width() * im.height()), -1), sizes;
  for(int y0 = 0; y0 < im.height(); ++y0)
    for(int x0 = 0; x0 < im.width(); ++x0)
    {
      const int c = cls(im(x0, y0));
      if(c == 0 || label[std::size_t(y0 * im.width() + x0)] >= 0) continue;
      std::vector<std::pair<int, int>> stack{{x0, y0}};
      label[std::size_t(y0 * im.width() + x0)] = int(sizes.size());
      int size = 0;
      while(!stack.empty())
      {
        const auto [x, y] = stack.back();
        stack.pop_back();
        ++size;
        const int nb[4][2] = {{x + 1, y}, {x - 1, y}, {x, y + 1}, {x, y - 1}};
        for(const auto& q : nb)
        {
          if(q[0] < 0 || q[1] < 0 || q[0] >= im.width() || q[1] >= im.height()) continue;
          const std::size_t k = std::size_t(q[1] * im.width() + q[0]);
          if(label[k] >= 0 || cls(im(q[0], q[1])) != c) continue;
          label[k] = int(sizes.size());
          stack.push_back({q[0], q[1]});
        }
      }
      sizes.push_back(size);
    }
  return sizes;
}

} // namespace

TEST(Png, round_trip_keeps_size_and_pixels)
{
  SSP::Rgb_image im(37, 21, SSP::Rgb(10, 20, 30));
  for(int y = 0; y < im.height(); ++y)
    for(int x = 0; x < im.width(); ++x) im(x, y) = SSP::Rgb(x * 7, y * 11, (x * y) % 256);
  const std::string f = ::testing::TempDir() + "/round_trip.png";
  ASSERT_EQ(SSP::write_png(f, im), SSP::OK);
  SSP::Rgb_image back;
  ASSERT_EQ(SSP::read_png(f, back), SSP::OK);
  ASSERT_EQ(back.width(), 37);
  ASSERT_EQ(back.height(), 21);
  for(int y = 0; y < im.height(); ++y)
    for(int x = 0; x < im.width(); ++x) ASSERT_TRUE(back(x, y) == im(x, y)) << x << " " << y;
  EXPECT_FALSE(exists(f + ".tmp"));
}

TEST(Png, failures_are_reported_and_leave_no_file)
{
  const SSP::Rgb_image im(8, 8);
  EXPECT_EQ(SSP::write_png("/nonexistent_dir/x.png", im), SSP::ERROR_CANNOT_WRITE_FILE);
  const std::string empty = ::testing::TempDir() + "/empty.png";
  EXPECT_EQ(SSP::write_png(empty, SSP::Rgb_image()), SSP::ERROR_CANNOT_WRITE_FILE);
  EXPECT_FALSE(exists(empty));
  SSP::Rgb_image back;
  EXPECT_EQ(SSP::read_png("/nonexistent_dir/x.png", back), SSP::ERROR_CANNOT_READ_FILE);
  EXPECT_EQ(SSP::read_png(write_temp("not_a.png", "OFF\n0 0 0\n"), back), SSP::ERROR_CANNOT_READ_FILE);
  // a truncated PNG: the header of a real one, then nothing
  const std::string good = ::testing::TempDir() + "/good.png";
  ASSERT_EQ(SSP::write_png(good, SSP::Rgb_image(64, 64, SSP::Rgb(1, 2, 3))), SSP::OK);
  std::ifstream in(good, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(SSP::read_png(write_temp("truncated.png", bytes.substr(0, 40)), back), SSP::ERROR_CANNOT_READ_FILE);
}

TEST(Rendering, checkerboard_of_the_identity_map_shows_8_by_8_equal_squares)
{
  Mesh m;
  const SSP::Render_mesh rm = planar_render_mesh(10, 0., m);
  SSP::Figure_options o = straight_on(400);
  o.checker_size = 1. / 8.;
  const SSP::Rgb_image im = SSP::render_checkerboard(rm, o);
  ASSERT_EQ(im.width(), 400);
  ASSERT_EQ(im.height(), 400);
  auto cls = [&](const SSP::Rgb& p) { return p == o.background ? 0 : (p == o.checker_dark ? 1 : 2); };
  const std::vector<int> sizes = region_sizes(im, cls);
  ASSERT_EQ(sizes.size(), 64u);
  const int lo = *std::min_element(sizes.begin(), sizes.end()), hi = *std::max_element(sizes.begin(), sizes.end());
  EXPECT_LE(hi - lo, hi / 10) << "squares of " << lo << " to " << hi << " pixels";
  // the image is 90% covered (margin 5% on each side): 360^2 pixels of squares
  int covered = 0;
  for(int s : sizes) covered += s;
  EXPECT_NEAR(covered, 360 * 360, 2 * 4 * 360);
}

TEST(Rendering, checker_size_from_the_map_scale_and_a_sheared_map_shows_the_same_count)
{
  Mesh m;
  const SSP::Render_mesh rm = planar_render_mesh(12, 0., m);
  SSP::Figure_options o = straight_on(480);
  o.checker_squares = 36.;  // unit UV area: squares of side 1/6
  EXPECT_NEAR(SSP::checker_size(rm, o), 1. / 6., 1e-12);
  auto cls = [&](const SSP::Rgb& p) { return p == o.background ? 0 : (p == o.checker_dark ? 1 : 2); };
  EXPECT_EQ(region_sizes(SSP::render_checkerboard(rm, o), cls).size(), 36u);
  // u = x + y/2 shears the squares into parallelograms; cut by the square's sides: 6 rows of
  // cells, each row crossing 6 cells plus one partial cell at the ends -> 6 * 7 regions
  Mesh m2;
  const SSP::Render_mesh sheared = planar_render_mesh(12, 0.5, m2);
  EXPECT_EQ(region_sizes(SSP::render_checkerboard(sheared, o), cls).size(), 42u);
}

TEST(Rendering, theta_map_shows_the_known_shear_and_a_color_bar)
{
  // uv = (x + y, y): J = [[1, 1], [0, 1]], columns at 45 degrees: theta = 45 degrees everywhere
  Mesh m;
  const SSP::Render_mesh rm = planar_render_mesh(6, 1., m);
  for(double t : rm.theta) ASSERT_NEAR(t, 45., 1e-9);
  SSP::Figure_options o = straight_on(300);
  o.theta_max = 90.;
  const SSP::Rgb_image im = SSP::render_theta_map(rm, o);
  ASSERT_EQ(im.width(), 300);
  ASSERT_EQ(im.height(), 300);
  const SSP::Rgb expected = SSP::heat_color(0.5);
  int match = 0, non_background = 0;
  for(int y = 0; y < im.height(); ++y)
    for(int x = 0; x < im.width(); ++x)
    {
      match += (im(x, y) == expected);
      non_background += !(im(x, y) == o.background);
    }
  // the surface part is (300 - 60) wide: ~ (0.9 * 240)^2 pixels of the 45-degree color
  EXPECT_NEAR(match, 216 * 216, 216 * 8);
  EXPECT_GT(non_background, match);  // the color bar and its labels
}

TEST(Rendering, shaded_surface_is_not_blank_and_cones_are_marked)
{
  Mesh m;
  ssp_test::make_torus(m, 3., 1., 48, 16);
  auto uv = m.add_property_map<halfedge_descriptor, Kernel::Point_2>("h:uv").first;
  auto cone = m.add_property_map<Mesh::Vertex_index, int>("v:cone", 0).first;
  // the torus' own grid parameters (i, j) as UVs (make_grid adds vertex (i, j) as the
  // (j * 48 + i)-th); faces across the wrap get i = 48 (j = 16) instead of 0: a rectangle
  // with seams along i = 0 | 48 and j = 0 | 16
  const int nu = 48, nv = 16;
  for(auto f : faces(m))
  {
    bool wrap_i = false, wrap_j = false;
    for(auto v : CGAL::vertices_around_face(halfedge(f, m), m))
    {
      wrap_i = wrap_i || int(v) % nu == nu - 1;
      wrap_j = wrap_j || int(v) / nu == nv - 1;
    }
    for(auto h : CGAL::halfedges_around_face(halfedge(f, m), m))
    {
      int i = int(target(h, m)) % nu, j = int(target(h, m)) / nu;
      if(wrap_i && i == 0) i = nu;
      if(wrap_j && j == 0) j = nv;
      put(uv, h, Kernel::Point_2(i, j));
    }
  }
  put(cone, *vertices(m).begin(), 1);
  const SSP::Render_mesh rm = SSP::make_render_mesh(m, uv, cone);
  std::size_t cut = 0;
  for(const auto& e : rm.cut_edge) cut += std::size_t(e[0]) + e[1] + e[2];
  EXPECT_EQ(cut, 2u * (48 + 16));  // the two seam loops, seen from both sides
  SSP::Figure_options o;
  o.width = o.height = 320;
  o.view = SSP::Orthographic_view::looking_along(Eigen::Vector3d(0, -1, -1), Eigen::Vector3d::UnitZ(), Eigen::Vector3d::Zero());
  const SSP::Rgb_image im = SSP::render_checkerboard(rm, o);
  double sum = 0., sum2 = 0.;
  int covered = 0, red = 0;
  for(int y = 0; y < im.height(); ++y)
    for(int x = 0; x < im.width(); ++x)
    {
      const double l = im(x, y).luminance();
      sum += l;
      sum2 += l * l;
      covered += !(im(x, y) == o.background);
      red += (im(x, y).r > 200 && im(x, y).g < 60 && im(x, y).b < 60);
    }
  const double n = double(im.width() * im.height()), mean = sum / n;
  EXPECT_GT(covered, int(0.3 * n));
  EXPECT_GT(std::sqrt(sum2 / n - mean * mean), 30.);  // contrast: squares and shading
  EXPECT_GT(red, 4);                                  // the cone marker (visible from this side)
  // the UV layout: a 48 x 16 rectangle of faces fills the frame's width
  const SSP::Rgb_image layout = SSP::render_uv_layout(rm, o);
  EXPECT_EQ(layout.width(), 320);
  int black = 0;
  for(int y = 0; y < layout.height(); ++y)
    for(int x = 0; x < layout.width(); ++x) black += (layout(x, y).luminance() < 128.);
  EXPECT_GT(black, 2 * 288);  // the rectangle's outline
}
