// Tests added by the work on issue 11 (see the file's owner): a cross field with prescribed
// cones (compute_cross_field_with_cones()).

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Shear_seamless_parameterization/Cross_field.h>
#include <CGAL/Shear_seamless_parameterization/Cross_field_with_cones.h>
#include <CGAL/Shear_seamless_parameterization/Cut_graph.h>
#include <CGAL/Shear_seamless_parameterization/IO/read_triangle_mesh.h>
#include <CGAL/Shear_seamless_parameterization/Seamless_space.h>

#include "generated_meshes.h"
#include "pipeline_fixture.h"

#include <gtest/gtest.h>

#include <chrono>
#include <complex>
#include <iostream>
#include <map>
#include <string>
#include <vector>

namespace {

namespace SSP = CGAL::Shear_seamless_parameterization;
typedef ssp_test::Mesh Mesh;
typedef Mesh::Vertex_index Vertex;
typedef Mesh::Edge_index Edge;
typedef Mesh::Face_index Face;
typedef Mesh::Property_map<Vertex, int> Cone_map;
typedef ssp_test::Kernel::Vector_3 Kernel_vector;

// the smoothness energy of compute_cross_field(): sum_e w_e |z_g - r_e z_f|^2, z = exp(4 i a),
// w_e = |e|^2 / (A_f + A_g), divided by the total area
double field_energy(const Mesh& m, Mesh::Property_map<Face, double> angle)
{
  SSP::internal::Mesh_indexing<Mesh> idx(m);
  SSP::internal::Face_geometry<Mesh, decltype(m.points())> geo(idx, m.points());
  double e = 0.;
  for(std::size_t ei = 0; ei < idx.edge_list.size(); ++ei)
  {
    const auto h = halfedge(idx.edge_list[ei], m), o = opposite(h, m);
    if(is_border(h, m) || is_border(o, m)) continue;
    const std::size_t f = idx.f(face(h, m)), g = idx.f(face(o, m));
    const double w = geo.edge_length[ei] * geo.edge_length[ei] / (geo.face_area[f] + geo.face_area[g]);
    const std::complex<double> zf = std::polar(1., 4. * get(angle, face(h, m))),
                               zg = std::polar(1., 4. * get(angle, face(o, m)));
    e += w * std::norm(zg - std::polar(1., 4. * geo.transport[idx.h(h)]) * zf);
  }
  return e / geo.total_area;
}

// largest angle between a boundary face's cross and its (longest) boundary edge
double boundary_misalignment(const Mesh& m, Mesh::Property_map<Face, double> angle)
{
  SSP::internal::Mesh_indexing<Mesh> idx(m);
  SSP::internal::Face_geometry<Mesh, decltype(m.points())> geo(idx, m.points());
  std::map<Face, std::pair<double, double>> longest;  // face -> (length, angle)
  for(Edge e : edges(m))
  {
    if(!is_border(e, m)) continue;
    auto h = halfedge(e, m);
    if(is_border(h, m)) h = opposite(h, m);
    auto& l = longest[face(h, m)];
    if(geo.edge_length[idx.e(e)] > l.first) l = std::make_pair(geo.edge_length[idx.e(e)], geo.halfedge_angle[idx.h(h)]);
  }
  double worst = 0.;
  for(const auto& l : longest)
    worst = (std::max)(worst, std::abs(std::remainder(get(angle, l.first) - l.second.second, M_PI / 2)));
  return worst;
}

struct Result
{
  SSP::Error_code code = SSP::OK;
  std::string message;
  SSP::Cross_field_statistics stats;
  std::size_t mismatches = 0;  // vertices whose index differs from the prescribed one
  double energy = 0.;
  double seconds = 0.;
};

// prescribes `cone` on m, and recomputes the cones of the field with cancel_adjacent_cones = false
Result prescribe(Mesh& m, Cone_map cone, const std::string& tag, bool check_space = true,
                 const SSP::Cross_field_options& options = SSP::Cross_field_options())
{
  Result r;
  auto angle = m.add_property_map<Face, double>("f:angle_" + tag, 0.).first;
  auto matching = m.add_property_map<Edge, int>("e:matching_" + tag, 0).first;
  auto back = m.add_property_map<Vertex, int>("v:cone_" + tag, 0).first;
  const auto t0 = std::chrono::steady_clock::now();
  r.code = SSP::compute_cross_field_with_cones(m, cone, angle, options, &r.stats, &r.message);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if(r.code != SSP::OK) return r;
  SSP::Cross_field_statistics stats;
  EXPECT_EQ(SSP::compute_matchings_and_cones(m, angle, matching, back, &stats, false), SSP::OK);
  for(Vertex v : vertices(m))
    if(get(back, v) != get(cone, v)) ++r.mismatches;
  EXPECT_EQ(stats.cones, r.stats.cones);
  EXPECT_EQ(stats.repaired_quarter_turns, 0u);
  EXPECT_EQ(stats.cancelled_torus_cone_pairs, 0u);
  EXPECT_LT(stats.max_index_residual, 1e-6);
  r.energy = field_energy(m, angle);
  if(options.align_to_boundary) EXPECT_LT(boundary_misalignment(m, angle), 1e-9) << tag;
  if(check_space)
  {
    // (d) a cut through the cones and an exact seamless space
    auto sharp = m.add_property_map<Edge, bool>("e:sharp_" + tag, false).first;
    auto seam = m.add_property_map<Edge, bool>("e:seam_" + tag, false).first;
    EXPECT_EQ(SSP::compute_cut_graph(m, back, sharp, seam), SSP::OK) << tag;
    SSP::Seamless_space<Mesh> space;
    EXPECT_EQ(space.build(m, seam, angle, matching), SSP::OK) << tag << ": " << space.message();
    m.remove_property_map(sharp);
    m.remove_property_map(seam);
  }
  m.remove_property_map(angle);
  m.remove_property_map(matching);
  m.remove_property_map(back);
  return r;
}

std::size_t count_cones(const Mesh& m, Cone_map cone)
{
  std::size_t n = 0;
  for(Vertex v : vertices(m)) n += (get(cone, v) != 0);
  return n;
}

void read(const std::string& file, Mesh& m)
{
  std::string msg;
  ASSERT_EQ(SSP::read_triangle_mesh(file, m, &msg), SSP::OK) << file << ": " << msg;
}

// (a) the cones of the default pipeline come back exactly
void expect_default_cones_recovered(const std::string& file, bool features)
{
  Mesh m;
  read(file, m);
  ssp_test::Pipeline p(m, ssp_test::Pipeline::Field, features);
  const double default_energy = field_energy(m, p.angle);
  Result r = prescribe(m, p.cone, "a");
  ASSERT_EQ(r.code, SSP::OK) << file << ": " << r.message;
  EXPECT_EQ(r.mismatches, 0u) << file;
  EXPECT_EQ(r.stats.cones, p.field_stats.cones) << file;
  EXPECT_EQ(r.stats.index_sum, p.field_stats.index_sum) << file;
  std::cout << "[prescribed cones] " << file.substr(file.find_last_of('/') + 1) << " (" << num_faces(m)
            << " faces, features " << (features ? "on" : "off") << "): " << r.stats.cones
            << " cones recovered exactly in " << r.seconds << " s; field energy " << r.energy << " (default field "
            << default_energy << ")" << std::endl;
}

// farthest point sampling (euclidean) of n vertices
std::vector<Vertex> spread_vertices(const Mesh& m, std::size_t n)
{
  std::vector<Vertex> chosen(1, *vertices(m).begin());
  std::vector<double> d(num_vertices(m), std::numeric_limits<double>::infinity());
  while(chosen.size() < n)
  {
    Vertex best = chosen.back();
    double best_d = -1.;
    for(Vertex v : vertices(m))
    {
      d[v] = (std::min)(d[v], CGAL::squared_distance(m.point(v), m.point(chosen.back())));
      if(d[v] > best_d) { best_d = d[v]; best = v; }
    }
    chosen.push_back(best);
  }
  return chosen;
}

} // namespace

