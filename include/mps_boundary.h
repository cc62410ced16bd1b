#pragma once
#include "mps_compat.h"
/* Free-surface detection: Dirichlet (P = 0) where n* < beta n0 and the
 * neighbour count is below ratio * count0 (the second test keeps interior
 * particles with a compressed neighbourhood out of the surface). */
#include "mps_operators.h"
#include "mps_rigid.h"

PetscErrorCode MpsFreeSurface(const MpsOperatorConstants *, MpsParticles *, const PetscInt count[], PetscReal beta, PetscReal count_ratio);

/* Leak detection: fluid particles deeper inside a wall's geometry than its
 * wall layers (wall_layers l0: behind the particles that carry pressure, on
 * a lattice staircase too), i.e. gone through the wall; nleak on this
 * rank, and the id and wall of the first. */
PetscErrorCode MpsWallLeaks(const MpsScene *, const MpsRigid *, const MpsParticles *, PetscInt *nleak, PetscInt64 *id, PetscInt *wall);
