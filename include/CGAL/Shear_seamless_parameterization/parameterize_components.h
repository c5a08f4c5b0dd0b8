// Copyright (c) 2026 The Shear_seamless_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Shear_seamless_parameterization team

#ifndef CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_PARAMETERIZE_COMPONENTS_H
#define CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_PARAMETERIZE_COMPONENTS_H

#include <CGAL/Shear_seamless_parameterization/parameterize.h>

#include <CGAL/Kernel_traits.h>
#include <CGAL/boost/graph/Face_filtered_graph.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>

#include <algorithm>
#include <iterator>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Shear_seamless_parameterization {

/// \ingroup PkgShearSeamlessParameterizationOptimizer
/// What `parameterize_each_component()` did: one report per connected component and the
/// combined one.
struct Components_report
{
  /// one report per connected component, in the order of
  /// `Polygon_mesh_processing::connected_components()`
  std::vector<Parameterization_report> components;
  /// surface area of each component
  std::vector<double> areas;
  /// all components together: counts and times are sums, the distortion statistics and the
  /// Newton energies are area-weighted over all components (each component's map is scaled to
  /// its own surface area; a failed component's faces count with the measures it reported),
  /// `code` and `message` are those of the first component that failed (or `OK`), the Newton
  /// history is the concatenation, `seam_residual` the maximum, `stop_reason` the common one
  Parameterization_report combined;
};

