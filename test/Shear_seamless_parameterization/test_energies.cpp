// Energies, their derivatives, the chain rule J = Q P^-1, and the distortion measures.

#include <CGAL/Shear_seamless_parameterization/Energies/Frame_alignment_energy.h>
#include <CGAL/Shear_seamless_parameterization/Energies/MIPS_energy.h>
#include <CGAL/Shear_seamless_parameterization/Energies/Scaled_jacobian_energy.h>
#include <CGAL/Shear_seamless_parameterization/Energies/Shear_energy.h>
#include <CGAL/Shear_seamless_parameterization/Energies/Smoothness_energy.h>
#include <CGAL/Shear_seamless_parameterization/Energies/Symmetric_Dirichlet_energy.h>
#include <CGAL/Shear_seamless_parameterization/Energies/Weighted_sum.h>
#include <CGAL/Shear_seamless_parameterization/Triangle_jacobian.h>
#include <CGAL/Shear_seamless_parameterization/distortion.h>
#include <CGAL/Shear_seamless_parameterization/IO/read_triangle_mesh.h>
#include <CGAL/Shear_seamless_parameterization/parameterize.h>

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include "generated_meshes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <random>

namespace SSP = CGAL::Shear_seamless_parameterization;
using Eigen::Matrix2d;
using Eigen::Matrix4d;
using Eigen::Vector4d;
typedef Eigen::Matrix<double, 6, 1> Vector6d;
typedef Eigen::Matrix<double, 6, 6> Matrix6d;
typedef Eigen::Matrix<double, 8, 1> Vector8d;
typedef Eigen::Matrix<double, 8, 8> Matrix8d;

namespace {

const double kPi = 3.14159265358979323846;

Matrix2d rotation(double radians)
{
  Matrix2d R;
  R << std::cos(radians), -std::sin(radians), std::sin(radians), std::cos(radians);
  return R;
}

Matrix2d diag(double a, double b)
{
  Matrix2d D = Matrix2d::Zero();
  D(0, 0) = a;
  D(1, 1) = b;
  return D;
}

// Random well-conditioned Jacobian: R(a) diag(s1, s2) R(b), singular values in [0.5, 2].
Matrix2d random_jacobian(std::mt19937& rng)
{
  std::uniform_real_distribution<double> angle(-kPi, kPi), scale(0.5, 2.0);
  return rotation(angle(rng)) * diag(scale(rng), scale(rng)) * rotation(angle(rng));
}

double relative_error(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b)
{
  return (a - b).norm() / (std::max)(1.0, b.norm());
}

// Central finite differences of value (for the gradient) and of the analytic gradient (for
// the Hessian), on the vector of variables x; `eval(x, g, H)` returns the value.
template <int N, class Eval>
void finite_differences(const Eval& eval, const Eigen::Matrix<double, N, 1>& x,
                        Eigen::Matrix<double, N, 1>& g_fd, Eigen::Matrix<double, N, N>& H_fd)
{
  const double h = 1e-5;
  for(int i = 0; i < N; ++i)
  {
    Eigen::Matrix<double, N, 1> xp = x, xm = x, gp, gm;
    xp[i] += h;
    xm[i] -= h;
    const double fp = eval(xp, &gp, nullptr), fm = eval(xm, &gm, nullptr);
    g_fd[i] = (fp - fm) / (2 * h);
    H_fd.col(i) = (gp - gm) / (2 * h);
  }
}

template <class Energy>
struct Face_energy_test : public ::testing::Test {};

typedef ::testing::Types<SSP::Symmetric_Dirichlet_energy, SSP::MIPS_energy, SSP::Shear_energy,
                         SSP::Frame_alignment_energy, SSP::Scaled_jacobian_energy>
    Face_energies;
TYPED_TEST_SUITE(Face_energy_test, Face_energies);

SSP::Face_data random_frame(std::mt19937& rng)
{
  SSP::Face_data d;
  std::uniform_real_distribution<double> angle(-kPi, kPi), scale(0.7, 1.5);
  const double s = scale(rng);
  d.frame = s * rotation(angle(rng));
  return d;
}

} // namespace

TYPED_TEST(Face_energy_test, derivatives_match_finite_differences)
{
  std::mt19937 rng(7);
  const TypeParam energy;
  for(int trial = 0; trial < 200; ++trial)
  {
    const Matrix2d J = random_jacobian(rng);
    const SSP::Face_data data = random_frame(rng);
    auto eval = [&](const Vector4d& v, Vector4d* g, Matrix4d* H) {
      return energy.evaluate(SSP::internal::unvec(v), data, g, H);
    };
    Vector4d g, g_fd;
    Matrix4d H, H_fd;
    const double e = eval(SSP::internal::vec(J), &g, &H);
    ASSERT_TRUE(std::isfinite(e));
    finite_differences<4>(eval, SSP::internal::vec(J), g_fd, H_fd);
    EXPECT_LE(relative_error(g, g_fd), 1e-6) << "trial " << trial << "\n" << J;
    EXPECT_LE(relative_error(H, H_fd), 1e-6) << "trial " << trial << "\n" << J;
    EXPECT_LE((H - H.transpose()).norm(), 1e-12 * (1 + H.norm()));
  }
}

TYPED_TEST(Face_energy_test, projected_hessian_is_psd_and_exact_where_psd)
{
  std::mt19937 rng(11);
  const TypeParam energy;
  for(int trial = 0; trial < 200; ++trial)
  {
    const Matrix2d J = random_jacobian(rng);
    const SSP::Face_data data = random_frame(rng);
    const Matrix4d H = energy.hessian(J, data);
    const Matrix4d P = energy.clamped_hessian(J, data);
    const double min_exact = Eigen::SelfAdjointEigenSolver<Matrix4d>(H).eigenvalues().minCoeff();
    const double min_projected = Eigen::SelfAdjointEigenSolver<Matrix4d>(P).eigenvalues().minCoeff();
    EXPECT_GE(min_projected, -1e-10 * (1 + H.norm()));
    if(min_exact >= 0.)
    {
      EXPECT_EQ((P - H).norm(), 0.);
    }
    else
    {
      // the projection changes only the negative part: P - H is PSD
      EXPECT_GE(Eigen::SelfAdjointEigenSolver<Matrix4d>(P - H).eigenvalues().minCoeff(),
                -1e-10 * (1 + H.norm()));
    }
  }
}

TYPED_TEST(Face_energy_test, never_nan_on_degenerate_or_inverted_jacobians)
{
  const TypeParam energy;
  const Matrix2d cases[] = {Matrix2d::Zero(), diag(1, 0), diag(1, -1), diag(-2, 3),
                            (Matrix2d() << 1, 2, 2, 4).finished()};
  for(const Matrix2d& J : cases)
  {
    Vector4d g;
    Matrix4d H;
    const double e = energy.evaluate(J, SSP::Face_data(), &g, &H);
    EXPECT_FALSE(std::isnan(e)) << J;
    EXPECT_TRUE(g.allFinite()) << J;
    EXPECT_TRUE(H.allFinite()) << J;
  }
}

TEST(Energies, barrier_energies_are_infinite_for_non_positive_determinant)
{
  const Matrix2d flat = (Matrix2d() << 1, 2, 2, 4).finished();  // det 0, rows non-zero
  for(const Matrix2d& J : {flat, Matrix2d(diag(1, -1)), Matrix2d(diag(-2, 3)), Matrix2d(Matrix2d::Zero())})
  {
    EXPECT_EQ(SSP::Symmetric_Dirichlet_energy().value(J), HUGE_VAL);
    EXPECT_EQ(SSP::MIPS_energy().value(J), HUGE_VAL);
    EXPECT_EQ(SSP::Frame_alignment_energy().value(J), HUGE_VAL);
    SSP::Jacobian_pair p;
    p.J1 = Matrix2d::Identity();
    p.J2 = J;
    EXPECT_EQ(SSP::Smoothness_energy().value(p), HUGE_VAL);
    std::swap(p.J1, p.J2);
    EXPECT_EQ(SSP::Smoothness_energy().value(p), HUGE_VAL);
  }
  // shear does not divide by det J: the parallel-rows Jacobian is maximal shear (cos^2 = 1)
  EXPECT_NEAR(SSP::Shear_energy().value(flat), 1.0, 1e-15);
  EXPECT_EQ(SSP::Shear_energy().value(Matrix2d::Zero()), HUGE_VAL);
}

TEST(Energies, known_minima)
{
  const Matrix2d R = rotation(0.3);
  EXPECT_NEAR(SSP::Symmetric_Dirichlet_energy().value(R), 4.0, 1e-14);
  EXPECT_NEAR(SSP::MIPS_energy().value(2.5 * R), 2.0, 1e-14);
  EXPECT_NEAR(SSP::Shear_energy().value(diag(1, 3) * R), 0.0, 1e-15);
  SSP::Face_data d;
  d.frame = 1.3 * R;
  EXPECT_NEAR(SSP::Frame_alignment_energy().value(1.3 * R, d), 0.0, 1e-14);
  EXPECT_NEAR(SSP::Scaled_jacobian_energy().value(diag(2, 5) * R), 0.0, 1e-15);
  // symmetric Dirichlet of diag(s1, s2) is s1^2 + 1/s1^2 + s2^2 + 1/s2^2 (eq. 3)
  EXPECT_NEAR(SSP::Symmetric_Dirichlet_energy().value(diag(2, 0.5)), 4 + 0.25 + 0.25 + 4, 1e-13);
  EXPECT_NEAR(SSP::MIPS_energy().value(diag(3, 1)), 3 + 1. / 3, 1e-14);
}

