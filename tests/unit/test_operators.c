/* Kernel, lattice constants and MPS operators on polynomial fields, 2D and 3D. */
#include "mps_test.h"
#include "mps_kernel.h"
#include "mps_operators.h"
#include "mps_boundary.h"

static void test_kernel(void **state)
{
  (void)state;
  assert_real_equal(MpsKernelW(1.05, 2.1), 1.0, 1e-14);
  assert_real_equal(MpsKernelW(2.1, 2.1), 0.0, 0);
  assert_real_equal(MpsKernelW(3.0, 2.1), 0.0, 0);
  assert_real_equal(MpsKernelW(0.0, 2.1), 0.0, 0); /* self excluded */
}

static void test_lattice_constants(void **state)
{
  PetscReal n0, lam;
  PetscInt  c;
  (void)state;
  /* 2D, re = 2.1: 4 neighbours at 1, 4 at sqrt 2, 4 at 2 */
  T(MpsLatticeConstants(2, 1.0, 2.1, &n0, &lam, &c));
  assert_int_equal(c, 12);
  const PetscReal w1 = 1.1, w2 = 2.1 / PetscSqrtReal(2.0) - 1, w3 = 0.05;
  assert_real_equal(n0, 4 * (w1 + w2 + w3), 1e-12);
  assert_real_equal(lam, 4 * (w1 + 2 * w2 + 4 * w3) / (4 * (w1 + w2 + w3)), 1e-12);
  /* scales with l0^2 */
  PetscReal n0b, lamb;
  T(MpsLatticeConstants(2, 0.01, 0.021, &n0b, &lamb, NULL));
  assert_real_equal(n0b, n0, 1e-10);
  assert_real_equal(lamb, lam * 1e-4, 1e-14);
  /* 3D, re = 2.1: 6 at 1, 12 at sqrt 2, 8 at sqrt 3, 6 at 2 */
  T(MpsLatticeConstants(3, 1.0, 2.1, &n0, NULL, &c));
  assert_int_equal(c, 32);
}

/* A full lattice of fluid particles, side m, spacing l0. */
static void Lattice(PetscInt dim, PetscInt m, PetscReal l0, MpsParticles *P, PetscInt *centre)
{
  const PetscInt mz = dim > 2 ? m : 1;
  PetscInt64     id = 0;
  T(MpsParticlesCreate(P));
  for (PetscInt k = 0; k < mz; k++)
    for (PetscInt j = 0; j < m; j++)
      for (PetscInt i = 0; i < m; i++) {
        const PetscReal x[3] = {i * l0, j * l0, dim > 2 ? k * l0 : 0}, v[3] = {0, 0, 0};
        if (i == m / 2 && j == m / 2 && (dim == 2 || k == m / 2)) *centre = P->nown;
        T(MpsParticlesAppend(P, x, v, MPS_FLUID, id++));
      }
}

