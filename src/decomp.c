#include <metis.h>
#include "mps_decomp.h"

/* METIS returns METIS_OK on success. */
#define MpsMetisCall(call) \
  do { \
    int _st = (call); \
    PetscCheck(_st == METIS_OK, PETSC_COMM_SELF, PETSC_ERR_LIB, "METIS failed with status %d in %s", _st, #call); \
  } while (0)

void MpsKindWeightsAdd(PetscInt kind, PetscInt w[MPS_NCON])
{
  w[0] += kind == MPS_FLUID ? 40 : kind == MPS_WALL ? 30 : 10;
  w[1] += kind == MPS_FLUID ? 20 : kind == MPS_WALL ? 10 : 0;
}

static PetscErrorCode PartitionOnRoot(const MpsGrid *g, const PetscInt weight[], PetscInt nparts, PetscInt owner[])
{
  idx_t   nv = (idx_t)g->ncell, ncon = MPS_NCON, np = (idx_t)nparts, objval, options[METIS_NOPTIONS];
  idx_t  *xadj, *adj, *vw, *part;
  PetscInt nn = 0;
  PetscInt64 sum[MPS_NCON] = {0}, div[MPS_NCON];

  PetscFunctionBegin;
  for (PetscInt c = 0; c < g->ncell; c++)
    for (PetscInt j = 0; j < MPS_NCON; j++) sum[j] += weight[MPS_NCON * c + j];
  if (!sum[1]) ncon = 1; /* no pressure rows: the second load would be the cells' 1 each, balancing empty cells */
  for (PetscInt j = 0; j < MPS_NCON; j++) div[j] = 1 + sum[j] / (IDX_MAX / 4); /* METIS's 32-bit weights must not sum past its range */
  PetscCall(PetscMalloc4(nv + 1, &xadj, 2 * g->dim * nv, &adj, (size_t)ncon * nv, &vw, nv, &part));
  xadj[0] = 0;
  for (PetscInt c = 0; c < g->ncell; c++) {
    PetscInt cc[3];
    MpsGridCellCoords(g, c, cc);
    for (PetscInt d = 0; d < g->dim; d++)
      for (PetscInt s = -1; s <= 1; s += 2) {
        PetscInt q[3] = {cc[0], cc[1], cc[2]};
        q[d] += s;
        if (q[d] < 0 || q[d] >= g->nc[d]) continue;
        adj[nn++] = (idx_t)((q[2] * g->nc[1] + q[1]) * g->nc[0] + q[0]);
      }
    xadj[c + 1] = (idx_t)nn;
    for (idx_t j = 0; j < ncon; j++) vw[ncon * c + j] = (idx_t)(weight[MPS_NCON * c + j] / div[j] + 1); /* empty cells (headroom) cost little */
  }
  MpsMetisCall(METIS_SetDefaultOptions(options));
  options[METIS_OPTION_SEED]    = 42; /* deterministic partitions */
  options[METIS_OPTION_NUMBERING] = 0;
  /* On few parts recursive bisection balances both loads better than k-way
   * (3D dam break at 117k, 2 ranks: the larger load 1.03 times the mean,
   * against 1.09); k-way is METIS's choice for many. */
  int (*partition)(idx_t *, idx_t *, idx_t *, idx_t *, idx_t *, idx_t *, idx_t *, idx_t *, real_t *, real_t *, idx_t *, idx_t *, idx_t *) = np <= 8 ? METIS_PartGraphRecursive : METIS_PartGraphKway;
  MpsMetisCall(partition(&nv, &ncon, xadj, adj, vw, NULL, NULL, &np, NULL, NULL, options, &objval, part));
  for (PetscInt c = 0; c < g->ncell; c++) owner[c] = (PetscInt)part[c];
  PetscCall(PetscFree4(xadj, adj, vw, part));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode MpsDecompPartition(MPI_Comm comm, const MpsGrid *g, const PetscInt weight[], PetscInt owner[])
{
  PetscMPIInt size, rank;

  PetscFunctionBegin;
  PetscCallMPI(MPI_Comm_size(comm, &size));
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  if (size == 1 || g->ncell < size) {
    for (PetscInt c = 0; c < g->ncell; c++) owner[c] = c % size;
    PetscFunctionReturn(PETSC_SUCCESS);
  }
  if (rank == 0) PetscCall(PartitionOnRoot(g, weight, size, owner));
  PetscCallMPI(MPI_Bcast(owner, (PetscMPIInt)g->ncell, MPIU_INT, 0, comm));
  PetscFunctionReturn(PETSC_SUCCESS);
}
