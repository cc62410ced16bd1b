/* Cell-list neighbour search against brute force, and again after its
 * lists were released; lattice generation. */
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
  { /* released (as for a GAMG set-up) and built again: the same lists, entry for entry */
    PetscInt *off, *idx, nnz = nb.off[nown];
    T(PetscMalloc2(nown + 1, &off, nnz, &idx));
    T(PetscArraycpy(off, nb.off, nown + 1));
    T(PetscArraycpy(idx, nb.idx, nnz));
    T(MpsNeighboursRelease(&nb));
    assert_null(nb.idx);
    assert_int_equal(nb.nrow, 0);
    T(MpsNeighboursBuild(&nb, dim, &P, radius));
    assert_int_equal(nb.nrow, nown);
    assert_memory_equal(nb.off, off, (nown + 1) * sizeof(PetscInt));
    assert_memory_equal(nb.idx, idx, nnz * sizeof(PetscInt));
    T(PetscFree2(off, idx));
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

/* A shell box's surface normals point into its material: one spacing
 * against the normal from any surface particle is water or the hollow,
 * never the shell (inner faces included, in 2D and 3D). */
typedef struct {
  const MpsBodySpec *b;
  PetscInt           dim, nsurf, ninner, nnone, bad;
  PetscReal          l0;
} NormalCheck;

static PetscReal BoxDepth(const MpsBodySpec *b, PetscInt dim, const PetscReal x[3])
{
  PetscReal d = PETSC_MAX_REAL;
  for (PetscInt k = 0; k < dim; k++) d = PetscMin(d, PetscMin(x[k] - b->min[k], b->max[k] - x[k]));
  return d;
}

static PetscErrorCode NormalVisitor(void *ctx, const PetscReal x[3], PetscInt kind, PetscInt64 id, PetscInt group, const PetscReal r0[3], const PetscReal nrm[3])
{
  NormalCheck *c = (NormalCheck *)ctx;
  PetscReal    y[3];
  (void)id;
  (void)r0;
  if (group != 0 || kind != MPS_WALL) return 0;
  if (nrm[0] == 0 && nrm[1] == 0 && nrm[2] == 0) { /* no face: the inner corners and edges */
    c->nnone++;
    return 0;
  }
  c->nsurf++;
  if (BoxDepth(c->b, c->dim, x) > c->l0) c->ninner++;
  for (int d = 0; d < 3; d++) y[d] = x[d] - c->l0 * nrm[d];
  const PetscReal dy = BoxDepth(c->b, c->dim, y);
  if (dy > 0 && dy < c->b->shell * c->l0) c->bad++; /* still in the shell's material */
  return 0;
}

static void test_shell_normals(void **state)
{
  (void)state;
  for (PetscInt dim = 2; dim <= 3; dim++) {
    MpsScene    s;
    MpsSolid    w;
    MpsBlock    f;
    MpsBodySpec b;
    TinyScene(&s, &w, &f);
    s.dim  = dim;
    s.nfluid = 0;
    w.max[0] = w.max[1] = w.max[2] = 0.2;
    PetscMemzero(&b, sizeof(b));
    b.dim   = dim;
    b.type  = MPS_SOLID_BOX;
    b.shell = 2;
    b.wall_layers = 1;
    b.mass  = -500;
    b.cog[0] = PETSC_MAX_REAL;
    for (int d = 0; d < 3; d++) b.min[d] = d < dim ? 0.05 : 0, b.max[d] = d < dim ? 0.13 : 0;
    s.nbody = 1;
    s.body  = &b;
    NormalCheck c = {&b, dim, 0, 0, 0, 0, s.l0};
    T(MpsGeometryGenerate(&s, NormalVisitor, &c));
    /* 8 x 8 (x 8) particles: the inner ring (shell) is 6 x 6 (x 6); its
     * 4 corners in 2D, 12 edges of 4 and 8 corners in 3D have no face */
    assert_int_equal(c.nnone, dim == 2 ? 4 : 12 * 4 + 8);
    assert_int_equal(c.ninner, dim == 2 ? 20 - 4 : 6 * 6 * 6 - 4 * 4 * 4 - 56);
    assert_int_equal(c.nsurf, dim == 2 ? 28 + 16 : 8 * 8 * 8 - 6 * 6 * 6 + 6 * 6 * 6 - 4 * 4 * 4 - 56);
    assert_int_equal(c.bad, 0);
  }
}

/* A 3D polygon body is its section (y, z) extruded along x: a square
 * section gives the box's particles, the box's bottom area on the hull's
 * bottom, a closed surface (the normals sum to zero) and the box's mass,
 * centroid and inertia. */
typedef struct {
  PetscInt  count[3], bottom, up; /* up: the vertical axis */
  PetscReal nsum[3];
} BodyCount;

static PetscErrorCode BodyCounter(void *ctx, const PetscReal x[3], PetscInt kind, PetscInt64 id, PetscInt group, const PetscReal r0[3], const PetscReal nrm[3])
{
  BodyCount *c = (BodyCount *)ctx;
  (void)x;
  (void)id;
  (void)r0;
  if (group != 0) return 0;
  c->count[kind]++;
  for (int d = 0; d < 3; d++) c->nsum[d] += nrm[d];
  c->bottom += nrm[c->up] > 0.999;
  return 0;
}

static void test_prism_body(void **state)
{
  const PetscReal sq[8] = {0.05, 0.05, 0.13, 0.05, 0.13, 0.13, 0.05, 0.13};
  MpsBodySpec     b[2];
  BodyCount       c[2];
  PetscReal       m[2], J[2], cog[2][3], Ip[2][3], off[2];
  (void)state;
  for (int k = 0; k < 2; k++) {
    MpsScene s;
    MpsSolid w;
    MpsBlock f;
    TinyScene(&s, &w, &f);
    s.dim    = 3;
    s.nfluid = 0;
    w.max[0] = w.max[1] = w.max[2] = 0.2;
    PetscMemzero(&b[k], sizeof(b[k]));
    PetscMemzero(&c[k], sizeof(c[k]));
    c[k].up          = 2;
    b[k].dim         = 3;
    b[k].wall_layers = 1;
    b[k].dummy_layers = 2;
    b[k].mass        = -500;
    b[k].cog[0]      = PETSC_MAX_REAL;
    for (int d = 0; d < 3; d++) b[k].min[d] = 0.05, b[k].max[d] = 0.13;
    b[k].type = k ? MPS_SOLID_POLYGON : MPS_SOLID_BOX;
    if (k) b[k].vert = (PetscReal *)sq, b[k].nvert = 4;
    s.nbody = 1;
    s.body  = &b[k];
    T(MpsGeometryGenerate(&s, BodyCounter, &c[k]));
    MpsBodyProperties(&b[k], &m[k], &J[k], cog[k]);
    MpsBodyInertia3(&b[k], m[k], cog[k], Ip[k], &off[k]);
  }
  assert_int_equal(c[1].count[MPS_WALL], c[0].count[MPS_WALL]);
  assert_int_equal(c[1].count[MPS_DUMMY], c[0].count[MPS_DUMMY]);
  assert_int_equal(c[1].bottom, 64);
  assert_int_equal(c[0].bottom, 64);
  for (int d = 0; d < 3; d++) {
    assert_real_equal(c[1].nsum[d], 0, 1e-9);
    assert_real_equal(cog[1][d], cog[0][d], 1e-12);
    assert_real_equal(Ip[1][d], Ip[0][d], 1e-9 * Ip[0][d]);
  }
  assert_real_equal(m[1], m[0], 1e-9 * m[0]);
  assert_real_equal(m[0], 500 * 0.08 * 0.08 * 0.08, 1e-9);
  assert_real_equal(off[1], 0, 1e-12);
  { /* 2D: a square polygon is the box too, its corners on the bottom and the deck */
    MpsScene s;
    MpsSolid w;
    MpsBlock f;
    for (int k = 0; k < 2; k++) {
      TinyScene(&s, &w, &f);
      s.nfluid = 0;
      w.max[0] = 0.2;
      b[k].dim = 2;
      PetscMemzero(&c[k], sizeof(c[k]));
      c[k].up = 1;
      s.nbody = 1;
      s.body  = &b[k];
      T(MpsGeometryGenerate(&s, BodyCounter, &c[k]));
    }
    assert_int_equal(c[1].count[MPS_WALL], c[0].count[MPS_WALL]);
    assert_int_equal(c[1].bottom, 8);
    assert_int_equal(c[0].bottom, 8);
    for (int d = 0; d < 3; d++) assert_real_equal(c[1].nsum[d], 0, 1e-9);
  }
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
  assert_real_equal(hi[0], 0.17, 1e-12);
  w[1].motion = -1;
  T(MpsGeometryBounds(&s, lo, hi));
  assert_real_equal(hi[0], 0.14, 1e-12); /* the tank's right wall, 4 layers of 0.01 */
  { /* a time series' largest excursion, whatever the amplitude key says */
    PetscReal t[3] = {0, 1, 2}, q[3] = {0, -0.02, 0.07};
    w[1].motion    = 0;
    w[1].amplitude = 0;
    w[1].nseries   = 3;
    w[1].series_t  = t;
    w[1].series_q  = q;
    T(MpsGeometryBounds(&s, lo, hi));
    assert_real_equal(hi[0], 0.19, 1e-12);
  }
}

int main(int argc, char **argv)
{
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(test_neighbours_2d), cmocka_unit_test(test_neighbours_3d), cmocka_unit_test(test_generation), cmocka_unit_test(test_overlap_is_an_error), cmocka_unit_test(test_bounds_hold_stroke), cmocka_unit_test(test_shell_normals), cmocka_unit_test(test_prism_body),
  };
  int failed;
  if (PetscInitialize(&argc, &argv, NULL, NULL)) return 1;
  failed = cmocka_run_group_tests(tests, NULL, NULL);
  if (PetscFinalize()) return 1;
  return failed ? 1 : 0;
}
