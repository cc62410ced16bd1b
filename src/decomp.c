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

/* The cell next to c across face k (k / 2 the axis, k % 2 the side), or -1
 * outside the grid. */
static PetscInt FaceNeighbour(const MpsGrid *g, PetscInt c, PetscInt k)
{
  PetscInt cc[3];

  MpsGridCellCoords(g, c, cc);
  cc[k / 2] += k % 2 ? 1 : -1;
  if (cc[k / 2] < 0 || cc[k / 2] >= g->nc[k / 2]) return -1;
  return (cc[2] * g->nc[1] + cc[1]) * g->nc[0] + cc[0];
}

PetscErrorCode MpsDecompPartitionCells(const MpsGrid *g, const PetscInt weight[], PetscInt nparts, PetscInt owner[])
{
  idx_t      nv = 0, ncon = MPS_NCON, np = (idx_t)nparts, objval, options[METIS_NOPTIONS];
  idx_t     *xadj, *adj, *vw, *part;
  PetscInt   nn = 0, head = 0, tail = 0, *vert, *cell, *queue;
  PetscInt64 sum[MPS_NCON] = {0}, div[MPS_NCON];

  PetscFunctionBegin;
  /* Only cells with particles are vertices. The empty ones (the headroom
   * above the water, three scene heights tall, and the air in the tank) were
   * vertices of weight 1 until session 33: METIS then cut the water into
   * horizontal layers and split parts across the tank (the 3D hull on 3
   * ranks: 21.6k ghosts per rank for 28.7k owned, 5.2k without them). */
  PetscCall(PetscMalloc3(g->ncell, &vert, g->ncell, &cell, g->ncell, &queue));
  for (PetscInt c = 0; c < g->ncell; c++) {
    PetscInt64 w = 0;
    for (PetscInt j = 0; j < MPS_NCON; j++) {
      sum[j] += weight[MPS_NCON * c + j];
      w += weight[MPS_NCON * c + j];
    }
    vert[c] = w > 0 ? nv : -1;
    if (w > 0) cell[nv++] = c;
  }
  if (!sum[1]) ncon = 1; /* no pressure rows: no second load to balance */
  for (PetscInt j = 0; j < MPS_NCON; j++) div[j] = 1 + sum[j] / (IDX_MAX / 4); /* METIS's 32-bit weights must not sum past its range */
  PetscCall(PetscMalloc4(nv + 1, &xadj, 2 * g->dim * nv, &adj, (size_t)ncon * nv, &vw, nv, &part));
  xadj[0] = 0;
  for (idx_t v = 0; v < nv; v++) {
    for (PetscInt k = 0; k < 2 * g->dim; k++) {
      const PetscInt q = FaceNeighbour(g, cell[v], k);
      if (q >= 0 && vert[q] >= 0) adj[nn++] = (idx_t)vert[q];
    }
    xadj[v + 1] = (idx_t)nn;
    for (idx_t j = 0; j < ncon; j++) vw[ncon * v + j] = (idx_t)(weight[MPS_NCON * cell[v] + j] / div[j] + 1); /* no zero weights: a cell of dummies has no rows */
  }
  MpsMetisCall(METIS_SetDefaultOptions(options));
  options[METIS_OPTION_SEED]    = 42; /* deterministic partitions */
  options[METIS_OPTION_NUMBERING] = 0;
  /* On few parts recursive bisection balances both loads better than k-way
   * (3D dam break at 117k, 2 ranks: the larger load 1.03 times the mean,
   * against 1.09); k-way is METIS's choice for many. */
  int (*partition)(idx_t *, idx_t *, idx_t *, idx_t *, idx_t *, idx_t *, idx_t *, idx_t *, real_t *, real_t *, idx_t *, idx_t *, idx_t *) = np <= 8 ? METIS_PartGraphRecursive : METIS_PartGraphKway;
  if (np == 1)
    for (idx_t v = 0; v < nv; v++) part[v] = 0;
  else if (nv >= np) MpsMetisCall(partition(&nv, &ncon, xadj, adj, vw, NULL, NULL, &np, NULL, NULL, options, &objval, part));
  else
    for (idx_t v = 0; v < nv; v++) part[v] = v; /* fewer occupied cells than parts: one each */
  for (PetscInt c = 0; c < g->ncell; c++) {
    owner[c] = vert[c] >= 0 ? (PetscInt)part[vert[c]] : -1;
    if (owner[c] >= 0) queue[tail++] = c;
  }
  /* An empty cell goes to the rank of the nearest occupied one (breadth first
   * across faces), so that spray entering it stays with the water below. */
  while (head < tail) {
    const PetscInt c = queue[head++];
    for (PetscInt k = 0; k < 2 * g->dim; k++) {
      const PetscInt q = FaceNeighbour(g, c, k);
      if (q >= 0 && owner[q] < 0) {
        owner[q]      = owner[c];
        queue[tail++] = q;
      }
    }
  }
  for (PetscInt c = 0; c < g->ncell; c++)
    if (owner[c] < 0) owner[c] = c % nparts; /* no particles anywhere */
  PetscCall(PetscFree4(xadj, adj, vw, part));
  PetscCall(PetscFree3(vert, cell, queue));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode MpsDecompPartition(MPI_Comm comm, const MpsGrid *g, const PetscInt weight[], PetscInt owner[])
{
  PetscMPIInt size, rank;

  PetscFunctionBegin;
  PetscCallMPI(MPI_Comm_size(comm, &size));
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  if (size == 1) {
    for (PetscInt c = 0; c < g->ncell; c++) owner[c] = 0;
    PetscFunctionReturn(PETSC_SUCCESS);
  }
  if (rank == 0) PetscCall(MpsDecompPartitionCells(g, weight, size, owner));
  PetscCallMPI(MPI_Bcast(owner, (PetscMPIInt)g->ncell, MPIU_INT, 0, comm));
  PetscFunctionReturn(PETSC_SUCCESS);
}