TEST(Energies, shear_equals_one_minus_squared_scaled_jacobian)
{
  std::mt19937 rng(3);
  for(int trial = 0; trial < 100; ++trial)
  {
    const Matrix2d J = random_jacobian(rng);
    // scaled Jacobian of the pulled-back UV axes (eq. 9), from J^-1 directly
    const Matrix2d Ji = J.inverse();
    const double s = Ji.determinant() / (Ji.col(0).norm() * Ji.col(1).norm());
    EXPECT_NEAR(SSP::Shear_energy().value(J), 1 - s * s, 1e-12);
    EXPECT_NEAR(SSP::Scaled_jacobian_energy().value(J), (1 - s) * (1 - s), 1e-12);
    // and E_shear is cos^2 of the angle between the columns of J^-1 (eq. 7, 8)
    const double c = Ji.col(0).dot(Ji.col(1)) / (Ji.col(0).norm() * Ji.col(1).norm());
    EXPECT_NEAR(SSP::Shear_energy().value(J), c * c, 1e-12);
    // theta from the same angle
    EXPECT_NEAR(SSP::shear_distortion(J), std::abs(90 - std::acos(c) * 180 / kPi), 1e-9);
  }
}

TEST(Energies, invariances)
{
  std::mt19937 rng(5);
  for(int trial = 0; trial < 50; ++trial)
  {
    Matrix2d J = random_jacobian(rng);
    if(SSP::Shear_energy().value(J) < 1e-3) J = rotation(0.4) * diag(1, 2);  // want visible shear
    const double s = 3.7;
    const Matrix2d R = rotation(0.9);
    EXPECT_NEAR(SSP::Shear_energy().value(s * J), SSP::Shear_energy().value(J), 1e-12);
    EXPECT_NEAR(SSP::MIPS_energy().value(s * J), SSP::MIPS_energy().value(J), 1e-12);
    EXPECT_NEAR(SSP::Scaled_jacobian_energy().value(s * J), SSP::Scaled_jacobian_energy().value(J), 1e-12);
    EXPECT_GT(std::abs(SSP::Symmetric_Dirichlet_energy().value(s * J) -
                       SSP::Symmetric_Dirichlet_energy().value(J)), 1e-3);
    // rotation on the right (of the surface basis) does not change the shear...
    EXPECT_NEAR(SSP::Shear_energy().value(J * R), SSP::Shear_energy().value(J), 1e-12);
    // ...while iso and MIPS are invariant to both sides
    EXPECT_NEAR(SSP::Symmetric_Dirichlet_energy().value(R * J * R.transpose()),
                SSP::Symmetric_Dirichlet_energy().value(J), 1e-11);
    EXPECT_NEAR(SSP::MIPS_energy().value(R * J), SSP::MIPS_energy().value(J), 1e-12);
  }
  // ...but a rotation on the left (of the UV plane) does: diag(1,2) has none, R(45) diag(1,2) a lot
  EXPECT_NEAR(SSP::Shear_energy().value(diag(1, 2)), 0, 1e-15);
  EXPECT_GT(SSP::Shear_energy().value(rotation(kPi / 4) * diag(1, 2)), 0.3);

  // smoothness: scale invariant, zero when the transported Jacobians agree
  SSP::Hinge_data h;
  h.R_kappa = rotation(0.7);
  h.R_m = SSP::quarter_turn_rotation(3);
  SSP::Jacobian_pair p;
  p.J2 = random_jacobian(rng);
  p.J1 = h.R_m.transpose() * p.J2 * h.R_kappa.transpose();
  EXPECT_NEAR(SSP::Smoothness_energy().value(p, h), 0, 1e-14);
  p.J1 = random_jacobian(rng);
  SSP::Jacobian_pair q = p;
  q.J1 *= 2.5;
  q.J2 *= 2.5;
  EXPECT_GT(SSP::Smoothness_energy().value(p, h), 1e-3);
  EXPECT_NEAR(SSP::Smoothness_energy().value(q, h), SSP::Smoothness_energy().value(p, h), 1e-12);
}

TEST(Energies, quarter_turn_rotations_are_exact)
{
  EXPECT_EQ(SSP::quarter_turn_rotation(0), Matrix2d::Identity());
  EXPECT_EQ(SSP::quarter_turn_rotation(1), (Matrix2d() << 0, -1, 1, 0).finished());
  EXPECT_EQ(SSP::quarter_turn_rotation(2), Matrix2d(-Matrix2d::Identity()));
  EXPECT_EQ(SSP::quarter_turn_rotation(-1), SSP::quarter_turn_rotation(3));
  EXPECT_EQ(SSP::quarter_turn_rotation(5), SSP::quarter_turn_rotation(1));
}

TEST(Smoothness_energy, derivatives_match_finite_differences_and_projection_is_psd)
{
  std::mt19937 rng(13);
  const SSP::Smoothness_energy energy;
  std::uniform_int_distribution<int> turns(0, 3);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  for(int trial = 0; trial < 200; ++trial)
  {
    SSP::Hinge_data h;
    h.R_kappa = rotation(angle(rng));
    h.R_m = SSP::quarter_turn_rotation(turns(rng));
    SSP::Jacobian_pair p;
    p.J1 = random_jacobian(rng);
    p.J2 = random_jacobian(rng);
    auto eval = [&](const Vector8d& v, Vector8d* g, Matrix8d* H) {
      SSP::Jacobian_pair x;
      x.J1 = SSP::internal::unvec(v.head<4>());
      x.J2 = SSP::internal::unvec(v.tail<4>());
      return energy.evaluate(x, h, g, H);
    };
    Vector8d x, g, g_fd;
    x << SSP::internal::vec(p.J1), SSP::internal::vec(p.J2);
    Matrix8d H, H_fd;
    eval(x, &g, &H);
    finite_differences<8>(eval, x, g_fd, H_fd);
    EXPECT_LE(relative_error(g, g_fd), 1e-6);
    EXPECT_LE(relative_error(H, H_fd), 1e-6);
    const Matrix8d P = energy.clamped_hessian(p, h);
    EXPECT_GE(Eigen::SelfAdjointEigenSolver<Matrix8d>(P).eigenvalues().minCoeff(), -1e-10 * (1 + H.norm()));
    if(Eigen::SelfAdjointEigenSolver<Matrix8d>(H).eigenvalues().minCoeff() >= 0) { EXPECT_EQ((P - H).norm(), 0.); }
  }
}

TEST(Weighted_sum, combines_values_gradients_and_hessians)
{
  std::mt19937 rng(17);
  typedef SSP::Weighted_sum<SSP::Shear_energy, SSP::Symmetric_Dirichlet_energy, SSP::Smoothness_energy> Sum;
  static_assert(Sum::has_face_terms && Sum::has_hinge_terms, "both kinds");
  const Sum sum({10., 1., 0.5});
  for(int trial = 0; trial < 20; ++trial)
  {
    const Matrix2d J = random_jacobian(rng);
    Vector4d g;
    Matrix4d H;
    const double e = sum.evaluate_face(J, SSP::Face_data(), &g, &H);
    EXPECT_NEAR(e, 10 * SSP::Shear_energy().value(J) + SSP::Symmetric_Dirichlet_energy().value(J), 1e-12);
    EXPECT_LE(relative_error(g, 10 * SSP::Shear_energy().gradient(J) + SSP::Symmetric_Dirichlet_energy().gradient(J)), 1e-14);
    EXPECT_LE(relative_error(H, 10 * SSP::Shear_energy().hessian(J) + SSP::Symmetric_Dirichlet_energy().hessian(J)), 1e-14);
    const Matrix4d P = sum.projected_face_hessian(J, SSP::Face_data());
    EXPECT_GE(Eigen::SelfAdjointEigenSolver<Matrix4d>(P).eigenvalues().minCoeff(), -1e-10 * (1 + H.norm()));
    SSP::Jacobian_pair p;
    p.J1 = J;
    p.J2 = random_jacobian(rng);
    EXPECT_NEAR(sum.evaluate_hinge(p, SSP::Hinge_data(), nullptr, nullptr),
                0.5 * SSP::Smoothness_energy().value(p), 1e-12);
  }
  EXPECT_EQ(sum.evaluate_face(diag(1, -1), SSP::Face_data(), nullptr, nullptr), HUGE_VAL);
  // a zero weight switches the term off (no infinity from it)
  Sum shear_only({1., 0., 0.});
  EXPECT_NEAR(shear_only.evaluate_face(diag(1, -1), SSP::Face_data(), nullptr, nullptr), 0., 1e-15);
}

// ---------------------------------------------------------------------------------------------
// Chain rule J = Q P^-1 (Appendix A) and the paper's closed forms in X-space (Appendices B, D).

