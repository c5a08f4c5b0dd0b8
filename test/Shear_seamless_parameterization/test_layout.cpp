// Initial layout (Poisson + untangling) and the Newton optimizer on real and generated meshes.

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/copy_face_graph.h>

#include <CGAL/Shear_seamless_parameterization/Cross_field.h>
#include <CGAL/Shear_seamless_parameterization/Cut_graph.h>
#include <CGAL/Shear_seamless_parameterization/Energies/MIPS_energy.h>
#include <CGAL/Shear_seamless_parameterization/Energies/Shear_energy.h>
#include <CGAL/Shear_seamless_parameterization/Energies/Smoothness_energy.h>
#include <CGAL/Shear_seamless_parameterization/Energies/Symmetric_Dirichlet_energy.h>
#include <CGAL/Shear_seamless_parameterization/IO/read_triangle_mesh.h>
#include <CGAL/Shear_seamless_parameterization/Initial_layout.h>
#include <CGAL/Shear_seamless_parameterization/Newton_optimizer.h>
#include <CGAL/Shear_seamless_parameterization/Seamless_space.h>
#include <CGAL/Shear_seamless_parameterization/Subspace_problem.h>
#include <CGAL/Shear_seamless_parameterization/distortion.h>
#include <CGAL/Shear_seamless_parameterization/parameterize.h>
#include <CGAL/Shear_seamless_parameterization/parameterize_components.h>

#include "generated_meshes.h"
#include "pipeline_fixture.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <fstream>
#include <memory>

namespace SSP = CGAL::Shear_seamless_parameterization;
typedef CGAL::Simple_cartesian<double> Kernel;
typedef CGAL::Surface_mesh<Kernel::Point_3> Mesh;
typedef Mesh::Vertex_index Vertex;
typedef Mesh::Edge_index Edge;
typedef Mesh::Face_index Face;

namespace {

using ssp_test::have_shared;
const std::string shared_dir = ssp_test::shared_dir();

// the pipeline up to the initial layout, with the names the tests below use
struct Layout_run : ssp_test::Pipeline
{
  SSP::Cross_field_statistics& field;
  SSP::Initial_layout_statistics& stats;
  SSP::Error_code& code;
  explicit Layout_run(Mesh& mesh)
    : ssp_test::Pipeline(mesh, ssp_test::Pipeline::Layout), field(field_stats), stats(layout_stats), code(layout_code)
  {
    EXPECT_EQ(space_code, SSP::OK) << space.message();
  }
};

} // namespace

TEST(Initial_layout, cube_layout_is_exactly_the_frames)
{
  Mesh m;
  ssp_test::make_cube(m, 4);
  Layout_run r(m);
  ASSERT_EQ(r.code, SSP::OK);
  EXPECT_EQ(r.stats.flipped_after_poisson, 0u);
  const Eigen::VectorXd x = r.problem->x(r.y);
  for(std::size_t i = 0; i < r.problem->face_count(); ++i)
    EXPECT_LT((r.problem->jacobian(i, x) - r.problem->frame(i)).norm(), 1e-9);
  const SSP::Layout_check c = SSP::check_layout(m, *r.problem, x, r.cone);
  EXPECT_EQ(c.flipped_faces, 0u);
  EXPECT_EQ(c.angle_sum_failures, 0u);
}

