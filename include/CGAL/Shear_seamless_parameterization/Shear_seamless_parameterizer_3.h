// Copyright (c) 2026 The Shear_seamless_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Shear_seamless_parameterization team

#ifndef CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_SHEAR_SEAMLESS_PARAMETERIZER_3_H
#define CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_SHEAR_SEAMLESS_PARAMETERIZER_3_H

#include <CGAL/Shear_seamless_parameterization/Cross_field.h>
#include <CGAL/Shear_seamless_parameterization/Cross_field_with_cones.h>
#include <CGAL/Shear_seamless_parameterization/Cut_graph.h>
#include <CGAL/Shear_seamless_parameterization/Energies/Frame_alignment_energy.h>
#include <CGAL/Shear_seamless_parameterization/Energies/Pipeline_energy.h>
#include <CGAL/Shear_seamless_parameterization/Energies/MIPS_energy.h>
#include <CGAL/Shear_seamless_parameterization/Energies/Shear_energy.h>
#include <CGAL/Shear_seamless_parameterization/Energies/Smoothness_energy.h>
#include <CGAL/Shear_seamless_parameterization/Energies/Symmetric_Dirichlet_energy.h>
#include <CGAL/Shear_seamless_parameterization/Energies/Weighted_sum.h>
#include <CGAL/Shear_seamless_parameterization/Error_code.h>
#include <CGAL/Shear_seamless_parameterization/Initial_layout.h>
#include <CGAL/Shear_seamless_parameterization/Layout_check.h>
#include <CGAL/Shear_seamless_parameterization/Map_from_corner_uv.h>
#include <CGAL/Shear_seamless_parameterization/Newton_optimizer.h>
#include <CGAL/Shear_seamless_parameterization/Parameterization_options.h>
#include <CGAL/Shear_seamless_parameterization/Seamless_objective.h>
#include <CGAL/Shear_seamless_parameterization/Seamless_problem.h>
#include <CGAL/Shear_seamless_parameterization/Seamless_space.h>
#include <CGAL/Shear_seamless_parameterization/Stage_maps.h>
#include <CGAL/Shear_seamless_parameterization/Subspace_problem.h>
#include <CGAL/Shear_seamless_parameterization/check_input.h>
#include <CGAL/Shear_seamless_parameterization/distortion.h>
#include <CGAL/Shear_seamless_parameterization/internal/pipeline_helpers.h>

#include <CGAL/Default.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/tags.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Shear_seamless_parameterization {

/// \ingroup PkgShearSeamlessParameterizationOptimizer
/// The last stage `Shear_seamless_parameterizer_3::compute_start()` runs.
enum class Start_stage
{
  Field,   ///< features, cross field, matchings and cones
  Cut,     ///< and the cut graph
  Space,   ///< and the seamless space
  Layout   ///< and the start `y` (initial layout or given start map): the default
};

/// \ingroup PkgShearSeamlessParameterizationOptimizer
/// The pipeline of the paper as a parameterizer class, like CGAL's
/// `Surface_mesh_parameterization` parameterizers: the energy, the linear solver and the
/// concurrency are policies (template parameters with `CGAL::Default` defaults), the run-time
/// choices are `Parameterization_options`, and every stage's result can be supplied by the
/// caller instead of computed, through the property maps of a `Stage_maps`.
///
/// The stages (each logged to `options().log`): input check; feature edges and cross field;
/// matchings and cones; cut graph; seamless space; initial layout (or the caller's start map,
/// projected onto the seamless maps); projected Newton on the energy; the global scale (total
/// UV area = total surface area) and the distortion measures. A stage whose result is given is
/// skipped, and inconsistent input is refused with an `Error_code` and a sentence that names
/// the problem: cones that break Poincaré–Hopf (`ERROR_INVALID_CONES`), a field that is not
/// finite, matchings without their field or making an unrealizable cone (`ERROR_INVALID_FIELD`),
/// a field whose cones differ from given cones (`ERROR_INVALID_CONES`), seams that do not cut the mesh into one disk through every cone
/// (`ERROR_INVALID_CUT`), a start map with flipped faces or non-finite UVs
/// (`ERROR_INVALID_START_MAP`).
///
/// After the input check the pipeline runs on normalized points (see `parameterize()`): the
/// results do not depend on the units or the position of the mesh.
///
/// \tparam TriangleMesh a `CGAL::Surface_mesh` over a Cartesian kernel with `double` coordinates
/// \tparam Energy `CGAL::Default`: the energy of eq. 13 chosen at run time by
///         `Parameterization_options::regularizer` and `shear_weight`; or a model of
///         `SeamlessEnergy` (a `Weighted_sum`, a single energy, a user's energy), used as given
///         (its object is passed to the constructor)
/// \tparam SolverTraits a model of `NewtonSolverTraits`; `CGAL::Default`: `Default_solver_traits`
///         (used by the initial layout and the optimizer)
/// \tparam ConcurrencyTag `CGAL::Sequential_tag`, `CGAL::Parallel_tag` or
///         `CGAL::Parallel_if_available_tag` (the default): how the optimizer evaluates the
///         elements (the result is bit-identical)
template <class TriangleMesh, class Energy = CGAL::Default, class SolverTraits = CGAL::Default,
          class ConcurrencyTag = CGAL::Default>
