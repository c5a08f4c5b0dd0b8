// Cross field, matchings, cones, cut graph and the seamless space.

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/Seam_mesh.h>

#include <CGAL/Shear_seamless_parameterization/Cross_field.h>
#include <CGAL/Shear_seamless_parameterization/Cut_graph.h>
#include <CGAL/Shear_seamless_parameterization/Energies/Energy_element.h>
#include <CGAL/Shear_seamless_parameterization/IO/read_triangle_mesh.h>
#include <CGAL/Shear_seamless_parameterization/Seamless_space.h>

#include "generated_meshes.h"
#include "pipeline_fixture.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <set>

namespace SSP = CGAL::Shear_seamless_parameterization;
typedef CGAL::Simple_cartesian<double> Kernel;
typedef CGAL::Surface_mesh<Kernel::Point_3> Mesh;
typedef Mesh::Vertex_index Vertex;
typedef Mesh::Edge_index Edge;
typedef Mesh::Face_index Face;

namespace {

using ssp_test::have_shared;
using ssp_test::Pipeline;
const std::string shared_dir = ssp_test::shared_dir();
const std::string demo_dir = ssp_test::demo_dir();

void expect_valid_cut(Pipeline& p, const std::string& name)
{
  ASSERT_EQ(p.space_code, SSP::OK) << name << ": " << p.space.message();
  EXPECT_EQ(p.space.euler_characteristic(), 1) << name;
  EXPECT_EQ(p.space.border_loops(), 1u) << name;
  // every interior cone is on the seam
  for(Vertex v : vertices(p.m))
  {
    if(get(p.cone, v) == 0 || is_border(v, p.m)) continue;
    bool on = false;
    for(auto h : CGAL::halfedges_around_target(v, p.m)) on = on || get(p.seam, edge(h, p.m));
    EXPECT_TRUE(on) << name << ": cone " << v << " of index " << get(p.cone, v) << " is not on the seam";
  }
  EXPECT_LT(p.random_residual(), 1e-12) << name;
  // short expressions (one translation unknown per arc piece): a wedge is a combination of the
  // translations at its cut node, not of a chain through the cut tree (cheese.off, 1310 cones:
  // 243 terms at most and 6.8 on average when the translations were implicit in the wedges)
  std::size_t most = 0, sum = 0;
  for(std::size_t w = 0; w < p.space.wedge_count(); ++w)
  {
    most = (std::max)(most, p.space.terms(w).size());
    sum += p.space.terms(w).size();
  }
  EXPECT_LE(most, 24u) << name;
  EXPECT_LE(double(sum), 2.5 * double(p.space.wedge_count())) << name;
}

} // namespace

TEST(Cross_field, cube_has_eight_corner_cones_of_one_quarter_turn)
{
  for(bool features : {true, false})
  {
    Mesh m;
    ssp_test::make_cube(m, 4);
    Pipeline p(m, Pipeline::Field, features);
    EXPECT_EQ(p.field_stats.cones, 8u);
    for(Vertex v : vertices(m))
    {
      const auto& q = m.point(v);
      const bool corner = std::abs(std::abs(q.x()) - 1) < 1e-12 && std::abs(std::abs(q.y()) - 1) < 1e-12 &&
                          std::abs(std::abs(q.z()) - 1) < 1e-12;
      EXPECT_EQ(get(p.cone, v), corner ? 1 : 0) << q;
    }
    EXPECT_LT(p.field_stats.max_index_residual, 1e-9);
  }
}

TEST(Cross_field, thin_torus_is_cone_free_and_fat_torus_pairs_its_cones)
{
  Mesh thin;
  ssp_test::make_torus(thin, 6., 1., 120, 20);
  Pipeline p(thin, Pipeline::Field, false);
  EXPECT_EQ(p.field_stats.cones, 0u);
  // a fat torus has cones (the smoothest 4-field pays less for them than for the turning of
  // the field along the parallels), but they still sum to zero
  Mesh fat;
  ssp_test::make_torus(fat, 3., 1., 60, 20);
  Pipeline q(fat, Pipeline::Field, false);
  EXPECT_EQ(q.field_stats.index_sum, 0);
}

TEST(Cross_field, flat_square_with_boundary_alignment_has_its_corners_as_cones)
{
  Mesh m;
  ssp_test::make_square(m, 10);
  Pipeline p(m, Pipeline::Field, false);
  EXPECT_EQ(p.field_stats.index_sum, 4);  // 4 chi, boundary vertices with their boundary index
  EXPECT_EQ(p.field_stats.cones, 4u);
  for(Vertex v : vertices(m))
  {
    const auto& q = m.point(v);
    const bool corner = (q.x() == 0 || q.x() == 1) && (q.y() == 0 || q.y() == 1);
    EXPECT_EQ(get(p.cone, v), corner ? 1 : 0);
  }
  // the field is the constant, axis-aligned one: on every face the cross's direction (angle
  // in the face basis, first axis along halfedge(f)) is along x or y
  for(Face f : faces(m))
  {
    const auto h = halfedge(f, m);
    const auto a = m.point(source(h, m)), b = m.point(target(h, m));
    const double base = std::atan2(b.y() - a.y(), b.x() - a.x());  // the plane is z = 0, ccw
    const double dir = base + get(p.angle, f);
    EXPECT_LT(std::abs(std::remainder(dir, M_PI / 2)), 1e-9);
  }
}

