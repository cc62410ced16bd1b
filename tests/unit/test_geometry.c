/* Body surfaces from the particle generator: the area vectors n dS of a
 * body's surface particles against the faces they stand for, and the force
 * and moment of an exact hydrostatic pressure on a heeled box against the
 * wall-sided formulas (the integral the coupling of seed eq. 10 makes). */
#include "mps_test.h"
#include "mps_scene.h"
#include "mps_geometry.h"
#include "mps_particles.h"

#define NMAX 20000
typedef struct {
  PetscInt  n;
  PetscReal x[NMAX][3], nrm[NMAX][3];
} Surface;

static PetscErrorCode Keep(void *ctx, const PetscReal x[3], PetscInt kind, PetscInt64 id, PetscInt group, const PetscReal r0[3], const PetscReal nrm[3])
{
  Surface *S = (Surface *)ctx;
  (void)id;
  (void)r0;
  if (group != 0 || kind != MPS_WALL || (nrm[0] == 0 && nrm[1] == 0 && nrm[2] == 0)) return PETSC_SUCCESS;
  PetscCheck(S->n < NMAX, PETSC_COMM_SELF, PETSC_ERR_ARG_SIZ, "too many surface particles");
  for (int d = 0; d < 3; d++) S->x[S->n][d] = x[d], S->nrm[S->n][d] = nrm[d];
  S->n++;
  return PETSC_SUCCESS;
}

static void Load(const char *file, const char *spacing, MpsScene *sc, Surface *S)
{
  T(PetscOptionsClear(NULL));
  if (spacing) T(PetscOptionsSetValue(NULL, "-spacing", spacing));
  T(MpsSceneLoad(file));
  T(MpsSceneFromOptions(file, sc));
  S->n = 0;
  T(MpsGeometryGenerate(sc, Keep, S));
}

/* Sum of n dS and of |n_d| dS over the surface particles of FILE's body
 * (body frame), at the file's spacing or SPACING. */
static void AreaVectors(const char *file, const char *spacing, PetscReal dS, PetscReal sum[3], PetscReal abs[3])
{
  MpsScene sc;
  Surface *S;
  T(PetscNew(&S));
  Load(file, spacing, &sc, S);
  for (int d = 0; d < 3; d++) sum[d] = abs[d] = 0;
  for (PetscInt i = 0; i < S->n; i++)
    for (int d = 0; d < 3; d++) sum[d] += S->nrm[i][d] * dS, abs[d] += PetscAbsReal(S->nrm[i][d]) * dS;
  T(MpsSceneDestroy(&sc));
  T(PetscFree(S));
}

/* A closed box: every face covered once, corners and edges included. */
static void test_box_3d_area(void **state)
{
  PetscReal sum[3], abs[3];
  (void)state;
  AreaVectors(MPS_TEST_DATA "/surface_box_3d.yaml", NULL, 0.02 * 0.02, sum, abs);
  for (int d = 0; d < 3; d++) assert_real_equal(sum[d], 0, 1e-12);
  assert_real_equal(abs[0], 2 * 0.16 * 0.12, 1e-12); /* faces normal to x: y-by-z */
  assert_real_equal(abs[1], 2 * 0.2 * 0.12, 1e-12);
  assert_real_equal(abs[2], 2 * 0.2 * 0.16, 1e-12);
}

/* The damaged hull: reflex corners carry no area, the thin walls their own
 * side only; every edge covered once. */
static void test_hull_polygon_area(void **state)
{
  PetscReal sum[3], abs[3];
  (void)state;
  AreaVectors(MPS_TEST_DATA "/surface_hull.yaml", NULL, 0.0025, sum, abs);
  assert_real_equal(sum[0], 0, 1e-12);
  assert_real_equal(sum[1], 0, 1e-12);
  assert_real_equal(abs[0], 0.06 + 0.03 + 0.01 + 0.02 + 0.10, 1e-12); /* the vertical edges */
  assert_real_equal(abs[1], 0.15 + 0.14 + 0.13 + 0.01 + 0.15, 1e-12); /* the horizontal ones */
}

/* The round-bilge hull: its arcs' chords (1.6 spacings at l0 = 5 mm) meet at
 * obtuse corners; every piece of the outline is carried once, so the area
 * vectors close and project onto 2 D and 2 B exactly (the rule by distance
 * alone left +0.0166 m of upward area at 5 mm, 11 % of B). */
