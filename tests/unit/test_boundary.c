/* Wall boundary safety: fluid that crossed the surface of a wall or a solid
 * body is put back on it (MpsWallClamp), and fluid behind its layers is
 * reported (MpsWallLeaks). */
#include "mps_test.h"
#include "mps_scene.h"
#include "mps_boundary.h"
#include "mps_geometry.h"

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
  const PetscReal xe[3] = {0.1, 0.1, 0.01 + 0.2 * l0}, ve[3] = {0, 0, 0.4};   /* up into the floating box's bottom */
  MpsRigid        r;                                                          /* the box, at rest where it was made */
  PetscReal       m, inert;
  T(PetscMemzero(&r, sizeof(r)));
  MpsBodyProperties(&s.body[0], &m, &inert, r.G);
  for (int d = 0; d < 3; d++) r.G0[d] = r.G[d];
  MpsRigidInit3(&r, 0);
  MpsBodyInertia3(&s.body[0], m, r.G, r.I3, &inert);
  T(MpsParticlesAppend(&P, xa, va, MPS_FLUID, 0));
  T(MpsParticlesAppend(&P, xb, vb, MPS_FLUID, 1));
  T(MpsParticlesAppend(&P, xc, vc, MPS_FLUID, 2));
  T(MpsParticlesAppend(&P, xd, vd, MPS_FLUID, 3));
  T(MpsParticlesAppend(&P, xe, ve, MPS_FLUID, 4));
  T(MpsWallLeaks(&s, &r, &P, &nleak, &id, &wall));
  assert_int_equal(nleak, 1);
  assert_int_equal(id, 3);
  assert_int_equal(wall, 0);
  T(MpsWallClamp(&s, &r, &P, e, &n));
  assert_int_equal(n, 4);
  assert_real_equal(P.x[14], 0.01, 1e-9); /* on the box's bottom, bounced */
  assert_real_equal(P.v[14], -e * 0.4, 1e-9);
  /* on the floor, the normal velocity reversed with restitution, the tangential kept */
  assert_real_equal(P.x[2], 0, 1e-12);
  assert_real_equal(P.v[2], e * 1.0, 1e-9);
  assert_real_equal(P.v[0], 0.2, 1e-12);
  assert_real_equal(P.v[1], -0.1, 1e-12);
  /* back on the partition's face */
  assert_real_equal(P.x[3], 0.22, 1e-9);
  assert_real_equal(P.v[3], -e * 0.5, 1e-9);
  /* the particle in the water is left alone */
  for (int d = 0; d < 3; d++) assert_real_equal(P.x[6 + d], xc[d], 0);
  assert_real_equal(P.v[8], -1.0, 0);
  T(MpsWallLeaks(&s, &r, &P, &nleak, &id, &wall));
  assert_int_equal(nleak, 0);
  T(MpsParticlesDestroy(&P));
  T(MpsSceneDestroy(&s));
}

/* A 2D solid body, moved, rolled and spinning: fluid that crossed one of its
 * round bilge's chords goes back onto the chord, its velocity into the body
 * (relative to the body's moving surface) reversed. */