// Cross_field_options::boundary_ear_corners: a regular hexagon fanned from one vertex has two
// ears (faces with two boundary edges) whose boundary corner is 120 degrees. Fixed to its
// longest edge (the default) an ear's other boundary edge is 30 degrees off the nearer axis;
// with the option the cross makes 15 degrees with each and puts them on different axes (the
// other cross at equal angles, an axis on the bisector, would give 30 and 30 on one axis: a
// flat triangle in the map); the faces with one boundary edge stay aligned with it either way
TEST(Cross_field, boundary_ear_corners_give_ears_equal_angles_to_both_edges)
{
  Mesh m;
  std::vector<Vertex> v;
  for(int k = 0; k < 6; ++k) v.push_back(m.add_vertex(Kernel::Point_3(std::cos(k * M_PI / 3), std::sin(k * M_PI / 3), 0.)));
  for(int k = 1; k < 5; ++k) ASSERT_TRUE(m.add_face(v[0], v[std::size_t(k)], v[std::size_t(k + 1)]) != Mesh::null_face());
  auto sharp = m.add_property_map<Edge, bool>("e:ear_sharp", false).first;
  auto angle = m.add_property_map<Face, double>("f:ear_angle", 0.).first;
  for(bool on : {false, true})
  {
    SSP::Cross_field_options options;
    options.boundary_ear_corners = on;
    ASSERT_EQ(SSP::compute_cross_field(m, sharp, angle, options), SSP::OK);
    int ears = 0;
    for(Face f : faces(m))
    {
      const auto h0 = halfedge(f, m);
      const auto a0 = m.point(source(h0, m)), b0 = m.point(target(h0, m));
      const double dir = std::atan2(b0.y() - a0.y(), b0.x() - a0.x()) + get(angle, f);  // the cross, in the plane
      std::vector<double> off;  // degrees between each boundary edge and the nearer axis
      std::vector<long> axis;   // the parity of that axis (0: the cross's first, 1: its second)
      for(auto h : CGAL::halfedges_around_face(h0, m))
      {
        if(!is_border(opposite(h, m), m)) continue;
        const auto a = m.point(source(h, m)), b = m.point(target(h, m));
        const double d = std::atan2(b.y() - a.y(), b.x() - a.x()) - dir;
        off.push_back(std::abs(std::remainder(d, M_PI / 2)) * 180. / M_PI);
        axis.push_back(((std::lround(d / (M_PI / 2)) % 2) + 2) % 2);
      }
      if(off.size() == 1) EXPECT_LT(off[0], 1e-9);
      if(off.size() != 2) continue;
      ++ears;
      const double lo = (std::min)(off[0], off[1]), hi = (std::max)(off[0], off[1]);
      if(on)
      {
        EXPECT_NEAR(lo, 15., 1e-9);
        EXPECT_NEAR(hi, 15., 1e-9);
        EXPECT_NE(axis[0], axis[1]);
      }
      else
      {
        EXPECT_LT(lo, 1e-9);
        EXPECT_NEAR(hi, 30., 1e-9);
      }
    }
    EXPECT_EQ(ears, 2);
  }
}

