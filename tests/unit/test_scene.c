/* The scene reader: keys resolved into MpsScene, defaults, overrides from
 * the options database, and body properties from the scene. */
#include "mps_test.h"
#include "mps_scene.h"
#include "mps_geometry.h"

static void test_body_scene(void **state)
{
  MpsScene  s;
  PetscReal m, inert, cog[3];
  (void)state;
  T(PetscOptionsClear(NULL));
  T(PetscOptionsSetValue(NULL, "-bodies_0_heel", "7")); /* the command line wins over the file */
  T(MpsSceneLoad(MPS_TEST_DATA "/body_cog.yaml"));
  T(MpsSceneFromOptions(MPS_TEST_DATA "/body_cog.yaml", &s));
  assert_int_equal(s.nbody, 1);
  assert_real_equal(s.body[0].heel, 7 * PETSC_PI / 180, 1e-14);
  MpsBodyProperties(&s.body[0], &m, &inert, cog);
  assert_real_equal(m, 0.1 * 0.1 * 500, 1e-12);
  assert_real_equal(cog[0], 0.2, 0);
  assert_real_equal(cog[1], 0.12, 0);
  assert_real_equal(cog[2], 0, 0); /* a 2D scene: the unused component is zero */
  /* uniform box about a point 0.03 below its centroid: m (B^2 + D^2)/12 + m 0.03^2 */
  assert_real_equal(inert, m * (0.01 + 0.01) / 12 + m * 0.03 * 0.03, 1e-12);
  assert_real_equal(s.g[1], -9.81, 0); /* default gravity along the last axis */
  assert_real_equal(s.rho, 1000, 0);
  T(MpsSceneDestroy(&s));
}

static const struct CMUnitTest tests[] = {cmocka_unit_test(test_body_scene)};
MPS_TEST_MAIN(tests)
