// The library as a CGAL user programs against it (issue 11): one energy concept consumed as
// documented (single energies, user energies, their own data and projected Hessians), the
// generic optimizer over a user's problem with a visitor, the solver traits everywhere, the
// parameterizer with the caller's maps for every stage and clear errors for inconsistent input.

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Shear_seamless_parameterization.h>
#include <CGAL/Shear_seamless_parameterization/Energies/check_derivatives.h>

#include "generated_meshes.h"
#include "pipeline_fixture.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace SSP = CGAL::Shear_seamless_parameterization;
typedef CGAL::Simple_cartesian<double> Kernel;
typedef CGAL::Surface_mesh<Kernel::Point_3> Mesh;
typedef Mesh::Vertex_index Vertex;
typedef Mesh::Edge_index Edge;
typedef Mesh::Face_index Face;
typedef Mesh::Halfedge_index Halfedge;

namespace {

bool read_demo(const std::string& name, Mesh& m)
{
  std::string message;
  const bool ok = SSP::read_triangle_mesh(ssp_test::demo_dir() + "/" + name, m, &message) == SSP::OK;
  EXPECT_TRUE(ok) << name << ": " << message;
  return ok;
}

// an ARAP-like face energy written with the public kit: sum (sigma_i - 1)^2 =
// |J|^2 - 2 sqrt(|J|^2 + 2 det J) + 2, infinite for det J <= 0; with a counter of its own
// projected Hessian (a Gauss-Newton-like PSD matrix: 2 I, which is PSD) to see it is used
struct Arap_energy
{
  static constexpr SSP::Element_kind kind = SSP::Element_kind::Face;
  typedef Eigen::Matrix2d Input;
  typedef SSP::Face_data Element_data;
  typedef Eigen::Matrix<double, 4, 1> Gradient;
  typedef Eigen::Matrix<double, 4, 4> Hessian;
  std::size_t* projections = nullptr;

  double evaluate(const Eigen::Matrix2d& J, const Element_data&, Gradient* g, Hessian* H) const
  {
    const SSP::Vector4 v = SSP::vec(J);
    const SSP::Invariant<4> q[2] = {SSP::invariant_frobenius(v), SSP::invariant_det(v)};
    const double f = q[0].value, d = q[1].value;
    if(!(d > 0.))
    {
      if(g) g->setZero();
      if(H) H->setZero();
      return std::numeric_limits<double>::infinity();
    }
    const double s = std::sqrt(f + 2. * d);  // sigma_1 + sigma_2
    const Eigen::Vector2d dphi(1. - 1. / s, -2. / s);
    Eigen::Matrix2d hphi;
    hphi << 0.5 / (s * s * s), 1. / (s * s * s), 1. / (s * s * s), 2. / (s * s * s);
    SSP::compose<4, 2>(q, dphi, hphi, g, H);
    return f - 2. * s + 2.;
  }
};

struct Arap_with_projection : Arap_energy
{
  Hessian projected_hessian(const Eigen::Matrix2d&, const Element_data&) const
  {
    if(projections) ++*projections;
    return 2. * Hessian::Identity();
  }
};

// an energy that makes its own per-face data: a target area per face (here: its rest area
// times 2), E = (det J - target / area)^2 ... measured through the data it was given
struct Target_area_energy
{
  static constexpr SSP::Element_kind kind = SSP::Element_kind::Face;
  typedef Eigen::Matrix2d Input;
  struct Element_data { double scale = 0.; std::size_t index = 0; };
  Element_data element_data(const SSP::Face_context& c) const { return {2., c.index}; }
  double evaluate(const Eigen::Matrix2d& J, const Element_data& d, Eigen::Matrix<double, 4, 1>* g,
                  Eigen::Matrix<double, 4, 4>* H) const
  {
    const SSP::Vector4 v = SSP::vec(J);
    const SSP::Invariant<4> q[1] = {SSP::invariant_det(v)};
    const double r = q[0].value - d.scale;
    Eigen::Matrix<double, 1, 1> dphi, hphi;
    dphi << 2. * r;
    hphi << 2.;
    SSP::compose<4, 1>(q, dphi, hphi, g, H);
    return r * r;
  }
};

// the disk problem of a square grid, with its Tutte-like start: the Poisson layout
struct Square_run
{
  Mesh m;
  std::unique_ptr<ssp_test::Pipeline> pipeline;
  Square_run(int n = 12)
  {
    ssp_test::make_square(m, n);
    pipeline.reset(new ssp_test::Pipeline(m, ssp_test::Pipeline::Layout));
  }
  const SSP::Seamless_problem<Mesh>& problem() const { return *pipeline->problem; }
  const Eigen::VectorXd& y() const { return pipeline->y; }
};

} // namespace

