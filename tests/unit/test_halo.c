/* Migration and ghost invariants (count, ids, mass, momentum), ghost
 * refresh through PetscSF and migration that lets particles stray a cell
 * (by up to halo_slack), the cell sort carrying every field of a particle,
 * at 1 and 2 ranks. */
#include "mps_test.h"
#include "mps_decomp.h"
#include "mps_halo.h"

#define N 3000

static PetscReal X[N][3], V[N][3];

static void Reduce(const MpsParticles *P, PetscReal out[6])
{
  PetscReal loc[6] = {0, 0, 0, 0, 0, 0};
  for (PetscInt i = 0; i < P->nown; i++) {
    loc[0] += 1;
    loc[1] += (PetscReal)P->id[i];
    loc[2] += (PetscReal)P->id[i] * (PetscReal)P->id[i];
    for (int d = 0; d < 3; d++) loc[3 + d] += P->v[3 * i + d];
  }
  MPI_Allreduce(loc, out, 6, MPIU_REAL, MPI_SUM, PETSC_COMM_WORLD);
}

/* A 1 x 0.5 grid of 0.05 cells partitioned by METIS, and the same random
 * particles X, V on every rank (rank r starts with ids = r mod size). */
static void SetUp(MpsGrid *g, PetscInt **w, PetscInt **owner, PetscRandom *rnd)
{
  const PetscReal lo[3] = {0, 0, 0}, hi[3] = {1.0, 0.5, 0};
  T(MpsGridSetUp(g, 2, lo, hi, 0.05));
  T(PetscMalloc2(MPS_NCON * g->ncell, w, g->ncell, owner));
  for (PetscInt c = 0; c < MPS_NCON * g->ncell; c++) (*w)[c] = 1;
  T(MpsDecompPartition(PETSC_COMM_WORLD, g, *w, *owner));
  T(PetscRandomCreate(PETSC_COMM_SELF, rnd));
  T(PetscRandomSetSeed(*rnd, 99));
  T(PetscRandomSeed(*rnd));
  for (int i = 0; i < N; i++) {
    for (int d = 0; d < 2; d++) T(PetscRandomGetValueReal(*rnd, &X[i][d]));
    X[i][0] *= 0.999;
    X[i][1] *= 0.499;
    X[i][2] = 0;
    for (int d = 0; d < 3; d++) T(PetscRandomGetValueReal(*rnd, &V[i][d]));
  }
}

