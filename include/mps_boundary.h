#pragma once
#include "mps_compat.h"
/* Free-surface detection: Dirichlet (P = 0) where n* < beta n0 and the
 * neighbour count is below ratio * count0 (the second test keeps interior
 * particles with a compressed neighbourhood out of the surface). */
#include "mps_operators.h"
#include "mps_rigid.h"

PetscErrorCode MpsFreeSurface(const MpsOperatorConstants *, MpsParticles *, const PetscInt count[], PetscReal beta, PetscReal count_ratio);

/* Dirichlet pressure of free-surface fluid particle i (surface_pressure:
 * hydrostatic): the particle's centre lies l0/2 inside the water, so its
 * pressure is rho (g . n) l0/2 with n the inward unit normal, -sum_j (x_i -
 * x_j) w_ij normalised over the non-dummy neighbours; 0 where gravity points
 * out of the water (a jet's underside, spray) or no normal is defined. */
PetscReal MpsSurfacePressureHydrostatic(const MpsOperatorConstants *, const MpsNeighbours *, const MpsParticles *, PetscReal rho, const PetscReal g[3], PetscInt i);

/* Leak detection: fluid particles deeper inside a wall's or a solid body's
 * geometry than its wall layers (wall_layers l0: behind the particles that
 * carry pressure, on a lattice staircase too), i.e. gone through it; nleak on
 * this rank, and the id of the first and where it went: wall w < nsolid, or
 * nsolid + b for body b (shell bodies are not checked). */
PetscErrorCode MpsWallLeaks(const MpsScene *, const MpsRigid *, const MpsParticles *, PetscInt *nleak, PetscInt64 *id, PetscInt *wall);

/* Impermeability safety net: a fluid particle that has crossed the surface
 * of a wall or of a solid body (signed depth > 0) is put back on it and its
 * velocity into it, relative to it, reversed with restitution e. Needed in
 * 3D: the square lattice of a wall has holes of l0/sqrt(2) between its
 * particles, wider than the collision distance, and at the waterline the
 * wall carries no pressure, so a slowly sloshing particle slips through (the
 * leak check caught it); in 2D a polygon edge off the lattice's axes is a
 * staircase with such holes. The body feels no reaction. nclamp: particles
 * put back on this rank. */
PetscErrorCode MpsWallClamp(const MpsScene *, const MpsRigid *, MpsParticles *, PetscReal e, PetscInt *nclamp);
