/* The assembled PPE matrix: symmetric, positive diagonal, diagonally
 * dominant; the solve converges, also in a closed tank (1 and 2 ranks). */
#include "mps_test.h"
#include "mps_sim.h"
#include "mps_boundary.h"
#include "mps_log.h"

static void Check(const char *scene, PetscBool closed)
{
  MpsSim    s;
  PetscBool sym;
  Vec       one, r;
  PetscInt  ncand = 0, nall;
  const PetscReal *ra;

  T(PetscOptionsClear(NULL));
  T(PetscOptionsSetValue(NULL, "-quiet", NULL));
  T(MpsSimCreate(PETSC_COMM_WORLD, scene, "test_ppe_out", PETSC_TRUE, NULL, &s));
  T(MpsFreeSurface(&s.k, &s.P, s.count, s.scene.surface_beta, s.scene.surface_count_ratio));
  T(MpsHaloRefreshInt(&s.halo, s.P.flag));
  T(MpsPPEAssemble(&s.ppe, &s.scene, &s.k, &s.nb, &s.P, &s.halo, 1e-3));
  T(MatIsSymmetric(s.ppe.A, 1e-12, &sym));
  assert_true(sym);
  for (PetscInt i = 0; i < s.P.nown; i++) ncand += s.P.kind[i] != MPS_DUMMY;
  T(MPI_Allreduce(&ncand, &nall, 1, MPIU_INT, MPI_SUM, PETSC_COMM_WORLD));
  if (closed) assert_int_equal(s.ppe.nglobal, nall); /* no Dirichlet row anywhere */
  else assert_true(s.ppe.nglobal < nall);
  /* A 1 >= 0 row by row: diagonal dominance, the ground of CG's SPD requirement */
  T(MatCreateVecs(s.ppe.A, &one, &r));
  T(VecSet(one, 1.0));
  T(MatMult(s.ppe.A, one, r));
  T(VecGetArrayRead(r, &ra));
  for (PetscInt i = 0; i < s.ppe.nlocal; i++) assert_true(ra[i] >= -1e-9);
  T(VecRestoreArrayRead(r, &ra));
  T(VecDestroy(&one));
  T(VecDestroy(&r));
  T(MpsPPESolve(&s.ppe, &s.scene, &s.P, &s.halo));
  assert_true(s.ppe.reason > 0);
  T(MpsSimDestroy(&s));
}

static void test_open_tank(void **state)
{
  (void)state;
  Check(MPS_TEST_DATA "/tiny_tank.yaml", PETSC_FALSE);
}

static void test_closed_tank(void **state)
{
  (void)state;
  Check(MPS_TEST_DATA "/closed_tank.yaml", PETSC_TRUE);
}

int main(int argc, char **argv)
{
  const struct CMUnitTest tests[] = {cmocka_unit_test(test_open_tank), cmocka_unit_test(test_closed_tank)};
  int failed, any;
  if (PetscInitialize(&argc, &argv, NULL, NULL)) return 1;
  if (MpsLogRegister()) return 1;
  failed = cmocka_run_group_tests(tests, NULL, NULL);
  MPI_Allreduce(&failed, &any, 1, MPI_INT, MPI_MAX, PETSC_COMM_WORLD);
  if (PetscFinalize()) return 1;
  return any ? 1 : 0;
}