static void CheckOperators(PetscInt dim)
{
  const PetscReal      l0 = 0.01;
  MpsParticles         P;
  MpsNeighbours        nb = {0};
  MpsOperatorConstants k;
  PetscInt             c = -1, *count;
  PetscReal           *phi, *f, g[3], lap[3];

  Lattice(dim, dim == 2 ? 13 : 9, l0, &P, &c);
  T(MpsOperatorConstantsSetUp(&k, dim, l0, 2.1 * l0, 3.1 * l0, PETSC_FALSE));
  T(MpsNeighboursBuild(&nb, dim, &P, 3.1 * l0));
  T(PetscMalloc3(P.nown, &phi, 3 * P.nown, &f, P.nown, &count));
  PetscReal rmin;
  T(MpsNumberDensity(&k, &nb, &P, count, &rmin));
  assert_real_equal(rmin, l0, 1e-12);
  assert_real_equal(P.n[c], k.n0, 1e-12 * k.n0);
  assert_int_equal(count[c], k.count0);
  /* gradient: constant -> 0, linear -> exact */
  const PetscReal a[3] = {2.0, -3.0, dim > 2 ? 0.5 : 0};
  for (PetscInt i = 0; i < P.nown; i++) phi[i] = 7.0;
  MpsGradient(&k, &nb, &P, phi, PETSC_FALSE, c, g);
  for (int d = 0; d < 3; d++) assert_real_equal(g[d], 0.0, 1e-9);
  for (PetscInt i = 0; i < P.nown; i++) phi[i] = 1.0 + a[0] * P.x[3 * i] + a[1] * P.x[3 * i + 1] + a[2] * P.x[3 * i + 2];
  MpsGradient(&k, &nb, &P, phi, PETSC_FALSE, c, g);
  for (int d = 0; d < 3; d++) assert_real_equal(g[d], a[d], 1e-9);
  /* Laplacian: linear -> 0, quadratic x^2 (each component) -> 2 */
  for (PetscInt i = 0; i < P.nown; i++)
    for (int d = 0; d < 3; d++) f[3 * i + d] = a[d] * P.x[3 * i + d];
  MpsLaplacianVec(&k, &nb, &P, f, c, lap);
  for (int d = 0; d < 3; d++) assert_real_equal(lap[d], 0.0, 1e-8);
  for (PetscInt i = 0; i < P.nown; i++)
    for (int d = 0; d < 3; d++) f[3 * i + d] = P.x[3 * i + d] * P.x[3 * i + d];
  MpsLaplacianVec(&k, &nb, &P, f, c, lap);
  for (int d = 0; d < dim; d++) assert_real_equal(lap[d], 2.0, 1e-8);
  /* divergence of u = A x is the trace of A */
  for (PetscInt i = 0; i < P.nown; i++)
    for (int d = 0; d < 3; d++) P.v[3 * i + d] = a[d] * P.x[3 * i + d] + 0.3 * P.x[3 * i + (d + 1) % dim];
  assert_real_equal(MpsDivergence(&k, &nb, &P, c), a[0] + a[1] + a[2], 1e-9);
  /* the P_min gradient of a linear field is exact too (shifts the reference only) */
  for (PetscInt i = 0; i < P.nown; i++) phi[i] = 1.0 + a[0] * P.x[3 * i] + a[1] * P.x[3 * i + 1] + a[2] * P.x[3 * i + 2];
  MpsGradient(&k, &nb, &P, phi, PETSC_TRUE, c, g);
  /* with phi_hat = min the gradient is (d/n0) sum (phi_j - phi_min) dr w / r^2: the
   * linear part is exact; the constant offset adds (phi_i - phi_min) * (d/n0) sum dr w/r^2 = 0 */
  for (int d = 0; d < 3; d++) assert_real_equal(g[d], a[d], 1e-9);
  T(PetscFree3(phi, f, count));
  T(MpsNeighboursDestroy(&nb));
  T(MpsParticlesDestroy(&P));
}

/* Wall pressure from the fluid: the centre particle of a lattice made a wall
 * with its solid above (normal up); the fluid below carries a hydrostatic
 * field, and whatever lies above is another face's water and has a
 * different pressure. The face value is exact for the hydrostatic field. */
