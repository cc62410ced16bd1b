#include <sys/resource.h>
#include <unistd.h>
#include "mps_sim.h"
#include "mps_boundary.h"
#include "mps_decomp.h"
#include "mps_geometry.h"
#include "mps_log.h"
#include "mps_probes.h"
#include "mps_rigid.h"
#include "mps_checkpoint.h"
#include "mps_contact.h"
#include <signal.h>

#include "mps_git_rev.h" /* generated at every build */

static volatile sig_atomic_t mps_signal = 0;

static void OnSignal(int sig)
{
  if (mps_signal) _exit(128 + sig); /* the second one: at once */
  mps_signal = sig;
}

PetscErrorCode MpsSimInstallSignals(void)
{
  struct sigaction sa;

  PetscFunctionBegin;
  memset(&sa, 0, sizeof(sa));
  sa.sa_handler = OnSignal;
  sigemptyset(&sa.sa_mask);
  PetscCheck(!sigaction(SIGTERM, &sa, NULL) && !sigaction(SIGINT, &sa, NULL), PETSC_COMM_SELF, PETSC_ERR_SYS, "cannot install signal handlers");
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* A driver option's number, if given (PETSc's own parser would abort without naming the option). */
static PetscErrorCode DriverNumber(const char *opt, PetscBool integer, PetscReal *v)
{
  char      buf[64], *end;
  PetscBool set;

  PetscFunctionBegin;
  PetscCall(PetscOptionsGetString(NULL, NULL, opt, buf, sizeof(buf), &set));
  if (!set) PetscFunctionReturn(PETSC_SUCCESS);
  const double x = strtod(buf, &end);
  PetscCheck(buf[0] && !*end && isfinite(x) && (!integer || (x == PetscFloorReal(x) && PetscAbsReal(x) < 2e9)), PETSC_COMM_SELF, PETSC_ERR_USER, "option %s expects %s, got '%s'", opt, integer ? "an integer" : "a number", buf);
  *v = x;
  PetscFunctionReturn(PETSC_SUCCESS);
}

typedef struct {
  MpsSim   *sim;
  PetscBool keep; /* pass 2: keep own particles; pass 1: count cell weights */
} GenCtx;