class Shear_seamless_parameterizer_3
{
public:
  /// the solver traits
  typedef typename CGAL::Default::Get<SolverTraits, Default_solver_traits>::type Solver_traits;
  /// the concurrency tag
  typedef typename CGAL::Default::Get<ConcurrencyTag, CGAL::Parallel_if_available_tag>::type Concurrency_tag;
  /// whether the energy is chosen at run time by the options
  static constexpr bool uses_options_energy = std::is_same<Energy, CGAL::Default>::value;
  /// the energy type (`internal::Face_pipeline_energy` for `CGAL::Default`)
  typedef typename CGAL::Default::Get<Energy, internal::Face_pipeline_energy>::type Energy_type;

  /// the mesh's vertex descriptor
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  /// the mesh's halfedge descriptor
  typedef typename boost::graph_traits<TriangleMesh>::halfedge_descriptor halfedge_descriptor;
  /// the mesh's edge descriptor
  typedef typename boost::graph_traits<TriangleMesh>::edge_descriptor edge_descriptor;
  /// the mesh's face descriptor
  typedef typename boost::graph_traits<TriangleMesh>::face_descriptor face_descriptor;

  /// creates it with options (and, for a user's `Energy`, the energy object)
  explicit Shear_seamless_parameterizer_3(const Parameterization_options& options = Parameterization_options(),
                                          const Energy_type& energy = Energy_type())
    : m_options(options), m_energy(energy)
  {}

  /// returns the options
  Parameterization_options& options() { return m_options; }
  /// returns the options
  const Parameterization_options& options() const { return m_options; }
  /// returns the energy (for a user's `Energy`)
  Energy_type& energy() { return m_energy; }

  /// whether the optimization needs the hinge terms (interior edges) of the problem
  bool needs_hinges() const
  {
    if constexpr(uses_options_energy) return m_options.regularizer == Regularizer::Smoothness;
    else return internal::Energy_view<Energy_type>::has_hinges;
  }

  /// runs the whole pipeline on `tm` and writes the UVs per face corner: `get(corner_uv, h)`
  /// is the UV of the corner at `target(h)` in `face(h)`, for every non-border halfedge `h`
  /// (corners of one vertex agree except across seams). The stages' results go to the maps of
  /// `maps` used as `Map_use::Output`, and those without a map to the mesh's default property
  /// maps (`"e:sharp"`, `"f:frame_angle"`, `"e:matching"`, `"v:cone_index"`, `"e:on_seam"`).
  /// \tparam CornerUVMap a `WritablePropertyMap` from halfedges to a 2D point type with a `(x, y)` constructor
  /// \return `OK` or the first error; the report says more
  template <class CornerUVMap, class Slots = typename Stage_maps<>::Slots_type>
  Error_code parameterize(TriangleMesh& tm, CornerUVMap corner_uv, const Stage_maps<Slots>& maps = Stage_maps<Slots>(),
                          Parameterization_report* report = nullptr)
  {
    typedef std::chrono::steady_clock Clock;
    const auto t_start = Clock::now();
    Parameterization_report r;
    auto finish = [&](Error_code code, const std::string& message) {
      r.code = code;
      r.message = message.empty() ? std::string(get_error_message(code)) : message;
      r.total_seconds = std::chrono::duration<double>(Clock::now() - t_start).count();
      if(report != nullptr) *report = r;
      return code;
    };
    Seamless_space<TriangleMesh> space;
    Eigen::VectorXd y;
    std::string message;
    // the points the pipeline runs on, until restore() (or any return)
    internal::Working_points<TriangleMesh> points(tm);
    if constexpr(Stage_maps<Slots>::template has<Stage_maps<Slots>::Vertex_points>())
      points.use(maps.template slot<Stage_maps<Slots>::Vertex_points>().map);
    Error_code code = logged_check_input(tm, r, &message);
    if(code != OK) return finish(code, message);
    points.normalize();
    r.normalization_scale = points.scale();
    Working_maps work(tm);
    std::unique_ptr<Seamless_problem<TriangleMesh>> problem;
    code = start(tm, maps, work, space, y, r, &message, problem);
    write_stage_outputs(tm, maps, work);
    if(code != OK) return finish(code, message);
    // the layout ran on the face terms; hinge energies add the hinges (a denser pattern)
    if(needs_hinges() && m_options.optimize)
    {
      internal::Phase_log phase(m_options.log);
      phase.start("hinge terms");
      problem.reset(new Seamless_problem<TriangleMesh>(tm, space, true));
      r.space_seconds += phase.end(std::to_string(problem->hinge_count()) + " interior edges");
    }
    Eigen::VectorXd x;
    code = optimize(tm, *problem, work.cones, y, x, r);
    points.restore();
    if(code != OK && code != ERROR_FLIPPED_FACES) return finish(code, std::string("optimization: ") + r.newton.stop_reason);
    x *= points.scale();  // in the units of tm: total UV area = total surface area
    typedef typename boost::property_traits<CornerUVMap>::value_type Point_2;
    for(auto h : halfedges(tm))
    {
      if(is_border(h, tm)) continue;
      const std::size_t w = space.wedge(h);
      put(corner_uv, h, Point_2(x[Eigen::Index(2 * w)], x[Eigen::Index(2 * w + 1)]));
    }
    return finish(r.flipped_faces == 0 ? OK : ERROR_FLIPPED_FACES, "");
  }