static void CheckWallPressure(PetscInt dim)
{
  const PetscReal      l0 = 0.01, rho = 1000, h = 1.0;
  const int            up = (int)dim - 1; /* the vertical axis: y in 2D, z in 3D */
  PetscReal            g[3] = {0, 0, 0};
  MpsParticles         P;
  MpsNeighbours        nb = {0};
  MpsOperatorConstants k;
  PetscInt             c = -1;
  PetscReal            n[3] = {0, 0, 0}, xs[3];

  Lattice(dim, dim == 2 ? 13 : 9, l0, &P, &c);
  T(MpsOperatorConstantsSetUp(&k, dim, l0, 2.1 * l0, 3.1 * l0, PETSC_FALSE));
  T(MpsNeighboursBuild(&nb, dim, &P, 3.1 * l0));
  n[up] = 1;
  g[up] = -9.81;
  P.kind[c] = MPS_WALL;
  for (PetscInt i = 0; i < P.nown; i++) {
    const PetscReal z = P.x[3 * i + up];
    P.p[i] = z <= P.x[3 * c + up] + 1e-12 ? rho * 9.81 * (h - z) : 1e6; /* above: not this face's water */
  }
  for (int d = 0; d < 3; d++) xs[d] = P.x[3 * c + d] - 0.5 * l0 * n[d];
  assert_real_equal(MpsWallPressureFromFluid(&k, &nb, &P, rho, g, n, xs, c), rho * 9.81 * (h - xs[up]), 1e-9);
  /* a wall neighbour's pressure is not used; negative pressure clamps to zero */
  for (PetscInt i = 0; i < P.nown; i++) P.p[i] = -50.0 + rho * 9.81 * (0.0 - P.x[3 * i + up]);
  assert_real_equal(MpsWallPressureFromFluid(&k, &nb, &P, rho, g, n, xs, c), 0.0, 0);
  /* no wet neighbours: zero */
  for (PetscInt i = 0; i < P.nown; i++)
    if (i != c) P.kind[i] = MPS_DUMMY;
  assert_real_equal(MpsWallPressureFromFluid(&k, &nb, &P, rho, g, n, xs, c), 0.0, 0);
  T(MpsNeighboursDestroy(&nb));
  T(MpsParticlesDestroy(&P));
}

static void test_wall_pressure(void **state)
{
  (void)state;
  CheckWallPressure(2);
  CheckWallPressure(3);
}

static void test_operators_2d(void **state)
{
  (void)state;
  CheckOperators(2);
}

static void test_operators_3d(void **state)
{
  (void)state;
  CheckOperators(3);
}

/* Pressure roughness: zero for a linear field away from the lattice's
 * edges (flagged surface, so not counted); a checkerboard of amplitude A
 * gives A (1 + s) at every counted particle, s = the w-weighted mean of
 * the neighbours' signs -(-1)^(i+j), summed here over the lattice offsets;
 * dummy neighbours carry no pressure and do not count. */
static void CheckRoughness(PetscInt dim)
{
  const PetscReal      l0 = 0.01, A = 3.0, re = 2.1 * l0;
  MpsParticles         P;
  MpsNeighbours        nb = {0};
  MpsOperatorConstants k;
  PetscInt             c = -1, cnt, nz, inner = 0;
  const PetscInt       m = dim == 2 ? 13 : 9;
  PetscReal            sum2;

  Lattice(dim, m, l0, &P, &c);
  T(MpsOperatorConstantsSetUp(&k, dim, l0, re, 3.1 * l0, PETSC_FALSE));
  T(MpsNeighboursBuild(&nb, dim, &P, 3.1 * l0));
  for (PetscInt i = 0; i < P.nown; i++) {
    PetscBool edge = PETSC_FALSE;
    for (int d = 0; d < dim; d++) {
      const PetscReal x = P.x[3 * i + d] / l0;
      if (x < 2.5 || x > m - 3.5) edge = PETSC_TRUE;
    }
    P.flag[i] = edge ? MPS_SURFACE : MPS_INNER;
    inner += !edge;
    P.p[i] = 100.0 + 2e4 * P.x[3 * i] - 5e3 * P.x[3 * i + 1] + 7e3 * P.x[3 * i + 2];
  }
  MpsPressureRoughness(&k, &nb, &P, &sum2, &cnt, &nz);
  assert_int_equal(cnt, inner);
  assert_real_equal(sum2, 0.0, 1e-16 * inner);
  assert_int_equal(nz, 0); /* the linear field is positive there */
  PetscReal sw = 0, sws = 0;
  for (PetscInt kz = dim > 2 ? -2 : 0; kz <= (dim > 2 ? 2 : 0); kz++)
    for (PetscInt j = -2; j <= 2; j++)
      for (PetscInt i = -2; i <= 2; i++) {
        const PetscReal w = MpsKernelW(l0 * PetscSqrtReal((PetscReal)(i * i + j * j + kz * kz)), re);
        if (!(w > 0) || (i == 0 && j == 0 && kz == 0)) continue;
        sw += w;
        sws += w * (((i + j + kz) % 2) ? -1 : 1);
      }
  for (PetscInt i = 0; i < P.nown; i++) {
    const PetscInt s = (PetscInt)PetscFloorReal((P.x[3 * i] + P.x[3 * i + 1] + P.x[3 * i + 2]) / l0 + 0.5);
    P.p[i] = s % 2 ? -A : A;
  }
  MpsPressureRoughness(&k, &nb, &P, &sum2, &cnt, &nz);
  assert_real_equal(PetscSqrtReal(sum2 / cnt), A * (1 - sws / sw), 1e-12);
  PetscInt neg = 0; /* the checkerboard's negative half of the counted particles */
  for (PetscInt i = 0; i < P.nown; i++) neg += P.flag[i] == MPS_INNER && P.p[i] < 0;
  assert_int_equal(nz, neg);
  /* the centre's neighbours made dummies (no pressure): the centre has none left, and is not counted */
  PetscInt gone = 1;
  for (PetscInt q = nb.off[c]; q < nb.off[c + 1]; q++) {
    P.kind[nb.idx[q]] = MPS_DUMMY;
    gone += P.flag[nb.idx[q]] == MPS_INNER;
  }
  MpsPressureRoughness(&k, &nb, &P, &sum2, &cnt, &nz);
  assert_int_equal(cnt, inner - gone);
  T(MpsNeighboursDestroy(&nb));
  T(MpsParticlesDestroy(&P));
}

