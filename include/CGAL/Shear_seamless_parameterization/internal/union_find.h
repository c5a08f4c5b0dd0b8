// Copyright (c) 2026 The Shear_seamless_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Shear_seamless_parameterization team

#ifndef CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_INTERNAL_UNION_FIND_H
#define CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_INTERNAL_UNION_FIND_H

#include <numeric>
#include <vector>

namespace CGAL {
namespace Shear_seamless_parameterization {
namespace internal {

// Disjoint sets over 0..n-1 with path halving (used for sharp-edge chains, the dual spanning
// tree, the Steiner tree's terminals and the wedges of a cut mesh).
class Union_find
{
public:
  explicit Union_find(std::size_t n) : m_parent(n) { std::iota(m_parent.begin(), m_parent.end(), std::size_t(0)); }

  std::size_t find(std::size_t x)
  {
    while(m_parent[x] != x) x = m_parent[x] = m_parent[m_parent[x]];
    return x;
  }

  // joins the sets of a and b; returns false if they were already one set
  bool unite(std::size_t a, std::size_t b)
  {
    a = find(a);
    b = find(b);
    if(a == b) return false;
    m_parent[a] = b;
    return true;
  }

private:
  std::vector<std::size_t> m_parent;
};

} // namespace internal
} // namespace Shear_seamless_parameterization
} // namespace CGAL

#endif // CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_INTERNAL_UNION_FIND_H