static void test_halo(void **state)
{
  MpsGrid      g;
  MpsHalo      h;
  MpsParticles P;
  PetscMPIInt  rank, size;
  PetscInt    *w, *owner;
  PetscRandom  rnd;
  PetscReal    s0[6], s1[6];
  (void)state;
  T(MPI_Comm_rank(PETSC_COMM_WORLD, &rank));
  T(MPI_Comm_size(PETSC_COMM_WORLD, &size));
  SetUp(&g, &w, &owner, &rnd);
  T(MpsParticlesCreate(&P));
  for (int i = 0; i < N; i++)
    if (i % size == rank) T(MpsParticlesAppend(&P, X[i], V[i], MPS_FLUID, i));
  T(MpsHaloCreate(PETSC_COMM_WORLD, &h));
  Reduce(&P, s0);
  T(MpsHaloMigrate(&h, &P, &g, owner, PETSC_TRUE));
  Reduce(&P, s1);
  for (int q = 0; q < 6; q++) assert_real_equal(s1[q], s0[q], 1e-9 * (1 + PetscAbsReal(s0[q])));
  assert_real_equal(s1[0], N, 0);
  for (PetscInt i = 0; i < P.nown; i++) assert_int_equal(owner[MpsGridCell(&g, &P.x[3 * i])], rank);
  for (PetscInt i = 1; i < P.nown; i++) { /* stored along the Morton curve, then by id */
    const PetscInt a = g.sfc[MpsGridCell(&g, &P.x[3 * (i - 1)])], b = g.sfc[MpsGridCell(&g, &P.x[3 * i])];
    assert_true(a < b || (a == b && P.id[i - 1] < P.id[i]));
  }

  /* ghosts: exactly the particles of other ranks in cells adjacent to our cells */
  T(MpsHaloSetOwners(&h, &g, owner));
  T(MpsHaloBuildGhosts(&h, &P, &g, owner));
  PetscInt   expect = 0;
  PetscReal  idsum = 0, gsum = 0;
  for (int j = 0; j < N; j++) {
    PetscInt c = MpsGridCell(&g, X[j]), cc[3];
    if (owner[c] == rank) continue;
    MpsGridCellCoords(&g, c, cc);
    PetscBool adj = PETSC_FALSE;
    for (PetscInt b = cc[1] - 1; b <= cc[1] + 1; b++)
      for (PetscInt a = cc[0] - 1; a <= cc[0] + 1; a++)
        if (a >= 0 && b >= 0 && a < g.nc[0] && b < g.nc[1] && owner[b * g.nc[0] + a] == rank) adj = PETSC_TRUE;
    if (adj) {
      expect++;
      idsum += j;
    }
  }
  assert_int_equal(P.nghost, expect);
  for (PetscInt i = P.nown; i < P.nown + P.nghost; i++) gsum += (PetscReal)P.id[i];
  assert_real_equal(gsum, idsum, 0);
  /* refresh: ghosts receive their owners' values */
  for (PetscInt i = 0; i < P.nown; i++) P.p[i] = (PetscReal)P.id[i];
  for (PetscInt i = P.nown; i < P.nown + P.nghost; i++) {
    P.p[i] = -1;
    for (int d = 0; d < 3; d++) P.x[3 * i + d] = -7;
  }
  T(MpsHaloRefreshReal(&h, P.p));
  T(MpsHaloRefreshVec(&h, P.x));
  for (PetscInt i = P.nown; i < P.nown + P.nghost; i++) {
    assert_real_equal(P.p[i], (PetscReal)P.id[i], 0);
    for (int d = 0; d < 3; d++) assert_real_equal(P.x[3 * i + d], X[P.id[i]][d], 0);
  }

  /* move everything, one particle out of the domain: it is counted as lost */
  for (PetscInt i = 0; i < P.nown; i++) {
    PetscReal dx;
    T(PetscRandomGetValueReal(rnd, &dx));
    P.x[3 * i] = PetscMin(0.999, PetscMax(0.0, P.x[3 * i] + 0.1 * (dx - 0.5)));
    if (P.id[i] == 7) P.x[3 * i] = 5.0;
  }
  Reduce(&P, s0);
  T(MpsHaloMigrate(&h, &P, &g, owner, PETSC_TRUE));
  Reduce(&P, s1);
  assert_int_equal(h.lost, 1);
  assert_real_equal(s1[0], N - 1, 0);
  assert_real_equal(s1[1], s0[1] - 7, 0);
  T(MpsHaloDestroy(&h));
  T(MpsGridDestroy(&g));
  T(MpsParticlesDestroy(&P));
  T(PetscRandomDestroy(&rnd));
  T(PetscFree2(w, owner));
}

/* All particles in one corner: at 2 ranks one rank ends up with none, which
 * must work (empty arrays, no ghosts to send). */