namespace {

Eigen::MatrixXd kron(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B)
{
  Eigen::MatrixXd K(A.rows() * B.rows(), A.cols() * B.cols());
  for(int i = 0; i < A.rows(); ++i)
    for(int j = 0; j < A.cols(); ++j)
      K.block(i * B.rows(), j * B.cols(), B.rows(), B.cols()) = A(i, j) * B;
  return K;
}

// commutation matrix: K_mn vec(A) = vec(A^T) for A of size m x n
Eigen::MatrixXd commutation(int m, int n)
{
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(m * n, m * n);
  for(int i = 0; i < m; ++i)
    for(int j = 0; j < n; ++j)
      K(i * n + j, j * m + i) = 1.;  // vec(A)[j*m+i] = A(i,j) = vec(A^T)[i*n+j]
  return K;
}

Eigen::MatrixXd vec_col(const Eigen::MatrixXd& A)
{
  return Eigen::Map<const Eigen::VectorXd>(A.data(), A.size());
}

struct Triangle_case
{
  SSP::Triangle_jacobian tj;
  Eigen::Matrix<double, 3, 2> X;  // corner UVs as rows
};

Triangle_case random_triangle(std::mt19937& rng)
{
  std::uniform_real_distribution<double> c(-1, 1);
  for(;;)
  {
    Eigen::Vector3d p[3];
    for(auto& q : p) q = Eigen::Vector3d(c(rng), c(rng), c(rng));
    SSP::Triangle_jacobian tj(p[0], p[1], p[2]);
    if(tj.is_degenerate() || tj.area() < 0.1) continue;
    // UVs: an orientation-preserving, well-conditioned image of the local triangle
    const Matrix2d A = random_jacobian(rng);
    Eigen::Matrix<double, 3, 2> X;
    X.row(0) = Eigen::RowVector2d(c(rng), c(rng));
    X.row(1) = X.row(0) + (A * tj.P().col(0)).transpose();
    X.row(2) = X.row(0) + (A * tj.P().col(1)).transpose();
    return {tj, X};
  }
}

Vector6d interleave(const Eigen::Matrix<double, 3, 2>& X)
{
  Vector6d x;
  x << X(0, 0), X(0, 1), X(1, 0), X(1, 1), X(2, 0), X(2, 1);
  return x;
}

Eigen::Matrix<double, 3, 2> deinterleave(const Vector6d& x)
{
  Eigen::Matrix<double, 3, 2> X;
  X << x[0], x[1], x[2], x[3], x[4], x[5];
  return X;
}

} // namespace

TEST(Triangle_jacobian, identity_layout_and_finite_differences_in_uv)
{
  std::mt19937 rng(19);
  for(int trial = 0; trial < 50; ++trial)
  {
    Triangle_case t = random_triangle(rng);
    // the local layout itself has J = I
    Eigen::Matrix<double, 3, 2> L;
    L << 0, 0, t.tj.P()(0, 0), t.tj.P()(1, 0), t.tj.P()(0, 1), t.tj.P()(1, 1);
    EXPECT_LE((t.tj.jacobian(L) - Matrix2d::Identity()).norm(), 1e-12);
    // translation invariance
    Eigen::Matrix<double, 3, 2> T = t.X;
    T.rowwise() += Eigen::RowVector2d(3, -2);
    EXPECT_LE((t.tj.jacobian(T) - t.tj.jacobian(t.X)).norm(), 1e-12);
    // chain rule through DJ for the combined energy, against FD in the 6 UV unknowns
    const SSP::Weighted_sum<SSP::Shear_energy, SSP::Symmetric_Dirichlet_energy> E({10., 1.});
    auto eval = [&](const Vector6d& x, Vector6d* g, Matrix6d* H) {
      Vector4d gJ;
      Matrix4d HJ;
      const double e = E.evaluate_face(t.tj.jacobian(deinterleave(x)), SSP::Face_data(), &gJ, &HJ);
      if(g) *g = t.tj.pull_back_gradient(gJ);
      if(H) *H = t.tj.pull_back_hessian(HJ);
      return e;
    };
    Vector6d g, g_fd;
    Matrix6d H, H_fd;
    const Vector6d x = interleave(t.X);
    eval(x, &g, &H);
    finite_differences<6>(eval, x, g_fd, H_fd);
    EXPECT_LE(relative_error(g, g_fd), 1e-6);
    EXPECT_LE(relative_error(H, H_fd), 1e-6);
  }
}

TEST(Triangle_jacobian, is_scale_safe)
{
  // the degeneracy test and the chain rule neither overflow nor underflow at 1e-150 .. 1e150
  // (squared edge lengths would), and scaling by a power of two gives exactly scaled results
  const Eigen::Vector3d p0(0.3, -0.2, 0.1), p1(1.1, 0.4, -0.3), p2(-0.2, 0.9, 0.5);
  const SSP::Triangle_jacobian ref(p0, p1, p2);
  ASSERT_FALSE(ref.is_degenerate());
  for(double s : {1e-150, 1e-100, 1e-6, 1e6, 1e100, 1e150})
  {
    const SSP::Triangle_jacobian t(Eigen::Vector3d(s * p0), Eigen::Vector3d(s * p1), Eigen::Vector3d(s * p2));
    EXPECT_FALSE(t.is_degenerate()) << s;
    EXPECT_NEAR(t.area() / (s * s), ref.area(), 1e-13 * ref.area()) << s;
    EXPECT_LE((t.G() * s - ref.G()).norm(), 1e-13 * ref.G().norm()) << s;
    EXPECT_LE((t.P() / s - ref.P()).norm(), 1e-13 * ref.P().norm()) << s;
    // from the matrix P as well
    const SSP::Triangle_jacobian q(Eigen::Matrix2d(ref.P() * s));
    EXPECT_FALSE(q.is_degenerate()) << s;
    EXPECT_LE((q.G() * s - ref.G()).norm(), 1e-13 * ref.G().norm()) << s;
    // a sliver (area 1e-14 of its squared longest edge) stays degenerate at every scale
    const SSP::Triangle_jacobian sliver(Eigen::Vector3d(0., 0., 0.), Eigen::Vector3d(s, 0., 0.),
                                        Eigen::Vector3d(0.5 * s, 1e-14 * s, 0.));
    EXPECT_TRUE(sliver.is_degenerate()) << s;
  }
  for(int e : {-500, -1, 1, 500})
  {
    const double s = std::ldexp(1., e);
    const SSP::Triangle_jacobian t(Eigen::Vector3d(s * p0), Eigen::Vector3d(s * p1), Eigen::Vector3d(s * p2));
    EXPECT_EQ(t.area(), ref.area() * s * s) << e;
    EXPECT_TRUE((t.G() * s).cwiseEqual(ref.G()).all()) << e;
    EXPECT_TRUE((t.P() / s).cwiseEqual(ref.P()).all()) << e;
  }
}

TEST(Paper_closed_forms, appendix_A_DJ_equals_G_kron_I2_times_K32)
{
  std::mt19937 rng(23);
  Triangle_case t = random_triangle(rng);
  // paper: DJ(X) = (G kron I2) K32, with respect to vec(X) (column stack of the 3x2 X)
  const Eigen::MatrixXd DJ_paper = kron(t.tj.G(), Eigen::Matrix2d::Identity()) * commutation(3, 2);
  // ours is with respect to the interleaved x = vec(X^T) = K32 vec(X)
  const Eigen::MatrixXd DJ_ours = t.tj.DJ() * commutation(3, 2);
  EXPECT_LE((DJ_paper - DJ_ours).norm(), 1e-14);
  // and it gives vec(J)
  EXPECT_LE((DJ_paper * vec_col(t.X) - vec_col(t.tj.jacobian(t.X))).norm(), 1e-12);
}

TEST(Paper_closed_forms, appendix_B_shear_gradient_and_hessian)
{
  std::mt19937 rng(29);
  const Eigen::Matrix2d I2 = Eigen::Matrix2d::Identity();
  const Eigen::MatrixXd I4 = Eigen::MatrixXd::Identity(4, 4), I6 = Eigen::MatrixXd::Identity(6, 6);
  // N2 = (I4 + K22) / 2: symmetric idempotent
  const Eigen::MatrixXd N2 = 0.5 * (I4 + commutation(2, 2));
  auto E = [](int i, int j) { Eigen::MatrixXd e = Eigen::MatrixXd::Zero(2, 2); e(j, i) = 1.; return e; };  // E_ij = e_j e_i'
  for(int trial = 0; trial < 30; ++trial)
  {
    Triangle_case t = random_triangle(rng);
    const Matrix2d J = t.tj.jacobian(t.X);
    const Eigen::MatrixXd DJ = kron(t.tj.G(), I2) * commutation(3, 2);          // 4x6
    const Eigen::MatrixXd DMJ = 2. * N2 * kron(J, I2);                           // 4x4
    const Eigen::MatrixXd DMX = DMJ * DJ;                                        // 4x6
    Eigen::MatrixXd DmM(3, 4);                                                   // 3x4
    DmM.row(0) = vec_col(E(0, 0)).transpose();
    DmM.row(1) = vec_col(E(0, 1)).transpose();
    DmM.row(2) = vec_col(E(1, 1)).transpose();
    const Eigen::MatrixXd DmX = DmM * DMX;                                       // 3x6
    const Matrix2d M = J * J.transpose();
    const double m11 = M(0, 0), m12 = M(0, 1), m22 = M(1, 1);
    Eigen::Vector3d dphi;
    Eigen::Matrix3d hphi;
    SSP::Shear_energy::phi_derivatives(m11, m12, m22, dphi, hphi);
    // the paper's D phi(m) and H phi(m), as printed
    Eigen::RowVector3d dphi_paper(-m12 * m12 / (m11 * m11 * m22), 2 * m12 / (m11 * m22),
                                  -m12 * m12 / (m11 * m22 * m22));
    Eigen::Matrix3d hphi_paper;
    hphi_paper << 2 * m12 * m12 / (m11 * m11 * m11 * m22), -2 * m12 / (m11 * m11 * m22), m12 * m12 / (m11 * m11 * m22 * m22),
                  -2 * m12 / (m11 * m11 * m22), 2 / (m11 * m22), -2 * m12 / (m11 * m22 * m22),
                  m12 * m12 / (m11 * m11 * m22 * m22), -2 * m12 / (m11 * m22 * m22), 2 * m12 * m12 / (m11 * m22 * m22 * m22);
    EXPECT_LE((dphi.transpose() - dphi_paper).norm(), 1e-12 * (1 + dphi.norm()));
    EXPECT_LE((hphi - hphi_paper).norm(), 1e-12 * (1 + hphi.norm()));
    // B.1: D phi(X) = D phi(m) Dm(X)
    const Eigen::RowVectorXd grad_paper = dphi_paper * DmX;
    // B.2: H phi(X) = Dm(X)' H phi(m) Dm(X) + (D phi(m) kron I6) Hm(X)
    //      Hm(X) = (Dm(M) kron I6) HM(X), HM(X) = (I4 kron DJ)' HM(J) DJ,
    //      HM(J) = sym [I2 kron 2E_11; I2 kron 2E_21; I2 kron 2E_12; I2 kron 2E_22]
    Eigen::MatrixXd HMJ(16, 4);
    const int order[4][2] = {{0, 0}, {1, 0}, {0, 1}, {1, 1}};  // c_11, c_21, c_12, c_22
    for(int b = 0; b < 4; ++b)
    {
      const Eigen::MatrixXd B = kron(I2, 2. * E(order[b][0], order[b][1]));
      HMJ.block(4 * b, 0, 4, 4) = 0.5 * (B + B.transpose());
    }
    const Eigen::MatrixXd HMX = kron(I4, DJ).transpose() * HMJ * DJ;             // 24x6
    const Eigen::MatrixXd HmX = kron(DmM, I6) * HMX;                             // 18x6
    const Eigen::MatrixXd hess_paper = DmX.transpose() * hphi_paper * DmX + kron(dphi_paper, I6) * HmX;
    // ours, in the paper's ordering of X
    Vector4d gJ;
    Matrix4d HJ;
    SSP::Shear_energy().evaluate(J, SSP::Face_data(), &gJ, &HJ);
    const Eigen::MatrixXd K = commutation(3, 2);
    const Eigen::VectorXd grad_ours = K.transpose() * t.tj.pull_back_gradient(gJ);
    const Eigen::MatrixXd hess_ours = K.transpose() * t.tj.pull_back_hessian(HJ) * K;
    EXPECT_LE(relative_error(grad_ours, grad_paper.transpose()), 1e-10);
    EXPECT_LE(relative_error(hess_ours, hess_paper), 1e-10);
  }
}

