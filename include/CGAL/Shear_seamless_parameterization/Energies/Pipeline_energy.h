// Copyright (c) 2026 The Shear_seamless_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Shear_seamless_parameterization team

#ifndef CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_ENERGIES_PIPELINE_ENERGY_H
#define CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_ENERGIES_PIPELINE_ENERGY_H

// The energies the pipeline minimizes, lambda E_shear + E_reg, as the options name them: used by
// the parameterizer and by the re-optimization of an integer-grid map.

#include <CGAL/Shear_seamless_parameterization/Energies/Frame_alignment_energy.h>
#include <CGAL/Shear_seamless_parameterization/Energies/MIPS_energy.h>
#include <CGAL/Shear_seamless_parameterization/Energies/Shear_energy.h>
#include <CGAL/Shear_seamless_parameterization/Energies/Smoothness_energy.h>
#include <CGAL/Shear_seamless_parameterization/Energies/Symmetric_Dirichlet_energy.h>
#include <CGAL/Shear_seamless_parameterization/Energies/Weighted_sum.h>
#include <CGAL/Shear_seamless_parameterization/Parameterization_options.h>

namespace CGAL {
namespace Shear_seamless_parameterization {
namespace internal {

// lambda E_shear + E_reg for the face regularizers (one weight of the last three is 1)
typedef Weighted_sum<Shear_energy, Symmetric_Dirichlet_energy, MIPS_energy, Frame_alignment_energy> Face_pipeline_energy;
// lambda E_shear + E_smooth (a hinge energy: the problem needs its hinges)
typedef Weighted_sum<Shear_energy, Smoothness_energy> Smooth_pipeline_energy;

inline Face_pipeline_energy pipeline_energy(Regularizer r, double shear_weight)
{
  return Face_pipeline_energy({shear_weight, r == Regularizer::Symmetric_Dirichlet ? 1. : 0.,
                               r == Regularizer::MIPS ? 1. : 0., r == Regularizer::Frame_alignment ? 1. : 0.});
}

inline Smooth_pipeline_energy smooth_pipeline_energy(double shear_weight) { return Smooth_pipeline_energy({shear_weight, 1.}); }

} // namespace internal
} // namespace Shear_seamless_parameterization
} // namespace CGAL

#endif // CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_ENERGIES_PIPELINE_ENERGY_H
