/* METIS partition of the cell grid: complete, in range, and each of the two
 * loads balanced, also loads past METIS's 32-bit range (run at 1 and 2 ranks; on 1 every cell is rank 0's, so the
 * balance is tested at 2); and, on one process into 2-8 parts, a shallow
 * layer under tall empty headroom cut into slabs. */
#include "mps_test.h"
#include "mps_decomp.h"

/* Partitions a 40 x 24 cell grid with the loads load(cc, j) and checks the
 * first nchk loads (as METIS sees them: w + 1 for a cell with particles, w
 * divided down only past its 32-bit range) within 10 % of even. */
static void Check(PetscInt (*load)(const PetscInt cc[3], int j), int nchk)
{
  MpsGrid     g;
  PetscMPIInt size;
  PetscInt   *w, *owner;
  PetscReal   part[64][MPS_NCON] = {{0}}, total[MPS_NCON] = {0};
  const PetscReal lo[3] = {0, 0, 0}, hi[3] = {1.0, 0.6, 0};

  T(MPI_Comm_size(PETSC_COMM_WORLD, &size));
  T(MpsGridSetUp(&g, 2, lo, hi, 0.025));
  T(PetscMalloc2(MPS_NCON * g.ncell, &w, g.ncell, &owner));
  for (PetscInt c = 0; c < g.ncell; c++) {
    PetscInt cc[3];
    MpsGridCellCoords(&g, c, cc);
    for (int j = 0; j < MPS_NCON; j++) w[MPS_NCON * c + j] = load(cc, j);
    owner[c] = -1;
  }
  T(MpsDecompPartition(PETSC_COMM_WORLD, &g, w, owner));
  for (PetscInt c = 0; c < g.ncell; c++) {
    const PetscBool occupied = (PetscBool)(w[MPS_NCON * c] || w[MPS_NCON * c + 1]);
    assert_true(owner[c] >= 0 && owner[c] < size);
    for (int j = 0; j < MPS_NCON && occupied; j++) {
      part[owner[c]][j] += w[MPS_NCON * c + j] + 1;
      total[j] += w[MPS_NCON * c + j] + 1;
    }
  }
  for (PetscMPIInt r = 0; r < size; r++)
    for (int j = 0; j < nchk; j++) assert_true(part[r][j] <= 1.1 * total[j] / size);
  T(PetscFree2(w, owner));
  T(MpsGridDestroy(&g));
}

/* A dam-break-like load: a heavy lower-left block (fluid) and a bed (walls). */
static PetscInt DamBreak(const PetscInt cc[3], int j)
{
  const PetscBool fluid = cc[0] < 10 && cc[1] < 16, bed = cc[1] < 2;
  return j == 0 ? (fluid ? 400 : bed ? 100 : 0) : (fluid ? 200 : 0);
}

/* The two loads apart: particles' work all along the bed, pressure rows only
 * in a block on the left, where one load alone would put the whole block on
 * one rank. */
static PetscInt Apart(const PetscInt cc[3], int j)
{
  return j == 0 ? (cc[1] < 6 ? 300 : 0) : (cc[0] < 12 && cc[1] >= 6 && cc[1] < 18 ? 250 : 0);
}

/* Loads whose sums pass METIS's 32-bit range (a large run weighed by its
 * rows' nonzeros): scaled down before METIS sees them, still balanced. */
static PetscInt Heavy(const PetscInt cc[3], int j)
{
  return 400000 * DamBreak(cc, j);
}

/* No pressure rows at all: still a partition, the first load balanced. */
static PetscInt NoRows(const PetscInt cc[3], int j)
{
  return j == 0 ? DamBreak(cc, 0) : 0;
}

static void test_dam_break(void **state)
{
  (void)state;
  Check(DamBreak, MPS_NCON);
}

static void test_loads_apart(void **state)
{
  (void)state;
  Check(Apart, MPS_NCON);
}

static void test_heavy_loads(void **state)
{
  (void)state;
  Check(Heavy, MPS_NCON);
}