TEST(Paper_closed_forms, appendix_D_frame_gradient)
{
  std::mt19937 rng(31);
  const Eigen::Matrix2d I2 = Eigen::Matrix2d::Identity();
  for(int trial = 0; trial < 30; ++trial)
  {
    Triangle_case t = random_triangle(rng);
    const SSP::Face_data data = random_frame(rng);
    const Matrix2d J = t.tj.jacobian(t.X), Ji = J.inverse(), A = data.frame;
    const Eigen::MatrixXd DJ = kron(t.tj.G(), I2) * commutation(3, 2);
    // D.1: D J^-1(X) = -(J^-T kron J^-1) DJ(X); D xi(X) = vec(J - A)' DJ + vec(J^-1 - A^-1)' DJ^-1
    const Eigen::MatrixXd DJi = -kron(Ji.transpose(), Ji) * DJ;
    const Eigen::RowVectorXd grad_paper = vec_col(J - A).transpose() * DJ + vec_col(Ji - A.inverse()).transpose() * DJi;
    Vector4d gJ;
    SSP::Frame_alignment_energy().evaluate(J, data, &gJ, nullptr);
    const Eigen::VectorXd grad_ours = commutation(3, 2).transpose() * t.tj.pull_back_gradient(gJ);
    EXPECT_LE(relative_error(grad_ours, grad_paper.transpose()), 1e-10);
    EXPECT_NEAR(SSP::Frame_alignment_energy().value(J, data), SSP::frame_distortion(J, A), 1e-12);
  }
}

// ---------------------------------------------------------------------------------------------
// Distortion measures: the paper's known values (Sec. 4.2, Figures 2 and 3).

TEST(Distortion, figure_2_shear_of_rectangle_and_parallelogram)
{
  EXPECT_NEAR(SSP::shear_distortion(diag(1, 2)), 0.0, 1e-12);
  const double expected = 90 - 2 * std::atan(1. / 2.) * 180 / kPi;  // 90 - 2 arccot 2
  EXPECT_NEAR(expected, 36.8699, 1e-4);
  EXPECT_NEAR(SSP::shear_distortion(rotation(kPi / 4) * diag(1, 2)), expected, 1e-10);
  EXPECT_NEAR(SSP::shear_distortion(rotation(kPi / 4) * diag(1, 2) * rotation(kPi / 4)), expected, 1e-10);
  for(double a : {0.1, 0.7, 1.3, kPi / 4, 2.9})
    EXPECT_NEAR(SSP::shear_distortion(diag(1, 2) * rotation(a)), 0.0, 1e-10) << a;
  // all three maps of Figure 2 have the same isometric and conformal distortion
  for(const Matrix2d& J : {Matrix2d(diag(1, 2)), Matrix2d(rotation(kPi / 4) * diag(1, 2) * rotation(kPi / 4)),
                           Matrix2d(rotation(kPi / 4) * diag(1, 2))})
  {
    EXPECT_NEAR(SSP::isometric_distortion(J), 2.0, 1e-12);
    EXPECT_NEAR(SSP::little_dilatation(J), 1. / 3., 1e-12);
  }
}

TEST(Distortion, figure_3_columns)
{
  struct Column { double K, k, theta; };
  for(const Column c : {Column{1.0, 0.0, 0.0}, Column{1.09, 0.04, 5.0}, Column{1.19, 0.09, 10.0}})
  {
    // J with singular values (K, 1): tau = K; U = R(45 deg) gives the maximal shear
    const Matrix2d J0 = diag(c.K, 1) * rotation(0.3);
    const Matrix2d J45 = rotation(kPi / 4) * diag(c.K, 1) * rotation(0.3);
    const double theta_max = 90 - 2 * std::atan(1. / c.K) * 180 / kPi;
    EXPECT_NEAR(SSP::isometric_distortion(J0), c.K, 1e-12);
    EXPECT_NEAR(SSP::isometric_distortion(J45), c.K, 1e-12);
    EXPECT_NEAR(SSP::little_dilatation(J45), (c.K - 1) / (c.K + 1), 1e-12);
    EXPECT_NEAR(SSP::little_dilatation(J45), c.k, 0.005);  // the figure's rounding
    EXPECT_NEAR(SSP::shear_distortion(J0), 0.0, 1e-10);
    EXPECT_NEAR(SSP::shear_distortion(J45), theta_max, 1e-9);
    EXPECT_NEAR(SSP::shear_distortion(J45), c.theta, 0.1);
    // no rotation U gives more shear than theta_max
    for(double u = 0; u < kPi; u += 0.05)
      EXPECT_LE(SSP::shear_distortion(rotation(u) * diag(c.K, 1)), theta_max + 1e-9);
  }
  // maximal conformal distortion for a given tau: K = tau^2
  EXPECT_NEAR(SSP::isometric_distortion(diag(1.5, 1 / 1.5)), 1.5, 1e-12);
}

TEST(Distortion, degenerate_and_inverted)
{
  const Matrix2d flat = (Matrix2d() << 1, 2, 2, 4).finished();
  EXPECT_EQ(SSP::isometric_distortion(flat), HUGE_VAL);
  EXPECT_EQ(SSP::isometric_distortion(diag(1, -1)), HUGE_VAL);
  EXPECT_NEAR(SSP::little_dilatation(flat), 1.0, 1e-12);
  EXPECT_GT(SSP::little_dilatation(diag(2, -1)), 1.0);
  EXPECT_EQ(SSP::little_dilatation(diag(1, -1)), HUGE_VAL);
  EXPECT_EQ(SSP::frame_distortion(diag(1, -1), Matrix2d::Identity()), HUGE_VAL);
  EXPECT_NEAR(SSP::shear_distortion(flat), 90.0, 1e-9);       // parallel rows: collapsed angle
  EXPECT_NEAR(SSP::shear_distortion(diag(1, -2)), 0.0, 1e-12); // a reflection keeps right angles
  EXPECT_EQ(SSP::shear_distortion(Matrix2d::Zero()), 90.0);
  const auto s = SSP::signed_singular_values(diag(3, -2));
  EXPECT_NEAR(s.first, 3, 1e-14);
  EXPECT_NEAR(s.second, -2, 1e-14);
}

TEST(Distortion, area_weighted_summary)
{
  const std::vector<Matrix2d> J = {Matrix2d::Identity(), rotation(kPi / 4) * diag(1, 2), diag(1, -1)};
  const std::vector<double> areas = {3., 1., 0.};
  const SSP::Distortion_report r = SSP::measure_distortion(J, {3., 1., 1e-300});
  EXPECT_EQ(r.flipped_faces, 1u);
  EXPECT_EQ(r.tau_stats.infinite_faces, 1u);
  EXPECT_EQ(r.tau_stats.mean, HUGE_VAL);
  const auto theta = SSP::summarize({0., 36.8699}, {3., 1.}, 0., 45., 45);
  EXPECT_NEAR(theta.mean, 36.8699 / 4, 1e-12);
  EXPECT_NEAR(theta.max, 36.8699, 1e-12);
  EXPECT_NEAR(theta.histogram[0], 0.75, 1e-15);
  EXPECT_NEAR(theta.histogram[36], 0.25, 1e-15);
  double total = 0;
  for(double h : r.theta_stats.histogram) total += h;
  EXPECT_NEAR(total, 1.0, 1e-12);
}

