/* METIS partition of the cell grid: complete, in range, balanced (1 and 2 ranks). */
#include "mps_test.h"
#include "mps_decomp.h"

static void test_partition(void **state)
{
  MpsGrid     g;
  PetscMPIInt size;
  PetscInt   *w, *owner, load[64] = {0}, total = 0;
  const PetscReal lo[3] = {0, 0, 0}, hi[3] = {1.0, 0.6, 0};
  (void)state;
  T(MPI_Comm_size(PETSC_COMM_WORLD, &size));
  T(MpsGridSetUp(&g, 2, lo, hi, 0.025));
  T(PetscMalloc2(g.ncell, &w, g.ncell, &owner));
  for (PetscInt c = 0; c < g.ncell; c++) { /* a dam-break-like load: heavy lower-left block */
    PetscInt cc[3];
    MpsGridCellCoords(&g, c, cc);
    w[c] = (cc[0] < 10 && cc[1] < 16) ? 40 : (cc[1] < 2 ? 10 : 0);
  }
  for (PetscInt c = 0; c < g.ncell; c++) owner[c] = -1;
  T(MpsDecompPartition(PETSC_COMM_WORLD, &g, w, owner));
  for (PetscInt c = 0; c < g.ncell; c++) {
    assert_true(owner[c] >= 0 && owner[c] < size);
    load[owner[c]] += 10 * w[c] + 1;
    total += 10 * w[c] + 1;
  }
  for (PetscMPIInt r = 0; r < size; r++) assert_true(load[r] <= 1.1 * total / size);
  T(PetscFree2(w, owner));
  T(MpsGridDestroy(&g));
}

static const struct CMUnitTest tests[] = {cmocka_unit_test(test_partition)};
MPS_TEST_MAIN(tests)
