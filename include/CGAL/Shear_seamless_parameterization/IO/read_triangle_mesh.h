// Copyright (c) 2026 The Shear_seamless_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Shear_seamless_parameterization team

#ifndef CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_IO_READ_TRIANGLE_MESH_H
#define CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_IO_READ_TRIANGLE_MESH_H

#include <CGAL/Shear_seamless_parameterization/Error_code.h>
#include <CGAL/Shear_seamless_parameterization/IO/Read_report.h>
#include <CGAL/Shear_seamless_parameterization/IO/internal/process_polygon_soup.h>
#include <CGAL/Shear_seamless_parameterization/IO/internal/read_polygon_soup.h>
#include <CGAL/Shear_seamless_parameterization/Triangle_jacobian.h>
#include <CGAL/Shear_seamless_parameterization/check_input.h>

#include <CGAL/Kernel_traits.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numeric>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Shear_seamless_parameterization {

namespace internal {

template <class SurfaceMesh>
bool is_degenerate_triangle(const SurfaceMesh& tm, typename boost::graph_traits<SurfaceMesh>::face_descriptor f)
{
  const auto h = halfedge(f, tm);
  return Triangle_jacobian(tm.point(source(h, tm)), tm.point(target(h, tm)), tm.point(target(next(h, tm), tm)))
      .is_degenerate();
}

// Removes the triangles `Triangle_jacobian` calls degenerate (the test of check_input()) by edge
// flips (a cap: the apex lies inside the longest edge) and collapses (a needle: the apex is
// near an end of it), as CGAL::Polygon_mesh_processing::remove_degenerate_faces() does for
// exactly degenerate ones. A collapse keeps the position and input index of the vertex at the
// far end. Returns the number of operations; `remaining` receives the faces still degenerate.
template <class SurfaceMesh>
std::size_t repair_degenerate_triangles(SurfaceMesh& tm, std::size_t& remaining)
{
  typedef boost::graph_traits<SurfaceMesh> GT;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;
  typedef typename GT::face_descriptor face_descriptor;
  typedef typename GT::vertex_descriptor vertex_descriptor;
  auto input_index = tm.template property_map<vertex_descriptor, std::size_t>("v:input_index").first;
  auto length2 = [&](halfedge_descriptor h) {
    const auto& a = tm.point(source(h, tm));
    const auto& b = tm.point(target(h, tm));
    const double dx = b.x() - a.x(), dy = b.y() - a.y(), dz = b.z() - a.z();
    return dx * dx + dy * dy + dz * dz;
  };
  std::size_t operations = 0;
  for(int pass = 0; pass < 20; ++pass)
  {
    std::vector<face_descriptor> bad;
    for(face_descriptor f : faces(tm))
      if(is_degenerate_triangle(tm, f)) bad.push_back(f);
    if(bad.empty()) break;
    bool progress = false;
    for(face_descriptor f : bad)
    {
      if(tm.is_removed(f) || !is_degenerate_triangle(tm, f)) continue;
      // hl: the longest edge, from A to B; C the apex
      halfedge_descriptor hl = halfedge(f, tm);
      for(halfedge_descriptor h : CGAL::halfedges_around_face(halfedge(f, tm), tm))
        if(length2(h) > length2(hl)) hl = h;
      const halfedge_descriptor hb = next(hl, tm), ha = next(hb, tm);  // B -> C, C -> A
      const vertex_descriptor C = target(hb, tm);
      const double L2 = length2(hl), s2 = (std::min)(length2(hb), length2(ha));
      const bool needle = s2 <= 1e-4 * L2;
      bool done = false;
      // a cap: flip the longest edge if both new triangles are proper
      if(!needle && !is_border(opposite(hl, tm), tm))
      {
        const vertex_descriptor D = target(next(opposite(hl, tm), tm), tm);
        if(D != C && !halfedge(C, D, tm).second)
        {
          const auto& pa = tm.point(source(hl, tm));
          const auto& pb = tm.point(target(hl, tm));
          const auto& pc = tm.point(C);
          const auto& pd = tm.point(D);
          if(!Triangle_jacobian(pc, pa, pd).is_degenerate() && !Triangle_jacobian(pd, pb, pc).is_degenerate())
          {
            CGAL::Euler::flip_edge(hl, tm);
            done = true;
          }
        }
      }
      // a needle (or a cap that cannot be flipped): collapse the shortest edge into its far end
      if(!done)
      {
        const halfedge_descriptor hs = length2(hb) <= length2(ha) ? hb : ha;  // C is one end
        const auto e = edge(hs, tm);
        if(CGAL::Euler::does_satisfy_link_condition(e, tm))
        {
          const vertex_descriptor keep = (hs == hb) ? source(hb, tm) : target(ha, tm);
          const auto point = tm.point(keep);
          const std::size_t index = get(input_index, keep);
          const vertex_descriptor v = CGAL::Euler::collapse_edge(e, tm);
          tm.point(v) = point;
          put(input_index, v, index);
          done = true;
        }
      }
      if(done)
      {
        ++operations;
        progress = true;
      }
    }
    if(!progress) break;
  }
  remaining = 0;
  for(face_descriptor f : faces(tm))
    if(is_degenerate_triangle(tm, f)) ++remaining;
  if(tm.has_garbage()) tm.collect_garbage();
  return operations;
}

// The vertex each used point is welded to (itself if none): the first point in input order
// within `tolerance` (absolute) of it, found on a hash grid of cells of that size; 0 compares
// coordinates exactly. Returns the number of welded points.
inline std::size_t weld_points(const std::vector<std::array<double, 3>>& points, const std::vector<char>& used,
                               double tolerance, std::vector<std::size_t>& representative)
{
  const std::size_t n = points.size();
  representative.resize(n);
  std::iota(representative.begin(), representative.end(), std::size_t(0));
  std::array<double, 3> lo{{0, 0, 0}};
  bool first = true;
  for(std::size_t i = 0; i < n; ++i)
  {
    if(!used[i]) continue;
    for(int c = 0; c < 3; ++c) lo[c] = first ? points[i][c] : (std::min)(lo[c], points[i][c]);
    first = false;
  }
  std::size_t welded = 0;
  typedef std::array<long long, 3> Cell;
  std::map<Cell, std::vector<std::size_t>> grid;
  auto cell_of = [&](const std::array<double, 3>& p) {
    Cell c;
    for(int k = 0; k < 3; ++k) c[k] = tolerance > 0. ? (long long)(std::floor((p[k] - lo[k]) / tolerance)) : 0;
    return c;
  };
  std::map<std::array<double, 3>, std::size_t> exact;
  for(std::size_t i = 0; i < n; ++i)
  {
    if(!used[i]) continue;
    if(!(tolerance > 0.))
    {
      const auto it = exact.emplace(points[i], i);
      if(!it.second) { representative[i] = representative[it.first->second]; ++welded; }
      continue;
    }
    const Cell c = cell_of(points[i]);
    std::size_t found = std::size_t(-1);
    for(long long dx = -1; dx <= 1; ++dx)
      for(long long dy = -1; dy <= 1; ++dy)
        for(long long dz = -1; dz <= 1; ++dz)
        {
          const auto it = grid.find(Cell{{c[0] + dx, c[1] + dy, c[2] + dz}});
          if(it == grid.end()) continue;
          for(std::size_t j : it->second)
          {
            const double d = std::hypot(points[i][0] - points[j][0], points[i][1] - points[j][1], points[i][2] - points[j][2]);
            if(d <= tolerance && j < found) found = j;
          }
        }
    if(found != std::size_t(-1))
    {
      representative[i] = representative[found];
      ++welded;
    }
    else
      grid[c].push_back(i);
  }
  return welded;
}

inline std::string join_notes(const std::vector<std::string>& notes)
{
  std::string r;
  for(std::size_t i = 0; i < notes.size(); ++i) r += (i ? "; " : "") + notes[i];
  return r;
}

} // namespace internal