// The element Hessian filters of Newton_options::projection on a known indefinite matrix.
TEST(Hessian_projection, filters_of_a_known_indefinite_matrix)
{
  namespace I = SSP::internal;
  // an orthonormal basis from a QR decomposition of a fixed matrix
  Eigen::Matrix4d A;
  A << 1., 2., 0., -1., 0.5, -1., 3., 2., 2., 0., 1., 1., -1., 1., 0.5, 3.;
  const Eigen::Matrix4d U = Eigen::HouseholderQR<Eigen::Matrix4d>(A).householderQ();
  const Eigen::Vector4d lambda(3., -2., 1., -0.5);
  const Eigen::Matrix4d H = U * lambda.asDiagonal() * U.transpose();
  const Eigen::Matrix4d clamped = U * Eigen::Vector4d(3., 0., 1., 0.).asDiagonal() * U.transpose();
  const Eigen::Matrix4d absolute = U * Eigen::Vector4d(3., 2., 1., 0.5).asDiagonal() * U.transpose();
  EXPECT_LT((I::project_to_psd<4>(H) - clamped).norm(), 1e-12);
  EXPECT_LT((I::project_to_psd<4>(H, I::Psd_filter::Clamp) - clamped).norm(), 1e-12);
  EXPECT_LT((I::project_to_psd<4>(H, I::Psd_filter::Absolute) - absolute).norm(), 1e-12);
  EXPECT_EQ(I::project_to_psd<4>(H, I::Psd_filter::None), H);
  // a PSD matrix is returned bit for bit by every filter
  const Eigen::Matrix4d P = U * Eigen::Vector4d(3., 2., 1., 0.).asDiagonal() * U.transpose() + 1e-3 * Eigen::Matrix4d::Identity();
  for(I::Psd_filter f : {I::Psd_filter::Clamp, I::Psd_filter::Absolute, I::Psd_filter::None})
    EXPECT_EQ(I::project_to_psd<4>(P, f), P);
}

// Newton_options::projection and max_step_growth change the iterates but not the minimum.
TEST(Hessian_projection, options_change_the_iterates_not_the_minimum)
{
  typedef CGAL::Surface_mesh<CGAL::Simple_cartesian<double>::Point_3> Mesh;
  Mesh m;
  ssp_test::make_torus(m, 3., 1., 48, 16);
  SSP::Parameterization_options options;
  SSP::Parameterization_report start;
  SSP::Seamless_space<Mesh> space;
  Eigen::VectorXd y0;
  std::string message;
  ASSERT_EQ(SSP::compute_seamless_start(m, options, space, y0, start, &message), SSP::OK) << message;
  const SSP::Seamless_problem<Mesh> problem(m, space);
  const auto E = SSP::internal::pipeline_energy(options.regularizer, options.shear_weight);
  auto run = [&](SSP::Hessian_projection mode, double growth) {
    SSP::Newton_options o;
    o.max_iterations = 300;
    o.gradient_tolerance = 0.;
    o.step_tolerance = 0.;
    o.energy_tolerance = 1e-12;
    o.projection = mode;
    o.max_step_growth = growth;
    SSP::Newton_optimizer<SSP::internal::Face_pipeline_energy> newton(o);
    Eigen::VectorXd y = y0;
    return newton.minimize(problem, E, y);
  };
  const SSP::Newton_report clamp = run(SSP::Hessian_projection::Clamp, 1.);
  ASSERT_EQ(clamp.code, SSP::OK);
  ASSERT_GE(clamp.history.size(), 2u);
  for(const SSP::Newton_iteration& it : clamp.history)
  {
    EXPECT_FALSE(it.absolute_projection);
    EXPECT_FALSE(it.exact_hessian);
    EXPECT_LE(it.step, 1.);
    EXPECT_GT(it.newton_decrement, 0.);
  }
  struct Variant { SSP::Hessian_projection mode; double growth; };
  for(const Variant v : {Variant{SSP::Hessian_projection::Absolute, 1.}, Variant{SSP::Hessian_projection::Adaptive, 1.},
                         Variant{SSP::Hessian_projection::Exact_when_definite, 1.}, Variant{SSP::Hessian_projection::Clamp, 16.},
                         Variant{SSP::Hessian_projection::Preconditioned_exact, 1.}})
  {
    const SSP::Newton_report r = run(v.mode, v.growth);
    ASSERT_EQ(r.code, SSP::OK);
    ASSERT_GE(r.history.size(), 2u);
    // the iterates differ from Clamp's
    bool differs = false;
    for(std::size_t k = 0; k < (std::min)(r.history.size(), clamp.history.size()); ++k)
      differs = differs || r.history[k].energy != clamp.history[k].energy;
    EXPECT_TRUE(differs || r.history.size() != clamp.history.size());
    // the same minimum
    EXPECT_NEAR(r.final_energy, clamp.final_energy, 1e-6 * clamp.final_energy);
    bool any_absolute = false, any_exact = false, any_long = false;
    for(const SSP::Newton_iteration& it : r.history)
    {
      any_absolute = any_absolute || it.absolute_projection;
      any_exact = any_exact || it.exact_hessian;
      if(it.exact_hessian && v.mode == SSP::Hessian_projection::Exact_when_definite) EXPECT_TRUE(it.exact_hessian_tried);
      if(v.mode != SSP::Hessian_projection::Exact_when_definite) EXPECT_FALSE(it.exact_hessian_tried);
      any_long = any_long || it.step > 1.;
    }
    if(v.mode == SSP::Hessian_projection::Absolute)
    {
      for(const SSP::Newton_iteration& it : r.history) EXPECT_TRUE(it.absolute_projection);
    }
    if(v.mode == SSP::Hessian_projection::Adaptive) EXPECT_TRUE(r.history.front().absolute_projection);
    if(v.mode == SSP::Hessian_projection::Exact_when_definite) EXPECT_FALSE(any_absolute);
    if(v.mode != SSP::Hessian_projection::Exact_when_definite && v.mode != SSP::Hessian_projection::Preconditioned_exact)
      EXPECT_FALSE(any_exact);
    if(v.growth == 1.) EXPECT_FALSE(any_long);
  }
}

// Scale invariance of a combination: every term of nonzero weight must be invariant.
TEST(Weighted_sum, scale_invariance_follows_the_weights)
{
  typedef SSP::Weighted_sum<SSP::Shear_energy, SSP::Symmetric_Dirichlet_energy, SSP::MIPS_energy> Sum;
  EXPECT_FALSE(Sum({10., 1., 0.}).scale_invariant());  // iso + shear: SD fixes the scale
  EXPECT_TRUE(Sum({10., 0., 1.}).scale_invariant());   // MIPS + shear
  EXPECT_TRUE(Sum({1., 0., 0.}).scale_invariant());
  EXPECT_FALSE(Sum({0., 1., 0.}).scale_invariant());
  EXPECT_TRUE(SSP::internal::is_scale_invariant_energy(SSP::Shear_energy()));
  EXPECT_FALSE(SSP::internal::is_scale_invariant_energy(SSP::Symmetric_Dirichlet_energy()));
  struct No_declaration {};  // an energy that does not say: taken as not invariant
  EXPECT_FALSE(SSP::internal::is_scale_invariant_energy(No_declaration()));
  // the property is true: E(s J) = E(J) for the invariant sum, not for the other
  const Eigen::Matrix2d J = (Eigen::Matrix2d() << 1.3, 0.4, -0.2, 0.9).finished();
  const Sum mips_shear({10., 0., 1.}), iso_shear({10., 1., 0.});
  EXPECT_NEAR(mips_shear.evaluate_face(3. * J, mips_shear.element_data(SSP::Face_context()), nullptr, nullptr),
              mips_shear.evaluate_face(J, mips_shear.element_data(SSP::Face_context()), nullptr, nullptr), 1e-12);
  EXPECT_GT(std::abs(iso_shear.evaluate_face(3. * J, iso_shear.element_data(SSP::Face_context()), nullptr, nullptr) -
                     iso_shear.evaluate_face(J, iso_shear.element_data(SSP::Face_context()), nullptr, nullptr)), 1.);
}

namespace {

typedef CGAL::Surface_mesh<CGAL::Simple_cartesian<double>::Point_3> Convergence_mesh;

// a seamless start (field, cut, space, initial layout of the pipeline) of a mesh file
struct Convergence_start
{
  Convergence_mesh m;
  SSP::Seamless_space<Convergence_mesh> space;
  Eigen::VectorXd y0;
  std::unique_ptr<SSP::Seamless_problem<Convergence_mesh>> problem;
  bool build(const std::string& file)
  {
    std::string message;
    if(SSP::read_triangle_mesh(file, m, &message) != SSP::OK) { ADD_FAILURE() << file << ": " << message; return false; }
    SSP::Parameterization_options options;
    SSP::Parameterization_report start;
    if(SSP::compute_seamless_start(m, options, space, y0, start, &message) != SSP::OK) { ADD_FAILURE() << message; return false; }
    problem = std::make_unique<SSP::Seamless_problem<Convergence_mesh>>(m, space);
    return true;
  }
  // the same on a torus of revolution (R = 3, r = 1, 48 x 16: 12 cones)
  bool build_torus()
  {
    ssp_test::make_torus(m, 3., 1., 48, 16);
    std::string message;
    SSP::Parameterization_options options;
    SSP::Parameterization_report start;
    if(SSP::compute_seamless_start(m, options, space, y0, start, &message) != SSP::OK) { ADD_FAILURE() << message; return false; }
    problem = std::make_unique<SSP::Seamless_problem<Convergence_mesh>>(m, space);
    return true;
  }
};

// stops a run once its energy is at most `target`, remembering the iteration
struct Target_visitor : SSP::Newton_visitor
{
  double target;
  int reached = -1;
  explicit Target_visitor(double t) : target(t) {}
  bool iteration_done(const SSP::Newton_iteration& it, const SSP::Newton_iteration_times&)
  {
    if(it.energy <= target && reached < 0) reached = it.iteration;
    return reached < 0;
  }
};

} // namespace