static void test_roughness(void **state)
{
  (void)state;
  CheckRoughness(2);
  CheckRoughness(3);
}

static void test_collision_pair(void **state)
{
  const PetscReal xi[3] = {0, 0, 0}, xj[3] = {0.5, 0, 0}, ui[3] = {1, 0, 0}, uj[3] = {-1, 0, 0};
  PetscReal       du[3] = {0, 0, 0};
  (void)state;
  MpsCollisionPair(xi, xj, ui, uj, 0.2, 0.5, du); /* equal masses, approaching */
  assert_real_equal(du[0], -(1 + 0.2) * 0.5 * 2.0, 1e-14);
  du[0] = 0;
  MpsCollisionPair(xi, xj, uj, ui, 0.2, 0.5, du); /* separating: nothing */
  assert_real_equal(du[0], 0.0, 0);
}

/* Fluid pairs and fluid-wall pairs collide at their own distances. */
static void test_collision_distances(void **state)
{
  const PetscReal l0 = 0.01, e = 0.2, dt = 1e-3;
  const PetscReal x[3][3] = {{0, 0, 0}, {0.4 * l0, 0, 0}, {0, -0.4 * l0, 0}}, v[3][3] = {{0, -1, 0}, {-1, 0, 0}, {0, 0, 0}};
  const PetscInt  kind[3] = {MPS_FLUID, MPS_FLUID, MPS_WALL};
  PetscReal       du[9];
  (void)state;
  for (int pass = 0; pass < 2; pass++) {
    MpsParticles  P;
    MpsNeighbours nb = {0};
    T(MpsParticlesCreate(&P));
    for (int i = 0; i < 3; i++) T(MpsParticlesAppend(&P, x[i], v[i], kind[i], i));
    T(MpsNeighboursBuild(&nb, 2, &P, 2.1 * l0));
    if (pass == 0) { /* fluid 0.3 l0: the fluid pair 0.4 l0 apart is left alone; wall 0.5 l0: the wall pair collides */
      T(MpsCollision(NULL, &nb, &P, 0.3 * l0, 0.5 * l0, e, dt, du));
      assert_real_equal(P.v[0], 0, 0);
      assert_real_equal(P.v[1], -1 + (1 + e), 1e-14); /* against a wall: the whole approach velocity */
      assert_real_equal(P.v[3], -1, 0);
      assert_real_equal(P.x[1], dt * (1 + e), 1e-16);
    } else { /* the other way round */
      T(MpsCollision(NULL, &nb, &P, 0.5 * l0, 0, e, dt, du));
      assert_real_equal(P.v[0], -(1 + e) * 0.5, 1e-14); /* equal masses: half each */
      assert_real_equal(P.v[1], -1, 0);
      assert_real_equal(P.v[3], -1 + (1 + e) * 0.5, 1e-14);
    }
    assert_real_equal(P.v[6], 0, 0); /* walls do not move */
    T(MpsNeighboursDestroy(&nb));
    T(MpsParticlesDestroy(&P));
  }
}