/// \ingroup PkgShearSeamlessParameterizationIO
/// reads a surface mesh from an OFF (ASCII or binary), OBJ, PLY (ASCII or binary) or STL
/// (ASCII or binary) file and builds the triangle mesh `tm`, doing what `options` allows to
/// make a valid input of it, and says in `report` what it read and did.
///
/// Unlike `CGAL::IO::read_polygon_mesh()`, which silently repairs broken input (a non-manifold
/// mesh can come back as hundreds of components), it repairs only when asked
/// (`Read_options::repair`) and otherwise names the problem: a count in the file's header that
/// the file is too small to hold (checked before anything is allocated), a syntax error (with
/// its line), an index out of range, a face with a repeated vertex, a non-manifold edge or
/// vertex, a non-orientable surface, a degenerate triangle.
///
/// What it keeps of the input, as property maps of `tm`:
/// - `"v:input_index"` (`std::size_t`): the 0-based index of each vertex in the file;
///   vertices that no face uses are not in `tm` but in `Read_report::vertices_not_in_mesh`,
///   so that `write_obj_with_uv()` can write all input vertices in input order;
/// - `"f:input_face"` (`std::size_t`): the input face each triangle comes from (a polygon
///   becomes several triangles; no vertex is added);
/// - `"e:user_feature"` (`bool`): the edges of OBJ polylines (`l` records), always added;
/// - `"h:input_uv"` (the kernel's `Point_2`): with `Read_options::read_texture_coordinates`, the
///   OBJ texture coordinate of every face corner (`get(map, h)`: the corner at `target(h)` in
///   `face(h)`), if every face has them.
///
/// OBJ: `v`, `f` (`v`, `v/vt`, `v/vt/vn`, `v//vn`, negative = relative indices) and `l` are
/// read, and `vt` with `Read_options::read_texture_coordinates`; `vn`, `o`, `g`, `s`,
/// `usemtl`, `mtllib` and unknown records are skipped (and counted in the notes). STL:
/// identical points are welded.
/// On error `tm` is left empty.
/// \tparam SurfaceMesh a `CGAL::Surface_mesh` with a Cartesian kernel over `double`
/// \param filename the file to read
/// \param tm the mesh to fill (cleared first)
/// \param options what may be changed (see `Read_options`)
/// \param report if not null, receives the counts and one note per thing done
/// \param message if not null, receives "Success" (followed by the notes) or a sentence naming
///        the problem and where it is
/// \return `OK` or the first problem found
template <class SurfaceMesh>
Error_code read_triangle_mesh(const std::string& filename, SurfaceMesh& tm, const Read_options& options,
                              Read_report* report, std::string* message = nullptr)
{
  typedef typename SurfaceMesh::Point Point;
  typedef typename CGAL::Kernel_traits<Point>::Kernel::Point_2 Point_2;
  typedef boost::graph_traits<SurfaceMesh> GT;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;
  typedef typename GT::vertex_descriptor vertex_descriptor;
  typedef typename GT::face_descriptor face_descriptor;
  typedef typename GT::edge_descriptor edge_descriptor;

  Read_report local_report;
  Read_report& r = report != nullptr ? *report : local_report;
  r = Read_report();
  tm.clear();
  std::string detail;
  auto fail = [&](Error_code code) {
    tm.clear();
    if(message != nullptr) *message = std::string(get_error_message(code)) + (detail.empty() ? "" : ": " + detail);
    return code;
  };

  // 1. the file, as a polygon soup
  internal::Polygon_soup soup;
  {
    std::string error;
    if(!internal::read_polygon_soup_file(filename, soup, error))
    {
      if(error == "cannot be opened" || error.rfind("unknown extension", 0) == 0)
        detail = "'" + filename + "' " + (error == "cannot be opened" ? error : "has an " + error);
      else
        detail = "'" + filename + "' is not a readable mesh file (" + (soup.format.empty() ? "" : soup.format + ", ") +
                 error + ")";
      return fail(ERROR_CANNOT_READ_FILE);
    }
  }
  r.format = soup.format;
  r.input_vertices = soup.points.size();
  r.input_faces = soup.polygons.size();
  r.input_polylines = soup.polylines.size();
  r.notes = soup.notes;
  r.input_texture_coordinates = soup.texture_coordinates.size();
  // texture coordinates: kept per corner if asked for and every face has them
  bool keep_texture = false;
  {
    std::string texture_note;
    if(options.read_texture_coordinates)
    {
      if(soup.format != "OBJ")
        texture_note = "no texture coordinates kept (only OBJ files have them here)";
      else
      {
        if(!soup.texture_error.empty())
        {
          detail = "'" + filename + "': " + soup.texture_error + " (Read_options::read_texture_coordinates is on)";
          return fail(ERROR_CANNOT_READ_FILE);
        }
        std::size_t first_without = std::size_t(-1);
        for(std::size_t f = 0; f < soup.polygon_texture.size(); ++f)
          for(std::size_t t : soup.polygon_texture[f])
            if(t == internal::Polygon_soup::no_texture)
            {
              if(r.faces_without_texture_coordinates++ == 0) first_without = f;
              break;
            }
        r.texture_coordinates_on_every_face = r.faces_without_texture_coordinates == 0 && !soup.polygons.empty();
        keep_texture = r.texture_coordinates_on_every_face;
        if(!keep_texture && !soup.polygons.empty())
          texture_note = "no corner UVs kept (h:input_uv): " +
                         internal::count_of(r.faces_without_texture_coordinates, "face has", "faces have") +
                         " no vt index at every corner, the first is face " + std::to_string(first_without) +
                         (first_without < soup.polygon_lines.size() && soup.polygon_lines[first_without] != 0
                              ? " (line " + std::to_string(soup.polygon_lines[first_without]) + ")" : std::string());
      }
    }
    // what was read of vt, vn and vp but is not kept
    const std::size_t vt = keep_texture ? 0 : soup.texture_coordinates.size();
    std::vector<std::string> front;
    if(vt + soup.normals + soup.parameter_vertices > 0)
    {
      std::ostringstream o;
      if(vt > 0 || !keep_texture) o << vt << " texture coordinates (vt), ";
      o << soup.normals << " normals (vn)";
      if(soup.parameter_vertices > 0) o << ", " << soup.parameter_vertices << " parameter-space vertices (vp)";
      o << " ignored";
      front.push_back(o.str());
    }
    if(!texture_note.empty()) front.push_back(texture_note);
    r.notes.insert(r.notes.begin(), front.begin(), front.end());
  }
  if(soup.polygons.empty())
  {
    detail = "'" + filename + "' has " + internal::count_of(soup.points.size(), "vertex", "vertices") + " and no face";
    return fail(ERROR_EMPTY_MESH);
  }
  const std::vector<std::array<double, 3>> input_points = soup.points;  // for vertices not in the mesh
  {
    std::vector<char> used(soup.points.size(), 0);
    for(const auto& p : soup.polygons)
      for(std::size_t v : p) used[v] = 1;
    r.isolated_vertices = std::size_t(std::count(used.begin(), used.end(), char(0)));
    if(r.isolated_vertices > 0)
      r.notes.push_back(internal::count_of(r.isolated_vertices, "isolated vertex", "isolated vertices") +
                        " (used by no face) ignored; they keep their numbers in the OBJ output");
  }

  // 1b. vertices duplicated along seams, welded (their corner UVs stay per corner)
  if(options.weld_vertices)
  {
    std::vector<char> used(soup.points.size(), 0);
    for(const auto& p : soup.polygons)
      for(std::size_t v : p) used[v] = 1;
    double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
    bool first = true;
    for(std::size_t i = 0; i < soup.points.size(); ++i)
      if(used[i])
        for(int c = 0; c < 3; ++c)
        {
          lo[c] = first ? soup.points[i][c] : (std::min)(lo[c], soup.points[i][c]);
          hi[c] = first ? soup.points[i][c] : (std::max)(hi[c], soup.points[i][c]);
          if(c == 2) first = false;
        }
    const double diagonal = std::hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]);
    const double tolerance = (std::max)(0., options.weld_tolerance) * (std::isfinite(diagonal) ? diagonal : 0.);
    std::vector<std::size_t> representative;
    r.welded_vertices = internal::weld_points(soup.points, used, tolerance, representative);
    for(auto& p : soup.polygons)
      for(std::size_t& v : p) v = representative[v];
    for(auto& l : soup.polylines)
      for(std::size_t& v : l) v = representative[v];
    std::ostringstream o;
    o << internal::count_of(r.welded_vertices, "vertex", "vertices") << " welded to a vertex at the same position (within "
      << options.weld_tolerance << " of the bounding box diagonal"
      << (keep_texture ? "; the texture coordinates stay per face corner)" : ")");
    r.notes.push_back(o.str());
  }

  // 2. clean, orient, check, triangulate
  internal::Soup_state s;
  s.points.swap(soup.points);
  s.point_input.resize(s.points.size());
  std::iota(s.point_input.begin(), s.point_input.end(), std::size_t(0));
  s.polygons.swap(soup.polygons);
  s.polygon_input.resize(s.polygons.size());
  std::iota(s.polygon_input.begin(), s.polygon_input.end(), std::size_t(0));
  s.reversed.assign(s.polygons.size(), 0);
  s.polygon_lines.swap(soup.polygon_lines);
  if(keep_texture) s.polygon_texture.swap(soup.polygon_texture);
  {
    Error_code code = internal::clean_polygons(s, options.repair, r, detail);
    if(code == OK) code = internal::orient_and_check_manifold(s, options, r, detail);
    if(code == OK) code = internal::triangulate_soup(s, options, r, detail);
    if(code != OK) return fail(code);
  }
  s.polygons.clear();
  s.polygons.shrink_to_fit();

  // 3. the mesh, with the used points in input order
  {
    std::vector<std::size_t> new_index(s.points.size(), std::size_t(-1));
    for(const auto& t : s.triangles)
      for(std::size_t v : t) new_index[v] = 0;
    std::vector<Point> points;
    std::vector<std::size_t> point_input;
    for(std::size_t v = 0; v < s.points.size(); ++v)
      if(new_index[v] == 0)
      {
        new_index[v] = points.size();
        points.push_back(Point(s.points[v][0], s.points[v][1], s.points[v][2]));
        point_input.push_back(s.point_input[v]);
      }
    for(auto& t : s.triangles)
      for(std::size_t& v : t) v = new_index[v];
    if(!CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh(s.triangles))
    {
      detail = "the faces do not form a manifold surface";
      return fail(ERROR_NON_MANIFOLD_VERTEX);
    }
    CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, s.triangles, tm);
    if(num_vertices(tm) != points.size() || num_faces(tm) != s.triangles.size())
    {
      detail = "the faces do not form a manifold surface";
      return fail(ERROR_NON_MANIFOLD_VERTEX);
    }
    auto input_index = tm.template add_property_map<vertex_descriptor, std::size_t>("v:input_index", std::size_t(-1)).first;
    std::size_t i = 0;
    for(vertex_descriptor v : vertices(tm)) put(input_index, v, point_input[i++]);
    auto input_face = tm.template add_property_map<face_descriptor, std::size_t>("f:input_face", std::size_t(-1)).first;
    i = 0;
    for(face_descriptor f : faces(tm)) put(input_face, f, s.triangle_input[i++]);
    if(keep_texture)
    {
      // faces(tm) follow the triangles, vertices(tm) the points: each corner finds its vt
      auto input_uv = tm.template add_property_map<halfedge_descriptor, Point_2>("h:input_uv", Point_2(0, 0)).first;
      std::vector<char> used(soup.texture_coordinates.size(), 0);
      i = 0;
      for(face_descriptor f : faces(tm))
      {
        const auto& t = s.triangles[i];
        const auto& tex = s.triangle_texture[i];
        ++i;
        for(halfedge_descriptor h : CGAL::halfedges_around_face(halfedge(f, tm), tm))
        {
          const std::size_t v = std::size_t(target(h, tm));
          const std::size_t k = v == t[0] ? 0 : (v == t[1] ? 1 : 2);
          const std::array<double, 2>& uv = soup.texture_coordinates[tex[k]];
          put(input_uv, h, Point_2(uv[0], uv[1]));
          used[tex[k]] = 1;
        }
      }
      r.has_corner_uv = true;
      r.distinct_texture_coordinates = std::size_t(std::count(used.begin(), used.end(), char(1)));
      r.notes.push_back(internal::count_of(soup.texture_coordinates.size(), "texture coordinate (vt)", "texture coordinates (vt)") +
                        " kept per face corner in h:input_uv (" + std::to_string(r.distinct_texture_coordinates) +
                        " used by the mesh)");
    }
  }
  s.triangles.clear();

  // 4. degenerate triangles
  {
    std::size_t bad = 0;
    face_descriptor first;
    for(face_descriptor f : faces(tm))
      if(internal::is_degenerate_triangle(tm, f))
        if(bad++ == 0) first = f;
    if(bad > 0)
    {
      if(!options.repair)
      {
        const auto input_face = tm.template property_map<face_descriptor, std::size_t>("f:input_face").first;
        const std::size_t fi = get(input_face, first);
        std::ostringstream o;
        o << internal::count_of(bad, "degenerate triangle", "degenerate triangles") << " (zero area), the first is "
          << (r.triangulated_faces > 0 ? "a triangle of " : "") << internal::face_name(s, fi) << internal::repair_hint();
        detail = o.str();
        return fail(ERROR_DEGENERATE_FACE);
      }
      std::size_t remaining = 0;
      const std::size_t operations = internal::repair_degenerate_triangles(tm, remaining);
      r.degenerate_faces_removed = bad - remaining;
      r.repaired += operations;
      r.notes.push_back("repair: " + internal::count_of(bad - remaining, "degenerate triangle", "degenerate triangles") +
                        " removed (" + std::to_string(operations) + " edge flips and collapses)");
      if(operations > 0 && r.has_corner_uv)
      {
        auto input_uv = tm.template property_map<halfedge_descriptor, Point_2>("h:input_uv");
        if(input_uv.second) tm.remove_property_map(input_uv.first);
        r.has_corner_uv = false;
        r.notes.push_back("the corner UVs (h:input_uv) were dropped: the repair of degenerate triangles changed the corners");
      }
      if(remaining > 0)
      {
        detail = internal::count_of(remaining, "degenerate triangle", "degenerate triangles") + " could not be repaired";
        return fail(ERROR_DEGENERATE_FACE);
      }
    }
  }

  // 5. input vertices that are not in the mesh (isolated, merged, collapsed)
  {
    const auto input_index = tm.template property_map<vertex_descriptor, std::size_t>("v:input_index").first;
    std::vector<char> present(input_points.size(), 0);
    for(vertex_descriptor v : vertices(tm))
    {
      const std::size_t i = get(input_index, v);
      if(i < present.size()) present[i] = 1;
    }
    for(std::size_t i = 0; i < present.size(); ++i)
      if(!present[i])
      {
        Input_vertex iv;
        iv.index = i;
        iv.point = input_points[i];
        r.vertices_not_in_mesh.push_back(iv);
      }
  }

  // 6. feature polylines
  auto feature = tm.template add_property_map<edge_descriptor, bool>("e:user_feature", false).first;
  if(!soup.polylines.empty())
  {
    if(!options.read_feature_polylines)
      r.notes.push_back(internal::count_of(soup.polylines.size(), "polyline", "polylines") +
                        " (l records) ignored (Read_options::read_feature_polylines is off)");
    else
    {
      const auto input_index = tm.template property_map<vertex_descriptor, std::size_t>("v:input_index").first;
      std::vector<vertex_descriptor> first(input_points.size(), GT::null_vertex());
      std::multimap<std::size_t, vertex_descriptor> copies;  // repairs may duplicate vertices
      for(vertex_descriptor v : vertices(tm))
      {
        const std::size_t i = get(input_index, v);
        if(i >= first.size()) continue;
        if(first[i] == GT::null_vertex()) first[i] = v;
        else copies.emplace(i, v);
      }
      auto candidates = [&](std::size_t i) {
        std::vector<vertex_descriptor> c;
        if(i < first.size() && first[i] != GT::null_vertex()) c.push_back(first[i]);
        const auto range = copies.equal_range(i);
        for(auto it = range.first; it != range.second; ++it) c.push_back(it->second);
        return c;
      };
      for(const auto& line : soup.polylines)
        for(std::size_t k = 0; k + 1 < line.size(); ++k)
        {
          if(line[k] == line[k + 1]) continue;
          bool found = false;
          for(vertex_descriptor a : candidates(line[k]))
            for(vertex_descriptor b : candidates(line[k + 1]))
            {
              const auto h = halfedge(a, b, tm);
              if(h.second && !found)
              {
                found = true;
                if(!get(feature, edge(h.first, tm)))
                {
                  put(feature, edge(h.first, tm), true);
                  ++r.feature_edges;
                }
              }
            }
          if(!found) ++r.feature_segments_not_edges;
        }
      r.notes.push_back(internal::count_of(r.feature_edges, "feature edge", "feature edges") + " marked from " +
                        internal::count_of(soup.polylines.size(), "polyline", "polylines") + " (l records)");
      if(r.feature_segments_not_edges > 0)
        r.notes.push_back(internal::count_of(r.feature_segments_not_edges, "polyline segment joins", "polyline segments join") +
                          " vertices that share no mesh edge (not marked)");
    }
  }

  // 7. what check_input() checks (components are only counted unless asked for one)
  {
    std::string check_message;
    const Error_code code = check_input(tm, &check_message, &r.topology, options.allow_several_components);
    if(code != OK)
    {
      const std::size_t colon = check_message.find(':');
      detail = colon == std::string::npos ? std::string() : check_message.substr(colon + 2);
      if(code == ERROR_DEGENERATE_FACE || code == ERROR_NON_MANIFOLD_VERTEX) detail += internal::repair_hint();
      return fail(code);
    }
  }
  r.components = r.topology.components;
  if(r.components > 1) r.notes.push_back(std::to_string(r.components) + " connected components");
  if(message != nullptr)
    *message = std::string(get_error_message(OK)) + (r.notes.empty() ? "" : ": " + internal::join_notes(r.notes));
  return OK;
}