TEST(Prescribed_cones, default_cones_come_back_on_closed_and_open_demo_meshes)
{
  const std::string& dir = ssp_test::demo_dir();
  expect_default_cones_recovered(dir + "/elephant.off", false);
  expect_default_cones_recovered(dir + "/fandisk.off", true);
  expect_default_cones_recovered(dir + "/eight.off", true);
  expect_default_cones_recovered(dir + "/mannequin-devil.off", false);  // open, one boundary loop
  expect_default_cones_recovered(dir + "/holes.off", true);             // open, 7 boundary loops
  expect_default_cones_recovered(dir + "/mech-holes-shark.off", true);  // open, 4 loops, CAD
}

TEST(Prescribed_cones, generated_meshes_recover_their_cones)
{
  {
    Mesh m;
    ssp_test::make_cube(m, 4);
    ssp_test::Pipeline p(m, ssp_test::Pipeline::Field, true);
    Result r = prescribe(m, p.cone, "cube");
    ASSERT_EQ(r.code, SSP::OK) << r.message;
    EXPECT_EQ(r.mismatches, 0u);
    EXPECT_EQ(r.stats.cones, 8u);
  }
  {
    Mesh m;  // flat square: the four corners are boundary cones of index 1
    ssp_test::make_square(m, 10);
    ssp_test::Pipeline p(m, ssp_test::Pipeline::Field, false);
    Result r = prescribe(m, p.cone, "square");
    ASSERT_EQ(r.code, SSP::OK) << r.message;
    EXPECT_EQ(r.mismatches, 0u);
    EXPECT_EQ(r.stats.cones, 4u);
    EXPECT_LT(r.energy, 1e-20);  // the constant field
  }
  {
    Mesh m;  // cylinder: two loops, no cone
    ssp_test::make_cylinder(m, 30, 10);
    ssp_test::Pipeline p(m, ssp_test::Pipeline::Field, false);
    Result r = prescribe(m, p.cone, "cylinder");
    ASSERT_EQ(r.code, SSP::OK) << r.message;
    EXPECT_EQ(r.mismatches, 0u);
  }
}

