// Copyright (c) 2026 The Shear_seamless_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Shear_seamless_parameterization team

#ifndef CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_INTERNAL_CHOLMOD_SUPERNODES_H
#define CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_INTERNAL_CHOLMOD_SUPERNODES_H

// CHOLMOD's supernodal Cholesky as the package uses it: Eigen's wrapper with its factor
// visible (to report the supernodes), and the amalgamation of the symbolic analysis.

#if defined(CGAL_SSP_USE_CHOLMOD)

#include <Eigen/CholmodSupport>
#include <Eigen/Sparse>

#include <cstddef>

namespace CGAL {
namespace Shear_seamless_parameterization {
namespace internal {

// Sets how far the symbolic analysis merges fundamental supernodes (columns of L with nested
// patterns) into larger ones that hold some explicit zeros: CHOLMOD's `nrelax`/`zrelax`.
// CHOLMOD merges when the result has at most nrelax[0] columns, or at most nrelax[1] with
// fewer than zrelax[0] of its entries zero, or at most nrelax[2] with fewer than zrelax[1],
// or any size with fewer than zrelax[2]. Relaxed: 16 columns always, 64 with < 80% zeros,
// 128 with < 20%, beyond with < 10% (CHOLMOD's: 4, 16 with 80%, 48 with 10%, 5%).
// Why: Debian's CHOLMOD (3.0, SuiteSparse 5.12) enters an OpenMP region (a compiled-in team) for small loops of
// every supernode; on one thread each region still ends in a futex wake-up (a system call),
// and the supernodes of a surface mesh's Hessian are small and many. Fewer, larger supernodes
// do fewer of them and more of the work in dense BLAS-3 kernels. Measured (2 cores, one
// thread, iso + 10 shear, seconds per Newton iteration, factorization and solves): horse.ply
// 97k faces 0.294 -> 0.212, armadillo 52k 0.141 -> 0.093, bunny00 75k 0.227 -> 0.151,
// camelhead 22.7k 0.075 -> 0.053, same iterates; wider settings (24/96/192, 32/64/128, or 30%
// and 20% zeros) measured no better.
inline void set_supernode_amalgamation(cholmod_common& c, bool relaxed)
{
  if(relaxed)
  {
    c.nrelax[0] = 16; c.nrelax[1] = 64; c.nrelax[2] = 128;
    c.zrelax[0] = 0.8; c.zrelax[1] = 0.2; c.zrelax[2] = 0.1;
  }
  else
  {
    // CHOLMOD's defaults (cholmod_defaults)
    c.nrelax[0] = 4; c.nrelax[1] = 16; c.nrelax[2] = 48;
    c.zrelax[0] = 0.8; c.zrelax[1] = 0.1; c.zrelax[2] = 0.05;
  }
}

// Eigen's supernodal LLT^T with the factor's size visible
template <class Scalar>
class Supernodal_llt : public Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<Scalar>, Eigen::Lower>
{
public:
  // the supernodes of the last analysis (0 before one)
  std::size_t supernode_count() const
  {
    const cholmod_factor* L = this->m_cholmodFactor;
    return (L != nullptr && L->is_super) ? std::size_t(L->nsuper) : 0;
  }
  // the entries the factor stores (its explicit zeros included; 0 before an analysis)
  std::size_t factor_entries() const
  {
    const cholmod_factor* L = this->m_cholmodFactor;
    return (L != nullptr && L->is_super) ? std::size_t(L->xsize) : 0;
  }
};

} // namespace internal
} // namespace Shear_seamless_parameterization
} // namespace CGAL

#endif // CGAL_SSP_USE_CHOLMOD

#endif // CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_INTERNAL_CHOLMOD_SUPERNODES_H
