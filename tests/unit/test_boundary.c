/* Wall boundary safety: fluid that crossed a wall's surface is put back on it
 * (MpsWallClamp), and fluid behind a wall's layers is reported (MpsWallLeaks). */
#include "mps_test.h"
#include "mps_scene.h"
#include "mps_boundary.h"

static void test_wall_clamp(void **state)
{
  MpsScene     s;
  MpsParticles P;
  PetscInt     n, nleak, wall;
  PetscInt64   id;
  (void)state;
  T(PetscOptionsClear(NULL));
  T(MpsSceneLoad(MPS_TEST_DATA "/dry_drop_3d.yaml")); /* tank [0, 0.34] x [0, 0.24] x [0, 0.12], partition box x in [0.22, 0.25], z < 0.07 */
  T(MpsSceneFromOptions(MPS_TEST_DATA "/dry_drop_3d.yaml", &s));
  assert_true(s.wall_clamp); /* auto: on in 3D */
  const PetscReal l0 = s.l0, e = s.restitution;
  T(MpsParticlesCreate(&P));
  const PetscReal xa[3] = {0.1, 0.1, -0.3 * l0}, va[3] = {0.2, -0.1, -1.0}; /* into the tank's floor */
  const PetscReal xb[3] = {0.22 + 0.2 * l0, 0.1, 0.03}, vb[3] = {0.5, 0, 0};  /* into the partition's face */
  const PetscReal xc[3] = {0.1, 0.1, 0.5 * l0}, vc[3] = {0, 0, -1.0};        /* in the water */
  const PetscReal xd[3] = {0.1, 0.1, -1.5 * l0}, vd[3] = {0, 0, 0};          /* behind the floor's one layer */
  T(MpsParticlesAppend(&P, xa, va, MPS_FLUID, 0));
  T(MpsParticlesAppend(&P, xb, vb, MPS_FLUID, 1));
  T(MpsParticlesAppend(&P, xc, vc, MPS_FLUID, 2));
  T(MpsParticlesAppend(&P, xd, vd, MPS_FLUID, 3));
  T(MpsWallLeaks(&s, NULL, &P, &nleak, &id, &wall));
  assert_int_equal(nleak, 1);
  assert_int_equal(id, 3);
  assert_int_equal(wall, 0);
  T(MpsWallClamp(&s, NULL, &P, e, &n));
  assert_int_equal(n, 3);
  /* on the floor, the normal velocity reversed with restitution, the tangential kept */
  assert_float_equal(P.x[2], 0, 1e-12);
  assert_float_equal(P.v[2], e * 1.0, 1e-9);
  assert_float_equal(P.v[0], 0.2, 1e-12);
  assert_float_equal(P.v[1], -0.1, 1e-12);
  /* back on the partition's face */
  assert_float_equal(P.x[3], 0.22, 1e-9);
  assert_float_equal(P.v[3], -e * 0.5, 1e-9);
  /* the particle in the water is left alone */
  for (int d = 0; d < 3; d++) assert_float_equal(P.x[6 + d], xc[d], 0);
  assert_float_equal(P.v[8], -1.0, 0);
  T(MpsWallLeaks(&s, NULL, &P, &nleak, &id, &wall));
  assert_int_equal(nleak, 0);
  T(MpsParticlesDestroy(&P));
  T(MpsSceneDestroy(&s));
}

static const struct CMUnitTest tests[] = {cmocka_unit_test(test_wall_clamp)};
MPS_TEST_MAIN(tests)
