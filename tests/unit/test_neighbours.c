/* Cell-list neighbour search against brute force; lattice generation. */
#include "mps_test.h"
#include "mps_grid.h"
#include "mps_geometry.h"

static void CheckAgainstBruteForce(PetscInt dim)
{
  MpsParticles  P;
  MpsNeighbours nb = {0};
  PetscRandom   r;
  const PetscReal radius = 0.031;
  const PetscInt  nown = 400, ngh = 150;

  T(MpsParticlesCreate(&P));
  T(PetscRandomCreate(PETSC_COMM_SELF, &r));
  T(PetscRandomSetSeed(r, 1234 + dim));
  T(PetscRandomSeed(r));
  T(MpsParticlesReserve(&P, nown + ngh));
  for (PetscInt i = 0; i < nown + ngh; i++) {
    PetscReal x[3] = {0, 0, 0}, v[3] = {0, 0, 0};
    for (PetscInt d = 0; d < dim; d++) T(PetscRandomGetValueReal(r, &x[d]));
    for (PetscInt d = 0; d < dim; d++) x[d] *= dim == 2 ? 0.2 : 0.1;
    T(MpsParticlesAppend(&P, x, v, MPS_FLUID, i));
  }
  P.nown   = nown; /* the last ones play ghosts: searched, never searched from */
  P.nghost = ngh;
  T(MpsNeighboursBuild(&nb, dim, &P, radius));
  assert_int_equal(nb.nrow, nown);
  for (PetscInt i = 0; i < nown; i++) {
    PetscInt brute = 0;
    for (PetscInt j = 0; j < nown + ngh; j++) {
      if (j == i || MpsDist2(&P.x[3 * i], &P.x[3 * j]) >= radius * radius) continue;
      brute++;
      PetscBool found = PETSC_FALSE;
      for (PetscInt q = nb.off[i]; q < nb.off[i + 1]; q++) found = (PetscBool)(found || nb.idx[q] == j);
      assert_true(found);
    }
    assert_int_equal(nb.off[i + 1] - nb.off[i], brute);
  }
  P.nghost = 0;
  T(MpsNeighboursDestroy(&nb));
  T(MpsParticlesDestroy(&P));
  T(PetscRandomDestroy(&r));
}

static void test_neighbours_2d(void **state)
{
  (void)state;
  CheckAgainstBruteForce(2);
}

static void test_neighbours_3d(void **state)
{
  (void)state;
  CheckAgainstBruteForce(3);
}

typedef struct {
  PetscInt count[3];
  PetscInt64 last;
} Count;

static PetscErrorCode Counter(void *ctx, const PetscReal x[3], PetscInt kind, PetscInt64 id, PetscInt group, const PetscReal r0[3], const PetscReal nrm[3])
{
  Count *c = (Count *)ctx;
  (void)x;
  (void)group;
  (void)r0;
  (void)nrm;
  c->count[kind]++;
  if (id != c->last + 1) return PETSC_ERR_PLIB; /* ids are consecutive */
  c->last = id;
  return 0;
}

/* Tank interior 0.1 x 0.2 (open top), fluid 0.1 x 0.1, l0 = 0.01, 1 wall + 3 dummy layers. */
static void TinyScene(MpsScene *s, MpsSolid *w, MpsBlock *f)
{
  PetscMemzero(s, sizeof(*s));
  PetscMemzero(w, sizeof(*w));
  strcpy(s->file, "test");
  s->dim = 2;
  s->l0  = 0.01;
  w->type = MPS_SOLID_TANK;
  w->max[0] = 0.1;
  w->max[1] = 0.2;
  w->wall_layers  = 1;
  w->dummy_layers = 3;
  w->open_top     = PETSC_TRUE;
  w->motion       = -1;
  f->min[0] = f->min[1] = 0;
  f->max[0] = 0.1;
  f->max[1] = 0.1;
  s->nsolid = 1;
  s->solid  = w;
  s->nfluid = 1;
  s->fluid  = f;
}

static void test_generation(void **state)
{
  MpsScene s;
  MpsSolid w[2];
  MpsBlock f;
  Count    c = {{0, 0, 0}, -1};
  (void)state;
  TinyScene(&s, &w[0], &f);
  T(MpsGeometryGenerate(&s, Counter, &c));
  assert_int_equal(c.count[MPS_FLUID], 100);
  /* wall layer: two columns of 21 (y = -0.005 .. 0.195) and a bottom row of 10 */
  assert_int_equal(c.count[MPS_WALL], 52);
  /* the shell is the 18 x 24 lattice box (x -0.035..0.135, y -0.035..0.195) less the 10 x 20 interior */
  assert_int_equal(c.count[MPS_DUMMY], 18 * 24 - 10 * 20 - 52);
}

static void test_overlap_is_an_error(void **state)
{
  MpsScene s;
  MpsSolid w[2];
  MpsBlock f;
  Count    c = {{0, 0, 0}, -1};
  (void)state;
  TinyScene(&s, &w[0], &f);
  PetscMemzero(&w[1], sizeof(w[1]));
  w[1].type = MPS_SOLID_BOX; /* an obstacle inside the water */
  w[1].min[0] = 0.04;
  w[1].min[1] = 0.0;
  w[1].max[0] = 0.06;
  w[1].max[1] = 0.03;
  w[1].wall_layers = 1;
  s.nsolid         = 2;
  T(PetscPushErrorHandler(PetscReturnErrorHandler, NULL));
  assert_int_equal((int)MpsGeometryGenerate(&s, Counter, &c), PETSC_ERR_USER);
  T(PetscPopErrorHandler());
  /* and fluid beyond the tank */
  s.nsolid  = 1;
  f.max[0]  = 0.2;
  c.last    = -1;
  T(PetscPushErrorHandler(PetscReturnErrorHandler, NULL));
  assert_int_equal((int)MpsGeometryGenerate(&s, Counter, &c), PETSC_ERR_USER);
  T(PetscPopErrorHandler());
}

/* A moving wall's whole stroke lies inside the bounds (and so the grid). */
static void test_bounds_hold_stroke(void **state)
{
  MpsScene  s;
  MpsSolid  w[2];
  MpsBlock  f;
  PetscReal lo[3], hi[3];
  (void)state;
  TinyScene(&s, &w[0], &f);
  w[0].motion = -1;
  PetscMemzero(&w[1], sizeof(w[1]));
  w[1].type      = MPS_SOLID_BOX; /* a paddle at the right end, swaying 5 cm */
  w[1].min[0]    = 0.1;
  w[1].max[0]    = 0.12;
  w[1].max[1]    = 0.2;
  w[1].motion    = 0;
  w[1].amplitude = 0.05;
  s.nsolid       = 2;
  T(MpsGeometryBounds(&s, lo, hi));
  assert_float_equal(hi[0], 0.17, 1e-12);
  w[1].motion = -1;
  T(MpsGeometryBounds(&s, lo, hi));
  assert_float_equal(hi[0], 0.14, 1e-12); /* the tank's right wall, 4 layers of 0.01 */
}

int main(int argc, char **argv)
{
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(test_neighbours_2d), cmocka_unit_test(test_neighbours_3d), cmocka_unit_test(test_generation), cmocka_unit_test(test_overlap_is_an_error), cmocka_unit_test(test_bounds_hold_stroke),
  };
  int failed;
  if (PetscInitialize(&argc, &argv, NULL, NULL)) return 1;
  failed = cmocka_run_group_tests(tests, NULL, NULL);
  if (PetscFinalize()) return 1;
  return failed ? 1 : 0;
}
