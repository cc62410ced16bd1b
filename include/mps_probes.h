#pragma once
#include "mps_compat.h"
/* Probes evaluated on owned particles and reduced over ranks: pressure at a
 * point (kernel average), free-surface elevation at a station (the highest
 * particle there, or the bed plus the water column's volume under a
 * triangular window, which is smooth in the particle positions), surge front,
 * mechanical and kinetic energy of the fluid. */
#include "mps_scene.h"
#include "mps_particles.h"
#include "mps_operators.h"

PetscErrorCode MpsProbesEvaluate(MPI_Comm, const MpsScene *, const MpsOperatorConstants *, const MpsParticles *, PetscReal value[]);