TEST(Energy_concept, a_user_energy_passes_the_public_derivative_check)
{
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  for(int k = 0; k < 20; ++k)
  {
    Eigen::Matrix2d J = Eigen::Matrix2d::Identity();
    for(int i = 0; i < 4; ++i) J(i / 2, i % 2) += u(rng);
    if(!(J.determinant() > 0.1)) continue;
    const SSP::Derivative_check c = SSP::check_derivatives(Arap_energy(), J);
    EXPECT_TRUE(c.passed(1e-6)) << c.gradient_error << " " << c.hessian_error;
    // the package's energies pass it too, and a wrong derivative fails it
    EXPECT_TRUE(SSP::check_derivatives(SSP::Shear_energy(), J).passed(1e-6));
  }
  struct Wrong : Arap_energy
  {
    double evaluate(const Eigen::Matrix2d& J, const Element_data& d, Gradient* g, Hessian* H) const
    {
      const double e = Arap_energy::evaluate(J, d, g, H);
      if(g) (*g)[0] *= 1.01;
      return e;
    }
  };
  Eigen::Matrix2d J;
  J << 1.2, 0.3, -0.1, 0.9;
  EXPECT_FALSE(SSP::check_derivatives(Wrong(), J).passed(1e-6));
}

TEST(Energy_concept, single_energies_compile_in_the_optimizer_directly)
{
  Square_run run;
  // a single energy, not wrapped in a Weighted_sum
  SSP::Newton_optimizer<SSP::Symmetric_Dirichlet_energy> iso;
  Eigen::VectorXd y1 = run.y();
  const SSP::Newton_report r1 = iso.minimize(run.problem(), SSP::Symmetric_Dirichlet_energy(), y1);
  EXPECT_EQ(r1.code, SSP::OK);
  // the same as the one-term sum, bit for bit
  typedef SSP::Weighted_sum<SSP::Symmetric_Dirichlet_energy> Sum;
  SSP::Newton_optimizer<Sum> sum;
  Eigen::VectorXd y2 = run.y();
  const SSP::Newton_report r2 = sum.minimize(run.problem(), Sum({1.}), y2);
  EXPECT_EQ(r1.iterations, r2.iterations);
  EXPECT_EQ((y1 - y2).cwiseAbs().maxCoeff(), 0.);
  // shear alone (scale invariant, not a barrier) runs too
  SSP::Newton_optimizer<SSP::Shear_energy> shear;
  Eigen::VectorXd y3 = run.y();
  EXPECT_EQ(shear.minimize(run.problem(), SSP::Shear_energy(), y3).code, SSP::OK);
  EXPECT_EQ(SSP::count_flipped_faces(run.problem(), run.problem().x(y3)), 0u);
}

TEST(Energy_concept, an_energys_own_projected_hessian_is_used)
{
  Square_run run;
  std::size_t own = 0;
  Arap_with_projection E;
  E.projections = &own;
  SSP::Newton_options o;
  o.max_iterations = 3;
  SSP::Newton_optimizer<Arap_with_projection> newton(o);
  Eigen::VectorXd y = run.y();
  const SSP::Newton_report r = newton.minimize(run.problem(), E, y);
  EXPECT_EQ(r.code, SSP::OK);
  // once per face and evaluation (at least one evaluation per iteration)
  EXPECT_EQ(own % run.problem().face_count(), 0u);
  EXPECT_GE(own, std::size_t(r.iterations) * run.problem().face_count());
  EXPECT_GT(r.iterations, 0);
  // and the plain ARAP energy (no projected_hessian) converges to the same minimum
  Eigen::VectorXd y2 = run.y();
  SSP::Newton_optimizer<Arap_energy>(o).minimize(run.problem(), Arap_energy(), y2);
  const SSP::Seamless_objective<Mesh, Arap_energy> arap(run.problem(), Arap_energy());
  EXPECT_LT(arap.energy(y2), arap.energy(run.y()));
}