// (b) moved cones: to a neighbour and to a far vertex
TEST(Prescribed_cones, moved_cones_come_back)
{
  const std::string& dir = ssp_test::demo_dir();
  for(const std::string file : {"elephant.off", "eight.off", "mannequin-devil.off"})
  {
    Mesh m;
    read(dir + "/" + file, m);
    ssp_test::Pipeline p(m, ssp_test::Pipeline::Field, false);
    auto cone = m.add_property_map<Vertex, int>("v:moved", 0).first;
    for(Vertex v : vertices(m)) put(cone, v, get(p.cone, v));
    auto free_interior = [&](Vertex v) {  // an interior vertex with no cone in its closed one-ring
      if(is_border(v, m) || get(cone, v) != 0) return false;
      for(Vertex w : CGAL::vertices_around_target(halfedge(v, m), m))
        if(get(cone, w) != 0 || is_border(w, m)) return false;
      return true;
    };
    // the first interior cone moves to a free neighbour
    Vertex first, to;
    bool moved_near = false;
    for(Vertex v : vertices(m))
    {
      if(std::abs(get(cone, v)) != 1 || is_border(v, m) || moved_near) continue;
      for(Vertex w : CGAL::vertices_around_target(halfedge(v, m), m))
      {
        put(cone, v, 0);  // v itself is then allowed in w's ring
        const bool ok = free_interior(w);
        put(cone, v, get(p.cone, v));
        if(ok) { first = v; to = w; moved_near = true; break; }
      }
    }
    ASSERT_TRUE(moved_near) << file;
    put(cone, to, get(cone, first));
    put(cone, first, 0);
    // the last interior cone moves to the free vertex farthest from it
    Vertex last;
    for(Vertex v : vertices(m)) if(std::abs(get(cone, v)) == 1 && !is_border(v, m) && v != to) last = v;
    Vertex far = last;
    double far_d = -1.;
    for(Vertex v : vertices(m))
    {
      const double d = CGAL::squared_distance(m.point(v), m.point(last));
      if(d > far_d && free_interior(v)) { far_d = d; far = v; }
    }
    ASSERT_NE(far, last);
    put(cone, far, get(cone, last));
    put(cone, last, 0);
    Result r = prescribe(m, cone, "moved");
    ASSERT_EQ(r.code, SSP::OK) << file << ": " << r.message;
    EXPECT_EQ(r.mismatches, 0u) << file;
    EXPECT_EQ(r.stats.cones, count_cones(m, cone)) << file;
    std::cout << "[prescribed cones] " << file << ": moved " << first << "->" << to << " and " << last << "->" << far
              << ", " << r.stats.cones << " cones recovered, energy " << r.energy << std::endl;
  }
}

