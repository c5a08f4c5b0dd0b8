// Copyright (c) 2026 The Shear_seamless_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Shear_seamless_parameterization team

#ifndef CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_CUT_GRAPH_H
#define CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_CUT_GRAPH_H

#include <CGAL/Shear_seamless_parameterization/Error_code.h>
#include <CGAL/Shear_seamless_parameterization/internal/mesh_indexing.h>
#include <CGAL/Shear_seamless_parameterization/internal/union_find.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <chrono>
#include <limits>
#include <map>
#include <numeric>
#include <queue>
#include <vector>

namespace CGAL {
namespace Shear_seamless_parameterization {

/// \ingroup PkgShearSeamlessParameterizationCutting
/// What `compute_cut_graph()` reports.
struct Cut_graph_statistics
{
  std::size_t seam_edges = 0;        ///< interior edges of the cut
  std::size_t loop_edges = 0;        ///< of which on the loops that cut the handles (and join boundaries)
  std::size_t cone_path_edges = 0;   ///< of which on the paths that connect the cones
  std::size_t sharp_seam_edges = 0;  ///< seam edges that are sharp
  double seconds = 0.;               ///< time
};

/// \ingroup PkgShearSeamlessParameterizationCutting
/// computes a cut graph of `tm`: a set of interior edges through every cone (vertex with a
/// non-zero index) and around every handle, connected to the boundary where there is one, such
/// that cutting along it leaves one topological disk.
///
/// 1. A maximum spanning tree of the dual graph, an edge weighted by its length (times
///    `sharp_penalty` for sharp edges): the primal edges it does not cross are short and rarely
///    sharp. Together with the boundary they form a connected graph, which cuts `tm` into a
///    disk; its dangling branches are pruned, leaving the 2g loops (and the paths joining the
///    boundary loops).
/// 2. The interior cones are joined to that graph (or to each other on a genus-0 closed mesh)
///    by a Steiner tree: Mehlhorn's 2-approximation from one multi-source Dijkstra (edge weight:
///    length, times `sharp_penalty` for sharp edges), so the paths are short and avoid features.
/// \tparam VertexIndexMap a `ReadablePropertyMap` from vertices to `int` (the cone indices)
/// \tparam EdgeIsSharpMap a `ReadablePropertyMap` from edges to `bool`
/// \tparam EdgeOnSeamMap a `WritablePropertyMap` from edges to `bool`, written for every edge
template <class TriangleMesh, class VertexIndexMap, class EdgeIsSharpMap, class EdgeOnSeamMap>
Error_code compute_cut_graph(const TriangleMesh& tm, VertexIndexMap cone_index, EdgeIsSharpMap sharp,
                             EdgeOnSeamMap on_seam, Cut_graph_statistics* statistics = nullptr,
                             double sharp_penalty = 10.)
{
  const auto t0 = std::chrono::steady_clock::now();
  const auto vpm = get(CGAL::vertex_point, tm);
  internal::Mesh_indexing<TriangleMesh> idx(tm);
  internal::Face_geometry<TriangleMesh, decltype(vpm)> geo(idx, vpm);
  const std::size_t nv = idx.vertex_list.size(), ne = idx.edge_list.size(), nf = idx.face_list.size();
  std::vector<double> weight(ne);
  std::vector<char> interior(ne, 0);
  for(std::size_t ei = 0; ei < ne; ++ei)
  {
    const auto e = idx.edge_list[ei];
    interior[ei] = !is_border(e, tm);
    weight[ei] = geo.edge_length[ei] * (get(sharp, e) ? sharp_penalty : 1.);
  }

  // 1. dual maximum spanning tree (Kruskal), then prune the complement.
  std::vector<std::size_t> order;
  for(std::size_t ei = 0; ei < ne; ++ei) if(interior[ei]) order.push_back(ei);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return weight[a] > weight[b] || (weight[a] == weight[b] && a < b);
  });
  internal::Union_find tree(nf);
  std::vector<char> in_cut(ne, 0);  // candidate cut: interior edges not crossed by the tree
  for(std::size_t ei : order)
  {
    const auto h = halfedge(idx.edge_list[ei], tm);
    if(!tree.unite(idx.f(face(h, tm)), idx.f(face(opposite(h, tm), tm)))) in_cut[ei] = 1;
  }
  std::vector<int> degree(nv, 0);
  for(std::size_t ei = 0; ei < ne; ++ei)
    if(in_cut[ei] || !interior[ei])
    {
      const auto h = halfedge(idx.edge_list[ei], tm);
      ++degree[idx.v(source(h, tm))];
      ++degree[idx.v(target(h, tm))];
    }
  std::vector<std::size_t> stack;
  for(std::size_t vi = 0; vi < nv; ++vi) if(degree[vi] == 1) stack.push_back(vi);
  while(!stack.empty())
  {
    const std::size_t vi = stack.back();
    stack.pop_back();
    if(degree[vi] != 1) continue;
    for(auto h : CGAL::halfedges_around_target(idx.vertex_list[vi], tm))
    {
      const std::size_t ei = idx.e(edge(h, tm));
      if(!in_cut[ei]) continue;
      in_cut[ei] = 0;
      degree[vi] = 0;
      const std::size_t wi = idx.v(source(h, tm));
      if(--degree[wi] == 1) stack.push_back(wi);
      break;
    }
  }
  std::size_t loop_edges = 0;
  for(std::size_t ei = 0; ei < ne; ++ei) loop_edges += in_cut[ei];