TEST(Energy_concept, energies_make_their_own_element_data)
{
  Square_run run;
  SSP::Seamless_objective<Mesh, Target_area_energy> objective(run.problem(), Target_area_energy());
  SSP::Newton_optimizer<Target_area_energy> newton;
  Eigen::VectorXd y = run.y();
  ASSERT_EQ(newton.minimize(objective, y).code, SSP::OK);
  // every face reached the data's det J = 2
  const Eigen::VectorXd x = run.problem().x(y);
  for(std::size_t i = 0; i < run.problem().face_count(); ++i)
    EXPECT_NEAR(run.problem().jacobian(i, x).determinant(), 2., 1e-3);
  // in a sum, each term gets its own data
  typedef SSP::Weighted_sum<SSP::Frame_alignment_energy, Target_area_energy> Sum;
  const Sum sum({0., 1.});
  const Sum::Face_element_data d = sum.element_data(run.problem().face_context(3));
  EXPECT_EQ(std::get<1>(d).index, 3u);
  EXPECT_EQ(std::get<0>(d).frame, run.problem().frame(3));
}

namespace {

// a user's NewtonProblem: E(y) = sum_i (y_i - i)^4 / 4 + (y_i - i)^2 / 2 on a diagonal pattern,
// with a step bound |t p_i| < 10
struct Quartic_problem
{
  typedef Eigen::SparseMatrix<double> Matrix;
  typedef Eigen::VectorXd Vector;
  Matrix m_pattern;
  int evaluations = 0;
  explicit Quartic_problem(int n) : m_pattern(n, n)
  {
    m_pattern.setIdentity();
    m_pattern.makeCompressed();
  }
  std::size_t dimension() const { return std::size_t(m_pattern.rows()); }
  const Matrix& pattern() const { return m_pattern; }
  double energy(const Vector& y) const
  {
    double e = 0.;
    for(Eigen::Index i = 0; i < y.size(); ++i)
    {
      const double d = y[i] - double(i);
      e += 0.25 * d * d * d * d + 0.5 * d * d;
    }
    return e;
  }
  double evaluate(const Vector& y, Vector& g, Matrix& H, SSP::Eigenvalue_filter, double regularization)
  {
    ++evaluations;
    g.resize(y.size());
    H = m_pattern;
    for(Eigen::Index i = 0; i < y.size(); ++i)
    {
      const double d = y[i] - double(i);
      g[i] = d * d * d + d;
      H.valuePtr()[i] = 3. * d * d + 1. + regularization;
    }
    return energy(y);
  }
  double max_step(const Vector&, const Vector& p, double t_max) const
  {
    const double m = p.cwiseAbs().maxCoeff();
    return m > 0. ? (std::min)(t_max, 10. / m) : t_max;
  }
  double change_norm(const Vector& p) const { return p.norm(); }
};

// counts what it is told, stops after `stop_after` iterations
struct Counting_visitor : SSP::Newton_visitor
{
  int analyses = 0, iterations = 0, finished_calls = 0, stop_after = 1000;
  void analysis_done(double) { ++analyses; }
  bool iteration_done(const SSP::Newton_iteration&, const SSP::Newton_iteration_times& t)
  {
    EXPECT_GE(t.hessian_seconds, 0.);
    return ++iterations < stop_after;
  }
  void finished(const SSP::Newton_report&) { ++finished_calls; }
};

// Default traits that count their factorizations
struct Counting_traits : SSP::Eigen_LDLT_solver_traits
{
  static int factorizations;
  bool factorize(const Matrix& A)
  {
    ++factorizations;
    return SSP::Eigen_LDLT_solver_traits::factorize(A);
  }
};
int Counting_traits::factorizations = 0;

} // namespace

TEST(Newton_optimizer, minimizes_a_user_problem_with_a_visitor)
{
  Quartic_problem problem(50);
  Eigen::VectorXd y = Eigen::VectorXd::Constant(50, 30.);
  SSP::Newton_options o;
  o.gradient_tolerance = 1e-14;  // the default is relative to the start's (large) gradient
  SSP::Newton_optimizer<SSP::Shear_energy> newton(o);  // the energy parameter is not used by the generic overload
  Counting_visitor visitor;
  const SSP::Newton_report r = newton.minimize(problem, y, visitor);
  EXPECT_EQ(r.code, SSP::OK);
  for(Eigen::Index i = 0; i < y.size(); ++i) EXPECT_NEAR(y[i], double(i), 1e-6);
  EXPECT_EQ(visitor.analyses, 1);
  EXPECT_EQ(visitor.iterations, r.iterations);
  EXPECT_EQ(visitor.finished_calls, 1);
  // the step bound was active at the start (|p| ~ 30 > 10)
  EXPECT_LT(r.history.front().max_step, 1.);
  // the analysis is held for this pattern: a second run does not redo it
  EXPECT_TRUE(newton.is_analyzed(problem.pattern()));
  Counting_visitor second;
  Eigen::VectorXd y2 = Eigen::VectorXd::Constant(50, -5.);
  newton.minimize(problem, y2, second);
  EXPECT_EQ(second.analyses, 0);
  // another pattern (another size) is analyzed again, and forget_analysis() drops it
  Quartic_problem other(20);
  Eigen::VectorXd y3 = Eigen::VectorXd::Zero(20);
  Counting_visitor third;
  newton.minimize(other, y3, third);
  EXPECT_EQ(third.analyses, 1);
  newton.forget_analysis();
  EXPECT_FALSE(newton.is_analyzed(other.pattern()));
}

