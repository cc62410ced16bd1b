#pragma once
#include "mps_compat.h"
/* Domain decomposition: the cells of the global grid partitioned with METIS
 * k-way, weighted by the work of the particles in them. */
#include <petscsys.h>
#include "mps_grid.h"

/* Work weight of one particle of each kind (fluid heavier than dummy). */
PetscInt MpsKindWeight(PetscInt kind);

/* Partitions the grid's cells given the global cell weights (identical on
 * every rank); rank 0 runs METIS with a fixed seed and broadcasts owner[]. */
PetscErrorCode MpsDecompPartition(MPI_Comm, const MpsGrid *, const PetscInt weight[], PetscInt owner[]);
