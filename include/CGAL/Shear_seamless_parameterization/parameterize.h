// Copyright (c) 2026 The Shear_seamless_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Shear_seamless_parameterization team

#ifndef CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_PARAMETERIZE_H
#define CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_PARAMETERIZE_H

#include <CGAL/Shear_seamless_parameterization/Cross_field.h>
#include <CGAL/Shear_seamless_parameterization/Cut_graph.h>
#include <CGAL/Shear_seamless_parameterization/Energies/Frame_alignment_energy.h>
#include <CGAL/Shear_seamless_parameterization/Energies/MIPS_energy.h>
#include <CGAL/Shear_seamless_parameterization/Energies/Shear_energy.h>
#include <CGAL/Shear_seamless_parameterization/Energies/Smoothness_energy.h>
#include <CGAL/Shear_seamless_parameterization/Energies/Symmetric_Dirichlet_energy.h>
#include <CGAL/Shear_seamless_parameterization/Energies/Weighted_sum.h>
#include <CGAL/Shear_seamless_parameterization/Error_code.h>
#include <CGAL/Shear_seamless_parameterization/Initial_layout.h>
#include <CGAL/Shear_seamless_parameterization/Newton_optimizer.h>
#include <CGAL/Shear_seamless_parameterization/Seamless_problem.h>
#include <CGAL/Shear_seamless_parameterization/Seamless_space.h>
#include <CGAL/Shear_seamless_parameterization/check_input.h>
#include <CGAL/Shear_seamless_parameterization/distortion.h>

#include <chrono>
#include <cmath>
#include <string>

namespace CGAL {
namespace Shear_seamless_parameterization {

/// \ingroup PkgShearSeamlessParameterizationOptimizer
/// The regularization energy `E_reg` of eq. 13.
enum class Regularizer
{
  Symmetric_Dirichlet,  ///< `E_iso` (eq. 3), the paper's Table 1
  MIPS,                 ///< `E_conf` (eq. 4), the paper's Table 2
  Frame_alignment,      ///< `E_frame` (eq. 6), the paper's Fig. 11
  Smoothness            ///< `E_smooth` (eq. 12), the paper's Table 2 (with `shear`)
};

/// \ingroup PkgShearSeamlessParameterizationOptimizer
/// Options of `parameterize()`.
struct Parameterization_options
{
  Regularizer regularizer = Regularizer::Symmetric_Dirichlet;  ///< `E_reg`
  double shear_weight = 10.;        ///< `lambda` of eq. 13; 0 switches the shear term off
  bool align_to_features = true;    ///< align the field with sharp edges
  double feature_angle = 60.;       ///< dihedral angle (degrees) above which an edge is sharp
  bool cancel_adjacent_cones = true;  ///< cancel adjacent cones of opposite signs
  bool optimize = true;             ///< false: stop after the initial layout
  Cross_field_options field;        ///< cross field options
  Initial_layout_options layout;    ///< initial layout options
  Newton_options newton;            ///< optimizer options
  /// called after every Newton iteration (may be empty); return false to stop
  std::function<bool(const Newton_iteration&)> progress;

  Parameterization_options() { newton.energy_tolerance = 1e-6; }
};

/// \ingroup PkgShearSeamlessParameterizationOptimizer
/// What `parameterize()` did: the statistics of the paper's tables and the time of each phase.
struct Parameterization_report
{
  Error_code code = OK;                 ///< result
  std::string message;                  ///< a sentence about the result
  Mesh_topology topology;               ///< the input's counts
  Cross_field_statistics field;         ///< field, matchings and cones
  Cut_graph_statistics cut;             ///< cut graph
  std::size_t seam_wedges = 0;          ///< UV corners (Seam_mesh vertices)
  Initial_layout_statistics layout;     ///< initial layout
  Newton_report newton;                 ///< optimization
  Distortion_report distortion;         ///< of the final map, scaled to the surface area
  std::size_t flipped_faces = 0;        ///< of the final map (exact predicate)
  double seam_residual = 0.;            ///< of the final map
  double field_seconds = 0.;            ///< sharp edges, field, matchings and cones
  double cut_seconds = 0.;              ///< cut graph
  double space_seconds = 0.;            ///< seamless space and problem set-up
  double layout_seconds = 0.;           ///< initial layout
  double optimization_seconds = 0.;     ///< Newton
  double total_seconds = 0.;            ///< everything
};

namespace internal {

typedef Weighted_sum<Shear_energy, Symmetric_Dirichlet_energy, MIPS_energy, Frame_alignment_energy> Face_pipeline_energy;
typedef Weighted_sum<Shear_energy, Smoothness_energy> Smooth_pipeline_energy;

inline Face_pipeline_energy pipeline_energy(Regularizer r, double shear_weight)
{
  return Face_pipeline_energy({shear_weight, r == Regularizer::Symmetric_Dirichlet ? 1. : 0.,
                               r == Regularizer::MIPS ? 1. : 0., r == Regularizer::Frame_alignment ? 1. : 0.});
}

} // namespace internal

/// \ingroup PkgShearSeamlessParameterizationOptimizer
/// The first half of `parameterize()`: input check, sharp edges, cross field, matchings and
/// cones, cut graph, seamless space and the initial locally injective layout `y` of it. The
/// property maps `"e:sharp"`, `"f:frame_angle"`, `"e:matching"`, `"v:cone_index"` and
/// `"e:on_seam"` of `tm` are written. Fills the report's topology, field, cut, layout and the
/// times of these phases.
/// \param tm the input mesh (property maps are added to it)
/// \param options the field, cut and layout options
/// \param space receives the seamless space of the cut
/// \param y receives the initial layout's unknowns (`x = space.T() y`)
/// \param r receives the statistics of these phases
/// \param message if not null, set to a sentence naming the problem on failure
/// \return `OK` or the first error
template <class SurfaceMesh>
Error_code compute_seamless_start(SurfaceMesh& tm, const Parameterization_options& options,
                                  Seamless_space<SurfaceMesh>& space, Eigen::VectorXd& y,
                                  Parameterization_report& r, std::string* message)
{
  typedef std::chrono::steady_clock Clock;
  auto seconds = [](Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); };
  std::string ignored;
  if(message == nullptr) message = &ignored;
  Error_code code = check_input(tm, message, &r.topology);
  if(code != OK) return code;

