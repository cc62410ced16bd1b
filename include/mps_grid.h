#pragma once
#include "mps_compat.h"
/* The global background grid of cells (unit of ownership and of the halo)
 * and local neighbour lists. */
#include <petscsys.h>
#include "mps_particles.h"
#include "mps_kernel.h"

typedef struct {
  PetscInt  dim;
  PetscReal origin[3], h; /* h >= largest influence radius */
  PetscInt  nc[3];        /* cells per direction (1 in unused directions) */
  PetscInt  ncell;
  PetscInt *sfc; /* each cell's place along a Z-order (Morton) curve: the order particles are stored in */
} MpsGrid;

PetscErrorCode MpsGridSetUp(MpsGrid *, PetscInt dim, const PetscReal lo[3], const PetscReal hi[3], PetscReal h);
PetscErrorCode MpsGridDestroy(MpsGrid *);
/* Global cell of a point, or -1 outside the grid. */
PetscInt MpsGridCell(const MpsGrid *, const PetscReal x[3]);
void     MpsGridCellCoords(const MpsGrid *, PetscInt cell, PetscInt c[3]);

/* CSR neighbour lists of owned particles (neighbours owned or ghost, within
 * radius, self excluded). */
typedef struct {
  PetscInt *off, *idx;
  PetscInt  nrow, cap, hint; /* hint: entries of the lists last released, the next build's first room */
  PetscReal radius;
  /* scratch of the cell sort */
  PetscInt *cellstart, *order, *pcell;
  PetscInt  cellcap, pcap;
} MpsNeighbours;

PetscErrorCode MpsNeighboursBuild(MpsNeighbours *, PetscInt dim, const MpsParticles *, PetscReal radius);
PetscErrorCode MpsNeighboursDestroy(MpsNeighbours *);
/* Frees the lists and the sort's per-particle scratch, keeping the rest:
 * until the next MpsNeighboursBuild there are no neighbours to use. */
PetscErrorCode MpsNeighboursRelease(MpsNeighbours *);
