#pragma once
#include "mps_compat.h"
/* Every point-to-point message of the solver: particle migration to the
 * owners of their cells and ghost copies (PetscSF: roots = owned particles,
 * leaves = ghosts) refreshed field by field. */
#include <petscsf.h>
#include <petscbt.h>
#include "mps_grid.h"

typedef struct {
  MPI_Comm     comm;
  PetscSF      sf;
  MPI_Datatype vec3;
  PetscInt     lost;     /* particles that left the domain, all ranks */
  PetscInt64   lost_id;  /* the first of them (lowest id of the step it happened), its last position and velocity */
  PetscReal    lost_x[3], lost_v[3];
  PetscReal    slack;    /* how far [m] a particle may stray outside its rank's cells between full migrations (0: not at all) */
  PetscBT      border;   /* cells with another rank's cell within two cells: only their particles can be ghosts elsewhere */
  PetscInt    *sort_start, *sort_perm, *sort_cell; /* the cell sort's scratch, kept between steps */
  PetscInt     sort_cellcap, sort_cap;
} MpsHalo;

PetscErrorCode MpsHaloCreate(MPI_Comm, MpsHalo *);
PetscErrorCode MpsHaloDestroy(MpsHalo *);
/* Drops ghosts, sends owned particles whose cell has another owner (unless
 * not full and the particle lies within slack of this rank's cells:
 * particles then stay put, and with them the pressure system's rows),
 * removes those outside the grid (counted in lost; the first one's id,
 * position and velocity kept for the diagnosis), sorts owned particles by
 * cell. */
PetscErrorCode MpsHaloMigrate(MpsHalo *, MpsParticles *, const MpsGrid *, const PetscInt owner[], PetscBool full);
/* Marks the border cells of this rank's partition; after every change of the
 * owners, before the next MpsHaloBuildGhosts. */
PetscErrorCode MpsHaloSetOwners(MpsHalo *, const MpsGrid *, const PetscInt owner[]);
/* Rebuilds the ghosts: copies of the particles nearer than the cell size
 * plus slack to another rank's cells (its particles lie within slack of
 * them, and interact within a cell size). */
PetscErrorCode MpsHaloBuildGhosts(MpsHalo *, MpsParticles *, const MpsGrid *, const PetscInt owner[]);
/* Copies owned values to the ghosts. */
PetscErrorCode MpsHaloRefreshReal(MpsHalo *, PetscReal *field);
PetscErrorCode MpsHaloRefreshVec(MpsHalo *, PetscReal *field3);
PetscErrorCode MpsHaloRefreshInt(MpsHalo *, PetscInt *field);