// (c) arbitrary sets: 8 cones of +1 on a genus-0 mesh, 8 of -1 and 4 of -2 on the genus-2 eight
TEST(Prescribed_cones, arbitrary_cone_sets_on_sphere_and_genus_two)
{
  const std::string& dir = ssp_test::demo_dir();
  struct Case { std::string file; std::size_t n; int index; };
  for(const Case& c : {Case{"fandisk.off", 8, 1}, Case{"eight.off", 8, -1}, Case{"eight.off", 4, -2}})
  {
    Mesh m;
    read(dir + "/" + c.file, m);
    const int chi = int(num_vertices(m)) - int(num_edges(m)) + int(num_faces(m));
    ASSERT_EQ(int(c.n) * c.index, 4 * chi) << c.file;
    auto cone = m.add_property_map<Vertex, int>("v:arbitrary", 0).first;
    for(Vertex v : spread_vertices(m, c.n)) put(cone, v, c.index);
    Result r = prescribe(m, cone, "arbitrary");
    ASSERT_EQ(r.code, SSP::OK) << c.file << ": " << r.message;
    EXPECT_EQ(r.mismatches, 0u) << c.file;
    EXPECT_EQ(r.stats.cones, c.n) << c.file;
    EXPECT_EQ(r.stats.index_sum, 4 * chi);
    std::cout << "[prescribed cones] " << c.file << ": " << c.n << " cones of " << c.index << " recovered in "
              << r.seconds << " s, energy " << r.energy << std::endl;
  }
}

TEST(Prescribed_cones, boundary_cones_can_be_added_on_the_boundary)
{
  Mesh m;  // flat square: its 4 corners, and +1 / -1 in the middle of the bottom / top sides
  ssp_test::make_square(m, 10);
  auto cone = m.add_property_map<Vertex, int>("v:square", 0).first;
  auto interior_degree = [&](Vertex v) {
    int n = 0;
    for(auto h : CGAL::halfedges_around_target(halfedge(v, m), m)) n += !is_border(edge(h, m), m);
    return n;
  };
  for(Vertex v : vertices(m))
  {
    const auto& q = m.point(v);
    if((q.x() == 0 || q.x() == 1) && (q.y() == 0 || q.y() == 1)) put(cone, v, 1);
    // side vertices with two interior edges (a field turning by pi/2 over one edge cannot be rounded)
    if(q.x() > 0.35 && q.x() < 0.65 && q.y() == 0 && interior_degree(v) >= 2 && get(cone, v) == 0)
    {
      bool first = true;
      for(Vertex w : vertices(m)) first = first && !(get(cone, w) == 1 && m.point(w).y() == 0 && m.point(w).x() > 0);
      if(first) put(cone, v, 1);
    }
    if(q.x() > 0.35 && q.x() < 0.65 && q.y() == 1 && interior_degree(v) >= 2)
    {
      bool first = true;
      for(Vertex w : vertices(m)) first = first && get(cone, w) != -1;
      if(first) put(cone, v, -1);
    }
  }
  Result r = prescribe(m, cone, "square_pair");
  ASSERT_EQ(r.code, SSP::OK) << r.message;
  EXPECT_EQ(r.mismatches, 0u);
  EXPECT_EQ(r.stats.cones, 6u);
  EXPECT_GT(r.energy, 1e-6);  // not the constant field any more
}

TEST(Prescribed_cones, without_boundary_alignment_the_cones_still_come_back)
{
  Mesh m;
  read(ssp_test::demo_dir() + "/mannequin-devil.off", m);
  ssp_test::Pipeline p(m, ssp_test::Pipeline::Field, false);
  SSP::Cross_field_options free;
  free.align_to_boundary = false;
  auto angle = m.add_property_map<Face, double>("f:free", 0.).first;
  std::string msg;
  ASSERT_EQ(SSP::compute_cross_field_with_cones(m, p.cone, angle, free, nullptr, &msg), SSP::OK) << msg;
  EXPECT_GT(boundary_misalignment(m, angle), 1e-3);  // the option changes the field
  Result r = prescribe(m, p.cone, "free", false, free);
  ASSERT_EQ(r.code, SSP::OK) << r.message;
  EXPECT_EQ(r.mismatches, 0u);
  Result aligned = prescribe(m, p.cone, "aligned", false);
  EXPECT_LE(r.energy, aligned.energy * (1. + 1e-9));  // fewer constraints: at least as smooth
  EXPECT_EQ(r.stats.constrained_faces, 0u);
  EXPECT_GT(aligned.stats.constrained_faces, 0u);
}

