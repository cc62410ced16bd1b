/* Wave gauges at 1 and 2 ranks: the highest-particle gauge and the volume
 * gauge on flat water (2D and 3D), a lifted bed, a spray particle, a wall
 * bed under a first row that settled towards it, and a sinusoidal surface
 * against its window-averaged elevation. */
#include "mps_test.h"
#include "mps_probes.h"

#define L0 0.01

typedef PetscReal (*Surface)(PetscReal x);

static PetscReal Flat(PetscReal x)
{
  (void)x;
  return 0.2;
}

static PetscReal Wavy(PetscReal x)
{
  return 0.2 + 0.02 * PetscCosReal(2 * PETSC_PI * x / 0.5);
}

/* Columns of fluid on a lattice over [0, 1] x [bed, bed + surface(x)] (column heights rounded to
 * whole layers); rank r owns every size-th particle, plus an optional spray particle. */
static void Fill(MpsParticles *P, Surface f, PetscReal bed, const PetscReal *spray)
{
  PetscMPIInt     rank, size;
  PetscInt        n = 0;
  const PetscReal v[3] = {0, 0, 0};
  T(MPI_Comm_rank(PETSC_COMM_WORLD, &rank));
  T(MPI_Comm_size(PETSC_COMM_WORLD, &size));
  T(MpsParticlesCreate(P));
  for (PetscInt i = 0; i < 100; i++) {
    const PetscReal x      = (i + 0.5) * L0;
    const PetscInt  layers = (PetscInt)PetscFloorReal(f(x) / L0 + 0.5);
    for (PetscInt j = 0; j < layers; j++, n++) {
      const PetscReal X[3] = {x, bed + (j + 0.5) * L0, 0};
      if (n % size == rank) T(MpsParticlesAppend(P, X, v, MPS_FLUID, n));
    }
  }
  if (spray && rank == size - 1) T(MpsParticlesAppend(P, spray, v, MPS_FLUID, n));
}

/* One highest-particle gauge and one volume gauge (half-width w) at station xs. */
static void Gauges(const MpsParticles *P, PetscInt dim, const PetscReal xs[2], PetscReal w, PetscReal out[2])
{
  MpsScene             sc;
  MpsProbe             pr[2];
  MpsOperatorConstants k;
  T(PetscMemzero(&sc, sizeof(sc)));
  T(PetscMemzero(pr, sizeof(pr)));
  sc.dim = dim;
  sc.l0  = dim == 2 ? L0 : 2 * L0;
  sc.rho = 1000;
  for (PetscInt q = 0; q < 2; q++) {
    pr[q].type  = MPS_PROBE_GAUGE;
    pr[q].at[0] = xs[0];
    pr[q].at[1] = xs[1];
  }
  pr[1].width = w;
  sc.nprobe   = 2;
  sc.probe    = pr;
  T(MpsOperatorConstantsSetUp(&k, dim, sc.l0, 2.1 * sc.l0, 3.1 * sc.l0, PETSC_FALSE));
  T(MpsProbesEvaluate(PETSC_COMM_WORLD, &sc, &k, P, out));
}

static void test_flat_and_spray(void **state)
{
  MpsParticles    P;
  PetscReal       g[2];
  const PetscReal xs[2] = {0.3137, 0}, spray[3] = {0.3141, 0.35, 0};
  (void)state;
  Fill(&P, Flat, 0, NULL);
  Gauges(&P, 2, xs, 4 * L0, g);
  assert_real_equal(g[0], 0.2, 1e-12);
  assert_real_equal(g[1], 0.2, 1e-12); /* a hat of whole-l0 half-width sums to its width on the lattice */
  T(MpsParticlesDestroy(&P));

  Fill(&P, Flat, 0.1, NULL); /* the bed is found under the window */
  Gauges(&P, 2, xs, 4 * L0, g);
  assert_real_equal(g[1], 0.3, 1e-12);
  T(MpsParticlesDestroy(&P));

  /* one drop above the station: the highest particle jumps to it, the volume gauge by its volume only */
  Fill(&P, Flat, 0, spray);
  Gauges(&P, 2, xs, 4 * L0, g);
  assert_real_equal(g[0], 0.355, 1e-12);
  assert_true(g[1] > 0.2 && g[1] <= 0.2 + L0 / 4 + 1e-12);
  T(MpsParticlesDestroy(&P));
}

/* A wall layer at the bed (its particles l0/2 below it) and the first fluid row lowered by 0.3 l0, as it
 * settles in a run: the volume gauge reads the bed from the wall, not from the lowest fluid particle. A side
 * wall's particles inside the window, beside the fluid, do not count as bed; nor does a fluid particle just
 * inside the bed's surface hide it. */