  typedef typename boost::graph_traits<SurfaceMesh>::vertex_descriptor vertex_descriptor;
  typedef typename boost::graph_traits<SurfaceMesh>::edge_descriptor edge_descriptor;
  typedef typename boost::graph_traits<SurfaceMesh>::face_descriptor face_descriptor;
  auto sharp = tm.template add_property_map<edge_descriptor, bool>("e:sharp", false).first;
  auto angle = tm.template add_property_map<face_descriptor, double>("f:frame_angle", 0.).first;
  auto matching = tm.template add_property_map<edge_descriptor, int>("e:matching", 0).first;
  auto cone = tm.template add_property_map<vertex_descriptor, int>("v:cone_index", 0).first;
  auto seam = tm.template add_property_map<edge_descriptor, bool>("e:on_seam", false).first;

  auto t0 = Clock::now();
  if(options.align_to_features) detect_sharp_edges(tm, options.feature_angle, sharp);
  else for(auto e : edges(tm)) put(sharp, e, false);
  Cross_field_options fo = options.field;
  fo.align_to_features = options.align_to_features;
  code = compute_cross_field(tm, sharp, angle, fo, &r.field);
  if(code != OK) { *message = "the cross field solve failed"; return code; }
  compute_matchings_and_cones(tm, angle, matching, cone, &r.field, options.cancel_adjacent_cones);
  r.field_seconds = seconds(t0);

  t0 = Clock::now();
  compute_cut_graph(tm, cone, sharp, seam, &r.cut);
  r.cut_seconds = seconds(t0);

  t0 = Clock::now();
  code = space.build(tm, seam, angle, matching);
  if(code != OK) { *message = space.message(); return code; }
  r.seam_wedges = space.wedge_count();
  Seamless_problem<SurfaceMesh> problem(tm, space);
  r.space_seconds = seconds(t0);

