#include "mps_geometry.h"
#include "mps_particles.h"

static PetscReal SegmentDistance(const PetscReal *a, const PetscReal *b, const PetscReal *p)
{
  const PetscReal ex = b[0] - a[0], ey = b[1] - a[1];
  const PetscReal l2 = ex * ex + ey * ey;
  PetscReal       t  = l2 > 0 ? ((p[0] - a[0]) * ex + (p[1] - a[1]) * ey) / l2 : 0;
  t                  = PetscMax(0, PetscMin(1, t));
  const PetscReal dx = a[0] + t * ex - p[0], dy = a[1] + t * ey - p[1];
  return PetscSqrtReal(dx * dx + dy * dy);
}

PetscReal MpsSolidDepth(const MpsSolid *s, PetscInt dim, const PetscReal x[3])
{
  switch (s->type) {
  case MPS_SOLID_TANK: { /* square corners: Chebyshev distance to the interior */
    PetscReal depth = 0;
    for (PetscInt d = 0; d < dim; d++) {
      if (d == dim - 1 && s->open_top && x[d] > s->max[d]) return 0;
      depth = PetscMax(depth, PetscMax(s->min[d] - x[d], x[d] - s->max[d]));
    }
    return depth;
  }
  case MPS_SOLID_BOX: {
    PetscReal depth = PETSC_MAX_REAL;
    for (PetscInt d = 0; d < dim; d++) depth = PetscMin(depth, PetscMin(x[d] - s->min[d], s->max[d] - x[d]));
    return depth;
  }
  case MPS_SOLID_POLYGON: {
    PetscBool inside = PETSC_FALSE;
    PetscReal dist   = PETSC_MAX_REAL;
    for (PetscInt i = 0, j = s->nvert - 1; i < s->nvert; j = i++) {
      const PetscReal *a = &s->vert[2 * j], *b = &s->vert[2 * i];
      if ((b[1] > x[1]) != (a[1] > x[1]) && x[0] < (a[0] - b[0]) * (x[1] - b[1]) / (a[1] - b[1]) + b[0]) inside = (PetscBool)!inside;
      dist = PetscMin(dist, SegmentDistance(a, b, x));
    }
    return inside ? dist : -dist;
  }
  }
  return 0;
}

static void SolidBounds(const MpsSolid *s, PetscInt dim, PetscReal l0, PetscReal lo[3], PetscReal hi[3])
{
  const PetscReal t = (s->wall_layers + s->dummy_layers) * l0;
  lo[2] = hi[2] = 0;
  if (s->type == MPS_SOLID_POLYGON) {
    lo[0] = hi[0] = s->vert[0];
    lo[1] = hi[1] = s->vert[1];
    for (PetscInt i = 1; i < s->nvert; i++)
      for (PetscInt d = 0; d < 2; d++) {
        lo[d] = PetscMin(lo[d], s->vert[2 * i + d]);
        hi[d] = PetscMax(hi[d], s->vert[2 * i + d]);
      }
    return;
  }
  for (PetscInt d = 0; d < dim; d++) {
    lo[d] = s->min[d] - (s->type == MPS_SOLID_TANK ? t : 0);
    hi[d] = s->max[d] + (s->type == MPS_SOLID_TANK && !(d == dim - 1 && s->open_top) ? t : 0);
  }
}