// The index of a boundary vertex is the corner of a map whose boundary edges are iso-lines on
// the axes nearest to them (each edge snapped to its face's cross): an ear's corner is then a
// quarter turn with boundary_ear_corners, also at ears of more than 135 degrees (rounded,
// index 0: a flat triangle) and less than 45 (index 2: a corner of 0). A quad A B C D cut
// along A C, ear B of 160 degrees and ear D of 30: before, the ears got 0 and 2 and the
// indices summed to 4 chi only by luck; beetle.off (two ears of 178 degrees) summed to
// 4 chi - 2, and its quad mesh had 2 irregular boundary vertices more than the field's cones.
// Now the indices sum to 4 chi exactly, with no boundary residual, with or without the option.
TEST(Cross_field, boundary_index_is_the_corner_of_the_snapped_boundary_edges)
{
  Mesh m;
  const double t = std::tan(10. * M_PI / 180.), d = 1. / std::tan(15. * M_PI / 180.);
  const Vertex a = m.add_vertex(Kernel::Point_3(0, 0, 0)), b = m.add_vertex(Kernel::Point_3(1, t, 0)),
               c = m.add_vertex(Kernel::Point_3(2, 0, 0)), dv = m.add_vertex(Kernel::Point_3(1, -d, 0));
  ASSERT_TRUE(m.add_face(a, dv, c) != Mesh::null_face());
  ASSERT_TRUE(m.add_face(a, c, b) != Mesh::null_face());
  auto sharp = m.add_property_map<Edge, bool>("e:sharp", false).first;
  auto angle = m.add_property_map<Face, double>("f:angle", 0.).first;
  auto matching = m.add_property_map<Edge, int>("e:matching", 0).first;
  auto cone = m.add_property_map<Vertex, int>("v:cone", 0).first;
  for(bool on : {false, true})
  {
    SSP::Cross_field_options options;
    options.boundary_ear_corners = on;
    ASSERT_EQ(SSP::compute_cross_field(m, sharp, angle, options), SSP::OK);
    SSP::Cross_field_statistics st;
    SSP::compute_matchings_and_cones(m, angle, matching, cone, &st);
    EXPECT_EQ(st.index_sum, 4) << on;  // chi = 1
    EXPECT_LT(st.max_boundary_index_residual, 1e-9) << on;
    SSP::Cross_field_statistics again;
    ASSERT_EQ(SSP::compute_cone_indices(m, angle, matching, cone, &again), on ? SSP::OK : SSP::ERROR_INVALID_FIELD);
    EXPECT_EQ(again.index_sum, 4) << on;
    if(on)
      for(Vertex v : {a, b, c, dv}) EXPECT_EQ(get(cone, v), 1) << v;  // a square: four corners of 90 degrees
    else
    {
      // fixed to one of its edges, an ear keeps the rounded corner (the other edge 20 and 30
      // degrees off its axis): B straight, D a corner of 0 (index 2, no layout realizes it)
      EXPECT_EQ(get(cone, b), 0);
      EXPECT_EQ(get(cone, dv), 2);
    }
  }
}

void expect_poincare_hopf(const std::string& dir, const std::vector<std::string>& files)
{
  for(const std::string& f : files)
  {
    Mesh m;
    std::string msg;
    ASSERT_EQ(SSP::read_triangle_mesh(dir + "/" + f, m, &msg), SSP::OK) << f << ": " << msg;
    Pipeline p(m, Pipeline::Field, true);
    EXPECT_EQ(p.field_stats.index_sum, 4 * p.euler()) << f;
    EXPECT_LT(p.field_stats.max_index_residual, 1e-6) << f;
  }
}

void expect_disk_cuts(const std::string& dir, const std::vector<std::string>& files)
{
  for(const std::string& f : files)
  {
    Mesh m;
    ASSERT_EQ(SSP::read_triangle_mesh(dir + "/" + f, m), SSP::OK) << f;
    Pipeline p(m, Pipeline::Space);
    expect_valid_cut(p, f);
  }
}

// CGAL's demo meshes (always there): genus 0 to 3, closed and with boundaries, up to 89k faces
// A closed cylinder whose planar caps are fans (as CAD meshes triangulate them, sh1.stl's): the
// field aligned with the sharp rims turns a full turn around each fan centre, index 4 at a flat
// vertex. With max_interior_index 3 one quarter turn moves to a rim vertex (3 left). With 2 (quad
// meshes), the centre keeps 1, as a flat vertex of index 2 would be a quad vertex of valence 2
// whose two corners are 180 degrees (a non-positive scaled Jacobian): the other three go to rim
// vertices, one each (none of index 2), spread around the rim (at least 80 degrees apart; they
// all went to one rim vertex, a second index 2, before), also on a fan of uneven angles (where
// positions shifted by one edge put two of them 70 degrees apart).
TEST(Cross_field, flat_fan_centre_spreads_its_quarter_turns_for_quads)
{
  for(int max_index : {3, 2})
  for(bool uneven : {false, true})
  {
    SCOPED_TRACE(std::string(uneven ? "uneven" : "even") + " fan, max_interior_index " + std::to_string(max_index));
    Mesh m;
    ssp_test::make_capped_cylinder(m, 24, 6, 2., uneven);
    auto sharp = m.add_property_map<Edge, bool>("e:sharp", false).first;
    auto angle = m.add_property_map<Face, double>("f:angle", 0.).first;
    auto matching = m.add_property_map<Edge, int>("e:matching", 0).first;
    auto cone = m.add_property_map<Vertex, int>("v:cone", 0).first;
    EXPECT_EQ(SSP::detect_sharp_edges(m, 60., sharp), 48u);
    ASSERT_EQ(SSP::compute_cross_field(m, sharp, angle, SSP::Cross_field_options()), SSP::OK);
    SSP::Cross_field_statistics st;
    ASSERT_EQ(SSP::compute_matchings_and_cones(m, angle, matching, cone, &st, true, max_index), SSP::OK);
    EXPECT_EQ(st.index_sum, 8);
    const Vertex bottom(Mesh::size_type(24 * 7)), top(Mesh::size_type(24 * 7 + 1));
    EXPECT_EQ(get(cone, bottom), max_index == 3 ? 3 : 1);
    EXPECT_EQ(get(cone, top), max_index == 3 ? 3 : 1);
    EXPECT_EQ(st.repaired_quarter_turns, max_index == 3 ? 2u : 6u);
    for(double z : {0., 2.})
    {
      std::vector<double> azimuths;
      for(Vertex v : vertices(m))
      {
        const auto& p = m.point(v);
        if(v == bottom || v == top || p.z() != z || get(cone, v) == 0) continue;
        EXPECT_EQ(get(cone, v), 1) << p;
        azimuths.push_back(std::atan2(p.y(), p.x()) * 180. / M_PI);
      }
      EXPECT_EQ(azimuths.size(), max_index == 3 ? 1u : 3u) << "rim z = " << z;
      for(std::size_t i = 0; i < azimuths.size(); ++i)
        for(std::size_t j = i + 1; j < azimuths.size(); ++j)
        {
          const double gap = std::abs(azimuths[i] - azimuths[j]);
          EXPECT_GE((std::min)(gap, 360. - gap), 80.) << "rim z = " << z;
        }
    }
  }
}