static void test_no_rows(void **state)
{
  (void)state;
  Check(NoRows, 1);
}

/* A 3D wave tank's cells: water and walls in the lowest nz_w layers of a
 * long tank, empty headroom above, as the solver's grid has it. Cut into
 * P parts, the occupied cells must be balanced and cut across the tank's
 * length, (P - 1) cross-sections at best, and every empty cell just above
 * the water must belong to the cell below it. */
static void test_headroom(void **state)
{
  MpsGrid         g;
  PetscInt       *w, *owner;
  const PetscInt  nz_w = 8;
  const PetscReal lo[3] = {0, 0, 0}, hi[3] = {3.0, 0.4, 1.8};
  (void)state;

  T(MpsGridSetUp(&g, 3, lo, hi, 0.06));
  T(PetscMalloc2(MPS_NCON * g.ncell, &w, g.ncell, &owner));
  for (PetscInt c = 0; c < g.ncell; c++) {
    PetscInt cc[3];
    MpsGridCellCoords(&g, c, cc);
    w[MPS_NCON * c]     = cc[2] < nz_w ? 1200 : 0;
    w[MPS_NCON * c + 1] = cc[2] < nz_w && cc[1] > 0 && cc[1] < g.nc[1] - 1 ? 600 : 0; /* the side walls' dummies: no rows */
  }
  for (PetscInt P = 2; P <= 8; P++) {
    PetscReal part[8][MPS_NCON] = {{0}}, total[MPS_NCON] = {0};
    PetscInt  cut = 0;
    T(MpsDecompPartitionCells(&g, w, P, owner));
    for (PetscInt c = 0; c < g.ncell; c++) {
      PetscInt cc[3];
      assert_true(owner[c] >= 0 && owner[c] < P);
      MpsGridCellCoords(&g, c, cc);
      if (cc[2] >= nz_w) continue;
      for (int j = 0; j < MPS_NCON; j++) {
        part[owner[c]][j] += w[MPS_NCON * c + j];
        total[j] += w[MPS_NCON * c + j];
      }
      for (int d = 0; d < 3; d++) { /* faces towards +d between occupied cells of two parts */
        PetscInt q[3] = {cc[0], cc[1], cc[2]}, n;
        if (++q[d] >= g.nc[d] || (d == 2 && q[2] >= nz_w)) continue;
        n = (q[2] * g.nc[1] + q[1]) * g.nc[0] + q[0];
        cut += owner[n] != owner[c];
      }
      if (cc[2] == nz_w - 1) assert_int_equal(owner[c + g.nc[0] * g.nc[1]], owner[c]);
    }
    for (PetscInt r = 0; r < P; r++)
      for (int j = 0; j < MPS_NCON; j++) assert_true(part[r][j] <= 1.1 * total[j] / P);
    assert_true(cut <= 2 * (P - 1) * g.nc[1] * nz_w);
  }
  T(PetscFree2(w, owner));
  T(MpsGridDestroy(&g));
}

static void test_kind_weights(void **state)
{
  PetscInt f[MPS_NCON] = {0}, w[MPS_NCON] = {0}, d[MPS_NCON] = {0};
  (void)state;
  MpsKindWeightsAdd(MPS_FLUID, f);
  MpsKindWeightsAdd(MPS_WALL, w);
  MpsKindWeightsAdd(MPS_DUMMY, d);
  assert_true(f[0] > d[0] && w[0] > d[0] && d[0] > 0); /* every particle is searched and moved */
  assert_true(f[1] == 2 * w[1] && d[1] == 0);         /* a wall row has half a fluid row's neighbours; dummies are no rows */
}

static const struct CMUnitTest tests[] = {cmocka_unit_test(test_dam_break), cmocka_unit_test(test_loads_apart), cmocka_unit_test(test_heavy_loads), cmocka_unit_test(test_no_rows), cmocka_unit_test(test_headroom), cmocka_unit_test(test_kind_weights)};
MPS_TEST_MAIN(tests)