namespace {

// the initial layout of every listed mesh: locally injective (exact predicate), seamless, and
// without wound vertices
void expect_injective_layouts(const std::vector<std::string>& files)
{
  std::printf("| mesh | #faces | #cones | flipped after Poisson | after stiffening (rounds) | after untangling | angle-sum failures | Poisson+stiffening s | untangling s |\n|---|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for(const std::string& file : files)
  {
    const std::string f = file.substr(file.find_last_of('/') + 1);
    Mesh m;
    ASSERT_EQ(SSP::read_triangle_mesh(file, m), SSP::OK) << file;
    Layout_run r(m);
    const Eigen::VectorXd x = r.problem->x(r.y);
    const SSP::Layout_check c = SSP::check_layout(m, *r.problem, x, r.cone);
    std::printf("| %s | %zu | %zu | %zu | %zu (%d) | %zu | %zu | %.3f | %.3f |\n", f.c_str(), std::size_t(num_faces(m)), r.field.cones,
                r.stats.flipped_after_poisson, r.stats.flipped_after_stiffening, r.stats.stiffening_rounds,
                r.stats.flipped_after_untangling, c.angle_sum_failures,
                r.stats.poisson_seconds, r.stats.untangling_seconds);
    EXPECT_EQ(r.code, SSP::OK) << f;
    EXPECT_EQ(c.flipped_faces, 0u) << f;             // exact predicate
    EXPECT_LT(r.stats.seam_residual, 1e-12) << f;
    // cheese.off (genus 133, 1310 cones) too, since the stiffening of design note 42 (it had up
    // to 20); with the options for quads too since note 51 (QuadPipeline.CheeseKeepsItsWindingsWithTheQuadOptions)
    EXPECT_EQ(c.angle_sum_failures, 0u) << f;
  }
}

} // namespace

TEST(Initial_layout, demo_meshes_under_40k_faces)
{
  std::vector<std::string> files;
  for(const char* f : {"eight.off", "helmet.off", "elk.off", "couplingdown.off", "elephant.off", "knot1.off", "holes.off",
                       "mech-holes-shark.off", "fandisk.off", "mannequin-devil.off"})
    files.push_back(ssp_test::demo_dir() + "/" + f);
  expect_injective_layouts(files);
}

// the meshes of the README's tables that are not in CGAL's demo data, and cheese.off (in the
// demo data; its layout took over a minute before design note 28, 6 s now)
TEST(Initial_layout, shared_meshes_under_40k_faces)
{
  if(!have_shared()) GTEST_SKIP();
  std::vector<std::string> files;
  for(const char* f : {"hand_lowres.obj", "spot_low_resolution.obj", "sh1.stl", "torus.obj", "rocker-arm2500.obj",
                       "fertility.off", "decimated-max.obj", "cup_input_simple_10000.off", "camelhead.off", "holes3.obj",
                       "beetle.off", "boot.obj"})
    files.push_back(shared_dir + "/" + f);
  files.push_back(ssp_test::demo_dir() + "/cheese.off");
  expect_injective_layouts(files);
}

// Initial_layout_options::untangling_mu: with the old 0.1 the global untangling of man.off
// (CGAL's demo data, 35k faces, 337 cones) unfolds the faces it folds on the way around the
// wrong points: cones whose one-ring wraps a full turn short next to ordinary vertices wrapped
// twice; with the default 0.01 it keeps every winding. Out of (0, 1): refused with a name.
// Parameterization_report::wound_vertices is checked against the angle sums of the corner UVs
// written (cheese.off with the options for quads, the mesh of that check before design note
// 51, has no wound vertex now).
TEST(Initial_layout, untangling_mu_keeps_the_windings)
{
  Mesh m;
  ASSERT_EQ(SSP::read_triangle_mesh(ssp_test::demo_dir() + "/man.off", m), SSP::OK);
  // the interior vertices of the written map whose UV angle sum is not the cone angle of
  // "v:cone_index": what Parameterization_report::wound_vertices counts
  std::size_t recounted = 0;
  auto run = [&](double mu, SSP::Parameterization_report& report) {
    Mesh copy = m;
    auto uv = copy.add_property_map<Mesh::Halfedge_index, Kernel::Point_2>("h:uv").first;
    SSP::Parameterization_options o;
    o.optimize = false;  // the foldover-free optimization keeps the layout's windings
    o.layout.untangling_mu = mu;
    const SSP::Error_code code = SSP::parameterize(copy, uv, o, &report);
    recounted = 0;
    const auto cones = copy.property_map<Vertex, int>("v:cone_index");
    if(code == SSP::OK && cones.second)
      for(Vertex v : vertices(copy))
      {
        if(is_border(v, copy)) continue;
        double sum = 0.;
        for(auto h : CGAL::halfedges_around_target(v, copy))
        {
          const auto p = uv[h], a = uv[next(h, copy)], b = uv[prev(h, copy)];
          const auto x = a - p, y = b - p;
          sum += std::atan2(x.x() * y.y() - x.y() * y.x(), x * y);
        }
        recounted += std::abs(sum - 2. * M_PI * (1. - get(cones.first, v) / 4.)) > 1e-6;
      }
    return code;
  };
  SSP::Parameterization_report old_mu, new_mu;
  EXPECT_EQ(SSP::Initial_layout_options().untangling_mu, 0.01);
  ASSERT_EQ(run(0.1, old_mu), SSP::OK) << old_mu.message;
  EXPECT_EQ(old_mu.wound_vertices, recounted);
  ASSERT_EQ(run(0.01, new_mu), SSP::OK) << new_mu.message;
  EXPECT_EQ(recounted, 0u);
  std::printf("man.off: wound vertices %zu with mu 0.1 (%d untangling rounds), %zu with 0.01 (%d)\n", old_mu.wound_vertices,
              old_mu.layout.untangling_rounds, new_mu.wound_vertices, new_mu.layout.untangling_rounds);
  EXPECT_EQ(old_mu.flipped_faces, 0u);
  EXPECT_GT(old_mu.wound_vertices, 0u);
  EXPECT_EQ(new_mu.flipped_faces, 0u);
  EXPECT_EQ(new_mu.wound_vertices, 0u);
  EXPECT_LT(new_mu.layout.untangling_rounds, old_mu.layout.untangling_rounds);
  for(double bad : {0., 1., -0.5, std::nan("")})
  {
    SSP::Parameterization_report r;
    EXPECT_EQ(run(bad, r), SSP::ERROR_WRONG_PARAMETER);
    EXPECT_NE(r.message.find("untangling_mu"), std::string::npos) << r.message;
  }
}

TEST(Newton_optimizer, energy_decreases_and_maps_stay_injective)
{
  Mesh m;
  ssp_test::make_torus(m, 3., 1., 60, 20);
  Layout_run r(m);
  ASSERT_EQ(r.code, SSP::OK);
  typedef SSP::Weighted_sum<SSP::Shear_energy, SSP::Symmetric_Dirichlet_energy> Energy;
  const Energy E({10., 1.});
  SSP::Newton_optimizer<Energy> newton;
  double previous = SSP::Seamless_objective<Mesh, Energy>(*r.problem, E).energy(r.y);
  bool monotone = true, injective = true;
  Eigen::VectorXd y = r.y;
  const SSP::Newton_report rep = newton.minimize(*r.problem, E, y, [&](const SSP::Newton_iteration& it) {
    monotone = monotone && it.energy <= previous;
    previous = it.energy;
    injective = injective && SSP::count_flipped_faces(*r.problem, r.problem->x(y)) == 0;
    return true;
  });
  EXPECT_EQ(rep.code, SSP::OK);
  EXPECT_GT(rep.iterations, 2);
  EXPECT_TRUE(monotone);
  EXPECT_LT(rep.final_energy, rep.initial_energy);
  const Eigen::VectorXd x = r.problem->x(y);
  EXPECT_EQ(SSP::check_layout(m, *r.problem, x, r.cone).flipped_faces, 0u);
  EXPECT_LT(r.space.seam_residual(x), 1e-12);
}

TEST(Newton_optimizer, flat_square_iso_optimum_is_an_isometry)
{
  Mesh m;
  ssp_test::make_square(m, 8);
  Layout_run r(m);
  ASSERT_EQ(r.code, SSP::OK);
  // start from a distorted but injective map: stretch the Poisson layout
  Eigen::VectorXd y = r.y;
  for(Eigen::Index i = 0; i < y.size(); i += 2) y[i] *= 1.7;
  typedef SSP::Weighted_sum<SSP::Symmetric_Dirichlet_energy> Energy;
  SSP::Newton_optimizer<Energy> newton;
  const SSP::Newton_report rep = newton.minimize(*r.problem, Energy({1.}), y);
  EXPECT_EQ(rep.code, SSP::OK);
  std::vector<Eigen::Matrix2d> J;
  std::vector<double> A;
  const Eigen::VectorXd x = r.problem->x(y);
  for(std::size_t i = 0; i < r.problem->face_count(); ++i)
  {
    J.push_back(r.problem->jacobian(i, x));
    A.push_back(r.problem->triangle(i).area());
  }
  const SSP::Distortion_report d = SSP::measure_distortion(J, A);
  EXPECT_LT(d.theta_stats.max, 1e-3);
  EXPECT_NEAR(d.tau_stats.mean, 1.0, 1e-4);
  EXPECT_NEAR(rep.final_energy, 4.0, 1e-6);
}

namespace {

// iso and iso+shear on each mesh: the shear term lowers theta at least twice for a small rise of tau
void expect_shear_term_lowers_theta(const std::vector<std::string>& files)
{
  std::printf("| mesh | #faces | iso theta | iso tau | iso+shear theta | iso+shear tau | it |\n|---|---:|---:|---:|---:|---:|---:|\n");
  for(const std::string& file : files)
  {
    const std::string f = file.substr(file.find_last_of('/') + 1);
    SSP::Parameterization_report iso, shear;
    for(double w : {0., 10.})
    {
      Mesh m;
      ASSERT_EQ(SSP::read_triangle_mesh(file, m), SSP::OK) << file;
      auto uv = m.add_property_map<Mesh::Halfedge_index, Kernel::Point_2>("h:uv").first;
      SSP::Parameterization_options o;
      o.shear_weight = w;
      SSP::Parameterization_report& r = (w == 0.) ? iso : shear;
      ASSERT_EQ(SSP::parameterize(m, uv, o, &r), SSP::OK) << f << ": " << r.message;
      EXPECT_EQ(r.flipped_faces, 0u) << f;
      EXPECT_LT(r.seam_residual, 1e-12) << f;
      // the energy decreased monotonically
      double previous = r.newton.initial_energy;
      for(const auto& it : r.newton.history)
      {
        EXPECT_LE(it.energy, previous) << f;
        previous = it.energy;
      }
    }
    std::printf("| %s | %zu | %.2f | %.3f | %.2f | %.3f | %d |\n", f.c_str(), iso.topology.faces, iso.distortion.theta_stats.mean,
                iso.distortion.tau_stats.mean, shear.distortion.theta_stats.mean, shear.distortion.tau_stats.mean,
                shear.newton.iterations);
    EXPECT_LT(shear.distortion.theta_stats.mean, 0.5 * iso.distortion.theta_stats.mean) << f;
    EXPECT_LT(shear.distortion.tau_stats.mean, 1.15 * iso.distortion.tau_stats.mean) << f;
  }
}

} // namespace

TEST(Parameterize, shear_term_lowers_theta_on_demo_meshes)
{
  std::vector<std::string> files;
  for(const char* f : {"elephant.off", "fandisk.off", "knot1.off"}) files.push_back(ssp_test::demo_dir() + "/" + f);
  expect_shear_term_lowers_theta(files);
}

TEST(Parameterize, shared_shear_term_lowers_theta_on_camelhead)
{
  if(!have_shared()) GTEST_SKIP();
  expect_shear_term_lowers_theta({shared_dir + "/camelhead.off"});
}

TEST(Parameterize, bad_input_gives_a_clear_error)
{
  Mesh m;
  ssp_test::make_square(m, 2);
  Mesh other;
  ssp_test::make_square(other, 2, 0.5);
  for(auto v : vertices(other)) other.point(v) = Kernel::Point_3(other.point(v).x() + 5, other.point(v).y(), 0);
  CGAL::copy_face_graph(other, m);  // two components
  auto uv = m.add_property_map<Mesh::Halfedge_index, Kernel::Point_2>("h:uv").first;
  SSP::Parameterization_report r;
  EXPECT_EQ(SSP::parameterize(m, uv, SSP::Parameterization_options(), &r), SSP::ERROR_MULTIPLE_COMPONENTS);
  EXPECT_NE(r.message.find("2 components"), std::string::npos) << r.message;
}


TEST(Seamless_problem, smoothness_hinges_vanish_on_the_exact_cube_layout_and_match_finite_differences)
{
  Mesh m;
  ssp_test::make_cube(m, 3);
  Layout_run r(m);
  ASSERT_EQ(r.code, SSP::OK);
  // the same space with hinges
  SSP::Seamless_problem<Mesh> pb(m, r.space, true);
  EXPECT_EQ(pb.hinge_count(), num_edges(m));
  typedef SSP::Weighted_sum<SSP::Shear_energy, SSP::Smoothness_energy> Energy;
  // the Poisson layout of the cube is J = A on every face: the transported Jacobians agree
  // across every edge, seams included (this checks R_kappa and the seam rotations R_m)
  const SSP::Seamless_objective<Mesh, Energy> smoothness_only(pb, Energy({0., 1.}));
  EXPECT_LT(smoothness_only.energy(r.y), 1e-20);
  // assembled gradient in y against central differences, at a perturbed point
  const Energy E({10., 1.});
  Eigen::VectorXd y = r.y;
  for(Eigen::Index i = 0; i < y.size(); ++i) y[i] += 0.01 * std::sin(1.7 * double(i));
  Eigen::VectorXd g;
  SSP::Seamless_problem<Mesh>::Matrix H;
  SSP::Seamless_objective<Mesh, Energy> objective(pb, E);
  objective.evaluate(y, g, H, SSP::Eigenvalue_filter::Clamp, 0.);
  double worst = 0.;
  for(Eigen::Index i = 0; i < y.size(); i += 3)
  {
    Eigen::VectorXd a = y, b = y;
    a[i] += 1e-6;
    b[i] -= 1e-6;
    worst = (std::max)(worst, std::abs((objective.energy(a) - objective.energy(b)) / 2e-6 - g[i]));
  }
  EXPECT_LT(worst, 1e-6 * (1. + g.norm()));
  // and Newton drives the smoothness back to zero from there
  SSP::Newton_optimizer<Energy> newton;
  const SSP::Newton_report rep = newton.minimize(pb, E, y);
  EXPECT_EQ(rep.code, SSP::OK);
  EXPECT_LT(rep.final_energy, 1e-12);
}

namespace {

// a few Newton iterations of 10 shear + iso with the default LDLT traits and with `Other`:
// the iterates must agree
template <class Other>
void expect_same_iterates_as_ldlt()
{
  Mesh m;
  ssp_test::make_torus(m, 3., 1., 40, 14);
  Layout_run r(m);
  ASSERT_EQ(r.code, SSP::OK);
  typedef SSP::Weighted_sum<SSP::Shear_energy, SSP::Symmetric_Dirichlet_energy> Energy;
  const Energy E({10., 1.});
  SSP::Newton_options o;
  o.max_iterations = 5;
  o.energy_tolerance = 0.;
  Eigen::VectorXd y1 = r.y, y2 = r.y;
  SSP::Newton_optimizer<Energy, SSP::Eigen_LDLT_solver_traits> a(o);
  SSP::Newton_optimizer<Energy, Other> b(o);
  const auto ra = a.minimize(*r.problem, E, y1);
  const auto rb = b.minimize(*r.problem, E, y2);
  EXPECT_EQ(ra.iterations, rb.iterations);
  EXPECT_LT((y1 - y2).norm(), 1e-8 * y1.norm());
  EXPECT_NEAR(ra.final_energy, rb.final_energy, 1e-10 * std::abs(ra.final_energy));
}

} // namespace

#if defined(CGAL_SSP_USE_CHOLMOD)
TEST(Newton_optimizer, cholmod_and_ldlt_give_the_same_iterates)
{
  expect_same_iterates_as_ldlt<SSP::Cholmod_solver_traits<>>();
  expect_same_iterates_as_ldlt<SSP::Cholmod_solver_traits<SSP::Cholmod_ordering::METIS>>();
  expect_same_iterates_as_ldlt<SSP::Cholmod_solver_traits<SSP::Cholmod_ordering::AMD>>();
}

// The traits' calls run single-threaded by default (OpenMP regions and OpenBLAS kernels on the
// calling thread) and restore the process's settings after; `set_single_threaded(false)` leaves
// the threads alone. Both give the same iterates. The setup installs OpenBLAS (pthreads) and
// CHOLMOD links libgomp: both controls must be found.
TEST(Cholmod_solver_traits, single_threaded_calls_restore_the_thread_settings)
{
  struct Threaded : SSP::Cholmod_solver_traits<SSP::Cholmod_ordering::METIS>
  {
    Threaded() { set_single_threaded(false); }
  };
  expect_same_iterates_as_ldlt<Threaded>();
  namespace I = SSP::internal;
  const I::Thread_controls& c = I::Thread_controls::instance();
  ASSERT_TRUE(c.has_openblas());
  ASSERT_TRUE(c.has_openmp());
  const int blas_original = I::openblas_threads(), levels_original = I::openmp_max_active_levels();
  // settings a caller may have, other than the defaults
  c.openblas_set_num_threads(3);
  c.omp_set_max_active_levels(2);
  ASSERT_EQ(I::openblas_threads(), 3);
  ASSERT_EQ(I::openmp_max_active_levels(), 2);
  Eigen::SparseMatrix<double> A(2000, 2000);
  A.setIdentity();
  SSP::Cholmod_solver_traits<> single;
  EXPECT_TRUE(single.single_threaded());
  ASSERT_TRUE(single.analyze_pattern(A));
  ASSERT_TRUE(single.factorize(A));
  EXPECT_EQ(single.blas_threads_of_last_factorization(), 1);
  EXPECT_EQ(I::openblas_threads(), 3);
  EXPECT_EQ(I::openmp_max_active_levels(), 2);
  Threaded threaded;
  EXPECT_FALSE(threaded.single_threaded());
  ASSERT_TRUE(threaded.analyze_pattern(A));
  ASSERT_TRUE(threaded.factorize(A));
  EXPECT_EQ(threaded.blas_threads_of_last_factorization(), 3);
  {
    I::Single_threaded_blas_scope scope;
    EXPECT_EQ(I::openblas_threads(), 1);
    EXPECT_EQ(I::openmp_max_active_levels(), 0);
    {
      I::Single_threaded_blas_scope nested;  // already single: restores nothing of its own
      EXPECT_EQ(I::openblas_threads(), 1);
    }
    EXPECT_EQ(I::openblas_threads(), 1);
    EXPECT_EQ(I::openmp_max_active_levels(), 0);
    I::Single_threaded_blas_scope inactive(false);
    EXPECT_EQ(I::openblas_threads(), 1);
  }
  EXPECT_EQ(I::openblas_threads(), 3);
  EXPECT_EQ(I::openmp_max_active_levels(), 2);
  c.openblas_set_num_threads(blas_original);
  c.omp_set_max_active_levels(levels_original);
}

// Relaxed supernodes (the default) merge the factor's supernodes into fewer, larger ones with
// explicit zeros: fewer supernodes, more stored entries, the same solution; `false` gives
// CHOLMOD's own amalgamation. Default_solver_traits forwards the setting.
TEST(Cholmod_solver_traits, relaxed_supernodes_are_fewer_and_solve_the_same_system)
{
  // the 5-point Laplacian of a 120 x 120 grid plus the identity (SPD, 14400 unknowns)
  const int n = 120, N = n * n;
  std::vector<Eigen::Triplet<double>> t;
  for(int i = 0; i < n; ++i)
    for(int j = 0; j < n; ++j)
    {
      const int k = i * n + j;
      t.emplace_back(k, k, 5.);
      if(i + 1 < n) t.emplace_back(k + n, k, -1.);
      if(j + 1 < n) t.emplace_back(k + 1, k, -1.);
    }
  Eigen::SparseMatrix<double> A(N, N);
  A.setFromTriplets(t.begin(), t.end());
  Eigen::VectorXd b(N);
  for(int k = 0; k < N; ++k) b[k] = std::sin(0.37 * k) + 0.5;
  SSP::Cholmod_solver_traits<SSP::Cholmod_ordering::METIS> relaxed, own;
  EXPECT_TRUE(relaxed.relaxed_supernodes());
  own.set_relaxed_supernodes(false);
  EXPECT_FALSE(own.relaxed_supernodes());
  EXPECT_EQ(relaxed.supernode_count(), 0u);
  Eigen::VectorXd x_relaxed, x_own;
  ASSERT_TRUE(relaxed.analyze_pattern(A) && relaxed.factorize(A) && relaxed.solve(b, x_relaxed));
  ASSERT_TRUE(own.analyze_pattern(A) && own.factorize(A) && own.solve(b, x_own));
  EXPECT_GT(own.supernode_count(), 0u);
  EXPECT_LT(10 * relaxed.supernode_count(), 8 * own.supernode_count());  // at least 20% fewer
  EXPECT_GT(relaxed.factor_entries(), own.factor_entries());
  EXPECT_LT((A.selfadjointView<Eigen::Lower>() * x_relaxed - b).norm(), 1e-10 * b.norm());
  EXPECT_LT((x_relaxed - x_own).norm(), 1e-10 * x_own.norm());
  const std::size_t relaxed_count = relaxed.supernode_count();
  // the setting applies at the next analysis
  relaxed.set_relaxed_supernodes(false);
  ASSERT_TRUE(relaxed.analyze_pattern(A));
  EXPECT_EQ(relaxed.supernode_count(), own.supernode_count());
  // forwarded by the default traits (which choose CHOLMOD at this size)
  SSP::Default_solver_traits d;
  d.set_relaxed_supernodes(false);
  Eigen::VectorXd x_default;
  ASSERT_TRUE(d.analyze_pattern(A) && d.factorize(A) && d.solve(b, x_default));
  EXPECT_TRUE(d.uses_cholmod());
  EXPECT_EQ(d.supernode_count(), own.supernode_count());
  SSP::Default_solver_traits d_relaxed;
  ASSERT_TRUE(d_relaxed.analyze_pattern(A));
  EXPECT_EQ(d_relaxed.supernode_count(), relaxed_count);
  EXPECT_LT((x_default - x_own).norm(), 1e-10 * x_own.norm());
}

// set_ordering(): the next analysis uses that ordering (last_ordering() says which CHOLMOD
// selected), the factors differ, the solutions do not; Default_solver_traits and the complex
// Cholesky of the layout forward it
TEST(Cholmod_solver_traits, set_ordering_takes_effect_at_the_next_analysis)
{
  const int n = 120, N = n * n;  // the 5-point Laplacian of a 120 x 120 grid plus the identity
  std::vector<Eigen::Triplet<double>> t;
  std::vector<Eigen::Triplet<std::complex<double>>> tc;
  for(int i = 0; i < n; ++i)
    for(int j = 0; j < n; ++j)
    {
      const int k = i * n + j;
      t.emplace_back(k, k, 5.);
      tc.emplace_back(k, k, 5.);
      if(i + 1 < n) { t.emplace_back(k + n, k, -1.); tc.emplace_back(k + n, k, std::complex<double>(-0.6, 0.8)); }
      if(j + 1 < n) { t.emplace_back(k + 1, k, -1.); tc.emplace_back(k + 1, k, -1.); }
    }
  Eigen::SparseMatrix<double> A(N, N);
  A.setFromTriplets(t.begin(), t.end());
  Eigen::VectorXd b(N);
  for(int k = 0; k < N; ++k) b[k] = std::sin(0.37 * k) + 0.5;
  SSP::Cholmod_solver_traits<SSP::Cholmod_ordering::METIS> s;
  EXPECT_EQ(s.ordering(), SSP::Cholmod_ordering::METIS);
  EXPECT_EQ(s.last_ordering(), SSP::Cholmod_ordering::Default);  // no analysis yet
  Eigen::VectorXd x_metis, x_amd;
  ASSERT_TRUE(s.analyze_pattern(A) && s.factorize(A) && s.solve(b, x_metis));
  EXPECT_EQ(s.last_ordering(), SSP::Cholmod_ordering::METIS);
  const std::size_t entries_metis = s.factor_entries();
  s.set_ordering(SSP::Cholmod_ordering::AMD);
  EXPECT_EQ(s.last_ordering(), SSP::Cholmod_ordering::METIS);  // until the next analysis
  ASSERT_TRUE(s.analyze_pattern(A) && s.factorize(A) && s.solve(b, x_amd));
  EXPECT_EQ(s.last_ordering(), SSP::Cholmod_ordering::AMD);
  EXPECT_NE(s.factor_entries(), entries_metis);
  EXPECT_LT((x_amd - x_metis).norm(), 1e-10 * x_metis.norm());
  // CHOLMOD's own choice: AMD on this grid (its fill is not poor enough to try METIS)
  SSP::Cholmod_solver_traits<> own;
  ASSERT_TRUE(own.analyze_pattern(A));
  EXPECT_EQ(own.last_ordering(), SSP::Cholmod_ordering::AMD);
  // the default traits: METIS unless told
  SSP::Default_solver_traits d;
  EXPECT_EQ(d.ordering(), SSP::Cholmod_ordering::METIS);
  ASSERT_TRUE(d.analyze_pattern(A));
  EXPECT_EQ(d.last_ordering(), SSP::Cholmod_ordering::METIS);
  d.set_ordering(SSP::Cholmod_ordering::AMD);
  ASSERT_TRUE(d.analyze_pattern(A));
  EXPECT_EQ(d.last_ordering(), SSP::Cholmod_ordering::AMD);
  // the complex Cholesky (Hermitian, diagonally dominant)
  Eigen::SparseMatrix<std::complex<double>> C(N, N);
  C.setFromTriplets(tc.begin(), tc.end());
  const Eigen::VectorXcd bc = b.cast<std::complex<double>>() * std::complex<double>(1., 0.5);
  Eigen::VectorXcd z_metis, z_amd;
  SSP::internal::Complex_cholesky cc;
  ASSERT_TRUE(cc.analyze_pattern(C) && cc.factorize(C) && cc.solve(bc, z_metis));
  ASSERT_TRUE(cc.uses_cholmod());
  EXPECT_EQ(cc.last_ordering(), SSP::Cholmod_ordering::METIS);
  cc.set_ordering(SSP::Cholmod_ordering::AMD);
  ASSERT_TRUE(cc.analyze_pattern(C) && cc.factorize(C) && cc.solve(bc, z_amd));
  EXPECT_EQ(cc.last_ordering(), SSP::Cholmod_ordering::AMD);
  EXPECT_LT((z_amd - z_metis).norm(), 1e-10 * z_metis.norm());
}
#endif

// The objectives on one Seamless_problem share its Assembly_pattern, and a Subspace_problem
// given another's reduction (same pattern, same N) evaluates bit-identically to one that built
// its own; with another N the shared one is not taken.
TEST(Subspace_problem, shared_reduction_gives_the_same_derivatives)
{
  Mesh m;
  ssp_test::make_torus(m, 3., 1., 20, 8);
  Layout_run r(m);
  ASSERT_EQ(r.code, SSP::OK);
  typedef SSP::Weighted_sum<SSP::Shear_energy, SSP::Symmetric_Dirichlet_energy> Energy;
  SSP::Seamless_objective<Mesh, Energy> a(*r.problem, Energy({10., 1.}));
  SSP::Seamless_objective<Mesh, SSP::Weighted_sum<SSP::Symmetric_Dirichlet_energy>> b(
      *r.problem, SSP::Weighted_sum<SSP::Symmetric_Dirichlet_energy>({1.}));
  EXPECT_EQ(&a.pattern(), &b.pattern());
  EXPECT_EQ(r.problem->assembly_pattern().get(), r.problem->assembly_pattern().get());
  // a subspace: the first two unknowns in the layout's ratio (y1 = c y0), the others free, so
  // that the layout is in it (a point of finite energy)
  const Eigen::Index n = Eigen::Index(r.problem->dimension());
  ASSERT_NE(r.y[0], 0.);
  ASSERT_NE(r.y[1], 0.);
  SSP::Linear_subspace sub;
  std::vector<Eigen::Triplet<double>> t;
  t.emplace_back(0, 0, 1.);
  t.emplace_back(1, 0, r.y[1] / r.y[0]);
  for(Eigen::Index i = 2; i < n; ++i) t.emplace_back(int(i), int(i - 1), 1.);
  sub.N.resize(n, n - 1);
  sub.N.setFromTriplets(t.begin(), t.end());
  sub.free.push_back(0);
  for(Eigen::Index i = 2; i < n; ++i) sub.free.push_back(i);
  SSP::Subspace_problem<SSP::Seamless_objective<Mesh, Energy>> own(a, sub);
  SSP::Subspace_problem<SSP::Seamless_objective<Mesh, Energy>> shared(a, sub, own.reduction());
  EXPECT_EQ(shared.reduction().get(), own.reduction().get());
  const Eigen::VectorXd z = sub.z(r.y);
  Eigen::VectorXd g1, g2;
  Eigen::SparseMatrix<double> H1, H2;
  const double e1 = own.evaluate(z, g1, H1, SSP::Eigenvalue_filter::Clamp, 0.);
  const double e2 = shared.evaluate(z, g2, H2, SSP::Eigenvalue_filter::Clamp, 0.);
  ASSERT_TRUE(std::isfinite(e1));
  EXPECT_EQ(e1, e2);
  EXPECT_EQ((g1 - g2).norm(), 0.);
  EXPECT_EQ(Eigen::MatrixXd(H1 - H2).norm(), 0.);
  EXPECT_GT(H1.norm(), 0.);
  // another N of the same shape (y1 = -c y0): not shared
  SSP::Linear_subspace other = sub;
  other.N.coeffRef(1, 0) = -other.N.coeff(1, 0);
  SSP::Subspace_problem<SSP::Seamless_objective<Mesh, Energy>> refused(a, other, own.reduction());
  EXPECT_NE(refused.reduction().get(), own.reduction().get());
}

// A subspace whose rows of N are long (every y also moves with six shared z's, like wedges
// whose expressions run through many crossing iso-lines): the one-pass plan would be too large,
// the reduction takes two passes through N^T H. Its N^T H N is the dense product's, with the
// projected and the exact Hessian, and a shared reduction gives the same.
TEST(Subspace_problem, two_pass_reduction_of_long_rows_is_the_dense_product)
{
  Mesh m;
  ssp_test::make_torus(m, 3., 1., 30, 10);
  Layout_run r(m);
  ASSERT_EQ(r.code, SSP::OK);
  typedef SSP::Weighted_sum<SSP::Shear_energy, SSP::Symmetric_Dirichlet_energy> Energy;
  SSP::Seamless_objective<Mesh, Energy> objective(*r.problem, Energy({10., 1.}));
  const Eigen::Index n = Eigen::Index(r.problem->dimension()), shared = 6, d = n + shared;
  SSP::Linear_subspace sub;
  std::vector<Eigen::Triplet<double>> t;
  for(Eigen::Index i = 0; i < n; ++i)
  {
    t.emplace_back(int(i), int(shared + i), 1.);
    for(Eigen::Index c = 0; c < shared; ++c) t.emplace_back(int(i), int(c), 0.01 * double((i + 3 * c) % 7) - 0.03);
  }
  sub.N.resize(n, d);
  sub.N.setFromTriplets(t.begin(), t.end());
  sub.N.prune(0.);
  // (no y equals one of the shared z's: `free` lists the others only, z is set directly)
  for(Eigen::Index i = 0; i < n; ++i) sub.free.push_back(i);
  SSP::Subspace_problem<SSP::Seamless_objective<Mesh, Energy>> reduced(objective, sub);
  ASSERT_TRUE(reduced.reduction()->plan.empty());
  ASSERT_FALSE(reduced.reduction()->to_M.empty());
  ASSERT_FALSE(reduced.reduction()->from_M.empty());
  Eigen::VectorXd z = Eigen::VectorXd::Zero(d);
  z.tail(n) = r.y;
  const Eigen::VectorXd y = sub.y(z);
  ASSERT_LT((y - r.y).norm(), 1e-12 * r.y.norm());
  for(SSP::Eigenvalue_filter f : {SSP::Eigenvalue_filter::Clamp, SSP::Eigenvalue_filter::None})
  {
    Eigen::VectorXd g, gy;
    Eigen::SparseMatrix<double> H, Hy;
    const double e = reduced.evaluate(z, g, H, f, 0.);
    const double ey = objective.evaluate(y, gy, Hy, f, 0.);
    ASSERT_TRUE(std::isfinite(e));
    EXPECT_EQ(e, ey);
    const Eigen::MatrixXd Nd(sub.N), Hyd = Eigen::MatrixXd(Hy).selfadjointView<Eigen::Lower>();
    const Eigen::MatrixXd expected = Nd.transpose() * Hyd * Nd;
    const Eigen::MatrixXd got = Eigen::MatrixXd(H).selfadjointView<Eigen::Lower>();
    EXPECT_LT((got - expected).cwiseAbs().maxCoeff(), 1e-11 * expected.cwiseAbs().maxCoeff());
    EXPECT_LT((g - Nd.transpose() * gy).norm(), 1e-12 * (1. + gy.norm()));
    // only the lower triangle is stored
    for(Eigen::Index c = 0; c < H.outerSize(); ++c)
      for(Eigen::SparseMatrix<double>::InnerIterator it(H, c); it; ++it) ASSERT_GE(it.row(), it.col());
  }
  SSP::Subspace_problem<SSP::Seamless_objective<Mesh, Energy>> again(objective, sub, reduced.reduction());
  EXPECT_EQ(again.reduction().get(), reduced.reduction().get());
  Eigen::VectorXd g1, g2;
  Eigen::SparseMatrix<double> H1, H2;
  reduced.evaluate(z, g1, H1, SSP::Eigenvalue_filter::Clamp, 0.);
  again.evaluate(z, g2, H2, SSP::Eigenvalue_filter::Clamp, 0.);
  EXPECT_EQ(Eigen::MatrixXd(H1 - H2).norm(), 0.);
}

TEST(Newton_optimizer, llt_and_default_traits_give_the_same_iterates)
{
  expect_same_iterates_as_ldlt<SSP::Eigen_LLT_solver_traits>();
  expect_same_iterates_as_ldlt<SSP::Default_solver_traits>();
}

TEST(Default_solver_traits, chooses_the_supernodal_factorization_for_large_systems_only)
{
  Eigen::SparseMatrix<double> small(10, 10), large(SSP::Default_solver_traits::threshold(), SSP::Default_solver_traits::threshold());
  small.setIdentity();
  large.setIdentity();
  SSP::Default_solver_traits a, b;
  ASSERT_TRUE(a.analyze_pattern(small));
  ASSERT_TRUE(b.analyze_pattern(large));
  EXPECT_FALSE(a.uses_cholmod());
#if defined(CGAL_SSP_USE_CHOLMOD)
  EXPECT_TRUE(b.uses_cholmod());
#else
  EXPECT_FALSE(b.uses_cholmod());
#endif
  // and it solves: the identity returns its right-hand side
  ASSERT_TRUE(b.factorize(large));
  Eigen::VectorXd rhs = Eigen::VectorXd::LinSpaced(large.rows(), 1., 2.), x;
  ASSERT_TRUE(b.solve(rhs, x));
  EXPECT_LT((x - rhs).norm(), 1e-12 * rhs.norm());
}

TEST(Newton_optimizer, cgal_solver_traits_adapter_gives_the_same_iterates)
{
  expect_same_iterates_as_ldlt<SSP::Cgal_solver_traits_adapter<>>();
}

TEST(Seamless_problem, parallel_and_sequential_assembly_are_bit_identical)
{
  Mesh m;
  ssp_test::make_torus(m, 3., 1., 60, 20);
  Layout_run r(m);
  ASSERT_EQ(r.code, SSP::OK);
  typedef SSP::Weighted_sum<SSP::Shear_energy, SSP::Symmetric_Dirichlet_energy> Energy;
  const Energy E({10., 1.});
  Eigen::VectorXd g1, g2;
  SSP::Seamless_problem<Mesh>::Matrix H1, H2;
  SSP::Seamless_objective<Mesh, Energy, CGAL::Parallel_if_available_tag> parallel(*r.problem, E);
  SSP::Seamless_objective<Mesh, Energy, CGAL::Sequential_tag> sequential(*r.problem, E);
  const double e1 = parallel.evaluate(r.y, g1, H1);
  const double e2 = sequential.evaluate(r.y, g2, H2);
  EXPECT_EQ(e1, e2);
  EXPECT_EQ((g1 - g2).cwiseAbs().maxCoeff(), 0.);
  EXPECT_EQ(Eigen::MatrixXd(H1 - H2).cwiseAbs().maxCoeff(), 0.);
  // and with hinge terms (smoothness), evaluated in parallel the same way
  SSP::Seamless_problem<Mesh> hinged(m, r.space, true);
  typedef SSP::Weighted_sum<SSP::Shear_energy, SSP::Smoothness_energy> Smooth;
  const Smooth S({10., 1.});
  SSP::Seamless_objective<Mesh, Smooth, CGAL::Parallel_if_available_tag> hinged_parallel(hinged, S);
  SSP::Seamless_objective<Mesh, Smooth, CGAL::Sequential_tag> hinged_sequential(hinged, S);
  const double s1 = hinged_parallel.evaluate(r.y, g1, H1);
  const double s2 = hinged_sequential.evaluate(r.y, g2, H2);
  EXPECT_GT(hinged.hinge_count(), 0u);
  EXPECT_EQ(s1, s2);
  EXPECT_EQ((g1 - g2).cwiseAbs().maxCoeff(), 0.);
  EXPECT_EQ(Eigen::MatrixXd(H1 - H2).cwiseAbs().maxCoeff(), 0.);
}

TEST(Initial_layout, local_untangling_moves_only_nearby_unknowns_and_removes_the_flips)
{
  Mesh m;
  // cone free once its lone +1/-1 cone pair is cancelled: one seam loop pair, no cone points
  ssp_test::make_torus(m, 6., 1., 60, 12);
  Layout_run r(m);
  ASSERT_EQ(r.code, SSP::OK);
  ASSERT_EQ(SSP::count_flipped_faces(*r.problem, r.problem->x(r.y)), 0u);
  // the 2 angle-sum failures this test used to find came from that pair (see
  // lone_cone_pair_on_a_torus_gives_an_injective_layout); the untangling must not add any
  const std::size_t base_failures = SSP::check_layout(m, *r.problem, r.problem->x(r.y), r.cone).angle_sum_failures;
  // push one interior wedge (its own free unknown, used by no other wedge) across the far
  // edge of one of its faces, a little beyond: that face flips
  Eigen::VectorXd y = r.y;
  const Eigen::VectorXd x0 = r.problem->x(y);
  std::vector<int> uses(r.space.free_count(), 0);
  for(std::size_t w = 0; w < r.space.wedge_count(); ++w)
    for(const auto& t : r.space.terms(w)) ++uses[t.first];
  // a wedge whose whole star is away from the seam (every wedge of its faces single-use)
  auto simple = [&](std::size_t wi) {
    const auto& terms = r.space.terms(wi);
    return terms.size() == 1 && uses[terms[0].first] == 1 && std::abs(terms[0].second - 1.) < 1e-12;
  };
  std::vector<std::vector<std::size_t>> faces_of(r.space.wedge_count());
  for(std::size_t i = 0; i < r.problem->face_count(); ++i)
    for(std::size_t wi : r.problem->wedges(i)) faces_of[wi].push_back(i);
  std::size_t face = 0, corner = 0;
  bool found = false;
  for(std::size_t i = 0; i < r.problem->face_count() && !found; ++i)
    for(std::size_t k = 0; k < 3 && !found; ++k)
    {
      const std::size_t wk = r.problem->wedges(i)[k];
      bool ok = simple(wk);
      for(std::size_t f : faces_of[wk])
        for(std::size_t wi : r.problem->wedges(f)) ok = ok && simple(wi);
      if(ok) { face = i; corner = k; found = true; }
    }
  ASSERT_TRUE(found);
  const auto& w = r.problem->wedges(face);
  auto uv = [&](std::size_t wi) { return Eigen::Vector2d(x0.segment<2>(Eigen::Index(2 * wi))); };
  const Eigen::Vector2d p = uv(w[corner]), mid = 0.5 * (uv(w[(corner + 1) % 3]) + uv(w[(corner + 2) % 3]));
  const std::size_t j = r.space.terms(w[corner])[0].first;
  y.segment<2>(Eigen::Index(2 * j)) += 1.1 * (mid - p);
  const Eigen::VectorXd x = r.problem->x(y);
  const std::size_t flipped = SSP::count_flipped_faces(*r.problem, x);
  ASSERT_GT(flipped, 0u);
  const std::vector<Eigen::Index> active = SSP::internal::unknowns_near_flipped_faces(*r.problem, x, 4);
  ASSERT_FALSE(active.empty());
  EXPECT_LT(active.size() * 4, std::size_t(r.problem->dimension()));
  EXPECT_TRUE(SSP::internal::flipped_faces_are_movable(*r.problem, x, active));
  SSP::Initial_layout_statistics st;
  Eigen::VectorXd y2 = y;
  const std::size_t left = SSP::internal::untangle<SSP::Default_solver_traits>(*r.problem, y2, SSP::Initial_layout_options(), st, &active, 20);
  EXPECT_EQ(left, 0u);
  EXPECT_GT(st.local_untangling_rounds, 0);
  std::vector<char> is_active(std::size_t(y.size()), 0);
  for(Eigen::Index k : active) is_active[std::size_t(k)] = 1;
  for(Eigen::Index k = 0; k < y.size(); ++k)
  {
    if(!is_active[std::size_t(k)]) { ASSERT_EQ(y2[k], y[k]) << "unknown " << k << " is not active but moved"; }
  }
  EXPECT_GT((y2 - y).norm(), 0.);
  const SSP::Layout_check c = SSP::check_layout(m, *r.problem, r.problem->x(y2), r.cone);
  EXPECT_EQ(c.flipped_faces, 0u);
  EXPECT_EQ(c.angle_sum_failures, base_failures);
  Eigen::VectorXd y3 = y;
  SSP::internal::untangle<SSP::Default_solver_traits>(*r.problem, y3, SSP::Initial_layout_options(), st, nullptr, 20);
  const SSP::Layout_check c3 = SSP::check_layout(m, *r.problem, r.problem->x(y3), r.cone);
  EXPECT_EQ(c3.flipped_faces, 0u);  // the global untangling agrees
  EXPECT_EQ(c3.angle_sum_failures, base_failures);
}

namespace {

// `m` scaled by `s` about the origin, then translated by `t` (in every coordinate)
Mesh transformed(const Mesh& m, double s, double t)
{
  Mesh r = m;
  for(auto v : vertices(r))
  {
    const Kernel::Point_3& p = r.point(v);
    r.point(v) = Kernel::Point_3(s * p.x() + t, s * p.y() + t, s * p.z() + t);
  }
  return r;
}

bool same_number(double a, double b, double tolerance)
{
  return std::abs(a - b) <= tolerance * (std::max)({std::abs(a), std::abs(b), 1e-300});
}

} // namespace

// issue 10, item 4: the units and the position of the mesh do not change the result. elk.off
// (3290 faces, genus 1) scaled by 1e6 used to stop after 2 iterations instead of 22, by 1e10
// after 0, and failed at 1e100 (matchings) and 1e-100 (degenerate faces).
TEST(Parameterize, result_does_not_depend_on_scale_or_position)
{
  Mesh original;
  ASSERT_EQ(SSP::read_triangle_mesh(ssp_test::demo_dir() + "/elk.off", original), SSP::OK);
  struct Run
  {
    double scale, shift;
    SSP::Parameterization_report report;
    std::vector<Kernel::Point_2> uv;
    std::vector<int> cones;
  };
  std::vector<Run> runs;
  for(const auto& c : std::vector<std::pair<double, double>>{{1., 0.}, {1e-100, 0.}, {1e-6, 0.}, {1e6, 0.}, {1e100, 0.}, {1., 1e6}})
  {
    Mesh m = transformed(original, c.first, c.second);
    const std::vector<Kernel::Point_3> input(m.points().begin(), m.points().end());
    auto uv = m.add_property_map<Mesh::Halfedge_index, Kernel::Point_2>("h:uv").first;
    Run run{c.first, c.second, {}, {}, {}};
    SSP::Parameterization_options o;
    o.newton.max_iterations = 40;
    ASSERT_EQ(SSP::parameterize(m, uv, o, &run.report), SSP::OK) << "scale " << c.first << ", shift " << c.second << ": " << run.report.message;
    // the points are put back bit for bit
    EXPECT_TRUE(std::equal(input.begin(), input.end(), m.points().begin())) << c.first;
    for(auto h : halfedges(m)) if(!is_border(h, m)) run.uv.push_back(get(uv, h));
    const auto cone = m.property_map<Vertex, int>("v:cone_index").first;
    for(auto v : vertices(m)) run.cones.push_back(get(cone, v));
    // the UVs are in the units of the mesh: total UV area = total surface area
    double uv_area = 0., area = 0.;
    for(auto f : faces(m))
    {
      const auto h = halfedge(f, m);
      const Kernel::Point_2 a = get(uv, prev(h, m)), b = get(uv, h), d = get(uv, next(h, m));
      uv_area += 0.5 * ((b.x() - a.x()) * (d.y() - a.y()) - (b.y() - a.y()) * (d.x() - a.x()));
      area += SSP::Triangle_jacobian(m.point(source(h, m)), m.point(target(h, m)), m.point(target(next(h, m), m))).area();
    }
    EXPECT_TRUE(same_number(uv_area, area, 1e-9)) << c.first << ": UV area " << uv_area << ", area " << area;
    runs.push_back(run);
  }
  std::printf("| scale | shift | cones | it | stop | theta | tau |\n|---:|---:|---:|---:|---|---:|---:|\n");
  for(const Run& r : runs)
    std::printf("| %g | %g | %zu | %d | %s | %.10f | %.10f |\n", r.scale, r.shift, r.report.field.cones, r.report.newton.iterations,
                r.report.newton.stop_reason, r.report.distortion.theta_stats.mean, r.report.distortion.tau_stats.mean);
  const Run& ref = runs.front();
  EXPECT_GE(ref.report.newton.iterations, 5);  // a run long enough to drift if it could (9 on elk.off)
  EXPECT_NE(ref.report.newton.stop, SSP::Newton_stop::Iteration_limit);
  for(const Run& r : runs)
  {
    const std::string what = "scale " + std::to_string(r.scale) + ", shift " + std::to_string(r.shift);
    EXPECT_EQ(r.cones, ref.cones) << what;
    EXPECT_EQ(r.report.field.cones, ref.report.field.cones) << what;
    EXPECT_EQ(r.report.cut.seam_edges, ref.report.cut.seam_edges) << what;
    EXPECT_EQ(r.report.layout.flipped_after_poisson, ref.report.layout.flipped_after_poisson) << what;
    EXPECT_EQ(r.report.newton.iterations, ref.report.newton.iterations) << what;
    EXPECT_EQ(r.report.newton.stop, ref.report.newton.stop) << what;
    EXPECT_EQ(r.report.flipped_faces, 0u) << what;
    EXPECT_TRUE(same_number(r.report.newton.final_energy, ref.report.newton.final_energy, 1e-6)) << what;
    EXPECT_TRUE(same_number(r.report.distortion.theta_stats.mean, ref.report.distortion.theta_stats.mean, 1e-6)) << what;
    EXPECT_TRUE(same_number(r.report.distortion.tau_stats.mean, ref.report.distortion.tau_stats.mean, 1e-6)) << what;
    EXPECT_TRUE(same_number(r.report.normalization_scale, r.scale * ref.report.normalization_scale, 1e-9)) << what;
    // the UVs scale with the mesh (and do not move with it)
    ASSERT_EQ(r.uv.size(), ref.uv.size());
    double largest = 0., difference = 0.;
    for(std::size_t i = 0; i < ref.uv.size(); ++i)
    {
      largest = (std::max)({largest, std::abs(ref.uv[i].x()), std::abs(ref.uv[i].y())});
      difference = (std::max)({difference, std::abs(r.uv[i].x() / r.scale - ref.uv[i].x()), std::abs(r.uv[i].y() / r.scale - ref.uv[i].y())});
    }
    EXPECT_LE(difference, 1e-6 * largest) << what;
  }
}

// compute_seamless_start() returns the layout in the units of the mesh: a problem built on
// the mesh (as the benchmark of the tables does) has the same energy at any scale, and
// optimize_and_measure() then does the same iterations to the same minimum. The starts differ
// by round-off (1e-9 relative), which the pipeline's Newton amplifies where it chooses between
// two directions (cg_negative_curvature_extension, design note 52: at 1e-80 the CG meets
// negative curvature in iteration 2, at 1 it stops at the injective bound): measured, final
// energies within 2e-8 and theta within 6e-5 relative
TEST(Parameterize, seamless_start_is_in_the_units_of_the_mesh)
{
  Mesh original;
  ssp_test::make_torus(original, 3., 1., 40, 14);
  std::vector<SSP::Parameterization_report> reports;
  for(double s : {1., 1e-80, 1e80})
  {
    Mesh m = transformed(original, s, 0.);
    SSP::Parameterization_options o;
    o.newton.max_iterations = 15;
    SSP::Seamless_space<Mesh> space;
    Eigen::VectorXd y, x;
    SSP::Parameterization_report r;
    ASSERT_EQ(SSP::compute_seamless_start(m, o, space, y, r, nullptr), SSP::OK) << s;
    const SSP::Seamless_problem<Mesh> problem(m, space);
    EXPECT_EQ(SSP::count_flipped_faces(problem, problem.x(y)), 0u) << s;
    const auto cone = m.property_map<Vertex, int>("v:cone_index").first;
    EXPECT_EQ(SSP::optimize_and_measure(m, problem, cone, o, y, x, r), SSP::OK) << s;
    reports.push_back(r);
  }
  for(const auto& r : reports)
  {
    EXPECT_TRUE(same_number(r.newton.initial_energy, reports[0].newton.initial_energy, 1e-9));
    EXPECT_EQ(r.newton.iterations, reports[0].newton.iterations);
    EXPECT_EQ(r.newton.stop, reports[0].newton.stop);
    EXPECT_TRUE(same_number(r.newton.final_energy, reports[0].newton.final_energy, 1e-6));
    EXPECT_TRUE(same_number(r.distortion.theta_stats.mean, reports[0].distortion.theta_stats.mean, 1e-4));
  }
}

// the steps of the pipeline called one by one (no normalization) are scale-safe too: the
// geometry never squares coordinates of 1e100, and the Newton stopping rules are relative
TEST(Newton_optimizer, components_and_stopping_rules_do_not_depend_on_scale)
{
  Mesh original;
  ssp_test::make_torus(original, 3., 1., 40, 14);
  typedef SSP::Weighted_sum<SSP::Shear_energy, SSP::Symmetric_Dirichlet_energy> Energy;
  const Energy E({10., 1.});
  // per scale: 12 iterations, and a run to a relative gradient norm of 1e-3 (the rule used to
  // be absolute below |g0| = 1: 0 iterations at 1e10)
  struct Run
  {
    double scale;
    std::size_t cones;
    SSP::Newton_report fixed, gradient;
  };
  std::vector<Run> runs;
  for(double s : {1., 1e-100, 1e-8, 1e8, 1e100, std::ldexp(1., -330), std::ldexp(1., 330)})
  {
    Mesh m = transformed(original, s, 0.);
    Layout_run r(m);
    ASSERT_EQ(r.code, SSP::OK) << s;
    EXPECT_EQ(SSP::check_layout(m, *r.problem, r.problem->x(r.y), r.cone).flipped_faces, 0u) << s;
    Run run{s, r.field.cones, {}, {}};
    SSP::Newton_options o;
    o.energy_tolerance = 0.;
    o.max_iterations = 12;
    Eigen::VectorXd y = r.y;
    run.fixed = SSP::Newton_optimizer<Energy>(o).minimize(*r.problem, E, y);
    o.max_iterations = 100;
    o.gradient_tolerance = 1e-3;
    y = r.y;
    run.gradient = SSP::Newton_optimizer<Energy>(o).minimize(*r.problem, E, y);
    runs.push_back(run);
  }
  const Run& ref = runs.front();
  EXPECT_GT(ref.gradient.iterations, 1);
  EXPECT_NE(std::string(ref.gradient.stop_reason).find("relative"), std::string::npos);
  for(const Run& r : runs)
  {
    EXPECT_EQ(r.cones, ref.cones) << r.scale;
    EXPECT_EQ(r.fixed.code, SSP::OK) << r.scale;
    EXPECT_EQ(r.fixed.stop, SSP::Newton_stop::Iteration_limit) << r.scale << ": " << r.fixed.stop_reason;
    EXPECT_TRUE(same_number(r.fixed.initial_energy, ref.fixed.initial_energy, 1e-12)) << r.scale;
    // round-off of the scaled input grows along the iterations of this slowly converging
    // problem (1e-9 after the first step); the iterates stay close
    EXPECT_TRUE(same_number(r.fixed.final_energy, ref.fixed.final_energy, 1e-6)) << r.scale;
    EXPECT_EQ(r.gradient.code, SSP::OK) << r.scale;
    EXPECT_EQ(r.gradient.stop, SSP::Newton_stop::Gradient_norm) << r.scale << ": " << r.gradient.stop_reason;
    // a power of two scales every step exactly: the same iterations, the same energies
    int exponent = 0;
    if(std::frexp(r.scale, &exponent) == 0.5)
    {
      EXPECT_EQ(r.gradient.iterations, ref.gradient.iterations) << r.scale;
      EXPECT_EQ(r.gradient.final_energy, ref.gradient.final_energy) << r.scale;
      EXPECT_EQ(r.fixed.final_energy, ref.fixed.final_energy) << r.scale;
    }
  }
}

TEST(Newton_optimizer, stop_reason_names_the_criterion)
{
  Mesh m;
  ssp_test::make_torus(m, 3., 1., 30, 10);
  Layout_run r(m);
  ASSERT_EQ(r.code, SSP::OK);
  typedef SSP::Weighted_sum<SSP::Shear_energy, SSP::Symmetric_Dirichlet_energy> Energy;
  const Energy E({10., 1.});
  auto run = [&](const SSP::Newton_options& o, const SSP::Newton_optimizer<Energy>::Callback& callback) {
    SSP::Newton_optimizer<Energy> newton(o);
    Eigen::VectorXd y = r.y;
    return newton.minimize(*r.problem, E, y, callback);
  };
  SSP::Newton_options o;
  o.max_iterations = 0;
  SSP::Newton_report rep = run(o, {});
  EXPECT_EQ(rep.stop, SSP::Newton_stop::Iteration_limit);
  EXPECT_EQ(rep.iterations, 0);
  EXPECT_NE(std::string(rep.stop_reason).find("iteration limit"), std::string::npos);
  o.max_iterations = 2;
  o.energy_tolerance = 0.;
  rep = run(o, {});
  EXPECT_EQ(rep.stop, SSP::Newton_stop::Iteration_limit);
  EXPECT_EQ(rep.iterations, 2);
  rep = run(o, [](const SSP::Newton_iteration&) { return false; });
  EXPECT_EQ(rep.stop, SSP::Newton_stop::Callback);
  EXPECT_STREQ(rep.stop_reason, "stopped by the visitor");
  o = SSP::Newton_options();
  o.energy_tolerance = 1e-3;
  rep = run(o, {});
  EXPECT_EQ(rep.stop, SSP::Newton_stop::Energy_change);
  EXPECT_NE(std::string(rep.stop_reason).find("energy change"), std::string::npos);
  o = SSP::Newton_options();
  o.energy_tolerance = 0.;
  o.gradient_tolerance = 0.5;
  rep = run(o, {});
  EXPECT_EQ(rep.stop, SSP::Newton_stop::Gradient_norm);
  EXPECT_NE(std::string(rep.stop_reason).find("gradient"), std::string::npos);
  // relative: the last gradient norm is at most half the first
  ASSERT_GE(rep.history.size(), 1u);
  EXPECT_LE(rep.history.back().gradient_norm, rep.history.front().gradient_norm);
}

// issue 10, item 9: the phases of a run are logged when they start and end, with their times;
// each Poisson solve, stiffening round and untangling round of the layout with its flips
TEST(Parameterize, log_reports_the_phases_in_order)
{
  Mesh m;
  ASSERT_EQ(SSP::read_triangle_mesh(ssp_test::demo_dir() + "/elk.off", m), SSP::OK);
  const Mesh copy = m;
  auto uv = m.add_property_map<Mesh::Halfedge_index, Kernel::Point_2>("h:uv").first;
  std::vector<std::string> lines;
  int iterations_seen = 0;
  SSP::Parameterization_options o;
  o.newton.max_iterations = 5;
  o.log = [&](const std::string& line) { lines.push_back(line); };
  o.progress = [&](const SSP::Newton_iteration&) { ++iterations_seen; return true; };
  SSP::Parameterization_report r;
  ASSERT_EQ(SSP::parameterize(m, uv, o, &r), SSP::OK) << r.message;
  EXPECT_EQ(iterations_seen, r.newton.iterations);  // the per-iteration callback still runs
  for(const std::string& l : lines) std::printf("  %s\n", l.c_str());
  for(const std::string& l : lines) EXPECT_EQ(l.find('\n'), std::string::npos) << l;
  std::vector<std::string> phases = {"input check", "sharp edges and cross field", "matchings and cones", "cut graph",
                                     "seamless space", "initial layout", "Newton", "distortion measures"};
  // elk's sharp edges are made iso-lines (the default): a phase of its own after the space
  ASSERT_GT(r.iso_lines.constrained_edges, 0u);
  phases.insert(phases.begin() + 5, "feature iso-lines");
  // each phase: a start line "phase ..." or "phase (...) ...", then its end line "phase: ... (t s)"
  std::size_t k = 0;
  auto starts_with = [](const std::string& s, const std::string& p) { return s.compare(0, p.size(), p) == 0; };
  auto ends_with = [](const std::string& s, const std::string& p) { return s.size() >= p.size() && s.compare(s.size() - p.size(), p.size(), p) == 0; };
  auto is_layout_round = [&](const std::string& l) {
    for(const char* p : {"initial layout: Poisson solve: ", "initial layout: stiffening round ",
                         "initial layout: untangling round ", "initial layout: local untangling round "})
      if(starts_with(l, p)) return true;
    return false;
  };
  std::vector<std::string> layout_lines;
  for(const std::string& phase : phases)
  {
    ASSERT_LT(k, lines.size()) << "no start line for " << phase;
    EXPECT_TRUE(lines[k] == phase + " ..." || (starts_with(lines[k], phase + " (") && ends_with(lines[k], ") ...")))
        << "expected the start of '" << phase << "', got '" << lines[k] << "'";
    ++k;
    while(k < lines.size() && is_layout_round(lines[k])) layout_lines.push_back(lines[k++]);
    ASSERT_LT(k, lines.size()) << "no end line for " << phase;
    EXPECT_TRUE(starts_with(lines[k], phase + ": ") && ends_with(lines[k], " s)"))
        << "expected the end of '" << phase << "', got '" << lines[k] << "'";
    ++k;
  }
  EXPECT_EQ(k, lines.size());
  // elk's Poisson layout has flipped faces; one stiffening round removes them
  ASSERT_GE(r.layout.flipped_after_poisson, 1u);
  ASSERT_EQ(layout_lines.size(), std::size_t(1 + r.layout.stiffening_rounds + r.layout.untangling_rounds));
  EXPECT_TRUE(starts_with(layout_lines[0], "initial layout: Poisson solve: " + std::to_string(r.layout.flipped_after_poisson) + " flipped face"))
      << layout_lines[0];
  EXPECT_TRUE(starts_with(layout_lines[1], "initial layout: stiffening round 1: ")) << layout_lines[1];
  for(const std::string& l : lines)
  {
    if(starts_with(l, "matchings and cones: ")) { EXPECT_NE(l.find(std::to_string(r.field.cones) + " cones"), std::string::npos) << l; }
  }
  EXPECT_NE(lines.back().find("0 flipped faces"), std::string::npos) << lines.back();

  // without stiffening the layout is untangled: one line per untangling round, with its flips
  Mesh m2 = copy;
  auto uv2 = m2.add_property_map<Mesh::Halfedge_index, Kernel::Point_2>("h:uv").first;
  lines.clear();
  o.layout.stiffening_rounds = 0;
  o.layout.local_untangling_rings = 0;
  o.optimize = false;
  ASSERT_EQ(SSP::parameterize(m2, uv2, o, &r), SSP::OK) << r.message;
  ASSERT_GT(r.layout.untangling_rounds, 0);
  std::size_t untangling_lines = 0;
  for(const std::string& l : lines)
  {
    if(starts_with(l, "initial layout: untangling round ")) ++untangling_lines;
    EXPECT_FALSE(starts_with(l, "Newton")) << "no Newton phase without optimize";
  }
  EXPECT_EQ(untangling_lines, std::size_t(r.layout.untangling_rounds));
  EXPECT_TRUE(starts_with(lines.back(), "distortion measures: ")) << lines.back();
  // the layout's own log takes its lines when it is set
  std::vector<std::string> own;
  o.layout.log = [&](const std::string& line) { own.push_back(line); };
  Mesh m3 = copy;
  auto uv3 = m3.add_property_map<Mesh::Halfedge_index, Kernel::Point_2>("h:uv").first;
  ASSERT_EQ(SSP::parameterize(m3, uv3, o, &r), SSP::OK) << r.message;
  ASSERT_FALSE(own.empty());
  EXPECT_TRUE(starts_with(own[0], "Poisson solve: ")) << own[0];
}

TEST(Parameterize, each_component_on_its_own_with_combined_statistics)
{
  // a cube and a torus beside it, in one mesh
  Mesh cube, torus, m;
  ssp_test::make_cube(cube, 4);
  ssp_test::make_torus(torus, 3., 1., 24, 8);
  for(auto v : vertices(torus)) torus.point(v) = torus.point(v) + Kernel::Vector_3(10., 0., 0.);
  CGAL::copy_face_graph(cube, m);
  CGAL::copy_face_graph(torus, m);
  auto uv = m.add_property_map<Mesh::Halfedge_index, Kernel::Point_2>("h:uv").first;
  SSP::Components_report r;
  ASSERT_EQ(SSP::parameterize_each_component(m, uv, SSP::Parameterization_options(), &r), SSP::OK) << r.combined.message;
  ASSERT_EQ(r.components.size(), 2u);
  EXPECT_EQ(r.combined.topology.faces, num_faces(m));
  EXPECT_EQ(r.combined.topology.components, 2u);
  EXPECT_EQ(r.components[0].field.cones, 8u);  // the cube's corners (its faces come first)
  EXPECT_EQ(r.combined.field.cones, r.components[0].field.cones + r.components[1].field.cones);
  EXPECT_EQ(r.combined.flipped_faces, 0u);
  // combined means are the area-weighted means of the components'
  for(auto stat : {&SSP::Distortion_report::theta_stats, &SSP::Distortion_report::tau_stats})
  {
    const double expected = (r.areas[0] * (r.components[0].distortion.*stat).mean +
                             r.areas[1] * (r.components[1].distortion.*stat).mean) / (r.areas[0] + r.areas[1]);
    EXPECT_NEAR((r.combined.distortion.*stat).mean, expected, 1e-9 * expected);
  }
  // every corner has its component's UV, and the charts of the two components do not overlap
  auto fcc = get(CGAL::dynamic_face_property_t<std::size_t>(), m);
  CGAL::Polygon_mesh_processing::connected_components(m, fcc);
  double xmax[2] = {-1e300, -1e300}, xmin[2] = {1e300, 1e300};
  for(auto h : halfedges(m))
  {
    if(is_border(h, m)) continue;
    const std::size_t c = get(fcc, face(h, m));
    xmin[c] = (std::min)(xmin[c], get(uv, h).x());
    xmax[c] = (std::max)(xmax[c], get(uv, h).x());
  }
  EXPECT_TRUE(xmax[0] < xmin[1] || xmax[1] < xmin[0]);
  const auto cone = m.property_map<Mesh::Vertex_index, int>("v:cone_index").first;
  int cones = 0;
  for(auto v : vertices(m)) cones += get(cone, v) != 0;
  EXPECT_EQ(std::size_t(cones), r.combined.field.cones);
}

// The two angle-sum failures of the torus (R = 6, r = 1, 60 x 12) were real: its field had
// one cone of index +1 and one of index -1 and no seamless map has exactly those (Izmestiev et
// al. 2013), so the untangled layout had no flipped face but wound the -1 cone a quarter turn
// (angle sum pi/2 instead of 5 pi/2) and a regular vertex twice (4 pi). hole.off (genus 1) had
// the same pair left by the cancellation of adjacent cones and kept a flipped face. The pair is
// now cancelled: both layouts are locally injective without untangling.
TEST(Initial_layout, lone_cone_pair_on_a_torus_gives_an_injective_layout)
{
  // The generated 60x12 torus (R = 6): the pipeline runs on normalized points, and there the
  // smoothest field's pair sits where the shortest cancellation path leaves a field with
  // holonomy (a quarter turn around one generator); the cancellation then turns the path around
  // the torus's generator loops (another homology class) until the holonomy is trivial. It
  // used to keep the pair, and its layout wound the -1 cone a quarter turn and a regular
  // vertex twice (2 angle-sum failures, no flipped face).
  {
    Mesh m;
    ssp_test::make_torus(m, 6., 1., 60, 12);
    Layout_run r(m);
    ASSERT_EQ(r.code, SSP::OK);
    EXPECT_EQ(r.field.cancelled_torus_cone_pairs, 1u);
    EXPECT_EQ(r.field.cones, 0u);
    const SSP::Layout_check c = SSP::check_layout(m, *r.problem, r.problem->x(r.y), r.cone);
    EXPECT_EQ(c.flipped_faces, 0u);
    EXPECT_EQ(c.angle_sum_failures, 0u);
    EXPECT_LT(c.max_angle_sum_error, 1e-9);
  }
  Mesh hole;
  ASSERT_EQ(SSP::read_triangle_mesh(ssp_test::demo_dir() + "/hole.off", hole), SSP::OK);
  for(Mesh* m : {&hole})
  {
    Layout_run r(*m);
    ASSERT_EQ(r.code, SSP::OK);
    EXPECT_EQ(r.field.cancelled_torus_cone_pairs, 1u);
    EXPECT_EQ(r.field.cones, 0u);
    EXPECT_EQ(r.stats.flipped_after_poisson, 0u);
    EXPECT_EQ(r.stats.untangling_rounds, 0);
    const SSP::Layout_check c = SSP::check_layout(*m, *r.problem, r.problem->x(r.y), r.cone);
    EXPECT_EQ(c.flipped_faces, 0u);
    EXPECT_EQ(c.angle_sum_failures, 0u);
    EXPECT_LT(c.max_angle_sum_error, 1e-9);
  }
  // the whole pipeline on hole.off (it used to fail with "no locally injective initial layout")
  Mesh m;
  ASSERT_EQ(SSP::read_triangle_mesh(ssp_test::demo_dir() + "/hole.off", m), SSP::OK);
  auto uv = m.add_property_map<Mesh::Halfedge_index, Kernel::Point_2>("h:uv").first;
  SSP::Parameterization_report rep;
  EXPECT_EQ(SSP::parameterize(m, uv, SSP::Parameterization_options(), &rep), SSP::OK) << rep.message;
  EXPECT_EQ(rep.flipped_faces, 0u);
  EXPECT_EQ(rep.field.cones, 0u);
}

namespace {

// Default_solver_traits that counts its factorizations
struct Counting_solver_traits : SSP::Default_solver_traits
{
  int* factorizations;
  explicit Counting_solver_traits(int* count = nullptr) : factorizations(count) {}
  bool factorize(const Matrix& A)
  {
    if(factorizations != nullptr) ++*factorizations;
    return SSP::Default_solver_traits::factorize(A);
  }
};
int counted_factorizations = 0;
struct Global_counting_solver_traits : Counting_solver_traits
{
  Global_counting_solver_traits() : Counting_solver_traits(&counted_factorizations) {}
};

} // namespace

// Initial_layout_options::complex_poisson: the Poisson system solved in complex form (half the
// unknowns, an internal complex Cholesky) has the same minimizer as the real one solved through
// the SolverTraits, which then factorize nothing for the Poisson solve
TEST(Initial_layout, complex_poisson_solve_equals_the_real_one)
{
  for(int mesh = 0; mesh < 2; ++mesh)
  {
    Mesh m;
    if(mesh == 0) ssp_test::make_torus(m, 3., 1., 40, 14);  // cones, a seam with rotations
    else ASSERT_EQ(SSP::read_triangle_mesh(ssp_test::demo_dir() + "/elephant.off", m), SSP::OK);
    ssp_test::Pipeline p(m, ssp_test::Pipeline::Space);
    ASSERT_EQ(p.space_code, SSP::OK);
    SSP::Seamless_problem<Mesh> problem(m, p.space);
    SSP::Initial_layout_options o;
    o.stiffening_rounds = 0;  // the Poisson solve alone
    o.local_untangling_rings = 0;
    o.max_untangling_rounds = 0;
    Eigen::VectorXd y_complex, y_real;
    SSP::Initial_layout_statistics st_complex, st_real;
    counted_factorizations = 0;
    SSP::compute_initial_layout<Mesh, Global_counting_solver_traits>(problem, y_complex, o, &st_complex);
    EXPECT_EQ(counted_factorizations, 0);
    o.complex_poisson = false;
    SSP::compute_initial_layout<Mesh, Global_counting_solver_traits>(problem, y_real, o, &st_real);
    EXPECT_EQ(counted_factorizations, 1);
    ASSERT_EQ(y_complex.size(), y_real.size());
    EXPECT_LT((y_complex - y_real).norm(), 1e-9 * y_real.norm()) << mesh;
    EXPECT_EQ(st_complex.flipped_after_poisson, st_real.flipped_after_poisson) << mesh;
    // and the whole layout (stiffening, untangling) agrees on the outcome
    SSP::Initial_layout_options d;
    Eigen::VectorXd y1, y2;
    SSP::Initial_layout_statistics s1, s2;
    EXPECT_EQ(SSP::compute_initial_layout(problem, y1, d, &s1), SSP::OK);
    d.complex_poisson = false;
    EXPECT_EQ(SSP::compute_initial_layout(problem, y2, d, &s2), SSP::OK);
    EXPECT_EQ(s1.stiffening_rounds, s2.stiffening_rounds) << mesh;
    EXPECT_EQ(s1.flipped_after_stiffening, s2.flipped_after_stiffening) << mesh;
  }
}

namespace {

// demo cheese.off (genus 133) up to its seamless problem: its layout stays tangled after the
// stiffening (the two tests below); kept in one place, the problem refers to the mesh and space
struct Cheese_layout_problem
{
  Mesh m;
  std::unique_ptr<ssp_test::Pipeline> pipeline;
  std::unique_ptr<SSP::Seamless_problem<Mesh>> problem;
  bool build()
  {
    if(SSP::read_triangle_mesh(ssp_test::demo_dir() + "/cheese.off", m) != SSP::OK) return false;
    pipeline = std::make_unique<ssp_test::Pipeline>(m, ssp_test::Pipeline::Space);
    if(pipeline->space_code != SSP::OK) return false;
    problem = std::make_unique<SSP::Seamless_problem<Mesh>>(m, pipeline->space);
    return true;
  }
};

} // namespace

#if defined(CGAL_SSP_USE_CHOLMOD)
namespace {

// the orderings of the analyses the layout's real solver traits did with CHOLMOD
std::vector<SSP::Cholmod_ordering> analyzed_orderings;
struct Ordering_recording_solver_traits : SSP::Default_solver_traits
{
  bool analyze_pattern(const Matrix& A)
  {
    const bool ok = SSP::Default_solver_traits::analyze_pattern(A);
    if(uses_cholmod()) analyzed_orderings.push_back(last_ordering());
    return ok;
  }
};

} // namespace

// Initial_layout_options::ordering reaches every supernodal analysis of the layout (the real
// Poisson and stiffening solves, the untangling's Newton steps): AMD by default, METIS when
// asked; the layout is the same up to round-off
TEST(Initial_layout, ordering_option_reaches_the_layout_solvers)
{
  Mesh m;
  ASSERT_EQ(SSP::read_triangle_mesh(ssp_test::demo_dir() + "/fandisk.off", m), SSP::OK);  // 12.9k faces
  ssp_test::Pipeline p(m, ssp_test::Pipeline::Space);
  ASSERT_EQ(p.space_code, SSP::OK);
  SSP::Seamless_problem<Mesh> problem(m, p.space);
  ASSERT_GE(problem.dimension(), std::size_t(SSP::Default_solver_traits::threshold()));  // CHOLMOD is chosen
  SSP::Initial_layout_options o;
  EXPECT_EQ(o.ordering, SSP::Cholmod_ordering::AMD);
  o.complex_poisson = false;  // the real system, through the traits
  o.stiffening_rounds = 0;
  o.local_untangling_rings = 0;
  o.max_untangling_rounds = 0;  // the Poisson solve alone: one analysis
  Eigen::VectorXd y_amd, y_metis, y;
  SSP::Initial_layout_statistics st;
  analyzed_orderings.clear();
  SSP::compute_initial_layout<Mesh, Ordering_recording_solver_traits>(problem, y_amd, o, &st);
  ASSERT_EQ(analyzed_orderings, std::vector<SSP::Cholmod_ordering>{SSP::Cholmod_ordering::AMD});
  o.ordering = SSP::Cholmod_ordering::METIS;
  analyzed_orderings.clear();
  SSP::compute_initial_layout<Mesh, Ordering_recording_solver_traits>(problem, y_metis, o, &st);
  ASSERT_EQ(analyzed_orderings, std::vector<SSP::Cholmod_ordering>{SSP::Cholmod_ordering::METIS});
  EXPECT_LT((y_amd - y_metis).norm(), 1e-9 * y_metis.norm());  // the same minimizer
  // one global untangling round after it (the Poisson layout of fandisk flips): its Newton
  // steps' analysis takes the option too
  ASSERT_GT(st.flipped_after_poisson, 0u);
  o.max_untangling_rounds = 1;
  for(SSP::Cholmod_ordering k : {SSP::Cholmod_ordering::AMD, SSP::Cholmod_ordering::METIS})
  {
    o.ordering = k;
    analyzed_orderings.clear();
    SSP::compute_initial_layout<Mesh, Ordering_recording_solver_traits>(problem, y, o, &st);
    EXPECT_EQ(st.untangling_rounds, 1);
    EXPECT_EQ(analyzed_orderings, std::vector<SSP::Cholmod_ordering>(2, k));
  }
}
#endif

// Initial_layout_options::stiffening_flipped_factor and stiffening_neighbour_factor: each
// changes the flipped counts of the stiffening rounds from the first one on (the Poisson solve
// before them is the same); the default (8, 1) reaches a flip-free layout in fewer rounds than
// the doubling of flipped faces (2, 1) on mannequin-devil.off (flipped faces per round, Poisson
// first: 37 16 7 3 1 0 with (2, 1), 37 3 0 with (8, 1), 37 2 0 with (8, 2))
TEST(Initial_layout, stiffening_factors_change_the_stiffening_rounds)
{
  Mesh m;
  ASSERT_EQ(SSP::read_triangle_mesh(ssp_test::demo_dir() + "/mannequin-devil.off", m), SSP::OK);
  ssp_test::Pipeline p(m, ssp_test::Pipeline::Space);
  ASSERT_EQ(p.space_code, SSP::OK);
  SSP::Seamless_problem<Mesh> problem(m, p.space);
  auto run = [&](double flipped_factor, double neighbour_factor, SSP::Initial_layout_statistics& st) {
    SSP::Initial_layout_options o;
    EXPECT_EQ(o.stiffening_flipped_factor, 8.);
    EXPECT_EQ(o.stiffening_neighbour_factor, 1.);
    o.stiffening_flipped_factor = flipped_factor;
    o.stiffening_neighbour_factor = neighbour_factor;
    o.local_untangling_rings = 0;
    o.max_untangling_rounds = 0;  // the stiffening alone
    std::vector<std::size_t> counts;
    o.log = [&counts](const std::string& line) {
      const std::size_t colon = line.find(": ");
      if(line.find("flipped") != std::string::npos && colon != std::string::npos)
        counts.push_back(std::size_t(std::stoul(line.substr(colon + 2))));
    };
    Eigen::VectorXd y;
    SSP::compute_initial_layout(problem, y, o, &st);
    EXPECT_EQ(SSP::count_flipped_faces(problem, problem.x(y)), st.flipped_after_stiffening);
    return counts;
  };
  SSP::Initial_layout_statistics doubling, flipped_only, both;
  const std::vector<std::size_t> c_doubling = run(2., 1., doubling), c_flipped = run(8., 1., flipped_only),
                                 c_both = run(8., 2., both);
  ASSERT_GT(c_doubling.size(), 2u);
  ASSERT_GT(c_doubling[0], 20u);
  EXPECT_EQ(c_flipped[0], c_doubling[0]);
  EXPECT_EQ(c_both[0], c_doubling[0]);
  EXPECT_NE(c_flipped, c_doubling);
  EXPECT_NE(c_both, c_flipped);
  EXPECT_EQ(flipped_only.flipped_after_stiffening, 0u);
  if(doubling.flipped_after_stiffening == 0) EXPECT_LT(flipped_only.stiffening_rounds, doubling.stiffening_rounds);
  else EXPECT_LE(flipped_only.stiffening_rounds, doubling.stiffening_rounds);
  std::printf("flipped per round, (2, 1):");
  for(std::size_t c : c_doubling) std::printf(" %zu", c);
  std::printf("; (8, 1):");
  for(std::size_t c : c_flipped) std::printf(" %zu", c);
  std::printf("; (8, 2):");
  for(std::size_t c : c_both) std::printf(" %zu", c);
  std::printf("\n");
}

// Initial_layout_options::max_flipped_to_untangle: above it no untangling round is tried
TEST(Initial_layout, max_flipped_to_untangle_gives_up_before_untangling)
{
  Cheese_layout_problem cheese;
  ASSERT_TRUE(cheese.build());
  const SSP::Seamless_problem<Mesh>& problem = *cheese.problem;
  SSP::Initial_layout_options o;
  o.stiffening_rounds = 0;  // the Poisson layout: 282 flipped faces on cheese.off (genus 133)
  o.local_untangling_rings = 0;
  o.max_flipped_to_untangle = 0;
  Eigen::VectorXd y;
  SSP::Initial_layout_statistics st;
  EXPECT_EQ(SSP::compute_initial_layout(problem, y, o, &st), SSP::ERROR_FLIPPED_FACES);
  ASSERT_GT(st.flipped_after_poisson, 20u);
  EXPECT_EQ(st.untangling_rounds, 0);
  EXPECT_EQ(st.flipped_after_untangling, st.flipped_after_stiffening);
  o.max_flipped_to_untangle = st.flipped_after_stiffening;  // not above it: untangled
  o.max_untangling_rounds = 1;
  SSP::Initial_layout_statistics st2;
  SSP::compute_initial_layout(problem, y, o, &st2);
  EXPECT_EQ(st2.untangling_rounds, 1);
}

// Initial_layout_options::stiffening_patience: the stiffening stops after that many rounds in a
// row without fewer flipped faces than the fewest so far, exactly where the counts of a run
// without it say, and keeps the best layout; 0 runs every round
TEST(Initial_layout, stiffening_patience_stops_a_stalled_stiffening)
{
  Cheese_layout_problem cheese;
  ASSERT_TRUE(cheese.build());
  const SSP::Seamless_problem<Mesh>& problem = *cheese.problem;
  auto run = [&](int patience, std::vector<std::size_t>& counts, SSP::Initial_layout_statistics& st) {
    SSP::Initial_layout_options o;
    o.local_untangling_rings = 0;
    o.max_flipped_to_untangle = 0;  // the stiffening alone
    o.stiffening_patience = patience;
    counts.clear();
    o.log = [&counts](const std::string& line) {
      const std::size_t colon = line.find(": ");
      if(line.find("flipped") != std::string::npos && colon != std::string::npos && line.find("stopped") == std::string::npos)
        counts.push_back(std::size_t(std::stoul(line.substr(colon + 2))));
    };
    Eigen::VectorXd y;
    SSP::compute_initial_layout(problem, y, o, &st);
    return SSP::count_flipped_faces(problem, problem.x(y));
  };
  std::vector<std::size_t> all, stopped;
  SSP::Initial_layout_statistics st_all, st_stopped;
  const std::size_t left_all = run(0, all, st_all);
  ASSERT_EQ(all.size(), std::size_t(1 + st_all.stiffening_rounds));
  ASSERT_GT(all.back(), 0u);  // cheese.off stays tangled after the stiffening
  // where patience 1 stops: the first round that does not lower the fewest count
  std::size_t expected = all.size(), fewest = all[0];
  for(std::size_t k = 1; k < all.size(); ++k)
  {
    if(all[k] >= fewest) { expected = k + 1; break; }
    fewest = all[k];
  }
  ASSERT_LT(expected, all.size()) << "the stiffening of cheese.off never stalled: the test shows nothing";
  const std::size_t left_stopped = run(1, stopped, st_stopped);
  EXPECT_EQ(stopped.size(), expected);
  EXPECT_EQ(std::vector<std::size_t>(all.begin(), all.begin() + std::ptrdiff_t(expected)), stopped);
  EXPECT_LT(st_stopped.stiffening_rounds, st_all.stiffening_rounds);
  // the layout kept is the best one seen
  EXPECT_EQ(left_stopped, *std::min_element(stopped.begin(), stopped.end()));
  EXPECT_EQ(left_all, *std::min_element(all.begin(), all.end()));
}

// ---- Feature edges as iso-lines (issue 13, part 1) ----------------------------------------

namespace {

// the feature edges ("e:sharp" of the pipeline) whose UV segment is not axis-aligned to `tol`
// relative to its length (both sides counted), and the worst such ratio
struct Feature_alignment
{
  std::size_t feature_halfedges = 0, not_aligned = 0;
  double worst = 0.;
};

template <class UVMap>
Feature_alignment feature_alignment(const Mesh& m, UVMap uv, double tol = 1e-9)
{
  Feature_alignment a;
  const auto sharp = m.property_map<Edge, bool>("e:sharp");
  if(!sharp.second) return a;
  for(auto e : m.edges())
    if(sharp.first[e])
      for(auto h : {m.halfedge(e), m.opposite(m.halfedge(e))})
      {
        if(m.is_border(h)) continue;
        const auto p = uv[m.prev(h)], q = uv[h];
        const double du = std::abs(q.x() - p.x()), dv = std::abs(q.y() - p.y());
        const double r = (std::min)(du, dv) / (std::max)(std::hypot(du, dv), 1e-300);
        ++a.feature_halfedges;
        if(r > tol) ++a.not_aligned;
        a.worst = (std::max)(a.worst, r);
      }
  return a;
}

// a 4 x 2 x 2 box whose faces bulge outwards (a subdivided cube stretched along x): its faces
// are not developable, so a map that is free along the edges does not keep them straight; the
// edges stay sharp (about 75 degrees between the normals)
void make_bulged_box(Mesh& m)
{
  ssp_test::make_cube(m, 6);
  for(auto v : m.vertices())
  {
    const auto p = m.point(v);
    double c[3] = {p.x(), p.y(), p.z()};
    int on_side = 0, axis = 0;
    for(int i = 0; i < 3; ++i) if(std::abs(std::abs(c[i]) - 1.) < 1e-12) { ++on_side; axis = i; }
    if(on_side == 1)  // inside a face: outwards by a bump that vanishes on the face's border
    {
      double bump = 0.08;
      for(int i = 0; i < 3; ++i) if(i != axis) bump *= std::sin(M_PI * (c[i] + 1.) / 2.);
      c[axis] += (c[axis] > 0. ? bump : -bump);
    }
    m.point(v) = Kernel::Point_3(2. * c[0], c[1], c[2]);
  }
}

SSP::Parameterization_report run_with_features(Mesh& m, bool iso, SSP::Regularizer reg = SSP::Regularizer::Symmetric_Dirichlet,
                                                double feature_angle = 60.)
{
  SSP::Parameterization_options o;
  o.feature_iso_lines = iso;
  o.feature_angle = feature_angle;
  o.regularizer = reg;
  auto uv = m.add_property_map<Mesh::Halfedge_index, Kernel::Point_2>("h:uv").first;
  SSP::Parameterization_report r;
  EXPECT_EQ(SSP::parameterize(m, uv, o, &r), SSP::OK) << r.message;
  return r;
}

void expect_features_are_iso_lines(const std::string& file, std::size_t max_skipped, double feature_angle = 60.)
{
  Mesh m;
  std::string message;
  ASSERT_EQ(SSP::read_triangle_mesh(file, m, SSP::Read_options(), nullptr, &message), SSP::OK) << message;
  const SSP::Parameterization_report r = run_with_features(m, true, SSP::Regularizer::Symmetric_Dirichlet, feature_angle);
  const auto uv = m.property_map<Mesh::Halfedge_index, Kernel::Point_2>("h:uv").first;
  const Feature_alignment a = feature_alignment(m, uv);
  const std::size_t skipped = r.iso_lines.misaligned_edges + r.iso_lines.corner_conflicts;
  EXPECT_GT(r.iso_lines.feature_edges, 0u) << file;
  EXPECT_EQ(r.iso_lines.constrained_edges + skipped, r.iso_lines.feature_edges) << file;
  EXPECT_LE(skipped, max_skipped) << file;
  EXPECT_EQ(r.iso_lines.released_curves, 0u) << file << ": " << r.iso_lines.message;
  EXPECT_EQ(r.iso_lines.released_for_layout, 0u) << file << ": " << r.iso_lines.message;
  // every constrained edge is axis-aligned (both sides: 2 halfedges per edge, 1 on the border)
  EXPECT_LE(a.not_aligned, 2 * skipped) << file << " worst " << a.worst;
  EXPECT_EQ(r.flipped_faces, 0u) << file;
  EXPECT_LT(r.seam_residual, 1e-12) << file;
}

} // namespace

TEST(Feature_iso_lines, box_edges_are_iso_lines_exactly_and_only_with_the_option)
{
  Mesh iso_mesh, free_mesh;
  make_bulged_box(iso_mesh);
  make_bulged_box(free_mesh);
  const SSP::Parameterization_report iso = run_with_features(iso_mesh, true);
  const SSP::Parameterization_report free = run_with_features(free_mesh, false);
  // 12 box edges of 6 segments, every one constrained (the corners are cones of index 1: the
  // three curves at a corner meet at 90 degrees in UV)
  EXPECT_EQ(iso.iso_lines.feature_edges, 72u);
  EXPECT_EQ(iso.iso_lines.constrained_edges, 72u);
  EXPECT_EQ(iso.field.cones, 8u);
  const Feature_alignment a = feature_alignment(iso_mesh, iso_mesh.property_map<Mesh::Halfedge_index, Kernel::Point_2>("h:uv").first);
  const Feature_alignment b = feature_alignment(free_mesh, free_mesh.property_map<Mesh::Halfedge_index, Kernel::Point_2>("h:uv").first);
  EXPECT_EQ(a.feature_halfedges, 144u);
  EXPECT_EQ(a.not_aligned, 0u) << a.worst;
  EXPECT_GT(b.worst, 1e-4) << "the free map keeps the box edges straight: the test would not see the constraints";
  EXPECT_EQ(free.iso_lines.constrained_edges, 0u);
  EXPECT_EQ(iso.flipped_faces, 0u);
  EXPECT_LT(iso.seam_residual, 1e-12);
}

TEST(Feature_iso_lines, fandisk_feature_curves_are_iso_lines)
{
  expect_features_are_iso_lines(ssp_test::demo_dir() + "/fandisk.off", 3);
}

// compute_iso_line_subspace()'s boundary_first (what --quads uses): on CGAL's
// mech-holes-shark.off, with the field of the defaults (an ear aligned with its longest edge
// only), 18 boundary edges of ears are 31-44 degrees off their axis and 8 edges are dropped in
// conflicts; with boundary_first no boundary edge is dropped as misaligned (each goes on its
// nearer axis; asserted here through the counts only, edge by edge in the QuadPipeline test
// below) (measured: 283 -> 297 of 309 constrained, misaligned
// 18 -> 0, conflicts 8 -> 12: an ear's two edges now fall on one axis, which one triangle
// cannot keep - the ears need Cross_field_options::boundary_ear_corners too, see
// QuadPipeline.BoundaryIsoLinesAtEarsAndNextToFeatureEdges)
TEST(Feature_iso_lines, boundary_first_leaves_no_boundary_edge_misaligned)
{
  Mesh m;
  std::string message;
  ASSERT_EQ(SSP::read_triangle_mesh(ssp_test::demo_dir() + "/mech-holes-shark.off", m, SSP::Read_options(), nullptr, &message),
            SSP::OK) << message;
  ssp_test::Pipeline p(m, ssp_test::Pipeline::Space);
  ASSERT_EQ(p.space_code, SSP::OK);
  const SSP::Seamless_problem<Mesh> problem(m, p.space);
  auto iso = m.add_property_map<Edge, bool>("e:test_iso", false).first;
  std::size_t border = 0;
  for(Edge e : edges(m))
  {
    put(iso, e, get(p.sharp, e) || is_border(e, m));
    border += is_border(e, m) ? 1 : 0;
  }
  ASSERT_GT(border, 0u);
  SSP::Linear_subspace plain, first;
  SSP::Iso_line_report rp, rf;
  ASSERT_EQ(SSP::compute_iso_line_subspace(m, problem, iso, plain, &rp, 30., false), SSP::OK);
  ASSERT_EQ(SSP::compute_iso_line_subspace(m, problem, iso, first, &rf, 30., true), SSP::OK);
  std::cout << "mech-holes-shark: " << rp.constrained_edges << " -> " << rf.constrained_edges << " of " << rp.feature_edges
            << " constrained, misaligned " << rp.misaligned_edges << " -> " << rf.misaligned_edges << ", conflicts "
            << rp.corner_conflicts << " -> " << rf.corner_conflicts << std::endl;
  EXPECT_EQ(rf.feature_edges, rp.feature_edges);
  EXPECT_GE(rp.misaligned_edges, 18u);
  EXPECT_EQ(rf.misaligned_edges, 0u);
  EXPECT_GE(rf.constrained_edges, rp.constrained_edges + 10);
  EXPECT_GT(rf.removed_unknowns, rp.removed_unknowns);
  EXPECT_EQ(rf.removed_unknowns + first.dimension(), std::size_t(problem.dimension()));
}

// hand.off (CGAL's demo data): an organic mesh with 128 edges above 60 degrees; with all of them
// iso-lines the layout stays tangled, so the pipeline (iso-lines are its default) releases those
// near the faces left flipped and keeps the others
TEST(Feature_iso_lines, released_near_the_faces_a_layout_cannot_untangle)
{
  EXPECT_TRUE(SSP::Parameterization_options().feature_iso_lines);
  Mesh m;
  ASSERT_EQ(SSP::read_triangle_mesh(ssp_test::demo_dir() + "/hand.off", m), SSP::OK);
  SSP::Parameterization_options o;
  o.newton.max_iterations = 5;
  auto uv = m.add_property_map<Mesh::Halfedge_index, Kernel::Point_2>("h:uv").first;
  SSP::Parameterization_report r;
  ASSERT_EQ(SSP::parameterize(m, uv, o, &r), SSP::OK) << r.message;
  EXPECT_EQ(r.flipped_faces, 0u);
  EXPECT_LT(r.seam_residual, 1e-12);
  EXPECT_GT(r.iso_lines.feature_edges, 100u);
  EXPECT_GT(r.iso_lines.released_for_layout, 0u);
  EXPECT_GT(r.iso_lines.constrained_edges, 10u) << "not all released: " << r.iso_lines.message;
  EXPECT_LE(r.iso_lines.constrained_edges + r.iso_lines.released_for_layout, r.iso_lines.feature_edges);
  EXPECT_NE(r.iso_lines.message.find("released"), std::string::npos) << r.iso_lines.message;
  // the kept ones are iso-lines: at most the others' halfedges are not axis-aligned
  const Feature_alignment a = feature_alignment(m, uv);
  EXPECT_LE(a.not_aligned, 2 * (r.iso_lines.feature_edges - r.iso_lines.constrained_edges));
  EXPECT_GE(a.feature_halfedges - a.not_aligned, r.iso_lines.constrained_edges);
}

TEST(Feature_iso_lines, shared_cad_meshes)
{
  if(!have_shared()) GTEST_SKIP();
  for(const char* f : {"couplingdown.off", "mech-holes-shark.off", "rocker-arm2500.obj"})
    expect_features_are_iso_lines(shared_dir + "/" + f, 8);
  // the cup's rim is sharp only below 60 degrees: 58 feature edges at 30
  expect_features_are_iso_lines(shared_dir + "/cup_input_simple_10000.off", 8, 30.);
}

TEST(Feature_iso_lines, subspace_problem_derivatives_match_finite_differences)
{
  Mesh m;
  make_bulged_box(m);
  ssp_test::Pipeline p(m, ssp_test::Pipeline::Layout);
  ASSERT_EQ(p.space_code, SSP::OK);
  auto sharp = m.add_property_map<Edge, bool>("e:test_sharp", false).first;
  const std::size_t n_sharp = SSP::detect_sharp_edges(m, 60., sharp);
  ASSERT_EQ(n_sharp, 72u);
  SSP::Linear_subspace sub;
  SSP::Iso_line_report rep;
  SSP::compute_iso_line_subspace(m, *p.problem, sharp, sub, &rep);
  EXPECT_EQ(rep.removed_unknowns + sub.dimension(), std::size_t(p.problem->dimension()));
  EXPECT_GT(rep.removed_unknowns, 0u);
  typedef SSP::Weighted_sum<SSP::Shear_energy, SSP::Symmetric_Dirichlet_energy> Energy;
  SSP::Seamless_objective<Mesh, Energy> objective(*p.problem, Energy({10., 1.}));
  SSP::Subspace_problem<SSP::Seamless_objective<Mesh, Energy>> reduced(objective, sub);
  // a point of the subspace near the layout: z of the layout (which is not in the subspace),
  // so that every y = N z keeps the constraints exactly
  const Eigen::VectorXd z = sub.z(p.y);
  EXPECT_LT(sub.residual(sub.y(z)), 1e-14);
  Eigen::VectorXd g;
  SSP::Subspace_problem<SSP::Seamless_objective<Mesh, Energy>>::Matrix H;
  const double e = reduced.evaluate(z, g, H, SSP::Eigenvalue_filter::None, 0.);
  ASSERT_TRUE(std::isfinite(e));
  const Eigen::MatrixXd Hd = Eigen::MatrixXd(H).selfadjointView<Eigen::Lower>();
  const double h = 1e-6 * z.cwiseAbs().maxCoeff();
  double worst_g = 0., worst_h = 0.;
  for(Eigen::Index k = 0; k < z.size(); k += 7)
  {
    Eigen::VectorXd zp = z, zm = z;
    zp[k] += h;
    zm[k] -= h;
    worst_g = (std::max)(worst_g, std::abs((reduced.energy(zp) - reduced.energy(zm)) / (2. * h) - g[k]));
    Eigen::VectorXd gp, gm;
    SSP::Subspace_problem<SSP::Seamless_objective<Mesh, Energy>>::Matrix Hp, Hm;
    reduced.evaluate(zp, gp, Hp, SSP::Eigenvalue_filter::None, 0.);
    reduced.evaluate(zm, gm, Hm, SSP::Eigenvalue_filter::None, 0.);
    worst_h = (std::max)(worst_h, ((gp - gm) / (2. * h) - Hd.col(k)).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst_g, 1e-5 * (1. + g.cwiseAbs().maxCoeff()));
  EXPECT_LT(worst_h, 1e-4 * (1. + Hd.cwiseAbs().maxCoeff()));
}