TEST(Cross_field, poincare_hopf_on_demo_meshes)
{
  expect_poincare_hopf(demo_dir, {"eight.off", "helmet.off", "couplingdown.off", "elephant.off", "knot1.off",
                                  "holes.off", "mech-holes-shark.off", "fandisk.off", "cheese.off",
                                  "mannequin-devil.off", "armadillo.off", "bunny00.off", "refined_elephant.off"});
}

TEST(Cross_field, shared_poincare_hopf_on_every_mesh)
{
  if(!have_shared()) GTEST_SKIP() << "shared meshes not found at " << shared_dir;
  expect_poincare_hopf(shared_dir, {"eight.off", "helmet.off", "hand_lowres.obj", "spot_low_resolution.obj", "sh1.stl",
                         "couplingdown.off", "torus.obj", "rocker-arm2500.obj", "elephant.off", "knot1.off",
                         "holes.off", "fertility.off", "mech-holes-shark.off", "decimated-max.obj", "fandisk.off",
                         "cheese.off", "cup_input_simple_10000.off", "camelhead.off", "mannequin-devil.off",
                         "holes3.obj", "beetle.off", "boot.obj", "mountain.obj", "armadillo.off", "bunny00.off",
                         "botijo.obj", "refined_elephant.off", "horse.ply"});
}

TEST(Cross_field, fandisk_field_is_aligned_with_its_sharp_edges)
{
  Mesh m;
  ASSERT_EQ(SSP::read_triangle_mesh(demo_dir + "/fandisk.off", m), SSP::OK);
  Pipeline p(m, Pipeline::Field, true);
  const std::size_t n_sharp = SSP::detect_sharp_edges(m, 60., p.sharp);
  EXPECT_GT(n_sharp, 600u);
  EXPECT_GT(p.field_stats.constrained_faces, 1000u);
  // on every face beside a sharp edge, the cross contains the edge's direction (for the
  // longest sharp edge of the face; fandisk's faces have one)
  SSP::internal::Mesh_indexing<Mesh> idx(m);
  SSP::internal::Face_geometry<Mesh, decltype(m.points())> geo(idx, m.points());
  double worst = 0.;
  std::size_t checked = 0;
  for(Face f : faces(m))
  {
    int sharp_edges = 0;
    for(auto h : CGAL::halfedges_around_face(halfedge(f, m), m)) sharp_edges += get(p.sharp, edge(h, m));
    if(sharp_edges != 1) continue;
    for(auto h : CGAL::halfedges_around_face(halfedge(f, m), m))
    {
      if(!get(p.sharp, edge(h, m))) continue;
      const double d = get(p.angle, f) - geo.halfedge_angle[idx.h(h)];
      const double r = std::remainder(d, M_PI / 2);
      worst = (std::max)(worst, std::abs(r));
      ++checked;
    }
  }
  EXPECT_GT(checked, 500u);
  EXPECT_LT(worst, 1e-9);
}

