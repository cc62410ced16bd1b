#pragma once
#include "mps_compat.h"
/* Free-surface detection: Dirichlet (P = 0) where n* < beta n0 and the
 * neighbour count is below ratio * count0 (the second test keeps interior
 * particles with a compressed neighbourhood out of the surface). */
#include "mps_operators.h"

PetscErrorCode MpsFreeSurface(const MpsOperatorConstants *, MpsParticles *, const PetscInt count[], PetscReal beta, PetscReal count_ratio);
