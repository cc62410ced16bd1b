#include <stdint.h>
#include "mps_grid.h"

/* The low 21 bits of v with dim - 1 zero bits after each: one coordinate's
 * share of a Morton code. */
static uint64_t Spread(uint64_t v, PetscInt dim)
{
  uint64_t r = 0;
  for (int b = 0; b < 21; b++) r |= ((v >> b) & 1u) << (dim * b);
  return r;
}

static int CompareCode(const void *a, const void *b, void *ctx)
{
  const uint64_t x = *(const uint64_t *)a, y = *(const uint64_t *)b;
  (void)ctx;
  return (x > y) - (x < y);
}

/* Cells numbered along a Z-order curve: neighbouring cells, and so the
 * particles of a neighbourhood, lie close in memory in 3D too, where the
 * row-major order puts the layer above a whole plane of cells away. */
static PetscErrorCode SpaceFillingOrder(MpsGrid *g)
{
  uint64_t *code;
  PetscInt *cell;

  PetscFunctionBegin;
  PetscCheck(PetscMax(g->nc[0], PetscMax(g->nc[1], g->nc[2])) < (1 << 21), PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE, "too many cells along one direction for the Morton order");
  PetscCall(PetscMalloc1(g->ncell, &g->sfc));
  PetscCall(PetscMalloc2(g->ncell, &code, g->ncell, &cell));
  for (PetscInt c = 0; c < g->ncell; c++) {
    PetscInt cc[3];
    MpsGridCellCoords(g, c, cc);
    code[c] = Spread((uint64_t)cc[0], g->dim) | Spread((uint64_t)cc[1], g->dim) << 1 | (g->dim > 2 ? Spread((uint64_t)cc[2], g->dim) << 2 : 0);
    cell[c] = c;
  }
  PetscCall(PetscTimSortWithArray(g->ncell, code, sizeof(*code), cell, sizeof(*cell), CompareCode, NULL));
  for (PetscInt r = 0; r < g->ncell; r++) g->sfc[cell[r]] = r;
  PetscCall(PetscFree2(code, cell));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode MpsGridSetUp(MpsGrid *g, PetscInt dim, const PetscReal lo[3], const PetscReal hi[3], PetscReal h)
{
  PetscFunctionBegin;
  PetscCheck(h > 0, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE, "cell size must be positive");
  g->dim   = dim;
  g->h     = h;
  g->ncell = 1;
  for (PetscInt d = 0; d < 3; d++) {
    g->origin[d] = d < dim ? lo[d] : 0;
    g->nc[d]     = d < dim ? PetscMax(1, (PetscInt)PetscCeilReal((hi[d] - lo[d]) / h)) : 1;
    PetscCheck((double)g->ncell * g->nc[d] < 2e9, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE, "too many cells: domain too large for the spacing");
    g->ncell *= g->nc[d];
  }
  PetscCall(SpaceFillingOrder(g));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode MpsGridDestroy(MpsGrid *g)
{
  PetscFunctionBegin;
  PetscCall(PetscFree(g->sfc));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscInt MpsGridCell(const MpsGrid *g, const PetscReal x[3])
{
  PetscInt c = 0;
  for (PetscInt d = g->dim - 1; d >= 0; d--) {
    const PetscReal s = (x[d] - g->origin[d]) / g->h;
    if (!(s >= 0 && s < g->nc[d])) return -1; /* also catches NaN */
    c = c * g->nc[d] + (PetscInt)s;
  }
  return c;
}

void MpsGridCellCoords(const MpsGrid *g, PetscInt cell, PetscInt c[3])
{
  c[0] = cell % g->nc[0];
  c[1] = (cell / g->nc[0]) % g->nc[1];
  c[2] = cell / (g->nc[0] * g->nc[1]);
}

PetscErrorCode MpsNeighboursBuild(MpsNeighbours *nb, PetscInt dim, const MpsParticles *P, PetscReal radius)
{
  const PetscInt  ntot = P->nown + P->nghost;
  const PetscReal r2max = radius * radius;
  PetscReal       lo[3] = {0, 0, 0};
  PetscInt        nc[3] = {1, 1, 1}, ncell = 1, nnz = 0;

  PetscFunctionBegin;
  nb->radius = radius;
  nb->nrow   = P->nown;
  if (ntot == 0) {
    PetscCall(PetscRealloc(sizeof(PetscInt), &nb->off));
    nb->off[0] = 0;
    PetscFunctionReturn(PETSC_SUCCESS);
  }
  /* local cell grid over the bounding box of owned and ghost particles */
  for (PetscInt d = 0; d < dim; d++) {
    PetscReal a = PETSC_MAX_REAL, b = -PETSC_MAX_REAL;
    for (PetscInt i = 0; i < ntot; i++) {
      a = PetscMin(a, P->x[3 * i + d]);
      b = PetscMax(b, P->x[3 * i + d]);
    }
    lo[d] = a;
    nc[d] = (PetscInt)((b - a) / radius) + 1;
    ncell *= nc[d];
  }
  if (ncell + 1 > nb->cellcap) {
    nb->cellcap = ncell + 1;
    PetscCall(PetscFree(nb->cellstart));
    PetscCall(PetscMalloc1(nb->cellcap, &nb->cellstart));
  }
  if (ntot > nb->pcap) {
    nb->pcap = ntot + ntot / 4;
    PetscCall(PetscFree2(nb->order, nb->pcell));
    PetscCall(PetscMalloc2(nb->pcap, &nb->order, nb->pcap, &nb->pcell));
  }
  PetscCall(PetscArrayzero(nb->cellstart, ncell + 1));
  for (PetscInt i = 0; i < ntot; i++) {
    PetscInt c = 0;
    for (PetscInt d = dim - 1; d >= 0; d--) c = c * nc[d] + PetscMin(nc[d] - 1, (PetscInt)((P->x[3 * i + d] - lo[d]) / radius));
    nb->pcell[i] = c;
    nb->cellstart[c + 1]++;
  }
  for (PetscInt c = 0; c < ncell; c++) nb->cellstart[c + 1] += nb->cellstart[c];
  for (PetscInt i = 0; i < ntot; i++) nb->order[nb->cellstart[nb->pcell[i]]++] = i;
  for (PetscInt c = ncell; c > 0; c--) nb->cellstart[c] = nb->cellstart[c - 1];
  nb->cellstart[0] = 0;

  PetscCall(PetscRealloc(sizeof(PetscInt) * (P->nown + 1), &nb->off));
  if (nb->cap < 16 * P->nown + 16) { /* after a release, room for what it let go and a little more, in one go */
    nb->cap = PetscMax(16 * P->nown + 16, nb->hint + nb->hint / 16);
    PetscCall(PetscRealloc(sizeof(PetscInt) * nb->cap, &nb->idx));
  }
  nb->off[0] = 0;
  for (PetscInt i = 0; i < P->nown; i++) {
    const PetscReal *xi = &P->x[3 * i];
    PetscInt         ci = nb->pcell[i], c3[3];
    c3[0]               = ci % nc[0];
    c3[1]               = (ci / nc[0]) % nc[1];
    c3[2]               = ci / (nc[0] * nc[1]);
    for (PetscInt dz = (dim > 2 ? -1 : 0); dz <= (dim > 2 ? 1 : 0); dz++)
      for (PetscInt dy = -1; dy <= 1; dy++)
        for (PetscInt dx = -1; dx <= 1; dx++) {
          const PetscInt a = c3[0] + dx, b = c3[1] + dy, e = c3[2] + dz;
          if (a < 0 || a >= nc[0] || b < 0 || b >= nc[1] || e < 0 || e >= nc[2]) continue;
          const PetscInt c = (e * nc[1] + b) * nc[0] + a;
          for (PetscInt k = nb->cellstart[c]; k < nb->cellstart[c + 1]; k++) {
            const PetscInt j = nb->order[k];
            if (j == i || MpsDist2(xi, &P->x[3 * j]) >= r2max) continue;
            if (nnz == nb->cap) {
              nb->cap = nb->cap + nb->cap / 4; /* not doubled: the list is a large share of the memory */
              PetscCall(PetscRealloc(sizeof(PetscInt) * nb->cap, &nb->idx));
            }
            nb->idx[nnz++] = j;
          }
        }
    nb->off[i + 1] = nnz;
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode MpsNeighboursRelease(MpsNeighbours *nb)
{
  PetscFunctionBegin;
  nb->hint = nb->nrow ? nb->off[nb->nrow] : 0;
  PetscCall(PetscFree(nb->idx));
  PetscCall(PetscFree2(nb->order, nb->pcell));
  nb->cap = nb->pcap = nb->nrow = 0;
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode MpsNeighboursDestroy(MpsNeighbours *nb)
{
  PetscFunctionBegin;
  PetscCall(PetscFree(nb->off));
  PetscCall(PetscFree(nb->idx));
  PetscCall(PetscFree(nb->cellstart));
  PetscCall(PetscFree2(nb->order, nb->pcell));
  PetscCall(PetscMemzero(nb, sizeof(*nb)));
  PetscFunctionReturn(PETSC_SUCCESS);
}