TEST(Cut_graph, generated_meshes_are_cut_into_one_disk)
{
  {
    Mesh m;
    ssp_test::make_cube(m, 4);
    Pipeline p(m, Pipeline::Space);
    expect_valid_cut(p, "cube");
  }
  {
    Mesh m;
    ssp_test::make_torus(m, 6., 1., 120, 20);
    Pipeline p(m, Pipeline::Space);
    expect_valid_cut(p, "torus");
    EXPECT_GT(p.cut_stats.loop_edges, 0u);
  }
  {
    Mesh m;
    ssp_test::make_torus(m, 3., 1., 60, 20);
    Pipeline p(m, Pipeline::Space);
    expect_valid_cut(p, "fat torus");
  }
  {
    Mesh m;
    ssp_test::make_square(m, 10);
    Pipeline p(m, Pipeline::Space);
    expect_valid_cut(p, "square");
    EXPECT_EQ(p.cut_stats.seam_edges, 0u);  // a disk whose cones are on the boundary needs no cut
  }
  {
    Mesh m;
    ssp_test::make_cylinder(m, 30, 10);
    Pipeline p(m, Pipeline::Space);
    expect_valid_cut(p, "cylinder");
    EXPECT_GT(p.cut_stats.seam_edges, 0u);  // the two boundary loops must be joined
  }
}

TEST(Cut_graph, demo_meshes_are_cut_into_one_disk_with_exact_seamless_space)
{
  expect_disk_cuts(demo_dir, {"eight.off", "helmet.off", "couplingdown.off", "elephant.off", "knot1.off", "holes.off",
                              "mech-holes-shark.off", "fandisk.off", "cheese.off"});
}

TEST(Cut_graph, shared_meshes_cut_into_one_disk_with_exact_seamless_space)
{
  if(!have_shared()) GTEST_SKIP();
  // genus 0 to 133, closed and with up to 11 boundary loops, under 40k faces
  expect_disk_cuts(shared_dir, {"eight.off", "helmet.off", "hand_lowres.obj", "sh1.stl", "couplingdown.off", "torus.obj",
                                "elephant.off", "knot1.off", "holes.off", "fertility.off", "mech-holes-shark.off",
                                "fandisk.off", "cheese.off", "camelhead.off", "holes3.obj", "beetle.off", "boot.obj"});
}

TEST(Seamless_space, matches_cgal_seam_mesh)
{
  Mesh m;
  ssp_test::make_torus(m, 3., 1., 30, 12);
  Pipeline p(m, Pipeline::Space);
  ASSERT_EQ(p.space_code, SSP::OK);
  typedef CGAL::Seam_mesh<Mesh, Mesh::Property_map<Edge, bool>, Mesh::Property_map<Vertex, bool>> Seam_mesh;
  auto sem = m.add_property_map<Edge, bool>("e:sm_seam", false).first;
  auto svm = m.add_property_map<Vertex, bool>("v:sm_seam", false).first;
  Seam_mesh sm(m, sem, svm);
  EXPECT_EQ(SSP::add_seams(sm, m, p.seam), p.cut_stats.seam_edges);
  EXPECT_EQ(num_vertices(sm), p.space.wedge_count());
  // two corners are the same Seam_mesh vertex exactly when they are the same wedge
  std::map<std::size_t, Seam_mesh::vertex_descriptor> seen;
  for(auto h : halfedges(m))
  {
    if(is_border(h, m)) continue;
    const auto v = target(Seam_mesh::halfedge_descriptor(h), sm);
    auto it = seen.find(p.space.wedge(h));
    if(it == seen.end()) seen[p.space.wedge(h)] = v;
    else EXPECT_TRUE(it->second == v);
  }
  EXPECT_EQ(seen.size(), p.space.wedge_count());
}

TEST(Seamless_space, rejects_cuts_that_are_not_a_disk_or_miss_a_cone)
{
  {
    Mesh m;
    ssp_test::make_torus(m, 6., 1., 60, 12);
    Pipeline p(m, Pipeline::Field, false);
    SSP::Seamless_space<Mesh> space;
    EXPECT_EQ(space.build(m, p.seam, p.angle, p.matching), SSP::ERROR_NOT_A_TOPOLOGICAL_DISK);  // no cut
    EXPECT_NE(space.message().find("Euler"), std::string::npos);
  }
  {
    Mesh m;
    ssp_test::make_cube(m, 3);
    Pipeline p(m, Pipeline::Field, true);
    // one cut edge makes the cube a disk, but seven cones are off the cut
    put(p.seam, *edges(m).begin(), true);
    SSP::Seamless_space<Mesh> space;
    EXPECT_EQ(space.build(m, p.seam, p.angle, p.matching), SSP::ERROR_WRONG_PARAMETER);
  }
}