// The optimizer's property the issue asks for: from the pipeline's start, the pipeline's Newton
// options reach the minimum's energy E_min (1 + 1e-6) within a fixed number of iterations, on
// two real meshes (iso + shear and MIPS + shear). E_min is the lower of two long runs
// (projected Newton with clamped eigenvalues, 80 iterations, and the pipeline's options to a
// gradient 1e-10 of the first). Projected Newton with clamping alone needs several times more.
TEST(Newton_convergence, pipeline_options_reach_the_minimum_within_25_iterations)
{
  typedef SSP::internal::Face_pipeline_energy Energy;
  struct Case { const char* file; SSP::Regularizer regularizer; };
  for(const Case c : {Case{"elephant.off", SSP::Regularizer::Symmetric_Dirichlet}, Case{"fandisk.off", SSP::Regularizer::MIPS}})
  {
    SCOPED_TRACE(c.file);
    Convergence_start s;
    ASSERT_TRUE(s.build(std::string(SSP_DEMO_MESH_DIR) + "/" + c.file));
    const Energy E = SSP::internal::pipeline_energy(c.regularizer, 10.);
    const SSP::Newton_options pipeline = SSP::Parameterization_options().newton;
    auto run = [&](SSP::Newton_options o, auto&& visitor, Eigen::VectorXd& y) {
      SSP::Newton_optimizer<Energy> newton(o);
      y = s.y0;
      return newton.minimize(*s.problem, E, y, visitor);
    };
    auto long_run = [](SSP::Newton_options o) {
      o.max_iterations = 80;
      o.gradient_tolerance = 1e-10;
      o.energy_tolerance = 0.;
      o.step_tolerance = 0.;
      return o;
    };
    SSP::Newton_options clamp = long_run(SSP::Newton_options());
    clamp.projection = SSP::Hessian_projection::Clamp;
    clamp.max_step_growth = 1.;
    Eigen::VectorXd y;
    const SSP::Newton_report clamp_long = run(clamp, SSP::Newton_visitor(), y);
    const SSP::Newton_report exact_long = run(long_run(pipeline), SSP::Newton_visitor(), y);
    ASSERT_EQ(clamp_long.code, SSP::OK);
    ASSERT_EQ(exact_long.code, SSP::OK);
    const double e_min = (std::min)(clamp_long.final_energy, exact_long.final_energy);
    // both long runs find the same minimum
    EXPECT_NEAR(clamp_long.final_energy, exact_long.final_energy, 1e-6 * e_min);
    const double target = e_min * (1. + 1e-6);
    // the pipeline's options: at the target within 25 iterations
    SSP::Newton_options to_target = long_run(pipeline);
    Target_visitor fast(target);
    run(to_target, fast, y);
    EXPECT_GT(fast.reached, 0);
    EXPECT_LE(fast.reached, 25);
    EXPECT_EQ(SSP::count_flipped_faces(*s.problem, s.problem->x(y)), 0u);
    // with their own stopping rule they stop within 25 iterations, close to the minimum
    const SSP::Newton_report stopped = run(pipeline, SSP::Newton_visitor(), y);
    EXPECT_LE(stopped.iterations, 25);
    EXPECT_LE(stopped.final_energy, e_min * (1. + 1e-5));
    // projected Newton with clamped eigenvalues: later (what the pipeline's defaults change)
    Target_visitor slow(target);
    for(const SSP::Newton_iteration& it : clamp_long.history) slow.iteration_done(it, SSP::Newton_iteration_times());
    EXPECT_TRUE(slow.reached < 0 || slow.reached > fast.reached) << slow.reached << " vs " << fast.reached;
    std::cout << c.file << ": E_min " << e_min << "; to E_min (1 + 1e-6): " << fast.reached << " iterations (clamped: "
              << slow.reached << "); stopped after " << stopped.iterations << " (" << stopped.stop_reason << ")\n";
  }
}

// Newton_options::fix_scale: for a scale-invariant energy (MIPS + shear) the largest unknown
// stays fixed (the scale is fixed); without it the scale drifts; an energy that is not scale
// invariant (iso + shear) pins nothing.
TEST(Newton_convergence, fix_scale_pins_the_largest_unknown_of_a_scale_invariant_energy)
{
  typedef SSP::internal::Face_pipeline_energy Energy;
  Convergence_start s;
  ASSERT_TRUE(s.build_torus());
  const SSP::Seamless_problem<Convergence_mesh>& problem = *s.problem;
  const Eigen::VectorXd& y0 = s.y0;
  Eigen::Index k = 0;
  y0.cwiseAbs().maxCoeff(&k);
  auto run = [&](SSP::Regularizer r, bool fix, Eigen::VectorXd& y) {
    SSP::Newton_options o = SSP::Parameterization_options().newton;
    o.max_iterations = 30;
    o.fix_scale = fix;
    // the clamped preconditioner, with which fixing the scale was measured (on this torus the
    // absolute one needs 19 iterations with the scale fixed, 16 without)
    o.scale_invariant_cg_preconditioner = SSP::Hessian_projection::Clamp;
    SSP::Newton_optimizer<Energy> newton(o);
    y = y0;
    return newton.minimize(problem, SSP::internal::pipeline_energy(r, 10.), y);
  };
  Eigen::VectorXd y_fixed, y_free, y_iso;
  const SSP::Newton_report fixed = run(SSP::Regularizer::MIPS, true, y_fixed);
  const SSP::Newton_report free = run(SSP::Regularizer::MIPS, false, y_free);
  const SSP::Newton_report iso = run(SSP::Regularizer::Symmetric_Dirichlet, true, y_iso);
  ASSERT_EQ(fixed.code, SSP::OK);
  ASSERT_EQ(free.code, SSP::OK);
  ASSERT_EQ(iso.code, SSP::OK);
  EXPECT_EQ(fixed.pinned_unknown, k);
  EXPECT_EQ(y_fixed[k], y0[k]);  // bit for bit
  EXPECT_EQ(free.pinned_unknown, -1);
  EXPECT_NE(y_free[k], y0[k]);
  EXPECT_EQ(iso.pinned_unknown, -1);
  // the same shape: the two MIPS + shear results differ by a scale only (same energy)
  EXPECT_NEAR(fixed.final_energy, free.final_energy, 1e-5 * fixed.final_energy);
  // with the scale fixed the exact Hessian is used (positive definite near the minimum)
  bool exact = false;
  for(const SSP::Newton_iteration& it : fixed.history) exact = exact || it.exact_hessian;
  EXPECT_TRUE(exact);
  EXPECT_LE(fixed.iterations, free.iterations);
}

