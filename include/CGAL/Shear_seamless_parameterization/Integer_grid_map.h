// Copyright (c) 2026 The Shear_seamless_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Shear_seamless_parameterization team

#ifndef CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_INTEGER_GRID_MAP_H
#define CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_INTEGER_GRID_MAP_H

#include <CGAL/Shear_seamless_parameterization/Initial_layout.h>
#include <CGAL/Shear_seamless_parameterization/Parameterization_options.h>
#include <CGAL/Shear_seamless_parameterization/Triangle_jacobian.h>
#include <CGAL/Shear_seamless_parameterization/Integer_grid_optimization.h>
#include <CGAL/Shear_seamless_parameterization/Quad_extraction.h>
#include <CGAL/Shear_seamless_parameterization/Quad_quality.h>
#include <CGAL/Shear_seamless_parameterization/Quad_relaxation.h>
#include <CGAL/Shear_seamless_parameterization/Seamless_space.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <complex>
#ifdef CGAL_SSP_QUAD_DEBUG
#include <iostream>
#endif
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Shear_seamless_parameterization {

/// \ingroup PkgShearSeamlessParameterizationQuads
/// options of `compute_integer_grid_map()`.
struct Integer_grid_options
{
  /// the target quad edge length `h` in the units of the mesh (one UV unit of the integer-grid
  /// map is `h` on the surface, for a seamless map whose UV area equals the surface area, as
  /// the pipeline writes it); if `<= 0`, `h = sqrt(UV area / target_quads)`
  double quad_size = 0.;
  /// the number of quads aimed at when `quad_size <= 0`
  std::size_t target_quads = 1000;
  /// whether boundary edges (those within 20 degrees of a UV axis) are put on integer iso-lines
  bool boundary_on_iso_lines = true;
  /// whether an unknown is rounded to a farther integer (at most 2 away from the one it would
  /// get: the nearest, or its other neighbour for a separated cone) when that one makes
  /// a face degenerate or clockwise by the integers alone (two corners on one grid point,
  /// three corners on one iso-line, or a triangle of cones turned over: no injective map has
  /// such integers), or puts two integer-pinned neighbours of a vertex that is no cone on one
  /// grid point (across a seam through that vertex too), the wedge the seamless space pins
  /// (at the global translation) counting as pinned; the rounding moves (`max_rounding_moves`)
  /// then take no move that such a check refuses
  bool consistent_rounding = true;
  /// when the rounded map flips a triangle (or a constraint cannot be made integral), the
  /// quantization is redone with `h` times `refinement_factor`, at most this many times (8:
  /// down to 0.1 `h`, about 100 times the quads asked for; on a mesh whose cones are too close
  /// for the coarse grids a valid quad mesh with many quads is preferred to none: beetle.off,
  /// boot.obj and mech-holes-shark.off at 1000 quads, valid at the 7th to 9th grid)
  int max_refinements = 8;
  /// the factor of `h` for each refinement
  double refinement_factor = 0.75;
  /// weight of the bi-Laplacian of the displacement (the rounded map minus the scaled input),
  /// relative to the first quad size squared, beside its Dirichlet energy in the quantization's
  /// quadratic (0: Dirichlet alone). The Dirichlet energy's response to a point moved by
  /// rounding decays like log r: on a mesh much finer than the grid, a cone's neighbours stay
  /// behind while the cone moves up to half a grid unit, and their triangles flip; the
  /// bi-Laplacian's (r^2 log r) carries a neighbourhood along nearly rigidly. Its Laplacian is
  /// taken per vertex of the uncut mesh (the faces' differences carried over the seams by
  /// their rotations), at the interior vertices that are no cones. The term is made once per
  /// call with the first quad size (the factorization serves every refinement): a run at a
  /// refined size given as `quad_size` weighs it less
  double displacement_smoothness = 0.;
  /// when no grid size gives a valid map (and the untangling does not either), the whole
  /// quantization is redone with `displacement_smoothness` this value (0: not redone). Not the
  /// first choice for its cost: the bi-Laplacian's wider stencil makes the quantization 2-5
  /// times slower (refined_elephant.off, 89k faces: refused with the Dirichlet energy alone, 68
  /// wound vertices after the untangling; valid with 0.1 at the 7th grid)
  double fallback_displacement_smoothness = 0.1;
  /// when the rounded map flips triangles, at most this many *rounding moves* before the
  /// stiffening: one fixed integer changed by +-1 at a time (the set of fixed unknowns kept),
  /// among the `rounding_candidates` the gradient of a penalty on thin and flipped faces names,
  /// taken when it lowers the number of non-positive faces (or keeps it and lowers the
  /// penalty); 0: the greedy rounding's integers as they are
  int max_rounding_moves = 100;
  /// the integers tried per rounding move (see `max_rounding_moves`; at least 1)
  int rounding_candidates = 8;
  /// when the map with the integers fixed flips triangles, the flipped faces' weight in the
  /// Dirichlet energy is multiplied by `stiffening_factor` and the map solved again, at most
  /// this many times, before a refinement (the round with the fewest flipped faces is kept)
  int max_stiffening_rounds = 4;
  /// the factor of a flipped face's weight in each stiffening round
  double stiffening_factor = 8.;
  /// when the map still flips triangles after the stiffening, it is untangled with the integers
  /// fixed (the barrier-free energy of the initial layout, `Initial_layout_options`), at most
  /// this many rounds (0: no untangling), before a refinement
  int max_untangling_rounds = 30;
  /// when the rounded map flips triangles after the stiffening, the map is first carried from
  /// the (injective) input to the rounded integers by a homotopy that never flips a triangle:
  /// the integers' values move on the straight line from the input's, each step (an
  /// infeasible-start Newton step of the pipeline's energy) as far as no triangle flips, then
  /// `homotopy_iterations` Newton iterations with the values of that step fixed; at most this
  /// many steps (0: no homotopy, the default: it reaches the integers only where the rounding
  /// allows an injective map, and then at the cost of several Newton runs per attempt)
  int max_homotopy_steps = 0;
  /// Newton iterations after each step of the homotopy but the last (which gets
  /// `optimization.max_iterations`, at least `homotopy_iterations`)
  int homotopy_iterations = 4;
  /// the re-optimization of the rounded map with the integers fixed (the pipeline's energy, the
  /// foldover-free Newton: `reoptimize_integer_grid_map()`); `optimization.max_iterations = 0`
  /// writes the rounded map as it is
  Integer_grid_optimization_options optimization;
  /// the relaxation of the quads with a folded corner after the extraction
  /// (`relax_folded_quads()`, by `quad_mesh_from_seamless_map()`); `relaxation.max_rounds = 0`
  /// keeps every quad vertex at its integer point of the map
  Quad_relaxation_options relaxation;
};

/// \ingroup PkgShearSeamlessParameterizationQuads
/// what `compute_integer_grid_map()` did.
struct Integer_grid_report
{
  bool ok = false;                 ///< an integer-grid map without flipped triangles was written
  std::string message;             ///< a sentence naming the problem (empty on success)
  double quad_size = 0.;           ///< the `h` of the map written (the last one tried on failure)
  int attempts = 0;                ///< quantizations run (1 + refinements)
  std::size_t constraints = 0;     ///< distinct integer constraints (real rows: seam translations, cone points, boundary lines)
  std::size_t rounded = 0;         ///< integer unknowns rounded and fixed, in the greedy order
  std::size_t implied = 0;         ///< constraints made integral by the rounded unknowns (all but the unsatisfiable ones)
  std::size_t unsatisfiable = 0;   ///< dependent constraints left non-integral by the fixed ones
  std::size_t consistent_roundings = 0;  ///< unknowns rounded to a farther integer by `Integer_grid_options::consistent_rounding` (last pass)
  std::size_t repairs = 0;         ///< cones rounded to their other neighbour so as not to share a grid point with an adjacent cone
  int rounding_moves = 0;          ///< integers changed by +-1 after the greedy rounding of the last quantization (`Integer_grid_options::max_rounding_moves`)
  std::size_t cones = 0;           ///< cone vertices (from the UV angle sums)
  std::size_t unaligned_boundary_edges = 0;  ///< boundary edges more than 20 degrees from a UV axis (not constrained)
  double max_rounding = 0.;        ///< the largest distance to its integer of a constraint when it was fixed
  double mean_displacement = 0.;   ///< mean distance (grid units) between the wedges of the map written and of the scaled input
  std::size_t flipped_faces = 0;   ///< faces with non-positive UV orientation in the last quantization
  std::size_t wound_vertices = 0;  ///< interior vertices whose UV angle sum differs from the input's by full turns (a map refused for it)
  int stiffening_rounds = 0;       ///< stiffening rounds of the last quantization (see `Integer_grid_options::max_stiffening_rounds`)
  int untangling_rounds = 0;       ///< untangling rounds of the last quantization (see `Integer_grid_options::max_untangling_rounds`)
  bool smoothness_fallback = false;  ///< the map written (or the last failure) is of the quantization redone with `Integer_grid_options::fallback_displacement_smoothness` (`attempts` are then that pass's)
  int first_pass_attempts = 0;     ///< with `smoothness_fallback`: the quantizations of the first pass, which failed
  bool untangled = false;          ///< whether the map written was untangled (it flipped after the stiffening)
  int homotopy_steps = 0;          ///< steps of the homotopy of the last quantization (`Integer_grid_options::max_homotopy_steps`)
  bool continued = false;          ///< whether the map written came from the homotopy (it flipped after the stiffening)
  Integer_grid_optimization_report optimization;  ///< the re-optimization with the integers fixed
  Quad_relaxation_report relaxation;  ///< the relaxation of the folded quads (by `quad_mesh_from_seamless_map()`)
  /// quad vertices whose valence is not their cone's (`count_valences_off_cones()` with
  /// `"v:cone_index"`, by `quad_mesh_from_seamless_map()`): 0 but where the map winds vertices
  std::size_t valences_off_cones = 0;
  double seconds = 0.;             ///< run time
};

namespace internal {

// One quantization at grid size h: the map closest to the scaled input in the Dirichlet sense
// (plus, optionally, the bi-Laplacian of the displacement: displacement_smoothness)
// (sum_f A_f |J_f - J_f^0|^2, plus a tiny pull to the input) among the seamless maps with the
// rounded constraints, fixed greedily (closest to an integer first, Bommes et al. 2009), each
// constraint added through the Schur complement of one Cholesky factorization.
template <class TriangleMesh, class CornerUVMap>
class Integer_grid_quantizer
{
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;
  typedef typename GT::vertex_descriptor vertex_descriptor;
  typedef std::complex<double> C;
  typedef std::vector<std::pair<std::size_t, double>> Row;

public:
  Integer_grid_quantizer(const TriangleMesh& tm, const Seamless_space<TriangleMesh>& space, CornerUVMap uv,
                         const Integer_grid_options& options)
    : tm(tm), space(space), uv(uv), options(options)
  {}

  const TriangleMesh& tm;
  const Seamless_space<TriangleMesh>& space;
  CornerUVMap uv;
  Integer_grid_options options;

  std::vector<C> x0;            // input wedge UVs
  std::vector<C> x;             // result, grid units
  Eigen::VectorXd y_input;      // the input map as the space's unknowns (units of the input; the global translation apart)
  Eigen::VectorXd z_result;     // its unknowns (the space's free unknowns, then the global translation), grid units
  Eigen::SparseMatrix<double, Eigen::RowMajor> fixed_rows;  // the functionals of z_result that were made integers
  typedef Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> Solver;
  std::unique_ptr<Solver> base_solver;   // of H (the same for every h)
  std::unique_ptr<Solver> stiff_solver;  // of the stiffened H (its pattern analyzed once)
  Eigen::SparseMatrix<double> smoothness;  // the bi-Laplacian term (displacement_smoothness), built at the first run
  Eigen::MatrixXd S_cache;               // F H^-1 F^T (the same for every h)
  long s_rows[2] = {-1, -1};             // the rows of fixed_rows that give the global translation (affine_problem())
  double uv_area = 0.;
  std::map<vertex_descriptor, long> input_index;  // the index (quarter turns) of each vertex in the input map

  static constexpr long no_index = (std::numeric_limits<long>::min)();  // a vertex with a degenerate corner

  // UV angle sum at each vertex of the wedge map xv, as an index in quarter turns
  std::map<vertex_descriptor, long> vertex_indices(const std::vector<C>& xv) const
  {
    std::map<vertex_descriptor, double> angle_sum;
    for(auto h : halfedges(tm))
    {
      if(is_border(h, tm)) continue;
      const C p = xv[space.wedge(h)], a = xv[space.wedge(next(h, tm))], b = xv[space.wedge(prev(h, tm))];
      angle_sum[target(h, tm)] += std::arg((b - p) / (a - p));
    }
    std::map<vertex_descriptor, long> index;
    for(const auto& vs : angle_sum)  // (a degenerate corner: no index, a sentinel)
      index[vs.first] = std::isfinite(vs.second)
                          ? std::lround(((is_border(vs.first, tm) ? M_PI : 2 * M_PI) - vs.second) / (M_PI / 2))
                          : no_index;
    return index;
  }

  // interior vertices whose one-ring the map x winds otherwise than the input (angle sum changed
  // by a multiple of 2 pi: flip-free, but not locally injective; the untangling can leave such).
  // A boundary vertex's angle sum is not fixed by the seams: it is not compared.
  std::size_t changed_windings() const
  {
    std::size_t changed = 0;
    for(const auto& vi : vertex_indices(x))
    {
      if(is_border(vi.first, tm)) continue;
      const auto it = input_index.find(vi.first);
      changed += it == input_index.end() || it->second != vi.second;
    }
    return changed;
  }

  static C quarter_turns(int k)
  {
    switch(((k % 4) + 4) % 4) { case 0: return C(1, 0); case 1: return C(0, 1); case 2: return C(-1, 0); default: return C(0, -1); }
  }
  // at corner o of triangle (o, q, r): the dot and the norm of the cross product of q - o and
  // r - o (cot = dot / cross, area = cross / 2)
  template <class P>
  static std::pair<double, double> corner_dot_cross(const P& o, const P& q, const P& r)
  {
    const double ux = double(q.x() - o.x()), uy = double(q.y() - o.y()), uz = double(q.z() - o.z());
    const double vx = double(r.x() - o.x()), vy = double(r.y() - o.y()), vz = double(r.z() - o.z());
    const double cx = uy * vz - uz * vy, cy = uz * vx - ux * vz, cz = ux * vy - uy * vx;
    return {ux * vx + uy * vy + uz * vz, std::sqrt(cx * cx + cy * cy + cz * cz)};
  }


  bool read_input(std::string& message)
  {
    const std::size_t n = space.wedge_count();
    x0.assign(n, C(0, 0));
    std::vector<char> seen(n, 0);
    for(auto h : halfedges(tm))
    {
      if(is_border(h, tm)) continue;
      const std::size_t w = space.wedge(h);
      const auto p = get(uv, h);
      x0[w] = C(double(p.x()), double(p.y()));
      seen[w] = 1;
      if(!std::isfinite(x0[w].real()) || !std::isfinite(x0[w].imag()))
      {
        message = "a corner UV is not finite";
        return false;
      }
    }
    // an interior cone of index 3 (UV angle sum pi/2, exactly, in a seamless map) would be a quad
    // vertex of valence 1: the cell around it has a repeated vertex, which no polygon mesh holds,
    // at any grid size. (A boundary vertex's angle is free unless its edges are iso-lines; the
    // extraction names a boundary off the integer lines.)
    input_index = vertex_indices(x0);
    for(const auto& vi : input_index)
    {
      const long index = vi.second;
      if(!is_border(vi.first, tm) && index >= 3)
      {
        std::ostringstream s;
        s << "the map has a cone of index " << index << " (UV angle sum " << 360 - 90 * index << " degrees) at vertex "
          << std::size_t(vi.first) << ", which would be a quad vertex of valence " << 4 - index
          << " (a cone of the field: parameterize with Parameterization_options::max_cone_index = 2; or a one-ring"
             " the map winds a full turn short)";
        message = s.str();
        return false;
      }
    }
    uv_area = 0.;
    for(auto f : faces(tm))
    {
      const auto h = halfedge(f, tm);
      const C a = x0[space.wedge(h)], b = x0[space.wedge(next(h, tm))], c = x0[space.wedge(next(next(h, tm), tm))];
      uv_area += 0.5 * ((b - a).real() * (c - a).imag() - (b - a).imag() * (c - a).real());
    }
    return true;
  }

  // snaps the wedges to integers as extract_quads() does (within 1e-9 max(1, max |uv|)), so that
  // the orientation test sees the map the extraction will see: a triangle squeezed onto an
  // iso-line by the rounding is degenerate there, and counts as flipped here; returns the
  // indices of the faces without positive orientation
  std::vector<std::size_t> snap_and_find_flipped(std::vector<C>& xv, bool print = false) const
  {
    double extent = 1.;
    for(const C& c : xv) extent = (std::max)(extent, (std::max)(std::abs(c.real()), std::abs(c.imag())));
    auto snap = [&](double v) {
      const double rv = std::round(v);
      return std::abs(v - rv) <= 1e-9 * extent ? rv : v;
    };
    for(C& c : xv) c = C(snap(c.real()), snap(c.imag()));
    typedef CGAL::Exact_predicates_inexact_constructions_kernel Epick;
    std::vector<std::size_t> flipped;
    std::size_t fi = 0;
    for(auto f : faces(tm))
    {
      const auto h0 = halfedge(f, tm);
      const C a = xv[space.wedge(h0)], bb = xv[space.wedge(next(h0, tm))], c = xv[space.wedge(next(next(h0, tm), tm))];
      if(CGAL::orientation(Epick::Point_2(a.real(), a.imag()), Epick::Point_2(bb.real(), bb.imag()),
                           Epick::Point_2(c.real(), c.imag())) != CGAL::LEFT_TURN)
      {
        flipped.push_back(fi);
#ifdef CGAL_SSP_QUAD_DEBUG
        if(print)
        {
          std::cerr << "  flipped face " << fi << ":";
          for(auto hh : {h0, next(h0, tm), next(next(h0, tm), tm)}) std::cerr << " " << xv[space.wedge(hh)];
          std::cerr << "\n";
        }
#else
        (void)print;
#endif
      }
      ++fi;
    }
    return flipped;
  }

  // The fixed integers as rows over the space's unknowns y (units of the input), and y. The
  // global translation s is not an unknown of the space (it pins one wedge at the origin): it
  // is eliminated with two rows that are a wedge's (u, v) (a cone's: coefficients (1, 0) and
  // (0, 1) on s), s = b - (those rows' y part), substituted into the others. Fixing s instead
  // would fix the pinned wedge: one vertex the re-optimization and the untangling could not move.
  void affine_problem(double h, Eigen::SparseMatrix<double, Eigen::RowMajor>& R, Eigen::VectorXd& y)
  {
    const Eigen::Index d = Eigen::Index(2 * space.free_count());
    s_rows[0] = s_rows[1] = -1;
    std::vector<std::vector<std::pair<Eigen::Index, double>>> rows(std::size_t(fixed_rows.rows()));
    std::vector<Eigen::Vector2d> on_s(rows.size(), Eigen::Vector2d::Zero());
    for(Eigen::Index i = 0; i < fixed_rows.outerSize(); ++i)
      for(Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(fixed_rows, i); it; ++it)
        if(it.col() < d) rows[std::size_t(i)].emplace_back(it.col(), it.value());
        else on_s[std::size_t(i)][it.col() - d] = it.value();
    for(std::size_t i = 0; i < rows.size(); ++i)
      for(int c = 0; c < 2; ++c)
        if(s_rows[c] < 0 && on_s[i] == Eigen::Vector2d(c == 0 ? 1. : 0., c == 0 ? 0. : 1.)) s_rows[c] = long(i);
    const bool eliminate = s_rows[0] >= 0 && s_rows[1] >= 0;
    std::vector<Eigen::Triplet<double>> rt;
    Eigen::Index out = 0;
    for(std::size_t i = 0; i < rows.size(); ++i)
    {
      if(eliminate && (long(i) == s_rows[0] || long(i) == s_rows[1])) continue;
      for(const auto& e : rows[i]) rt.emplace_back(int(out), int(e.first), e.second);
      if(eliminate)  // - on_s (the two rows' y parts): the row with s = b - (y parts)
        for(int c = 0; c < 2; ++c)
          if(on_s[i][c] != 0.)
            for(const auto& e : rows[std::size_t(s_rows[c])]) rt.emplace_back(int(out), int(e.first), -on_s[i][c] * e.second);
      ++out;
    }
    if(!eliminate) s_rows[0] = s_rows[1] = -1;
    R.resize(out, d);
    R.setFromTriplets(rt.begin(), rt.end());
    y = h * z_result.head(d);
  }

  // takes the map y (units of the input) if it keeps the integers and, snapped, flips nothing
  bool accept(const Eigen::VectorXd& y, double h, Integer_grid_report& r)
  {
    const Eigen::Index d = Eigen::Index(2 * space.free_count());
    Eigen::VectorXd z = z_result;
    z.head(d) = y / h;
    if(s_rows[0] >= 0)  // s from its two rows, at their integers
      for(int c = 0; c < 2; ++c)
      {
        const double b = std::round(fixed_rows.row(Eigen::Index(s_rows[c])).dot(z_result));
        z[d + c] = 0.;
        z[d + c] = b - fixed_rows.row(Eigen::Index(s_rows[c])).dot(z);
      }
    const Eigen::VectorXd g = fixed_rows * z;
    for(Eigen::Index i = 0; i < g.size(); ++i)
      if(!(std::abs(g[i] - std::round(g[i])) <= 1e-6)) return false;
    const C s(z[d], z[d + 1]);
    const Eigen::VectorXd xt = space.T() * y;
    std::vector<C> xn(space.wedge_count());
    for(std::size_t w = 0; w < xn.size(); ++w) xn[w] = C(xt[Eigen::Index(2 * w)], xt[Eigen::Index(2 * w + 1)]) / h + s;
    if(!snap_and_find_flipped(xn).empty()) return false;
    double disp = 0.;
    for(std::size_t w = 0; w < xn.size(); ++w) disp += std::abs(xn[w] - x0[w] / h);
    r.mean_displacement = xn.empty() ? 0. : disp / double(xn.size());
    x.swap(xn);
    z_result = z;
    return true;
  }

  // A rounded map that still flips after the stiffening, untangled with its integers fixed: the
  // untangling of the initial layout (Garanzha et al. 2021) on the affine subspace.
  void untangle(Integer_grid_report& r)
  {
    Eigen::SparseMatrix<double, Eigen::RowMajor> R;
    Eigen::VectorXd y;
    affine_problem(r.quad_size, R, y);
    Seamless_space<TriangleMesh> restricted = space;
    restricted.restrict_to(internal::affine_subspace_through(R, y));
    if(restricted.subspace().dimension() == 0) return;
    const Seamless_problem<TriangleMesh> problem(tm, restricted);
    Initial_layout_options lo;
    // as before the layout's default became AMD: this untangling was not measured with it
    lo.ordering = Cholmod_ordering::METIS;
    // as before the layout's default became 0.01 (design note 47): the quad sweeps of notes
    // 44-46 ran with 0.1, the smaller value was not tried here
    lo.untangling_mu = 0.1;
#ifdef CGAL_SSP_QUAD_DEBUG
    lo.log = [](const std::string& line) { std::cerr << "quantization: " << line << "\n"; };
    std::cerr << "untangling: " << count_flipped_faces(problem, problem.x(y)) << " flipped (det J), dim " << restricted.subspace().dimension() << "\n";
#endif
    Initial_layout_statistics st;
    const std::size_t left = internal::untangle<Default_solver_traits>(problem, y, lo, st, nullptr, options.max_untangling_rounds);
    r.untangling_rounds = st.untangling_rounds;
#ifdef CGAL_SSP_QUAD_DEBUG
    {
      const Eigen::VectorXd xx = problem.x(y);
      const Eigen::SparseMatrix<double> TN = space.T() * restricted.subspace().N;
      const Eigen::SparseMatrix<double, Eigen::RowMajor> TNr(TN);
      std::size_t fi = 0;
      for(auto f : faces(tm))
      {
        if(problem.jacobian(fi, xx).determinant() <= 1e-6)
        {
          std::cerr << "  thin or flipped face " << fi << ":";
          for(auto hh : halfedges_around_face(halfedge(f, tm), tm))
          {
            const std::size_t w = space.wedge(hh);
            std::cerr << " [v" << target(hh, tm) << " w" << w << " (" << xx[2 * w] / r.quad_size << "," << xx[2 * w + 1] / r.quad_size
                      << ") free dirs " << TNr.row(Eigen::Index(2 * w)).nonZeros() << "/" << TNr.row(Eigen::Index(2 * w + 1)).nonZeros()
                      << " deg " << degree(target(hh, tm), tm) << "]";
          }
          std::cerr << "\n";
        }
        ++fi;
      }
    }
#endif
    if(left != 0) return;
    // the untangled map can have triangles so thin that the snapping of extract_quads() flattens
    // them: the barrier energy of the re-optimization widens those whose corners can move (not
    // a triangle between two fixed cones on one grid point: eight.off at 200 quads)
    if(options.optimization.max_iterations > 0) r.optimization = reoptimize_integer_grid_map(tm, space, R, y, options.optimization);
#ifdef CGAL_SSP_QUAD_DEBUG
    std::cerr << "untangled; re-optimization ran " << r.optimization.ran << " it " << r.optimization.iterations << " E "
              << r.optimization.initial_energy << " -> " << r.optimization.final_energy << " " << r.optimization.stop_reason << "\n";
#endif
    if(!accept(y, r.quad_size, r)) return;
    r.optimization.kept = r.optimization.ran;  // finish() does not run it again
    r.untangled = true;
    r.flipped_faces = 0;
    r.ok = true;
    r.message.clear();
  }

  // A rounded map that flips, reached from the input by a homotopy that keeps the map
  // injective: with R the fixed integers' rows, y_in the input and y_r the rounded map, the
  // values R y move on the line from R y_in to R y_r. Each step is the infeasible-start Newton
  // step (Boyd and Vandenberghe 10.3) of the pipeline's energy towards the rest of the line:
  // dy = d + N w with d = (1 - t)(y_r - y_in) (R d = the rest) and N w minimizing the quadratic
  // model along {R y = const}, so that the barrier's curvature turns the move away from
  // triangles that would flip; the map moves by the largest fraction of dy that flips nothing
  // (0.8 of the injective bound), which is that fraction of the rest of the line. Newton on
  // {R y = b(t)} then recentres it. The rounded map is only the goal of the values: where it
  // folds, the barrier makes the map go round. Fails when the bound keeps the steps short (a
  // triangle that the integers force to flip or to degenerate) or accept() refuses the map.
  void homotopy(Integer_grid_report& r)
  {
    const double h = r.quad_size;
    Eigen::SparseMatrix<double, Eigen::RowMajor> R;
    Eigen::VectorXd y_rounded;
    affine_problem(h, R, y_rounded);
    if(y_input.size() != y_rounded.size()) return;
    Eigen::VectorXd y = y_input;
    const Eigen::VectorXd D = y_rounded - y_input;
    Linear_subspace subspace = internal::affine_subspace_through(R, y);
    if(subspace.dimension() == 0) return;
    const bool smooth = options.optimization.regularizer == Regularizer::Smoothness;
    const Seamless_problem<TriangleMesh> problem(tm, space, smooth);
    const auto t0 = std::chrono::steady_clock::now();
    auto run = [&](const auto& energy) {
      Seamless_objective<TriangleMesh, std::decay_t<decltype(energy)>> objective(problem, energy);
      const Eigen::SparseMatrix<double> N = subspace.N, Nt = subspace.N.transpose();
      Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt;
      bool analyzed = false;
      double t = 0.;
      int steps = 0;
      bool arrived = false;  // t = 1 and the map there passed the energy test
      Integer_grid_optimization_report last;
      while(t < 1. && steps < options.max_homotopy_steps)
      {
        const double remaining = 1. - t;
        Eigen::VectorXd g;
        Eigen::SparseMatrix<double> H;
        if(!std::isfinite(objective.evaluate(y, g, H, Eigenvalue_filter::Absolute, 1e-8))) break;
        const Eigen::SparseMatrix<double> Hf = H.template selfadjointView<Eigen::Lower>();
        const Eigen::VectorXd d = remaining * D;
        const Eigen::SparseMatrix<double> Hz = Nt * Hf * N;
        if(!analyzed) { ldlt.analyzePattern(Hz); analyzed = true; }
        ldlt.factorize(Hz);
        if(ldlt.info() != Eigen::Success) break;
        const Eigen::VectorXd wz = ldlt.solve(-(Nt * (g + Hf * d)));
        Eigen::VectorXd dy = d + N * wz;
        // searched a little beyond 1, so that a triangle degenerating exactly at the end
        // (collinear rounded corners) is a bound, not the end; the straight move d when it goes
        // further (the model's step can be long and short-lived near the barrier: a triangle
        // much smaller than the grid, armadillo at h = 6, one grid unit ~ 10 edges)
        double bound = objective.max_step(y, dy, 1.25);
        if(bound <= 1.)
        {
          const double straight = objective.max_step(y, d, 1.25);
          if(straight > bound) { bound = straight; dy = d; }
        }
        const double alpha = bound > 1. ? 1. : 0.8 * bound;
        if(!(alpha > 1e-4))
        {
#ifdef CGAL_SSP_QUAD_DEBUG
          std::cerr << "  homotopy stalled at t " << t << ": injective bound " << bound << " along the step\n";
#endif
          break;
        }
        ++steps;
        y += alpha * dy;
        t = alpha == 1. ? 1. : t + alpha * remaining;
        const int iterations = t == 1. ? (std::max)(options.optimization.max_iterations, options.homotopy_iterations)
                                       : options.homotopy_iterations;
        subspace.offset = y - subspace.N * subspace.z(y);
        const Integer_grid_optimization_report nr = internal::minimize_on_affine_subspace(problem, energy, subspace, y, iterations);
        // an energy 1e7 times an isometry's (the energies are normalized by the area) is a
        // triangle squeezed towards zero area by the integers (two iso-lines through one
        // triangle rounded to one integer line, beetle.off): the rest of the line would not
        // widen it again
        if(!std::isfinite(nr.initial_energy) || !((nr.ran ? nr.final_energy : nr.initial_energy) < 1e7 * 4.)) break;
        if(t == 1.) { last = nr; arrived = true; }
#ifdef CGAL_SSP_QUAD_DEBUG
        std::cerr << "  homotopy step " << steps << ": alpha " << alpha << " t " << t << " E " << nr.initial_energy << " -> " << nr.final_energy << "\n";
#endif
      }
      r.homotopy_steps = steps;
#ifdef CGAL_SSP_QUAD_DEBUG
      std::cerr << "homotopy at h " << h << ": t " << t << " after " << steps << " steps, "
                << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() << " s\n";
#endif
      if(!arrived) return false;
      r.optimization = last;
      r.optimization.fixed_unknowns = std::size_t(y.size()) - subspace.dimension();
      return true;
    };
    const bool reached = internal::with_pipeline_energy(options.optimization, run);
    if(!reached || !accept(y, h, r)) return;
    r.optimization.kept = r.optimization.ran;  // (finish() does not run it again)
    r.optimization.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    r.continued = true;
    r.flipped_faces = 0;
    r.ok = true;
    r.message.clear();
  }

  // The rounded map re-optimized with its integers fixed (Integer_grid_options::optimization),
  // in the units of the input (the energies' scale); kept if accept() takes it.
  void reoptimize(Integer_grid_report& r)
  {
    Eigen::SparseMatrix<double, Eigen::RowMajor> R;
    Eigen::VectorXd y;
    affine_problem(r.quad_size, R, y);
    r.optimization = reoptimize_integer_grid_map(tm, space, R, y, options.optimization);
    r.optimization.kept = r.optimization.ran && accept(y, r.quad_size, r);
  }

  // Rounding moves (Integer_grid_options::max_rounding_moves): the greedy rounding fixes each
  // unknown by its own distance to an integer, so nearby cones that share no face can come out
  // in the wrong order (mannequin-devil.off: three cones rounded collinear-turned, note 36),
  // integers that no injective map has. With the set of fixed unknowns unchanged, the closest
  // map is affine in their values b: z(b) = z* + H^-1 F^T S_FF^-1 (b - F z*), so moving one
  // value by +-1 moves the map by a column of that operator (one dense and one sparse solve).
  // Local search on b: the gradient of a penalty on faces thinner than a tenth of their input
  // area (sum of tau_f - o_f over them, o_f twice the UV area) with respect to b (one adjoint
  // solve) names the candidates, the `rounding_candidates` largest; each is tried at +-1 and
  // the move that lowers the number of non-positive faces (exactly, after the snapping of the
  // extraction), or keeps it and lowers the penalty, is taken. Returns the moves taken.
  template <typename Solver_, typename Dense_solver, typename Admissible, typename Moved>
  int improve_rounding(const Eigen::SparseMatrix<double>& A, const Solver_& solver, const Dense_solver& P,
                       const Eigen::SparseMatrix<double>& FF, const Eigen::SparseMatrix<double>& FFt,
                       std::vector<double>& b, const std::vector<char>& movable, const Eigen::VectorXd& xs,
                       Eigen::VectorXd& z, Admissible admissible, Moved moved) const
  {
    const int max_moves = options.max_rounding_moves, candidates = (std::max)(1, options.rounding_candidates);
    if(max_moves <= 0 || b.empty()) return 0;
    std::vector<std::array<std::size_t, 3>> corners;
    for(auto f : faces(tm))
    {
      const auto h0 = halfedge(f, tm);
      corners.push_back({space.wedge(h0), space.wedge(next(h0, tm)), space.wedge(next(next(h0, tm), tm))});
    }
    auto twice_area = [&](const Eigen::VectorXd& v, const std::array<std::size_t, 3>& c) {
      const double u0 = v[Eigen::Index(2 * c[0])], v0 = v[Eigen::Index(2 * c[0] + 1)];
      return (v[Eigen::Index(2 * c[1])] - u0) * (v[Eigen::Index(2 * c[2] + 1)] - v0) -
             (v[Eigen::Index(2 * c[1] + 1)] - v0) * (v[Eigen::Index(2 * c[2])] - u0);
    };
    std::vector<double> tau(corners.size());
    for(std::size_t f = 0; f < corners.size(); ++f) tau[f] = 0.1 * (std::max)(0., twice_area(xs, corners[f]));
    struct Measure { std::size_t count = 0; double penalty = 0.; };
    std::vector<C> snapped(space.wedge_count());
    auto measure = [&](const Eigen::VectorXd& v) {
      Measure ms;
      for(std::size_t f = 0; f < corners.size(); ++f)
      {
        const double o = twice_area(v, corners[f]);
        if(o < tau[f]) ms.penalty += tau[f] - o;
      }
      // the count as the checks after the moves see it (snapped, exact orientation)
      for(std::size_t w = 0; w < snapped.size(); ++w) snapped[w] = C(v[Eigen::Index(2 * w)], v[Eigen::Index(2 * w + 1)]);
      ms.count = snap_and_find_flipped(snapped).size();
      return ms;
    };
    auto better = [](const Measure& a, const Measure& c) {
      return a.count < c.count || (a.count == c.count && a.penalty < c.penalty * (1. - 1e-9));
    };
    Eigen::VectorXd xz = A * z;
    Measure current = measure(xz);
    std::map<Eigen::Index, std::pair<Eigen::VectorXd, Eigen::VectorXd>> cache;  // b's entry -> (dz, A dz)
    int moves = 0;
    while(moves < max_moves && current.count > 0)
    {
      // d penalty / d b, by the adjoint: S_FF^-1 F H^-1 A^T (d penalty / d x)
      Eigen::VectorXd gx = Eigen::VectorXd::Zero(xz.size());
      for(std::size_t f = 0; f < corners.size(); ++f)
      {
        if(!(twice_area(xz, corners[f]) < tau[f])) continue;
        for(int k = 0; k < 3; ++k)
        {
          const std::size_t a = corners[f][(k + 1) % 3], c = corners[f][(k + 2) % 3];
          // d o / d (u_k, v_k) = (v_a - v_c, u_c - u_a) for (k, a, c) in cyclic order
          gx[Eigen::Index(2 * corners[f][k])] -= xz[Eigen::Index(2 * a + 1)] - xz[Eigen::Index(2 * c + 1)];
          gx[Eigen::Index(2 * corners[f][k] + 1)] -= xz[Eigen::Index(2 * c)] - xz[Eigen::Index(2 * a)];
        }
      }
      const Eigen::VectorXd gb = P.solve(Eigen::VectorXd(FF * solver.solve(Eigen::VectorXd(A.transpose() * gx))));
      std::vector<Eigen::Index> order;
      for(Eigen::Index c = 0; c < gb.size(); ++c)
        if(movable[std::size_t(c)] && gb[c] != 0.) order.push_back(c);
      const std::size_t k = (std::min)(order.size(), std::size_t(candidates));
      std::partial_sort(order.begin(), order.begin() + std::ptrdiff_t(k), order.end(),
                        [&](Eigen::Index p, Eigen::Index q) { return std::abs(gb[p]) > std::abs(gb[q]); });
      Measure best = current;
      Eigen::Index best_c = -1;
      double best_step = 0.;
      // (a column is N + 2n doubles: at most 32 kept, and never cleared while a move is chosen)
      if(cache.size() + k > 32) cache.clear();
      for(std::size_t i = 0; i < k; ++i)
      {
        const Eigen::Index c = order[i];
        auto it = cache.find(c);
        if(it == cache.end())
        {
          Eigen::VectorXd e = Eigen::VectorXd::Zero(gb.size());
          e[c] = 1.;
          Eigen::VectorXd dz = solver.solve(Eigen::VectorXd(FFt * P.solve(e)));
          Eigen::VectorXd dx = A * dz;
          it = cache.emplace(c, std::make_pair(std::move(dz), std::move(dx))).first;
        }
        for(double step : {-1., 1.})
        {
          if(!admissible(std::size_t(c), step)) continue;
          const Measure ms = measure(xz + step * it->second.second);
          if(better(ms, best)) { best = ms; best_c = c; best_step = step; }
        }
      }
      if(best_c < 0) break;
      const auto& col = cache.at(best_c);
      b[std::size_t(best_c)] += best_step;
      moved(std::size_t(best_c), best_step);
      z += best_step * col.first;
      xz += best_step * col.second;
      current = best;
      ++moves;
#ifdef CGAL_SSP_QUAD_DEBUG
      std::cerr << "  rounding move " << moves << ": entry " << best_c << " by " << best_step << ", " << current.count
                << " non-positive faces, penalty " << current.penalty << "\n";
#endif
    }
    return moves;
  }

  // complex unknown j < m: y_j; j == m: the global translation s
  void add_complex(Row& re, Row& im, std::size_t j, C c) const
  {
    re.emplace_back(2 * j, c.real());
    re.emplace_back(2 * j + 1, -c.imag());
    im.emplace_back(2 * j, c.imag());
    im.emplace_back(2 * j + 1, c.real());
  }
  void add_wedge(Row& re, Row& im, std::size_t w, C factor) const
  {
    for(const auto& t : space.terms(w)) add_complex(re, im, t.first, factor * t.second);
    add_complex(re, im, space.free_count(), factor);
  }

  // beta G^T M^-1 G, G the Laplacian of a wedge displacement d at each interior vertex that is
  // no cone, M its third of the ring's area: in the frame of the vertex's first face, each
  // face's differences (in its own chart, where the seams' translations cancel) turned back by
  // the rotations of the seams crossed on the way round (uv differences on a seam's second
  // side are R^k times the first side's)
  Eigen::SparseMatrix<double> displacement_bilaplacian(double beta) const
  {
    std::vector<double> mass;
    const Eigen::SparseMatrix<double> G = displacement_laplacian(mass);
    Eigen::VectorXd inverse_mass(2 * mass.size());
    for(std::size_t i = 0; i < mass.size(); ++i) inverse_mass[Eigen::Index(2 * i)] = inverse_mass[Eigen::Index(2 * i + 1)] = beta / mass[i];
    const Eigen::SparseMatrix<double> Gt = G.transpose();
    return Eigen::SparseMatrix<double>(Gt * inverse_mass.asDiagonal() * G);
  }
  // G (rows u, v per vertex) and the vertices' masses
  Eigen::SparseMatrix<double> displacement_laplacian(std::vector<double>& mass) const
  {
    const std::size_t n = space.wedge_count();
    std::map<std::pair<std::size_t, std::size_t>, int> rotation;  // (side-1 wedge, side-2 wedge) -> k
    for(const auto& se : space.seam_edges())
    {
      rotation[{se.p1, se.p2}] = se.rotation;
      rotation[{se.q1, se.q2}] = se.rotation;
    }
    std::vector<Eigen::Triplet<double>> gt;
    mass.clear();
    for(auto v : vertices(tm))
    {
      const auto ii = input_index.find(v);
      if(ii == input_index.end() || ii->second != 0 || is_border(v, tm)) continue;
      std::map<std::size_t, C> coefficient;  // wedge -> complex coefficient of the row
      C frame(1, 0);
      std::size_t prev_wedge = std::size_t(-1), first_wedge = std::size_t(-1);
      double area = 0.;
      bool ok = true;
      // the frame change from the face of wedge wa to the next one's, wb (false: no seam edge)
      auto carry = [&](std::size_t wa, std::size_t wb) {
        if(wa == wb) return true;
        auto it = rotation.find({wa, wb});
        if(it != rotation.end()) frame *= std::conj(quarter_turns(it->second));
        else if((it = rotation.find({wb, wa})) != rotation.end()) frame *= quarter_turns(it->second);
        else return false;
        return true;
      };
      for(auto hh : CGAL::halfedges_around_target(halfedge(v, tm), tm))
      {
        const std::size_t wv = space.wedge(hh);
        if(prev_wedge == std::size_t(-1)) first_wedge = wv;
        else if(!carry(prev_wedge, wv)) { ok = false; break; }
        prev_wedge = wv;
        // the face of hh: corners v (wedge wv), a = target(next(hh)), b = source(hh)
        const auto ha = next(hh, tm), hb = prev(hh, tm);
        const auto p = get(CGAL::vertex_point, tm, v);
        const auto a = get(CGAL::vertex_point, tm, target(ha, tm));
        const auto b = get(CGAL::vertex_point, tm, target(hb, tm));
        auto cot = [](const std::pair<double, double>& dc) { return dc.second > 0 ? dc.first / dc.second : 0.; };
        const double wa = 0.5 * cot(corner_dot_cross(b, p, a)), wb = 0.5 * cot(corner_dot_cross(a, b, p));  // edges (v,a) and (v,b)
        coefficient[space.wedge(ha)] += frame * wa;
        coefficient[space.wedge(hb)] += frame * wb;
        coefficient[wv] -= frame * (wa + wb);
        area += 0.5 * corner_dot_cross(p, a, b).second / 3.;
      }
      // round the ring, the frame is back (else the vertex is a cone the UV angles missed)
      if(!ok || !carry(prev_wedge, first_wedge) || std::abs(frame - C(1, 0)) > 1e-9 || !(area > 0)) continue;
      const int row = int(mass.size());
      for(const auto& e : coefficient)
      {
        const C c = e.second;
        const int iu = int(2 * e.first), iv = iu + 1;
        // (c d): real row c.re du - c.im dv, imaginary row c.im du + c.re dv
        gt.emplace_back(2 * row, iu, c.real());
        gt.emplace_back(2 * row, iv, -c.imag());
        gt.emplace_back(2 * row + 1, iu, c.imag());
        gt.emplace_back(2 * row + 1, iv, c.real());
      }
      mass.push_back(area);
    }
    Eigen::SparseMatrix<double> G(int(2 * mass.size()), int(2 * n));
    G.setFromTriplets(gt.begin(), gt.end());
    return G;
  }

  Integer_grid_report run(double h)
  {
    Integer_grid_report r;
    r.quad_size = h;
    const std::size_t n = space.wedge_count(), m = space.free_count(), N = 2 * (m + 1);
    // A: x = A z (real, 2n x N)
    std::vector<Eigen::Triplet<double>> at;
    for(std::size_t w = 0; w < n; ++w)
    {
      Row re, im;
      add_wedge(re, im, w, C(1, 0));
      for(const auto& e : re) at.emplace_back(int(2 * w), int(e.first), e.second);
      for(const auto& e : im) at.emplace_back(int(2 * w + 1), int(e.first), e.second);
    }
    Eigen::SparseMatrix<double> A(int(2 * n), int(N));
    A.setFromTriplets(at.begin(), at.end());
    // cotangent Laplacian on the wedges (u and v), each face's weighted, plus a tiny identity
    std::vector<double> face_weight(num_faces(tm), 1.);
    auto laplacian = [&]() {
      std::vector<Eigen::Triplet<double>> lt;
      double diag = 0.;
      std::size_t fi = 0;
      for(auto f : faces(tm))
      {
        const double fw = face_weight[fi++];
        const auto h0 = halfedge(f, tm);
        const halfedge_descriptor hs[3] = {h0, next(h0, tm), next(next(h0, tm), tm)};
        for(int i = 0; i < 3; ++i)
        {
          const auto p = get(CGAL::vertex_point, tm, target(hs[i], tm));
          const auto a = get(CGAL::vertex_point, tm, target(hs[(i + 1) % 3], tm));
          const auto b = get(CGAL::vertex_point, tm, target(hs[(i + 2) % 3], tm));
          const auto [dot, cr] = corner_dot_cross(p, a, b);
          const double wgt = cr > 0 ? 0.5 * fw * dot / cr : 0.;
          const std::size_t wa = space.wedge(hs[(i + 1) % 3]), wb = space.wedge(hs[(i + 2) % 3]);
          for(int c = 0; c < 2; ++c)
          {
            const int ia = int(2 * wa + c), ib = int(2 * wb + c);
            lt.emplace_back(ia, ia, wgt);
            lt.emplace_back(ib, ib, wgt);
            lt.emplace_back(ia, ib, -wgt);
            lt.emplace_back(ib, ia, -wgt);
          }
          diag += 2 * std::abs(wgt);
        }
      }
      const double eps = 1e-5 * diag / double(2 * n);  // the gauge: a weak pull to the input
      for(std::size_t i = 0; i < 2 * n; ++i) lt.emplace_back(int(i), int(i), eps);
      Eigen::SparseMatrix<double> L(int(2 * n), int(2 * n));
      L.setFromTriplets(lt.begin(), lt.end());
      if(options.displacement_smoothness > 0)
      {
        if(smoothness.rows() == 0) smoothness = displacement_bilaplacian(options.displacement_smoothness * h * h);
        L += smoothness;
      }
      return L;
    };
    Eigen::SparseMatrix<double> L = laplacian();
    Eigen::VectorXd xs(2 * n);
    for(std::size_t w = 0; w < n; ++w)
    {
      xs[Eigen::Index(2 * w)] = x0[w].real() / h;
      xs[Eigen::Index(2 * w + 1)] = x0[w].imag() / h;
    }
    const Eigen::SparseMatrix<double> At = A.transpose();
    const Eigen::SparseMatrix<double> H = At * L * A;
    // H, the constraints and S below do not depend on h: the factorization and S are made once
    // for all the attempts (and the stiffening's symbolic analysis once)
    if(!base_solver) base_solver.reset(new Solver(H));
    const Solver& solver = *base_solver;
    if(solver.info() != Eigen::Success)
    {
      r.message = "the quantization's system could not be factorized";
      return r;
    }
    const Eigen::VectorXd zstar = solver.solve(At * (L * xs));
    y_input = h * zstar.head(Eigen::Index(2 * m));

    // the constraints, as real rows over z
    std::vector<Row> rows;
    std::vector<int> phase;  // 0 cone points, 1 boundary lines, 2 seam translations
    std::vector<std::pair<Row, Row>> cone_points;  // (u, v) of one wedge per cone
    std::vector<vertex_descriptor> cone_vertex;    // its vertex
    std::vector<std::pair<Row, Row>> equalities;   // boundary edges on iso-lines: the ends' constant coordinate
    int current_phase = 2;
    std::map<std::vector<std::pair<std::size_t, long long>>, std::size_t> unique;
    auto push = [&](Row row) {
      std::map<std::size_t, double> merged;
      for(const auto& e : row) merged[e.first] += e.second;
      Row clean;
      std::vector<std::pair<std::size_t, long long>> key;
      for(const auto& e : merged)
        if(std::abs(e.second) > 1e-12)
        {
          clean.emplace_back(e.first, e.second);
          key.emplace_back(e.first, std::llround(e.second * 1e9));
        }
      if(clean.empty()) return;
      const auto it = unique.emplace(key, rows.size());
      if(it.second)
      {
        rows.push_back(clean);
        phase.push_back(current_phase);
      }
      else
        phase[it.first->second] = (std::min)(phase[it.first->second], current_phase);
    };
    for(const auto& se : space.seam_edges())
    {
      Row re, im;
      add_wedge(re, im, se.p2, C(1, 0));
      add_wedge(re, im, se.p1, -quarter_turns(se.rotation));
      push(re);
      push(im);
      Row re2, im2;
      add_wedge(re2, im2, se.q2, C(1, 0));
      add_wedge(re2, im2, se.q1, -quarter_turns(se.rotation));
      push(re2);
      push(im2);
    }
    // cones: the input's UV angle sums (read_input())
    current_phase = 0;
    for(const auto& vs : input_index)
    {
      if(vs.second == 0 || vs.second == no_index) continue;
      ++r.cones;
      bool first = true;
      for(auto hh : CGAL::halfedges_around_target(halfedge(vs.first, tm), tm))
      {
        if(is_border(hh, tm)) continue;
        Row re, im;
        add_wedge(re, im, space.wedge(hh), C(1, 0));
        if(first) { cone_points.emplace_back(re, im); cone_vertex.push_back(vs.first); }
        first = false;
        push(re);
        push(im);
      }
    }
    current_phase = 1;
    if(options.boundary_on_iso_lines)
      for(auto hh : halfedges(tm))
      {
        if(!is_border(opposite(hh, tm), tm) || is_border(hh, tm)) continue;
        const std::size_t wa = space.wedge(prev(hh, tm)), wb = space.wedge(hh);
        const C d = x0[wb] - x0[wa];
        const double t20 = std::tan(20. * M_PI / 180.);
        int fixed_coordinate = -1;  // 0: u constant, 1: v constant
        if(std::abs(d.imag()) <= t20 * std::abs(d.real())) fixed_coordinate = 1;
        else if(std::abs(d.real()) <= t20 * std::abs(d.imag())) fixed_coordinate = 0;
        if(fixed_coordinate < 0) { ++r.unaligned_boundary_edges; continue; }
        Row ends[2];
        for(int k = 0; k < 2; ++k)
        {
          Row re, im;
          add_wedge(re, im, k == 0 ? wa : wb, C(1, 0));
          ends[k] = fixed_coordinate == 0 ? re : im;
          push(ends[k]);
        }
        // an edge on an iso-line of the input (Parameterization_options::boundary_iso_lines):
        // its ends stay on one line, an equality, not two independent roundings
        const double along = fixed_coordinate == 0 ? std::abs(d.real()) : std::abs(d.imag());
        if(along <= 1e-9 * (std::abs(x0[wa]) + std::abs(x0[wb]) + 1e-300)) equalities.emplace_back(ends[0], ends[1]);
      }
    r.constraints = rows.size();

    const std::size_t nr = rows.size();
    // Integer unknowns. The constraints' coefficients over z are not all integers: a cone's
    // position is (1 - i^k)^-1 times a sum of translations (its cycle constraint, eliminated on
    // the wedge), e.g. (1 + i) / 2 t at a cone of index 1 at the end of an arc. Rounding the
    // constraints one by one then runs into parities (a cone row as a half-integer combination
    // of others: the repairs of a rounding to the other neighbour cycled for minutes on
    // elephant.off). Instead change variables: per cone, one unknown of its position's
    // expression whose coefficient inverts to a Gaussian integer (and makes the others so) is
    // replaced by the position itself. Then every constraint has integer coefficients over the
    // new unknowns, the unknowns that occur in constraints are independent, and making them
    // integers (greedily) makes every constraint integral, with nothing to test or repair.
    typedef std::map<std::size_t, double> Sparse_row;
    std::vector<Sparse_row> cur(nr);
    std::vector<std::vector<std::size_t>> col_rows(N);
    for(std::size_t i = 0; i < nr; ++i)
      for(const auto& e : rows[i]) { cur[i][e.first] += e.second; col_rows[e.first].push_back(i); }
    auto integral = [](double v) { return std::abs(v - std::round(v)) <= 1e-9 * (std::max)(1., std::abs(v)); };
    std::vector<Row> functional(N);   // the functional of z that column j of z' is (empty: z_j)
    std::vector<char> substituted(N, 0);
    std::map<vertex_descriptor, std::size_t> cone_column;  // a substituted cone's first column (u; v is next)
    for(std::size_t ci = 0; ci < cone_points.size(); ++ci)
    {
      const auto& cp = cone_points[ci];
      // the cone's (u, v) in the current unknowns: its (deduplicated) rows of cur
      std::vector<std::pair<std::size_t, long long>> kre, kim;
      {
        std::map<std::size_t, double> mre, mim;
        for(const auto& e : cp.first) mre[e.first] += e.second;
        for(const auto& e : cp.second) mim[e.first] += e.second;
        for(const auto& e : mre) if(std::abs(e.second) > 1e-12) kre.emplace_back(e.first, std::llround(e.second * 1e9));
        for(const auto& e : mim) if(std::abs(e.second) > 1e-12) kim.emplace_back(e.first, std::llround(e.second * 1e9));
      }
      const auto ire = unique.find(kre), iim = unique.find(kim);
      if(ire == unique.end() || iim == unique.end()) continue;
      const Sparse_row& re = cur[ire->second];
      const Sparse_row& im = cur[iim->second];
      bool all_integral = true;
      for(const auto& e : re) all_integral = all_integral && integral(e.second);
      for(const auto& e : im) all_integral = all_integral && integral(e.second);
      if(all_integral) continue;
      // a complex unknown j (columns 2j, 2j+1) whose 2x2 block B makes B^-1 (re; im) integral
      long pick = -1;
      Eigen::Matrix2d Binv;
      for(const auto& e : re)
      {
        const std::size_t j = e.first / 2;
        if(substituted[2 * j] || j == m) continue;
        Eigen::Matrix2d B;
        auto at = [](const Sparse_row& row, std::size_t c) { const auto it = row.find(c); return it == row.end() ? 0. : it->second; };
        B << at(re, 2 * j), at(re, 2 * j + 1), at(im, 2 * j), at(im, 2 * j + 1);
        if(!(std::abs(B.determinant()) > 1e-9)) continue;
        const Eigen::Matrix2d Bi = B.inverse();
        bool ok = true;
        std::set<std::size_t> cols;
        for(const auto& f : re) cols.insert(f.first);
        for(const auto& f : im) cols.insert(f.first);
        for(std::size_t c : cols)
        {
          const Eigen::Vector2d w = Bi * Eigen::Vector2d(at(re, c), at(im, c));
          ok = ok && integral(w[0]) && integral(w[1]);
        }
        if(ok) { pick = long(j); Binv = Bi; break; }
      }
      if(pick < 0) continue;
      const std::size_t p = 2 * std::size_t(pick), q = p + 1;
      // (y_p, y_q) = B^-1 ((c_u, c_v) - rest): substitute into every row that has p or q
      const Sparse_row cre = re, cim = im;
      std::set<std::size_t> touched_rows(col_rows[p].begin(), col_rows[p].end());
      touched_rows.insert(col_rows[q].begin(), col_rows[q].end());
      for(std::size_t i : touched_rows)
      {
        Sparse_row& row = cur[i];
        const auto ip = row.find(p), iq = row.find(q);
        const double rp = ip == row.end() ? 0. : ip->second, rq = iq == row.end() ? 0. : iq->second;
        if(rp == 0. && rq == 0.) continue;
        const Eigen::RowVector2d w = Eigen::RowVector2d(rp, rq) * Binv;
        if(ip != row.end()) row.erase(ip);
        if(row.count(q)) row.erase(q);
        for(const auto& e : cre) if(e.first != p && e.first != q) { row[e.first] -= w[0] * e.second; col_rows[e.first].push_back(i); }
        for(const auto& e : cim) if(e.first != p && e.first != q) { row[e.first] -= w[1] * e.second; col_rows[e.first].push_back(i); }
        row[p] += w[0];
        row[q] += w[1];
        for(auto it = row.begin(); it != row.end();) it = std::abs(it->second) <= 1e-12 ? row.erase(it) : std::next(it);
      }
      substituted[p] = substituted[q] = 1;
      cone_column[cone_vertex[ci]] = p;
      functional[p] = cp.first;
      functional[q] = cp.second;
    }
    // the equalities likewise: one unknown of each difference (coefficient +-1) is replaced by
    // the difference itself, fixed to 0 before any rounding
    std::vector<char> equality_column(N, 0);
    auto row_key = [](const Row& row) {
      std::map<std::size_t, double> mm;
      for(const auto& e : row) mm[e.first] += e.second;
      std::vector<std::pair<std::size_t, long long>> k;
      for(const auto& e : mm) if(std::abs(e.second) > 1e-12) k.emplace_back(e.first, std::llround(e.second * 1e9));
      return k;
    };
    for(const auto& eqn : equalities)
    {
      const auto ia = unique.find(row_key(eqn.first)), ib = unique.find(row_key(eqn.second));
      if(ia == unique.end() || ib == unique.end() || ia->second == ib->second) continue;
      Sparse_row diff = cur[ib->second];
      for(const auto& e : cur[ia->second]) diff[e.first] -= e.second;
      for(auto it = diff.begin(); it != diff.end();) it = std::abs(it->second) <= 1e-12 ? diff.erase(it) : std::next(it);
      long pick = -1;
      for(const auto& e : diff)
        if(!substituted[e.first] && e.first / 2 != m && std::abs(std::abs(e.second) - 1.) < 1e-9) { pick = long(e.first); break; }
      if(pick < 0) continue;
      const std::size_t c = std::size_t(pick);
      const double cc = diff.at(c);
      const Sparse_row dd = diff;
      std::set<std::size_t> touched_rows(col_rows[c].begin(), col_rows[c].end());
      for(std::size_t i : touched_rows)
      {
        Sparse_row& row = cur[i];
        const auto ic = row.find(c);
        if(ic == row.end() || ic->second == 0.) continue;
        const double w = ic->second / cc;
        row.erase(ic);
        for(const auto& e : dd) if(e.first != c) { row[e.first] -= w * e.second; col_rows[e.first].push_back(i); }
        row[c] += w;
        for(auto it = row.begin(); it != row.end();) it = std::abs(it->second) <= 1e-12 ? row.erase(it) : std::next(it);
      }
      substituted[c] = 1;
      equality_column[c] = 1;
      Row f = eqn.second;
      for(const auto& e : eqn.first) f.emplace_back(e.first, -e.second);
      functional[c] = f;
    }
    // the integer unknowns: the columns of z' that occur in a constraint
    std::vector<std::size_t> columns;
    std::vector<int> column_phase(N, 3);
    for(std::size_t i = 0; i < nr; ++i)
      for(const auto& e : cur[i]) column_phase[e.first] = (std::min)(column_phase[e.first], phase[i]);
    for(std::size_t j = 0; j < N; ++j)
    {
      if(equality_column[j] && column_phase[j] < 3) column_phase[j] = -1;
      if(column_phase[j] < 3) columns.push_back(j);
    }
    const std::size_t nf = columns.size();
    Eigen::SparseMatrix<double> F(static_cast<Eigen::Index>(nf), static_cast<Eigen::Index>(N));
    {
      std::vector<Eigen::Triplet<double>> ft;
      for(std::size_t a = 0; a < nf; ++a)
      {
        const std::size_t j = columns[a];
        if(functional[j].empty()) ft.emplace_back(int(a), int(j), 1.);
        else for(const auto& e : functional[j]) ft.emplace_back(int(a), int(e.first), e.second);
      }
      F.setFromTriplets(ft.begin(), ft.end());
    }
    // Greedy rounding on the problem reduced to the unknowns' values g = F z: with some fixed,
    // the closest map is z* + H^-1 F_F^T S_FF^-1 (b_F - g*_F), S = F H^-1 F^T (nf x nf, dense,
    // nf sparse solves), and the open values follow by conditioning on S: fixing one is a
    // rank-1 update of S and g, O(nf^2), no solve over all N unknowns per step.
    const Eigen::SparseMatrix<double> Ft = F.transpose();
    if(S_cache.rows() != Eigen::Index(nf))
    {
      S_cache.resize(static_cast<Eigen::Index>(nf), static_cast<Eigen::Index>(nf));
      for(Eigen::Index c0 = 0; c0 < Eigen::Index(nf); c0 += 64)
      {
        const Eigen::Index cols = (std::min)(Eigen::Index(64), Eigen::Index(nf) - c0);
        const Eigen::MatrixXd B = Eigen::MatrixXd(Ft.middleCols(c0, cols));
        const Eigen::MatrixXd X = solver.solve(B);
        S_cache.middleCols(c0, cols) = F * X;
      }
    }
    const Eigen::MatrixXd& S = S_cache;
    const Eigen::VectorXd g0 = F * zstar;
    Eigen::VectorXd g = g0;
    // Cones on adjacent vertices (a +1/-1 pair, common in smooth fields) are often rounded to
    // one grid point: their edge collapses, which no stiffening undoes. Then the cone fixed
    // later is rounded to its other neighbour in the coordinate that was the closer call, and
    // the rounding redone (at most 4 passes).
    std::vector<typename GT::face_descriptor> face_list;  // faces in index order, and the faces of each wedge
    std::vector<std::vector<std::size_t>> wedge_faces(n);
    for(auto f : faces(tm))
    {
      for(auto hh : CGAL::halfedges_around_face(halfedge(f, tm), tm)) wedge_faces[space.wedge(hh)].push_back(face_list.size());
      face_list.push_back(f);
    }
    // Faces pinned by the integers: corners whose u or v is a constraint row (cone wedges,
    // boundary lines), an integer combination of the integer unknowns. A rounding that makes
    // such a face degenerate or clockwise by the integers alone admits no injective map (no
    // stiffening, untangling or homotopy undoes it: a triangle of three cones on
    // mannequin-devil.off rounded to (2,12), (2,13), (2,12)). So, when an unknown is rounded
    // and a pinned face becomes determined by it - two corners at one point, three corners on
    // one iso-line, or all six coordinates with a non-positive orientation - the next integers
    // (in order of distance, at most 2 away) are tried first (consistent_rounding).
    struct Pinned_face { std::size_t face; long row[3][2]; };
    const std::size_t no_face = std::size_t(-1);  // Pinned_face::face of a pair (below)
    std::vector<Pinned_face> pinned;
    std::vector<std::vector<std::size_t>> column_pinned(N);  // the pinned faces a column occurs in
    long s_pseudo_row[2] = {-1, -1};  // rows of cur (beyond the constraints) for the pinned wedge's u and v
    // the constraint rows of a corner's u and v (-1: not a constraint row)
    auto corner_rows = [&](halfedge_descriptor hh, long out[2]) {
      Row re, im;
      add_wedge(re, im, space.wedge(hh), C(1, 0));
      for(int c = 0; c < 2; ++c)
      {
        const auto it = unique.find(row_key(c == 0 ? re : im));
        out[c] = it == unique.end() ? -1 : long(it->second);
        // the wedge the space pins (its position is the global translation s alone): when s
        // is an integer unknown (a seam with a rotation has it), the rounding puts that
        // vertex on a grid point too, a corner as pinned as a cone's (armadillo.off: a cone
        // next to it was rounded onto the same point at every grid size)
        if(out[c] < 0 && space.terms(space.wedge(hh)).empty() && column_phase[2 * m + std::size_t(c)] < 3)
        {
          if(s_pseudo_row[c] < 0)
          {
            s_pseudo_row[c] = long(cur.size());
            cur.push_back(Sparse_row{{2 * m + std::size_t(c), 1.}});
          }
          out[c] = s_pseudo_row[c];
        }
      }
    };
    auto add_pinned = [&](const Pinned_face& pf) {
      std::set<std::size_t> cols;
      for(int kk = 0; kk < 3; ++kk)
        for(int c = 0; c < 2; ++c)
          if(pf.row[kk][c] >= 0)
            for(const auto& e : cur[std::size_t(pf.row[kk][c])]) cols.insert(e.first);
      // (the global translation too: its rounding and a rounding move of it are checked)
      for(std::size_t col : cols) column_pinned[col].push_back(pinned.size());
      pinned.push_back(pf);
    };
    if(options.consistent_rounding)
    {
      std::size_t fi = 0;
      for(auto f : faces(tm))
      {
        Pinned_face pf;
        pf.face = fi++;
        int k = 0, full = 0;
        int coordinate_count[2] = {0, 0};
        for(auto hh : CGAL::halfedges_around_face(halfedge(f, tm), tm))
        {
          corner_rows(hh, pf.row[k]);
          for(int c = 0; c < 2; ++c) coordinate_count[c] += pf.row[k][c] >= 0;
          full += pf.row[k][0] >= 0 && pf.row[k][1] >= 0;
          ++k;
        }
        if(full < 2 && coordinate_count[0] < 3 && coordinate_count[1] < 3) continue;
        add_pinned(pf);
      }
      // Two pinned corners in the one-ring of an interior vertex that is no cone: on one grid
      // point they would be two ring vertices in one direction from it, which no injective star
      // has (armadillo.off: two cones two edges apart rounded to one point). A pair is a pinned
      // "face" with a third corner unknown. Where a seam passes the vertex (two wedges), a
      // corner of the other side is first carried over it: a point x there is R^k x + t on this
      // side, t the seam's translation, a constraint row; the pair then compares
      // x_a - R^k x_b - t (pseudo rows) with 0 (armadillo.off: a cone and the pinned wedge on
      // one point across a seam of a half turn).
      std::map<std::pair<std::size_t, std::size_t>, std::pair<int, std::array<long, 2>>> seam_of;  // (side-1, side-2 wedge) -> (k, t's rows)
      for(const auto& se : space.seam_edges())
      {
        Row re, im;
        add_wedge(re, im, se.p2, C(1, 0));
        add_wedge(re, im, se.p1, -quarter_turns(se.rotation));
        const auto ire = unique.find(row_key(re)), iim = unique.find(row_key(im));
        if(ire == unique.end() || iim == unique.end()) continue;
        const std::array<long, 2> t{long(ire->second), long(iim->second)};
        seam_of[{se.p1, se.p2}] = {se.rotation, t};
        seam_of[{se.q1, se.q2}] = {se.rotation, t};
      }
      const Sparse_row zero_row;
      const long zero_index = long(cur.size());
      cur.push_back(zero_row);  // the value 0 (no unknown)
      for(auto v : vertices(tm))
      {
        const auto ii = input_index.find(v);  // (first: an isolated vertex has none)
        if(ii == input_index.end() || ii->second != 0 || is_border(v, tm)) continue;
        std::vector<std::size_t> wedges;
        for(auto hh : CGAL::halfedges_around_target(halfedge(v, tm), tm))
          if(std::find(wedges.begin(), wedges.end(), space.wedge(hh)) == wedges.end()) wedges.push_back(space.wedge(hh));
        if(wedges.size() > 2) continue;
        int k = 0;
        std::array<long, 2> t_row{-1, -1};
        std::size_t side2 = wedges[0];
        if(wedges.size() == 2)
        {
          auto it = seam_of.find({wedges[0], wedges[1]});
          if(it == seam_of.end()) { it = seam_of.find({wedges[1], wedges[0]}); std::swap(wedges[0], wedges[1]); }
          if(it == seam_of.end()) continue;
          side2 = wedges[1];
          k = it->second.first;
          t_row = it->second.second;
        }
        struct Ring_corner { long row[2]; std::size_t side; };
        std::vector<Ring_corner> ring;  // the ring's corners, in order (row -1: not pinned)
        for(auto hh : CGAL::halfedges_around_target(halfedge(v, tm), tm))
        {
          Ring_corner rc;
          corner_rows(next(hh, tm), rc.row);  // the ring vertex after hh's source, in hh's face
          rc.side = space.wedge(hh);
          if(rc.row[0] < 0 || rc.row[1] < 0) rc.row[0] = rc.row[1] = -1;
          ring.push_back(rc);
        }
        const std::size_t d = ring.size();
        for(std::size_t i = 0; i < d; ++i)
          for(std::size_t j = i + 2; j < d; ++j)
          {
            if(ring[i].row[0] < 0 || ring[j].row[0] < 0 || (i == 0 && j == d - 1)) continue;  // (neighbours share a face)
            Pinned_face pf;
            pf.face = no_face;
            for(int c = 0; c < 2; ++c) pf.row[2][c] = -1;
            if(ring[i].side == ring[j].side)
              for(int c = 0; c < 2; ++c) { pf.row[0][c] = ring[i].row[c]; pf.row[1][c] = ring[j].row[c]; }
            else
            {
              // a on side 2, b on side 1: x_a - R^k x_b - t, in u and v
              const Ring_corner& a = ring[i].side == side2 ? ring[i] : ring[j];
              const Ring_corner& bc = ring[i].side == side2 ? ring[j] : ring[i];
              const C rot = quarter_turns(k);
              Sparse_row fre = cur[std::size_t(a.row[0])], fim = cur[std::size_t(a.row[1])];
              // R^k (bu + i bv) = (rr bu - ri bv) + i (ri bu + rr bv)
              for(const auto& e : cur[std::size_t(bc.row[0])]) { fre[e.first] -= rot.real() * e.second; fim[e.first] -= rot.imag() * e.second; }
              for(const auto& e : cur[std::size_t(bc.row[1])]) { fre[e.first] += rot.imag() * e.second; fim[e.first] -= rot.real() * e.second; }
              for(const auto& e : cur[std::size_t(t_row[0])]) fre[e.first] -= e.second;
              for(const auto& e : cur[std::size_t(t_row[1])]) fim[e.first] -= e.second;
              for(Sparse_row* fr : {&fre, &fim})
                for(auto it = fr->begin(); it != fr->end();) it = std::abs(it->second) <= 1e-12 ? fr->erase(it) : std::next(it);
              pf.row[0][0] = long(cur.size());
              cur.push_back(fre);
              pf.row[0][1] = long(cur.size());
              cur.push_back(fim);
              pf.row[1][0] = pf.row[1][1] = zero_index;
            }
            add_pinned(pf);
          }
      }
    }
    std::vector<double> column_value(N, std::numeric_limits<double>::quiet_NaN());
    std::vector<double> column_input(N, 0.);  // the unknowns' values at the input map
    for(std::size_t a = 0; a < nf; ++a) column_input[columns[a]] = g0[Eigen::Index(a)];
    std::vector<long> column_index(N, -1);  // a of column j
    for(std::size_t a = 0; a < nf; ++a) column_index[columns[a]] = long(a);
    // the value of constraint row i if all its unknowns are fixed (NaN otherwise). The global
    // translation s is not waited for: after the cones' substitution its coefficient is 0 in a
    // cone's own row and not in the others (a substituted cone column is the position, s
    // included), so it does not cancel between corners; while it is open, the integer nearest
    // its conditional value (what the greedy rounding will give it) stands in.
    auto row_value = [&](long i, const std::vector<double>& value) {
      double v = 0.;
      for(const auto& e : cur[std::size_t(i)])
      {
        double c = value[e.first];
        if(std::isnan(c) && e.first / 2 == m)
          c = column_index[e.first] >= 0 ? std::round(g[Eigen::Index(column_index[e.first])]) : column_input[e.first];
        if(std::isnan(c)) return std::numeric_limits<double>::quiet_NaN();
        v += e.second * c;
      }
      return v;
    };
    auto pinned_face_invalid = [&](const Pinned_face& pf) {
      double val[3][2];
      for(int k = 0; k < 3; ++k)
        for(int c = 0; c < 2; ++c)
          val[k][c] = pf.row[k][c] >= 0 ? row_value(pf.row[k][c], column_value) : std::numeric_limits<double>::quiet_NaN();
      // the values are integers (integer combinations of integers, to round-off)
      auto known = [&](int k) { return !std::isnan(val[k][0]) && !std::isnan(val[k][1]); };
      auto same = [](double p, double q) { return std::abs(p - q) < 0.5; };
      // (a pair of ring neighbours, Pinned_face::face == no_face, has no third corner: only the
      // first test applies. Their order on a common iso-line is not tested: the vertex between
      // them may cross the line)
      for(int a = 0; a < 3; ++a)
        for(int b = a + 1; b < 3; ++b)
          if(known(a) && known(b) && same(val[a][0], val[b][0]) && same(val[a][1], val[b][1])) return true;
      for(int c = 0; c < 2; ++c)
        if(!std::isnan(val[0][c]) && !std::isnan(val[1][c]) && !std::isnan(val[2][c]) && same(val[0][c], val[1][c]) &&
           same(val[1][c], val[2][c]))
          return true;
      if(known(0) && known(1) && known(2))
      {
        // twice the area of an integer triangle: an integer, at least 1 when positive
        const double o = (val[1][0] - val[0][0]) * (val[2][1] - val[0][1]) - (val[1][1] - val[0][1]) * (val[2][0] - val[0][0]);
        if(!(o > 0.5)) return true;
        // the corners of a face pinned by the integers move on straight lines from the input
        // to the rounded map (the homotopy, Integer_grid_options::max_homotopy_steps): twice
        // the area on the way, (1-t)^2 o0 + t^2 o + t(1-t) M, stays positive iff M > -2 sqrt(o0 o)
        // (a sliver of three cones turned the other way flips on the way: mannequin-devil.off)
        if(options.max_homotopy_steps <= 0) return false;
        double in[3][2];
        for(int k = 0; k < 3; ++k)
          for(int c = 0; c < 2; ++c) in[k][c] = row_value(pf.row[k][c], column_input);
        auto cross = [](double ax, double ay, double bx, double by) { return ax * by - ay * bx; };
        const double o0 = cross(in[1][0] - in[0][0], in[1][1] - in[0][1], in[2][0] - in[0][0], in[2][1] - in[0][1]);
        const double M = cross(in[1][0] - in[0][0], in[1][1] - in[0][1], val[2][0] - val[0][0], val[2][1] - val[0][1]) +
                         cross(val[1][0] - val[0][0], val[1][1] - val[0][1], in[2][0] - in[0][0], in[2][1] - in[0][1]);
        if(o0 > 0. && !(M > -2. * std::sqrt(o0 * o))) return true;
      }
      return false;
    };
    std::map<std::size_t, int> forced;  // column -> +1/-1: round up/down instead of to the nearest
    std::vector<double> column_g(N, 0.);
    std::vector<long> fix_order(N, -1);
    double worst = 0.;
    for(int pass = 0;; ++pass)
    {
      r.rounded = 0;
      r.max_rounding = 0.;
      r.consistent_roundings = 0;
      r.rounding_moves = 0;
      std::fill(column_value.begin(), column_value.end(), std::numeric_limits<double>::quiet_NaN());
      std::fill(face_weight.begin(), face_weight.end(), 1.);
      g = g0;
      std::vector<char> state(nf, 0);  // 0 open, 1 fixed
      std::vector<std::size_t> fixed;
      std::vector<double> b;
      std::vector<std::size_t> act(nf);  // the rows and columns of Cc, the conditional covariance
      std::vector<long> pos(nf);
      for(std::size_t a = 0; a < nf; ++a) { act[a] = a; pos[a] = long(a); }
      Eigen::MatrixXd Cc = S;
      std::size_t live = nf;
      for(;;)
      {
        // cone points first, then boundary lines, then the translations; closest to an integer first
        long best = -1;
        double best_d = 2.;
        int best_phase = 3;  // -1: the equalities, first
        for(std::size_t a : act)
        {
          if(state[a] != 0 || column_phase[columns[a]] > best_phase) continue;
          const double ga = g[Eigen::Index(a)], d = std::abs(ga - std::round(ga));
          if(column_phase[columns[a]] < best_phase || d < best_d) { best_d = d; best = long(a); best_phase = column_phase[columns[a]]; }
        }
        if(best < 0) break;
        const std::size_t a = std::size_t(best);
        const double ga = g[Eigen::Index(a)];
        const auto fo = forced.find(columns[a]);
        double target = equality_column[columns[a]] ? 0. : std::round(ga) + (fo == forced.end() ? 0 : fo->second);
        column_value[columns[a]] = target;
        if(!equality_column[columns[a]] && !column_pinned[columns[a]].empty())
        {
          auto consistent = [&]() {
            for(std::size_t pi : column_pinned[columns[a]])
              if(pinned_face_invalid(pinned[pi])) return false;
            return true;
          };
          if(!consistent())
          {
            // the other integers by distance to ga: on ga's side of the target first
            const double side = ga >= target ? 1. : -1.;
            bool found = false;
            for(double off : {side, -side, 2 * side, -2 * side})
            {
              column_value[columns[a]] = target + off;
              if(consistent()) { target += off; found = true; break; }
            }
            if(found) ++r.consistent_roundings;
            column_value[columns[a]] = target;
          }
        }
        column_g[columns[a]] = ga;
        fix_order[columns[a]] = long(fixed.size());
        const Eigen::Index pa = Eigen::Index(pos[a]);
        const double caa = Cc(pa, pa);
        state[a] = 1;
        --live;
        fixed.push_back(a);
        b.push_back(target);
        ++r.rounded;
        r.max_rounding = (std::max)(r.max_rounding, best_d);
        if(caa > 1e-13 * S(Eigen::Index(a), Eigen::Index(a)))
        {
          const Eigen::VectorXd c = Cc.col(pa);
          for(std::size_t k = 0; k < act.size(); ++k) g[Eigen::Index(act[k])] += c[Eigen::Index(k)] * (target - ga) / caa;
          Cc.noalias() -= c * (c.transpose() / caa);
        }
        if(live * 4 < act.size() * 3)
        {
          std::vector<std::size_t> keep;
          for(std::size_t k : act) if(state[k] == 0) keep.push_back(k);
          Eigen::MatrixXd D(Eigen::Index(keep.size()), Eigen::Index(keep.size()));
          for(std::size_t k = 0; k < keep.size(); ++k)
            for(std::size_t k2 = 0; k2 < keep.size(); ++k2) D(Eigen::Index(k2), Eigen::Index(k)) = Cc(pos[keep[k2]], pos[keep[k]]);
          Cc.swap(D);
          for(std::size_t k : act) pos[k] = -1;
          act.swap(keep);
          for(std::size_t k = 0; k < act.size(); ++k) pos[act[k]] = long(k);
          live = act.size();
        }
      }
      // the map for the fixed integers: z = z* + H^-1 F_F^T S_FF^-1 (b - F_F z*), up to twice
      // more on the residual (with a stiffened H, S_FF by conjugate gradients, not formed)
      const Eigen::Index kf = Eigen::Index(fixed.size());
      Eigen::SparseMatrix<double> FF(kf, Eigen::Index(N));
      {
        std::vector<Eigen::Triplet<double>> ft;
        for(Eigen::Index c = 0; c < kf; ++c)
          for(Eigen::SparseMatrix<double>::InnerIterator it(Ft, Eigen::Index(fixed[std::size_t(c)])); it; ++it)
            ft.emplace_back(int(c), int(it.row()), it.value());
        FF.setFromTriplets(ft.begin(), ft.end());
      }
      const Eigen::SparseMatrix<double> FFt = FF.transpose();
      const Eigen::Map<const Eigen::VectorXd> bF(b.data(), kf);
      // S_FF of the unstiffened H is a block of S (no solve); with a stiffened H, S_FF changes
      // by the few stiffened faces: conjugate gradients on it, preconditioned by the unstiffened
      // block, one solve per iteration (forming it took kf solves per stiffening round: 54% of
      // the run time on refined_elephant.off)
      std::unique_ptr<Eigen::LDLT<Eigen::MatrixXd>> base_block;
      auto solve_with_integers = [&](const Solver& sol, const Eigen::VectorXd& zs) {
        Eigen::VectorXd zz = zs;
        if(kf == 0) return zz;
        if(!base_block)
        {
          Eigen::MatrixXd SFF(kf, kf);
          for(Eigen::Index c = 0; c < kf; ++c)
            for(Eigen::Index c2 = 0; c2 < kf; ++c2)
              SFF(c2, c) = S(Eigen::Index(fixed[std::size_t(c2)]), Eigen::Index(fixed[std::size_t(c)]));
          base_block.reset(new Eigen::LDLT<Eigen::MatrixXd>(SFF));
        }
        const Eigen::LDLT<Eigen::MatrixXd>& P = *base_block;
        const bool is_base = &sol == &solver;
        for(int round = 0; round < 3; ++round)
        {
          const Eigen::VectorXd res = bF - FF * zz;
          const double rn = res.norm();
          if(!(rn > 1e-13 * (1. + bF.norm()))) break;
          Eigen::VectorXd lambda;
          if(is_base) lambda = P.solve(res);
          else
          {
            // preconditioned CG on S_FF(stiffened) lambda = res (symmetric positive definite)
            lambda = Eigen::VectorXd::Zero(kf);
            Eigen::VectorXd rr = res, zc = P.solve(rr), pc = zc;
            double rz = rr.dot(zc);
            bool broke = false;
            for(int it = 0; it < 200 && rr.norm() > 1e-12 * rn; ++it)
            {
              const Eigen::VectorXd q = FF * sol.solve(Eigen::VectorXd(FFt * pc));
              const double pq = pc.dot(q);
              if(!(pq > 0.)) { broke = true; break; }
              const double alpha = rz / pq;
              lambda += alpha * pc;
              rr -= alpha * q;
              zc = P.solve(rr);
              const double rz2 = rr.dot(zc);
              pc = zc + (rz2 / rz) * pc;
              rz = rz2;
#ifdef CGAL_SSP_QUAD_DEBUG
              if(rr.norm() <= 1e-12 * rn) std::cerr << "  stiffened S_FF: " << it + 1 << " CG iterations (kf " << kf << ")\n";
#endif
            }
            if(broke || !(rr.norm() <= 1e-9 * rn))
            {
              // not converged (a stiffening far from the preconditioner): S_FF formed, kf solves
              Eigen::MatrixXd SFF(kf, kf);
              for(Eigen::Index c0 = 0; c0 < kf; c0 += 64)
              {
                const Eigen::Index cols = (std::min)(Eigen::Index(64), kf - c0);
                const Eigen::MatrixXd X = sol.solve(Eigen::MatrixXd(FFt.middleCols(c0, cols)));
                SFF.middleCols(c0, cols) = FF * X;
              }
              lambda = Eigen::LDLT<Eigen::MatrixXd>(SFF).solve(res);
            }
          }
          zz += sol.solve(Eigen::VectorXd(FFt * lambda));
        }
        return zz;
      };
      Eigen::VectorXd z = solve_with_integers(solver, zstar);
      auto value = [&](std::size_t i, const Eigen::VectorXd& v) {
        double sum = 0;
        for(const auto& e : rows[i]) sum += e.second * v[Eigen::Index(e.first)];
        return sum;
      };
      // Stiffening: while the map with the integers fixed flips triangles, weigh the flipped
      // faces' Dirichlet term up and solve again (the integers stay), as the initial layout's
      // stiffening does; it can also move the folds elsewhere: the round with the fewest
      // flipped faces is kept
      bool retry = false;  // cones were moved: round again
      Eigen::VectorXd best_z;
      std::size_t best_flipped = std::size_t(-1);
      int best_round = 0;
      bool restored = false;
      bool searched = false;  // the rounding moves were tried
      for(int stiffening = 0;; ++stiffening)
      {
        r.unsatisfiable = 0;
        worst = 0.;
        // the result and its checks
        const Eigen::VectorXd xz = A * z;
        x.assign(n, C(0, 0));
        double disp = 0.;
        for(std::size_t w = 0; w < n; ++w)
        {
          x[w] = C(xz[Eigen::Index(2 * w)], xz[Eigen::Index(2 * w + 1)]);
          disp += std::abs(x[w] - C(xs[Eigen::Index(2 * w)], xs[Eigen::Index(2 * w + 1)]));
        }
        r.mean_displacement = n > 0 ? disp / double(n) : 0.;
        const std::vector<std::size_t> flipped = snap_and_find_flipped(x, stiffening == 0);
        // every constraint is integral when its coefficients over the integer unknowns are; one
        // left with a fractional coefficient (a cone no substitution made integral) may not be
        for(std::size_t i = 0; i < nr; ++i)
        {
          const double gi = value(i, z), d = std::abs(gi - std::round(gi));
          bool integer_coefficients = true;
          for(const auto& e : cur[i]) integer_coefficients = integer_coefficients && integral(e.second);
          if(d > 1e-6 && !integer_coefficients) ++r.unsatisfiable;
          else worst = (std::max)(worst, d);
        }
        r.implied = nr - r.unsatisfiable;
        r.flipped_faces = flipped.size();
#ifdef CGAL_SSP_QUAD_DEBUG
        std::cerr << "h " << h << " stiffening " << stiffening << ": " << flipped.size() << " flipped, worst " << worst << "\n";
#endif
        if(restored) break;
        if(stiffening == 0 && r.flipped_faces > 0 && r.unsatisfiable == 0 && pass < 4)
        {
          // the cones on one grid point first: they are fixed, no stiffening separates them;
          // stiffen once no cone is moved any more. Two cones near a flipped face (at most two
          // edges apart in the cut mesh: adjacent ones collapse their edge, decimated-max.obj
          // has a pair with one vertex between them) on one grid point are separated
          std::size_t added = 0;
          auto separate = [&](vertex_descriptor va, vertex_descriptor vb) {
            const auto ia = cone_column.find(va), ib = cone_column.find(vb);
            // the later one of the two cones, its closer call (once: forcing the other
            // coordinates too when a pair met again made elephant.off at 1000 quads fold more,
            // 29 -> 99 flipped faces)
            auto later = [&](std::size_t col) { return (std::max)(fix_order[col], fix_order[col + 1]); };
            const std::size_t col = later(ia->second) > later(ib->second) ? ia->second : ib->second;
            const std::size_t pick = std::abs(column_g[col] - std::round(column_g[col])) >
                                     std::abs(column_g[col + 1] - std::round(column_g[col + 1])) ? col : col + 1;
            if(forced.count(pick) || forced.count(pick ^ 1)) return;
            forced[pick] = column_g[pick] >= std::round(column_g[pick]) ? 1 : -1;
            ++added;
          };
          // a flipped face whose corners are all cones (a cluster of three, cactus.off) has its
          // orientation from the rounding alone: its latest cone goes to its other neighbour
          // in both coordinates
          for(std::size_t fi : flipped)
          {
            vertex_descriptor latest;
            long latest_order = -1;
            int cone_corners = 0;
            for(auto hh : CGAL::halfedges_around_face(halfedge(face_list[fi], tm), tm))
            {
              const auto it = cone_column.find(target(hh, tm));
              if(it == cone_column.end()) continue;
              ++cone_corners;
              const long order = (std::max)(fix_order[it->second], fix_order[it->second + 1]);
              if(!forced.count(it->second) && !forced.count(it->second + 1) && order > latest_order)
              {
                latest_order = order;
                latest = target(hh, tm);
              }
            }
            if(cone_corners < 3 || latest_order < 0) continue;
            const std::size_t col = cone_column[latest];
            for(std::size_t c : {col, col + 1}) forced[c] = column_g[c] >= std::round(column_g[c]) ? 1 : -1;
            ++added;
          }
          for(std::size_t fi : flipped)
            for(auto hh : CGAL::halfedges_around_face(halfedge(face_list[fi], tm), tm))
            {
              const auto va = target(hh, tm);
              if(!cone_column.count(va)) continue;
              const std::size_t wa = space.wedge(hh);
              std::vector<std::size_t> frontier(1, wa), seen(1, wa);
              for(int depth = 0; depth < 2; ++depth)
              {
                std::vector<std::size_t> next_frontier;
                for(std::size_t w : frontier)
                  for(std::size_t f2 : wedge_faces[w])
                    for(auto h2 : CGAL::halfedges_around_face(halfedge(face_list[f2], tm), tm))
                    {
                      const std::size_t w2 = space.wedge(h2);
                      if(std::find(seen.begin(), seen.end(), w2) != seen.end()) continue;
                      seen.push_back(w2);
                      next_frontier.push_back(w2);
                      const auto vb = target(h2, tm);
                      if(vb != va && x[w2] == x[wa] && cone_column.count(vb)) separate(va, vb);
                    }
                frontier.swap(next_frontier);
              }
            }
          if(added > 0) { retry = true; break; }
        }
        if(stiffening == 0 && !searched && r.flipped_faces > 0 && r.unsatisfiable == 0 && base_block)
        {
          // integers that no injective map has (cones rounded out of order): moves of single
          // integers by +-1 first, then the stiffening (improve_rounding())
          searched = true;
          // not the equalities (fixed to 0), nor an unknown with a fractional coefficient in a
          // constraint row (a cone no substitution made integral): that row is integral for
          // its present values only, and a move would break it
          std::vector<char> fractional(N, 0);
          for(std::size_t i = 0; i < nr; ++i)
            for(const auto& e : cur[i])
              if(!integral(e.second)) fractional[e.first] = 1;
          std::vector<char> movable(fixed.size());
          for(std::size_t c = 0; c < fixed.size(); ++c)
            movable[c] = !equality_column[columns[fixed[c]]] && !fractional[columns[fixed[c]]];
          // a move that makes a face pinned by the integers degenerate or clockwise (two fixed
          // corners on one grid point, say) is not taken, though it may lower the count: no map
          // with those integers is injective (armadillo.off: a cone moved onto the pinned wedge's
          // point took 11 flipped faces to 8, and the untangling then could not finish)
          // only faces the move makes invalid count: one already invalid must not freeze the
          // moves that could repair it elsewhere
          auto admissible = [&](std::size_t c, double step) {
            const std::size_t col = columns[fixed[c]];
            const double old = column_value[col];
            std::vector<char> was_invalid;
            was_invalid.reserve(column_pinned[col].size());
            for(std::size_t pi : column_pinned[col]) was_invalid.push_back(pinned_face_invalid(pinned[pi]));
            column_value[col] = old + step;
            bool ok = true;
            std::size_t k = 0;
            for(std::size_t pi : column_pinned[col]) ok = ok && (was_invalid[k++] || !pinned_face_invalid(pinned[pi]));
            column_value[col] = old;
            return ok;
          };
          auto moved = [&](std::size_t c, double step) { column_value[columns[fixed[c]]] += step; };
          r.rounding_moves = improve_rounding(A, solver, *base_block, FF, FFt, b, movable, xs, z, admissible, moved);
          if(r.rounding_moves > 0)
          {
            z = solve_with_integers(solver, zstar);
            --stiffening;  // the new integers' map checked as the first round
            continue;
          }
        }
        if(r.flipped_faces < best_flipped) { best_flipped = r.flipped_faces; best_z = z; best_round = stiffening; }
        r.stiffening_rounds = best_round;
        if(r.flipped_faces == 0 || r.unsatisfiable > 0 || stiffening >= options.max_stiffening_rounds)
        {
          if(r.flipped_faces <= best_flipped) break;
          z = best_z;  // check the best round again, and stop
          restored = true;
          continue;
        }
        for(std::size_t f : flipped) face_weight[f] *= options.stiffening_factor;
        L = laplacian();
        const Eigen::SparseMatrix<double> Hs = At * L * A;
        if(!stiff_solver)
        {
          stiff_solver.reset(new Solver());
          stiff_solver->analyzePattern(Hs);
        }
        Solver& stiff = *stiff_solver;
        stiff.factorize(Hs);
        if(stiff.info() != Eigen::Success) break;
        z = solve_with_integers(stiff, stiff.solve(At * (L * xs)));
      }
      z_result = z;  // for the re-optimization: the map and the integers it keeps
      fixed_rows = FF;
#ifdef CGAL_SSP_QUAD_DEBUG
      std::cerr << "h " << h << " pass " << pass << ": " << r.flipped_faces << " flipped, " << r.consistent_roundings << " consistent roundings, " << (retry ? "cones moved" : "no cone moved") << "\n";
#endif
      if(!retry) break;
    }
    r.repairs = forced.size();
    std::ostringstream s;
    if(r.unsatisfiable > 0)
      s << r.unsatisfiable << " integer constraints could not be met (fractional coefficients over the integer unknowns)";
    else if(worst > 1e-6)
      s << "the rounded constraints hold only to " << worst << " (ill-conditioned system)";
    else if(r.flipped_faces > 0)
      s << "the rounded map flips " << r.flipped_faces << " triangles at quad size " << h;
    r.message = s.str();
    r.ok = r.message.empty();
    return r;
  }
};

} // namespace internal

namespace internal {

// compute_integer_grid_map(), with `accept(message)` called on each map written to `out` (the
// extraction of its quads, for quad_mesh_from_seamless_map()): a map it refuses is replaced by
// the rounded map if the re-optimized one was written, then retried on a finer grid
template <class TriangleMesh, class CornerUVMap, class OutUVMap, class Accept>
Integer_grid_report compute_integer_grid_map(const TriangleMesh& tm, const Seamless_space<TriangleMesh>& space,
                                             CornerUVMap uv, OutUVMap out, const Integer_grid_options& options, Accept accept)
{
  const auto t0 = std::chrono::steady_clock::now();
  Integer_grid_quantizer<TriangleMesh, CornerUVMap> q(tm, space, uv, options);
  Integer_grid_report r;
  std::string message;
  if(!q.read_input(message))
  {
    r.message = message;
    return r;
  }
  double h = options.quad_size;
  if(!(h > 0)) h = std::sqrt(std::abs(q.uv_area) / double((std::max)(std::size_t(1), options.target_quads)));
  if(!(h > 0) || !std::isfinite(h))
  {
    r.message = "the quad size is not positive";
    return r;
  }
  auto write = [&]() {
    for(auto hh : halfedges(tm))
    {
      if(is_border(hh, tm)) continue;
      typedef typename boost::property_traits<OutUVMap>::value_type Point_2;
      const auto c = q.x[space.wedge(hh)];
      put(out, hh, Point_2(c.real(), c.imag()));
    }
  };
  // a valid map: re-optimized, written and offered to accept(), then the rounded map if the
  // re-optimized one is refused (its cells may not make a polygon mesh where the rounded map's
  // do: holes.off at 1000 quads, a cell with a repeated vertex)
  auto finish = [&](Integer_grid_report& rr) {
    // (an untangled map was re-optimized by untangle(), and there is no rounded map to go back to)
    const std::vector<std::complex<double>> rounded = q.x;
    if(options.optimization.max_iterations > 0 && !rr.untangled && !rr.continued) q.reoptimize(rr);
    // (the foldover-free re-optimization keeps the windings of its start; the untangling may not)
    rr.wound_vertices = q.changed_windings();
    if(rr.wound_vertices > 0)
    {
      std::ostringstream s;
      s << "the integer-grid map winds " << rr.wound_vertices << " vertices otherwise than the input (angle sums changed by "
        << "full turns: flip-free, not locally injective) at quad size " << rr.quad_size;
      rr.message = s.str();
      rr.ok = false;
      return false;
    }
    write();
    if(accept(rr.message)) return true;
    if(rr.optimization.kept && !rr.untangled && !rr.continued)
    {
      q.x = rounded;
      rr.optimization.kept = false;
      write();
      if(accept(rr.message)) return true;
    }
    rr.ok = false;
    return false;
  };
  // flips, roundings that leave a dependent constraint non-integral and maps whose cells are
  // refused are retried on a finer grid; if every grid fails, the attempt with the fewest
  // flipped faces is untangled (untangling first, at the coarse grids, gave maps whose cells
  // were refused more often than the refinement did: camelhead, fertility, holes)
  struct Attempt { Integer_grid_report report; Eigen::VectorXd z; Eigen::SparseMatrix<double, Eigen::RowMajor> rows; };
  std::optional<Attempt> fewest_flips;
  bool done = false;
  for(int attempt = 0; attempt <= (std::max)(0, options.max_refinements) && !done; ++attempt, h *= options.refinement_factor)
  {
    r = q.run(h);
    r.attempts = attempt + 1;
    if(!r.ok && r.unsatisfiable == 0 && r.flipped_faces > 0 && options.max_homotopy_steps > 0)
    {
      Integer_grid_report c = r;
      q.homotopy(c);
      if(c.ok) r = c;
      else r.homotopy_steps = c.homotopy_steps;
    }
    if(r.ok) done = finish(r);
    else if(r.unsatisfiable == 0 && r.flipped_faces > 0 &&
            (!fewest_flips || r.flipped_faces < fewest_flips->report.flipped_faces))
      fewest_flips = Attempt{r, q.z_result, q.fixed_rows};
  }
  if(!done && fewest_flips && options.max_untangling_rounds > 0)
  {
    const int attempts = r.attempts;
    const Integer_grid_report last = r;
    r = fewest_flips->report;
    r.attempts = attempts;
    q.z_result = fewest_flips->z;
    q.fixed_rows = fewest_flips->rows;
    q.untangle(r);
    if(r.ok) done = finish(r);
    if(!done && !r.untangled)
    {
      const int rounds = r.untangling_rounds;
      r = last;  // report the finest grid's failure
      r.untangling_rounds = rounds;
    }
  }
  // (not for constraints that could not be made integral: another quadratic does not change them)
  if(!done && r.unsatisfiable == 0 && options.fallback_displacement_smoothness > 0 &&
     options.displacement_smoothness != options.fallback_displacement_smoothness)
  {
    Integer_grid_options again = options;
    again.displacement_smoothness = options.fallback_displacement_smoothness;
    again.fallback_displacement_smoothness = 0.;
    const Integer_grid_report first = r;
    r = compute_integer_grid_map(tm, space, uv, out, again, accept);
    r.smoothness_fallback = true;
    r.first_pass_attempts = first.attempts;
    if(!r.ok) r.message = first.message + "; redone with the bi-Laplacian term: " + r.message;
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

} // namespace internal

/// \ingroup PkgShearSeamlessParameterizationQuads
/// turns a seamless map into an integer-grid map for quad size `h` (quantization, the step
/// between the pipeline and `extract_quads()`): the map is scaled by `1 / h` and the integer
/// constraints - every seam translation `t = uv(p2) - i^k uv(p1)` (complex-linear in the free
/// unknowns of `space`, see `Seamless_space::terms()`), every cone point (cones are found from
/// the UV angle sums) and, optionally, the constant coordinate of every boundary edge - are
/// made integral. First a change of variables makes them integer combinations of independent
/// unknowns (a cone's position, a fraction of translations in `space`'s unknowns, replaces
/// one of them); those unknowns are rounded greedily, cones first, the one closest to an
/// integer first, each time re-solving for the map closest to the scaled input (Dirichlet
/// energy of the difference; one Cholesky factorization, the problem reduced to the
/// unknowns' values and conditioned on each rounding, a rank-1 update), after mixed-integer
/// quadrangulation \cgalCite{bommes2009mixed}. A global translation is free. Two cones on
/// nearby vertices (at most two edges apart) rounded to one grid point are separated (the
/// later one rounded to its other neighbour); where the rounded map flips triangles, single
/// integers are moved by +-1 while that lowers the flips (`Integer_grid_options::max_rounding_moves`);
/// a map that still flips triangles is stiffened (the
/// flipped faces' weight raised, `Integer_grid_options::max_stiffening_rounds`) and, if it still
/// flips, optionally carried from the input to the integers by a homotopy that flips nothing
/// (`Integer_grid_options::max_homotopy_steps`, off by default) or else untangled with the
/// integers fixed (`Integer_grid_options::max_untangling_rounds`). The
/// map is checked for flipped triangles (exact orientation, after the snapping of
/// `extract_quads()`); if it flips or a constraint could not be made integral, the quantization
/// is redone with a finer grid (`Integer_grid_options::refinement_factor`), and if it still
/// fails the report says so and `out` is not written. A valid map is then re-optimized with its
/// integers fixed (`Integer_grid_options::optimization`, `reoptimize_integer_grid_map()`).
/// Refused at once: an input map with an interior cone of index 3 (a quad vertex of valence 1;
/// `Parameterization_options::max_cone_index`). Refused like a flip: a map that winds an
/// interior vertex otherwise than the input (its UV angle sum changed by full turns,
/// `Integer_grid_report::wound_vertices`; the untangling can leave such).
/// \tparam TriangleMesh a `CGAL::Surface_mesh` over a Cartesian kernel with `double` coordinates
/// \tparam CornerUVMap a `ReadablePropertyMap` from halfedges to a 2D point: the seamless map
///         (corner at `target(h)` in `face(h)`), e.g. as `parameterize()` writes it
/// \tparam OutUVMap a `WritablePropertyMap` from halfedges to a 2D point type with an `(x, y)`
///         constructor: receives the integer-grid map, in grid units (for `extract_quads()`)
/// \param tm the mesh
/// \param space the seamless space of the map's cut (built from the pipeline's `"e:on_seam"`,
///        `"f:frame_angle"` and `"e:matching"` maps)
/// \param uv the seamless map
/// \param out receives the integer-grid map
/// \param options the quad size and the repair
/// \return the report
template <class TriangleMesh, class CornerUVMap, class OutUVMap>
Integer_grid_report compute_integer_grid_map(const TriangleMesh& tm, const Seamless_space<TriangleMesh>& space,
                                             CornerUVMap uv, OutUVMap out,
                                             const Integer_grid_options& options = Integer_grid_options())
{
  return internal::compute_integer_grid_map(tm, space, uv, out, options, [](std::string&) { return true; });
}

/// \ingroup PkgShearSeamlessParameterizationQuads
/// the quad mesh of a seamless map computed by `parameterize()`: rebuilds its seamless space
/// from the property maps the pipeline leaves on the mesh (`"e:on_seam"`, `"f:frame_angle"`,
/// `"e:matching"`), runs `compute_integer_grid_map()` and `extract_quads()` on each map it
/// writes: a map whose cells do not make a polygon mesh is replaced by the rounded map (if it
/// was re-optimized) and then retried on a finer grid, as a map that flips is. The quads of
/// the valid map with a folded corner are then relaxed (`relax_folded_quads()`, with the
/// `"e:sharp"` edges kept, `Integer_grid_options::relaxation`, `Integer_grid_report::relaxation`).
/// \tparam SurfaceMesh a `CGAL::Surface_mesh` over a Cartesian kernel with `double` coordinates
/// \tparam CornerUVMap a `ReadablePropertyMap` from halfedges to a 2D point: the seamless map
/// \tparam Point_3 the point type of the quad mesh
/// \param tm the mesh, with the pipeline's property maps
/// \param uv the seamless map
/// \param quads receives the quad mesh
/// \param options the quad size
/// \param extraction if not null, receives the extraction's report (status `Trace_failed` with
///        an explaining message if the quantization failed and nothing was extracted)
/// \return the quantization's report; `ok` is also false when the extraction failed
template <class SurfaceMesh, class CornerUVMap, class Point_3>
Integer_grid_report quad_mesh_from_seamless_map(const SurfaceMesh& tm, CornerUVMap uv, CGAL::Surface_mesh<Point_3>& quads,
                                               const Integer_grid_options& options = Integer_grid_options(),
                                               Quad_extraction_report* extraction = nullptr)
{
  typedef typename boost::graph_traits<SurfaceMesh>::edge_descriptor edge_descriptor;
  typedef typename boost::graph_traits<SurfaceMesh>::face_descriptor face_descriptor;
  Integer_grid_report r;
  Quad_extraction_report qr;
  quads.clear();
  const auto seam = tm.template property_map<edge_descriptor, bool>("e:on_seam");
  const auto angle = tm.template property_map<face_descriptor, double>("f:frame_angle");
  const auto matching = tm.template property_map<edge_descriptor, int>("e:matching");
  if(!seam.second || !angle.second || !matching.second)
    r.message = "the mesh has no \"e:on_seam\", \"f:frame_angle\" or \"e:matching\" map (run parameterize() first)";
  else
  {
    Seamless_space<SurfaceMesh> space;
    if(space.build(tm, seam.first, angle.first, matching.first) != OK)
      r.message = "the seamless space could not be rebuilt: " + space.message();
    else
    {
      auto grid = get(CGAL::dynamic_halfedge_property_t<typename boost::property_traits<CornerUVMap>::value_type>(), tm);
      // the extraction is part of each attempt: a map whose cells are refused is retried
      r = internal::compute_integer_grid_map(tm, space, uv, grid, options, [&](std::string& message) {
        qr = extract_quads(tm, grid, quads);
        if(!qr.ok()) message = "quad extraction: " + qr.message;
        return qr.ok();
      });
    }
  }
  if(r.ok && qr.ok())
  {
    // folded corners at cones of index +1 (see relax_folded_quads()); the feature curves stay
    const auto sharp = tm.template property_map<edge_descriptor, bool>("e:sharp");
    if(sharp.second)
      r.relaxation = relax_folded_quads(tm, sharp.first, quads, qr, options.relaxation);
    else
      r.relaxation = relax_folded_quads(tm, CGAL::Constant_property_map<edge_descriptor, bool>(false), quads, qr, options.relaxation);
    const auto cones = tm.template property_map<typename boost::graph_traits<SurfaceMesh>::vertex_descriptor, int>("v:cone_index");
    if(cones.second) r.valences_off_cones = count_valences_off_cones(tm, cones.first, qr);
  }
  if(!r.message.empty() && qr.ok() && qr.vertices == 0)
  {
    qr.status = Quad_extraction_status::Trace_failed;
    qr.message = "not extracted: " + r.message;
  }
  if(extraction != nullptr) *extraction = qr;
  return r;
}

/// \ingroup PkgShearSeamlessParameterizationQuads
/// the results of `write_quads_of_seamless_map()`.
struct Quad_mesh_output
{
  Integer_grid_report grid;               ///< the quantization
  Quad_extraction_report extraction;      ///< the extraction
  Quad_quality_statistics quality;        ///< the quality of the quads
  /// returns a few lines for a program's output
  std::string summary() const
  {
    std::ostringstream s;
    s << "quads       h " << grid.quad_size << " (" << grid.attempts << " quantization" << (grid.attempts == 1 ? "" : "s")
      << (grid.smoothness_fallback ? " redone with the bi-Laplacian term after " + std::to_string(grid.first_pass_attempts) : std::string())
      << ", " << grid.rounded << " rounded, " << grid.rounding_moves << " rounding moves, " << grid.implied
      << " implied integer constraints): " << extraction.quads
      << " quads, " << extraction.vertices << " vertices, " << extraction.irregular_vertices.size()
      << " irregular, genus " << extraction.genus << (extraction.closed ? ", closed" : "")
      << (extraction.manifold ? ", manifold" : "") << ", " << grid.seconds << " s\n";
    if(grid.valences_off_cones > 0)
      s << "quads       " << grid.valences_off_cones << " vertices with a valence other than their cone's (the map winds vertices)\n";
    if(grid.optimization.ran)
      s << "integers    fixed " << grid.optimization.fixed_unknowns << " unknowns; energy " << grid.optimization.initial_energy
        << " -> " << grid.optimization.final_energy << " in " << grid.optimization.iterations << " Newton iterations"
        << (grid.optimization.kept ? "" : " (not kept: the rounded map is written)") << ", " << grid.optimization.seconds << " s\n";
    else
      s << "integers    the rounded map, not re-optimized\n";
    if(grid.relaxation.folded_corners_before > 0)
      s << "relaxed     " << grid.relaxation.moved_vertices << " quad vertices moved on the surface: folded corners "
        << grid.relaxation.folded_corners_before << " -> " << grid.relaxation.folded_corners_after << " (" << grid.relaxation.rounds
        << " rounds, " << grid.relaxation.seconds << " s)\n";
    if(extraction.quads > 0 && extraction.ok())
      s << "quality     mean |angle - 90| " << quality.mean_angle_deviation << " deg, within 10 deg "
        << quality.fraction_within_10_degrees << ", scaled Jacobian mean " << quality.mean_scaled_jacobian << " min "
        << quality.min_scaled_jacobian << ", edge length spread " << quality.edge_length_deviation << "\n";
    return s.str();
  }
};

/// \ingroup PkgShearSeamlessParameterizationQuads
/// `quad_mesh_from_seamless_map()`, the quality of the quads and `write_quad_mesh_obj()`: the
/// quad mesh of a seamless map computed by `parameterize()`, written to an OBJ file (only if
/// it is valid).
/// \return whether the file was written; `message` says why not
template <class SurfaceMesh, class CornerUVMap>
bool write_quads_of_seamless_map(const SurfaceMesh& tm, CornerUVMap uv, const std::string& filename,
                                 const Integer_grid_options& options, Quad_mesh_output& output, std::string& message)
{
  typedef typename boost::property_traits<typename boost::property_map<SurfaceMesh, CGAL::vertex_point_t>::const_type>::value_type Point_3;
  CGAL::Surface_mesh<Point_3> quads;
  output.grid = quad_mesh_from_seamless_map(tm, uv, quads, options, &output.extraction);
  if(!output.grid.ok)
  {
    message = output.grid.message;
    return false;
  }
  output.quality = quad_quality(quads);
  return write_quad_mesh_obj(filename, quads, &message) == OK;
}

/// \ingroup PkgShearSeamlessParameterizationQuads
/// the quad size `h` that `compute_integer_grid_map()` starts from for a map of `tm` as
/// `parameterize()` writes it (UV area = surface area): `options.quad_size` if positive, else
/// `sqrt(area / options.target_quads)`
template <class TriangleMesh>
double initial_quad_size(const TriangleMesh& tm, const Integer_grid_options& options)
{
  if(options.quad_size > 0.) return options.quad_size;
  const auto vpm = get(CGAL::vertex_point, tm);
  double area = 0.;
  for(auto f : faces(tm))
  {
    const auto h = halfedge(f, tm);
    area += Triangle_jacobian(get(vpm, source(h, tm)), get(vpm, target(h, tm)), get(vpm, target(next(h, tm), tm))).area();
  }
  return std::sqrt(area / double((std::max)(std::size_t(1), options.target_quads)));
}

/// \ingroup PkgShearSeamlessParameterizationQuads
/// `options` changed for a map whose quad mesh is wanted (`quad_mesh_from_seamless_map()` with
/// `grid`), as `ssp_parameterize --quads` runs it: the boundary edges become iso-lines
/// (`Parameterization_options::boundary_iso_lines`: a quad mesh's boundary is made of quad
/// edges), no interior cone gets index 3 (`max_cone_index = 2`: a quad vertex of valence 1),
/// and, unless `options.field` merges cones already, opposite cones closer than
/// `merge_quad_sizes` times the quad size (`initial_quad_size()`) are cancelled
/// (`Cross_field_options::cone_merge_length`): a +1/-1 pair of the smooth field closer than a
/// grid unit is rounded to integer points whose order no injective map keeps at any grid size
/// tried (mannequin-devil.off: 157 cones, flipped triangles down to h / 4; with the pairs
/// within 1.5 h cancelled, a valid quad mesh at the first or second grid), for a little more
/// distortion; 0 keeps every cone.
template <class TriangleMesh>
Parameterization_options parameterization_options_for_quads(const TriangleMesh& tm, const Integer_grid_options& grid,
                                                            Parameterization_options options = Parameterization_options(),
                                                            double merge_quad_sizes = 1.5)
{
  options.boundary_iso_lines = true;
  options.max_cone_index = (std::min)(options.max_cone_index, 2);
  if(merge_quad_sizes > 0. && !(options.field.cone_merge_distance > 0.) && !(options.field.cone_merge_length > 0.))
    options.field.cone_merge_length = merge_quad_sizes * initial_quad_size(tm, grid);
  return options;
}

} // namespace Shear_seamless_parameterization
} // namespace CGAL

#endif // CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_INTEGER_GRID_MAP_H
