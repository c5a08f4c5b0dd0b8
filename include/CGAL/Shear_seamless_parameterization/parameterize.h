// Copyright (c) 2026 The Shear_seamless_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Shear_seamless_parameterization team

#ifndef CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_PARAMETERIZE_H
#define CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_PARAMETERIZE_H

#include <CGAL/Shear_seamless_parameterization/Shear_seamless_parameterizer_3.h>
#include <CGAL/Shear_seamless_parameterization/Stage_maps.h>

#include <string>

namespace CGAL {
namespace Shear_seamless_parameterization {

/// \ingroup PkgShearSeamlessParameterizationOptimizer
/// The first half of `parameterize()`: input check, sharp edges, cross field, matchings and
/// cones, cut graph, seamless space and the initial locally injective layout `y` of it. The
/// property maps `"e:sharp"`, `"f:frame_angle"`, `"e:matching"`, `"v:cone_index"` and
/// `"e:on_seam"` of `tm` are written. Fills the report's topology, field, cut, layout, the
/// normalization scale and the times of these phases; logs the phases to `options.log`.
///
/// After the input check, every phase runs on the normalized mesh (the points of `tm`, moved
/// for the duration of the call so that the centre of their bounding box is the origin and
/// the total area is 1, and put back bit for bit before it returns): the cones, the cut and
/// the layout do not depend on the units or the position of the input. `y` is returned in
/// the units of `tm` (the normalized layout times `r.normalization_scale`), i.e. for a
/// `Seamless_problem` built on `tm` as it is after the call.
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
  Shear_seamless_parameterizer_3<SurfaceMesh> parameterizer(options);
  return parameterizer.compute_start(tm, space, y, r, message);
}

/// \ingroup PkgShearSeamlessParameterizationOptimizer
/// The second half of `parameterize()`, for callers that run several energies from one
/// initial layout (the benchmark of the paper's tables): projected Newton on eq. 13 with the
/// energy of `options` (unless `options.optimize` is false), the global scale normalization
/// (total UV area = total surface area), and the measures of the final map. Fills
/// `report.newton`, `report.optimization_seconds`, `report.distortion`,
/// `report.flipped_faces`, `report.wound_vertices` and `report.seam_residual`; logs the Newton and measure phases to
/// `options.log`. Every stopping rule of the optimizer is relative, so the iterations do not
/// depend on the units of the mesh the problem was built on (up to round-off).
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
  Shear_seamless_parameterizer_3<SurfaceMesh> parameterizer(options);
  return parameterizer.optimize(tm, problem, cone_index, y, x, report);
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
///
/// The result does not depend on the units or the position of the mesh: after the input
/// check, the pipeline runs on normalized points (bounding box centred at the origin, total
/// area 1): the points of `tm` are moved in place for the duration of the call and put back
/// bit for bit before it returns, also on errors and exceptions; whoever reads `tm`'s points
/// meanwhile (the `log` and `progress` callbacks included) sees the normalized ones, every tolerance is relative, and the UVs are returned
/// in the units of `tm` (total UV area = total surface area). Scaling the mesh by any factor
/// in [1e-100, 1e100] or translating it gives the same cones, iterations and distortion (to
/// round-off) and UVs scaled by the same factor.
/// \tparam SurfaceMesh a `CGAL::Surface_mesh` over a Cartesian kernel with `double` coordinates
/// \tparam CornerUVMap a `WritablePropertyMap` from halfedges to a 2D point type with a `(x, y)` constructor
/// \return `OK` or the first error; the report says more
template <class SurfaceMesh, class CornerUVMap>
Error_code parameterize(SurfaceMesh& tm, CornerUVMap corner_uv,
                        const Parameterization_options& options = Parameterization_options(),
                        Parameterization_report* report = nullptr)
{
  Shear_seamless_parameterizer_3<SurfaceMesh> parameterizer(options);
  return parameterizer.parameterize(tm, corner_uv, Stage_maps<>(), report);
}

/// \ingroup PkgShearSeamlessParameterizationOptimizer
/// `parameterize()` with the caller's property maps for the stages (`Stage_maps`: given
/// feature edges, field, cones, matchings, seams or start UVs are read and their stages
/// skipped; results go to the maps marked `Map_use::Output`, the others to the default maps).
template <class SurfaceMesh, class CornerUVMap, class Slots>
Error_code parameterize(SurfaceMesh& tm, CornerUVMap corner_uv, const Stage_maps<Slots>& maps,
                        const Parameterization_options& options = Parameterization_options(),
                        Parameterization_report* report = nullptr)
{
  Shear_seamless_parameterizer_3<SurfaceMesh> parameterizer(options);
  return parameterizer.parameterize(tm, corner_uv, maps, report);
}

} // namespace Shear_seamless_parameterization
} // namespace CGAL

#endif // CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_PARAMETERIZE_H
