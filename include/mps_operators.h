#pragma once
#include "mps_compat.h"
/* MPS operators as loops over neighbour lists; they read ghosts and write
 * owned particles only. */
#include "mps_particles.h"
#include "mps_grid.h"
#include "mps_scene.h"

typedef struct {
  PetscInt  dim;
  PetscReal l0, re_n, re_lap; /* radii in metres */
  PetscReal n0, lambda0;      /* n0 at re_n; lambda0 at re_lap */
  PetscReal n0_lap;           /* n0 at re_lap (Laplacian normalisation) */
  PetscInt  count0;           /* neighbours of a full particle inside re_n */
} MpsOperatorConstants;

PetscErrorCode MpsOperatorConstantsSetUp(MpsOperatorConstants *, PetscInt dim, PetscReal l0, PetscReal re_n, PetscReal re_lap);

/* n_i = sum_j w(r_ij) at re_n and the count of neighbours inside re_n;
 * rmin (optional): the smallest distance of a fluid particle to any other. */
PetscErrorCode MpsNumberDensity(const MpsOperatorConstants *, const MpsNeighbours *, MpsParticles *, PetscInt count[], PetscReal *rmin);
/* Gradient of a scalar at owned particle i (phi_hat = min over the
 * neighbourhood when use_min). Fluid and wall neighbours only. */
void MpsGradient(const MpsOperatorConstants *, const MpsNeighbours *, const MpsParticles *, const PetscReal phi[], PetscBool use_min, PetscInt i, PetscReal g[3]);
/* Laplacian of a 3-vector field at owned particle i. */
void MpsLaplacianVec(const MpsOperatorConstants *, const MpsNeighbours *, const MpsParticles *, const PetscReal f[], PetscInt i, PetscReal lap[3]);
/* Velocity divergence at owned particle i (MPS divergence model). */
PetscReal MpsDivergence(const MpsOperatorConstants *, const MpsNeighbours *, const MpsParticles *, PetscInt i);

/* Explicit step of owned fluid: u* = u + dt (nu lap u + g); x* = x + dt u*. */
PetscErrorCode MpsExplicitStep(const MpsOperatorConstants *, const MpsNeighbours *, MpsParticles *, PetscReal nu, const PetscReal g[3], PetscReal dt);
/* Damping zones: u <- u / (1 + dt rate s^2), s rising 0 -> 1 from 'from' to 'to' along x. */
PetscErrorCode MpsDampingApply(MpsParticles *, PetscInt n, const MpsDamping *, PetscReal dt);
/* Collision model on owned fluid (K&O 1996): pairs closer than dist approach. */
PetscErrorCode MpsCollision(const MpsOperatorConstants *, const MpsNeighbours *, MpsParticles *, PetscReal dist, PetscReal e, PetscReal dt, PetscReal *scratch);
/* u = u* - dt/rho grad P; x += dt (u - u*), owned fluid. */
PetscErrorCode MpsPressureCorrection(const MpsOperatorConstants *, const MpsNeighbours *, MpsParticles *, PetscReal rho, PetscReal dt, PetscReal *scratch);