// Newton_options::cg_preconditioner and scale_invariant_cg_preconditioner: with
// Preconditioned_exact the factorized matrix is projected by the first for a problem that is not
// scale invariant (iso + shear: Clamp by default) and by the second for one that is (MIPS +
// shear: Absolute by default); each option changes the run of its kind of problem only, and
// every run ends at a minimum with no flipped face.
TEST(Newton_convergence, cg_preconditioner_by_scale_invariance)
{
  typedef SSP::internal::Face_pipeline_energy Energy;
  Convergence_start s;
  ASSERT_TRUE(s.build_torus());
  const SSP::Seamless_problem<Convergence_mesh>& problem = *s.problem;
  auto run = [&](SSP::Regularizer r, SSP::Hessian_projection plain, SSP::Hessian_projection invariant) {
    SSP::Newton_options o = SSP::Parameterization_options().newton;
    EXPECT_EQ(o.projection, SSP::Hessian_projection::Preconditioned_exact);
    o.max_iterations = 40;
    o.cg_preconditioner = plain;
    o.scale_invariant_cg_preconditioner = invariant;
    SSP::Newton_optimizer<Energy> newton(o);
    Eigen::VectorXd y = s.y0;
    SSP::Newton_report report = newton.minimize(problem, SSP::internal::pipeline_energy(r, 10.), y);
    EXPECT_EQ(report.code, SSP::OK);
    EXPECT_NE(report.stop, SSP::Newton_stop::Iteration_limit);
    EXPECT_EQ(SSP::count_flipped_faces(problem, problem.x(y)), 0u);
    return report;
  };
  typedef SSP::Hessian_projection P;
  const SSP::Newton_options defaults;
  EXPECT_EQ(defaults.cg_preconditioner, P::Clamp);
  EXPECT_EQ(defaults.scale_invariant_cg_preconditioner, P::Absolute);
  auto same_run = [](const SSP::Newton_report& a, const SSP::Newton_report& b) {
    if(a.history.size() != b.history.size()) return false;
    for(std::size_t k = 0; k < a.history.size(); ++k)
      if(a.history[k].energy != b.history[k].energy) return false;
    return true;
  };
  auto all_absolute = [](const SSP::Newton_report& r, bool value) {
    for(const SSP::Newton_iteration& it : r.history)
      if(it.absolute_projection != value) return false;
    return true;
  };
  const auto SD = SSP::Regularizer::Symmetric_Dirichlet, MIPS = SSP::Regularizer::MIPS;
  // iso + shear: cg_preconditioner decides, scale_invariant_cg_preconditioner does not
  const SSP::Newton_report iso_default = run(SD, P::Clamp, P::Absolute);
  const SSP::Newton_report iso_absolute = run(SD, P::Absolute, P::Absolute);
  const SSP::Newton_report iso_other = run(SD, P::Clamp, P::Clamp);
  EXPECT_TRUE(all_absolute(iso_default, false));
  EXPECT_TRUE(all_absolute(iso_absolute, true));
  EXPECT_FALSE(same_run(iso_default, iso_absolute));
  EXPECT_TRUE(same_run(iso_default, iso_other));
  EXPECT_NEAR(iso_absolute.final_energy, iso_default.final_energy, 1e-6 * iso_default.final_energy);
  // MIPS + shear: the other way round
  const SSP::Newton_report mips_default = run(MIPS, P::Clamp, P::Absolute);
  const SSP::Newton_report mips_clamp = run(MIPS, P::Clamp, P::Clamp);
  const SSP::Newton_report mips_other = run(MIPS, P::Absolute, P::Absolute);
  const SSP::Newton_report mips_adaptive = run(MIPS, P::Clamp, P::Adaptive);
  EXPECT_TRUE(all_absolute(mips_default, true));
  EXPECT_TRUE(all_absolute(mips_clamp, false));
  EXPECT_FALSE(same_run(mips_default, mips_clamp));
  EXPECT_TRUE(same_run(mips_default, mips_other));
  // Adaptive starts with absolute values and switches to clamping once the model is good
  ASSERT_FALSE(mips_adaptive.history.empty());
  EXPECT_TRUE(mips_adaptive.history.front().absolute_projection);
  EXPECT_FALSE(all_absolute(mips_adaptive, true));
  for(const SSP::Newton_report* r : {&mips_clamp, &mips_adaptive})
    EXPECT_NEAR(r->final_energy, mips_default.final_energy, 1e-3 * mips_default.final_energy);
  std::cout << "torus: iso + shear " << iso_default.iterations << " iterations (absolute " << iso_absolute.iterations
            << "); MIPS + shear " << mips_default.iterations << " (clamp " << mips_clamp.iterations << ", adaptive "
            << mips_adaptive.iterations << "); E " << mips_default.final_energy << " " << mips_clamp.final_energy << " "
            << mips_adaptive.final_energy << "\n";
}

// Hessian_projection::Preconditioned_exact and its two options: with 0 CG iterations it is
// projected Newton with clamping, iterate for iterate; CG steps make it reach the same minimum
// in fewer iterations; a tighter forcing term spends more CG iterations per Newton iteration.
TEST(Newton_convergence, preconditioned_exact_options)
{
  typedef SSP::internal::Face_pipeline_energy Energy;
  Convergence_start s;
  ASSERT_TRUE(s.build_torus());
  const SSP::Seamless_problem<Convergence_mesh>& problem = *s.problem;
  const Eigen::VectorXd& y0 = s.y0;
  const Energy E = SSP::internal::pipeline_energy(SSP::Regularizer::Symmetric_Dirichlet, 10.);
  auto run = [&](SSP::Hessian_projection mode, int cg_iterations, double forcing) {
    SSP::Newton_options o;
    o.max_iterations = 100;
    o.gradient_tolerance = 1e-7;
    o.energy_tolerance = 0.;
    o.step_tolerance = 0.;
    o.projection = mode;
    o.cg_max_iterations = cg_iterations;
    o.cg_forcing = forcing;
    SSP::Newton_optimizer<Energy> newton(o);
    Eigen::VectorXd y = y0;
    return newton.minimize(problem, E, y);
  };
  const SSP::Newton_report clamp = run(SSP::Hessian_projection::Clamp, 20, 0.1);
  const SSP::Newton_report no_cg = run(SSP::Hessian_projection::Preconditioned_exact, 0, 0.1);
  const SSP::Newton_report cg = run(SSP::Hessian_projection::Preconditioned_exact, 20, 0.1);
  const SSP::Newton_report tight = run(SSP::Hessian_projection::Preconditioned_exact, 20, 1e-4);
  for(const SSP::Newton_report* r : {&clamp, &no_cg, &cg, &tight}) ASSERT_EQ(r->code, SSP::OK);
  ASSERT_EQ(no_cg.history.size(), clamp.history.size());
  for(std::size_t k = 0; k < clamp.history.size(); ++k)
  {
    EXPECT_EQ(no_cg.history[k].energy, clamp.history[k].energy);
    EXPECT_EQ(no_cg.history[k].cg_iterations, 0);
  }
  EXPECT_NEAR(cg.final_energy, clamp.final_energy, 1e-7 * clamp.final_energy);
  EXPECT_LT(cg.iterations, clamp.iterations);
  auto cg_per_newton = [](const SSP::Newton_report& r) {
    double n = 0.;
    for(const SSP::Newton_iteration& it : r.history) n += it.cg_iterations;
    return n / double(r.history.size());
  };
  EXPECT_GT(cg_per_newton(cg), 0.);
  EXPECT_GT(cg_per_newton(tight), cg_per_newton(cg));
  bool exact = false;
  for(const SSP::Newton_iteration& it : cg.history) exact = exact || it.exact_hessian;
  EXPECT_TRUE(exact);  // some directions are the exact Newton step (to the forcing term)
  std::cout << "torus iso+shear: clamp " << clamp.iterations << " iterations, CG " << cg.iterations << " ("
            << cg_per_newton(cg) << " CG per Newton), forcing 1e-4 " << tight.iterations << " (" << cg_per_newton(tight) << ")\n";
}

// the pipeline's Newton defaults (what Parameterization_options changes)
TEST(Newton_convergence, pipeline_defaults)
{
  const SSP::Parameterization_options o;
  EXPECT_EQ(o.newton.projection, SSP::Hessian_projection::Preconditioned_exact);
  EXPECT_EQ(o.newton.max_step_growth, 16.);
  EXPECT_EQ(o.newton.energy_tolerance, 1e-6);
  EXPECT_TRUE(o.newton.fix_scale);
  EXPECT_TRUE(o.newton.shrink_cut_steps);
  const SSP::Newton_options n;  // the optimizer's own: projected Newton as in the paper
  EXPECT_EQ(n.projection, SSP::Hessian_projection::Clamp);
  // on in both (it acts with Preconditioned_exact only)
  EXPECT_TRUE(n.cg_stop_at_injective_bound);
  EXPECT_TRUE(o.newton.cg_stop_at_injective_bound);
  EXPECT_EQ(n.max_step_growth, 1.);
  EXPECT_FALSE(n.shrink_cut_steps);
  EXPECT_EQ(o.newton.cg_negative_curvature_extension, 4.);
  EXPECT_EQ(n.cg_negative_curvature_extension, 0.);  // off
}

namespace {
// a NewtonProblem reduced to what the line search uses: E(y) = (y_0 - 0.3)^2
struct Parabola_problem
{
  double energy(const Eigen::VectorXd& y) const { return (y[0] - 0.3) * (y[0] - 0.3); }
};
} // namespace

// backtracking_line_search()'s shrink_while_lower: from y = 0 along p = 1, first trial 0.9
// (E 0.36 > E(0) = 0.09); 0.45 is the first Armijo step (E 0.0225); without the option it is
// taken, with it the halving goes on to 0.225 (E 0.005625), and stops since 0.1125 is higher
// (E 0.0352)
TEST(Line_search, shrink_while_lower_takes_the_lowest_halving)
{
  const Parabola_problem problem;
  const Eigen::VectorXd y = Eigen::VectorXd::Zero(1), p = Eigen::VectorXd::Ones(1);
  const double e = problem.energy(y), slope = -0.6;  // dE/dy at 0
  const SSP::Line_search_result plain = SSP::backtracking_line_search(problem, y, p, e, slope, 0.9, 1e-4, 50, 1., 1.);
  const SSP::Line_search_result shrunk =
      SSP::backtracking_line_search(problem, y, p, e, slope, 0.9, 1e-4, 50, 1., 1., true);
  ASSERT_TRUE(plain.accepted);
  ASSERT_TRUE(shrunk.accepted);
  EXPECT_DOUBLE_EQ(plain.step, 0.45);
  EXPECT_NEAR(plain.energy, 0.0225, 1e-15);
  EXPECT_DOUBLE_EQ(shrunk.step, 0.225);
  EXPECT_NEAR(shrunk.energy, 0.005625, 1e-15);
  // a first trial already below the minimum's step: nothing lower by halving, the same step
  const SSP::Line_search_result near = SSP::backtracking_line_search(problem, y, p, e, slope, 0.25, 1e-4, 50, 1., 1., true);
  EXPECT_DOUBLE_EQ(near.step, 0.25);
}