TEST(Newton_optimizer, a_visitor_cancels_and_keeps_the_result_so_far)
{
  Mesh m;
  ssp_test::make_torus(m, 3., 1., 40, 14);
  ssp_test::Pipeline p(m, ssp_test::Pipeline::Layout);
  ASSERT_EQ(p.layout_code, SSP::OK);
  typedef SSP::Weighted_sum<SSP::Shear_energy, SSP::Symmetric_Dirichlet_energy> Energy;
  SSP::Newton_optimizer<Energy> newton;
  Counting_visitor visitor;
  visitor.stop_after = 2;
  Eigen::VectorXd y = p.y;
  const SSP::Newton_report r = newton.minimize(*p.problem, Energy({10., 1.}), y, visitor);
  EXPECT_EQ(r.code, SSP::OK);
  EXPECT_EQ(r.stop, SSP::Newton_stop::Callback);
  EXPECT_EQ(r.iterations, 2);
  EXPECT_LT(r.final_energy, r.initial_energy);
}

TEST(Newton_optimizer, the_solver_traits_factorize_the_local_blocks_too)
{
  Mesh m;
  ssp_test::make_torus(m, 3., 1., 40, 14);
  ssp_test::Pipeline p(m, ssp_test::Pipeline::Layout);
  ASSERT_EQ(p.layout_code, SSP::OK);
  // flip a few faces near one vertex and untangle them locally, with counting traits
  Eigen::VectorXd y = p.y;
  const Eigen::VectorXd x0 = p.problem->x(y);
  const auto& w = p.problem->wedges(0);
  const std::size_t j = p.space.terms(w[0])[0].first;
  const Eigen::Vector2d mid = 0.5 * (x0.segment<2>(Eigen::Index(2 * w[1])) + x0.segment<2>(Eigen::Index(2 * w[2])));
  y.segment<2>(Eigen::Index(2 * j)) += 1.2 * (mid - x0.segment<2>(Eigen::Index(2 * w[0])));
  const Eigen::VectorXd x = p.problem->x(y);
  ASSERT_GT(SSP::count_flipped_faces(*p.problem, x), 0u);
  const std::vector<Eigen::Index> active = SSP::internal::unknowns_near_flipped_faces(*p.problem, x, 4);
  SSP::Initial_layout_statistics st;
  Counting_traits::factorizations = 0;
  const std::size_t left = SSP::internal::untangle<Counting_traits>(*p.problem, y, SSP::Initial_layout_options(), st, &active, 20);
  EXPECT_EQ(left, 0u);
  EXPECT_GT(Counting_traits::factorizations, 0);
}

// ---------------------------------------------------------------------------------------------
// The parameterizer with the caller's maps

namespace {

struct Stage_run
{
  Mesh& m;
  Mesh::Property_map<Halfedge, Kernel::Point_2> uv;
  Mesh::Property_map<Vertex, int> cones;
  Mesh::Property_map<Edge, bool> seams;
  Mesh::Property_map<Face, double> field;
  Mesh::Property_map<Edge, int> matchings;
  SSP::Parameterization_report report;
  SSP::Error_code code = SSP::OK;