static void test_empty_rank(void **state)
{
  MpsGrid      g;
  MpsHalo      h;
  MpsParticles P;
  PetscMPIInt  rank, size;
  PetscInt    *w, *owner, nown, nall;
  const PetscReal lo[3] = {0, 0, 0}, hi[3] = {1.0, 1.0, 0};
  (void)state;
  T(MPI_Comm_rank(PETSC_COMM_WORLD, &rank));
  T(MPI_Comm_size(PETSC_COMM_WORLD, &size));
  T(MpsGridSetUp(&g, 2, lo, hi, 0.1));
  T(PetscMalloc2(g.ncell, &w, g.ncell, &owner));
  for (PetscInt c = 0; c < g.ncell; c++) owner[c] = (c % g.nc[0]) < 5 ? 0 : size - 1;
  T(MpsParticlesCreate(&P));
  for (int i = 0; i < 50; i++) {
    const PetscReal x[3] = {0.01 + 0.005 * (i % 10), 0.01 + 0.005 * (i / 10), 0}, v[3] = {1, 0, 0};
    if (i % size == rank) T(MpsParticlesAppend(&P, x, v, MPS_FLUID, i));
  }
  T(MpsHaloCreate(PETSC_COMM_WORLD, &h));
  T(MpsHaloMigrate(&h, &P, &g, owner, PETSC_TRUE));
  T(MpsHaloSetOwners(&h, &g, owner));
  T(MpsHaloBuildGhosts(&h, &P, &g, owner));
  T(MpsHaloRefreshReal(&h, P.p));
  nown = P.nown;
  T(MPI_Allreduce(&nown, &nall, 1, MPIU_INT, MPI_SUM, PETSC_COMM_WORLD));
  assert_int_equal(nall, 50);
  if (rank == size - 1 && size > 1) assert_int_equal(P.nown, 0);
  assert_int_equal(P.nghost, 0);
  T(MpsHaloDestroy(&h));
  T(MpsGridDestroy(&g));
  T(MpsParticlesDestroy(&P));
  T(PetscFree2(w, owner));
}

/* Migration that is not full, with slack (a fraction of the cell size h): a
 * particle within the slack of its rank's cells stays, one further goes; the
 * ghosts (h + slack deep) still hold every particle within h of every owned
 * one. Returns the ghosts of this rank. */
static PetscInt LazyMigration(PetscReal slack)
{
  MpsGrid      g;
  MpsHalo      h;
  MpsParticles P;
  PetscMPIInt  rank, size;
  PetscInt    *w, *owner, nown, nall, strays = 0, nstray;
  PetscRandom  rnd;
  static PetscReal Y[N][3];
  const PetscReal lo[3] = {0, 0, 0}, hi[3] = {1.0, 0.5, 0}, hc = 0.05;
  T(MPI_Comm_rank(PETSC_COMM_WORLD, &rank));
  T(MPI_Comm_size(PETSC_COMM_WORLD, &size));
  T(MpsGridSetUp(&g, 2, lo, hi, hc));
  T(PetscMalloc2(g.ncell, &w, g.ncell, &owner));
  for (PetscInt c = 0; c < g.ncell; c++) owner[c] = (c % g.nc[0]) < g.nc[0] / 2 ? 0 : size - 1;
  T(PetscRandomCreate(PETSC_COMM_SELF, &rnd));
  T(PetscRandomSetSeed(rnd, 7));
  T(PetscRandomSeed(rnd));
  for (int i = 0; i < N; i++) {
    PetscReal a, b, d;
    T(PetscRandomGetValueReal(rnd, &a));
    T(PetscRandomGetValueReal(rnd, &b));
    T(PetscRandomGetValueReal(rnd, &d));
    X[i][0] = 0.1 + 0.8 * a;
    X[i][1] = 0.499 * b;
    X[i][2] = 0;
    Y[i][0] = X[i][0] + 3 * hc * (d - 0.5); /* up to 1.5 cells */
    Y[i][1] = X[i][1];
    Y[i][2] = 0;
  }
  T(MpsParticlesCreate(&P));
  for (int i = 0; i < N; i++)
    if (i % size == rank) T(MpsParticlesAppend(&P, X[i], V[i], MPS_FLUID, i));
  T(MpsHaloCreate(PETSC_COMM_WORLD, &h));
  h.slack = slack * hc;
  T(MpsHaloMigrate(&h, &P, &g, owner, PETSC_TRUE));
  for (PetscInt i = 0; i < P.nown; i++) PetscArraycpy(&P.x[3 * i], Y[P.id[i]], 3);
  T(MpsHaloMigrate(&h, &P, &g, owner, PETSC_FALSE));
  nown = P.nown;
  T(MPI_Allreduce(&nown, &nall, 1, MPIU_INT, MPI_SUM, PETSC_COMM_WORLD));
  assert_int_equal(nall, N);
  for (PetscInt i = 0; i < P.nown; i++) {
    const PetscBool mine = (PetscBool)(owner[MpsGridCell(&g, &P.x[3 * i])] == rank);
    if (!mine) { /* past the cut at x = nc/2 h by at most the slack */
      strays++;
      assert_true(PetscAbsReal(P.x[3 * i] - g.nc[0] / 2 * hc) <= slack * hc);
    }
  }
  T(MPI_Allreduce(&strays, &nstray, 1, MPIU_INT, MPI_SUM, PETSC_COMM_WORLD));
  if (size > 1) assert_true(nstray > 0);
  T(MpsHaloSetOwners(&h, &g, owner));
  T(MpsHaloBuildGhosts(&h, &P, &g, owner));
  for (PetscInt i = 0; i < P.nown; i++) {
    PetscInt want = 0, have = 0;
    for (int j = 0; j < N; j++) want += MpsDist2(&P.x[3 * i], Y[j]) < hc * hc;
    for (PetscInt j = 0; j < P.nown + P.nghost; j++) have += MpsDist2(&P.x[3 * i], &P.x[3 * j]) < hc * hc;
    assert_int_equal(have, want);
  }
  const PetscInt nghost = P.nghost;
  T(MpsHaloDestroy(&h));
  T(MpsGridDestroy(&g));
  T(MpsParticlesDestroy(&P));
  T(PetscRandomDestroy(&rnd));
  T(PetscFree2(w, owner));
  return nghost;
}