namespace {
// MIPS + 10 shear with the pipeline's Newton options (at most 40 iterations, `change` applied)
// from the start `s`: it must stop before the limit with no flipped face
template <class Change>
SSP::Newton_report run_pipeline_mips_shear(const Convergence_start& s, Change change)
{
  typedef SSP::internal::Face_pipeline_energy Energy;
  SSP::Newton_options o = SSP::Parameterization_options().newton;
  o.max_iterations = 40;
  change(o);
  SSP::Newton_optimizer<Energy> newton(o);
  Eigen::VectorXd y = s.y0;
  SSP::Newton_report r = newton.minimize(*s.problem, SSP::internal::pipeline_energy(SSP::Regularizer::MIPS, 10.), y);
  EXPECT_EQ(r.code, SSP::OK);
  EXPECT_NE(r.stop, SSP::Newton_stop::Iteration_limit);
  EXPECT_EQ(SSP::count_flipped_faces(*s.problem, s.problem->x(y)), 0u);
  return r;
}
} // namespace

// Newton_options::shrink_cut_steps (the pipeline's default): MIPS + shear on the torus, whose
// steps the injective bound cuts, runs differently with and without it and ends at the same
// minimum, with no flipped face
TEST(Newton_convergence, shrink_cut_steps)
{
  Convergence_start s;
  ASSERT_TRUE(s.build_torus());
  auto run = [&](bool shrink) {
    return run_pipeline_mips_shear(s, [&](SSP::Newton_options& o) { o.shrink_cut_steps = shrink; });
  };
  const SSP::Newton_report on = run(true), off = run(false);
  // the injective bound cuts some first trials (else the option could not act)
  bool cut = false;
  for(const SSP::Newton_iteration& it : off.history) cut = cut || 0.9 * it.max_step < 1.;
  EXPECT_TRUE(cut);
  bool differ = on.history.size() != off.history.size();
  for(std::size_t k = 0; !differ && k < on.history.size(); ++k) differ = on.history[k].energy != off.history[k].energy;
  EXPECT_TRUE(differ);
  EXPECT_NEAR(on.final_energy, off.final_energy, 1e-5 * off.final_energy);
  std::cout << "torus MIPS + shear: " << on.iterations << " iterations with shrink_cut_steps, " << off.iterations
            << " without\n";
}

// Newton_options::cg_stop_at_injective_bound (the default): MIPS + shear on couplingdown.off
// (the torus's CG never meets the bound). The option only evaluates bounds, so up to the first
// iteration whose CG it stops the two runs are the same (energies and CG iterations); there the
// run with it did fewer CG iterations (the one without took the iterate it refused) and says
// so; the run without it never says so. Both end at a minimum with no flipped face (measured
// before the pipeline's cg_negative_curvature_extension, on in both runs now: 22 iterations to
// E 2.13210 with it, 23 to 2.13219 without; with the extension 23 and 27).
TEST(Newton_convergence, cg_stop_at_injective_bound)
{
  Convergence_start s;
  ASSERT_TRUE(s.build(std::string(SSP_DEMO_MESH_DIR) + "/couplingdown.off"));
  auto run = [&](bool stop) {
    return run_pipeline_mips_shear(s, [&](SSP::Newton_options& o) { o.cg_stop_at_injective_bound = stop; });
  };
  const SSP::Newton_report on = run(true), off = run(false);
  for(const SSP::Newton_iteration& it : off.history) EXPECT_FALSE(it.cg_stopped_at_injective_bound);
  std::size_t first = on.history.size();
  int stops = 0;
  for(std::size_t k = 0; k < on.history.size(); ++k)
    if(on.history[k].cg_stopped_at_injective_bound)
    {
      ++stops;
      first = (std::min)(first, k);
    }
  ASSERT_LT(first, on.history.size());
  ASSERT_LT(first, off.history.size());
  for(std::size_t k = 0; k < first; ++k)
  {
    EXPECT_EQ(on.history[k].energy, off.history[k].energy) << "iteration " << k + 1;
    EXPECT_EQ(on.history[k].cg_iterations, off.history[k].cg_iterations) << "iteration " << k + 1;
  }
  EXPECT_LT(on.history[first].cg_iterations, off.history[first].cg_iterations);
  EXPECT_NE(on.history[first].energy, off.history[first].energy);
  EXPECT_NEAR(on.final_energy, off.final_energy, 1e-4 * off.final_energy);
  std::cout << "couplingdown MIPS + shear: " << on.iterations << " iterations with cg_stop_at_injective_bound (" << stops
            << " CG stops at the bound, the first in iteration " << first + 1 << "), " << off.iterations << " without\n";
}

// Newton_options::cg_negative_curvature_extension (the pipeline's 4): MIPS + shear on
// couplingdown.off, whose conjugate gradients stop at negative curvature in most iterations.
// The option adds a second direction and keeps the lower of the two line searches, so up to the
// first iteration that takes it the two runs are the same; there the run with it is lower;
// without it no step is taken along an extension. Both end at the same minimum with no flipped
// face (measured: 23 iterations with it, 3 of them along the extension, the first in iteration
// 15; 26 without; in the pipeline, on the feature iso-lines' subspace, 15 against 18).
TEST(Newton_convergence, cg_negative_curvature_extension)
{
  Convergence_start s;
  ASSERT_TRUE(s.build(std::string(SSP_DEMO_MESH_DIR) + "/couplingdown.off"));
  auto run = [&](double extension) {
    return run_pipeline_mips_shear(s, [&](SSP::Newton_options& o) { o.cg_negative_curvature_extension = extension; });
  };
  const SSP::Newton_report on = run(4.), off = run(0.);
  int negative = 0;
  for(const SSP::Newton_iteration& it : off.history)
  {
    EXPECT_FALSE(it.negative_curvature_step);
    negative += it.cg_negative_curvature;
  }
  EXPECT_GT(negative, 0);  // else the option could not act
  std::size_t first = on.history.size();
  int taken = 0;
  for(std::size_t k = 0; k < on.history.size(); ++k)
    if(on.history[k].negative_curvature_step)
    {
      ++taken;
      first = (std::min)(first, k);
      EXPECT_TRUE(on.history[k].cg_negative_curvature);
    }
  ASSERT_LT(first, on.history.size());
  ASSERT_LT(first, off.history.size());
  for(std::size_t k = 0; k < first; ++k) EXPECT_EQ(on.history[k].energy, off.history[k].energy) << "iteration " << k + 1;
  EXPECT_LT(on.history[first].energy, off.history[first].energy);
  EXPECT_NEAR(on.final_energy, off.final_energy, 1e-5 * off.final_energy);
  std::cout << "couplingdown MIPS + shear: " << on.iterations << " iterations with cg_negative_curvature_extension 4 ("
            << taken << " steps along the extension, the first in iteration " << first + 1 << "), " << off.iterations
            << " without (CG at negative curvature in " << negative << ")\n";
}

// The symbolic pattern of the lower triangle of N^T P N is the structure of |N|^T |P| |N|, with
// the entries whose signed sums cancel (N's rows of +1 and -1 below make some reduced entries
// sum to 0: a pattern read off the values would lose them), sorted per column, values 1.
TEST(Subspace_problem, symbolic_pattern_is_the_structure_of_the_product)
{
  const int n = 70, d = 45;
  std::mt19937 rng(7);
  std::vector<Eigen::Triplet<double>> tp, tn;
  for(int i = 0; i < n; ++i)
  {
    tp.emplace_back(i, i, 1.);
    for(int j = 0; j < i; ++j)
      if(rng() % 9 == 0) tp.emplace_back(i, j, 1.);
    const int a = int(rng() % d);
    tn.emplace_back(i, a, (i % 2 == 0) ? 1. : -1.);
    if(rng() % 3 == 0) tn.emplace_back(i, (a + 1 + int(rng() % (d - 1))) % d, 0.5);
  }
  Eigen::SparseMatrix<double> P(n, n), N(n, d);
  P.setFromTriplets(tp.begin(), tp.end());
  N.setFromTriplets(tn.begin(), tn.end());
  P.makeCompressed();
  const Eigen::SparseMatrix<double, Eigen::RowMajor> N_rows(N);
  ASSERT_TRUE(SSP::internal::one_pass_reduction_pays(SSP::internal::reduction_terms(P, N_rows), P.nonZeros()));
  const Eigen::SparseMatrix<double> R = SSP::internal::reduced_lower_pattern(P, N_rows);
  const Eigen::MatrixXd P_full = Eigen::MatrixXd(P).selfadjointView<Eigen::Lower>();
  const Eigen::MatrixXd absN = Eigen::MatrixXd(N).cwiseAbs();
  const Eigen::MatrixXd expected = absN.transpose() * P_full * absN;
  const Eigen::MatrixXd signed_product = Eigen::MatrixXd(N).transpose() * P_full * Eigen::MatrixXd(N);
  int cancelled = 0;
  for(int b = 0; b < d; ++b)
    for(int a = b; a < d; ++a)
      if(expected(a, b) > 0. && std::abs(signed_product(a, b)) < 1e-12) ++cancelled;
  EXPECT_GT(cancelled, 0);  // such entries are there to be kept
  ASSERT_TRUE(R.isCompressed());
  ASSERT_EQ(R.rows(), d);
  ASSERT_EQ(R.cols(), d);
  Eigen::Index count = 0;
  for(int b = 0; b < d; ++b)
  {
    int previous = -1;
    for(Eigen::SparseMatrix<double>::InnerIterator it(R, b); it; ++it)
    {
      EXPECT_GE(it.row(), b);
      EXPECT_GT(it.row(), previous);
      previous = int(it.row());
      EXPECT_EQ(it.value(), 1.);
      EXPECT_GT(expected(it.row(), b), 0.) << it.row() << ", " << b;
    }
    for(int a = b; a < d; ++a) count += expected(a, b) > 0. ? 1 : 0;
  }
  EXPECT_EQ(R.nonZeros(), count);
}