// (e) bad input
TEST(Prescribed_cones, invalid_cones_are_refused_with_a_reason)
{
  Mesh m;
  read(ssp_test::demo_dir() + "/elephant.off", m);
  ssp_test::Pipeline p(m, ssp_test::Pipeline::Field, false);
  auto cone = m.add_property_map<Vertex, int>("v:bad", 0).first;
  auto angle = m.add_property_map<Face, double>("f:bad", 0.).first;
  auto reset = [&] { for(Vertex v : vertices(m)) put(cone, v, get(p.cone, v)); };
  std::string msg;
  // wrong sum
  reset();
  put(cone, *vertices(m).begin(), get(cone, *vertices(m).begin()) + 1);
  EXPECT_EQ(SSP::compute_cross_field_with_cones(m, cone, angle, SSP::Cross_field_options(), nullptr, &msg),
            SSP::ERROR_INVALID_CONES);
  EXPECT_NE(msg.find("Poincare-Hopf"), std::string::npos) << msg;
  EXPECT_NE(msg.find("sum"), std::string::npos) << msg;
  // interior index 4 (the sum kept right)
  reset();
  for(Vertex v : vertices(m)) put(cone, v, 0);
  const auto spread = spread_vertices(m, 5);
  put(cone, spread[0], 4);
  for(int i = 1; i < 5; ++i) put(cone, spread[std::size_t(i)], 1);
  EXPECT_EQ(SSP::compute_cross_field_with_cones(m, cone, angle, SSP::Cross_field_options(), nullptr, &msg),
            SSP::ERROR_INVALID_CONES);
  EXPECT_NE(msg.find(">= 4"), std::string::npos) << msg;
  // an index too large for the valence (-20: the field would turn by 10 pi around the vertex)
  for(Vertex v : vertices(m)) put(cone, v, 0);
  const auto eleven = spread_vertices(m, 11);
  put(cone, eleven[0], -20);
  for(int i = 1; i < 10; ++i) put(cone, eleven[std::size_t(i)], 3);
  put(cone, eleven[10], 1);
  EXPECT_EQ(SSP::compute_cross_field_with_cones(m, cone, angle, SSP::Cross_field_options(), nullptr, &msg),
            SSP::ERROR_INVALID_CONES);
  EXPECT_NE(msg.find("cannot be realized"), std::string::npos) << msg;
  // a floating-point map with a NaN
  auto real_cone = m.add_property_map<Vertex, double>("v:real", 0.).first;
  for(Vertex v : vertices(m)) put(real_cone, v, double(get(p.cone, v)));
  EXPECT_EQ(SSP::compute_cross_field_with_cones(m, real_cone, angle, SSP::Cross_field_options(), nullptr, &msg),
            SSP::OK) << msg;
  EXPECT_TRUE(msg.empty());
  put(real_cone, *vertices(m).begin(), std::numeric_limits<double>::quiet_NaN());
  EXPECT_EQ(SSP::compute_cross_field_with_cones(m, real_cone, angle, SSP::Cross_field_options(), nullptr, &msg),
            SSP::ERROR_INVALID_CONES);
  EXPECT_NE(msg.find("finite"), std::string::npos) << msg;
  {
    // boundary index 2 on the square
    Mesh s;
    ssp_test::make_square(s, 10);
    ssp_test::Pipeline q(s, ssp_test::Pipeline::Field, false);
    auto c = s.add_property_map<Vertex, int>("v:bad", 0).first;
    int moved = 0;
    Vertex first_corner;
    for(Vertex v : vertices(s))
    {
      put(c, v, get(q.cone, v));
      if(get(q.cone, v) == 1 && moved++ == 0) first_corner = v;
    }
    put(c, first_corner, 2);
    for(Vertex v : vertices(s))
      if(v != first_corner && get(q.cone, v) == 1) { put(c, v, 0); break; }
    auto a = s.add_property_map<Face, double>("f:bad", 0.).first;
    EXPECT_EQ(SSP::compute_cross_field_with_cones(s, c, a, SSP::Cross_field_options(), nullptr, &msg),
              SSP::ERROR_INVALID_CONES);
    EXPECT_NE(msg.find(">= 2"), std::string::npos) << msg;
  }
  {
    // the lone +1/-1 pair of a torus
    Mesh t;
    ssp_test::make_torus(t, 6., 1., 60, 12);
    auto c = t.add_property_map<Vertex, int>("v:pair", 0).first;
    const auto two = spread_vertices(t, 2);
    put(c, two[0], 1);
    put(c, two[1], -1);
    auto a = t.add_property_map<Face, double>("f:pair", 0.).first;
    EXPECT_EQ(SSP::compute_cross_field_with_cones(t, c, a, SSP::Cross_field_options(), nullptr, &msg),
              SSP::ERROR_INVALID_CONES);
    EXPECT_NE(msg.find("torus"), std::string::npos) << msg;
    // a pair of +1/-1 twice is fine
    const auto four = spread_vertices(t, 4);
    for(Vertex v : vertices(t)) put(c, v, 0);
    put(c, four[0], 1);
    put(c, four[1], -1);
    put(c, four[2], 1);
    put(c, four[3], -1);
    Result r = prescribe(t, c, "torus4", false);
    EXPECT_EQ(r.code, SSP::OK) << r.message;
    EXPECT_EQ(r.mismatches, 0u);
  }
  {
    // two components
    Mesh two;
    ssp_test::make_cube(two, 2);
    Mesh other;
    ssp_test::make_cube(other, 2);
    for(Vertex v : vertices(other)) other.point(v) = other.point(v) + Kernel_vector(5, 0, 0);
    CGAL::copy_face_graph(other, two);
    auto c = two.add_property_map<Vertex, int>("v:c", 0).first;
    auto a = two.add_property_map<Face, double>("f:a", 0.).first;
    EXPECT_EQ(SSP::compute_cross_field_with_cones(two, c, a, SSP::Cross_field_options(), nullptr, &msg),
              SSP::ERROR_MULTIPLE_COMPONENTS);
    EXPECT_NE(msg.find("components"), std::string::npos) << msg;
  }
}