static void test_lazy_migration(void **state)
{
  PetscMPIInt size;
  (void)state;
  T(MPI_Comm_size(PETSC_COMM_WORLD, &size));
  const PetscInt full = LazyMigration(1.0), thin = LazyMigration(0.3);
  if (size > 1) assert_true(thin < 0.8 * full); /* the layer is 1.3 instead of 2 cells deep */
}

/* The cells' Morton order: a permutation; Z-shaped on a 4 x 4 grid; on an
 * odd 3D grid, the eight cells of each 2 x 2 x 2 block consecutive. */
static void test_morton(void **state)
{
  MpsGrid         g;
  const PetscReal lo[3] = {0, 0, 0}, hi2[3] = {4, 4, 0}, hi3[3] = {5, 3, 7};
  const PetscInt  z[4][4] = {{0, 1, 4, 5}, {2, 3, 6, 7}, {8, 9, 12, 13}, {10, 11, 14, 15}}; /* [j][i] */
  (void)state;
  T(MpsGridSetUp(&g, 2, lo, hi2, 1.0));
  for (PetscInt j = 0; j < 4; j++)
    for (PetscInt i = 0; i < 4; i++) assert_int_equal(g.sfc[j * 4 + i], z[j][i]);
  T(MpsGridDestroy(&g));
  T(MpsGridSetUp(&g, 3, lo, hi3, 1.0));
  {
    PetscInt *seen;
    T(PetscCalloc1(g.ncell, &seen));
    for (PetscInt c = 0; c < g.ncell; c++) seen[g.sfc[c]]++;
    for (PetscInt c = 0; c < g.ncell; c++) assert_int_equal(seen[c], 1);
    T(PetscFree(seen));
  }
  for (PetscInt k = 0; k + 1 < 7; k += 2) /* full 2 x 2 x 2 blocks: their ranks are 8 in a row */
    for (PetscInt j = 0; j + 1 < 3; j += 2)
      for (PetscInt i = 0; i + 1 < 5; i += 2) {
        PetscInt mn = g.ncell, mx = -1;
        for (PetscInt c = 0; c < 8; c++) {
          const PetscInt r = g.sfc[((k + c / 4) * 3 + j + (c / 2) % 2) * 5 + i + c % 2];
          mn = PetscMin(mn, r);
          mx = PetscMax(mx, r);
        }
        assert_int_equal(mx - mn, 7);
      }
  T(MpsGridDestroy(&g));
}