TEST(Seamless_space, frames_glue_exactly_on_the_cube)
{
  // On the cube the field is parallel on each face and every face can be mapped by its frame
  // exactly: the per-face maps J = A_f must be compatible with the seam rotations. Check it
  // across every seam edge: the edge's UV vector by the frame on one side, rotated, equals
  // the one on the other side.
  Mesh m;
  ssp_test::make_cube(m, 3);
  Pipeline p(m, Pipeline::Space);
  ASSERT_EQ(p.space_code, SSP::OK);
  SSP::internal::Mesh_indexing<Mesh> idx(m);
  SSP::internal::Face_geometry<Mesh, decltype(m.points())> geo(idx, m.points());
  std::size_t checked = 0;
  for(Edge e : edges(m))
  {
    const auto h = halfedge(e, m), o = opposite(h, m);
    const double len = geo.edge_length[idx.e(e)];
    auto uv = [&](Mesh::Halfedge_index c, double sign) {  // UV vector of edge e seen from face(c)
      const Eigen::Vector2d d = sign * len * Eigen::Vector2d(std::cos(geo.halfedge_angle[idx.h(c)]),
                                                               std::sin(geo.halfedge_angle[idx.h(c)]));
      return Eigen::Vector2d(p.space.frame(idx.f(face(c, m))) * d);
    };
    const Eigen::Vector2d a = uv(h, 1.), b = uv(o, -1.);  // both along source(h) -> target(h)
    if(!get(p.seam, e))
      EXPECT_LT((a - b).norm(), 1e-12 * len);
    else
    {
      // find the seam's rotation from the space's seam list: uv(q2)-uv(p2) = R^k (uv(q1)-uv(p1))
      bool found = false;
      for(const auto& s : p.space.seam_edges())
        if((s.q1 == p.space.wedge(h) && s.p1 == p.space.wedge(prev(h, m))) ||
           (s.q1 == p.space.wedge(o) && s.p1 == p.space.wedge(prev(o, m))))
        {
          const bool same = (s.q1 == p.space.wedge(h));
          const Eigen::Vector2d d1 = same ? a : -b, d2 = same ? b : -a;
          const Eigen::Matrix2d R = SSP::quarter_turn_rotation(s.rotation);
          EXPECT_LT((d2 - R * d1).norm(), 1e-12 * len);
          found = true;
          ++checked;
          break;
        }
      EXPECT_TRUE(found);
    }
  }
  EXPECT_GT(checked, 0u);
}

// A torus whose only cones are one of index +1 and one of index -1 has no seamless map
// (Izmestiev, Kusner, Rote, Springborn and Sullivan 2013): compute_matchings_and_cones()
// cancels such a pair along a shortest path between the two cones when the cone-free field
// left has trivial holonomy, and touches no other configuration.
TEST(Cross_field, lone_cone_pair_on_a_torus_is_cancelled)
{
  {
    // the smoothest field of this torus has exactly two cones, +1 on the outer equator and
    // -1 on the inner one, six rings apart
    Mesh m;
    ssp_test::make_torus(m, 6., 1., 60, 12);
    Pipeline p(m, Pipeline::Field, false);
    // the pipeline normalizes the points first: its field of this torus has its two cones
    // elsewhere, where the shortest path between them leaves holonomy; the pair is cancelled
    // along that path turned around a generator loop of the torus
    EXPECT_EQ(p.field_stats.cancelled_torus_cone_pairs, 1u);
    EXPECT_EQ(p.field_stats.cones, 0u);
    EXPECT_EQ(p.field_stats.index_sum, 0);
    // the functions themselves on the points as they are
    SSP::Cross_field_statistics fs;
    ASSERT_EQ(SSP::compute_cross_field(m, p.sharp, p.angle, SSP::Cross_field_options(), &fs), SSP::OK);
    ASSERT_EQ(SSP::compute_matchings_and_cones(m, p.angle, p.matching, p.cone, &fs), SSP::OK);
    EXPECT_EQ(fs.cancelled_torus_cone_pairs, 1u);
    EXPECT_EQ(fs.cancelled_cone_pairs, 0u);
    EXPECT_EQ(fs.cones, 0u);
    EXPECT_EQ(fs.index_sum, 0);
    // trivial holonomy: the faces of the whole torus comb consistently (no cut needed)
    SSP::internal::Mesh_indexing<Mesh> idx(m);
    std::vector<int> comb(num_faces(m), -1);
    std::vector<std::size_t> stack(1, 0);
    comb[0] = 0;
    bool consistent = true;
    while(!stack.empty())
    {
      const std::size_t fi = stack.back();
      stack.pop_back();
      for(auto h : CGAL::halfedges_around_face(halfedge(idx.face_list[fi], m), m))
      {
        const int k = get(p.matching, edge(h, m));
        const int signed_k = idx.is_canonical(h) ? k : -k;
        const std::size_t gi = idx.f(face(opposite(h, m), m));
        const int r = (((comb[fi] - signed_k) % 4) + 4) % 4;
        if(comb[gi] < 0) { comb[gi] = r; stack.push_back(gi); }
        else consistent = consistent && comb[gi] == r;
      }
    }
    EXPECT_TRUE(consistent);
  }
  {
    // cone free by itself, and a torus with more cones: nothing to do
    Mesh thin, fat;
    ssp_test::make_torus(thin, 6., 1., 120, 20);
    Pipeline p(thin, Pipeline::Field, false);
    EXPECT_EQ(p.field_stats.cancelled_torus_cone_pairs, 0u);
    EXPECT_EQ(p.field_stats.cones, 0u);
    ssp_test::make_torus(fat, 3., 1., 60, 20);
    Pipeline q(fat, Pipeline::Field, false);
    EXPECT_EQ(q.field_stats.cancelled_torus_cone_pairs, 0u);
    EXPECT_GT(q.field_stats.cones, 2u);
  }
  {
    // CGAL's hole.off (a cube with a square tunnel, genus 1): 16 cones at the corners, 7
    // adjacent pairs cancelled, the last pair (two edges apart) by the torus rule
    Mesh m;
    ASSERT_EQ(SSP::read_triangle_mesh(demo_dir + "/hole.off", m), SSP::OK);
    Pipeline p(m, Pipeline::Field, true);
    EXPECT_EQ(p.field_stats.cancelled_cone_pairs, 7u);
    EXPECT_EQ(p.field_stats.cancelled_torus_cone_pairs, 1u);
    EXPECT_EQ(p.field_stats.cones, 0u);
  }
  {
    // the cube (genus 0, 8 cones) is left alone
    Mesh m;
    ssp_test::make_cube(m, 3);
    Pipeline p(m, Pipeline::Field, true);
    EXPECT_EQ(p.field_stats.cancelled_torus_cone_pairs, 0u);
    EXPECT_EQ(p.field_stats.cones, 8u);
  }
}