  /// the first half of `parameterize()`: input check, features, field, matchings and cones,
  /// cut graph, seamless space and the start `y` (the initial layout, or the given start
  /// map's projection), every stage as in `parameterize()` (given maps read, results written
  /// to the output maps or the default ones). `y` is returned in the units of `tm`, i.e. for a
  /// `Seamless_problem` built on `tm` as it is after the call (the points are put back), for
  /// callers that run several energies from one start with `optimize()`.
  ///
  /// With `last` before `Start_stage::Layout` it stops after that stage (`y` is then empty,
  /// and `space` not built before `Start_stage::Space`): the field, cones and cut of a mesh
  /// without a layout.
  template <class Slots = typename Stage_maps<>::Slots_type>
  Error_code compute_start(TriangleMesh& tm, Seamless_space<TriangleMesh>& space, Eigen::VectorXd& y,
                           Parameterization_report& r, std::string* message = nullptr,
                           const Stage_maps<Slots>& maps = Stage_maps<Slots>(), Start_stage last = Start_stage::Layout)
  {
    std::string ignored;
    if(message == nullptr) message = &ignored;
    internal::Working_points<TriangleMesh> points(tm);
    if constexpr(Stage_maps<Slots>::template has<Stage_maps<Slots>::Vertex_points>())
      points.use(maps.template slot<Stage_maps<Slots>::Vertex_points>().map);
    Error_code code = logged_check_input(tm, r, message);
    if(code != OK) return code;
    points.normalize();
    r.normalization_scale = points.scale();
    Working_maps work(tm);
    std::unique_ptr<Seamless_problem<TriangleMesh>> problem;
    code = start(tm, maps, work, space, y, r, message, problem, last);
    write_stage_outputs(tm, maps, work);
    y *= points.scale();  // in the units of tm
    return code;
  }

  /// the second half of `parameterize()`: projected Newton on the energy (unless
  /// `options().optimize` is false), the global scale normalization (total UV area = total
  /// surface area), and the measures of the final map. Fills `report.newton`,
  /// `report.newton_timings`, `report.optimization_seconds`, `report.distortion`,
  /// `report.flipped_faces`, `report.wound_vertices` and `report.seam_residual`. Every stopping rule is relative: the
  /// iterations do not depend on the units of the mesh the problem was built on.
  /// \param tm the mesh the problem was built on
  /// \param problem built with hinges when `needs_hinges()`
  /// \param cone_index the cone indices (for the layout check)
  /// \param y the start (locally injective); on return the optimized unknowns
  /// \param x on return the scaled UVs of the wedges (`T y`, times the scale factor)
  /// \param report receives the statistics
  /// \return `OK`, the optimizer's error, or `ERROR_FLIPPED_FACES`
  template <class VertexIndexMap>
  Error_code optimize(const TriangleMesh& tm, const Seamless_problem<TriangleMesh>& problem, VertexIndexMap cone_index,
                      Eigen::VectorXd& y, Eigen::VectorXd& x, Parameterization_report& report)
  {
    const auto t0 = std::chrono::steady_clock::now();
    internal::Phase_log phase(m_options.log);
    if(m_options.optimize)
    {
      std::string detail;
      if(phase.enabled())
      {
        if constexpr(uses_options_energy)
          detail = std::string(internal::regularizer_name(m_options.regularizer)) +
                   (m_options.shear_weight > 0. ? " + " + internal::format("%g", m_options.shear_weight) + " shear" : std::string()) +
                   ", ";
        detail += std::to_string(problem.dimension()) + " unknowns, at most " +
                  std::to_string(m_options.newton.max_iterations) + " iterations";
      }
      phase.start("Newton", detail);
      Newton_timing_visitor visitor(m_options.progress);
      if constexpr(uses_options_energy)
      {
        if(m_options.regularizer == Regularizer::Smoothness)
        {
          // the smoothness energy is scale invariant and blind to the global scale; it is a
          // barrier (det J > 0) like the others
          CGAL_precondition(problem.hinge_count() > 0);
          report.newton = run_newton(problem, internal::smooth_pipeline_energy(m_options.shear_weight), y, visitor);
        }
        else
          report.newton = run_newton(problem, internal::pipeline_energy(m_options.regularizer, m_options.shear_weight), y, visitor);
      }
      else
        report.newton = run_newton(problem, m_energy, y, visitor);
      report.newton_timings = visitor.timings;
      report.optimization_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      phase.end(std::to_string(report.newton.iterations) + " iterations, stopped by " + report.newton.stop_reason +
                (report.newton.code != OK ? std::string(", failed: ") + get_error_message(report.newton.code) : std::string()));
      if(report.newton.code != OK) return report.newton.code;
    }
    phase.start("distortion measures");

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
      frames.push_back(problem.frame(i));
    }
    report.distortion = measure_distortion(J, areas, &frames);
    const Layout_check layout_check = check_layout(tm, problem, x, cone_index);
    report.flipped_faces = layout_check.flipped_faces;
    report.wound_vertices = layout_check.angle_sum_failures;
    report.seam_residual = problem.space().seam_residual(x);
    if(phase.enabled())
      phase.end(internal::format("theta %.2f, tau %.3f, k %.3f, ", report.distortion.theta_stats.mean,
                                 report.distortion.tau_stats.mean, report.distortion.k_stats.mean) +
                internal::flipped_faces_phrase(report.flipped_faces) +
                (report.wound_vertices > 0 ? ", " + std::to_string(report.wound_vertices) + " wound vertices" : std::string()));
    return report.flipped_faces == 0 ? OK : ERROR_FLIPPED_FACES;
  }

