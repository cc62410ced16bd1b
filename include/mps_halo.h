#pragma once
#include "mps_compat.h"
/* Every point-to-point message of the solver: particle migration to the
 * owners of their cells and ghost copies (PetscSF: roots = owned particles,
 * leaves = ghosts) refreshed field by field. */
#include <petscsf.h>
#include "mps_grid.h"

typedef struct {
  MPI_Comm     comm;
  PetscSF      sf;
  MPI_Datatype vec3;
  PetscInt     lost;     /* particles that left the domain, all ranks */
  PetscInt     reach;    /* ghost layer in cells: 1, or 2 so that a particle may stray a cell past its rank's cells between full migrations */
} MpsHalo;

PetscErrorCode MpsHaloCreate(MPI_Comm, MpsHalo *);
PetscErrorCode MpsHaloDestroy(MpsHalo *);
/* Drops ghosts, sends owned particles whose cell has another owner (unless
 * not full and the cell lies within reach - 1 cells of this rank's: particles
 * then stay put, and with them the pressure system's rows), removes those
 * outside the grid, sorts owned particles by cell. */
PetscErrorCode MpsHaloMigrate(MpsHalo *, MpsParticles *, const MpsGrid *, const PetscInt owner[], PetscBool full);
/* Rebuilds the ghosts: copies of particles in cells within reach cells of
 * cells of another rank. */
PetscErrorCode MpsHaloBuildGhosts(MpsHalo *, MpsParticles *, const MpsGrid *, const PetscInt owner[]);
/* Copies owned values to the ghosts. */
PetscErrorCode MpsHaloRefreshReal(MpsHalo *, PetscReal *field);
PetscErrorCode MpsHaloRefreshVec(MpsHalo *, PetscReal *field3);
PetscErrorCode MpsHaloRefreshInt(MpsHalo *, PetscInt *field);