/// \ingroup PkgShearSeamlessParameterizationOptimizer
/// computes a seamless parametrization of every connected component of `tm` on its own (its
/// own field, cones, cut and map) with `parameterize()`, and writes all of them to `corner_uv`.
/// The charts of the components are placed side by side in UV (translations only, which change
/// no measure), so that their layouts do not overlap. The cone indices and seams of all
/// components are left in the property maps `"v:cone_index"` and `"e:on_seam"` of `tm`, like
/// `parameterize()` does. With one component this is `parameterize()` itself.
/// \tparam SurfaceMesh a `CGAL::Surface_mesh` over a Cartesian kernel with `double` coordinates
/// \tparam CornerUVMap a `WritablePropertyMap` from halfedges to a 2D point type
/// \return `OK` if every component gave a flip-free map, otherwise the first error
template <class SurfaceMesh, class CornerUVMap>
Error_code parameterize_each_component(SurfaceMesh& tm, CornerUVMap corner_uv,
                                       const Parameterization_options& options = Parameterization_options(),
                                       Components_report* report = nullptr)
{
  typedef typename boost::graph_traits<SurfaceMesh>::vertex_descriptor vertex_descriptor;
  typedef typename boost::graph_traits<SurfaceMesh>::halfedge_descriptor halfedge_descriptor;
  typedef typename boost::graph_traits<SurfaceMesh>::edge_descriptor edge_descriptor;
  typedef typename boost::graph_traits<SurfaceMesh>::face_descriptor face_descriptor;
  typedef typename boost::property_traits<CornerUVMap>::value_type Point_2;
  Components_report local;
  Components_report& r = report != nullptr ? *report : local;
  r = Components_report();

  auto area_of = [](const SurfaceMesh& m) {
    double a = 0.;
    for(auto f : faces(m))
    {
      const auto h = halfedge(f, m);
      a += Triangle_jacobian(m.point(source(h, m)), m.point(target(h, m)), m.point(target(next(h, m), m))).area();
    }
    return a;
  };

  auto fcc = get(CGAL::dynamic_face_property_t<std::size_t>(), tm);
  const std::size_t n = faces(tm).empty() ? 0 : CGAL::Polygon_mesh_processing::connected_components(tm, fcc);
  if(n <= 1)
  {
    r.components.resize(1);
    const Error_code code = parameterize(tm, corner_uv, options, &r.components[0]);
    r.areas.push_back(area_of(tm));
    r.combined = r.components[0];
    return code;
  }

  auto cone = tm.template add_property_map<vertex_descriptor, int>("v:cone_index", 0).first;
  auto seam = tm.template add_property_map<edge_descriptor, bool>("e:on_seam", false).first;
  // per-face measures in the order of faces(tm) (face indices may have gaps: removed faces)
  std::vector<double> theta(num_faces(tm)), tau(num_faces(tm)), k(num_faces(tm)), xi(num_faces(tm)), areas(num_faces(tm));
  auto position = get(CGAL::dynamic_face_property_t<std::size_t>(), tm);
  {
    std::size_t j = 0;
    for(auto f : faces(tm)) put(position, f, j++);
  }
  double initial_energy = 0., final_energy = 0., area_sum = 0.;
  Parameterization_report& c = r.combined;
  c.code = OK;
  double uv_right = 0.;  // the charts of the next component start right of this
  bool have_xi = true;
  for(std::size_t i = 0; i < n; ++i)
  {
    CGAL::Face_filtered_graph<SurfaceMesh> part(tm, i, fcc);
    SurfaceMesh sub;
    std::vector<std::pair<halfedge_descriptor, halfedge_descriptor>> h2h;
    std::vector<std::pair<vertex_descriptor, vertex_descriptor>> v2v;
    std::vector<std::pair<face_descriptor, face_descriptor>> f2f;
    CGAL::copy_face_graph(part, sub,
                          CGAL::parameters::halfedge_to_halfedge_output_iterator(std::back_inserter(h2h))
                                           .vertex_to_vertex_output_iterator(std::back_inserter(v2v))
                                           .face_to_face_output_iterator(std::back_inserter(f2f)));
    auto sub_uv = sub.template add_property_map<halfedge_descriptor, Point_2>("h:ssp_component_uv").first;
    // the user's feature edges go with the component
    const auto user = tm.template property_map<edge_descriptor, bool>("e:user_feature");
    if(user.second)
    {
      auto sub_user = sub.template add_property_map<edge_descriptor, bool>("e:user_feature", false).first;
      for(const auto& hh : h2h) put(sub_user, edge(hh.second, sub), get(user.first, edge(hh.first, tm)));
    }
    // and so do the corner UVs of a map read with the mesh (Read_options::read_texture_coordinates)
    typedef typename CGAL::Kernel_traits<typename SurfaceMesh::Point>::Kernel::Point_2 Input_uv;
    const auto input_uv = tm.template property_map<halfedge_descriptor, Input_uv>("h:input_uv");
    if(input_uv.second)
    {
      auto sub_input_uv = sub.template add_property_map<halfedge_descriptor, Input_uv>("h:input_uv", Input_uv(0, 0)).first;
      for(const auto& hh : h2h)
        if(!is_border(hh.first, tm)) put(sub_input_uv, hh.second, get(input_uv.first, hh.first));
    }
    Parameterization_options component_options = options;
    if(options.log)
    {
      const std::string prefix = "component " + std::to_string(i + 1) + "/" + std::to_string(n) + ": ";
      component_options.log = [prefix, &options](const std::string& line) { options.log(prefix + line); };
    }
    Parameterization_report pr;
    const Error_code code = parameterize(sub, sub_uv, component_options, &pr);
    r.components.push_back(pr);
    r.areas.push_back(area_of(sub));
    if(code != OK && c.code == OK)
    {
      c.code = code;
      c.message = "component " + std::to_string(i + 1) + " of " + std::to_string(n) + ": " + pr.message;
    }

    // UVs, moved right of the previous components' charts
    double xmin = std::numeric_limits<double>::infinity(), xmax = -xmin, ymin = xmin, ymax = -xmin;
    for(const auto& hh : h2h)
      if(!is_border(hh.second, sub))
      {
        const Point_2 p = get(sub_uv, hh.second);
        xmin = (std::min)(xmin, double(p.x()));
        xmax = (std::max)(xmax, double(p.x()));
        ymin = (std::min)(ymin, double(p.y()));
        ymax = (std::max)(ymax, double(p.y()));
      }
    const double gap = std::isfinite(xmax - xmin) ? 0.05 * (std::max)(xmax - xmin, ymax - ymin) : 0.;
    const double shift = std::isfinite(xmin) ? (i == 0 ? 0. : uv_right + gap - xmin) : 0.;
    if(std::isfinite(xmax)) uv_right = xmax + shift;
    for(const auto& hh : h2h)
      if(!is_border(hh.second, sub))
      {
        const Point_2 p = get(sub_uv, hh.second);
        put(corner_uv, hh.first, Point_2(p.x() + shift, p.y()));
      }
    const auto sub_cone = sub.template property_map<vertex_descriptor, int>("v:cone_index");
    if(sub_cone.second)
      for(const auto& vv : v2v) put(cone, vv.first, get(sub_cone.first, vv.second));
    const auto sub_seam = sub.template property_map<edge_descriptor, bool>("e:on_seam");
    if(sub_seam.second)
      for(const auto& hh : h2h) put(seam, edge(hh.first, tm), get(sub_seam.first, edge(hh.second, sub)));

    // per-face measures in the faces' order in tm (faces(sub) is in the order of f2f)
    const Distortion_report& d = pr.distortion;
    have_xi = have_xi && d.xi.size() == f2f.size();
    if(d.theta.size() == f2f.size())
    {
      std::size_t j = 0;
      for(const auto& ff : f2f)
      {
        const std::size_t t = get(position, ff.first);
        const auto h = halfedge(ff.second, sub);
        theta[t] = d.theta[j];
        tau[t] = d.tau[j];
        k[t] = d.k[j];
        if(have_xi) xi[t] = d.xi[j];
        areas[t] = Triangle_jacobian(sub.point(source(h, sub)), sub.point(target(h, sub)),
                                     sub.point(target(next(h, sub), sub))).area();
        ++j;
      }
    }

    // sums
    c.topology.vertices += pr.topology.vertices;
    c.topology.edges += pr.topology.edges;
    c.topology.faces += pr.topology.faces;
    c.topology.boundary_loops += pr.topology.boundary_loops;
    c.topology.euler_characteristic += pr.topology.euler_characteristic;
    c.topology.genus += pr.topology.genus;
    c.topology.components += 1;
    c.field.cones += pr.field.cones;
    c.field.constrained_faces += pr.field.constrained_faces;
    c.cut.seam_edges += pr.cut.seam_edges;
    c.iso_lines.feature_edges += pr.iso_lines.feature_edges;
    c.iso_lines.constrained_edges += pr.iso_lines.constrained_edges;
    c.iso_lines.u_constant_edges += pr.iso_lines.u_constant_edges;
    c.iso_lines.misaligned_edges += pr.iso_lines.misaligned_edges;
    c.iso_lines.corner_conflicts += pr.iso_lines.corner_conflicts;
    c.iso_lines.released_curves += pr.iso_lines.released_curves;
    c.seam_wedges += pr.seam_wedges;
    c.layout.flipped_after_poisson += pr.layout.flipped_after_poisson;
    c.layout.flipped_after_stiffening += pr.layout.flipped_after_stiffening;
    c.layout.flipped_after_untangling += pr.layout.flipped_after_untangling;
    c.newton.iterations += pr.newton.iterations;
    c.newton.history.insert(c.newton.history.end(), pr.newton.history.begin(), pr.newton.history.end());
    // one stop reason if every component stopped for the same one
    c.newton.stop_reason = (i == 0 || std::string(c.newton.stop_reason) == pr.newton.stop_reason)
                               ? pr.newton.stop_reason : "differs per component (see each component)";
    // the energies are area-normalized per component: the combined one is their area-weighted mean
    initial_energy += r.areas.back() * pr.newton.initial_energy;
    final_energy += r.areas.back() * pr.newton.final_energy;
    area_sum += r.areas.back();
    c.flipped_faces += pr.flipped_faces;
    c.wound_vertices += pr.wound_vertices;
    c.seam_residual = (std::max)(c.seam_residual, pr.seam_residual);
    c.field_seconds += pr.field_seconds;
    c.cut_seconds += pr.cut_seconds;
    c.space_seconds += pr.space_seconds;
    c.layout_seconds += pr.layout_seconds;
    c.optimization_seconds += pr.optimization_seconds;
    c.total_seconds += pr.total_seconds;
  }
  if(area_sum > 0.)
  {
    c.newton.initial_energy = initial_energy / area_sum;
    c.newton.final_energy = final_energy / area_sum;
  }
  Distortion_report& d = c.distortion;
  d.theta = theta;
  d.tau = tau;
  d.k = k;
  d.face_count = theta.size();
  d.flipped_faces = c.flipped_faces;
  if(have_xi) d.xi = xi;
  summarize_distortion(d, areas);
  if(c.code == OK) c.message = get_error_message(OK);
  return c.code;
}

} // namespace Shear_seamless_parameterization
} // namespace CGAL

#endif // CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_PARAMETERIZE_COMPONENTS_H