  t0 = Clock::now();
  code = compute_initial_layout(problem, y, options.layout, &r.layout);
  r.layout_seconds = seconds(t0);
  if(code != OK) *message = "no locally injective initial layout was found";
  return code;
}

/// \ingroup PkgShearSeamlessParameterizationOptimizer
/// The second half of `parameterize()`, for callers that run several energies from one
/// initial layout (the benchmark of the paper's tables): projected Newton on eq. 13 with the
/// energy of `options` (unless `options.optimize` is false), the global scale normalization
/// (total UV area = total surface area), and the measures of the final map. Fills
/// `report.newton`, `report.optimization_seconds`, `report.distortion`,
/// `report.flipped_faces` and `report.seam_residual`.
/// \param tm the mesh the problem was built on
/// \param problem built with hinges when `options.regularizer` is `Regularizer::Smoothness`
/// \param cone_index the cone indices (for the layout check)
/// \param options the energy and Newton options
/// \param report receives the statistics
/// \param y the start (locally injective); on return the optimized unknowns
/// \param x on return the scaled UVs of the wedges (`T y`, times the scale factor)
/// \return `OK`, the optimizer's error, or `ERROR_FLIPPED_FACES`
template <class SurfaceMesh, class VertexIndexMap>
Error_code optimize_and_measure(const SurfaceMesh& tm, const Seamless_problem<SurfaceMesh>& problem,
                                VertexIndexMap cone_index, const Parameterization_options& options,
                                Eigen::VectorXd& y, Eigen::VectorXd& x, Parameterization_report& report)
{
  const auto t0 = std::chrono::steady_clock::now();
  if(options.optimize)
  {
    if(options.regularizer == Regularizer::Smoothness)
    {
      // the smoothness energy is scale invariant and blind to the global scale; it is a
      // barrier (det J > 0) like the others
      CGAL_precondition(problem.hinge_count() > 0);
      const internal::Smooth_pipeline_energy E({options.shear_weight, 1.});
      Newton_optimizer<internal::Smooth_pipeline_energy> newton(options.newton);
      report.newton = newton.minimize(problem, E, y, options.progress);
    }
    else
    {
      const internal::Face_pipeline_energy E = internal::pipeline_energy(options.regularizer, options.shear_weight);
      Newton_optimizer<internal::Face_pipeline_energy> newton(options.newton);
      report.newton = newton.minimize(problem, E, y, options.progress);
    }
    report.optimization_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if(report.newton.code != OK) return report.newton.code;
  }

  // Global scale: total UV area = total surface area (paper, Sec. 6).
  x = problem.x(y);
  double uv_area = 0.;
  for(std::size_t i = 0; i < problem.face_count(); ++i)
    uv_area += problem.triangle(i).area() * problem.jacobian(i, x).determinant();
  if(uv_area > 0.) x *= std::sqrt(problem.total_area() / uv_area);

  std::vector<Eigen::Matrix2d> J, frames;
  std::vector<double> areas;
  for(std::size_t i = 0; i < problem.face_count(); ++i)
  {
    J.push_back(problem.jacobian(i, x));
    areas.push_back(problem.triangle(i).area());
    frames.push_back(problem.data(i).frame);
  }
  report.distortion = measure_distortion(J, areas, &frames);
  report.flipped_faces = check_layout(tm, problem, x, cone_index).flipped_faces;
  report.seam_residual = problem.space().seam_residual(x);
  return report.flipped_faces == 0 ? OK : ERROR_FLIPPED_FACES;
}

/// \ingroup PkgShearSeamlessParameterizationOptimizer
/// computes a seamless parametrization of `tm` with low shear distortion: the whole pipeline
/// with defaults. Input check, cross field (aligned with sharp edges and the boundary),
/// matchings and cones, cut graph, seamless space, initial locally injective layout, then
/// projected Newton on `(1/A) sum_t A_t (lambda E_shear + E_reg)` with the foldover-free line
/// search, and the global scale normalization (total UV area = total surface area).
///
/// The result is written per face corner: `get(corner_uv, h)` is the UV of the corner at
/// `target(h)` in `face(h)`, for every non-border halfedge `h`. Corners of one vertex agree
/// except across seams (they are the vertices of the `CGAL::Seam_mesh` of the cut, whose seam
/// edges are marked in the edge property map `"e:on_seam"` of `tm`). The field, matchings
/// and cones are left in the property maps `"f:frame_angle"`, `"e:matching"`, `"v:cone_index"`.
/// \tparam SurfaceMesh a `CGAL::Surface_mesh` over a Cartesian kernel with `double` coordinates
/// \tparam CornerUVMap a `WritablePropertyMap` from halfedges to a 2D point type with a `(x, y)` constructor
/// \return `OK` or the first error; the report says more
template <class SurfaceMesh, class CornerUVMap>
Error_code parameterize(SurfaceMesh& tm, CornerUVMap corner_uv,
                        const Parameterization_options& options = Parameterization_options(),
                        Parameterization_report* report = nullptr)
{
  typedef std::chrono::steady_clock Clock;
  auto seconds = [](Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); };
  const auto t_start = Clock::now();
  Parameterization_report r;
  auto finish = [&](Error_code code, const std::string& message) {
    r.code = code;
    r.message = message.empty() ? std::string(get_error_message(code)) : message;
    r.total_seconds = seconds(t_start);
    if(report != nullptr) *report = r;
    return code;
  };
  Seamless_space<SurfaceMesh> space;
  Eigen::VectorXd y;
  std::string message;
  Error_code code = compute_seamless_start(tm, options, space, y, r, &message);
  if(code != OK) return finish(code, message);
  const auto cone = tm.template property_map<typename boost::graph_traits<SurfaceMesh>::vertex_descriptor, int>("v:cone_index").first;
  // the layout ran on the face terms; smoothness adds the hinges (a denser pattern)
  const Seamless_problem<SurfaceMesh> problem(tm, space, options.regularizer == Regularizer::Smoothness);

  Eigen::VectorXd x;
  code = optimize_and_measure(tm, problem, cone, options, y, x, r);
  if(code != OK && code != ERROR_FLIPPED_FACES) return finish(code, std::string("optimization: ") + r.newton.stop_reason);

  typedef typename boost::property_traits<CornerUVMap>::value_type Point_2;
  for(auto h : halfedges(tm))
  {
    if(is_border(h, tm)) continue;
    const std::size_t w = space.wedge(h);
    put(corner_uv, h, Point_2(x[Eigen::Index(2 * w)], x[Eigen::Index(2 * w + 1)]));
  }
  return finish(r.flipped_faces == 0 ? OK : ERROR_FLIPPED_FACES, "");
}

} // namespace Shear_seamless_parameterization
} // namespace CGAL

#endif // CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_PARAMETERIZE_H
