// Copyright (c) 2026 The Shear_seamless_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Shear_seamless_parameterization team

#ifndef CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_INTERNAL_JACOBIAN_INVARIANTS_H
#define CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_INTERNAL_JACOBIAN_INVARIANTS_H

// The chain-rule kit is public (Jacobian_invariants.h); the energies' `internal::` spelling stays.
#include <CGAL/Shear_seamless_parameterization/Jacobian_invariants.h>

namespace CGAL {
namespace Shear_seamless_parameterization {
namespace internal {
using Shear_seamless_parameterization::Invariant;
using Shear_seamless_parameterization::Vector4;
using Shear_seamless_parameterization::vec;
using Shear_seamless_parameterization::unvec;
using Shear_seamless_parameterization::invariant_m11;
using Shear_seamless_parameterization::invariant_m22;
using Shear_seamless_parameterization::invariant_m12;
using Shear_seamless_parameterization::invariant_frobenius;
using Shear_seamless_parameterization::invariant_det;
using Shear_seamless_parameterization::invariant_dot;
using Shear_seamless_parameterization::invariant_adjugate_dot;
using Shear_seamless_parameterization::embed;
using Shear_seamless_parameterization::compose;
} // namespace internal
} // namespace Shear_seamless_parameterization
} // namespace CGAL

#endif // CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_INTERNAL_JACOBIAN_INVARIANTS_H