// merge_nearby_cones() turns the field by a quarter across each path edge and then spreads that
// over the faces whose angle it may change: not those with a feature edge (their alignment is
// exact). On an edge between two such faces the quarter turn stays a jump of the field against
// its matching; two paths on one such edge made it 180 degrees: cheese.off at the pipeline's
// quad-scale length (1.5 quad sizes of 1000 quads), nearly every face next to a feature edge,
// merged 211 pairs along its feature curves and left 71 such edges with their matching changed
// by a half turn (78 edges 180 degrees off), the layout's Poisson targets folded there and two
// vertices wound a full turn wrong (design note 51). Now such an
// edge takes one path at most: no edge between two fixed faces has its matching changed by a
// half turn, and pairs are still merged (202 of the 211).
TEST(Cross_field, merge_paths_cross_an_edge_between_fixed_faces_once)
{
  Mesh m;
  std::string msg;
  ASSERT_EQ(SSP::read_triangle_mesh(demo_dir + "/cheese.off", m, SSP::Read_options(), nullptr, &msg), SSP::OK) << msg;
  auto sharp = m.add_property_map<Edge, bool>("e:sharp", false).first;
  auto angle = m.add_property_map<Face, double>("f:angle", 0.).first;
  auto matching = m.add_property_map<Edge, int>("e:matching", 0).first;
  auto cone = m.add_property_map<Vertex, int>("v:cone", 0).first;
  ASSERT_GT(SSP::detect_sharp_edges(m, 60., sharp), 0u);
  SSP::Cross_field_options fo;
  fo.align_to_features = true;
  ASSERT_EQ(SSP::compute_cross_field(m, sharp, angle, fo), SSP::OK);
  SSP::Cross_field_statistics st;
  ASSERT_EQ(SSP::compute_matchings_and_cones(m, angle, matching, cone, &st, true, 2), SSP::OK);
  std::vector<int> matching_before;
  for(Edge e : edges(m)) matching_before.push_back(get(matching, e));
  double area = 0.;
  for(Face f : faces(m))
  {
    const auto h = halfedge(f, m);
    area += std::sqrt(CGAL::squared_area(m.point(source(h, m)), m.point(target(h, m)), m.point(target(next(h, m), m))));
  }
  SSP::Cone_merge_report mr;
  ASSERT_EQ(SSP::merge_nearby_cones(m, angle, matching, cone, sharp, 0., &mr, 1.5 * std::sqrt(area / 1000.)), SSP::OK);
  // the faces merge_nearby_cones() keeps: those with a feature edge (cheese.off is closed)
  std::vector<char> fixed(num_faces(m), 0);
  for(Edge e : edges(m))
    if(get(sharp, e))
      for(auto h : {halfedge(e, m), opposite(halfedge(e, m), m)}) fixed[std::size_t(face(h, m))] = 1;
  std::size_t between_fixed = 0, quarter = 0, half = 0, i = 0;
  for(Edge e : edges(m))
  {
    const int change = ((get(matching, e) - matching_before[i++]) % 4 + 4) % 4;
    const auto h = halfedge(e, m);
    if(!fixed[std::size_t(face(h, m))] || !fixed[std::size_t(face(opposite(h, m), m))]) continue;
    ++between_fixed;
    quarter += change == 1 || change == 3;
    half += change == 2;
  }
  std::printf("[merge] cheese.off, features aligned: %zu -> %zu cones, %zu pairs; %zu edges between fixed faces, %zu with "
              "the matching changed by a quarter turn, %zu by a half\n",
              mr.cones_before, mr.cones_after, mr.merged_pairs, between_fixed, quarter, half);
  EXPECT_GT(mr.merged_pairs, 100u);
  EXPECT_GT(between_fixed, 10000u);
  EXPECT_GT(quarter, 0u);
  EXPECT_EQ(half, 0u);
  // the index sum is kept, and the report counts the cones left
  int sum = 0;
  std::size_t cones = 0;
  for(Vertex v : vertices(m)) { sum += get(cone, v); cones += get(cone, v) != 0; }
  EXPECT_EQ(sum, st.index_sum);
  EXPECT_EQ(cones, mr.cones_after);
}

