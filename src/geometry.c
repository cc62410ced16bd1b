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

/* Signed depth of the 2D point p inside polygon s (> 0 inside). */
static PetscReal PolygonDepth(const MpsSolid *s, const PetscReal p[2])
{
  PetscBool inside = PETSC_FALSE;
  PetscReal dist   = PETSC_MAX_REAL;
  for (PetscInt i = 0, j = s->nvert - 1; i < s->nvert; j = i++) {
    const PetscReal *a = &s->vert[2 * j], *b = &s->vert[2 * i];
    if ((b[1] > p[1]) != (a[1] > p[1]) && p[0] < (a[0] - b[0]) * (p[1] - b[1]) / (a[1] - b[1]) + b[0]) inside = (PetscBool)!inside;
    dist = PetscMin(dist, SegmentDistance(a, b, p));
  }
  return inside ? dist : -dist;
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
    if (dim < 3) return PolygonDepth(s, x);
    /* 3D: the section (y, z) extruded along x over [min[0], max[0]] */
    const PetscReal dp = PolygonDepth(s, &x[1]), ds = PetscMin(x[0] - s->min[0], s->max[0] - x[0]);
    if (dp > 0 || ds > 0) return PetscMin(dp, ds); /* inside, or outside across one face */
    return -PetscSqrtReal(dp * dp + ds * ds);
  }
  }
  return 0;
}

PetscReal MpsSolidSignedDepth(const MpsSolid *w, PetscInt dim, const PetscReal x[3])
{
  if (w->type != MPS_SOLID_TANK) return MpsSolidDepth(w, dim, x);
  if (w->open_top && x[dim - 1] > w->max[dim - 1]) return w->max[dim - 1] - x[dim - 1]; /* above the walls: outside */
  PetscReal depth = PETSC_MIN_REAL;
  for (PetscInt d = 0; d < dim; d++) depth = PetscMax(depth, PetscMax(w->min[d] - x[d], x[d] - w->max[d]));
  if (w->open_top && depth > 0) depth = PetscMin(depth, w->max[dim - 1] - x[dim - 1]); /* the walls' tops are surfaces too */
  return depth;
}

PetscBool MpsSolidOutwardNormal(const MpsSolid *w, PetscInt dim, const PetscReal x[3], PetscReal h, PetscReal n[3])
{
  PetscReal len = 0;
  n[0] = n[1] = n[2] = 0;
  for (PetscInt d = 0; d < dim; d++) { /* down the depth */
    PetscReal a[3] = {x[0], x[1], x[2]}, c[3] = {x[0], x[1], x[2]};
    a[d] += h;
    c[d] -= h;
    n[d] = -(MpsSolidSignedDepth(w, dim, a) - MpsSolidSignedDepth(w, dim, c)) / (2 * h);
    len += n[d] * n[d];
  }
  if (!(len > 0)) return PETSC_FALSE;
  for (int d = 0; d < 3; d++) n[d] /= PetscSqrtReal(len);
  return PETSC_TRUE;
}

MpsSolid MpsBodyOutline(const MpsBodySpec *b)
{
  MpsSolid s;
  PetscMemzero(&s, sizeof(s));
  s.type  = b->type;
  s.nvert = b->nvert;
  s.vert  = b->vert;
  for (int d = 0; d < 3; d++) {
    s.min[d] = b->min[d];
    s.max[d] = b->max[d];
  }
  return s;
}

/* Area, centroid and second moments about the centroid of a polygon:
 * Iuu = int (u - cu)^2, Ivv = int (v - cv)^2, Iuv = int (u - cu)(v - cv). */
