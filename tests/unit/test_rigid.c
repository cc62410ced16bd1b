/* The rank-0 rigid-body integrator against analytic solutions (free fall,
 * a spring-like restoring moment), the broadcast state identical on every
 * rank, prescribed motion and Biesel's piston transfer (1 and 2 ranks). */
#include "mps_test.h"
#include "mps_rigid.h"

static MpsRigid Body(void)
{
  MpsRigid b;
  PetscMemzero(&b, sizeof(b));
  b.type    = MPS_RIGID_FREE;
  b.mass    = 2.0;
  b.inertia = 1.0;
  b.G[1] = b.G0[1] = 1.0;
  b.V[0]            = 0.5;
  return b;
}

static PetscReal FallError(PetscReal dt)
{
  MpsRigid        b = Body();
  const PetscReal g[3] = {0, -9.81, 0}, T = 0.5;
  const PetscInt  n    = (PetscInt)(T / dt + 0.5);
  for (PetscInt k = 0; k < n; k++) T(MpsRigidAdvance(PETSC_COMM_WORLD, 1, &b, g, k * dt, dt));
  /* every rank holds the broadcast state */
  PetscReal z = b.G[1], zmax, zmin;
  MPI_Allreduce(&z, &zmax, 1, MPIU_REAL, MPI_MAX, PETSC_COMM_WORLD);
  MPI_Allreduce(&z, &zmin, 1, MPIU_REAL, MPI_MIN, PETSC_COMM_WORLD);
  assert_true(zmax == zmin);
  assert_float_equal(b.G[0], 0.5 * T, 1e-12); /* no horizontal force */
  return PetscAbsReal(b.G[1] - (1.0 - 0.5 * 9.81 * T * T));
}

static void test_free_fall(void **state)
{
  (void)state;
  const PetscReal e1 = FallError(1e-3), e2 = FallError(5e-4);
  /* symplectic Euler: error g dt t / 2, first order */
  assert_float_equal(e1, 0.5 * 9.81 * 1e-3 * 0.5, 1e-9);
  assert_float_equal(e1 / e2, 2.0, 1e-6);
}

static void test_restoring_moment(void **state)
{
  MpsRigid        b = Body();
  const PetscReal g[3] = {0, 0, 0}, w = 2 * PETSC_PI, th0 = 0.2, dt = 1e-3;
  PetscReal       err = 0;
  (void)state;
  b.V[0]  = 0;
  b.theta = th0;
  b.fix[0] = b.fix[1] = PETSC_TRUE;
  for (PetscInt k = 0; k < 10000; k++) { /* ten periods of theta'' = -w^2 theta */
    b.M = -w * w * b.inertia * b.theta;
    T(MpsRigidAdvance(PETSC_COMM_WORLD, 1, &b, g, k * dt, dt));
    err = PetscMax(err, PetscAbsReal(b.theta - th0 * PetscCosReal(w * (k + 1) * dt)));
  }
  assert_true(err < 0.01 * th0);
  assert_float_equal(b.G[1], 1.0, 0); /* held degrees of freedom stay */
}

static void test_prescribed(void **state)
{
  MpsRigid b;
  PetscReal q0, q1, qd, qm, h = 1e-6;
  (void)state;
  PetscMemzero(&b, sizeof(b));
  b.type      = MPS_RIGID_PRESCRIBED;
  b.mode      = MPS_MOTION_SWAY;
  b.amp       = 0.02;
  b.period    = 1.0;
  b.ramp_time = 2.0;
  MpsRigidPrescribed(&b, 0, &q0, &qd);
  assert_float_equal(q0, 0, 0);
  assert_float_equal(qd, 0, 1e-14); /* starts from rest */
  for (PetscReal t = 0.3; t < 4; t += 0.7) { /* rate is the derivative */
    MpsRigidPrescribed(&b, t + h, &q1, &qd);
    MpsRigidPrescribed(&b, t - h, &qm, &qd);
    MpsRigidPrescribed(&b, t, &q0, &qd);
    assert_float_equal(qd, (q1 - qm) / (2 * h), 1e-6);
  }
  MpsRigidPrescribed(&b, 3.25, &q0, &qd); /* after the ramp: full amplitude */
  assert_float_equal(q0, 0.02, 1e-12);
}

static void test_biesel(void **state)
{
  PetscReal kh;
  (void)state;
  /* kh = 1 (reference/wavemaker_biesel_transfer.csv: H/S = 0.98179) */
  const PetscReal h = 0.3, g = 9.81, k = 1 / h, T = 2 * PETSC_PI / PetscSqrtReal(g * k * PetscTanhReal(k * h));
  const PetscReal S = MpsPistonStroke(0.02, T, h, g, &kh);
  assert_float_equal(kh, 1.0, 1e-10);
  assert_float_equal(0.02 / S, 0.98179, 1e-5);
}

static const struct CMUnitTest tests[] = {cmocka_unit_test(test_free_fall), cmocka_unit_test(test_restoring_moment), cmocka_unit_test(test_prescribed), cmocka_unit_test(test_biesel)};
MPS_TEST_MAIN(tests)