static void test_round_hull_area(void **state)
{
  const char     *sp[] = {"0.005", "0.0025"};
  const PetscReal l0[] = {0.005, 0.0025};
  (void)state;
  for (int k = 0; k < 2; k++) {
    PetscReal sum[3], abs[3];
    AreaVectors(MPS_TEST_DATA "/surface_round_hull.yaml", sp[k], l0[k], sum, abs);
    T(PetscPrintf(PETSC_COMM_WORLD, "round hull, l0 = %s: sum n dS (%+.1e, %+.1e) m, |n_x| dS %.9f m (0.2), |n_z| dS %.9f m (0.3)\n", sp[k], sum[0], sum[1], abs[0], abs[1]));
    assert_real_equal(sum[0], 0, 1e-9);
    assert_real_equal(sum[1], 0, 1e-9);
    assert_real_equal(abs[0], 2 * 0.1, 1e-9); /* the sides and the bilges' vertical extent */
    assert_real_equal(abs[1], 2 * 0.15, 1e-9);
  }
}

/* The box B x D heeled by theta about its centroid G on the still level:
 * the exact hydrostatic pressure at each particle's surface point gives
 * the buoyancy m g (half the box is under water) and the wall-sided
 * restoring moment -m g sin(theta) (GM + BM tan^2(theta) / 2) about G. */
static void HeeledBox(const char *spacing, PetscReal l0, PetscReal *ferr, PetscReal *merr)
{
  const PetscReal B = 0.2, D = 0.1, rho = 1000, g = 9.81, level = 0.2, G[2] = {0.4, 0.2};
  MpsScene        sc;
  Surface        *S;
  PetscReal       F[2] = {0, 0}, M = 0;
  T(PetscNew(&S));
  Load(MPS_TEST_DATA "/surface_box.yaml", spacing, &sc, S);
  const PetscReal th = sc.body[0].heel, c = PetscCosReal(th), s = PetscSinReal(th);
  for (PetscInt i = 0; i < S->n; i++) {
    const PetscReal *nb = S->nrm[i], n[2] = {c * nb[0] - s * nb[1], s * nb[0] + c * nb[1]};
    const PetscReal  zs = S->x[i][1] - 0.5 * l0 * n[1], p = PetscMax(0, rho * g * (level - zs)); /* as the solver samples it */
    const PetscReal  f[2] = {p * l0 * n[0], p * l0 * n[1]};
    F[0] += f[0];
    F[1] += f[1];
    M += (S->x[i][0] - G[0]) * f[1] - (S->x[i][1] - G[1]) * f[0];
  }
  const PetscReal m = 500 * B * D, d = 0.5 * D, BM = B * B / (12 * d), GM = d / 2 + BM - D / 2;
  const PetscReal Mref = -m * g * s * (GM + 0.5 * BM * (s / c) * (s / c));
  *ferr = F[1] / (m * g) - 1;
  *merr = M / Mref - 1;
  assert_real_equal(F[0], 0, 1e-9 * m * g);
  T(MpsSceneDestroy(&sc));
  T(PetscFree(S));
}

static void test_heeled_box_moment(void **state)
{
  PetscReal f1, m1, f2, m2;
  (void)state;
  HeeledBox("0.01", 0.01, &f1, &m1);
  HeeledBox("0.005", 0.005, &f2, &m2);
  T(PetscPrintf(PETSC_COMM_WORLD, "heeled box: buoyancy %+.3f %% / %+.3f %%, moment %+.2f %% / %+.2f %% at l0 = B/20 / B/40\n", 100 * f1, 100 * f2, 100 * m1, 100 * m2));
  assert_true(PetscAbsReal(f1) < 0.005 && PetscAbsReal(f2) < 0.0025);
  /* one face's pressure lost at each keel corner puts the moment +22 / +12 % high */
  assert_true(PetscAbsReal(m1) < 0.04 && PetscAbsReal(m2) < 0.02);
  assert_true(PetscAbsReal(m2) < PetscAbsReal(m1)); /* converging */
}

static const struct CMUnitTest tests[] = {cmocka_unit_test(test_box_3d_area), cmocka_unit_test(test_hull_polygon_area), cmocka_unit_test(test_round_hull_area), cmocka_unit_test(test_heeled_box_moment)};
MPS_TEST_MAIN(tests)