static void PolygonMoments(const PetscReal *vert, PetscInt n, PetscReal *area, PetscReal c[2], PetscReal *Iuu, PetscReal *Ivv, PetscReal *Iuv)
{
  PetscReal a = 0, cx = 0, cy = 0, ixx = 0, iyy = 0, ixy = 0;
  for (PetscInt i = 0, j = n - 1; i < n; j = i++) {
    const PetscReal x0 = vert[2 * j], y0 = vert[2 * j + 1], x1 = vert[2 * i], y1 = vert[2 * i + 1];
    const PetscReal cr = x0 * y1 - x1 * y0;
    a += cr;
    cx += (x0 + x1) * cr;
    cy += (y0 + y1) * cr;
    ixx += (x0 * x0 + x0 * x1 + x1 * x1) * cr;
    iyy += (y0 * y0 + y0 * y1 + y1 * y1) * cr;
    ixy += (x0 * y1 + 2 * x0 * y0 + 2 * x1 * y1 + x1 * y0) * cr;
  }
  a *= 0.5;
  c[0] = cx / (6 * a);
  c[1] = cy / (6 * a);
  /* about the origin (the signs follow the orientation), then shifted to the centroid */
  *area = PetscAbsReal(a);
  *Iuu  = ixx / (12 * a) * *area - *area * c[0] * c[0];
  *Ivv  = iyy / (12 * a) * *area - *area * c[1] * c[1];
  *Iuv  = ixy / (24 * a) * *area - *area * c[0] * c[1];
}

/* Area (volume in 3D), centroid and, in 2D, the polar second moment about
 * the centroid of the shape. */
static void ShapeMoments(const MpsBodySpec *b, PetscReal *area, PetscReal c[3], PetscReal *J)
{
  c[2] = 0;
  if (b->type == MPS_SOLID_POLYGON) {
    PetscReal cs[2], Iuu, Ivv, Iuv;
    PolygonMoments(b->vert, b->nvert, area, cs, &Iuu, &Ivv, &Iuv);
    *J = Iuu + Ivv;
    if (b->dim == 3) { /* the section (y, z) extruded along x */
      *area *= b->max[0] - b->min[0];
      c[0] = 0.5 * (b->min[0] + b->max[0]);
      c[1] = cs[0];
      c[2] = cs[1];
      *J   = 0;
    } else c[0] = cs[0], c[1] = cs[1];
    return;
  }
  if (b->type == MPS_SOLID_BOX && b->dim == 3) { /* volume, centroid; J unused */
    *area = 1;
    for (int d = 0; d < 3; d++) {
      *area *= b->max[d] - b->min[d];
      c[d] = 0.5 * (b->min[d] + b->max[d]);
    }
    *J = 0;
    return;
  }
  const PetscReal B = b->max[0] - b->min[0], D = b->max[1] - b->min[1];
  *area = B * D;
  c[0]  = 0.5 * (b->min[0] + b->max[0]);
  c[1]  = 0.5 * (b->min[1] + b->max[1]);
  *J    = *area * (B * B + D * D) / 12;
}

void MpsBodyProperties(const MpsBodySpec *b, PetscReal *mass, PetscReal *inertia, PetscReal cog[3])
{
  PetscReal area, c[3], J;
  ShapeMoments(b, &area, c, &J);
  *mass = b->mass > 0 ? b->mass : -b->mass * area;
  for (int d = 0; d < 3; d++) cog[d] = b->cog[0] == PETSC_MAX_REAL ? c[d] : b->cog[d];
  const PetscReal dx = c[0] - cog[0], dy = c[1] - cog[1];
  *inertia = b->inertia > 0 ? b->inertia : *mass * (J / area + dx * dx + dy * dy);
}

void MpsBodyInertia3(const MpsBodySpec *b, PetscReal mass, const PetscReal cog[3], PetscReal Ip[3], PetscReal *offdiag)
{
  PetscReal s2[3], d[3], c[3], vol, J, pyz = 0; /* s2: per unit mass, int (x_k - c_k)^2 about the centroid */
  ShapeMoments(b, &vol, c, &J);
  if (b->type == MPS_SOLID_POLYGON) {
    PetscReal cs[2], A, Iyy, Izz, Iyz, L = b->max[0] - b->min[0];
    PolygonMoments(b->vert, b->nvert, &A, cs, &Iyy, &Izz, &Iyz);
    s2[0] = L * L / 12;
    s2[1] = Iyy / A;
    s2[2] = Izz / A;
    pyz   = mass * Iyz / A; /* zero for a section symmetric about its vertical */
  } else
    for (int k = 0; k < 3; k++) s2[k] = (b->max[k] - b->min[k]) * (b->max[k] - b->min[k]) / 12;
  for (int k = 0; k < 3; k++) d[k] = cog[k] - c[k];
  /* uniform solid about its centroid, then moved to the centre of gravity */
  for (int k = 0; k < 3; k++) {
    const int a = (k + 1) % 3, e = (k + 2) % 3;
    Ip[k] = mass * (s2[a] + s2[e]) + mass * (d[a] * d[a] + d[e] * d[e]);
  }
  *offdiag = PetscMax(mass * PetscMax(PetscAbsReal(d[0] * d[1]), PetscAbsReal(d[0] * d[2])), PetscAbsReal(pyz - mass * d[1] * d[2]));
}

