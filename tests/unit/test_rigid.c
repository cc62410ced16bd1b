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
  assert_real_equal(b.G[0], 0.5 * T, 1e-12); /* no horizontal force */
  return PetscAbsReal(b.G[1] - (1.0 - 0.5 * 9.81 * T * T));
}

static void test_free_fall(void **state)
{
  (void)state;
  const PetscReal e1 = FallError(1e-3), e2 = FallError(5e-4);
  /* symplectic Euler: error g dt t / 2, first order */
  assert_real_equal(e1, 0.5 * 9.81 * 1e-3 * 0.5, 1e-9);
  assert_real_equal(e1 / e2, 2.0, 1e-6);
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
  assert_real_equal(b.G[1], 1.0, 0); /* held degrees of freedom stay */
}

static void test_release(void **state)
{
  MpsRigid        b = Body();
  const PetscReal g[3] = {0, -9.81, 0}, dt = 1e-3, tr = 0.2005; /* mid-step: the first free step starts at 0.201 */
  const PetscInt  n = 500, m = n - 201;                          /* free steps */
  (void)state;
  b.V[0]    = 0;
  b.fix[1]  = b.fix[2] = PETSC_TRUE;
  b.release = tr;
  b.M       = 0.3; /* a moment the held roll must not feel before tr */
  for (PetscInt k = 0; k < n; k++) {
    T(MpsRigidAdvance(PETSC_COMM_WORLD, 1, &b, g, k * dt, dt));
    if (k < 201) {
      assert_real_equal(b.G[1], 1.0, 0);
      assert_real_equal(b.theta, 0.0, 0);
    }
  }
  /* from rest: symplectic Euler's m steps, z0 - g dt^2 m (m + 1) / 2 (a step early or late misses by g dt^2 m),
   * within its first-order error of the analytic free fall and spin-up */
  const PetscReal s = m * dt;
  assert_real_equal(b.G[1], 1.0 - 0.5 * 9.81 * dt * dt * m * (m + 1), 1e-12);
  assert_real_equal(b.theta, 0.5 * 0.3 * dt * dt * m * (m + 1), 1e-12);
  assert_real_equal(b.G[1], 1.0 - 0.5 * 9.81 * s * s, 0.5 * 9.81 * dt * s * 1.01);
}

static void test_mooring(void **state)
{
  MpsRigid        b = Body();
  const PetscReal g[3] = {0, -9.81, 0}, k = 50.0, w = PetscSqrtReal(k / 2.0), dt = 1e-3;
  PetscReal       err = 0;
  (void)state;
  b.mooring = k;
  b.fix[1]  = PETSC_TRUE; /* the mooring is horizontal: gravity alone would move z */
  b.G[0]    = 0.1;        /* released off its anchor (G0 = 0) with the sway speed of Body() */
  for (PetscInt j = 0; j < 5000; j++) { /* x'' = -(k/m) x: x = 0.1 cos(wt) + (0.5/w) sin(wt) */
    const PetscReal t = (j + 1) * dt;
    T(MpsRigidAdvance(PETSC_COMM_WORLD, 1, &b, g, j * dt, dt));
    err = PetscMax(err, PetscAbsReal(b.G[0] - (0.1 * PetscCosReal(w * t) + 0.5 / w * PetscSinReal(w * t))));
  }
  assert_true(err < 0.01 * 0.14); /* 1 % of the amplitude over 5.6 periods */
  assert_real_equal(b.G[1], 1.0, 0);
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
  assert_real_equal(q0, 0, 0);
  assert_real_equal(qd, 0, 1e-14); /* starts from rest */
  for (PetscReal t = 0.3; t < 4; t += 0.7) { /* rate is the derivative */
    MpsRigidPrescribed(&b, t + h, &q1, &qd);
    MpsRigidPrescribed(&b, t - h, &qm, &qd);
    MpsRigidPrescribed(&b, t, &q0, &qd);
    assert_real_equal(qd, (q1 - qm) / (2 * h), 1e-6);
  }
  MpsRigidPrescribed(&b, 3.25, &q0, &qd); /* after the ramp: full amplitude */
  assert_real_equal(q0, 0.02, 1e-12);
}

static void test_biesel(void **state)
{
  PetscReal kh;
  (void)state;
  /* kh = 1 (reference/wavemaker_biesel_transfer.csv: H/S = 0.98179) */
  const PetscReal h = 0.3, g = 9.81, k = 1 / h, T = 2 * PETSC_PI / PetscSqrtReal(g * k * PetscTanhReal(k * h));
  const PetscReal S = MpsPistonStroke(0.02, T, h, g, &kh);
  assert_real_equal(kh, 1.0, 1e-10);
  assert_real_equal(0.02 / S, 0.98179, 1e-5);
}

/* 3D: free rigid body, no force, no torque. */
static MpsRigid Top(PetscReal I1, PetscReal I2, PetscReal I3, const PetscReal L[3])
{
  MpsRigid b;
  PetscMemzero(&b, sizeof(b));
  b.type = MPS_RIGID_FREE;
  b.mass = 1.0;
  MpsRigidInit3(&b, 0);
  b.I3[0] = I1, b.I3[1] = I2, b.I3[2] = I3;
  for (int d = 0; d < 3; d++) b.L[d] = L[d];
  return b;
}

static void WorldL(const MpsRigid *b, PetscReal Lw[3])
{
  PetscReal R[9];
  MpsQuaternionMatrix(b->q, R);
  for (int i = 0; i < 3; i++) Lw[i] = R[3 * i] * b->L[0] + R[3 * i + 1] * b->L[1] + R[3 * i + 2] * b->L[2];
}

