// Copyright (c) 2026 The Shear_seamless_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Shear_seamless_parameterization team

#ifndef CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_PARAMETERIZATION_OPTIONS_H
#define CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_PARAMETERIZATION_OPTIONS_H

#include <CGAL/Shear_seamless_parameterization/Cross_field.h>
#include <CGAL/Shear_seamless_parameterization/Cut_graph.h>
#include <CGAL/Shear_seamless_parameterization/Error_code.h>
#include <CGAL/Shear_seamless_parameterization/Feature_iso_lines.h>
#include <CGAL/Shear_seamless_parameterization/Initial_layout.h>
#include <CGAL/Shear_seamless_parameterization/Map_from_corner_uv.h>
#include <CGAL/Shear_seamless_parameterization/Newton_optimizer.h>
#include <CGAL/Shear_seamless_parameterization/Newton_visitor.h>
#include <CGAL/Shear_seamless_parameterization/check_input.h>
#include <CGAL/Shear_seamless_parameterization/distortion.h>

#include <functional>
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
/// Which edges the cross field is aligned with (with `Parameterization_options::align_to_features`).
enum class Feature_edges
{
  Detected,          ///< the sharp edges found by `detect_sharp_edges()`
  User,              ///< the edges marked `true` in the edge property map `"e:user_feature"` of the mesh
                     ///< (`read_triangle_mesh()` fills it from OBJ `l` polylines)
  Detected_and_user  ///< both (the default; without an `"e:user_feature"` map, the detected ones)
};

/// \ingroup PkgShearSeamlessParameterizationOptimizer
/// Options of `parameterize()` and `Shear_seamless_parameterizer_3`.
struct Parameterization_options
{
  Regularizer regularizer = Regularizer::Symmetric_Dirichlet;  ///< `E_reg`
  double shear_weight = 10.;        ///< `lambda` of eq. 13; 0 switches the shear term off
  bool align_to_features = true;    ///< align the field with sharp edges
  double feature_angle = 60.;       ///< dihedral angle (degrees) above which an edge is sharp
  Feature_edges feature_edges = Feature_edges::Detected_and_user;  ///< which edges are features
  /// map the feature edges to iso-lines (u or v constant along each, exactly: constraints of the
  /// seamless space, `compute_iso_line_subspace()`; paper, Figs. 9-10) where the mesh has
  /// feature edges; needs the field aligned with them (`align_to_features`). When no locally
  /// injective initial layout is found with them, the feature edges near the faces left
  /// flipped are released, then, if needed, all (`Iso_line_report::released_for_layout`).
  /// False: the field is aligned, the map free.
  bool feature_iso_lines = true;
  /// whether the boundary edges are iso-lines of the map too (u or v constant along each, by
  /// the same constraints and release rules as `feature_iso_lines`; needs the field aligned with
  /// the boundary, `Cross_field_options::align_to_boundary`): what a quad mesh needs, whose
  /// boundary must be made of quad edges (`ssp_parameterize --quads` turns it on).
  bool boundary_iso_lines = false;
  bool cancel_adjacent_cones = true;  ///< cancel adjacent cones of opposite signs
  /// the largest index (in quarter turns) an interior cone of the computed field may have: 3 (a
  /// cone angle of pi/2, at spikes whose angle sum is near it) is the most a layout realizes;
  /// a quad mesh needs 2, since a cone of index 3 would be a quad vertex of valence 1, which no
  /// polygon mesh holds (`ssp_parameterize --quads` sets it); with 2, an index 2 at a vertex of
  /// angle sum >= 3 pi/2 is lowered to 1 as well (a quad vertex of valence 2 at a flat vertex has
  /// two corners of 180 degrees). The excess moves to neighbours
  /// (`compute_matchings_and_cones()`); given cones and matchings, and the cones of a start map,
  /// are not changed. 1 to 3, else `parameterize()` returns `ERROR_WRONG_PARAMETER`.
  int max_cone_index = 3;
  bool optimize = true;             ///< false: stop after the initial layout
  Cross_field_options field;        ///< cross field options
  Initial_layout_options layout;    ///< initial layout options
  /// optimizer options; the pipeline changes six defaults: `energy_tolerance` 1e-6,
  /// `projection` `Preconditioned_exact` and `max_step_growth` 16 (measured on the shared
  /// meshes: 2-5x fewer iterations to the same energy than projected Newton with clamped
  /// eigenvalues, issue 12); with it, the preconditioner is projected with absolute eigenvalues
  /// for the scale-invariant energies (MIPS, smoothness) and clamped for symmetric Dirichlet
  /// (`Newton_options::scale_invariant_cg_preconditioner`, `cg_preconditioner`); and
  /// `shrink_cut_steps` (a step cut by the injective bound is halved on while the energy
  /// decreases: on 22 shared meshes, max iterations 32 -> 29 iso + shear, 47 -> 42 MIPS + shear);
  /// and `cg_negative_curvature_extension` 4 (a second direction along the negative curvature
  /// the conjugate gradients meet: on the 28 shared meshes, max iterations 28 -> 20 iso + shear,
  /// 53 -> 47 MIPS + shear)
  Newton_options newton;
  /// called after every Newton iteration (may be empty); return false to stop
  std::function<bool(const Newton_iteration&)> progress;
  /// progress log of the phases (may be empty), for long runs: called with one short line
  /// (no newline) when each phase starts (`"cut graph ..."`) and when it ends, with what it
  /// found and its time (`"cut graph: 812 seam edges (0.021 s)"`). The phases, in order:
  /// `input check`, `sharp edges and cross field`, `matchings and cones`, `cut graph`,
  /// `seamless space`, `feature iso-lines` (with feature edges and `feature_iso_lines`),
  /// `initial layout` (with one line per Poisson solve, stiffening round and
  /// untangling round, prefixed `"initial layout: "`, unless `layout.log` is set, and a line
  /// `"initial layout: N iso-line edges released, M kept; again"` before each new attempt
  /// when feature iso-lines are released), `hinge
  /// terms` (smoothness only), `Newton` (not with `optimize == false`) and `distortion
  /// measures`. `compute_seamless_start()` and `optimize_and_measure()` log their phases too.
  std::function<void(const std::string&)> log;