static PetscErrorCode Visit(void *ctx, const PetscReal x[3], PetscInt kind, PetscInt64 id, PetscInt group, const PetscReal r0[3], const PetscReal nrm[3])
{
  GenCtx         *g    = (GenCtx *)ctx;
  MpsSim         *s    = g->sim;
  const PetscInt  cell = MpsGridCell(&s->grid, x);
  const PetscReal v[3] = {0, 0, 0};

  PetscFunctionBegin;
  if (cell < 0 && group >= 0 && group < s->scene.nbody) { /* bodies do not widen the domain (the walls and the fluid, 2h around them, the headroom above) */
    char box[160] = "";
    for (PetscInt d = 0; d < s->grid.dim; d++) {
      const size_t n = strlen(box);
      PetscCall(PetscSNPrintf(box + n, sizeof(box) - n, "%s[%g, %g]", d ? " x " : "", (double)s->grid.origin[d], (double)(s->grid.origin[d] + s->grid.nc[d] * s->grid.h)));
    }
    SETERRQ(PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': body '%s' (bodies_%" PetscInt_FMT ") reaches outside the domain: its particle at (%g, %g, %g) lies beyond %s m, the walls and the fluid with their margin and the headroom: move it into the tank", s->scene.file, s->scene.body[group].name, group, (double)x[0], (double)x[1], (double)x[2], box);
  }
  PetscCheck(cell >= 0, PETSC_COMM_SELF, PETSC_ERR_PLIB, "generated particle outside the grid");
  if (!g->keep) {
    MpsKindWeightsAdd(kind, &s->cellw[MPS_NCON * cell]);
    s->nglobal0++;
  }
  else if (s->owner[cell] == s->rank) {
    PetscCall(MpsParticlesAppend(&s->P, x, v, kind, id));
    if (s->P.rigid) MpsParticlesSetRigid(&s->P, s->P.nown - 1, group, r0, nrm);
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

static double RssBytes(void)
{
  struct rusage u;
  getrusage(RUSAGE_SELF, &u);
  return 1024.0 * (double)u.ru_maxrss;
}

/* Frees the scratch until the next EnsureScratch (nothing in it is read across the solve). */
static PetscErrorCode ReleaseScratch(MpsSim *s)
{
  PetscFunctionBegin;
  PetscCall(PetscFree(s->scratch));
  PetscCall(PetscFree(s->count));
  PetscCall(PetscFree(s->pbody));
  s->scratch_cap = 0;
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode EnsureScratch(MpsSim *s)
{
  PetscFunctionBegin;
  if (s->P.nown + 1 > s->scratch_cap) {
    PetscCall(ReleaseScratch(s));
    s->scratch_cap = s->P.nown + s->P.nown / 4 + 16;
    PetscCall(PetscMalloc1(3 * s->scratch_cap, &s->scratch));
    PetscCall(PetscMalloc1(s->scratch_cap, &s->count));
    if (s->scene.body_pressure_fluid && s->ngroup) PetscCall(PetscMalloc1(s->scratch_cap, &s->pbody));
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Neighbour lists at the current positions, timed as their phase. */
static PetscErrorCode SearchNeighbours(MpsSim *s)
{
  PetscFunctionBegin;
  PetscCall(MpsPhaseBegin(MPS_PH_NEIGHBOUR));
  PetscCall(MpsNeighboursBuild(&s->nb, s->scene.dim, &s->P, PetscMax(s->k.re_n, s->k.re_lap)));
  PetscCall(MpsPhaseEnd(MPS_PH_NEIGHBOUR));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Migration, ghosts and neighbour lists at the current positions. */
static PetscErrorCode Rebuild(MpsSim *s)
{
  PetscFunctionBegin;
  PetscCall(MpsPhaseBegin(MPS_PH_HALO));
  PetscCall(MpsHaloMigrate(&s->halo, &s->P, &s->grid, s->owner, (PetscBool)!MpsPPEMayKeep(&s->ppe, &s->scene)));
  PetscCall(MpsHaloBuildGhosts(&s->halo, &s->P, &s->grid, s->owner));
  PetscCall(MpsPhaseEnd(MPS_PH_HALO));
  PetscCall(SearchNeighbours(s));
  PetscCall(EnsureScratch(s));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* body_pressure: fluid -- the surface particles of rigid groups take their
 * pressure from the wet fluid next to them; the others keep the PPE's. */
static PetscErrorCode BodyPressureFromFluid(MpsSim *s)
{
  const MpsParticles *P = &s->P;
  PetscReal          *R;

  PetscFunctionBegin;
  PetscCall(PetscMalloc1(9 * s->ngroup, &R));
  for (PetscInt g = 0; g < s->ngroup; g++) MpsRigidMatrix(&s->rigid[g], s->scene.dim, &R[9 * g]);
  for (PetscInt i = 0; i < P->nown; i++) {
    const PetscReal *nl = &P->nrm[3 * i];
    const PetscInt   g  = P->group[i];
    PetscReal        n[3], xs[3];
    s->pbody[i] = P->p[i];
    if (g < 0 || P->kind[i] != MPS_WALL || (nl[0] == 0 && nl[1] == 0 && nl[2] == 0)) continue;
    for (int d = 0; d < 3; d++) n[d] = R[9 * g + 3 * d] * nl[0] + R[9 * g + 3 * d + 1] * nl[1] + R[9 * g + 3 * d + 2] * nl[2];
    for (int d = 0; d < 3; d++) xs[d] = P->x[3 * i + d] - 0.5 * s->scene.l0 * n[d];
    s->pbody[i] = MpsWallPressureFromFluid(&s->k, &s->nb, P, s->scene.rho, s->scene.g, n, xs, i);
  }
  PetscCall(PetscFree(R));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The owned particles' loads, summed into tot and (cellw not NULL) into
 * their cells: the kinds' model, except that once a pressure matrix exists
 * a row's load is its nonzeros in it (the last step's rows: no particle has
 * moved rank since), so that a free-surface row, one entry, weighs little. */
static PetscErrorCode Loads(MpsSim *s, PetscInt cellw[], PetscInt64 tot[MPS_NCON])
{
  PetscInt *len = NULL;

  PetscFunctionBegin;
  if (s->ppe.A) {
    PetscCall(PetscMalloc1(s->ppe.nlocal + 1, &len));
    PetscCall(MpsPPERowLengths(&s->ppe, len));
  }
  for (PetscInt i = 0; i < s->P.nown; i++) {
    PetscInt       w[MPS_NCON] = {0};
    const PetscInt r           = s->P.gidx[i] - s->ppe.start;
    MpsKindWeightsAdd(s->P.kind[i], w);
    if (len && s->P.gidx[i] >= 0) {
      PetscCheck(r >= 0 && r < s->ppe.nlocal, PETSC_COMM_SELF, PETSC_ERR_PLIB, "particle %" PetscInt_FMT "'s pressure row %" PetscInt_FMT " is not this rank's", i, s->P.gidx[i]);
      w[1] = len[r];
    }
    for (int j = 0; j < MPS_NCON; j++) tot[j] += w[j];
    if (cellw) {
      const PetscInt c = MpsGridCell(&s->grid, &s->P.x[3 * i]);
      if (c >= 0)
        for (int j = 0; j < MPS_NCON; j++) cellw[MPS_NCON * c + j] += w[j];
    }
  }
  PetscCall(PetscFree(len));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode Repartition(MpsSim *s)
{
  PetscInt64 tot[MPS_NCON] = {0};

  PetscFunctionBegin;
  PetscCall(PetscArrayzero(s->cellw, MPS_NCON * s->grid.ncell));
  PetscCall(Loads(s, s->cellw, tot));
  PetscCall(MPIU_Allreduce(MPI_IN_PLACE, s->cellw, MPS_NCON * s->grid.ncell, MPIU_INT, MPI_SUM, s->comm));
  PetscCall(MpsDecompPartition(s->comm, &s->grid, s->cellw, s->owner));
  PetscCall(MpsHaloSetOwners(&s->halo, &s->grid, s->owner));
  PetscCall(MpsPPEReset(&s->ppe)); /* the rows move with the cells: a full migration and a new preconditioner */
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Load imbalance max/mean of the owned particles' loads (Loads), the larger
 * of the two loads the partition balances. */
static PetscErrorCode Imbalance(MpsSim *s, PetscReal *ratio)
{
  PetscInt64 wi[MPS_NCON] = {0};
  PetscReal  w[MPS_NCON], wmax[MPS_NCON], wsum[MPS_NCON];

  PetscFunctionBegin;
  PetscCall(Loads(s, NULL, wi));
  for (int j = 0; j < MPS_NCON; j++) w[j] = (PetscReal)wi[j];
  PetscCall(MPIU_Allreduce(w, wmax, MPS_NCON, MPIU_REAL, MPI_MAX, s->comm));
  PetscCall(MPIU_Allreduce(w, wsum, MPS_NCON, MPIU_REAL, MPI_SUM, s->comm));
  *ratio = 1;
  for (int j = 0; j < MPS_NCON; j++)
    if (wsum[j] > 0) *ratio = PetscMax(*ratio, wmax[j] * s->size / wsum[j]);
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Rigid groups: the scene's bodies, then its walls with prescribed motion. */
static PetscErrorCode SetUpRigid(MpsSim *s)
{
  const MpsScene *sc = &s->scene;

  PetscFunctionBegin;
  s->ngroup = MpsRigidGroupCount(sc);
  if (!s->ngroup) PetscFunctionReturn(PETSC_SUCCESS);
  s->P.rigid = PETSC_TRUE;
  PetscCall(PetscCalloc1(s->ngroup, &s->rigid));
  for (PetscInt b = 0; b < sc->nbody; b++) {
    MpsRigid          *r  = &s->rigid[b];
    const MpsBodySpec *bs = &sc->body[b];
    PetscCall(PetscStrncpy(r->name, bs->name, sizeof(r->name)));
    r->type = MPS_RIGID_FREE;
    MpsBodyProperties(bs, &r->mass, &r->inertia, r->G);
    for (int d = 0; d < 3; d++) {
      r->G0[d] = r->G[d];
      r->V[d]  = bs->velocity[d];
      r->fix[d] = bs->fix[d];
    }
    r->theta = r->theta0 = bs->heel;
    r->release            = bs->release;
    r->added_mass         = bs->added_mass;
    r->mooring            = bs->mooring;
    if (sc->dim == 3) {
      PetscReal off;
      r->theta = r->theta0 = 0;
      MpsBodyInertia3(bs, r->mass, r->G, r->I3, &off);
      PetscCheck(off <= 1e-9 * r->mass * (r->I3[0] + r->I3[1] + r->I3[2]) / r->mass, PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': body '%s': in 3D the centre of gravity must lie on a line through the centroid along a body axis, and a polygon section must be symmetric about its vertical (the integrator uses principal axes)", sc->file, bs->name);
      MpsRigidInit3(r, bs->heel);
      r->fix_rotation = bs->fix_rotation;
    }
  }
  for (PetscInt w = 0, g = sc->nbody; w < sc->nsolid; w++) {
    const MpsSolid *ws = &sc->solid[w];
    MpsRigid       *r;
    if (ws->motion < 0) continue;
    r = &s->rigid[g++];
    PetscCall(PetscSNPrintf(r->name, sizeof(r->name), "walls_%" PetscInt_FMT, w));
    r->type      = MPS_RIGID_PRESCRIBED;
    r->mode      = (MpsMotionMode)ws->motion;
    r->amp       = ws->amplitude;
    r->period    = ws->period;
    r->ramp_time = ws->ramp;
    r->series_t  = ws->series_t;
    r->series_q  = ws->series_q;
    r->nseries   = ws->nseries;
    for (int d = 0; d < 3; d++) r->G[d] = r->G0[d] = ws->hinge[d];
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Surface particles per group, for the contact stiffness. */
static PetscErrorCode CountSurface(MpsSim *s)
{
  PetscInt *n;

  PetscFunctionBegin;
  if (!s->ngroup) PetscFunctionReturn(PETSC_SUCCESS);
  PetscCall(PetscCalloc1(s->ngroup, &n));
  for (PetscInt i = 0; i < s->P.nown; i++)
    if (s->P.group[i] >= 0 && s->P.kind[i] == MPS_WALL) n[s->P.group[i]]++;
  PetscCall(MPIU_Allreduce(MPI_IN_PLACE, n, s->ngroup, MPIU_INT, MPI_SUM, s->comm));
  for (PetscInt g = 0; g < s->ngroup; g++) s->rigid[g].nsurf = n[g];
  PetscCall(PetscFree(n));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode MpsSimCreate(MPI_Comm comm, const char file[], const char outdir[], PetscBool overwrite, const char restart[], MpsSim *s)
{
  PetscReal lo[3], hi[3];
  GenCtx    gen = {s, PETSC_FALSE};

  PetscFunctionBegin;
  PetscCall(PetscMemzero(s, sizeof(*s)));
  s->comm = comm;
  PetscCallMPI(MPI_Comm_rank(comm, &s->rank));
  PetscCallMPI(MPI_Comm_size(comm, &s->size));
  PetscCall(PetscStrncpy(s->status, "running", sizeof(s->status)));
  PetscCall(PetscOptionsHasName(NULL, NULL, "-quiet", &s->quiet));
  PetscCall(PetscInfo(NULL, "reading scene %s\n", file));
  PetscCall(MpsSceneLoad(file));
  PetscCall(MpsSceneFromOptions(file, &s->scene));
  const MpsScene *sc = &s->scene;
  /* the cheap checks first: a typo is reported before minutes of particle generation */
  PetscReal maxp = 2e8, keep = 2; /* guard against a spacing typo that would fill memory */
  PetscCall(DriverNumber("-max_particles", PETSC_FALSE, &maxp));
  PetscCheck(maxp > 0, PETSC_COMM_SELF, PETSC_ERR_USER, "option -max_particles must be positive, got %g", (double)maxp);
  PetscCall(DriverNumber("-checkpoint_every", PETSC_FALSE, &s->ckpt_every));
  PetscCall(DriverNumber("-checkpoint_keep", PETSC_TRUE, &keep));
  s->ckpt_keep = (PetscInt)keep;
  PetscCheck(s->ckpt_keep >= 1 && s->ckpt_keep <= 8, PETSC_COMM_SELF, PETSC_ERR_USER, "option -checkpoint_keep must lie in [1, 8], got %" PetscInt_FMT, s->ckpt_keep);
  PetscCheck(s->ckpt_every >= 0, PETSC_COMM_SELF, PETSC_ERR_USER, "option -checkpoint_every must not be negative, got %g", (double)s->ckpt_every);
  PetscCall(MpsSceneCheckOptions(comm, file, sc));
  PetscCall(MpsOutputCheckColumns(sc));
  for (PetscInt b = 0; b < sc->nbody; b++) /* valid (a restart may run on), but likely not what was meant */
    if (sc->body[b].release > 0 && sc->body[b].release >= sc->end_time) PetscCall(PetscFPrintf(comm, PETSC_STDERR, "mpsfloat: warning: scene '%s': bodies_%" PetscInt_FMT "_release = %g s is not before end_time = %g s: the degrees of freedom in bodies_%" PetscInt_FMT "_fix stay held for the whole run\n", file, b, (double)sc->body[b].release, (double)sc->end_time, b));
  for (PetscInt w = 0; w < sc->nsolid; w++) /* valid (a wall can stop), but perhaps a series cut short */
    if (sc->solid[w].nseries && sc->solid[w].series_t[sc->solid[w].nseries - 1] < sc->end_time) PetscCall(PetscFPrintf(comm, PETSC_STDERR, "mpsfloat: warning: scene '%s': the series of walls_%" PetscInt_FMT "_series_file ends at t = %g s, before end_time = %g s: the wall holds its last value from then on\n", file, w, (double)sc->solid[w].series_t[sc->solid[w].nseries - 1], (double)sc->end_time));
  PetscCall(MpsOperatorConstantsSetUp(&s->k, sc->dim, sc->l0, sc->re_n * sc->l0, sc->re_lap * sc->l0, sc->hl));

  /* grid over the particles with room above the fluid for splashes */
  PetscCall(MpsGeometryBounds(sc, lo, hi));
  const PetscReal h = PetscMax(s->k.re_n, s->k.re_lap);
  PetscReal head = 0; /* the room added above [m] */
  for (PetscInt d = 0; d < sc->dim; d++) {
    lo[d] -= 2 * h;
    if (d == sc->dim - 1) head = sc->headroom * (hi[d] - lo[d]);
    hi[d] += 2 * h + (d == sc->dim - 1 ? head : 0);
  }
  { /* the lattice and the grid's limits (MpsGridSetUp) as input errors; the key to blame is headroom where the domain without the room above passes them */
    PetscReal lattice = 1, bare = 1, ncell = 1, nbare = 1;
    for (PetscInt d = 0; d < sc->dim; d++) {
      const PetscReal ext = hi[d] - lo[d], ext0 = ext - (d == sc->dim - 1 ? head : 0), nc = PetscCeilReal(ext / h), n0 = PetscCeilReal(ext0 / h);
      const PetscBool room = (PetscBool)(n0 < (1 << 21));
      lattice *= ext / sc->l0;
      bare *= ext0 / sc->l0;
      ncell *= nc;
      nbare *= n0;
      PetscCheck(nc < (1 << 21), PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': key '%s' = %g makes %.3g cells of %g m along axis %" PetscInt_FMT ", more than the %d cells per axis the grid supports", file, room ? "headroom" : "spacing", (double)(room ? sc->headroom : sc->l0), (double)nc, (double)h, d, (1 << 21) - 1);
    }
    PetscCheck(lattice < 50 * maxp, PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': key '%s' = %g makes a lattice of %.3g points over the domain, far more than -max_particles %g", file, bare < 50 * maxp ? "headroom" : "spacing", (double)(bare < 50 * maxp ? sc->headroom : sc->l0), (double)lattice, (double)maxp);
    PetscCheck(ncell < 2e9, PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': key '%s' = %g makes %.3g cells of %g m, more than the 2e9 the grid supports", file, nbare < 2e9 ? "headroom" : "spacing", (double)(nbare < 2e9 ? sc->headroom : sc->l0), (double)ncell, (double)h);
  }
  PetscCall(MpsGridSetUp(&s->grid, sc->dim, lo, hi, h));
  PetscCall(PetscCalloc2(s->grid.ncell, &s->owner, MPS_NCON * s->grid.ncell, &s->cellw));

  if (!s->quiet) PetscCall(PetscPrintf(comm, "mpsfloat: scene '%s' (%s), %" PetscInt_FMT "D, l0 = %g m; generating particles and partitioning %" PetscInt_FMT " cells over %d ranks\n", file, sc->name, sc->dim, (double)sc->l0, s->grid.ncell, s->size));
  PetscCall(MpsParticlesCreate(&s->P));
  PetscCall(SetUpRigid(s));
  PetscCall(MpsGeometryGenerate(sc, Visit, &gen)); /* validates the geometry too */
  {
    PetscCheck(s->nglobal0 <= maxp, PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s' makes %lld particles, more than -max_particles %g", file, (long long)s->nglobal0, (double)maxp);
    PetscCheck(s->nglobal0 > 0, PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s' makes no particle", file);
  }
  PetscCall(MpsDecompPartition(comm, &s->grid, s->cellw, s->owner));
  s->t_out  = sc->output_interval;
  s->t_ckpt = s->ckpt_every;
  PetscCall(MpsHaloCreate(comm, &s->halo));
  if (s->size > 1 && sc->ppe_reuse > 0) s->halo.slack = sc->halo_slack * h; /* particles may stay off their cells while the preconditioner is kept */
  if (restart) { /* everything is checked before the output directory is touched */
    PetscCall(MpsCheckpointRead(s, restart));
    PetscCheck(sc->end_time > s->t * (1 + 1e-12), PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': key 'end_time' = %g is not after the time of checkpoint '%s', t = %.10g s: nothing to continue", file, (double)sc->end_time, restart, (double)s->t);
    if (!s->same_partition) PetscCall(Repartition(s)); /* another rank count */
    PetscCall(MpsOutputCreate(comm, outdir, PETSC_FALSE, PETSC_TRUE, sc, s->t, &s->out));
  } else {
    PetscCall(MpsOutputCreate(comm, outdir, overwrite, PETSC_FALSE, sc, 0, &s->out));
    gen.keep = PETSC_TRUE;
    PetscCall(MpsGeometryGenerate(sc, Visit, &gen));
    PetscCall(MpsRigidPlace(s->ngroup, s->rigid, &s->P)); /* initial velocities */
  }
  PetscCall(CountSurface(s));
  PetscCall(MpsPPECreate(comm, &s->ppe));
  PetscCall(MpsHaloSetOwners(&s->halo, &s->grid, s->owner)); /* the partition made or read above */
  PetscCall(Rebuild(s));
  PetscCall(MpsNumberDensity(&s->k, &s->nb, &s->P, s->count, NULL));
  if (!s->quiet) PetscCall(PetscPrintf(comm, "mpsfloat: %" PetscInt64_FMT " particles; n0 = %.4f, lambda0/l0^2 = %.4f; output in %s\n", s->nglobal0, (double)s->k.n0, (double)(s->k.lambda0 / (sc->l0 * sc->l0)), outdir));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The step follows the flow only: output, checkpoints and end_time never shorten it (the standard
 * source scales like 1/dt^2, so a step cut to land on an output time spikes the pressure and the
 * body forces); they happen at the first step at or past their time. */
static PetscErrorCode TimeStep(MpsSim *s, PetscReal *dt, PetscReal *umax)
{
  const MpsScene *sc = &s->scene;
  PetscReal       u2 = 0;

  PetscFunctionBegin;
  for (PetscInt i = 0; i < s->P.nown; i++) {
    const PetscReal *v = &s->P.v[3 * i];
    const PetscReal  q = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
    if (!(q <= u2)) u2 = q; /* NaN propagates */
  }
  PetscCall(MPIU_Allreduce(MPI_IN_PLACE, &u2, 1, MPIU_REAL, MPI_MAX, s->comm));
  *umax = PetscSqrtReal(u2);
  *dt   = sc->dt_max;
  if (*umax > 0 || sc->signal_speed > 0) *dt = PetscMin(*dt, sc->courant * sc->l0 / PetscMax(*umax, sc->signal_speed));
  { /* from rest the speed bound says nothing: bound what gravity adds in one step */
    const PetscReal g = PetscSqrtReal(sc->g[0] * sc->g[0] + sc->g[1] * sc->g[1] + sc->g[2] * sc->g[2]);
    if (g > 0) *dt = PetscMin(*dt, sc->courant * PetscSqrtReal(sc->l0 / g));
  }
  if (sc->nu > 0) *dt = PetscMin(*dt, 0.2 * sc->l0 * sc->l0 / sc->nu);
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode WriteSummary(MpsSim *s, double wall, double setup, double rss0)
{
  double      ph[MPS_PH_COUNT], rss = RssBytes(), rss_sum, rss0_sum, named = 0;
  PetscInt64  n = s->P.nown, nfinal;
  char        path[PETSC_MAX_PATH_LEN + 32], tmp[PETSC_MAX_PATH_LEN + 40], mpiver[MPI_MAX_LIBRARY_VERSION_STRING], petscver[128];
  int         len;

  PetscFunctionBegin;
  for (int p = 0; p < MPS_PH_COUNT; p++) ph[p] = MpsPhaseSeconds((MpsPhase)p);
  PetscCall(MPIU_Allreduce(MPI_IN_PLACE, ph, MPS_PH_COUNT, MPI_DOUBLE, MPI_MAX, s->comm));
  PetscCall(MPIU_Allreduce(&rss, &rss_sum, 1, MPI_DOUBLE, MPI_SUM, s->comm));
  PetscCall(MPIU_Allreduce(&rss0, &rss0_sum, 1, MPI_DOUBLE, MPI_SUM, s->comm));
  PetscCall(MPIU_Allreduce(&n, &nfinal, 1, MPIU_INT64, MPI_SUM, s->comm));
  PetscInt64 nclamp;
  PetscCall(MPIU_Allreduce(&s->nclamp, &nclamp, 1, MPIU_INT64, MPI_SUM, s->comm));
  MatInfo ainfo = {0}, linfo = {0}; /* the last pressure matrix's size: its nonzeros per particle set the solve's cost */
  if (s->ppe.A) {
    PetscCall(MatGetInfo(s->ppe.A, MAT_GLOBAL_SUM, &ainfo));
    PetscCall(MatGetInfo(s->ppe.A, MAT_LOCAL, &linfo));
  }
  /* ghosts, owned particles and the last matrix's nonzeros of each rank: the
   * last is the load of the assembly and the solve, which the partition balances */
  double par[3] = {s->step ? s->ghost_sum / (double)s->step : 0.0, (double)s->P.nown, linfo.nz_used}, pmax[3], psum[3];
  PetscCall(MPIU_Allreduce(par, pmax, 3, MPI_DOUBLE, MPI_MAX, s->comm));
  PetscCall(MPIU_Allreduce(par, psum, 3, MPI_DOUBLE, MPI_SUM, s->comm));
  if (s->rank) PetscFunctionReturn(PETSC_SUCCESS);
  PetscCallMPI(MPI_Get_library_version(mpiver, &len));
  for (int i = 0; i < len; i++)
    if (mpiver[i] == '\n' || mpiver[i] == '"' || mpiver[i] == ',') mpiver[i] = i < len - 1 && mpiver[i] == ',' ? ',' : ' ';
  mpiver[strcspn(mpiver, ",")] = 0;
  PetscCall(PetscGetVersion(petscver, sizeof(petscver)));
  PetscCall(PetscSNPrintf(path, sizeof(path), "%s/summary.json", s->out.dir));
  PetscCall(PetscSNPrintf(tmp, sizeof(tmp), "%s.tmp", path));
  FILE *fp = fopen(tmp, "w");
  PetscCheck(fp, PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "cannot write '%s'", tmp);
  for (int p = MPS_PH_NEIGHBOUR; p <= MPS_PH_OUTPUT; p++) named += ph[p];
  fprintf(fp, "{\n  \"status\": \"%s\",\n  \"message\": \"%s\",\n  \"command\": \"%s\",\n  \"scene\": \"%s\",\n  \"dimension\": %d,\n  \"ranks\": %d,\n", s->status, s->message, s->command, s->scene.file, (int)s->scene.dim, s->size);
  fprintf(fp, "  \"particles\": %lld,\n  \"particles_final\": %lld,\n  \"particles_lost\": %d,\n  \"steps\": %d,\n  \"sim_time\": %.17g,\n", (long long)s->nglobal0, (long long)nfinal, (int)s->halo.lost, (int)s->step, (double)s->t);
  fprintf(fp, "  \"wall_time_s\": %.6g,\n  \"setup_time_s\": %.6g,\n  \"particle_steps_per_s\": %.6g,\n", wall, setup, wall > 0 ? (double)s->pstep / wall : 0.0);
  fprintf(fp, "  \"us_per_particle_step\": %.6g,\n  \"mean_ksp_its\": %.4g,\n  \"ppe_setups\": %d,\n  \"ppe_refills\": %d,\n  \"ppe_rows\": %lld,\n  \"ppe_nonzeros\": %.0f,\n  \"rebalances\": %d,\n", s->pstep ? 1e6 * wall / (double)s->pstep : 0.0, s->step ? (double)s->total_its / s->step : 0.0, (int)s->ppe.nsetup, (int)s->ppe.nrefill, (long long)s->ppe.nglobal, ainfo.nz_used, (int)s->nrebalance);
  fprintf(fp, "  \"wall_clamps\": %lld,\n", (long long)nclamp);
  if (s->scene.noise_limit > 0) fprintf(fp, "  \"pressure_noise\": {\"last\": %.4g, \"max_mean\": %.4g, \"t_max_mean\": %.6g, \"limit\": %g, \"zero_fraction_max_mean\": %.4g},\n", (double)s->noise, (double)s->noise_max, (double)s->noise_tmax, (double)s->scene.noise_limit, (double)s->zero_max);
  fprintf(fp, "  \"parallel\": {\"ghosts_per_rank_mean\": %.6g, \"ghosts_per_rank_max\": %.6g, \"owned_per_rank_mean\": %.6g, \"owned_per_rank_max\": %.6g, \"imbalance_initial\": %.4g, \"imbalance_mean\": %.4g, \"imbalance_max\": %.4g, \"imbalance_trigger_max\": %.4g, \"imbalance_after_repartition\": %.4g, \"imbalance_checks\": %d, \"ppe_nonzeros_imbalance\": %.4g},\n", psum[0] / s->size, pmax[0], psum[1] / s->size, pmax[1], (double)s->imb_first, s->imb_n ? (double)(s->imb_sum / s->imb_n) : 1.0, (double)s->imb_max, (double)s->imb_trigger, s->imb_after_n ? (double)(s->imb_after_sum / s->imb_after_n) : 0.0, (int)s->imb_n, psum[2] > 0 ? pmax[2] * s->size / psum[2] : 1.0);
  fprintf(fp, "  \"peak_rss_bytes\": %.0f,\n  \"baseline_rss_bytes\": %.0f,\n", rss_sum, rss0_sum);
  fprintf(fp, "  \"phases_s\": {\"neighbour_search\": %.6g, \"halo_migration\": %.6g, \"ppe_assembly\": %.6g, \"ppe_solve\": %.6g, \"output\": %.6g, \"other\": %.6g},\n", ph[MPS_PH_NEIGHBOUR], ph[MPS_PH_HALO], ph[MPS_PH_ASSEMBLY], ph[MPS_PH_SOLVE], ph[MPS_PH_OUTPUT], PetscMax(0.0, wall - named));
  fprintf(fp, "  \"phases_detail_s\": {");
  for (int p = 0; p < MPS_PH_COUNT; p++) fprintf(fp, "%s\"%s\": %.6g", p ? ", " : "", MpsPhaseName((MpsPhase)p), ph[p]);
  fprintf(fp, "},\n  \"modules\": {\"viscosity\": %s, \"collision\": %s, \"source\": \"%s\", \"gradient\": \"%s\", \"surface_pressure\": \"%s\", \"laplacian\": \"%s\", \"shifting\": %g, \"body_pressure\": \"%s\", \"wall_clamp\": %s, \"bodies\": %d, \"moving_walls\": %d, \"damping_zones\": %d, \"probes\": %d},\n", s->scene.nu > 0 ? "true" : "false", s->scene.collision_distance > 0 || s->scene.collision_distance_wall > 0 ? "true" : "false", MpsSourceName(s->scene.source), MpsGradientName(s->scene.gradient), s->scene.surface_hydrostatic ? "hydrostatic" : "zero", s->scene.hl ? "hl" : "standard", (double)s->scene.shifting, s->scene.body_pressure_fluid ? "fluid" : "wall", s->scene.wall_clamp ? "true" : "false", (int)s->scene.nbody, (int)(s->ngroup - s->scene.nbody), (int)s->scene.ndamping, (int)s->scene.nprobe);
  fprintf(fp, "  \"snapshot_bytes\": %.0f,\n  \"snapshot_write_s\": %.6g,\n  \"snapshot_MB_per_s\": %.6g,\n", s->out.snap_bytes, s->out.snap_seconds, s->out.snap_seconds > 0 ? 1e-6 * s->out.snap_bytes / s->out.snap_seconds : 0.0);
  fprintf(fp, "  \"snapshots\": %d,\n  \"git_revision\": \"%s\",\n  \"petsc_version\": \"%s\",\n  \"mpi_version\": \"%s\"\n}\n", (int)s->out.nsnap, MPS_GIT_REV, petscver, mpiver);
  fclose(fp);
  PetscCheck(!rename(tmp, path), PETSC_COMM_SELF, PETSC_ERR_FILE_WRITE, "cannot rename '%s'", tmp);
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Series columns of the bodies: 2D: x, z, roll [deg], fluid force x, z,
 * moment, contact force x, z, moment; 3D: x, y, z, roll, pitch, yaw [deg],
 * fluid force and moment vectors. */
static void BodyValues(const MpsSim *s, PetscReal *v)
{
  const PetscReal deg = 180 / PETSC_PI;
  for (PetscInt b = 0; b < s->scene.nbody; b++) {
    const MpsRigid *r = &s->rigid[b];
    if (s->scene.dim == 3) {
      const PetscReal row[MPS_BODY_COLUMNS_3D] = {r->G[0], r->G[1], r->G[2], r->euler[0] * deg, r->euler[1] * deg, r->euler[2] * deg, r->F[0], r->F[1], r->F[2], r->Mv[0], r->Mv[1], r->Mv[2]};
      for (int c = 0; c < MPS_BODY_COLUMNS_3D; c++) v[MPS_BODY_COLUMNS_3D * b + c] = row[c];
    } else {
      const PetscReal row[MPS_BODY_COLUMNS] = {r->G[0], r->G[1], r->theta * deg, r->F[0], r->F[1], r->M, r->Fc[0], r->Fc[1], r->Mc};
      for (int c = 0; c < MPS_BODY_COLUMNS; c++) v[MPS_BODY_COLUMNS * b + c] = row[c];
    }
  }
}

static void FormatEta(double s, char *buf, size_t n)
{
  if (!(s >= 0) || s > 1e7) snprintf(buf, n, "--");
  else if (s < 60) snprintf(buf, n, "%.0fs", s);
  else if (s < 3600) snprintf(buf, n, "%dm%02ds", (int)(s / 60), (int)s % 60);
  else snprintf(buf, n, "%dh%02dm", (int)(s / 3600), ((int)s % 3600) / 60);
}

/* Names the first particle that left the domain, where it was and the face
 * of the domain it crossed. */
static void LostWhere(const MpsGrid *g, const MpsHalo *h, char *buf, size_t n)
{
  const char *axis[3] = {"x", g->dim == 2 ? "z" : "y", "z"};
  char        names[16] = "", at[64] = "", vel[64] = "", past[64] = "";

  for (PetscInt d = 0; d < g->dim; d++) {
    const PetscReal lo = g->origin[d], hi = g->origin[d] + g->nc[d] * g->h, x = h->lost_x[d];
    const char     *sep = d ? ", " : "";
    snprintf(names + strlen(names), sizeof(names) - strlen(names), "%s%s", sep, axis[d]);
    snprintf(at + strlen(at), sizeof(at) - strlen(at), "%s%.4g", sep, (double)x);
    snprintf(vel + strlen(vel), sizeof(vel) - strlen(vel), "%s%.3g", sep, (double)h->lost_v[d]);
    if (!past[0] && x < lo) snprintf(past, sizeof(past), ", past %s < %.4g m", axis[d], (double)lo);
    else if (!past[0] && x >= hi) snprintf(past, sizeof(past), ", past %s > %.4g m", axis[d], (double)hi);
  }
  snprintf(buf, n, "first: id %lld at (%s) = (%s) m moving (%s) m/s%s", (long long)h->lost_id, names, at, vel, past);
}

/* Blow-up guards after the number density: particles lost from the domain,
 * NaN or Inf, particles collapsing onto each other, density spikes. One
 * reduction; msg is empty when all is well. */
static PetscErrorCode Health(MpsSim *s, PetscReal rmin, char *msg, size_t len)
{
  const MpsScene *sc = &s->scene;
  PetscReal       loc[3] = {0, -rmin, 0}, all[3];

  PetscFunctionBegin;
  msg[0] = 0;
  for (PetscInt i = 0; i < s->P.nown; i++) {
    for (int d = 0; d < 3; d++)
      if (PetscIsInfOrNanReal(s->P.x[3 * i + d])) loc[0] = 1;
    if (s->P.kind[i] == MPS_FLUID) loc[2] = PetscMax(loc[2], s->P.n[i] / s->k.n0);
  }
  PetscCall(MPIU_Allreduce(loc, all, 3, MPIU_REAL, MPI_MAX, s->comm));
  if (sc->leak_check) { /* fluid gone through a wall: name the first, lowest id */
    PetscInt   nleak, wall, tot;
    PetscInt64 id, idmin;
    PetscCall(MpsWallLeaks(sc, s->rigid, &s->P, &nleak, &id, &wall));
    PetscCall(MPIU_Allreduce(&nleak, &tot, 1, MPIU_INT, MPI_SUM, s->comm));
    if (tot) {
      PetscInt64 key = nleak ? id : (PetscInt64)INT64_MAX;
      PetscCall(MPIU_Allreduce(&key, &idmin, 1, MPIU_INT64, MPI_MIN, s->comm));
      PetscInt w = (nleak && id == idmin) ? wall : -1, wmax;
      PetscCall(MPIU_Allreduce(&w, &wmax, 1, MPIU_INT, MPI_MAX, s->comm));
      char where[96];
      if (wmax < sc->nsolid) PetscCall(PetscSNPrintf(where, sizeof(where), "wall 'walls_%" PetscInt_FMT "'", wmax));
      else PetscCall(PetscSNPrintf(where, sizeof(where), "body '%s'", sc->body[wmax - sc->nsolid].name));
      PetscCall(PetscSNPrintf(msg, len, "step %" PetscInt_FMT ", t = %.6g s: %" PetscInt_FMT " fluid particles went through %s (first: id %" PetscInt64_FMT "); give it more wall_layers, refine the spacing, or set wall_clamp: on", s->step, (double)s->t, tot, where, idmin));
      PetscFunctionReturn(PETSC_SUCCESS);
    }
  }
  if (s->halo.lost > 0) {
    char where[256];
    LostWhere(&s->grid, &s->halo, where, sizeof(where));
    PetscCall(PetscSNPrintf(msg, len, "step %" PetscInt_FMT ", t = %.6g s: %" PetscInt_FMT " particle%s left the domain (%s); enlarge the tank, raise its walls, or give it more headroom", s->step, (double)s->t, s->halo.lost, s->halo.lost == 1 ? "" : "s", where));
  }
  else if (all[0] > 0) PetscCall(PetscSNPrintf(msg, len, "step %" PetscInt_FMT ", t = %.6g s: NaN or Inf in the particle positions", s->step, (double)s->t));
  else if (-all[1] < sc->min_distance * sc->l0)
    PetscCall(PetscSNPrintf(msg, len, "step %" PetscInt_FMT ", t = %.6g s: two particles %.3g l0 apart, closer than min_distance = %g l0 (particles collapsing)", s->step, (double)s->t, (double)(-all[1] / sc->l0), (double)sc->min_distance));
  else if (all[2] > sc->max_density_ratio)
    PetscCall(PetscSNPrintf(msg, len, "step %" PetscInt_FMT ", t = %.6g s: number density %.3g n0 exceeds max_density_ratio = %g (particles clustering)", s->step, (double)s->t, (double)all[2], (double)sc->max_density_ratio));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Pressure noise of this step in rho |g| l0 (0 without gravity: no scale)
 * and its running average over NOISE_TIME, which the limit is checked
 * against: one impact's spike should not stop a run, a field that keeps
 * oscillating should. */
#define NOISE_TIME 0.02
static PetscErrorCode PressureNoise(MpsSim *s, PetscReal dt)
{
  const MpsScene *sc = &s->scene;
  const PetscReal g  = PetscSqrtReal(sc->g[0] * sc->g[0] + sc->g[1] * sc->g[1] + sc->g[2] * sc->g[2]);
  PetscReal       loc[3], all[3];
  PetscInt        c, z;

  PetscFunctionBegin;
  MpsPressureRoughness(&s->k, &s->nb, &s->P, &loc[0], &c, &z);
  loc[1] = (PetscReal)c;
  loc[2] = (PetscReal)z;
  PetscCall(MPIU_Allreduce(loc, all, 3, MPIU_REAL, MPI_SUM, s->comm));
  s->noise = (g > 0 && all[1] > 0) ? PetscSqrtReal(all[0] / all[1]) / (sc->rho * g * sc->l0) : 0;
  s->zero  = all[1] > 0 ? all[2] / all[1] : 0;
  s->noise_avg += (s->noise - s->noise_avg) * PetscMin(1.0, dt / NOISE_TIME);
  s->zero_avg += (s->zero - s->zero_avg) * PetscMin(1.0, dt / NOISE_TIME);
  s->zero_max = PetscMax(s->zero_max, s->zero_avg);
  if (s->noise_avg > s->noise_max) s->noise_max = s->noise_avg, s->noise_tmax = s->t + dt;
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Stops the run: records why, keeps the last state on disk. */
static PetscErrorCode Stop(MpsSim *s, const char *status, const char *msg)
{
  PetscFunctionBegin;
  PetscCall(PetscStrncpy(s->status, status, sizeof(s->status)));
  PetscCall(PetscStrncpy(s->message, msg, sizeof(s->message)));
  PetscCall(PetscPrintf(s->comm, "\nmpsfloat: stopped: %s\n", msg));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode MpsSimRun(MpsSim *s)
{
  const MpsScene *sc = &s->scene;
  PetscReal      *val, umax = 0;
  double          t0 = MPI_Wtime(), last = 0;
  PetscInt64      ncur = s->nglobal0;
  char            msg[512];
  const PetscBool tty = (PetscBool)isatty(2);

  PetscFunctionBegin;
  const PetscInt nn   = sc->noise_limit > 0 ? 2 : 0; /* the pressure noise columns, where the scene checks it */
  const PetscInt nval = nn + sc->nprobe + (sc->dim == 3 ? MPS_BODY_COLUMNS_3D : MPS_BODY_COLUMNS) * sc->nbody;
  PetscCall(PetscCalloc1(nval + 1, &val));
  PetscCall(MpsPhaseBegin(MPS_PH_OUTPUT));
  if (s->restarted) PetscCall(MpsOutputSeriesResume(&s->out, s->t));
  else {
    PetscCall(MpsOutputSeriesHeader(&s->out, sc));
    PetscCall(MpsProbesEvaluate(s->comm, sc, &s->k, &s->P, val + nn));
    BodyValues(s, val + nn + sc->nprobe);
    PetscCall(MpsOutputSeriesRow(&s->out, s->t, 0, 0, 0, ncur, nval, val));
    PetscCall(MpsOutputSnapshot(&s->out, sc, &s->P, s->t));
  }
  PetscCall(MpsPhaseEnd(MPS_PH_OUTPUT));
  s->imb_first = s->imb_max = 1;
  MpsPhaseReset();
  t0 = MPI_Wtime();
  while (s->t < sc->end_time * (1 - 1e-12)) {
    PetscCall(TimeStep(s, &s->dt, &umax));
    if (!(umax <= sc->max_speed)) {
      PetscCall(PetscSNPrintf(msg, sizeof(msg), "step %" PetscInt_FMT ", t = %.6g s: maximum speed %g m/s exceeds max_speed = %g m/s (blow-up)", s->step, (double)s->t, (double)umax, (double)sc->max_speed));
      PetscCall(Stop(s, "blowup", msg));
      break;
    }
    const PetscReal dt = s->dt;
    if (sc->nu > 0 && s->step > 0) PetscCall(Rebuild(s)); /* viscosity needs neighbours at r^n */
    PetscCall(MpsPhaseBegin(MPS_PH_EXPLICIT));
    PetscCall(MpsExplicitStep(&s->k, &s->nb, &s->P, sc->nu, sc->g, dt));
    if (sc->ndamping) PetscCall(MpsDampingApply(&s->P, sc->ndamping, sc->damping, dt));
    PetscCall(MpsPhaseEnd(MPS_PH_EXPLICIT));
    PetscCall(Rebuild(s));
    s->ghost_sum += s->P.nghost;
    if (sc->collision_distance > 0 || sc->collision_distance_wall > 0) {
      PetscCall(MpsPhaseBegin(MPS_PH_EXPLICIT));
      PetscCall(MpsCollision(&s->k, &s->nb, &s->P, sc->collision_distance * sc->l0, sc->collision_distance_wall * sc->l0, sc->restitution, dt, s->scratch));
      PetscCall(MpsPhaseEnd(MPS_PH_EXPLICIT));
      PetscCall(MpsPhaseBegin(MPS_PH_HALO));
      PetscCall(MpsHaloRefreshVec(&s->halo, s->P.x));
      PetscCall(MpsHaloRefreshVec(&s->halo, s->P.v));
      PetscCall(MpsPhaseEnd(MPS_PH_HALO));
    }
    PetscCall(MpsPhaseBegin(MPS_PH_DENSITY));
    PetscReal rmin;
    PetscCall(MpsNumberDensity(&s->k, &s->nb, &s->P, s->count, &rmin));
    PetscCall(MpsFreeSurface(&s->k, &s->P, s->count, sc->surface_beta, sc->surface_count_ratio));
    PetscCall(MpsPhaseEnd(MPS_PH_DENSITY));
    PetscCall(Health(s, rmin, msg, sizeof(msg)));
    if (msg[0]) {
      PetscCall(Stop(s, "blowup", msg));
      break;
    }
    PetscCall(MpsPhaseBegin(MPS_PH_ASSEMBLY));
    PetscCall(MpsHaloRefreshInt(&s->halo, s->P.flag));
    PetscCall(MpsPPEAssemble(&s->ppe, sc, &s->k, &s->nb, &s->P, &s->halo, dt));
    PetscCall(MpsPhaseEnd(MPS_PH_ASSEMBLY));
    /* A new GAMG hierarchy is the run's memory peak (the matrix, the
     * prolongator and the coarse levels at once): the neighbour lists and the
     * scratch are let go for it, the lists searched again after it, one search
     * more every ppe_reuse steps or so (with ppe_reuse 0, one every step: not
     * worth it). The lists come from the positions after the collision step:
     * the same pairs within re_n, which the operators after the solve use,
     * perhaps in another order. (Letting the scratch go too: 80k dam break,
     * 1 rank, 1.19 -> 1.11-1.14 KiB per particle over three runs.) */
    const PetscBool lean = (PetscBool)(sc->ppe_reuse > 0 && MpsPPEWillSetUp(&s->ppe));
    if (lean) {
      PetscCall(MpsNeighboursRelease(&s->nb));
      PetscCall(ReleaseScratch(s));
    }
    PetscCall(MpsPhaseBegin(MPS_PH_SOLVE));
    PetscCall(MpsPPESolve(&s->ppe, sc, &s->P, &s->halo));
    PetscCall(MpsPhaseEnd(MPS_PH_SOLVE));
    if (lean) {
      PetscCall(SearchNeighbours(s));
      PetscCall(EnsureScratch(s));
    }
    s->total_its += s->ppe.its;
    if (s->pbody) PetscCall(BodyPressureFromFluid(s)); /* at the positions the pressure was solved at */
    if (s->ppe.reason < 0) {
      PetscCall(PetscSNPrintf(msg, sizeof(msg), "step %" PetscInt_FMT ", t = %.6g s: pressure solve did not converge (%s) after %" PetscInt_FMT " iterations, residual %g", s->step, (double)s->t, KSPConvergedReasons[s->ppe.reason], s->ppe.its, (double)s->ppe.rnorm));
      PetscCall(Stop(s, "ksp_diverged", msg));
      break;
    }
    if (nn) { /* a diagnostic, like the probes; scenes without the check pay nothing for it */
      PetscCall(MpsPhaseBegin(MPS_PH_OUTPUT));
      PetscCall(PressureNoise(s, dt));
      PetscCall(MpsPhaseEnd(MPS_PH_OUTPUT));
    }
    if (nn && s->noise_avg > sc->noise_limit) {
      PetscCall(PetscSNPrintf(msg, sizeof(msg), "step %" PetscInt_FMT ", t = %.6g s: pressure noise %.3g rho g l0 (mean over %g s) exceeds pressure_noise_limit = %g: the pressure oscillates from particle to particle. The relaxed source's noise grows as the step shrinks (dt = %.3g s; like 1/dt^2, or 1/dt with source_relaxation_dt): a larger dt_max or smaller signal_speed, source_relaxation_dt (for a splash's short steps), or source: mixed or hs; a violent flow, with pressures far above hydrostatic, may need a higher limit", s->step, (double)s->t, (double)s->noise_avg, NOISE_TIME, (double)sc->noise_limit, (double)dt));
      PetscCall(Stop(s, "noisy", msg));
      break;
    }
    PetscCall(MpsPhaseBegin(MPS_PH_GRADIENT));
    PetscCall(MpsPressureCorrection(&s->k, &s->nb, &s->P, sc->gradient, sc->rho, dt, s->scratch));
    PetscCall(MpsPhaseEnd(MPS_PH_GRADIENT));
    if (sc->shifting > 0) {
      PetscCall(MpsPhaseBegin(MPS_PH_HALO));
      PetscCall(MpsHaloRefreshVec(&s->halo, s->P.x));
      PetscCall(MpsPhaseEnd(MPS_PH_HALO));
      PetscCall(MpsPhaseBegin(MPS_PH_GRADIENT));
      PetscCall(MpsShift(&s->k, &s->nb, &s->P, sc->shifting, umax * dt, s->scratch));
      PetscCall(MpsPhaseEnd(MPS_PH_GRADIENT));
    }
    if (sc->wall_clamp) {
      PetscInt nc;
      PetscCall(MpsPhaseBegin(MPS_PH_GRADIENT));
      PetscCall(MpsWallClamp(sc, s->rigid, &s->P, sc->restitution, &nc));
      PetscCall(MpsPhaseEnd(MPS_PH_GRADIENT));
      s->nclamp += nc;
    }
    if (s->ngroup) { /* forces at this step's pressure; rank 0 integrates; all place */
      PetscCall(MpsPhaseBegin(MPS_PH_RIGID));
      PetscReal *contact = NULL;
      if (sc->contact && sc->nbody) {
        PetscCall(PetscCalloc1(6 * s->ngroup, &contact));
        PetscCall(MpsContactForces(sc, &s->nb, &s->P, s->rigid, contact));
      }
      PetscCall(MpsRigidForces(s->comm, s->ngroup, s->rigid, &s->P, s->pbody ? s->pbody : s->P.p, sc->dim, sc->l0, contact));
      PetscCall(PetscFree(contact));
      PetscCall(MpsRigidAdvance(s->comm, s->ngroup, s->rigid, sc->g, s->t, dt));
      PetscCall(MpsRigidPlace(s->ngroup, s->rigid, &s->P));
      PetscCall(MpsPhaseEnd(MPS_PH_RIGID));
    }
    s->t += dt;
    s->step++;
    const PetscBool final = (PetscBool)(s->t >= sc->end_time * (1 - 1e-12)); /* this step ends the run */
    s->pstep += ncur;

    PetscCall(MpsPhaseBegin(MPS_PH_HALO));
    /* checked after the first step too, and after a restart's repartition: the pressure loads are a model until the first matrix */
    if (s->size > 1 && (s->step % sc->rebalance_every == 0 || s->step == 1 || (s->restarted && !s->same_partition && !s->imb_n))) {
      PetscReal ratio = 1;
      PetscCall(Imbalance(s, &ratio));
      if (!s->imb_n) s->imb_first = ratio; /* this run's first check */
      s->imb_max = PetscMax(s->imb_max, ratio);
      s->imb_sum += ratio;
      s->imb_n++;
      if (s->imb_after_pending) s->imb_after_sum += ratio, s->imb_after_n++, s->imb_after_pending = PETSC_FALSE;
      if (ratio > sc->rebalance_threshold) {
        PetscCall(Repartition(s));
        s->nrebalance++;
        s->imb_trigger       = PetscMax(s->imb_trigger, ratio);
        s->imb_after_pending = PETSC_TRUE;
        PetscCall(PetscInfo(NULL, "repartitioned at step %" PetscInt_FMT ": imbalance %g\n", s->step, (double)ratio));
      }
    }
    PetscCall(MpsPhaseEnd(MPS_PH_HALO));

    PetscCall(MpsPhaseBegin(MPS_PH_OUTPUT));
    {
      PetscInt64 n = s->P.nown;
      PetscCall(MPIU_Allreduce(&n, &ncur, 1, MPIU_INT64, MPI_SUM, s->comm));
    }
    if (nn) val[0] = s->noise, val[1] = s->zero;
    PetscCall(MpsProbesEvaluate(s->comm, sc, &s->k, &s->P, val + nn));
    BodyValues(s, val + nn + sc->nprobe);
    PetscCall(MpsOutputSeriesRow(&s->out, s->t, dt, s->ppe.its, s->ppe.rnorm, ncur, nval, val));
    if (s->t >= s->t_out * (1 - 1e-9) || final) { /* the last state too */
      PetscCall(MpsOutputSnapshot(&s->out, sc, &s->P, s->t));
      while (s->t_out <= s->t * (1 + 1e-9)) s->t_out += sc->output_interval; /* one snapshot when a step spans several */
    }
    {
      int sig = (int)mps_signal, any;
      PetscCall(MPIU_Allreduce(&sig, &any, 1, MPI_INT, MPI_MAX, s->comm));
      if (s->ckpt_every > 0 && s->t >= s->t_ckpt * (1 - 1e-9)) {
        while (s->t_ckpt <= s->t * (1 + 1e-9)) s->t_ckpt += s->ckpt_every;
        PetscCall(MpsCheckpointWrite(s));
        PetscCall(MpsPPEReset(&s->ppe)); /* a run restarted from here starts with a new preconditioner: so does this one, and both continue bit for bit */
      } else if (any) PetscCall(MpsCheckpointWrite(s));
      if (any) {
        PetscCall(PetscSNPrintf(msg, sizeof(msg), "step %" PetscInt_FMT ", t = %.6g s: stopped by signal %d after writing a checkpoint", s->step, (double)s->t, any));
        PetscCall(MpsPhaseEnd(MPS_PH_OUTPUT));
        PetscCall(Stop(s, "interrupted", msg));
        break;
      }
    }
    PetscCall(MpsPhaseEnd(MPS_PH_OUTPUT));
    const double now = MPI_Wtime() - t0;
    if (!s->quiet && s->rank == 0 && (now - last > 1.0 || final)) {
      char eta[32];
      FormatEta(now * (sc->end_time - s->t) / s->t, eta, sizeof(eta));
      fprintf(stderr, "%sstep %6d  t %.4f / %.4f s  dt %.2e  ksp %3d  ETA %-8s%s", tty ? "\r" : "", (int)s->step, (double)s->t, (double)sc->end_time, (double)dt, (int)s->ppe.its, eta, tty ? "" : "\n");
      last = now;
    }
  }
  if (!s->quiet && s->rank == 0 && tty) fprintf(stderr, "\n");
  const double wall = MPI_Wtime() - t0;
  if (!strcmp(s->status, "running")) PetscCall(PetscStrncpy(s->status, "ok", sizeof(s->status)));
  else if (strcmp(s->status, "interrupted")) PetscCall(MpsOutputSnapshot(&s->out, sc, &s->P, s->t)); /* last state for the diagnosis */
  PetscCall(WriteSummary(s, wall, s->setup_time, s->rss0));
  if (!s->quiet) PetscCall(PetscPrintf(s->comm, "mpsfloat: %s after %" PetscInt_FMT " steps, t = %.4g s, %.3g s wall, %.3g us per particle-step\n", s->status, s->step, (double)s->t, wall, s->pstep ? 1e6 * wall / (double)s->pstep : 0.0));
  PetscCall(PetscFree(val));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode MpsSimDestroy(MpsSim *s)
{
  PetscFunctionBegin;
  PetscCall(MpsOutputDestroy(&s->out));
  PetscCall(MpsPPEDestroy(&s->ppe));
  PetscCall(MpsHaloDestroy(&s->halo));
  PetscCall(MpsNeighboursDestroy(&s->nb));
  PetscCall(MpsGridDestroy(&s->grid));
  PetscCall(MpsParticlesDestroy(&s->P));
  PetscCall(PetscFree2(s->owner, s->cellw));
  PetscCall(ReleaseScratch(s));
  PetscCall(PetscFree(s->rigid));
  PetscCall(MpsSceneDestroy(&s->scene));
  PetscFunctionReturn(PETSC_SUCCESS);
}
