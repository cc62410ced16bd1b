#pragma once
#include "mps_compat.h"
/* Particles as a struct of arrays: owned particles in [0, nown), read-only
 * ghost copies of other ranks' particles in [nown, nown + nghost). Vectors
 * are stored with three components whatever the dimension. A new array
 * here must also travel in halo.c: Pack/Unpack (migration, ghosts) and
 * Get/Put (the cell sort). */
#include <petscsys.h>

typedef enum { MPS_FLUID = 0, MPS_WALL = 1, MPS_DUMMY = 2 } MpsKind;

/* Surface flag values. */
enum { MPS_INNER = 0, MPS_SURFACE = 1 };

typedef struct {
  PetscInt   nown, nghost, cap;
  PetscReal *x, *v, *p, *n;
  PetscInt  *kind, *flag, *gidx; /* gidx: global PPE unknown or -1 */
  PetscInt64 *id;
  /* rigid groups only (bodies, moving walls): group or -1, body-frame offset
   * from the group's reference point, body-frame normal into the solid of a
   * surface particle (zero elsewhere) */
  PetscBool  rigid;
  PetscInt  *group;
  PetscReal *r0, *nrm;
} MpsParticles;

PetscErrorCode MpsParticlesCreate(MpsParticles *);
PetscErrorCode MpsParticlesReserve(MpsParticles *, PetscInt cap);
PetscErrorCode MpsParticlesAppend(MpsParticles *, const PetscReal x[3], const PetscReal v[3], PetscInt kind, PetscInt64 id);
PetscErrorCode MpsParticlesDestroy(MpsParticles *);
/* Sets group, offset and normal of the last appended particle. */
void MpsParticlesSetRigid(MpsParticles *, PetscInt i, PetscInt group, const PetscReal r0[3], const PetscReal nrm[3]);