private:
  typedef typename boost::property_map<TriangleMesh, CGAL::dynamic_edge_property_t<bool>>::type Edge_bool_map;
  typedef typename boost::property_map<TriangleMesh, CGAL::dynamic_edge_property_t<int>>::type Edge_int_map;
  typedef typename boost::property_map<TriangleMesh, CGAL::dynamic_face_property_t<double>>::type Face_double_map;
  typedef typename boost::property_map<TriangleMesh, CGAL::dynamic_vertex_property_t<int>>::type Vertex_int_map;

  // the stages' results while the pipeline runs (temporary property maps of the mesh)
  struct Working_maps
  {
    explicit Working_maps(TriangleMesh& tm)
      : features(get(CGAL::dynamic_edge_property_t<bool>(), tm)), seams(get(CGAL::dynamic_edge_property_t<bool>(), tm)),
        matchings(get(CGAL::dynamic_edge_property_t<int>(), tm)), angles(get(CGAL::dynamic_face_property_t<double>(), tm)),
        cones(get(CGAL::dynamic_vertex_property_t<int>(), tm))
    {
      for(auto e : edges(tm)) { put(features, e, false); put(seams, e, false); put(matchings, e, 0); }
      for(auto f : faces(tm)) put(angles, f, 0.);
      for(auto v : vertices(tm)) put(cones, v, 0);
    }
    Edge_bool_map features, seams;
    Edge_int_map matchings;
    Face_double_map angles;
    Vertex_int_map cones;
    bool computed = false;  // whether the stages ran (the outputs are meaningful)
  };

  template <class E, class Visitor>
  Newton_report run_newton(const Seamless_problem<TriangleMesh>& problem, const E& energy, Eigen::VectorXd& y, Visitor& visitor)
  {
    Seamless_objective<TriangleMesh, E, Concurrency_tag> objective(problem, energy);
    Newton_optimizer<E, Solver_traits> newton(m_options.newton);
    if(!problem.space().is_restricted()) return newton.minimize(objective, y, visitor);
    // feature iso-lines: Newton in the subspace z, y = N z
    const Linear_subspace& subspace = problem.space().subspace();
    Subspace_problem<Seamless_objective<TriangleMesh, E, Concurrency_tag>> on_subspace(objective, subspace);
    Eigen::VectorXd z = subspace.z(y);
    const Newton_report report = newton.minimize(on_subspace, z, visitor);
    y = subspace.y(z);
    return report;
  }

  Error_code logged_check_input(const TriangleMesh& tm, Parameterization_report& r, std::string* message) const
  {
    internal::Phase_log phase(m_options.log);
    phase.start("input check");
    if(m_options.max_cone_index < 1 || m_options.max_cone_index > 3)
    {
      *message = "Parameterization_options::max_cone_index must be 1, 2 or 3 (it is " + std::to_string(m_options.max_cone_index) + ")";
      phase.end("failed: " + *message);
      return ERROR_WRONG_PARAMETER;
    }
    if(!(m_options.layout.untangling_mu > 0. && m_options.layout.untangling_mu < 1.))
    {
      *message = "Initial_layout_options::untangling_mu must be in (0, 1) (it is " + internal::format("%g", m_options.layout.untangling_mu) + ")";
      phase.end("failed: " + *message);
      return ERROR_WRONG_PARAMETER;
    }
    if(!(m_options.field.cone_merge_length >= 0.) || !std::isfinite(m_options.field.cone_merge_length) ||
       !(m_options.field.cone_merge_distance >= 0.) || !std::isfinite(m_options.field.cone_merge_distance))
    {
      *message = "Cross_field_options::cone_merge_distance and cone_merge_length must be finite and >= 0";
      phase.end("failed: " + *message);
      return ERROR_WRONG_PARAMETER;
    }
    const Error_code code = check_input(tm, message, &r.topology);
    if(code != OK) { phase.end("failed: " + *message); return code; }
    phase.end(std::to_string(r.topology.faces) + " faces, genus " + std::to_string(r.topology.genus) + ", " +
              std::to_string(r.topology.boundary_loops) + " boundary loops");
    return OK;
  }

  // copies a caller's map into a working map
  template <class Range, class From, class To>
  static void copy_map(const Range& range, From from, To to)
  {
    for(auto d : range) put(to, d, get(from, d));
  }

  // a stage's result to the caller's output map, or to the mesh's default map of that name
  template <std::size_t I, class Slots, class Range, class Value, class Working>
  static void write_output(TriangleMesh& tm, const Stage_maps<Slots>& maps, const Range& range, const char* name,
                           Working work)
  {
    typedef typename boost::range_value<Range>::type Descriptor;
    if constexpr(Stage_maps<Slots>::template has<I>())
    {
      if(maps.template is_output<I>()) copy_map(range, work, maps.template slot<I>().map);
    }
    else
    {
      auto named = tm.template add_property_map<Descriptor, Value>(name, Value()).first;
      copy_map(range, work, named);
    }
  }

  template <class Slots>
  void write_stage_outputs(TriangleMesh& tm, const Stage_maps<Slots>& maps, const Working_maps& w) const
  {
    if(!w.computed) return;
    typedef Stage_maps<Slots> M;
    write_output<M::Feature_edges, Slots, decltype(edges(tm)), bool>(tm, maps, edges(tm), "e:sharp", w.features);
    write_output<M::Frame_angles, Slots, decltype(faces(tm)), double>(tm, maps, faces(tm), "f:frame_angle", w.angles);
    write_output<M::Matchings, Slots, decltype(edges(tm)), int>(tm, maps, edges(tm), "e:matching", w.matchings);
    write_output<M::Cone_indices, Slots, decltype(vertices(tm)), int>(tm, maps, vertices(tm), "v:cone_index", w.cones);
    write_output<M::Seams, Slots, decltype(edges(tm)), bool>(tm, maps, edges(tm), "e:on_seam", w.seams);
  }

  // the stages up to the start y, on the points of tm as they are (normalized by the caller);
  // `problem` receives the face problem the start was checked on
  template <class Slots>
  Error_code start(TriangleMesh& tm, const Stage_maps<Slots>& maps, Working_maps& w, Seamless_space<TriangleMesh>& space,
                   Eigen::VectorXd& y, Parameterization_report& r, std::string* message,
                   std::unique_ptr<Seamless_problem<TriangleMesh>>& problem, Start_stage last = Start_stage::Layout)
  {
    typedef Stage_maps<Slots> M;
    const Parameterization_options& options = m_options;
    w.computed = true;
    const bool given_features = maps.template is_input<M::Feature_edges>();
    const bool given_field = maps.template is_input<M::Frame_angles>();
    const bool given_cones = maps.template is_input<M::Cone_indices>();
    const bool given_matchings = maps.template is_input<M::Matchings>();
    const bool given_seams = maps.template is_input<M::Seams>();
    const bool given_start = maps.template is_input<M::Start_uv>();
    // a start map without a field and seams brings its own: its seams, field, matchings and cones
    const bool field_from_start = given_start && !given_field && !given_seams;
    auto fail = [&](Error_code code, const std::string& what) {
      *message = std::string(get_error_message(code)) + ": " + what;
      return code;
    };
    if(given_matchings && !given_field && !field_from_start)
      return fail(ERROR_INVALID_FIELD, "given matchings need the field (frame angles) they belong to");

    internal::Phase_log phase(options.log);
    phase.start("sharp edges and cross field");
    std::size_t sharp_edges = 0;
    if constexpr(M::template has<M::Feature_edges>())
      if(given_features)
        for(auto e : edges(tm))
          if(get(maps.template slot<M::Feature_edges>().map, e)) { put(w.features, e, true); ++sharp_edges; }
    if(!given_features && options.align_to_features)
    {
      if(options.feature_edges != Feature_edges::User)
        sharp_edges = detect_sharp_edges(tm, options.feature_angle, w.features);
      const auto user = tm.template property_map<edge_descriptor, bool>("e:user_feature");
      if(user.second && options.feature_edges != Feature_edges::Detected)
        for(auto e : edges(tm))
          if(get(user.first, e) && !get(w.features, e))
          {
            put(w.features, e, true);
            ++sharp_edges;
          }
    }
    Cross_field_options fo = options.field;
    fo.align_to_features = options.align_to_features || given_features;
    if(options.boundary_iso_lines) fo.boundary_ear_corners = true;  // (ears on two iso-lines)
    Error_code code = OK;
    Map_start_report start_report;
    if(field_from_start)
    {
      if constexpr(M::template has<M::Start_uv>())
      {
        const auto uv = maps.template slot<M::Start_uv>().map;
        r.cut.seam_edges = seams_from_corner_uv(tm, uv, w.seams, 1e-9, &code, message);
        if(code != OK) return fail(code, *message);
        code = field_from_corner_uv(tm, uv, w.seams, w.angles, w.matchings, w.cones, 1e-6, &start_report.field, message);
        if(code != OK) { r.field_seconds = phase.end("failed: " + *message); return code; }
        r.field.cones = start_report.field.cones;
        r.field.index_sum = start_report.field.index_sum;
        r.field_seconds = phase.end("from the start map: " + std::to_string(r.cut.seam_edges) + " seam edges, " +
                                    std::to_string(r.field.cones) + " cones");
      }
    }
    else
    {
      if(given_field)
      {
        if constexpr(M::template has<M::Frame_angles>())
          for(auto f : faces(tm))
          {
            const double a = get(maps.template slot<M::Frame_angles>().map, f);
            if(!std::isfinite(a)) { phase.end("failed"); return fail(ERROR_INVALID_FIELD, "a frame angle is not finite"); }
            put(w.angles, f, a);
          }
      }
      else if(given_cones)
      {
        if constexpr(M::template has<M::Cone_indices>())
          code = compute_cross_field_with_cones(tm, maps.template slot<M::Cone_indices>().map, w.angles, fo, &r.field, message);
        if(code != OK) { r.field_seconds = phase.end("failed: " + *message); return code; }
      }
      else
      {
        code = compute_cross_field(tm, w.features, w.angles, fo, &r.field);
        if(code != OK) { r.field_seconds = phase.end("failed"); return fail(code, "the cross field solve failed"); }
      }
      r.field_seconds = phase.end(given_field ? std::string("given") :
                                  std::to_string(sharp_edges) + " sharp edges, " + std::to_string(r.field.constrained_faces) +
                                  " constrained faces" + (given_cones ? ", with the given cones" : ""));
      phase.start("matchings and cones");
      if(given_matchings)
      {
        // the caller's matchings (not the rounding of the field), and the cones they make
        if constexpr(M::template has<M::Matchings>())
          for(auto e : edges(tm))
            put(w.matchings, e, ((int(get(maps.template slot<M::Matchings>().map, e)) % 4) + 4) % 4);
        code = compute_cone_indices(tm, w.angles, w.matchings, w.cones, &r.field);
        if(code != OK)
        {
          phase.end("failed");
          return fail(code, "the given matchings make a cone of index 4 or more (2 or more on the boundary): a cone angle <= 0");
        }
      }
      else  // given cones are kept as they are (no cancellation, no index limit)
      {
        code = compute_matchings_and_cones(tm, w.angles, w.matchings, w.cones, &r.field, options.cancel_adjacent_cones && !given_cones,
                                           given_cones ? 3 : options.max_cone_index);
        if(code != OK)
        {
          phase.end("failed");
          return fail(code, "the matchings and cones could not be computed");
        }
      }
      std::string merged;
      // merge_nearby_cones() runs on the normalized points: the length in the input's units
      // divided by the scale
      const double merge_length = r.normalization_scale > 0. ? options.field.cone_merge_length / r.normalization_scale : 0.;
      if(!given_matchings && !given_cones && (options.field.cone_merge_distance > 0. || merge_length > 0.))
      {
        Cone_merge_report mr;
        code = merge_nearby_cones(tm, w.angles, w.matchings, w.cones, w.features, options.field.cone_merge_distance, &mr,
                                  merge_length);
        if(code != OK) { phase.end("failed"); return fail(code, "the merge of nearby cones failed"); }
        r.field.cones = mr.cones_after;
        r.field.merged_cone_pairs = mr.merged_pairs;
        merged = ", " + std::to_string(mr.merged_pairs) + " nearby pairs merged";
      }
      r.field_seconds += phase.end(std::to_string(r.field.cones) + " cones" + (given_matchings ? " (of the given matchings)" : "") + merged);
      if constexpr(M::template has<M::Cone_indices>())
        if(given_cones)
          for(auto v : vertices(tm))
            if(get(w.cones, v) != int(get(maps.template slot<M::Cone_indices>().map, v)))
              return fail(ERROR_INVALID_CONES, "the field has index " + std::to_string(get(w.cones, v)) + " at vertex " +
                                                   std::to_string(std::size_t(v)) + " where " +
                                                   std::to_string(int(get(maps.template slot<M::Cone_indices>().map, v))) +
                                                   " is given");
    }

    if(last == Start_stage::Field) return OK;
    phase.start("cut graph");
    if(given_seams)
    {
      if constexpr(M::template has<M::Seams>())
      {
        r.cut = Cut_graph_statistics();
        for(auto e : edges(tm))
        {
          const bool s = get(maps.template slot<M::Seams>().map, e) && !is_border(e, tm);
          put(w.seams, e, s);
          r.cut.seam_edges += s;
        }
      }
      r.cut_seconds = phase.end(std::to_string(r.cut.seam_edges) + " seam edges (given)");
    }
    else if(field_from_start)
      r.cut_seconds = phase.end(std::to_string(r.cut.seam_edges) + " seam edges (of the start map)");
    else
    {
      compute_cut_graph(tm, w.cones, w.features, w.seams, &r.cut);
      r.cut_seconds = phase.end(std::to_string(r.cut.seam_edges) + " seam edges");
    }

    if(last == Start_stage::Cut) return OK;
    phase.start("seamless space");
    code = space.build(tm, w.seams, w.angles, w.matchings);
    if(code != OK)
    {
      *message = space.message();
      r.space_seconds = phase.end("failed: " + *message);
      if(given_seams || field_from_start) return fail(ERROR_INVALID_CUT, *message);
      return code;
    }
    r.seam_wedges = space.wedge_count();
    if(last == Start_stage::Space)
    {
      r.space_seconds = phase.end(std::to_string(r.seam_wedges) + " UV corners, " + std::to_string(2 * space.free_count()) +
                                  " unknowns");
      return OK;
    }
    problem.reset(new Seamless_problem<TriangleMesh>(tm, space));
    r.space_seconds = phase.end(std::to_string(r.seam_wedges) + " UV corners, " + std::to_string(problem->dimension()) +
                                " unknowns");
    // the edges made iso-lines: the feature edges (feature_iso_lines) and the boundary edges
    // (boundary_iso_lines, for quad meshes: a boundary that is not an iso-line cannot be one of
    // the quads' edges); the release rules below are the same for both
    std::optional<Edge_bool_map> iso_features;
    std::size_t border_edges = 0;
    if(options.boundary_iso_lines && fo.align_to_boundary)
      for(auto e : edges(tm)) border_edges += is_border(e, tm) ? 1 : 0;
    const bool iso_sharp = options.feature_iso_lines && fo.align_to_features && sharp_edges > 0;
    if((iso_sharp || border_edges > 0) && !given_start && !field_from_start)
    {
      phase.start("feature iso-lines");
      iso_features.emplace(get(CGAL::dynamic_edge_property_t<bool>(), tm));
      for(auto e : edges(tm))
        put(*iso_features, e, (iso_sharp && bool(get(w.features, e))) || (border_edges > 0 && is_border(e, tm)));
      Linear_subspace subspace;
      compute_iso_line_subspace(tm, *problem, *iso_features, subspace, &r.iso_lines, 30., options.boundary_iso_lines);
      space.restrict_to(std::move(subspace));
      r.space_seconds += phase.end(std::to_string(r.iso_lines.constrained_edges) + " of " +
                                   std::to_string(r.iso_lines.feature_edges) + " feature edges, " +
                                   std::to_string(space.subspace().dimension()) + " unknowns left" +
                                   (r.iso_lines.message.empty() ? std::string() : "; " + r.iso_lines.message));
    }

    if(given_start)
    {
      phase.start("start map");
      if constexpr(M::template has<M::Start_uv>())
        code = project_to_seamless_space(space, tm, maps.template slot<M::Start_uv>().map, y, &r.start_map, message);
      if(code != OK) { r.layout_seconds = phase.end("failed: " + *message); return code; }
      // the given UVs are in the units of the input; the points are normalized
      y /= r.normalization_scale;
      // and scaled to the surface's area (the energies that are not scale invariant then start
      // at the scale of the result, whatever the units of the given map, e.g. [0, 1]^2)
      {
        const Eigen::VectorXd x0 = problem->x(y);
        double uv_area = 0.;
        for(std::size_t i = 0; i < problem->face_count(); ++i)
          uv_area += problem->triangle(i).area() * problem->jacobian(i, x0).determinant();
        if(uv_area > 0. && std::isfinite(uv_area)) y *= std::sqrt(problem->total_area() / uv_area);
      }
      const std::size_t flipped = count_flipped_faces(*problem, problem->x(y));
      r.layout.flipped_after_untangling = flipped;
      r.layout_seconds = phase.end(internal::format("projection residual %.3g, ", r.start_map.residual) +
                                   internal::flipped_faces_phrase(flipped));
      if(flipped > 0)
        return fail(ERROR_INVALID_START_MAP, internal::flipped_faces_phrase(flipped) + " in the start map (after its projection onto the seamless maps)");
      return OK;
    }

    phase.start("initial layout");
    Initial_layout_options lo = options.layout;
    if(!lo.log && options.log)
      lo.log = [&options](const std::string& line) { options.log("initial layout: " + line); };
    // With feature iso-lines, a layout that stays tangled releases them: first the feature
    // edges near the faces left flipped, then all of them (the field stays aligned); reported
    // in Iso_line_report::released_for_layout. The attempts with iso-lines get fewer
    // untangling rounds (none, then 30): the Poisson layout with stiffening is flip-free on the
    // CAD meshes tried; where it is not (spurious sharp edges of organic meshes, bull.off), many
    // rounds cost more than they save.
    for(int attempt = 0;; ++attempt)
    {
      Initial_layout_options la = lo;
      if(space.is_restricted())
      {
        la.max_untangling_rounds = (std::min)(lo.max_untangling_rounds, attempt == 0 ? 0 : 30);
        // the first attempt releases the iso-lines near what the stiffening leaves flipped
        // rather than untangle it: on the shared meshes its global untangling never succeeded
        // (horse.ply: 5 flipped faces at a cone became 1932, 14995, ..., 19 in 5 rounds, 4 s each;
        // spot_low_resolution.obj: 5 rounds), and the stiffening stops once it stalls
        if(attempt == 0) la.stiffening_patience = lo.stiffening_patience > 0 ? lo.stiffening_patience : 3;
      }
      code = compute_initial_layout<TriangleMesh, Solver_traits>(*problem, y, la, &r.layout);
      if(code != ERROR_FLIPPED_FACES || !space.is_restricted()) break;
      const std::size_t features = r.iso_lines.feature_edges, constrained = r.iso_lines.constrained_edges;
      if(!iso_features)
      {
        iso_features.emplace(get(CGAL::dynamic_edge_property_t<bool>(), tm));
        for(auto e : edges(tm)) put(*iso_features, e, bool(get(w.features, e)));
      }
      std::size_t released = 0;
      if(attempt == 0)
        released = internal::release_features_near_flipped_faces(tm, *problem, problem->x(y), *iso_features, 2);
      // flipped faces everywhere (cheese.off: 8632 of 8657 near them): all at once, the
      // unrestricted layout is cheaper than one in a small subspace (less than 10% kept)
      if(released == 0 || attempt > 0 || 10 * (constrained - (std::min)(released, constrained)) < constrained)
      {
        space.restrict_to(Linear_subspace());
        r.iso_lines = Iso_line_report();
        r.iso_lines.feature_edges = features;
        r.iso_lines.released_for_layout = features;
        r.iso_lines.message = "no locally injective layout with the feature iso-lines: all released (the field stays aligned)";
      }
      else
      {
        Linear_subspace subspace;
        const std::size_t before = r.iso_lines.released_for_layout;
        compute_iso_line_subspace(tm, *problem, *iso_features, subspace, &r.iso_lines, 30., options.boundary_iso_lines);
        space.restrict_to(std::move(subspace));
        r.iso_lines.feature_edges = features;
        r.iso_lines.released_for_layout = before + released;
        r.iso_lines.message += std::string(r.iso_lines.message.empty() ? "" : "; ") + std::to_string(released) +
                               " feature edges near the faces the layout left flipped released";
      }
      if(options.log)
        options.log("initial layout: " + std::to_string(constrained - r.iso_lines.constrained_edges) +
                    " iso-line edges released, " + std::to_string(r.iso_lines.constrained_edges) + " kept; again");
    }
    const std::string rounds = " after " + std::to_string(r.layout.stiffening_rounds) + " stiffening and " +
                               std::to_string(r.layout.untangling_rounds) + " untangling rounds";
    r.layout_seconds = phase.end(code == OK ? internal::flipped_faces_phrase(0) + rounds
                                            : std::string("failed: ") + get_error_message(code));
    if(code != OK) *message = "no locally injective initial layout was found";
    return code;
  }

  Parameterization_options m_options;
  Energy_type m_energy;
};

} // namespace Shear_seamless_parameterization
} // namespace CGAL

#endif // CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_SHEAR_SEAMLESS_PARAMETERIZER_3_H