static void test_damping_zone(void **state)
{
  MpsParticles    P;
  const MpsDamping z = {1.0, 0.0, 10.0}; /* full strength at x = 0, none from x = 1 */
  const PetscReal  v[3] = {1, -2, 0}, dt = 0.01;
  (void)state;
  T(MpsParticlesCreate(&P));
  for (int i = 0; i < 3; i++) {
    const PetscReal x[3] = {0.5 * i, 0.5, 0};
    T(MpsParticlesAppend(&P, x, v, i == 2 ? MPS_WALL : MPS_FLUID, i));
  }
  T(MpsDampingApply(&P, 1, &z, dt));
  assert_real_equal(P.v[0], 1 / (1 + dt * 10), 1e-14);          /* x = 0: s = 1 */
  assert_real_equal(P.v[3], 1 / (1 + dt * 10 * 0.25), 1e-14);   /* x = 0.5: s^2 = 1/4 */
  assert_real_equal(P.v[4], -2 / (1 + dt * 10 * 0.25), 1e-14);
  assert_real_equal(P.v[6], 1, 0);                              /* walls are not damped */
  T(MpsParticlesDestroy(&P));
}

/* The improved-MPS operators of issue 4 on the same lattices. */
static void CheckImproved(PetscInt dim)
{
  const PetscReal      l0 = 0.01;
  MpsParticles         P;
  MpsNeighbours        nb = {0};
  MpsOperatorConstants k, khl;
  PetscInt             c = -1, *count;
  PetscReal           *du;

  Lattice(dim, dim == 2 ? 13 : 9, l0, &P, &c);
  T(MpsOperatorConstantsSetUp(&k, dim, l0, 2.1 * l0, 3.1 * l0, PETSC_FALSE));
  T(MpsOperatorConstantsSetUp(&khl, dim, l0, 2.1 * l0, 3.1 * l0, PETSC_TRUE));
  T(MpsNeighboursBuild(&nb, dim, &P, 3.1 * l0));
  T(PetscMalloc2(3 * P.nown, &du, P.nown, &count));
  T(MpsNumberDensity(&k, &nb, &P, count, NULL));
  /* PPE Laplacian coefficients, standard and hl: -sum_j a_ij (f_j - f_i) of x^2 is -2, of x is 0 */
  for (int hl = 0; hl < 2; hl++) {
    const MpsOperatorConstants *kk = hl ? &khl : &k;
    PetscReal                   sq = 0, lin = 0;
    for (PetscInt q = nb.off[c]; q < nb.off[c + 1]; q++) {
      const PetscInt  j = nb.idx[q];
      const PetscReal a = MpsLaplacianCoefficient(kk, PetscSqrtReal(MpsDist2(&P.x[3 * c], &P.x[3 * j])));
      assert_true(a >= 0);
      sq += a * (P.x[3 * j] * P.x[3 * j] - P.x[3 * c] * P.x[3 * c]);
      lin += a * (P.x[3 * j + 1] - P.x[3 * c + 1]);
    }
    assert_real_equal(sq, 2.0, 1e-9);
    assert_real_equal(lin, 0.0, 1e-6);
  }
  /* the hl kernel is re/r^3 */
  assert_real_equal(MpsLaplacianCoefficient(&khl, l0) / MpsLaplacianCoefficient(&khl, 2 * l0), 8.0, 1e-12);
  assert_real_equal(MpsLaplacianCoefficient(&khl, 3.2 * l0), 0.0, 0);
  /* symmetric gradient: exact for linear P on a full stencil */
  const PetscReal a[3] = {2.0, -3.0, dim > 2 ? 0.5 : 0}, rho = 1000, dt = 1e-3;
  for (PetscInt i = 0; i < P.nown; i++) P.p[i] = 100.0 + a[0] * P.x[3 * i] + a[1] * P.x[3 * i + 1] + a[2] * P.x[3 * i + 2];
  PetscReal *x0;
  T(PetscMalloc1(3 * P.nown, &x0));
  T(PetscArraycpy(x0, P.x, 3 * P.nown));
  T(MpsPressureCorrection(&k, &nb, &P, MPS_GRADIENT_SYMMETRIC, rho, dt, du));
  for (int d = 0; d < 3; d++) assert_real_equal(du[3 * c + d], -dt / rho * a[d], 1e-12);
  /* ... and its pair forces cancel: the total momentum change of the cluster is zero, for any P */
  T(PetscArraycpy(P.x, x0, 3 * P.nown));
  for (PetscInt i = 0; i < P.nown; i++) P.p[i] = 50.0 + 30.0 * PetscSinReal(7.0 * i);
  T(MpsPressureCorrection(&k, &nb, &P, MPS_GRADIENT_SYMMETRIC, rho, dt, du));
  for (int d = 0; d < 3; d++) {
    PetscReal sum = 0, mag = 0;
    for (PetscInt i = 0; i < P.nown; i++) {
      sum += du[3 * i + d];
      mag += PetscAbsReal(du[3 * i + d]);
    }
    assert_true(PetscAbsReal(sum) <= 1e-12 * mag);
  }
  /* the standard one does not conserve momentum at the cluster's edges */
  T(PetscArraycpy(P.x, x0, 3 * P.nown));
  T(MpsPressureCorrection(&k, &nb, &P, MPS_GRADIENT_STANDARD, rho, dt, du));
  {
    PetscReal sum = 0, mag = 0;
    for (PetscInt i = 0; i < P.nown; i++) {
      sum += du[3 * i];
      mag += PetscAbsReal(du[3 * i]);
    }
    assert_true(PetscAbsReal(sum) > 1e-6 * mag);
  }
  T(PetscArraycpy(P.x, x0, 3 * P.nown));
  /* Dn/Dt against the change of n under a small uniform compression u = -e x */
  const PetscReal e = 0.7, h = 1e-7;
  for (PetscInt i = 0; i < P.nown; i++)
    for (int d = 0; d < 3; d++) P.v[3 * i + d] = -e * (P.x[3 * i + d] - P.x[3 * c + d]);
  const PetscReal rate = MpsNumberDensityRate(&k, &nb, &P, c), n_before = P.n[c];
  for (PetscInt i = 0; i < P.nown; i++)
    for (int d = 0; d < 3; d++) P.x[3 * i + d] += h * P.v[3 * i + d];
  T(MpsNumberDensity(&k, &nb, &P, count, NULL));
  assert_true(rate > 0); /* compression raises n */
  assert_real_equal(rate, (P.n[c] - n_before) / h, 1e-5 * rate);
  T(PetscArraycpy(P.x, x0, 3 * P.nown));
  /* shifting: nothing on the perfect lattice; a displaced particle goes back towards its site */
  for (PetscInt i = 0; i < P.nown; i++) P.flag[i] = MPS_INNER;
  T(MpsShift(&k, &nb, &P, 0.05, 0.1 * l0, du));
  for (int d = 0; d < 3; d++) assert_real_equal(P.x[3 * c + d], x0[3 * c + d], 1e-15);
  P.x[3 * c] += 0.2 * l0;
  T(MpsShift(&k, &nb, &P, 0.05, 0.1 * l0, du));
  assert_true(du[3 * c] < 0 && du[3 * c] > -0.2 * l0);
  /* ... but not next to the free surface */
  P.x[3 * c] = x0[3 * c] + 0.2 * l0;
  P.flag[c + 1] = MPS_SURFACE;
  T(MpsShift(&k, &nb, &P, 0.05, 0.1 * l0, du));
  assert_real_equal(du[3 * c], 0.0, 0);
  T(PetscFree(x0));
  T(PetscFree2(du, count));
  T(MpsNeighboursDestroy(&nb));
  T(MpsParticlesDestroy(&P));
}