// shared meshes: a closed and an open one
TEST(Prescribed_cones, shared_default_and_moved_cones_come_back)
{
  if(!ssp_test::have_shared()) GTEST_SKIP() << "shared meshes not found at " << ssp_test::shared_dir();
  const std::string& dir = ssp_test::shared_dir();
  expect_default_cones_recovered(dir + "/spot_low_resolution.obj", true);  // closed, genus 0
  expect_default_cones_recovered(dir + "/fertility.off", true);            // closed, genus 4
  expect_default_cones_recovered(dir + "/hand_lowres.obj", false);         // open, one loop
  expect_default_cones_recovered(dir + "/mech-holes-shark.off", true);     // open, 4 loops
  // 8 cones of +1 spread over spot
  Mesh m;
  read(dir + "/spot_low_resolution.obj", m);
  auto cone = m.add_property_map<Vertex, int>("v:spot", 0).first;
  for(Vertex v : spread_vertices(m, 8)) put(cone, v, 1);
  Result r = prescribe(m, cone, "spot8");
  ASSERT_EQ(r.code, SSP::OK) << r.message;
  EXPECT_EQ(r.mismatches, 0u);
  EXPECT_EQ(r.stats.cones, 8u);
}

// genus 133: the uncancelled cones of the default field come back (266 handle loops rounded);
// after cancel_adjacent_cones some cone sets need a turn of more than pi/4 across an edge (a
// regular vertex of valence 3 with a large angle defect) and are refused with the reason
TEST(Prescribed_cones, cheese_cones_come_back_without_cancellation)
{
  Mesh m;
  read(ssp_test::demo_dir() + "/cheese.off", m);
  auto sharp = m.add_property_map<Edge, bool>("e:cheese_sharp", false).first;
  auto angle = m.add_property_map<Face, double>("f:cheese", 0.).first;
  auto matching = m.add_property_map<Edge, int>("e:cheese", 0).first;
  auto cone = m.add_property_map<Vertex, int>("v:cheese", 0).first;
  SSP::detect_sharp_edges(m, 60., sharp);
  ASSERT_EQ(SSP::compute_cross_field(m, sharp, angle), SSP::OK);
  ASSERT_EQ(SSP::compute_matchings_and_cones(m, angle, matching, cone, nullptr, false), SSP::OK);
  Result r = prescribe(m, cone, "cheese");
  ASSERT_EQ(r.code, SSP::OK) << r.message;
  EXPECT_EQ(r.mismatches, 0u);
  EXPECT_GT(r.stats.cones, 1000u);
  std::cout << "[prescribed cones] cheese.off (genus 133): " << r.stats.cones << " cones recovered in " << r.seconds
            << " s" << std::endl;
  ASSERT_EQ(SSP::compute_matchings_and_cones(m, angle, matching, cone, nullptr, true), SSP::OK);
  std::string msg;
  EXPECT_EQ(SSP::compute_cross_field_with_cones(m, cone, angle, SSP::Cross_field_options(), nullptr, &msg),
            SSP::ERROR_INVALID_CONES);
  EXPECT_NE(msg.find("cannot be realized"), std::string::npos) << msg;
}