PetscInt MpsWallGroup(const MpsScene *sc, PetscInt w)
{
  PetscInt g = sc->nbody;
  if (sc->solid[w].motion < 0) return -1;
  for (PetscInt i = 0; i < w; i++) g += sc->solid[i].motion >= 0;
  return g;
}

PetscInt MpsRigidGroupCount(const MpsScene *sc)
{
  PetscInt n = sc->nbody;
  for (PetscInt i = 0; i < sc->nsolid; i++) n += sc->solid[i].motion >= 0;
  return n;
}

/* Unit normal of the polygon's edge a -> b pointing into the polygon (ccw:
 * whether the vertices run counter-clockwise). */
static void EdgeInwardNormal(const PetscReal *a, const PetscReal *b, PetscBool ccw, PetscReal m[2])
{
  const PetscReal ex = b[0] - a[0], ey = b[1] - a[1], l = PetscSqrtReal(ex * ex + ey * ey), sg = ccw ? 1 : -1;
  m[0] = -sg * ey / l;
  m[1] = sg * ex / l;
}

static PetscBool PolygonCCW(const MpsSolid *s)
{
  PetscReal area2 = 0;
  for (PetscInt i = 0, j = s->nvert - 1; i < s->nvert; j = i++) area2 += s->vert[2 * j] * s->vert[2 * i + 1] - s->vert[2 * i] * s->vert[2 * j + 1];
  return (PetscBool)(area2 > 0);
}

/* Inner surface of a shell (the normal points from the hollow into the
 * shell): the nearest face's, reversed. The hollow's corners and edges face
 * it only diagonally and get none (its faces are then covered exactly by the
 * other inner particles). */
static void InnerNormal(const MpsSolid *s, PetscInt dim, const PetscReal *x, PetscReal n[3])
{
  if (s->type == MPS_SOLID_BOX) {
    PetscReal best = PETSC_MAX_REAL;
    PetscBool tie  = PETSC_FALSE;
    for (int d = (int)dim - 1; d >= 0; d--)
      for (int side = 0; side < 2; side++) {
        const PetscReal dist = side ? s->max[d] - x[d] : x[d] - s->min[d];
        if (dist < best - 1e-12) {
          best = dist;
          tie  = PETSC_FALSE;
          n[0] = n[1] = n[2] = 0;
          n[d] = side ? 1 : -1;
        } else if (dist < best + 1e-12) tie = PETSC_TRUE;
      }
    if (tie) n[0] = n[1] = n[2] = 0;
    return;
  }
  const PetscReal *q = dim == 3 ? &x[1] : x;
  const int        u = dim == 3 ? 1 : 0;
  const PetscBool  ccw = PolygonCCW(s);
  PetscReal        best = PETSC_MAX_REAL, up = -1;
  if (dim == 3 && PetscMin(x[0] - s->min[0], s->max[0] - x[0]) < PolygonDepth(s, q) - 1e-12) {
    n[0] = x[0] - s->min[0] < s->max[0] - x[0] ? -1 : 1;
    return;
  }
  for (PetscInt i = 0, j = s->nvert - 1; i < s->nvert; j = i++) {
    const PetscReal *a = &s->vert[2 * j], *b = &s->vert[2 * i], dist = SegmentDistance(a, b, q);
    PetscReal        m[2];
    EdgeInwardNormal(a, b, ccw, m);
    if (dist < best - 1e-12 || (dist < best + 1e-12 && PetscAbsReal(m[1]) > up)) { /* at a corner the more horizontal edge */
      best     = PetscMin(best, dist);
      up       = PetscAbsReal(m[1]);
      n[u]     = -m[0];
      n[u + 1] = -m[1];
    }
  }
}

/* Is q (section coordinates) the nearest lattice point inside polygon s to
 * the outline point p? The lattice is q's, spacing l0; of two at the same
 * distance the lower (then the more left) wins, so that every outline point
 * has exactly one. */