  explicit Stage_run(Mesh& mesh, const std::string& tag) : m(mesh)
  {
    uv = m.add_property_map<Halfedge, Kernel::Point_2>("h:uv_" + tag).first;
    cones = m.add_property_map<Vertex, int>("v:cones_" + tag, 0).first;
    seams = m.add_property_map<Edge, bool>("e:seams_" + tag, false).first;
    field = m.add_property_map<Face, double>("f:field_" + tag, 0.).first;
    matchings = m.add_property_map<Edge, int>("e:matchings_" + tag, 0).first;
  }
  // the outputs of every stage into this run's maps, plus `extra`
  auto outputs() const
  {
    return SSP::Stage_maps<>().cone_index_map(cones).seam_map(seams).frame_angle_map(field).matching_map(matchings);
  }
  std::size_t count_cones() const
  {
    std::size_t n = 0;
    for(Vertex v : vertices(m)) n += get(cones, v) != 0;
    return n;
  }
};

SSP::Parameterization_options fast_options()
{
  SSP::Parameterization_options o;
  o.newton.max_iterations = 30;
  return o;
}

} // namespace

TEST(Parameterizer, results_go_to_the_callers_maps_and_the_default_maps_are_left_alone)
{
  Mesh m;
  ASSERT_TRUE(read_demo("elephant.off", m));
  Stage_run a(m, "a");
  SSP::Shear_seamless_parameterizer_3<Mesh> parameterizer(fast_options());
  a.code = parameterizer.parameterize(m, a.uv, a.outputs(), &a.report);
  ASSERT_EQ(a.code, SSP::OK) << a.report.message;
  EXPECT_EQ(a.report.flipped_faces, 0u);
  EXPECT_EQ(a.count_cones(), a.report.field.cones);
  std::size_t seam_edges = 0;
  for(Edge e : edges(m)) seam_edges += get(a.seams, e);
  EXPECT_EQ(seam_edges, a.report.cut.seam_edges);
  // given as outputs, the stages did not create the default maps
  EXPECT_FALSE((m.property_map<Vertex, int>("v:cone_index").second));
  EXPECT_FALSE((m.property_map<Edge, bool>("e:on_seam").second));
  // the default call writes them: the same cones
  Mesh m2;
  ASSERT_TRUE(read_demo("elephant.off", m2));
  auto uv2 = m2.add_property_map<Halfedge, Kernel::Point_2>("h:uv").first;
  SSP::Parameterization_report r2;
  ASSERT_EQ(SSP::parameterize(m2, uv2, fast_options(), &r2), SSP::OK);
  const auto named = m2.property_map<Vertex, int>("v:cone_index");
  ASSERT_TRUE(named.second);
  for(Vertex v : vertices(m)) EXPECT_EQ(get(a.cones, v), get(named.first, v));
  EXPECT_EQ(r2.distortion.theta_stats.mean, a.report.distortion.theta_stats.mean);
}

namespace {

// prescribes the cones of a run (and then a moved set) and checks that the map has exactly
// them (parameterize() refuses a field whose cones differ), seamless and flip-free
void expect_prescribed_cones_come_back(const std::string& file)
{
  SCOPED_TRACE(file);
  Mesh m;
  std::string message;
  ASSERT_EQ(SSP::read_triangle_mesh(file, m, &message), SSP::OK) << message;
  Stage_run a(m, "a");
  SSP::Shear_seamless_parameterizer_3<Mesh> parameterizer(fast_options());
  ASSERT_EQ(parameterizer.parameterize(m, a.uv, a.outputs(), &a.report), SSP::OK) << a.report.message;
  auto given = m.add_property_map<Vertex, int>("v:given", 0).first;
  for(Vertex v : vertices(m)) put(given, v, get(a.cones, v));
  for(int moved = 0; moved < 2; ++moved)
  {
    if(moved == 1)
    {
      // the first interior cone goes to a vertex two rings away
      Vertex from = *vertices(m).begin();
      bool found = false;
      for(Vertex v : vertices(m))
        if(get(given, v) != 0 && !is_border(v, m)) { from = v; found = true; break; }
      ASSERT_TRUE(found);
      Vertex to = from;
      for(int ring = 0; ring < 2; ++ring)
        for(Vertex w : CGAL::vertices_around_target(halfedge(to, m), m))
          if(get(given, w) == 0 && !is_border(w, m)) { to = w; break; }
      ASSERT_NE(to, from);
      put(given, to, get(given, from));
      put(given, from, 0);
    }
    Stage_run b(m, moved ? "moved" : "same");
    auto maps = SSP::Stage_maps<>().cone_index_map(given, SSP::Map_use::Input).seam_map(b.seams);
    ASSERT_EQ(parameterizer.parameterize(m, b.uv, maps, &b.report), SSP::OK) << b.report.message;
    std::size_t n = 0;
    for(Vertex v : vertices(m)) n += get(given, v) != 0;
    EXPECT_EQ(b.report.field.cones, n);
    EXPECT_EQ(b.report.flipped_faces, 0u);
    EXPECT_LT(b.report.seam_residual, 1e-9);
    // the same cones through the field stage alone
    SSP::Seamless_space<Mesh> space;
    Eigen::VectorXd y;
    SSP::Parameterization_report r;
    auto field_maps = SSP::Stage_maps<>().cone_index_map(given, SSP::Map_use::Input);
    ASSERT_EQ(parameterizer.compute_start(m, space, y, r, &message, field_maps, SSP::Start_stage::Field), SSP::OK);
    // (the given map is input: the result is checked against it inside; count them)
    EXPECT_EQ(r.field.cones, n);
  }
}

} // namespace