static PetscReal Energy(const MpsRigid *b)
{
  return 0.5 * (b->L[0] * b->L[0] / b->I3[0] + b->L[1] * b->L[1] / b->I3[1] + b->L[2] * b->L[2] / b->I3[2]);
}

/* Torque-free precession of an asymmetric body (I = 1, 2, 3): the angular
 * momentum in the world is conserved to rounding, the energy to O(dt^2)
 * without drift; a symmetric top's body-frame L turns at the analytic rate
 * (I3 - I1)/(I1 I3) L3, with second-order error. */
static void test_torque_free(void **state)
{
  const PetscReal g[3] = {0, 0, 0}, L0[3] = {1.0, 0.5, 2.0}, dt = 1e-3;
  PetscReal       Lw0[3], Lw[3], E0, emax1 = 0, emax2 = 0, lerr = 0;
  MpsRigid        b = Top(1, 2, 3, L0);
  (void)state;
  WorldL(&b, Lw0);
  E0 = Energy(&b);
  for (PetscInt k = 0; k < 20000; k++) { /* 20 s, many tumbling periods */
    T(MpsRigidAdvance(PETSC_COMM_WORLD, 1, &b, g, k * dt, dt));
    const PetscReal e = PetscAbsReal(Energy(&b) / E0 - 1);
    if (k < 10000) emax1 = PetscMax(emax1, e);
    else emax2 = PetscMax(emax2, e);
    WorldL(&b, Lw);
    for (int d = 0; d < 3; d++) lerr = PetscMax(lerr, PetscAbsReal(Lw[d] - Lw0[d]));
  }
  printf("torque-free: |L| error %.2e, energy error %.2e / %.2e (first / second 10 s)\n", (double)lerr, (double)emax1, (double)emax2);
  assert_true(lerr < 1e-11);
  assert_true(emax1 < 1e-5 && emax2 < 1e-5);
  assert_true(emax2 < 2 * emax1); /* bounded: no drift */
  assert_real_equal(b.q[0] * b.q[0] + b.q[1] * b.q[1] + b.q[2] * b.q[2] + b.q[3] * b.q[3], 1.0, 1e-12);

  /* symmetric top I = (1, 1, 2), L = (1, 0, 1): (L1, L2) turns at 0.5 rad/s */
  PetscReal err[2];
  for (int r = 0; r < 2; r++) {
    const PetscReal h = r ? 5e-3 : 1e-2, Ls[3] = {1, 0, 1};
    MpsRigid        t = Top(1, 1, 2, Ls);
    const PetscInt  n = (PetscInt)(10.0 / h + 0.5);
    for (PetscInt k = 0; k < n; k++) T(MpsRigidAdvance(PETSC_COMM_WORLD, 1, &t, g, k * h, h));
    err[r] = PetscSqrtReal(PetscSqr(t.L[0] - PetscCosReal(5.0)) + PetscSqr(t.L[1] - PetscSinReal(5.0)));
  }
  printf("symmetric top: error %.2e at dt 1e-2, %.2e at 5e-3\n", (double)err[0], (double)err[1]);
  assert_true(err[0] < 1e-3);
  assert_real_equal(err[0] / err[1], 4.0, 0.2); /* second order */
}

/* Roll past 180 degrees stays continuous in 3D too. */
/* 3D: the rotation held until the release, then spun up about the body's x axis by a moment along it:
 * L_x = M dt m and the roll M dt^2 m (m + 1) / 2 after m free steps, as the 2D integrator's */
static void test_release_3d(void **state)
{
  const PetscReal g[3] = {0, 0, 0}, zero[3] = {0, 0, 0}, dt = 1e-3;
  const PetscInt  n = 500, m = n - 201;
  MpsRigid        b = Top(1, 2, 3, zero);
  (void)state;
  b.fix_rotation = PETSC_TRUE;
  b.release      = 0.2005;
  b.Mv[0]        = 0.3;
  for (PetscInt k = 0; k < n; k++) {
    T(MpsRigidAdvance(PETSC_COMM_WORLD, 1, &b, g, k * dt, dt));
    if (k < 201) {
      assert_real_equal(b.L[0], 0.0, 0);
      assert_real_equal(b.q[0], 1.0, 0);
    }
  }
  assert_real_equal(b.L[0], 0.3 * dt * m, 1e-12);
  assert_real_equal(b.euler[0], 0.5 * 0.3 * dt * dt * m * (m + 1), 1e-9);
}

static void test_roll_continuous_3d(void **state)
{
  const PetscReal g[3] = {0, 0, 0}, L[3] = {2 * PETSC_PI, 0, 0}, dt = 1e-3; /* one turn per second about x */
  MpsRigid        b = Top(1, 1, 1, L);
  PetscReal       last = 0;
  (void)state;
  for (PetscInt k = 0; k < 1500; k++) {
    T(MpsRigidAdvance(PETSC_COMM_WORLD, 1, &b, g, k * dt, dt));
    assert_true(PetscAbsReal(b.euler[0] - last) < 0.01);
    last = b.euler[0];
  }
  assert_real_equal(b.euler[0], 1.5 * 2 * PETSC_PI, 1e-6);
}

static const struct CMUnitTest tests[] = {cmocka_unit_test(test_free_fall), cmocka_unit_test(test_torque_free), cmocka_unit_test(test_roll_continuous_3d), cmocka_unit_test(test_restoring_moment), cmocka_unit_test(test_release), cmocka_unit_test(test_release_3d),
    cmocka_unit_test(test_mooring), cmocka_unit_test(test_prescribed), cmocka_unit_test(test_biesel)};
MPS_TEST_MAIN(tests)