static PetscBool NearestInside(const MpsSolid *s, const PetscReal q[2], const PetscReal p[2], PetscReal l0)
{
  const PetscReal dq = (p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]), tie = 1e-9 * l0 * l0;
  for (int j = -2; j <= 2; j++)
    for (int i = -2; i <= 2; i++) {
      const PetscReal r[2] = {q[0] + i * l0, q[1] + j * l0}, dr = (p[0] - r[0]) * (p[0] - r[0]) + (p[1] - r[1]) * (p[1] - r[1]);
      const PetscBool nearer = (PetscBool)(dr < dq - tie || (dr <= dq + tie && (j < 0 || (j == 0 && i < 0))));
      if ((i || j) && nearer && PolygonDepth(s, r) > 0) return PETSC_FALSE;
    }
  return PETSC_TRUE;
}

/* Body-frame normal into the solid of an outer surface particle, weighted by
 * the area it carries. A box's particle carries l0 of every face within one
 * spacing: a lattice particle stands l0/2 from each face it touches, so a
 * corner carries l0 of both faces (giving it one face only loses the other
 * face's pressure at the keel, which put the heeling moment of a box 22 %
 * high at l0 = B/20: a wall-sided moment is a small difference of large
 * ones). A polygon's particle carries the pieces of its edges (sampled every
 * l0/16) whose nearest lattice point inside the polygon it is, in each
 * edge's inward normal: every piece of the outline is carried once, whatever
 * the edges' angles and the lattice's offset (a rule by distance alone
 * carried the pieces near the obtuse corners of an arc's chords twice or not
 * at all: the round-bilge Naito hull's area vectors did not close by 11 % of
 * its breadth). Of two opposite faces within a spacing (a wall one particle
 * thick) only the nearer counts. Particles deeper than one spacing carry no
 * area. */
static void OuterNormal(const MpsSolid *s, PetscInt dim, const PetscReal *x, PetscReal l0, PetscReal n[3])
{
  if (s->type == MPS_SOLID_BOX) {
    for (int d = 0; d < (int)dim; d++) {
      const PetscReal lo = x[d] - s->min[d], hi = s->max[d] - x[d];
      if (PetscMin(lo, hi) < l0) n[d] = lo <= hi ? 1 : -1;
    }
    return;
  }
  const PetscReal *q = dim == 3 ? &x[1] : x;
  const int        u = dim == 3 ? 1 : 0, ns = 16;
  const PetscBool  ccw = PolygonCCW(s);
  const PetscReal  reach = 1.5 * l0;
  if (dim == 3) {
    const PetscReal lo = x[0] - s->min[0], hi = s->max[0] - x[0];
    if (PetscMin(lo, hi) < l0) n[0] = lo <= hi ? 1 : -1;
  }
  PetscReal nearest = l0, side[2] = {0, 0};
  for (PetscInt i = 0, j = s->nvert - 1; i < s->nvert; j = i++) { /* the nearest edge sets the particle's side */
    const PetscReal dist = SegmentDistance(&s->vert[2 * j], &s->vert[2 * i], q);
    if (dist < nearest) {
      nearest = dist;
      EdgeInwardNormal(&s->vert[2 * j], &s->vert[2 * i], ccw, side);
    }
  }
  if (nearest >= l0) return;
  for (PetscInt i = 0, j = s->nvert - 1; i < s->nvert; j = i++) {
    const PetscReal *a = &s->vert[2 * j], *b = &s->vert[2 * i], ex = b[0] - a[0], ey = b[1] - a[1], len = PetscSqrtReal(ex * ex + ey * ey);
    PetscReal        e[2];
    if (SegmentDistance(a, b, q) >= reach) continue;
    EdgeInwardNormal(a, b, ccw, e);
    if (e[0] * side[0] + e[1] * side[1] < -1e-12) continue; /* the far side of a thin wall */
    const PetscInt  m  = (PetscInt)PetscCeilReal(ns * len / l0 - 1e-6); /* an edge n spacings long: ns samples per particle */
    const PetscReal tq = ((q[0] - a[0]) * ex + (q[1] - a[1]) * ey) / (len * len), w = reach / len;
    PetscInt        cnt = 0;
    for (PetscInt k = PetscMax(0, (PetscInt)((tq - w) * m)); k < PetscMin(m, (PetscInt)((tq + w) * m) + 1); k++) {
      const PetscReal t = (k + 0.5) / m, p[2] = {a[0] + t * ex, a[1] + t * ey};
      if ((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) < reach * reach && NearestInside(s, q, p, l0)) cnt++;
    }
    n[u] += e[0] * cnt * len / (m * l0);
    n[u + 1] += e[1] * cnt * len / (m * l0);
  }
}