TEST(Parameterizer, prescribed_cones_come_back_exactly_moved_or_not)
{
  for(const char* name : {"elephant.off", "eight.off", "mannequin-devil.off"})
    expect_prescribed_cones_come_back(ssp_test::demo_dir() + "/" + name);
}

TEST(Parameterizer, shared_prescribed_cones_on_a_closed_and_an_open_mesh)
{
  if(!ssp_test::have_shared()) GTEST_SKIP() << "no ../shared/data/meshes";
  for(const char* name : {"spot_low_resolution.obj", "hand_lowres.obj"})
    expect_prescribed_cones_come_back(ssp_test::shared_dir() + "/" + name);
}

TEST(Parameterizer, inconsistent_cones_are_refused_with_a_reason)
{
  Mesh m;
  ASSERT_TRUE(read_demo("elephant.off", m));
  auto given = m.add_property_map<Vertex, int>("v:given", 0).first;
  put(given, *vertices(m).begin(), 1);  // sum 1, not 4 chi = 8
  auto uv = m.add_property_map<Halfedge, Kernel::Point_2>("h:uv").first;
  SSP::Parameterization_report r;
  const SSP::Error_code code =
      SSP::parameterize(m, uv, SSP::Stage_maps<>().cone_index_map(given, SSP::Map_use::Input), fast_options(), &r);
  EXPECT_EQ(code, SSP::ERROR_INVALID_CONES);
  EXPECT_NE(r.message.find("4"), std::string::npos) << r.message;
}

TEST(Parameterizer, given_field_gives_the_computed_result_bit_for_bit)
{
  Mesh m;
  ASSERT_TRUE(read_demo("eight.off", m));
  Stage_run a(m, "a");
  SSP::Shear_seamless_parameterizer_3<Mesh> parameterizer(fast_options());
  ASSERT_EQ(parameterizer.parameterize(m, a.uv, a.outputs(), &a.report), SSP::OK);
  Stage_run b(m, "b");
  auto maps = SSP::Stage_maps<>().frame_angle_map(a.field, SSP::Map_use::Input).matching_map(a.matchings, SSP::Map_use::Input)
                                 .cone_index_map(b.cones);
  ASSERT_EQ(parameterizer.parameterize(m, b.uv, maps, &b.report), SSP::OK) << b.report.message;
  EXPECT_EQ(b.report.distortion.theta_stats.mean, a.report.distortion.theta_stats.mean);
  EXPECT_EQ(b.report.newton.iterations, a.report.newton.iterations);
  for(Vertex v : vertices(m)) EXPECT_EQ(get(b.cones, v), get(a.cones, v));
  // other matchings than the field's rounding are used as given: one more quarter turn across
  // one edge moves one quarter turn of index from one end of the edge to the other
  Edge e = *edges(m).begin();
  for(Edge f : edges(m)) if(!is_border(f, m)) { e = f; break; }
  put(a.matchings, e, (get(a.matchings, e) + 1) % 4);
  Stage_run c(m, "c");
  auto other = SSP::Stage_maps<>().frame_angle_map(a.field, SSP::Map_use::Input).matching_map(a.matchings, SSP::Map_use::Input)
                                  .cone_index_map(c.cones);
  SSP::Seamless_space<Mesh> space;
  Eigen::VectorXd y;
  std::string message;
  ASSERT_EQ(parameterizer.compute_start(m, space, y, c.report, &message, other, SSP::Start_stage::Field), SSP::OK) << message;
  EXPECT_EQ(c.report.field.index_sum, a.report.field.index_sum);
  const Vertex s = source(halfedge(e, m), m), t = target(halfedge(e, m), m);
  EXPECT_EQ(std::abs(get(c.cones, s) - get(a.cones, s)), 1);
  EXPECT_EQ(get(c.cones, s) - get(a.cones, s), get(a.cones, t) - get(c.cones, t));
  std::size_t changed = 0;
  for(Vertex v : vertices(m)) changed += get(c.cones, v) != get(a.cones, v);
  EXPECT_EQ(changed, 2u);
  // the same through the public function
  auto cones = m.add_property_map<Vertex, int>("v:from_matchings", 0).first;
  EXPECT_EQ(SSP::compute_cone_indices(m, a.field, a.matchings, cones), SSP::OK);
  for(Vertex v : vertices(m)) EXPECT_EQ(get(cones, v), get(c.cones, v));
  // a non-finite angle too
  put(a.field, *faces(m).begin(), std::nan(""));
  auto nan_field = SSP::Stage_maps<>().frame_angle_map(a.field, SSP::Map_use::Input);
  EXPECT_EQ(parameterizer.parameterize(m, c.uv, nan_field, &c.report), SSP::ERROR_INVALID_FIELD);
}