/* The corrected gradient: the standard one on a full lattice; exact for a
 * linear field at a corner (the neighbourhood's minimum is the particle's
 * own value), jittered or not, where the standard one is far off; the
 * standard one where the moment matrix is singular (a line). And the
 * hydrostatic surface pressure on the faces of a block of water. */
static void CheckCorrected(PetscInt dim)
{
  const PetscReal      l0 = 0.01, a[3] = {3.0, 2.5, dim > 2 ? 2.0 : 0}, g[3] = {0, dim == 2 ? -9.81 : 0, dim == 3 ? -9.81 : 0};
  const PetscInt       m = dim == 2 ? 13 : 9, up = dim - 1;
  MpsParticles         P;
  MpsNeighbours        nb = {0};
  MpsOperatorConstants k;
  PetscInt             c = -1, *count;
  PetscReal            gs[3], gc[3];
  PetscRandom          rnd;

  T(MpsOperatorConstantsSetUp(&k, dim, l0, 2.1 * l0, 3.1 * l0, PETSC_FALSE));
  T(PetscRandomCreate(PETSC_COMM_SELF, &rnd));
  T(PetscRandomSetInterval(rnd, -0.1 * l0, 0.1 * l0)); /* small enough that the corner keeps the smallest value */
  for (int jitter = 0; jitter < 2; jitter++) {
    Lattice(dim, m, l0, &P, &c);
    for (PetscInt i = 0; i < P.nown && jitter; i++)
      for (PetscInt d = 0; d < dim; d++) {
        PetscReal r;
        T(PetscRandomGetValueReal(rnd, &r));
        P.x[3 * i + d] += r;
      }
    T(MpsNeighboursBuild(&nb, dim, &P, 3.1 * l0));
    T(PetscMalloc1(P.nown, &count));
    T(MpsNumberDensity(&k, &nb, &P, count, NULL));
    for (PetscInt i = 0; i < P.nown; i++) P.p[i] = 100.0 + a[0] * P.x[3 * i] + a[1] * P.x[3 * i + 1] + a[2] * P.x[3 * i + 2];
    if (!jitter) { /* full lattice: the two agree for any field */
      for (PetscInt i = 0; i < P.nown; i++) P.p[i] += 40.0 * PetscSinReal(5.0 * i);
      MpsGradient(&k, &nb, &P, P.p, PETSC_TRUE, c, gs);
      MpsGradientCorrected(&k, &nb, &P, P.p, c, gc);
      for (int d = 0; d < 3; d++) assert_real_equal(gc[d], gs[d], 1e-9 * (1 + PetscAbsReal(gs[d])));
      for (PetscInt i = 0; i < P.nown; i++) P.p[i] -= 40.0 * PetscSinReal(5.0 * i);
    }
    /* particle 0, the corner with the smallest x, y, z: a quarter (eighth) of a neighbourhood */
    MpsGradient(&k, &nb, &P, P.p, PETSC_TRUE, 0, gs);
    MpsGradientCorrected(&k, &nb, &P, P.p, 0, gc);
    for (int d = 0; d < 3; d++) assert_real_equal(gc[d], a[d], 1e-9);
    assert_true(PetscAbsReal(gs[0] - a[0]) > 0.2 * a[0]);
    if (!jitter) { /* hydrostatic surface pressure: rho g l0/2 on top, 0 at the bottom and on the sides */
      const PetscReal top[3] = {(m / 2) * l0, dim == 2 ? (m - 1) * l0 : (m / 2) * l0, dim == 3 ? (m - 1) * l0 : 0};
      PetscInt        itop = -1, ibot = -1, iside = -1;
      for (PetscInt i = 0; i < P.nown; i++) {
        PetscBool mid = PETSC_TRUE;
        for (PetscInt d = 0; d < up; d++) mid = (PetscBool)(mid && PetscAbsReal(P.x[3 * i + d] - top[d]) < 1e-9);
        if (mid && PetscAbsReal(P.x[3 * i + up] - top[up]) < 1e-9) itop = i;
        if (mid && PetscAbsReal(P.x[3 * i + up]) < 1e-9) ibot = i;
        if (PetscAbsReal(P.x[3 * i]) < 1e-9 && PetscAbsReal(P.x[3 * i + up] - top[up] / 2) < 0.6 * l0 && (dim == 2 || PetscAbsReal(P.x[3 * i + 1] - top[1]) < 1e-9)) iside = i;
      }
      assert_true(itop >= 0 && ibot >= 0 && iside >= 0);
      assert_real_equal(MpsSurfacePressureHydrostatic(&k, &nb, &P, 1000, g, itop), 0.5 * 1000 * 9.81 * l0, 1e-9);
      assert_real_equal(MpsSurfacePressureHydrostatic(&k, &nb, &P, 1000, g, ibot), 0, 0);
      assert_real_equal(MpsSurfacePressureHydrostatic(&k, &nb, &P, 1000, g, iside), 0, 1e-9);
    }
    T(PetscFree(count));
    T(MpsNeighboursDestroy(&nb));
    T(MpsParticlesDestroy(&P));
  }
  /* a line of particles: C is singular across it, the standard gradient stands in */
  {
    const PetscReal v[3] = {0, 0, 0};
    T(MpsParticlesCreate(&P));
    for (PetscInt i = 0; i < 7; i++) {
      const PetscReal x[3] = {i * l0, 0, 0};
      T(MpsParticlesAppend(&P, x, v, MPS_FLUID, i));
      P.p[i] = 10.0 * i * i;
    }
    T(MpsNeighboursBuild(&nb, dim, &P, 3.1 * l0));
    MpsGradient(&k, &nb, &P, P.p, PETSC_TRUE, 3, gs);
    MpsGradientCorrected(&k, &nb, &P, P.p, 3, gc);
    for (int d = 0; d < 3; d++) assert_real_equal(gc[d], gs[d], 1e-12 * (1 + PetscAbsReal(gs[d])));
    T(MpsNeighboursDestroy(&nb));
    T(MpsParticlesDestroy(&P));
  }
  T(PetscRandomDestroy(&rnd));
}

static void test_corrected_2d(void **state)
{
  (void)state;
  CheckCorrected(2);
}

static void test_corrected_3d(void **state)
{
  (void)state;
  CheckCorrected(3);
}

static void test_improved_2d(void **state)
{
  (void)state;
  CheckImproved(2);
}

static void test_improved_3d(void **state)
{
  (void)state;
  CheckImproved(3);
}

int main(int argc, char **argv)
{
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(test_kernel), cmocka_unit_test(test_lattice_constants), cmocka_unit_test(test_operators_2d), cmocka_unit_test(test_operators_3d), cmocka_unit_test(test_collision_pair), cmocka_unit_test(test_collision_distances), cmocka_unit_test(test_damping_zone), cmocka_unit_test(test_improved_2d), cmocka_unit_test(test_improved_3d), cmocka_unit_test(test_wall_pressure), cmocka_unit_test(test_corrected_2d), cmocka_unit_test(test_corrected_3d), cmocka_unit_test(test_roughness),
  };
  int failed;
  if (PetscInitialize(&argc, &argv, NULL, NULL)) return 1;
  failed = cmocka_run_group_tests(tests, NULL, NULL);
  if (PetscFinalize()) return 1;
  return failed ? 1 : 0;
}