static void test_body_clamp(void **state)
{
  MpsScene     s;
  MpsParticles P;
  MpsRigid     r;
  PetscInt     n, nleak, wall;
  PetscInt64   id;
  PetscReal    m, inert, cog[3];
  (void)state;
  T(PetscOptionsClear(NULL));
  T(MpsSceneLoad(MPS_TEST_DATA "/surface_round_hull.yaml"));
  T(MpsSceneFromOptions(MPS_TEST_DATA "/surface_round_hull.yaml", &s));
  assert_true(s.wall_clamp); /* auto: the chords lie off the lattice's axes */
  const PetscReal l0 = s.l0, e = s.restitution;
  T(PetscMemzero(&r, sizeof(r)));
  MpsBodyProperties(&s.body[0], &m, &inert, cog);
  for (int d = 0; d < 3; d++) r.G0[d] = cog[d];
  r.G[0] = cog[0] - 0.05, r.G[1] = cog[1] + 0.02, r.G[2] = 0;
  r.V[0] = 0.1, r.V[1] = -0.2, r.theta = 0.4, r.omega = 2.0;
  const PetscReal c = PetscCosReal(r.theta), sn = PetscSinReal(r.theta);
  /* the chord from (0.78776, 0.15102) to (0.79500, 0.15402): its midpoint and inward normal (the outline runs counter-clockwise) */
  const PetscReal a[2] = {0.78776, 0.15102}, b[2] = {0.79500, 0.15402}, len = PetscSqrtReal((b[0] - a[0]) * (b[0] - a[0]) + (b[1] - a[1]) * (b[1] - a[1]));
  const PetscReal mid[2] = {0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])}, nin[2] = {-(b[1] - a[1]) / len, (b[0] - a[0]) / len};
  PetscReal       xw[3][3], nout[2];
  const PetscReal depth[3] = {0.3 * l0, 1.5 * l0, -0.5 * l0}; /* crossed; behind the one wall layer; in the water */
  for (int k = 0; k < 3; k++) {
    const PetscReal u[2] = {mid[0] + depth[k] * nin[0] - cog[0], mid[1] + depth[k] * nin[1] - cog[1]};
    xw[k][0] = r.G[0] + c * u[0] - sn * u[1], xw[k][1] = r.G[1] + sn * u[0] + c * u[1], xw[k][2] = 0;
  }
  nout[0] = -(c * nin[0] - sn * nin[1]), nout[1] = -(sn * nin[0] + c * nin[1]);
  const PetscReal v0[3] = {-0.5 * nout[0], -0.5 * nout[1], 0}; /* towards the body */
  T(MpsParticlesCreate(&P));
  for (int k = 0; k < 3; k++) T(MpsParticlesAppend(&P, xw[k], v0, MPS_FLUID, k));
  T(MpsWallLeaks(&s, &r, &P, &nleak, &id, &wall));
  assert_int_equal(nleak, 1);
  assert_int_equal(id, 1);
  assert_int_equal(wall, s.nsolid); /* the first solid body after the walls */
  PetscReal vw[3];
  MpsRigidPointVelocity(&r, xw[0], vw);
  const PetscReal un = (v0[0] - vw[0]) * nout[0] + (v0[1] - vw[1]) * nout[1];
  assert_true(un < 0);
  T(MpsWallClamp(&s, &r, &P, e, &n));
  assert_int_equal(n, 2);
  /* back on the chord's midpoint, the relative normal velocity reversed with restitution */
  const PetscReal u[2] = {mid[0] - cog[0], mid[1] - cog[1]};
  assert_real_equal(P.x[0], r.G[0] + c * u[0] - sn * u[1], 1e-9);
  assert_real_equal(P.x[1], r.G[1] + sn * u[0] + c * u[1], 1e-9);
  assert_real_equal((P.v[0] - vw[0]) * nout[0] + (P.v[1] - vw[1]) * nout[1], -e * un, 1e-9);
  assert_real_equal((P.v[0] - v0[0]) * nout[1] - (P.v[1] - v0[1]) * nout[0], 0, 1e-8); /* tangential kept (the normal by central differences) */
  for (int d = 0; d < 3; d++) assert_real_equal(P.x[6 + d], xw[2][d], 0);
  T(MpsParticlesDestroy(&P));
  T(MpsSceneDestroy(&s));
  /* a box scene in 2D: every wall on the lattice's axes, no clamp */
  T(PetscOptionsClear(NULL));
  T(MpsSceneLoad(MPS_TEST_DATA "/surface_box.yaml"));
  T(MpsSceneFromOptions(MPS_TEST_DATA "/surface_box.yaml", &s));
  assert_false(s.wall_clamp);
  T(MpsSceneDestroy(&s));
}

static const struct CMUnitTest tests[] = {cmocka_unit_test(test_wall_clamp), cmocka_unit_test(test_body_clamp)};
MPS_TEST_MAIN(tests)