TEST(Parameterizer, given_seams_are_kept_and_bad_ones_refused)
{
  Mesh m;
  ASSERT_TRUE(read_demo("eight.off", m));
  Stage_run a(m, "a");
  SSP::Parameterization_options o = fast_options();
  SSP::Shear_seamless_parameterizer_3<Mesh> iso(o);
  ASSERT_EQ(iso.parameterize(m, a.uv, a.outputs(), &a.report), SSP::OK);
  // the seams of the first run, given to a run with another energy
  o.regularizer = SSP::Regularizer::MIPS;
  SSP::Shear_seamless_parameterizer_3<Mesh> mips(o);
  Stage_run b(m, "b");
  auto maps = SSP::Stage_maps<>().seam_map(a.seams, SSP::Map_use::Input);
  ASSERT_EQ(mips.parameterize(m, b.uv, maps, &b.report), SSP::OK) << b.report.message;
  EXPECT_EQ(b.report.cut.seam_edges, a.report.cut.seam_edges);
  EXPECT_EQ(b.report.flipped_faces, 0u);
  // UVs of the corners of a vertex agree off the given seams
  for(Edge e : edges(m))
  {
    if(get(a.seams, e) || is_border(e, m)) continue;
    const Halfedge h = halfedge(e, m), g = opposite(h, m);
    EXPECT_LT(CGAL::squared_distance(get(b.uv, h), get(b.uv, prev(g, m))), 1e-18);
  }
  // a cut that misses the handles (no seam at all on a genus-2 surface) is refused
  auto none = m.add_property_map<Edge, bool>("e:none", false).first;
  Stage_run c(m, "c");
  EXPECT_EQ(mips.parameterize(m, c.uv, SSP::Stage_maps<>().seam_map(none, SSP::Map_use::Input), &c.report),
            SSP::ERROR_INVALID_CUT);
  EXPECT_FALSE(c.report.message.empty());
}

TEST(Parameterizer, a_given_map_is_the_start_and_keeps_its_seams)
{
  Mesh m;
  ASSERT_TRUE(read_demo("elephant.off", m));
  Stage_run a(m, "a");
  SSP::Parameterization_options o = fast_options();
  o.shear_weight = 0.;  // iso only: then reduce shear from there
  SSP::Shear_seamless_parameterizer_3<Mesh> iso(o);
  ASSERT_EQ(iso.parameterize(m, a.uv, a.outputs(), &a.report), SSP::OK);
  SSP::Parameterization_options o2 = fast_options();
  o2.shear_weight = 10.;
  SSP::Shear_seamless_parameterizer_3<Mesh> shear(o2);
  Stage_run b(m, "b");
  auto maps = SSP::Stage_maps<>().start_uv_map(a.uv).seam_map(b.seams).cone_index_map(b.cones);
  ASSERT_EQ(shear.parameterize(m, b.uv, maps, &b.report), SSP::OK) << b.report.message;
  // the start map was seamless: projected at round-off; its seams and cones were kept
  EXPECT_LT(b.report.start_map.residual, 1e-9);
  EXPECT_EQ(b.report.layout.untangling_rounds, 0);
  for(Edge e : edges(m)) EXPECT_EQ(get(b.seams, e), get(a.seams, e));
  for(Vertex v : vertices(m)) EXPECT_EQ(get(b.cones, v), get(a.cones, v));
  EXPECT_LT(b.report.distortion.theta_stats.mean, 0.8 * a.report.distortion.theta_stats.mean);
  EXPECT_EQ(b.report.flipped_faces, 0u);
  // a start map with a flipped face is refused
  auto flipped = m.add_property_map<Halfedge, Kernel::Point_2>("h:flipped").first;
  // mirror the whole map: every face flipped, still seamless
  for(Halfedge h : halfedges(m)) if(!is_border(h, m)) put(flipped, h, Kernel::Point_2(-get(a.uv, h).x(), get(a.uv, h).y()));
  Stage_run c(m, "c");
  EXPECT_EQ(shear.parameterize(m, c.uv, SSP::Stage_maps<>().start_uv_map(flipped), &c.report), SSP::ERROR_INVALID_START_MAP);
  EXPECT_FALSE(c.report.message.empty());
}