  Parameterization_options()
  {
    newton.energy_tolerance = 1e-6;
    newton.projection = Hessian_projection::Preconditioned_exact;
    newton.max_step_growth = 16.;
    newton.shrink_cut_steps = true;
    newton.cg_negative_curvature_extension = 4.;
  }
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
  Iso_line_report iso_lines;            ///< feature edges made iso-lines (`Parameterization_options::feature_iso_lines`)
  Initial_layout_statistics layout;     ///< initial layout
  /// the projection of a given start map onto the seamless maps (with `Stage_maps::start_uv_map()`)
  Map_projection_report start_map;
  Newton_report newton;                 ///< optimization
  Newton_timings newton_timings;        ///< the times of the optimizer's phases (analysis, per iteration)
  Distortion_report distortion;         ///< of the final map, scaled to the surface area
  /// the unit of length of the normalized points (moved in place) the pipeline ran on, in the units
  /// of the input (the square root of its total area; 1 until the input check passed). The
  /// gradient norms of `newton.history` are in the normalized units.
  double normalization_scale = 1.;
  std::size_t flipped_faces = 0;        ///< of the final map (exact predicate)
  /// interior vertices of the final map whose UV angle sum is not the cone angle
  /// `2 pi (1 - index/4)` of the field but differs from it by whole turns (`check_layout()`'s
  /// `angle_sum_failures`): no face is flipped there, yet the map is not locally injective, the
  /// one-ring wraps around the vertex once more or once less than the field says (the foldover-free
  /// optimization keeps what the initial layout made). 0 on the shared and the demo meshes with
  /// the default options, and on the 28 shared meshes with those for quads (cheese.off had 2
  /// there, a cone and an ordinary vertex nearby that traded a full turn, until design note
  /// 51; the demo meshes were not all run with them); man.off with
  /// `Initial_layout_options::untangling_mu` = 0.1 has some (design note 47).
  std::size_t wound_vertices = 0;
  double seam_residual = 0.;            ///< of the final map
  double field_seconds = 0.;            ///< sharp edges, field, matchings and cones
  double cut_seconds = 0.;              ///< cut graph
  double space_seconds = 0.;            ///< seamless space and problem set-up
  double layout_seconds = 0.;           ///< initial layout
  double optimization_seconds = 0.;     ///< Newton
  double total_seconds = 0.;            ///< everything
};

namespace internal {

inline const char* regularizer_name(Regularizer r)
{
  switch(r)
  {
    case Regularizer::Symmetric_Dirichlet: return "iso";
    case Regularizer::MIPS: return "MIPS";
    case Regularizer::Frame_alignment: return "frame";
    case Regularizer::Smoothness: return "smooth";
  }
  return "";
}

} // namespace internal

} // namespace Shear_seamless_parameterization
} // namespace CGAL

#endif // CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_PARAMETERIZATION_OPTIONS_H
