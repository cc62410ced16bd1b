#pragma once
#include "mps_compat.h"
/* Particle generation from the scene's primitives: every point of one lattice
 * (spacing l0, offset l0/2 from the first tank's interior corner) is fluid,
 * wall, dummy or nothing. */
#include "mps_scene.h"

typedef PetscErrorCode (*MpsLatticeVisitor)(void *ctx, const PetscReal x[3], PetscInt kind, PetscInt64 id);

/* Bounding box of every particle the scene generates. */
PetscErrorCode MpsGeometryBounds(const MpsScene *, PetscReal lo[3], PetscReal hi[3]);
/* Calls visit for every particle, in the same order on every rank; fails
 * with a message naming the keys when fluid overlaps a wall or leaves the tank. */
PetscErrorCode MpsGeometryGenerate(const MpsScene *, MpsLatticeVisitor visit, void *ctx);
/* Depth of x inside solid s (> 0 inside, <= 0 outside). */
PetscReal MpsSolidDepth(const MpsSolid *, PetscInt dim, const PetscReal x[3]);
