// Copyright (c) 2026 The Shear_seamless_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Shear_seamless_parameterization team

#ifndef CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_IO_READ_REPORT_H
#define CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_IO_READ_REPORT_H

#include <CGAL/Shear_seamless_parameterization/check_input.h>

#include <array>
#include <string>
#include <vector>

namespace CGAL {
namespace Shear_seamless_parameterization {

/// \ingroup PkgShearSeamlessParameterizationIO
/// What `read_triangle_mesh()` may change in the input to make a triangle mesh of it.
struct Read_options
{
  /// triangulate faces with more than three vertices (no vertex is added); the input face of
  /// every triangle is kept in the face property map `"f:input_face"`. Off: such a face is an
  /// error (`ERROR_NON_TRIANGLE_FACE`).
  bool triangulate = true;
  /// reorient faces so that neighbouring faces agree (each component keeps the orientation of
  /// most of its faces; a closed component whose faces disagree is oriented outward). Off: an
  /// inconsistently oriented input is an error (`ERROR_INCONSISTENT_ORIENTATION`). A
  /// non-orientable surface is always an error unless `repair` is set.
  bool orient = true;
  /// accept several connected components (the mesh of each can be parameterized on its own,
  /// see `parameterize_each_component()`). Off: `ERROR_MULTIPLE_COMPONENTS`.
  bool allow_several_components = true;
  /// repair instead of refusing: merge vertices at the same position, drop repeated
  /// consecutive vertices of a face, split faces pinched at a repeated vertex, remove faces
  /// with fewer than three distinct vertices and duplicate faces (what
  /// `CGAL::Polygon_mesh_processing::repair_polygon_soup()` does, keeping track of the input
  /// numbers), cut the surface apart at non-manifold edges and vertices with
  /// `CGAL::Polygon_mesh_processing::orient_polygon_soup()` (which also cuts a non-orientable
  /// surface open), and remove the triangles `check_input()` calls degenerate by edge flips
  /// (caps) and edge collapses (needles), as
  /// `CGAL::Polygon_mesh_processing::remove_degenerate_faces()` does for exactly degenerate ones
  /// (that function itself is not used: it would double the compile time of every program that
  /// reads a mesh). Everything done is counted in `Read_report` and described in its notes.
  bool repair = false;
  /// turn OBJ polylines (`l` records) whose consecutive vertices are mesh edges into user
  /// feature edges (edge property map `"e:user_feature"`)
  bool read_feature_polylines = true;
  /// keep the texture coordinates of an OBJ file (`vt` records, faces `v/vt` or `v/vt/vn`) per
  /// face corner, in the halfedge property map `"h:input_uv"` of the mesh (value type the
  /// kernel's `Point_2`; `get(map, h)` is the UV of the corner at `target(h)` in `face(h)`), e.g.
  /// to start from a map made elsewhere (`Map_from_corner_uv.h`). The corners follow the
  /// triangulation of polygons, reoriented faces, the repairs of polygons and the cutting at
  /// non-manifold vertices; the map is only made if every face has a `vt` index at every corner
  /// (otherwise a note says why there is none) and is removed again if degenerate triangles
  /// were repaired by edge flips and collapses (they change the corners). With this option a
  /// `vt` index out of range, a malformed one or a `vt` that is not a finite number is an error
  /// (`ERROR_CANNOT_READ_FILE`, naming the line). Off (the default), `vt` are counted and
  /// ignored. Other formats have no texture coordinates (a note says so).
  bool read_texture_coordinates = false;
  /// weld the vertices that are at the same position (within `weld_tolerance`) before the mesh
  /// is built: the common layout of a mesh with a UV map in which every vertex has one `vt`
  /// and the vertices are duplicated along the seams (the file's surface is cut open along
  /// them). The faces then share the welded vertices, and the corner UVs (with
  /// `read_texture_coordinates`) stay per corner, so the map's seams are found again from the
  /// UVs (`seams_from_corner_uv()`). The welded-away vertices keep their numbers in the OBJ
  /// output (as vertices no face uses, see `Read_report::vertices_not_in_mesh`); polylines
  /// follow the welding. Counted in `Read_report::welded_vertices`, described in a note.
  bool weld_vertices = false;
  /// the distance below which `weld_vertices` welds two vertices, relative to the diagonal of
  /// the bounding box of the vertices used by faces (0: identical coordinates only)
  double weld_tolerance = 1e-9;
};

/// \ingroup PkgShearSeamlessParameterizationIO
/// An input vertex that has no vertex in the mesh built by `read_triangle_mesh()` (no face
/// uses it, or a repair merged or removed it), kept so that outputs can keep the input's
/// vertex numbering (`write_obj_with_uv()` writes it as a `v` line that no face uses).
struct Input_vertex
{
  std::size_t index = 0;                 ///< its 0-based index in the input file
  std::array<double, 3> point{{0, 0, 0}}; ///< its position
};

/// \ingroup PkgShearSeamlessParameterizationIO
/// What `read_triangle_mesh()` read and what it did to the input.
struct Read_report
{
  std::string format;                      ///< "OFF", "OBJ", "PLY (binary big-endian)", "STL (ASCII)", ...
  std::size_t input_vertices = 0;          ///< vertices in the file (STL: points after welding identical ones)
  std::size_t input_faces = 0;             ///< faces in the file
  std::size_t input_polylines = 0;         ///< polylines (OBJ `l` records) in the file
  std::size_t isolated_vertices = 0;       ///< input vertices that no face uses (not in the mesh)
  std::size_t triangulated_faces = 0;      ///< input faces with more than three vertices, triangulated
  std::size_t reoriented_faces = 0;        ///< input faces whose orientation was reversed
  std::size_t components = 0;              ///< connected components of the mesh
  std::size_t feature_edges = 0;           ///< edges marked in `"e:user_feature"` from the polylines
  std::size_t feature_segments_not_edges = 0; ///< polyline segments whose two vertices share no mesh edge
  std::size_t repaired = 0;                ///< repair operations done (0 without `Read_options::repair`)
  std::size_t merged_vertices = 0;         ///< repair: vertices merged with a vertex at the same position
  std::size_t removed_faces = 0;           ///< repair: faces removed (fewer than three distinct vertices, duplicates)
  std::size_t split_faces = 0;             ///< repair: faces pinched at a repeated vertex, split
  std::size_t duplicated_vertices = 0;     ///< repair: vertex copies made to cut non-manifold edges and vertices
  std::size_t degenerate_faces_removed = 0; ///< repair: degenerate triangles removed (collapses, flips)
  /// vertices welded to another vertex at the same position (`Read_options::weld_vertices`)
  std::size_t welded_vertices = 0;
  std::size_t input_texture_coordinates = 0; ///< OBJ `vt` records in the file
  /// faces of the file without a `vt` index at every corner (counted with
  /// `Read_options::read_texture_coordinates` only)
  std::size_t faces_without_texture_coordinates = 0;
  /// with `Read_options::read_texture_coordinates`: every face of the file has a `vt` index at
  /// every corner
  bool texture_coordinates_on_every_face = false;
  /// the mesh has the corner UV map `"h:input_uv"` (see `Read_options::read_texture_coordinates`)
  bool has_corner_uv = false;
  /// distinct `vt` indices used by the corners of the mesh (the UV vertices of the input map)
  std::size_t distinct_texture_coordinates = 0;
  /// counts of the mesh (summed over its components; `genus` is the sum of their genera)
  Mesh_topology topology;
  /// one sentence per thing done or ignored ("12 quads triangulated (no vertex added)")
  std::vector<std::string> notes;
  /// the input vertices that are not vertices of the mesh, in input order
  std::vector<Input_vertex> vertices_not_in_mesh;
};

} // namespace Shear_seamless_parameterization
} // namespace CGAL

#endif // CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_IO_READ_REPORT_H
