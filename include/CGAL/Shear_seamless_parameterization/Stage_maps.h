// Copyright (c) 2026 The Shear_seamless_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Shear_seamless_parameterization team

#ifndef CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_STAGE_MAPS_H
#define CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_STAGE_MAPS_H

#include <cstddef>
#include <tuple>
#include <type_traits>
#include <utility>

namespace CGAL {
namespace Shear_seamless_parameterization {

/// \ingroup PkgShearSeamlessParameterizationOptimizer
/// Whether the pipeline reads a stage's property map (the caller gives the stage's result:
/// the stage is skipped) or writes it (the caller receives the stage's result).
enum class Map_use
{
  Input,  ///< given by the caller: read, the stage is skipped, the map is not written
  Output  ///< computed by the pipeline and written into the map
};

namespace internal {

// an empty slot of Stage_maps
struct Not_given {};

// one slot: a property map and how it is used
template <class Map>
struct Stage_map_slot
{
  Map map;
  Map_use use;
};

template <class T>
struct is_given_slot : std::false_type {};
template <class Map>
struct is_given_slot<Stage_map_slot<Map>> : std::true_type {};

template <bool Take, class New, class Old>
decltype(auto) pick(const New& n, const Old& o)
{
  if constexpr(Take) return n; else return o;
}

template <std::size_t I, class New, class Tuple, std::size_t... K>
auto replace_slot(const Tuple& t, const New& n, std::index_sequence<K...>)
{
  return std::tuple<std::conditional_t<K == I, New, std::tuple_element_t<K, Tuple>>...>(
      pick<K == I>(n, std::get<K>(t))...);
}

} // namespace internal

/// \ingroup PkgShearSeamlessParameterizationOptimizer
/// The property maps of the stages of `Shear_seamless_parameterizer_3::parameterize()`: for
/// each stage, a map of the caller's that the pipeline reads (`Map_use::Input`: the stage's
/// result is given, the stage is skipped) or writes (`Map_use::Output`: the caller receives
/// it). A stage without a map is computed, and its result is written to the documented
/// default property map of the mesh (`"e:sharp"`, `"f:frame_angle"`, `"e:matching"`,
/// `"v:cone_index"`, `"e:on_seam"`), as `parameterize()` always did.
///
/// Made by chaining, each call returning a new object with one more map (the type records the
/// maps' types, so nothing is type-erased and reading a map is a plain `get()`):
/// \code
/// auto maps = SSP::Stage_maps<>().cone_index_map(my_cones, SSP::Map_use::Input)
///                                .seam_map(my_seams, SSP::Map_use::Output);
/// \endcode
/// The stages and their maps:
/// - `vertex_point_map()`: the points (input only; default: the mesh's own points);
/// - `feature_edge_map()`: edge -> `bool`, the edges the field is aligned with (input: replaces
///   the detection of sharp edges and `"e:user_feature"`; output: receives the features used);
/// - `frame_angle_map()`: face -> `double`, the cross field (its angle in the face's local
///   basis, as `compute_cross_field()` writes it);
/// - `cone_index_map()`: vertex -> `int`, cone indices in quarter turns (input without a
///   field: the smoothest field with exactly these cones is computed,
///   `compute_cross_field_with_cones()`);
/// - `matching_map()`: edge -> `int`, period jumps 0..3 (input, with a given field: used instead
///   of the field's rounding; the cones follow from them, `compute_cone_indices()`);
/// - `seam_map()`: edge -> `bool`, the cut (input: must cut the mesh into one disk through
///   every cone);
/// - `start_uv_map()`: halfedge -> 2D point, the UV of the corner at `target(h)` in `face(h)`
///   (input only): the start of the optimization instead of the initial layout, projected
///   onto the seamless maps; without seams and field, they are taken from it.
template <class Slots = std::tuple<internal::Not_given, internal::Not_given, internal::Not_given, internal::Not_given,
                                   internal::Not_given, internal::Not_given, internal::Not_given>>
class Stage_maps
{
public:
  /// the slots' types
  typedef Slots Slots_type;
  /// the slots' positions
  enum Slot { Vertex_points = 0, Feature_edges, Frame_angles, Cone_indices, Matchings, Seams, Start_uv };

  Stage_maps() = default;
  /// (from the slots)
  explicit Stage_maps(const Slots& s) : m_slots(s) {}

  /// returns the slot `I` (`internal::Not_given` or a map with its use)
  template <std::size_t I>
  const auto& slot() const { return std::get<I>(m_slots); }
  /// whether slot `I` holds a map
  template <std::size_t I>
  static constexpr bool has() { return internal::is_given_slot<std::tuple_element_t<I, Slots>>::value; }
  /// whether slot `I` holds a map the pipeline reads
  template <std::size_t I>
  bool is_input() const
  {
    if constexpr(has<I>()) return std::get<I>(m_slots).use == Map_use::Input;
    else return false;
  }
  /// whether slot `I` holds a map the pipeline writes
  template <std::size_t I>
  bool is_output() const
  {
    if constexpr(has<I>()) return std::get<I>(m_slots).use == Map_use::Output;
    else return false;
  }

  /// the points (a `ReadablePropertyMap` from vertices to 3D points)
  template <class Map>
  auto vertex_point_map(Map m) const { return with<Vertex_points>(m, Map_use::Input); }
  /// the feature edges (edges to `bool`)
  template <class Map>
  auto feature_edge_map(Map m, Map_use use = Map_use::Input) const { return with<Feature_edges>(m, use); }
  /// the cross field (faces to `double`)
  template <class Map>
  auto frame_angle_map(Map m, Map_use use = Map_use::Output) const { return with<Frame_angles>(m, use); }
  /// the cone indices (vertices to `int`)
  template <class Map>
  auto cone_index_map(Map m, Map_use use = Map_use::Output) const { return with<Cone_indices>(m, use); }
  /// the matchings (edges to `int`)
  template <class Map>
  auto matching_map(Map m, Map_use use = Map_use::Output) const { return with<Matchings>(m, use); }
  /// the seams (edges to `bool`)
  template <class Map>
  auto seam_map(Map m, Map_use use = Map_use::Output) const { return with<Seams>(m, use); }
  /// the start corner UVs (halfedges to a 2D point type)
  template <class Map>
  auto start_uv_map(Map m) const { return with<Start_uv>(m, Map_use::Input); }

private:
  template <std::size_t I, class Map>
  auto with(Map m, Map_use use) const
  {
    auto t = internal::replace_slot<I>(m_slots, internal::Stage_map_slot<Map>{m, use},
                                       std::make_index_sequence<std::tuple_size<Slots>::value>());
    return Stage_maps<decltype(t)>(t);
  }

  Slots m_slots;
};

} // namespace Shear_seamless_parameterization
} // namespace CGAL

#endif // CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_STAGE_MAPS_H
