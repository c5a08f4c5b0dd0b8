// Copyright (c) 2026 The Shear_seamless_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Shear_seamless_parameterization team

#ifndef CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_IO_READ_TRIANGLE_MESH_H
#define CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_IO_READ_TRIANGLE_MESH_H

#include <CGAL/Shear_seamless_parameterization/Error_code.h>
#include <CGAL/Shear_seamless_parameterization/check_input.h>

#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>

#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Shear_seamless_parameterization {

/// \ingroup PkgShearSeamlessParameterizationIO
/// reads a triangle mesh from a file (OFF, OBJ, PLY, STL, ... anything
/// `CGAL::IO::read_polygon_soup()` reads), checks it and builds `tm`.
///
/// Unlike `CGAL::IO::read_polygon_mesh()`, which silently repairs broken input (a non-manifold
/// mesh can come back as hundreds of components), it rejects what the package cannot handle
/// and names it: non-triangle faces, repeated vertices in a face, non-manifold edges,
/// inconsistent orientation, non-manifold vertices, then everything `check_input()` checks.
/// Vertices no face references are dropped; the input index of every kept vertex is stored in
/// the vertex property map `"v:input_index"` (`std::size_t`), so outputs can follow the input's
/// order. On error `tm` is left empty.
/// \tparam SurfaceMesh a `CGAL::Surface_mesh` (or any `MutableFaceGraph` with `add_property_map`)
/// \param filename the file to read
/// \param tm the mesh to fill (cleared first)
/// \param message if not null, receives a sentence naming the problem and where it is
/// \param topology if not null and the mesh is valid, receives its counts
template <class SurfaceMesh>
Error_code read_triangle_mesh(const std::string& filename, SurfaceMesh& tm,
                              std::string* message = nullptr, Mesh_topology* topology = nullptr)
{
  typedef typename SurfaceMesh::Point Point;
  tm.clear();
  std::ostringstream out;
  auto fail = [&](Error_code code) {
    tm.clear();
    if(message != nullptr)
      *message = std::string(get_error_message(code)) + (out.str().empty() ? "" : ": " + out.str());
    return code;
  };
  std::vector<Point> points;
  std::vector<std::vector<std::size_t>> polygons;
  {
    std::ifstream probe(filename);
    if(!probe)
    {
      out << "'" << filename << "' cannot be opened";
      return fail(ERROR_CANNOT_READ_FILE);
    }
  }
  bool read_ok = false;
  try
  {
    read_ok = CGAL::IO::read_polygon_soup(filename, points, polygons, CGAL::parameters::verbose(false));
  }
  catch(const std::exception& e)
  {
    out << e.what() << " ";
  }
  if(!read_ok)
  {
    out << "'" << filename << "' is not a readable mesh file (unknown extension or bad content)";
    return fail(ERROR_CANNOT_READ_FILE);
  }
  if(polygons.empty()) return fail(ERROR_EMPTY_MESH);

  // Face sizes, indices, repeated vertices.
  for(std::size_t f = 0; f < polygons.size(); ++f)
  {
    const auto& p = polygons[f];
    if(p.size() != 3)
    {
      out << "face " << f << " has " << p.size() << " vertices";
      return fail(ERROR_NON_TRIANGLE_FACE);
    }
    for(std::size_t i = 0; i < 3; ++i)
    {
      if(p[i] >= points.size())
      {
        out << "face " << f << " refers to vertex " << p[i] << " of " << points.size();
        return fail(ERROR_CANNOT_READ_FILE);
      }
    }
    if(p[0] == p[1] || p[1] == p[2] || p[2] == p[0])
    {
      out << "face " << f << " has a repeated vertex";
      return fail(ERROR_DEGENERATE_FACE);
    }
  }

  // Edges: at most two faces, traversed in opposite directions.
  std::map<std::pair<std::size_t, std::size_t>, std::pair<int, int>> edges; // (forward, backward)
  for(const auto& p : polygons)
    for(std::size_t i = 0; i < 3; ++i)
    {
      const std::size_t a = p[i], b = p[(i + 1) % 3];
      auto& c = edges[std::make_pair((std::min)(a, b), (std::max)(a, b))];
      (a < b ? c.first : c.second) += 1;
    }
  std::size_t non_manifold = 0, misoriented = 0;
  std::pair<std::size_t, std::size_t> first_bad_edge, first_misoriented;
  for(const auto& e : edges)
  {
    const int n = e.second.first + e.second.second;
    if(n > 2)
    {
      if(non_manifold++ == 0) first_bad_edge = e.first;
    }
    else if(e.second.first == 2 || e.second.second == 2)
    {
      if(misoriented++ == 0) first_misoriented = e.first;
    }
  }
  if(non_manifold > 0)
  {
    out << non_manifold << " edges with more than two faces, the first between vertices "
        << first_bad_edge.first << " and " << first_bad_edge.second;
    return fail(ERROR_NON_MANIFOLD_EDGE);
  }
  if(misoriented > 0)
  {
    out << misoriented << " edges whose two faces have opposite orientations, the first between vertices "
        << first_misoriented.first << " and " << first_misoriented.second;
    return fail(ERROR_INCONSISTENT_ORIENTATION);
  }

  // Drop unreferenced vertices, remember the input indices of the others.
  std::vector<std::size_t> new_index(points.size(), std::size_t(-1)), input_index;
  std::vector<Point> kept;
  for(auto& p : polygons)
    for(auto& v : p)
    {
      if(new_index[v] == std::size_t(-1))
      {
        new_index[v] = kept.size();
        kept.push_back(points[v]);
        input_index.push_back(v);
      }
      v = new_index[v];
    }
  // Keep the input order among the kept vertices.
  {
    std::vector<std::size_t> order(kept.size());
    for(std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return input_index[a] < input_index[b]; });
    std::vector<std::size_t> rank(order.size());
    std::vector<Point> sorted_points(kept.size());
    std::vector<std::size_t> sorted_input(kept.size());
    for(std::size_t i = 0; i < order.size(); ++i)
    {
      rank[order[i]] = i;
      sorted_points[i] = kept[order[i]];
      sorted_input[i] = input_index[order[i]];
    }
    for(auto& p : polygons)
      for(auto& v : p) v = rank[v];
    kept.swap(sorted_points);
    input_index.swap(sorted_input);
  }

  if(!CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh(polygons))
  {
    out << "the faces around some vertex do not form a single fan";
    return fail(ERROR_NON_MANIFOLD_VERTEX);
  }
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(kept, polygons, tm);
  auto index_map = tm.template add_property_map<typename SurfaceMesh::Vertex_index, std::size_t>(
                         "v:input_index", std::size_t(-1)).first;
  std::size_t i = 0;
  for(auto v : vertices(tm)) put(index_map, v, input_index[i++]);

  std::string check_message;
  const Error_code code = check_input(tm, &check_message, topology);
  if(code != OK)
  {
    out << check_message.substr(check_message.find(':') == std::string::npos ? check_message.size()
                                                                              : check_message.find(':') + 2);
    return fail(code);
  }
  if(message != nullptr) *message = get_error_message(OK);
  return OK;
}

} // namespace Shear_seamless_parameterization
} // namespace CGAL

#endif // CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_IO_READ_TRIANGLE_MESH_H