TEST(Parameterizer, a_vertex_point_map_is_read_and_the_mesh_is_left_as_it_was)
{
  Mesh m;
  ASSERT_TRUE(read_demo("eight.off", m));
  // the points, scaled by 3 and moved, in a map of the caller's
  auto points = m.add_property_map<Vertex, Kernel::Point_3>("v:my_points").first;
  for(Vertex v : vertices(m))
  {
    const Kernel::Point_3 p = m.point(v);
    put(points, v, Kernel::Point_3(3. * p.x() + 7., 3. * p.y(), 3. * p.z() - 2.));
  }
  std::vector<Kernel::Point_3> before;
  for(Vertex v : vertices(m)) before.push_back(m.point(v));
  Stage_run a(m, "a"), b(m, "b");
  SSP::Shear_seamless_parameterizer_3<Mesh> parameterizer(fast_options());
  ASSERT_EQ(parameterizer.parameterize(m, a.uv, a.outputs(), &a.report), SSP::OK);
  ASSERT_EQ(parameterizer.parameterize(m, b.uv, b.outputs().vertex_point_map(points), &b.report), SSP::OK);
  std::size_t i = 0;
  for(Vertex v : vertices(m)) EXPECT_EQ(m.point(v), before[i++]);
  EXPECT_NEAR(b.report.normalization_scale, 3. * a.report.normalization_scale, 1e-9 * a.report.normalization_scale);
  EXPECT_EQ(b.report.field.cones, a.report.field.cones);
  EXPECT_NEAR(b.report.distortion.theta_stats.mean, a.report.distortion.theta_stats.mean, 1e-5);
  // the UVs are in the units of the caller's points
  double la = 0., lb = 0.;
  for(Halfedge h : halfedges(m))
    if(!is_border(h, m))
    {
      la += std::sqrt(CGAL::squared_distance(get(a.uv, h), get(a.uv, next(h, m))));
      lb += std::sqrt(CGAL::squared_distance(get(b.uv, h), get(b.uv, next(h, m))));
    }
  EXPECT_NEAR(lb / la, 3., 1e-4);
}

TEST(Parameterizer, user_energy_solver_and_concurrency_policies)
{
  Mesh m;
  ASSERT_TRUE(read_demo("elephant.off", m));
  typedef SSP::Weighted_sum<SSP::Shear_energy, Arap_energy> Energy;
  SSP::Parameterization_options o = fast_options();
  SSP::Shear_seamless_parameterizer_3<Mesh, Energy, SSP::Eigen_LLT_solver_traits, CGAL::Sequential_tag> arap(o, Energy({10., 1.}));
  EXPECT_FALSE(arap.needs_hinges());
  Stage_run a(m, "a");
  ASSERT_EQ(arap.parameterize(m, a.uv, a.outputs(), &a.report), SSP::OK) << a.report.message;
  EXPECT_EQ(a.report.flipped_faces, 0u);
  EXPECT_GT(a.report.newton.iterations, 0);
  // the energy's weights matter: without the shear term theta is larger
  SSP::Shear_seamless_parameterizer_3<Mesh, Energy> arap_only(o, Energy({0., 1.}));
  Stage_run b(m, "b");
  ASSERT_EQ(arap_only.parameterize(m, b.uv, b.outputs(), &b.report), SSP::OK);
  EXPECT_LT(a.report.distortion.theta_stats.mean, b.report.distortion.theta_stats.mean);
  // a hinge energy asks for the hinges
  typedef SSP::Weighted_sum<SSP::Shear_energy, SSP::Smoothness_energy> Smooth;
  SSP::Shear_seamless_parameterizer_3<Mesh, Smooth> smooth(o, Smooth({10., 1.}));
  EXPECT_TRUE(smooth.needs_hinges());
}