/// \ingroup PkgShearSeamlessParameterizationIO
/// reads a triangle mesh that is ready for `parameterize()`: `read_triangle_mesh()` with the
/// default `Read_options` except `allow_several_components = false` (several components are
/// `ERROR_MULTIPLE_COMPONENTS`), so polygons are triangulated and faces reoriented, but nothing
/// is repaired.
/// \tparam SurfaceMesh a `CGAL::Surface_mesh` with a Cartesian kernel over `double`
/// \param filename the file to read
/// \param tm the mesh to fill (cleared first)
/// \param message if not null, receives "Success" (followed by what was done to the input)
///        or a sentence naming the problem and where it is
/// \param topology if not null and the mesh is valid, receives its counts
template <class SurfaceMesh>
Error_code read_triangle_mesh(const std::string& filename, SurfaceMesh& tm,
                              std::string* message = nullptr, Mesh_topology* topology = nullptr)
{
  Read_options options;
  options.allow_several_components = false;
  Read_report report;
  const Error_code code = read_triangle_mesh(filename, tm, options, &report, message);
  if(code == OK && topology != nullptr) *topology = report.topology;
  return code;
}

} // namespace Shear_seamless_parameterization
} // namespace CGAL

#endif // CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_IO_READ_TRIANGLE_MESH_H