  // 2. Steiner tree through the interior cones (Mehlhorn).
  std::vector<int> label(nv, -1);  // terminal of each vertex's Voronoi region
  std::vector<double> dist(nv, std::numeric_limits<double>::infinity());
  std::vector<std::size_t> pred_edge(nv, std::size_t(-1));
  typedef std::pair<double, std::size_t> Item;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  int terminals = 0;
  bool have_graph = false;
  for(std::size_t vi = 0; vi < nv; ++vi)
    if(degree[vi] > 0) { label[vi] = 0; dist[vi] = 0.; queue.push(Item(0., vi)); have_graph = true; }
  if(have_graph) terminals = 1;
  std::vector<std::size_t> cones;
  for(std::size_t vi = 0; vi < nv; ++vi)
    if(get(cone_index, idx.vertex_list[vi]) != 0 && label[vi] < 0)
    {
      cones.push_back(vi);
      label[vi] = terminals++;
      dist[vi] = 0.;
      queue.push(Item(0., vi));
    }
  std::size_t cone_path_edges = 0;
  if(terminals > 1)
  {
    while(!queue.empty())
    {
      const Item it = queue.top();
      queue.pop();
      if(it.first > dist[it.second]) continue;
      for(auto h : CGAL::halfedges_around_target(idx.vertex_list[it.second], tm))
      {
        const std::size_t ei = idx.e(edge(h, tm));
        const std::size_t wi = idx.v(source(h, tm));
        const double d = it.first + weight[ei];
        if(d < dist[wi])
        {
          dist[wi] = d;
          label[wi] = label[it.second];
          pred_edge[wi] = ei;
          queue.push(Item(d, wi));
        }
      }
    }
    // cheapest connection between each pair of regions
    std::map<std::pair<int, int>, std::pair<double, std::size_t>> best;
    for(std::size_t ei = 0; ei < ne; ++ei)
    {
      const auto h = halfedge(idx.edge_list[ei], tm);
      const std::size_t a = idx.v(source(h, tm)), b = idx.v(target(h, tm));
      if(label[a] < 0 || label[b] < 0 || label[a] == label[b]) continue;
      const double c = dist[a] + weight[ei] + dist[b];
      const auto key = std::make_pair((std::min)(label[a], label[b]), (std::max)(label[a], label[b]));
      auto found = best.find(key);
      if(found == best.end() || c < found->second.first) best[key] = std::make_pair(c, ei);
    }
    std::vector<std::pair<double, std::size_t>> links;
    for(const auto& b : best) links.push_back(b.second);
    std::sort(links.begin(), links.end());
    internal::Union_find joined(static_cast<std::size_t>(terminals));
    auto add_path = [&](std::size_t vi) {
      while(pred_edge[vi] != std::size_t(-1) && dist[vi] > 0.)
      {
        const std::size_t ei = pred_edge[vi];
        if(!in_cut[ei]) { in_cut[ei] = 1; ++cone_path_edges; }
        const auto h = halfedge(idx.edge_list[ei], tm);
        const std::size_t a = idx.v(source(h, tm));
        vi = (a == vi) ? idx.v(target(h, tm)) : a;
      }
    };
    for(const auto& l : links)
    {
      const auto h = halfedge(idx.edge_list[l.second], tm);
      const std::size_t a = idx.v(source(h, tm)), b = idx.v(target(h, tm));
      if(!joined.unite(std::size_t(label[a]), std::size_t(label[b]))) continue;
      if(!in_cut[l.second]) { in_cut[l.second] = 1; ++cone_path_edges; }
      add_path(a);
      add_path(b);
    }
  }
  // A closed mesh must be cut somewhere to become a disk: if nothing was cut (genus 0 with at
  // most one cone), cut the shortest edge at that cone (or anywhere).
  bool closed = true;
  for(std::size_t ei = 0; ei < ne; ++ei) if(!interior[ei]) { closed = false; break; }
  std::size_t cut_count = 0;
  for(std::size_t ei = 0; ei < ne; ++ei) cut_count += in_cut[ei];
  if(closed && cut_count == 0)
  {
    const std::size_t vi = cones.empty() ? 0 : cones.front();
    std::size_t best_edge = std::size_t(-1);
    for(auto h : CGAL::halfedges_around_target(idx.vertex_list[vi], tm))
    {
      const std::size_t ei = idx.e(edge(h, tm));
      if(best_edge == std::size_t(-1) || weight[ei] < weight[best_edge]) best_edge = ei;
    }
    in_cut[best_edge] = 1;
    ++cone_path_edges;
  }
  std::size_t seam_edges = 0, sharp_seams = 0;
  for(std::size_t ei = 0; ei < ne; ++ei)
  {
    put(on_seam, idx.edge_list[ei], bool(in_cut[ei]));
    if(in_cut[ei])
    {
      ++seam_edges;
      if(get(sharp, idx.edge_list[ei])) ++sharp_seams;
    }
  }
  if(statistics != nullptr)
  {
    statistics->seam_edges = seam_edges;
    statistics->loop_edges = loop_edges;
    statistics->cone_path_edges = cone_path_edges;
    statistics->sharp_seam_edges = sharp_seams;
    statistics->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  return OK;
}

/// \ingroup PkgShearSeamlessParameterizationCutting
/// adds the edges marked in `on_seam` as seams of `seam_mesh` (a `CGAL::Seam_mesh` of `tm`
/// whose own seam maps are all `false`) and returns how many were added. Call it before any
/// other use of `seam_mesh`: `num_vertices()` of a Seam_mesh is cached on first use.
template <class SeamMesh, class TriangleMesh, class EdgeOnSeamMap>
std::size_t add_seams(SeamMesh& seam_mesh, const TriangleMesh& tm, EdgeOnSeamMap on_seam)
{
  std::size_t n = 0;
  for(auto e : edges(tm))
    if(get(on_seam, e) && seam_mesh.add_seam(source(halfedge(e, tm), tm), target(halfedge(e, tm), tm)))
      ++n;
  return n;
}

} // namespace Shear_seamless_parameterization
} // namespace CGAL

#endif // CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_CUT_GRAPH_H
