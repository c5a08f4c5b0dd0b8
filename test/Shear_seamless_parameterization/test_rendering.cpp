// Pictures: PNG round trip, and what the renderer draws on maps whose picture is known.
// (Linked into the test_mesh_io executable.)

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Shear_seamless_parameterization/IO/png.h>
#include <CGAL/Shear_seamless_parameterization/Rendering/render_figures.h>

#include <gtest/gtest.h>

#include "generated_meshes.h"

#include <cstdio>
#include <fstream>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace SSP = CGAL::Shear_seamless_parameterization;
typedef CGAL::Simple_cartesian<double> Kernel;
typedef CGAL::Surface_mesh<Kernel::Point_3> Mesh;

namespace {

typedef boost::graph_traits<Mesh>::halfedge_descriptor halfedge_descriptor;

bool exists(const std::string& f) { return std::ifstream(f).good(); }

std::string write_temp(const std::string& name, const std::string& content)
{
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream(path) << content;
  return path;
}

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

// A torus (radii 3 and 1, 48 x 16 quads split) with its grid parameters as UVs (a rectangle cut
// open along two seam loops) and the given (vertex, index) cones.
SSP::Render_mesh torus_render_mesh(Mesh& m, const std::vector<std::pair<int, int>>& cones)
{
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
  for(const auto& c : cones) put(cone, Mesh::Vertex_index(c.first), c.second);
  return SSP::make_render_mesh(m, uv, cone);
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
  const SSP::Render_mesh rm = torus_render_mesh(m, {{0, 1}});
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

// The pictures are drawn in strips of whole rows (so that memory follows the output, not the
// supersampled frame): any strip height gives the picture of a single pass, cone marks and
// seam lines that straddle strips included.
TEST(Rendering, strips_give_the_picture_of_one_pass)
{
  Mesh m;
  const SSP::Render_mesh rm = torus_render_mesh(m, {{0, 1}, {5, -1}, {8 * 48 + 10, 1}, {40, -1}});
  SSP::Figure_options o;
  o.width = 301;
  o.height = 203;
  o.supersampling = 3;
  o.view = SSP::Orthographic_view::looking_along(Eigen::Vector3d(0, -1, -1), Eigen::Vector3d::UnitZ(), Eigen::Vector3d::Zero());
  const std::size_t row = std::size_t(3 * 3 * o.width);  // samples per output row
  const std::vector<std::size_t> strips = {1, 3 * row, 7 * row + 5};  // 1, 3 and 7 rows per strip
  typedef SSP::Rgb_image (*Render)(const SSP::Render_mesh&, const SSP::Figure_options&);
  const Render renders[3] = {&SSP::render_checkerboard, &SSP::render_theta_map, &SSP::render_uv_layout};
  for(int k = 0; k < 3; ++k)
  {
    SSP::Figure_options one = o;
    one.max_strip_samples = 0;  // the whole frame at once
    const SSP::Rgb_image reference = renders[k](rm, one);
    ASSERT_EQ(reference.width(), o.width);
    ASSERT_EQ(reference.height(), o.height);
    int red = 0, blue = 0, black = 0;
    for(int y = 0; y < reference.height(); ++y)
      for(int x = 0; x < reference.width(); ++x)
      {
        const SSP::Rgb& p = reference(x, y);
        red += (p.r > 150 && p.g < 100 && p.b < 100);
        blue += (p.b > 200 && p.r < 80 && p.g < 120);  // not the dark squares (70, 110, 185)
        black += (p.luminance() < 100.);
      }
    if(k == 0)  // the cone marks are there, across several strips
    {
      EXPECT_GT(red, 0) << "positive cone marks";
      EXPECT_GT(blue, 0) << "negative cone marks";
      one.mark_cones = false;
      const SSP::Rgb_image unmarked = renders[k](rm, one);
      int marked = 0;
      for(int y = 0; y < reference.height(); ++y)
        for(int x = 0; x < reference.width(); ++x) marked += !(unmarked(x, y) == reference(x, y));
      EXPECT_GT(marked, 40) << "pixels of cone marks";
    }
    if(k == 2) EXPECT_GT(black, 300) << "seam lines";
    for(std::size_t max_samples : strips)
    {
      SSP::Figure_options so = o;
      so.max_strip_samples = max_samples;
      const SSP::Rgb_image im = renders[k](rm, so);
      ASSERT_EQ(im.width(), reference.width());
      ASSERT_EQ(im.height(), reference.height());
      int differ = 0;
      for(int y = 0; y < im.height(); ++y)
        for(int x = 0; x < im.width(); ++x) differ += !(im(x, y) == reference(x, y));
      EXPECT_EQ(differ, 0) << "picture " << k << ", strips of at most " << max_samples << " samples";
    }
  }
}

// Issue 10: at 8192 x 8192 pixels the renderer took 6 GB (full-frame supersampled face, depth,
// barycentric and color buffers: ~150 bytes per output pixel). Its buffers must stay a few bytes
// per output pixel (3 for the picture itself) plus one strip.
TEST(Rendering, buffers_stay_proportional_to_the_picture)
{
  Mesh m;
  const SSP::Render_mesh rm = torus_render_mesh(m, {{0, 1}});
  SSP::Figure_options o;  // 2 x 2 supersampling
  o.width = o.height = 1024;
  o.view = SSP::Orthographic_view::looking_along(Eigen::Vector3d(0, -1, -1), Eigen::Vector3d::UnitZ(), Eigen::Vector3d::Zero());
  const std::size_t pixels = std::size_t(o.width) * std::size_t(o.height), slack = std::size_t(4) << 20;
  typedef SSP::Rgb_image (*Render)(const SSP::Render_mesh&, const SSP::Figure_options&);
  const Render renders[3] = {&SSP::render_checkerboard, &SSP::render_theta_map, &SSP::render_uv_layout};
  for(int k = 0; k < 3; ++k)
  {
    const std::size_t before = SSP::render_buffer_statistics().current_bytes;
    SSP::reset_render_buffer_peak();
    const SSP::Rgb_image im = renders[k](rm, o);
    const SSP::Render_buffer_statistics after = SSP::render_buffer_statistics();
    EXPECT_LE(after.peak_bytes - before, 16 * pixels + slack) << "picture " << k << ": " << double(after.peak_bytes - before) / double(pixels)
                                                             << " bytes per pixel";
    EXPECT_EQ(after.current_bytes - before, 3 * pixels) << "picture " << k << ": only the image is left";
  }
  // the figure: two pictures side by side, read from the braced list without copies
  const std::size_t before = SSP::render_buffer_statistics().current_bytes;
  SSP::reset_render_buffer_peak();
  const SSP::Rgb_image figure = SSP::side_by_side({SSP::render_checkerboard(rm, o), SSP::render_theta_map(rm, o)}, {{"A", "B"}, {"C"}});
  const std::size_t figure_pixels = std::size_t(figure.width()) * std::size_t(figure.height());
  EXPECT_GT(figure_pixels, 2 * pixels);
  EXPECT_LE(SSP::render_buffer_statistics().peak_bytes - before, 16 * figure_pixels + slack);
  EXPECT_EQ(SSP::render_buffer_statistics().current_bytes - before, 3 * figure_pixels);
  // the same figure from a vector of the images
  const std::vector<SSP::Rgb_image> images = {SSP::render_checkerboard(rm, o), SSP::render_theta_map(rm, o)};
  const SSP::Rgb_image again = SSP::side_by_side(images, {{"A", "B"}, {"C"}});
  ASSERT_EQ(again.width(), figure.width());
  ASSERT_EQ(again.height(), figure.height());
  int differ = 0;
  for(int y = 0; y < figure.height(); ++y)
    for(int x = 0; x < figure.width(); ++x) differ += !(again(x, y) == figure(x, y));
  EXPECT_EQ(differ, 0);
}

TEST(Rendering, feature_edges_are_drawn_as_lines_of_the_given_width)
{
  Mesh m;
  SSP::Render_mesh rm = planar_render_mesh(10, 0., m);
  // the feature: the grid line x = 1/2, 10 edges from y = 0 to 1
  auto feature = m.add_property_map<Mesh::Edge_index, bool>("e:feature", false).first;
  for(auto e : edges(m))
  {
    const auto h = halfedge(e, m);
    if(std::abs(m.point(source(h, m)).x() - 0.5) < 1e-12 && std::abs(m.point(target(h, m)).x() - 0.5) < 1e-12)
      put(feature, e, true);
  }
  EXPECT_EQ(SSP::set_feature_edges(rm, m, feature), 10u);
  SSP::Figure_options o = straight_on(400);
  o.checker_size = 1. / 8.;
  auto line_pixels = [&](const SSP::Figure_options& fo, int& off_line) {
    const SSP::Rgb_image im = SSP::render_checkerboard(rm, fo);
    int n = 0;
    off_line = 0;
    for(int y = 0; y < im.height(); ++y)
      for(int x = 0; x < im.width(); ++x)
        if(im(x, y) == fo.feature_color)
        {
          ++n;
          if(std::abs(x + 0.5 - 200.) > fo.feature_line_width) ++off_line;  // x = 1/2 is column 200
        }
    return n;
  };
  int off = 0;
  o.feature_line_width = 3.;
  const int thin = line_pixels(o, off);
  EXPECT_NEAR(thin, 3 * 360, 0.25 * 3 * 360);  // the square covers 360 rows
  EXPECT_EQ(off, 0);
  o.feature_line_width = 6.;
  const int thick = line_pixels(o, off);
  EXPECT_NEAR(thick, 6 * 360, 0.25 * 6 * 360);
  EXPECT_EQ(off, 0);
  o.feature_color = SSP::Rgb(0, 200, 0);
  EXPECT_EQ(line_pixels(o, off), thick) << "the color is the option's";
  o.mark_features = false;
  EXPECT_EQ(line_pixels(o, off), 0);
}
