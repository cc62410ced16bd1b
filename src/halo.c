#include "mps_halo.h"

#include <string.h>

/* Packed particle record: x[3] v[3] p n kind id, then group r0[3] nrm[3] for
 * migrating particles of scenes with rigid groups; ghosts carry the base
 * record and their owner's index. */
enum { REC = 10, RIGID = 7 };

PetscErrorCode MpsHaloCreate(MPI_Comm comm, MpsHalo *h)
{
  PetscFunctionBegin;
  PetscCall(PetscMemzero(h, sizeof(*h)));
  h->comm  = comm;
  PetscCallMPI(MPI_Type_contiguous(3, MPIU_REAL, &h->vec3));
  PetscCallMPI(MPI_Type_commit(&h->vec3));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode MpsHaloDestroy(MpsHalo *h)
{
  PetscFunctionBegin;
  PetscCall(PetscSFDestroy(&h->sf));
  PetscCall(PetscBTDestroy(&h->border));
  if (h->vec3 != MPI_DATATYPE_NULL && h->vec3) PetscCallMPI(MPI_Type_free(&h->vec3));
  PetscCall(PetscFree(h->sort_start));
  PetscCall(PetscFree2(h->sort_perm, h->sort_cell));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static int Width(const MpsParticles *P, PetscBool ghost)
{
  return ghost ? REC + 1 : REC + (P->rigid ? RIGID : 0);
}

static void Pack(const MpsParticles *P, PetscInt i, PetscReal *r, PetscBool ghost)
{
  for (int d = 0; d < 3; d++) {
    r[d]     = P->x[3 * i + d];
    r[3 + d] = P->v[3 * i + d];
  }
  r[6] = P->p[i];
  r[7] = P->n[i];
  r[8] = (PetscReal)P->kind[i];
  r[9] = (PetscReal)P->id[i]; /* exact below 2^53 */
  if (P->rigid && !ghost) {
    r[10] = (PetscReal)P->group[i];
    for (int d = 0; d < 3; d++) {
      r[11 + d] = P->r0[3 * i + d];
      r[14 + d] = P->nrm[3 * i + d];
    }
  }
}

static void Unpack(MpsParticles *P, PetscInt i, const PetscReal *r, PetscBool ghost)
{
  for (int d = 0; d < 3; d++) {
    P->x[3 * i + d] = r[d];
    P->v[3 * i + d] = r[3 + d];
  }
  P->p[i]    = r[6];
  P->n[i]    = r[7];
  P->kind[i] = (PetscInt)r[8];
  P->id[i]   = (PetscInt64)r[9];
  P->flag[i] = 0;
  P->gidx[i] = -1;
  if (P->rigid) {
    const PetscReal z[3] = {0, 0, 0};
    if (ghost) MpsParticlesSetRigid(P, i, -1, z, z);
    else MpsParticlesSetRigid(P, i, (PetscInt)r[10], &r[11], &r[14]);
  }
}

/* Sends count[r] records of width w from sbuf (grouped by rank); returns the
 * received records in a new buffer. */
static PetscErrorCode Exchange(MPI_Comm comm, int w, const int *count, const PetscReal *sbuf, PetscInt *nrecv, PetscReal **rbuf, int **rcount_out)
{
  PetscMPIInt size;
  int        *rcount, *sc, *sd, *rc, *rd;

  PetscFunctionBegin;
  PetscCallMPI(MPI_Comm_size(comm, &size));
  PetscCall(PetscMalloc5(size, &rcount, size, &sc, size, &sd, size, &rc, size, &rd));
  PetscCallMPI(MPI_Alltoall(count, 1, MPI_INT, rcount, 1, MPI_INT, comm));
  int so = 0, ro = 0;
  for (int r = 0; r < size; r++) {
    sc[r] = w * count[r];
    sd[r] = so;
    so += sc[r];
    rc[r] = w * rcount[r];
    rd[r] = ro;
    ro += rc[r];
  }
  PetscCall(PetscMalloc1(ro + 1, rbuf));
  PetscCallMPI(MPI_Alltoallv(sbuf, sc, sd, MPIU_REAL, *rbuf, rc, rd, MPIU_REAL, comm));
  *nrecv = ro / w;
  if (rcount_out) {
    PetscCall(PetscMalloc1(size, rcount_out));
    PetscCall(PetscArraycpy(*rcount_out, rcount, size));
  }
  PetscCall(PetscFree5(rcount, sc, sd, rc, rd));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* All of one owned particle's values, for the sort's moves in place: type,
 * array and values per particle of every field, the rigid ones apart. */
#define OWN_FIELDS(X) X(PetscReal, x, 3) X(PetscReal, v, 3) X(PetscReal, p, 1) X(PetscReal, n, 1) X(PetscInt, kind, 1) X(PetscInt, flag, 1) X(PetscInt, gidx, 1) X(PetscInt64, id, 1)
#define RIGID_FIELDS(X) X(PetscInt, group, 1) X(PetscReal, r0, 3) X(PetscReal, nrm, 3)
#define FIELD(T, f, k) T f[k];
typedef struct {
  OWN_FIELDS(FIELD) RIGID_FIELDS(FIELD)
} Record;
#undef FIELD

#define GET(T, f, k) \
  _Static_assert(sizeof(T) == sizeof *P->f, "the field list's type of " #f); \
  memcpy(r->f, &P->f[(k) * i], sizeof r->f);
static void Get(const MpsParticles *P, PetscInt i, Record *r)
{
  OWN_FIELDS(GET)
  if (P->rigid) { RIGID_FIELDS(GET) }
}
#undef GET

#define PUT(T, f, k) memcpy(&P->f[(k) * i], r->f, sizeof r->f);
static void Put(MpsParticles *P, PetscInt i, const Record *r)
{
  OWN_FIELDS(PUT)
  if (P->rigid) { RIGID_FIELDS(PUT) }
}
#undef PUT

/* Owned particles sorted by cell along the grid's Morton curve, then id:
 * cache locality, and an order that does not depend on the rank count. The
 * particles move in place, cycle by cycle of the permutation: arrays of their
 * size allocated each step would fault in page by page (MpsHeapSetUp maps
 * them afresh), which at 80k particles was most of this phase; for the same
 * reason the permutation's scratch is kept from step to step. */
static PetscErrorCode SortByCell(MpsHalo *h, MpsParticles *P, const MpsGrid *g)
{
  const PetscInt n = P->nown;
  PetscInt      *start, *perm, *cell;

  PetscFunctionBegin;
  if (n < 2) PetscFunctionReturn(PETSC_SUCCESS);
  if (g->ncell + 1 > h->sort_cellcap) {
    h->sort_cellcap = g->ncell + 1;
    PetscCall(PetscFree(h->sort_start));
    PetscCall(PetscMalloc1(h->sort_cellcap, &h->sort_start));
  }
  if (n > h->sort_cap) {
    h->sort_cap = n + n / 4;
    PetscCall(PetscFree2(h->sort_perm, h->sort_cell));
    PetscCall(PetscMalloc2(h->sort_cap, &h->sort_perm, h->sort_cap, &h->sort_cell));
  }
  start = h->sort_start;
  perm  = h->sort_perm;
  cell  = h->sort_cell;
  PetscCall(PetscArrayzero(start, g->ncell + 1));
  for (PetscInt i = 0; i < n; i++) {
    cell[i] = g->sfc[MpsGridCell(g, &P->x[3 * i])];
    start[cell[i] + 1]++;
  }
  for (PetscInt c = 0; c < g->ncell; c++) start[c + 1] += start[c];
  for (PetscInt i = 0; i < n; i++) perm[start[cell[i]]++] = i;
  /* insertion sort by id inside runs of one cell */
  for (PetscInt k = 1; k < n; k++) {
    PetscInt j = k, pk = perm[k];
    while (j > 0 && cell[perm[j - 1]] == cell[pk] && P->id[perm[j - 1]] > P->id[pk]) {
      perm[j] = perm[j - 1];
      j--;
    }
    perm[j] = pk;
  }
  /* place j takes the particle at perm[j]; a place filled is marked -1 */
  for (PetscInt i = 0; i < n; i++) {
    Record   first, r;
    PetscInt j = i;
    if (perm[i] < 0) continue;
    Get(P, i, &first);
    while (perm[j] != i) {
      const PetscInt k = perm[j];
      Get(P, k, &r);
      Put(P, j, &r);
      perm[j] = -1;
      j       = k;
    }
    Put(P, j, &first);
    perm[j] = -1;
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Ranks other than this one that own a cell nearer than `radius` to x, which
 * lies in cell c (at most 124; radius at most two cell sizes); *own: whether
 * this rank owns one. */
static PetscInt NeighbourRanks(const MpsGrid *g, const PetscInt owner[], const PetscReal x[3], PetscInt c, PetscMPIInt rank, PetscReal radius, PetscInt out[125], PetscBool *own)
{
  PetscInt        cc[3], n = 0;
  const PetscInt  reach = PetscMin(2, (PetscInt)PetscCeilReal(radius / g->h - 1e-6)), dz = g->dim > 2 ? reach : 0;
  const PetscReal r2    = radius * radius;
  MpsGridCellCoords(g, c, cc);
  *own = PETSC_FALSE;
  for (PetscInt k = cc[2] - dz; k <= cc[2] + dz; k++)
    for (PetscInt j = cc[1] - reach; j <= cc[1] + reach; j++)
      for (PetscInt i = cc[0] - reach; i <= cc[0] + reach; i++) {
        if (i < 0 || j < 0 || k < 0 || i >= g->nc[0] || j >= g->nc[1] || k >= g->nc[2]) continue;
        const PetscInt r    = owner[(k * g->nc[1] + j) * g->nc[0] + i];
        const PetscInt ijk[3] = {i, j, k};
        PetscBool      seen = (PetscBool)(r == rank && *own);
        PetscReal      d2   = 0;
        for (PetscInt q = 0; q < n && !seen; q++) seen = (PetscBool)(out[q] == r);
        if (seen) continue;
        for (PetscInt d = 0; d < g->dim; d++) { /* x to the cell's box */
          const PetscReal a = g->origin[d] + ijk[d] * g->h, e = x[d] < a ? a - x[d] : x[d] > a + g->h ? x[d] - a - g->h : 0;
          d2 += e * e;
        }
        if (d2 >= r2) continue;
        if (r == rank) *own = PETSC_TRUE;
        else out[n++] = r;
      }
  return n;
}

/* The lowest id lost on any rank, with its position and velocity (xv) from its rank. */
static PetscErrorCode FirstLost(MpsHalo *h, PetscInt64 id, const PetscReal xv[6])
{
  PetscReal mine[6] = {0, 0, 0, 0, 0, 0}, all[6];

  PetscFunctionBegin;
  PetscCall(MPIU_Allreduce(&id, &h->lost_id, 1, MPIU_INT64, MPI_MIN, h->comm));
  if (id == h->lost_id)
    for (int d = 0; d < 6; d++) mine[d] = xv[d];
  PetscCall(MPIU_Allreduce(mine, all, 6, MPIU_REAL, MPI_SUM, h->comm));
  for (int d = 0; d < 3; d++) h->lost_x[d] = all[d], h->lost_v[d] = all[3 + d];
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode MpsHaloMigrate(MpsHalo *h, MpsParticles *P, const MpsGrid *g, const PetscInt owner[], PetscBool full)
{
  PetscMPIInt rank, size;
  int        *count, *off;
  PetscInt   *dest, nrecv, keep = 0, lost = 0, nsend = 0, lostall;
  PetscInt64  firstlost = INT64_MAX;
  PetscReal  *sbuf, *rbuf, xv[6] = {0, 0, 0, 0, 0, 0};

  PetscFunctionBegin;
  PetscCallMPI(MPI_Comm_rank(h->comm, &rank));
  PetscCallMPI(MPI_Comm_size(h->comm, &size));
  P->nghost = 0;
  PetscCall(PetscSFDestroy(&h->sf));
  PetscCall(PetscCalloc2(size, &count, size + 1, &off));
  PetscCall(PetscMalloc1(P->nown + 1, &dest));
  for (PetscInt i = 0; i < P->nown; i++) {
    const PetscInt c = MpsGridCell(g, &P->x[3 * i]);
    dest[i]          = c < 0 ? -1 : owner[c];
    if (!full && h->slack > 0 && dest[i] >= 0 && dest[i] != rank) { /* a stray stays while within the ghost layer's slack */
      PetscInt  rr[125];
      PetscBool own;
      NeighbourRanks(g, owner, &P->x[3 * i], c, rank, h->slack, rr, &own);
      if (own) dest[i] = rank;
    }
    if (dest[i] >= 0 && dest[i] != rank) {
      count[dest[i]]++;
      nsend++;
    }
  }
  for (int r = 0; r < size; r++) off[r + 1] = off[r] + count[r];
  const int w = Width(P, PETSC_FALSE);
  PetscCall(PetscMalloc1(w * nsend + 1, &sbuf));
  for (PetscInt i = 0; i < P->nown; i++) {
    if (dest[i] >= 0 && dest[i] != rank) Pack(P, i, &sbuf[w * off[dest[i]]++], PETSC_FALSE);
    else if (dest[i] == rank) {
      if (keep != i) { /* compact in place */
        PetscReal r[REC + RIGID];
        Pack(P, i, r, PETSC_FALSE);
        Unpack(P, keep, r, PETSC_FALSE);
      }
      keep++;
    } else {
      if (P->id[i] < firstlost) {
        firstlost = P->id[i];
        for (int d = 0; d < 3; d++) xv[d] = P->x[3 * i + d], xv[3 + d] = P->v[3 * i + d];
      }
      lost++;
    }
  }
  PetscCall(Exchange(h->comm, w, count, sbuf, &nrecv, &rbuf, NULL));
  P->nown = keep;
  PetscCall(MpsParticlesReserve(P, keep + nrecv));
  for (PetscInt k = 0; k < nrecv; k++) Unpack(P, P->nown++, &rbuf[w * k], PETSC_FALSE);
  PetscCall(PetscFree(rbuf));
  PetscCall(PetscFree(sbuf));
  PetscCall(PetscFree(dest));
  PetscCall(PetscFree2(count, off));
  PetscCall(MPIU_Allreduce(&lost, &lostall, 1, MPIU_INT, MPI_SUM, h->comm));
  if (lostall && !h->lost) PetscCall(FirstLost(h, firstlost, xv));
  h->lost += lostall;
  PetscCall(SortByCell(h, P, g));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode MpsHaloSetOwners(MpsHalo *h, const MpsGrid *g, const PetscInt owner[])
{
  PetscMPIInt rank;

  PetscFunctionBegin;
  PetscCallMPI(MPI_Comm_rank(h->comm, &rank));
  PetscCall(PetscBTDestroy(&h->border));
  PetscCall(PetscBTCreate(g->ncell, &h->border));
  for (PetscInt c = 0; c < g->ncell; c++) {
    PetscInt        cc[3];
    const PetscInt  dz = g->dim > 2 ? 2 : 0;
    PetscBool       other = PETSC_FALSE;
    MpsGridCellCoords(g, c, cc);
    for (PetscInt k = PetscMax(0, cc[2] - dz); !other && k <= PetscMin(g->nc[2] - 1, cc[2] + dz); k++)
      for (PetscInt j = PetscMax(0, cc[1] - 2); !other && j <= PetscMin(g->nc[1] - 1, cc[1] + 2); j++)
        for (PetscInt i = PetscMax(0, cc[0] - 2); !other && i <= PetscMin(g->nc[0] - 1, cc[0] + 2); i++) other = (PetscBool)(owner[(k * g->nc[1] + j) * g->nc[0] + i] != rank);
    if (other) PetscCall(PetscBTSet(h->border, c));
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode MpsHaloBuildGhosts(MpsHalo *h, MpsParticles *P, const MpsGrid *g, const PetscInt owner[])
{
  PetscMPIInt  rank, size;
  int         *count, *off, *rcount;
  PetscInt     nrecv, nsend = 0, nr, rr[125], *ilocal;
  PetscBool    own;
  PetscReal   *sbuf, *rbuf;
  PetscSFNode *iremote;
  const PetscReal radius = g->h * (1 + 1e-9) + h->slack; /* the margin: a pair at exactly the cell size is no pair anyway */

  PetscFunctionBegin;
  PetscCallMPI(MPI_Comm_rank(h->comm, &rank));
  PetscCallMPI(MPI_Comm_size(h->comm, &size));
  P->nghost = 0;
  PetscCall(PetscSFDestroy(&h->sf));
  PetscCall(PetscCalloc2(size, &count, size + 1, &off));
  PetscCheck(h->border, h->comm, PETSC_ERR_ORDER, "MpsHaloSetOwners must come before MpsHaloBuildGhosts");
  for (PetscInt i = 0; i < P->nown; i++) {
    const PetscInt c = MpsGridCell(g, &P->x[3 * i]);
    if (!PetscBTLookup(h->border, c)) continue; /* inside the partition: no other rank near */
    nr = NeighbourRanks(g, owner, &P->x[3 * i], c, rank, radius, rr, &own);
    for (PetscInt q = 0; q < nr; q++) count[rr[q]]++;
    nsend += nr;
  }
  for (int r = 0; r < size; r++) off[r + 1] = off[r] + count[r];
  const int w = Width(P, PETSC_TRUE);
  PetscCall(PetscMalloc1(w * nsend + 1, &sbuf));
  for (PetscInt i = 0; i < P->nown; i++) {
    const PetscInt c = MpsGridCell(g, &P->x[3 * i]);
    if (!PetscBTLookup(h->border, c)) continue;
    nr = NeighbourRanks(g, owner, &P->x[3 * i], c, rank, radius, rr, &own);
    for (PetscInt q = 0; q < nr; q++) {
      PetscReal *rec = &sbuf[w * off[rr[q]]++];
      Pack(P, i, rec, PETSC_TRUE);
      rec[REC] = (PetscReal)i;
    }
  }
  PetscCall(Exchange(h->comm, w, count, sbuf, &nrecv, &rbuf, &rcount));
  PetscCall(MpsParticlesReserve(P, P->nown + nrecv));
  PetscCall(PetscMalloc1(nrecv, &ilocal));
  PetscCall(PetscMalloc1(nrecv, &iremote));
  for (PetscInt k = 0, src = 0, left = size ? rcount[0] : 0; k < nrecv; k++) {
    while (left == 0) left = rcount[++src];
    left--;
    Unpack(P, P->nown + k, &rbuf[w * k], PETSC_TRUE);
    ilocal[k]        = P->nown + k;
    iremote[k].rank  = (PetscInt)src;
    iremote[k].index = (PetscInt)rbuf[w * k + REC];
  }
  P->nghost = nrecv;
  PetscCall(PetscSFCreate(h->comm, &h->sf));
  PetscCall(PetscSFSetGraph(h->sf, P->nown, nrecv, ilocal, PETSC_OWN_POINTER, iremote, PETSC_OWN_POINTER));
  PetscCall(PetscSFSetUp(h->sf));
  PetscCall(PetscFree(rcount));
  PetscCall(PetscFree(rbuf));
  PetscCall(PetscFree(sbuf));
  PetscCall(PetscFree2(count, off));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode MpsHaloRefreshReal(MpsHalo *h, PetscReal *f)
{
  PetscFunctionBegin;
  PetscCall(PetscSFBcastBegin(h->sf, MPIU_REAL, f, f, MPI_REPLACE));
  PetscCall(PetscSFBcastEnd(h->sf, MPIU_REAL, f, f, MPI_REPLACE));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode MpsHaloRefreshVec(MpsHalo *h, PetscReal *f)
{
  PetscFunctionBegin;
  PetscCall(PetscSFBcastBegin(h->sf, h->vec3, f, f, MPI_REPLACE));
  PetscCall(PetscSFBcastEnd(h->sf, h->vec3, f, f, MPI_REPLACE));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode MpsHaloRefreshInt(MpsHalo *h, PetscInt *f)
{
  PetscFunctionBegin;
  PetscCall(PetscSFBcastBegin(h->sf, MPIU_INT, f, f, MPI_REPLACE));
  PetscCall(PetscSFBcastEnd(h->sf, MPIU_INT, f, f, MPI_REPLACE));
  PetscFunctionReturn(PETSC_SUCCESS);
}