/* The heel: about the out-of-plane axis in 2D, about x (roll) in 3D. */
static void Rotate(PetscInt dim, PetscReal th, const PetscReal *a, PetscReal *b)
{
  const PetscReal c = PetscCosReal(th), s = PetscSinReal(th);
  const int       i = dim == 3 ? 1 : 0, j = i + 1, k = dim == 3 ? 0 : 2;
  b[i] = c * a[i] - s * a[j];
  b[j] = s * a[i] + c * a[j];
  b[k] = a[k];
}

/* How deep x (world) lies inside body b (heeled about its centre of gravity cog); negative outside. */
static PetscReal BodyDepth(const MpsBodySpec *b, const PetscReal cog[3], const PetscReal x[3])
{
  PetscReal d[3], u[3];
  MpsSolid  s = MpsBodyOutline(b);
  for (int k = 0; k < 3; k++) d[k] = x[k] - cog[k];
  Rotate(b->dim, -b->heel, d, u);
  for (int k = 0; k < 3; k++) u[k] += cog[k];
  return MpsSolidDepth(&s, b->dim, u);
}

/* A body's particle at x must lie outside the walls' particles and the other
 * bodies: an overlap would start the run with particles on top of each other
 * (min_distance) or a body locked in a wall. */
static PetscErrorCode CheckBodyClear(const MpsScene *sc, PetscInt ib, const PetscReal cog[][3], const PetscReal x[3])
{
  const PetscReal eps = 1e-9 * sc->l0;

  PetscFunctionBegin;
  for (PetscInt w = 0; w < sc->nsolid; w++) {
    const MpsSolid *s = &sc->solid[w];
    const PetscReal depth = MpsSolidDepth(s, sc->dim, x);
    PetscCheck(!(depth > eps && (s->type != MPS_SOLID_TANK || depth < (s->wall_layers + s->dummy_layers) * sc->l0)), PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': body '%s' (bodies_%" PetscInt_FMT ") overlaps wall 'walls_%" PetscInt_FMT "' at (%g, %g, %g)", sc->file, sc->body[ib].name, ib, w, (double)x[0], (double)x[1], (double)x[2]);
  }
  for (PetscInt o = 0; o < sc->nbody; o++)
    PetscCheck(o == ib || !(BodyDepth(&sc->body[o], cog[o], x) > eps), PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': bodies '%s' (bodies_%" PetscInt_FMT ") and '%s' (bodies_%" PetscInt_FMT ") overlap at (%g, %g, %g)", sc->file, sc->body[ib].name, ib, sc->body[o].name, o, (double)x[0], (double)x[1], (double)x[2]);
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Body ib's particles; cogs: every body's centre of gravity. */
static PetscErrorCode GenerateBody(const MpsScene *sc, PetscInt ib, const PetscReal cogs[][3], MpsLatticeVisitor visit, void *ctx, PetscInt64 *id)
{
  const MpsBodySpec *b  = &sc->body[ib];
  const MpsSolid     s  = MpsBodyOutline(b);
  const PetscReal    l0 = sc->l0, T = b->shell * l0, wl = b->wall_layers * l0, *cog = cogs[ib];
  PetscReal          lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};

  PetscFunctionBegin;
  for (int d = 0; d < b->dim; d++) lo[d] = b->min[d], hi[d] = b->max[d]; /* polygons: their bounding box */
  const PetscInt ni = (PetscInt)PetscCeilReal((hi[0] - lo[0]) / l0), nj = (PetscInt)PetscCeilReal((hi[1] - lo[1]) / l0);
  const PetscInt nk = b->dim == 3 ? (PetscInt)PetscCeilReal((hi[2] - lo[2]) / l0) : 1;
  const int      up = (int)b->dim - 1;
  for (PetscInt k = 0; k < nk; k++)
    for (PetscInt j = 0; j < nj; j++)
      for (PetscInt i = 0; i < ni; i++) {
        const PetscReal p[3]  = {lo[0] + (i + 0.5) * l0, lo[1] + (j + 0.5) * l0, b->dim == 3 ? lo[2] + (k + 0.5) * l0 : 0};
        const PetscReal depth = MpsSolidDepth(&s, b->dim, p);
        PetscInt        kind  = -1;
        PetscBool       inner = PETSC_FALSE;
        if (depth <= 0) continue;
        if (!b->shell) kind = depth < wl ? MPS_WALL : depth < wl + b->dummy_layers * l0 ? MPS_DUMMY : -1;
        else if (depth < T) {
          inner = (PetscBool)(depth > T - wl);
          kind  = (depth < wl || inner) ? MPS_WALL : MPS_DUMMY;
        }
        if (kind < 0) continue;
        if (b->opening_side) { /* the damage opening: a gap through the side of the shell (x; a 3D section's y) */
          const int       a    = b->dim == 3 && s.type == MPS_SOLID_POLYGON ? 1 : 0;
          const PetscBool side = b->opening_side > 0 ? (PetscBool)(p[a] > b->max[a] - T) : (PetscBool)(p[a] < b->min[a] + T);
          if (side && MpsOpeningCuts(b, p[up])) continue;
        }
        PetscReal r0[3] = {p[0] - cog[0], p[1] - cog[1], p[2] - cog[2]}, n[3] = {0, 0, 0}, x[3];
        if (kind == MPS_WALL && inner) InnerNormal(&s, b->dim, p, n);
        else if (kind == MPS_WALL) OuterNormal(&s, b->dim, p, l0, n);
        Rotate(b->dim, b->heel, r0, x);
        for (int d = 0; d < 3; d++) x[d] += cog[d];
        PetscCall(CheckBodyClear(sc, ib, cogs, x));
        PetscCall(visit(ctx, x, kind, (*id)++, ib, r0, n));
      }
  PetscFunctionReturn(PETSC_SUCCESS);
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
    const MpsSolid *w = &sc->solid[i];
    PetscReal       a[3], b[3], pad = 0, diag = 0;
    SolidBounds(w, sc->dim, sc->l0, a, b);
    for (PetscInt d = 0; d < sc->dim; d++) diag += (b[d] - a[d]) * (b[d] - a[d]);
    /* a moving wall sweeps its whole stroke: the grid must hold it */
    PetscReal stroke = PetscAbsReal(w->amplitude);
    for (PetscInt k = 0; k < w->nseries; k++) stroke = PetscMax(stroke, PetscAbsReal(w->series_q[k])); /* a series' largest excursion */
    if (w->motion >= 0) pad = w->motion == 2 ? stroke * PetscSqrtReal(diag) : stroke;
    for (PetscInt d = 0; d < sc->dim; d++) {
      lo[d] = PetscMin(lo[d], a[d] - pad);
      hi[d] = PetscMax(hi[d], b[d] + pad);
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
  PetscInt        wgroup[64];
  PetscReal       cog[64][3], mass, inert;

  for (PetscInt b = 0; b < sc->nbody; b++) MpsBodyProperties(&sc->body[b], &mass, &inert, cog[b]);

  for (PetscInt s = 0, g = sc->nbody; s < sc->nsolid && s < 64; s++) wgroup[s] = sc->solid[s].motion >= 0 ? g++ : -1;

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
        if (fluid) {
          for (PetscInt b = 0; b < sc->nbody; b++)
            if (BodyDepth(&sc->body[b], cog[b], x) > -0.5 * l0 * (1 - 1e-6)) fluid = PETSC_FALSE; /* within half a spacing of a body or inside it: displaced */
          if (!fluid) continue;
          kind = MPS_FLUID;
        }
        if (kind < 0) continue;
        const PetscReal zero[3] = {0, 0, 0};
        PetscReal       r0[3]   = {0, 0, 0};
        const PetscInt  grp     = (!fluid && solid >= 0 && solid < 64) ? wgroup[solid] : -1;
        if (grp >= 0)
          for (int d = 0; d < 3; d++) r0[d] = x[d] - sc->solid[solid].hinge[d];
        PetscCall(visit(ctx, x, kind, id++, grp, r0, zero));
      }
  for (PetscInt b = 0; b < sc->nbody; b++) PetscCall(GenerateBody(sc, b, (const PetscReal(*)[3])cog, visit, ctx, &id));
  PetscFunctionReturn(PETSC_SUCCESS);
}