// The post-processing of the curvature-aligned field (paper, Fig. 11): nearby cones of opposite
// signs are cancelled, the index sum is kept, the result's matchings give back its cones, and no
// pair within the distance is left (a second merge does nothing).
TEST(Cross_field, nearby_opposite_cones_of_a_curvature_field_are_merged)
{
  Mesh m;
  SSP::Read_report report;
  std::string msg;
  ASSERT_EQ(SSP::read_triangle_mesh(demo_dir + "/elephant.off", m, SSP::Read_options(), &report, &msg), SSP::OK) << msg;
  auto sharp = m.add_property_map<Edge, bool>("e:sharp", false).first;
  auto angle = m.add_property_map<Face, double>("f:angle", 0.).first;
  auto matching = m.add_property_map<Edge, int>("e:matching", 0).first;
  auto cone = m.add_property_map<Vertex, int>("v:cone", 0).first;
  SSP::Cross_field_options fo;
  fo.curvature_alignment_weight = 1.;
  ASSERT_EQ(SSP::compute_cross_field(m, sharp, angle, fo), SSP::OK);
  SSP::Cross_field_statistics st;
  ASSERT_EQ(SSP::compute_matchings_and_cones(m, angle, matching, cone, &st), SSP::OK);
  const int sum = st.index_sum;
  // a copy without merging, to compare
  std::vector<double> angle_before;
  for(Face f : faces(m)) angle_before.push_back(get(angle, f));
  SSP::Cone_merge_report mr;
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_EQ(SSP::merge_nearby_cones(m, angle, matching, cone, sharp, 0.05, &mr), SSP::OK);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("[merge] elephant curvature field: %zu -> %zu cones, %zu pairs, longest path %.3f, max residual %.3f, "
              "%zu edges rounding differently, %.3f s\n", mr.cones_before, mr.cones_after, mr.merged_pairs, mr.longest_path,
              mr.max_angle_residual, mr.edges_rounding_differently, seconds);
  EXPECT_EQ(mr.cones_before, st.cones);
  EXPECT_GT(mr.merged_pairs, 0u);
  EXPECT_LT(mr.cones_after, mr.cones_before);
  EXPECT_LE(mr.longest_path, 0.05);
  int sum_after = 0;
  std::size_t cones_after = 0;
  for(Vertex v : vertices(m)) { sum_after += get(cone, v); cones_after += get(cone, v) != 0; }
  EXPECT_EQ(sum_after, sum);
  EXPECT_EQ(cones_after, mr.cones_after);
  // the matchings give back the cones
  auto check = m.add_property_map<Vertex, int>("v:check", 0).first;
  ASSERT_EQ(SSP::compute_cone_indices(m, angle, matching, check), SSP::OK);
  for(Vertex v : vertices(m)) EXPECT_EQ(get(check, v), get(cone, v));
  // angles in [-pi/4, pi/4]; the field far from the merged pairs is (nearly) unchanged
  std::size_t i = 0, unchanged = 0;
  for(Face f : faces(m))
  {
    EXPECT_LE(std::abs(get(angle, f)), M_PI / 4. + 1e-12);
    unchanged += std::abs(get(angle, f) - angle_before[i++]) < 0.05;
  }
  EXPECT_GT(unchanged, num_faces(m) / 2);
  // nothing left to merge; a distance of 0 merges nothing
  SSP::Cone_merge_report again;
  ASSERT_EQ(SSP::merge_nearby_cones(m, angle, matching, cone, sharp, 0.05, &again), SSP::OK);
  EXPECT_EQ(again.merged_pairs, 0u);
  // a larger distance may merge more, and keeps the invariants
  ASSERT_EQ(SSP::merge_nearby_cones(m, angle, matching, cone, sharp, 0.5, &again), SSP::OK);
  EXPECT_EQ(again.cones_before, mr.cones_after);
  ASSERT_EQ(SSP::compute_cone_indices(m, angle, matching, check), SSP::OK);
  sum_after = 0;
  for(Vertex v : vertices(m)) { EXPECT_EQ(get(check, v), get(cone, v)); sum_after += get(cone, v); }
  EXPECT_EQ(sum_after, sum);
}