static void test_wall_bed(void **state)
{
  MpsParticles    P, Q;
  PetscMPIInt     rank, size;
  PetscReal       g[2];
  const PetscReal xs[2] = {0.3137, 0}, v[3] = {0, 0, 0};
  (void)state;
  T(MPI_Comm_rank(PETSC_COMM_WORLD, &rank));
  T(MPI_Comm_size(PETSC_COMM_WORLD, &size));
  Fill(&P, Flat, 0, NULL);
  T(MpsParticlesCreate(&Q));
  for (PetscInt i = 0; i < P.nown; i++) {
    PetscReal X[3] = {P.x[3 * i], P.x[3 * i + 1], 0};
    if (X[1] < L0) X[1] -= 0.3 * L0;
    T(MpsParticlesAppend(&Q, X, v, MPS_FLUID, P.id[i]));
  }
  for (PetscInt i = 0; i < 100; i++) {
    const PetscReal W[3] = {(i + 0.5) * L0, -0.5 * L0, 0}, S[3] = {0.3137 + 0.5 * L0, 0.5 * L0, 0};
    if (i % size == rank) T(MpsParticlesAppend(&Q, W, v, MPS_WALL, 10000 + i));
    if (i == 0 && rank == 0) T(MpsParticlesAppend(&Q, S, v, MPS_WALL, 20000));
  }
  Gauges(&Q, 2, xs, 4 * L0, g);
  assert_real_equal(g[1], 0.2, 1e-12);
  /* one fluid particle under the station just inside the bed's surface (before the wall clamp puts it back):
   * the wall layer 0.4 l0 below it is still the bed, and a particle's height does not enter the volume */
  for (PetscInt i = 0; i < Q.nown; i++)
    if (Q.kind[i] == MPS_FLUID && Q.x[3 * i + 1] < L0 && PetscAbsReal(Q.x[3 * i] - xs[0]) < 0.5 * L0) Q.x[3 * i + 1] = -0.1 * L0;
  Gauges(&Q, 2, xs, 4 * L0, g);
  assert_real_equal(g[1], 0.2, 1e-12);
  T(MpsParticlesDestroy(&Q));
  Gauges(&P, 2, xs, 4 * L0, g); /* no wall: the lowest fluid particle's bottom, as before */
  assert_real_equal(g[1], 0.2, 1e-12);
  T(MpsParticlesDestroy(&P));
}

static void test_wavy(void **state)
{
  MpsParticles P;
  (void)state;
  Fill(&P, Wavy, 0, NULL);
  for (PetscInt s = 0; s < 7; s++) {
    const PetscReal xs[2] = {0.2 + 0.0917 * s, 0}, w = 4 * L0, k = 2 * PETSC_PI / 0.5, a = 0.5 * k * w;
    /* a triangular window of half-width w scales a cosine by sinc^2(k w / 2) */
    const PetscReal expect = 0.2 + 0.02 * PetscCosReal(k * xs[0]) * PetscSqr(PetscSinReal(a) / a);
    PetscReal       g[2];
    Gauges(&P, 2, xs, w, g);
    assert_real_equal(g[1], expect, 0.3 * L0); /* whole layers: the columns are rounded by up to l0/2 */
  }
  T(MpsParticlesDestroy(&P));
}

static void test_flat_3d(void **state)
{
  MpsParticles    P;
  PetscMPIInt     rank, size;
  PetscInt        n = 0;
  PetscReal       g[2];
  const PetscReal l = 2 * L0, v[3] = {0, 0, 0}, xs[2] = {0.093, 0.111};
  (void)state;
  T(MPI_Comm_rank(PETSC_COMM_WORLD, &rank));
  T(MPI_Comm_size(PETSC_COMM_WORLD, &size));
  T(MpsParticlesCreate(&P));
  for (PetscInt a = 0; a < 10; a++)
    for (PetscInt b = 0; b < 10; b++)
      for (PetscInt c = 0; c < 10; c++, n++) {
        const PetscReal X[3] = {(a + 0.5) * l, (b + 0.5) * l, (c + 0.5) * l};
        if (n % size == rank) T(MpsParticlesAppend(&P, X, v, MPS_FLUID, n));
      }
  Gauges(&P, 3, xs, 2 * l, g);
  assert_real_equal(g[0], 0.2, 1e-12);
  assert_real_equal(g[1], 0.2, 1e-12);
  T(MpsParticlesDestroy(&P));
}

static const struct CMUnitTest tests[] = {
  cmocka_unit_test(test_flat_and_spray),
  cmocka_unit_test(test_wall_bed),
  cmocka_unit_test(test_wavy),
  cmocka_unit_test(test_flat_3d),
};
MPS_TEST_MAIN(tests)
