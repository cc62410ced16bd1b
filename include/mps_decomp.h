#pragma once
#include "mps_compat.h"
/* Domain decomposition: the cells of the global grid partitioned with METIS
 * (recursive bisection up to 8 parts, k-way beyond), weighted by the work of
 * the particles in them. Two loads are
 * balanced at once (METIS's multi-constraint partition), because the phases
 * that carry them each wait for the slowest rank: the particles' own work
 * (neighbour search, number density, explicit step, halo) and the pressure
 * rows' (assembly and solve, by their nonzeros). One load alone left the 3D
 * dam break's fluid, whose rows are twice a wall's, mostly on one rank. */
#include <petscsys.h>
#include "mps_grid.h"

enum { MPS_NCON = 2 };

/* Adds the modelled work weights of one particle of a kind to w: w[0] its
 * own work (fluid heavier than dummy), w[1] its pressure row (a wall row
 * reaches about half the neighbours of a fluid row; dummy particles are no
 * rows). Once a pressure matrix exists, the solver weighs a row by its
 * nonzeros there instead (the scales need not match: METIS balances each
 * load on its own). */
void MpsKindWeightsAdd(PetscInt kind, PetscInt w[MPS_NCON]);

/* The partition itself, on one process: owner[c] in [0, nparts) for every
 * cell. METIS sees only the cells with particles; each empty cell goes to
 * the part of the nearest occupied one. */
PetscErrorCode MpsDecompPartitionCells(const MpsGrid *, const PetscInt weight[], PetscInt nparts, PetscInt owner[]);

/* Partitions the grid's cells given the global cell weights weight[MPS_NCON
 * c + j] (identical on every rank); rank 0 runs METIS with a fixed seed and
 * broadcasts owner[]. */
PetscErrorCode MpsDecompPartition(MPI_Comm, const MpsGrid *, const PetscInt weight[], PetscInt owner[]);