/* Migration and the cell sort move every value of a particle with it:
 * position, velocity, pressure, number density, kind and the rigid group's
 * offset and normal. On one rank, a sort only, the surface flag and the
 * pressure row move too (rows keep their numbers while a preconditioner is
 * kept); where particles leave or arrive, a particle's flag and row are its
 * own or reset, never another's. */
static void test_sort_moves_all_fields(void **state)
{
  MpsGrid      g;
  MpsHalo      h;
  MpsParticles P;
  PetscMPIInt  rank, size;
  PetscInt    *w, *owner, total;
  PetscRandom  rnd;
  (void)state;
  T(MPI_Comm_rank(PETSC_COMM_WORLD, &rank));
  T(MPI_Comm_size(PETSC_COMM_WORLD, &size));
  SetUp(&g, &w, &owner, &rnd);
  T(MpsParticlesCreate(&P));
  P.rigid = PETSC_TRUE;
  for (int i = 0; i < N; i++) {
    if (i % size != rank) continue;
    const PetscReal r0[3] = {i, 2.0 * i, 3.0 * i}, nrm[3] = {-i, 0.5 * i, 0};
    T(MpsParticlesAppend(&P, X[i], V[i], i % 2 ? MPS_WALL : MPS_FLUID, i));
    P.p[P.nown - 1]    = 10.0 * i;
    P.n[P.nown - 1]    = 20.0 * i;
    P.flag[P.nown - 1] = i % 2;
    P.gidx[P.nown - 1] = i;
    MpsParticlesSetRigid(&P, P.nown - 1, i % 3, r0, nrm);
  }
  T(MpsHaloCreate(PETSC_COMM_WORLD, &h));
  T(MpsHaloMigrate(&h, &P, &g, owner, PETSC_TRUE));
  for (PetscInt k = 0; k < P.nown; k++) {
    const PetscInt64 i = P.id[k];
    for (int d = 0; d < 3; d++) {
      assert_real_equal(P.x[3 * k + d], X[i][d], 0);
      assert_real_equal(P.v[3 * k + d], V[i][d], 0);
    }
    assert_real_equal(P.p[k], 10.0 * i, 0);
    assert_real_equal(P.n[k], 20.0 * i, 0);
    assert_int_equal(P.kind[k], i % 2 ? MPS_WALL : MPS_FLUID);
    assert_int_equal(P.group[k], i % 3);
    assert_real_equal(P.r0[3 * k + 2], 3.0 * i, 0);
    assert_real_equal(P.nrm[3 * k + 1], 0.5 * i, 0);
    assert_true(P.flag[k] == i % 2 || (size > 1 && P.flag[k] == 0));
    assert_true(P.gidx[k] == i || (size > 1 && P.gidx[k] == -1));
  }
  T(MPI_Allreduce(&P.nown, &total, 1, MPIU_INT, MPI_SUM, PETSC_COMM_WORLD));
  assert_int_equal(total, N);
  T(MpsHaloDestroy(&h));
  T(MpsGridDestroy(&g));
  T(MpsParticlesDestroy(&P));
  T(PetscRandomDestroy(&rnd));
  T(PetscFree2(w, owner));
}

static const struct CMUnitTest tests[] = {cmocka_unit_test(test_halo), cmocka_unit_test(test_morton), cmocka_unit_test(test_empty_rank), cmocka_unit_test(test_lazy_migration), cmocka_unit_test(test_sort_moves_all_fields)};
MPS_TEST_MAIN(tests)
