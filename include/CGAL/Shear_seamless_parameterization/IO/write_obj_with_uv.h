// Copyright (c) 2026 The Shear_seamless_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Shear_seamless_parameterization team

#ifndef CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_IO_WRITE_OBJ_WITH_UV_H
#define CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_IO_WRITE_OBJ_WITH_UV_H

#include <CGAL/Shear_seamless_parameterization/Error_code.h>
#include <CGAL/Shear_seamless_parameterization/IO/write_text_file.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <cstdio>
#include <sstream>
#include <iomanip>
#include <string>

namespace CGAL {
namespace Shear_seamless_parameterization {

/// \ingroup PkgShearSeamlessParameterizationIO
/// writes a triangle mesh with per-corner UVs as a Wavefront OBJ (`v`, `vt`, faces `f v/vt`),
/// which MeshLab and Blender open.
///
/// Vertices are written in the order of `vertices(tm)` and faces in the order of `faces(tm)`;
/// one `vt` per face corner, so seams (corners of one vertex with different UVs) are kept.
/// The file is written to `filename + ".tmp"` and renamed at the end: on any failure no output
/// file (and no half-written one) is left behind.
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \tparam VertexPointMap a `ReadablePropertyMap` from vertices to 3D points
/// \tparam CornerUV a function object `Point_2 corner_uv(halfedge_descriptor h)` giving the UV
///         of the corner at `target(h)` in the face of `h`
template <class TriangleMesh, class VertexPointMap, class CornerUV>
Error_code write_obj_with_uv(const std::string& filename, const TriangleMesh& tm,
                             VertexPointMap vpm, CornerUV corner_uv)
{
  std::ostringstream out;
  {
    out << std::setprecision(17);
    out << "# written by Shear_seamless_parameterization\n";
    auto vindex = get(CGAL::dynamic_vertex_property_t<std::size_t>(), tm);
    std::size_t n = 0;
    for(auto v : vertices(tm))
    {
      const auto& p = get(vpm, v);
      out << "v " << p.x() << " " << p.y() << " " << p.z() << "\n";
      put(vindex, v, ++n);
    }
    for(auto f : faces(tm))
      for(auto h : CGAL::halfedges_around_face(halfedge(f, tm), tm))
      {
        const auto uv = corner_uv(h);
        out << "vt " << uv.x() << " " << uv.y() << "\n";
      }
    std::size_t corner = 0;
    for(auto f : faces(tm))
    {
      out << "f";
      for(auto h : CGAL::halfedges_around_face(halfedge(f, tm), tm))
        out << " " << get(vindex, target(h, tm)) << "/" << ++corner;
      out << "\n";
    }
  }
  return write_text_file(filename, out.str());
}

} // namespace Shear_seamless_parameterization
} // namespace CGAL

#endif // CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_IO_WRITE_OBJ_WITH_UV_H