PetscErrorCode MpsGeometryBounds(const MpsScene *sc, PetscReal lo[3], PetscReal hi[3])
{
  PetscFunctionBegin;
  for (PetscInt d = 0; d < 3; d++) {
    lo[d] = PETSC_MAX_REAL;
    hi[d] = -PETSC_MAX_REAL;
  }
  for (PetscInt i = 0; i < sc->nfluid; i++)
    for (PetscInt d = 0; d < sc->dim; d++) {
      lo[d] = PetscMin(lo[d], sc->fluid[i].min[d]);
      hi[d] = PetscMax(hi[d], sc->fluid[i].max[d]);
    }
  for (PetscInt i = 0; i < sc->nsolid; i++) {
    PetscReal a[3], b[3];
    SolidBounds(&sc->solid[i], sc->dim, sc->l0, a, b);
    for (PetscInt d = 0; d < sc->dim; d++) {
      lo[d] = PetscMin(lo[d], a[d]);
      hi[d] = PetscMax(hi[d], b[d]);
    }
  }
  for (PetscInt d = sc->dim; d < 3; d++) lo[d] = hi[d] = 0;
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Lattice origin: the first tank's interior corner, else the first fluid block's. */
static void LatticeOrigin(const MpsScene *sc, PetscReal o[3])
{
  const PetscReal *c = sc->fluid[0].min;
  for (PetscInt i = 0; i < sc->nsolid; i++)
    if (sc->solid[i].type == MPS_SOLID_TANK) {
      c = sc->solid[i].min;
      break;
    }
  for (PetscInt d = 0; d < 3; d++) o[d] = d < sc->dim ? c[d] : 0;
}

static PetscErrorCode CheckFluidInTank(const MpsScene *sc)
{
  const PetscReal eps = 1e-9 * sc->l0;

  PetscFunctionBegin;
  for (PetscInt f = 0; f < sc->nfluid; f++) {
    PetscBool any = PETSC_FALSE, in = PETSC_FALSE;
    PetscInt  tank = -1;
    for (PetscInt i = 0; i < sc->nsolid; i++) {
      const MpsSolid *s = &sc->solid[i];
      PetscBool       ok = PETSC_TRUE;
      if (s->type != MPS_SOLID_TANK) continue;
      any  = PETSC_TRUE;
      tank = tank < 0 ? i : tank;
      for (PetscInt d = 0; d < sc->dim; d++) ok = (PetscBool)(ok && sc->fluid[f].min[d] >= s->min[d] - eps && sc->fluid[f].max[d] <= s->max[d] + eps);
      in = (PetscBool)(in || ok);
    }
    PetscCheck(!any || in, PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': fluid block 'fluid_%" PetscInt_FMT "' (keys fluid_%" PetscInt_FMT "_min/max) lies outside the tank 'walls_%" PetscInt_FMT "'", sc->file, f, f, tank);
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode MpsGeometryGenerate(const MpsScene *sc, MpsLatticeVisitor visit, void *ctx)
{
  PetscReal       lo[3], hi[3], o[3];
  PetscInt        i0[3] = {0, 0, 0}, i1[3] = {0, 0, 0};
  PetscInt64      id    = 0;
  const PetscReal l0 = sc->l0, eps = 1e-9 * sc->l0;

  PetscFunctionBegin;
  PetscCall(CheckFluidInTank(sc));
  PetscCall(MpsGeometryBounds(sc, lo, hi));
  LatticeOrigin(sc, o);
  for (PetscInt d = 0; d < sc->dim; d++) {
    i0[d] = (PetscInt)PetscFloorReal((lo[d] - o[d]) / l0 - 0.5) - 1;
    i1[d] = (PetscInt)PetscCeilReal((hi[d] - o[d]) / l0 - 0.5) + 1;
  }
  for (PetscInt k = i0[2]; k <= i1[2]; k++)
    for (PetscInt j = i0[1]; j <= i1[1]; j++)
      for (PetscInt i = i0[0]; i <= i1[0]; i++) {
        const PetscInt  ii[3] = {i, j, k};
        PetscReal       x[3]  = {0, 0, 0};
        PetscInt        kind = -1, solid = -1;
        PetscBool       fluid = PETSC_FALSE;
        for (PetscInt d = 0; d < sc->dim; d++) x[d] = o[d] + (ii[d] + 0.5) * l0;
        for (PetscInt s = 0; s < sc->nsolid; s++) {
          const MpsSolid *w     = &sc->solid[s];
          const PetscReal depth = MpsSolidDepth(w, sc->dim, x);
          if (depth <= eps) continue;
          if (w->type != MPS_SOLID_TANK || depth < (w->wall_layers + w->dummy_layers) * l0) solid = s;
          if (depth < w->wall_layers * l0) kind = MPS_WALL;
          else if (depth < (w->wall_layers + w->dummy_layers) * l0 && kind != MPS_WALL) kind = MPS_DUMMY;
        }
        for (PetscInt f = 0; f < sc->nfluid && !fluid; f++) {
          PetscBool in = PETSC_TRUE;
          for (PetscInt d = 0; d < sc->dim; d++) in = (PetscBool)(in && x[d] > sc->fluid[f].min[d] && x[d] < sc->fluid[f].max[d]);
          if (in) {
            PetscCheck(solid < 0, PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': fluid block 'fluid_%" PetscInt_FMT "' overlaps wall 'walls_%" PetscInt_FMT "' at (%g, %g, %g)", sc->file, f, solid, (double)x[0], (double)x[1], (double)x[2]);
            fluid = PETSC_TRUE;
          }
        }
        if (fluid) kind = MPS_FLUID;
        if (kind < 0) continue;
        PetscCall(visit(ctx, x, kind, id++));
      }
  PetscFunctionReturn(PETSC_SUCCESS);
}
