#include <unistd.h>
#include <errno.h>
#include "mps_checkpoint.h"
#include "mps_h5.h"

enum { NSTATE = 18, NRIGID = MPS_RIGID_NSTATE };

static PetscErrorCode StringType(hid_t *t, size_t n)
{
  PetscFunctionBegin;
  MpsH5Call(*t = H5Tcopy(H5T_C_S1));
  MpsH5Call(H5Tset_size(*t, n));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static void PackState(const MpsSim *s, double *st)
{
  const double v[NSTATE] = {(double)s->t, (double)s->dt, (double)s->t_out, (double)s->t_ckpt, (double)s->pstep, (double)s->total_its, (double)s->step, (double)s->out.nsnap, (double)s->nrebalance, (double)s->halo.lost, (double)s->nglobal0,
                                (double)s->noise, (double)s->noise_avg, (double)s->noise_max, (double)s->noise_tmax, (double)s->zero, (double)s->zero_avg, (double)s->zero_max};
  for (int i = 0; i < NSTATE; i++) st[i] = v[i];
}

PetscErrorCode MpsCheckpointWrite(MpsSim *s)
{
  char        path[PETSC_MAX_PATH_LEN + 64], tmp[PETSC_MAX_PATH_LEN + 72], name[128] = {0}, *opts;
  hid_t       file, st128, stopt;
  double      state[NSTATE], *rig;
  PetscInt64  nloc = s->P.nown, off = 0, nglob = 0;
  const int   dim = (int)s->scene.dim, size = s->size, ncell = (int)s->grid.ncell, ng = (int)s->ngroup;
  const double l0 = s->scene.l0;
  const hsize_t root = s->rank == 0;

  PetscFunctionBegin;
  PetscCallMPI(MPI_Exscan(&nloc, &off, 1, MPIU_INT64, MPI_SUM, s->comm));
  if (s->rank == 0) off = 0;
  PetscCall(MPIU_Allreduce(&nloc, &nglob, 1, MPIU_INT64, MPI_SUM, s->comm));
  PetscCall(PetscSNPrintf(path, sizeof(path), "%s/checkpoint_%06d.h5", s->out.dir, (int)s->step));
  PetscCall(PetscSNPrintf(tmp, sizeof(tmp), "%s.tmp", path));
  PetscCall(MpsH5Create(s->comm, tmp, &file));
  PackState(s, state);
  {
    const int marker = 1;
    PetscCall(MpsH5WriteAttr(file, "mpsfloat_checkpoint", H5T_NATIVE_INT, 1, &marker));
  }
  PetscCall(MpsH5WriteAttr(file, "state", H5T_NATIVE_DOUBLE, NSTATE, state));
  PetscCall(MpsH5WriteAttr(file, "dimension", H5T_NATIVE_INT, 1, &dim));
  PetscCall(MpsH5WriteAttr(file, "spacing", H5T_NATIVE_DOUBLE, 1, &l0));
  PetscCall(MpsH5WriteAttr(file, "ranks", H5T_NATIVE_INT, 1, &size));
  PetscCall(MpsH5WriteAttr(file, "ncell", H5T_NATIVE_INT, 1, &ncell));
  PetscCall(MpsH5WriteAttr(file, "ngroup", H5T_NATIVE_INT, 1, &ng));
  PetscCall(PetscStrncpy(name, s->scene.name, sizeof(name)));
  PetscCall(StringType(&st128, sizeof(name)));
  PetscCall(MpsH5WriteAttr(file, "scene", st128, 1, name));
  MpsH5Call(H5Tclose(st128));
  { /* series.csv's row at this time, the same on every rank (attributes are written collectively): a restart finds its run's directory by it */
    int   n   = s->rank == 0 && s->out.row ? (int)strlen(s->out.row) : 0;
    char *row = NULL;
    PetscCallMPI(MPI_Bcast(&n, 1, MPI_INT, 0, s->comm));
    PetscCall(PetscCalloc1(n + 1, &row));
    if (s->rank == 0 && n) PetscCall(PetscMemcpy(row, s->out.row, n));
    PetscCallMPI(MPI_Bcast(row, n, MPI_CHAR, 0, s->comm));
    if (n) {
      PetscCall(StringType(&stopt, (size_t)n + 1));
      PetscCall(MpsH5WriteAttr(file, "series_row", stopt, 1, row));
      MpsH5Call(H5Tclose(stopt));
    }
    PetscCall(PetscFree(row));
  }
  PetscCall(PetscOptionsGetAll(NULL, &opts));
  PetscCall(StringType(&stopt, strlen(opts) + 1));
  PetscCall(MpsH5WriteAttr(file, "options", stopt, 1, opts));
  MpsH5Call(H5Tclose(stopt));
  PetscCall(PetscFree(opts));
  PetscCall(MpsH5WriteSlice(file, "position", H5T_NATIVE_DOUBLE, nglob, off, nloc, 3, s->P.x));
  PetscCall(MpsH5WriteSlice(file, "velocity", H5T_NATIVE_DOUBLE, nglob, off, nloc, 3, s->P.v));
  PetscCall(MpsH5WriteSlice(file, "pressure", H5T_NATIVE_DOUBLE, nglob, off, nloc, 1, s->P.p));
  PetscCall(MpsH5WriteSlice(file, "kind", H5T_NATIVE_INT, nglob, off, nloc, 1, s->P.kind));
  PetscCall(MpsH5WriteSlice(file, "id", H5T_NATIVE_INT64, nglob, off, nloc, 1, s->P.id));
  if (s->P.rigid) {
    PetscCall(MpsH5WriteSlice(file, "group", H5T_NATIVE_INT, nglob, off, nloc, 1, s->P.group));
    PetscCall(MpsH5WriteSlice(file, "offset", H5T_NATIVE_DOUBLE, nglob, off, nloc, 3, s->P.r0));
    PetscCall(MpsH5WriteSlice(file, "normal", H5T_NATIVE_DOUBLE, nglob, off, nloc, 3, s->P.nrm));
  }
  PetscCall(MpsH5WriteSlice(file, "owner", H5T_NATIVE_INT, (hsize_t)ncell, 0, root ? (hsize_t)ncell : 0, 1, s->owner));
  PetscCall(PetscMalloc1(NRIGID * ng + 1, &rig));
  for (int g = 0; g < ng; g++) {
    MpsRigidPack(&s->rigid[g], &rig[NRIGID * g]);
  }
  PetscCall(MpsH5WriteSlice(file, "rigid", H5T_NATIVE_DOUBLE, (hsize_t)ng, 0, root ? (hsize_t)ng : 0, NRIGID, rig));
  PetscCall(PetscFree(rig));
  const hsize_t ns = (hsize_t)s->out.nsnap;
  PetscCall(MpsH5WriteSlice(file, "snapshot_time", H5T_NATIVE_DOUBLE, ns, 0, root ? ns : 0, 1, s->out.snap_time));
  PetscCall(MpsH5WriteSlice(file, "snapshot_count", H5T_NATIVE_INT, ns, 0, root ? ns : 0, 1, s->out.snap_count));
  MpsH5Call(H5Fflush(file, H5F_SCOPE_GLOBAL));
  MpsH5Call(H5Fclose(file));
  PetscCallMPI(MPI_Barrier(s->comm));
  { /* the series' row at this time is written out before the checkpoint exists (a restart after a kill checks for it); rank 0 alone
     * writes and renames, and every rank learns how it went, so that none is left waiting in the next step */
    char msg[PETSC_MAX_PATH_LEN + 128] = "";
    if (s->rank == 0) {
      if (s->out.series && (fflush(s->out.series) || fsync(fileno(s->out.series)))) snprintf(msg, sizeof(msg), "cannot write out series.csv before checkpoint '%s': %s", path, strerror(errno));
      else if (rename(tmp, path)) snprintf(msg, sizeof(msg), "cannot rename '%s': %s", tmp, strerror(errno));
    }
    PetscCallMPI(MPI_Bcast(msg, sizeof(msg), MPI_CHAR, 0, s->comm));
    PetscCheck(!msg[0], PETSC_COMM_SELF, PETSC_ERR_FILE_WRITE, "%s", msg);
  }
  if (s->rank == 0) {
    /* keep the last K */
    if (s->nckpt == s->ckpt_keep) {
      remove(s->ckpt_path[0]);
      for (PetscInt k = 1; k < s->nckpt; k++) PetscCall(PetscStrncpy(s->ckpt_path[k - 1], s->ckpt_path[k], sizeof(s->ckpt_path[k])));
      s->nckpt--;
    }
    PetscCall(PetscStrncpy(s->ckpt_path[s->nckpt++], path, sizeof(s->ckpt_path[0])));
  }
  PetscCall(PetscInfo(NULL, "checkpoint %s\n", path));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* An attribute of the checkpoint that must match the scene in use. */
static PetscErrorCode Match(const char *path, const char *what, double inckpt, double now)
{
  PetscFunctionBegin;
  const int digits = PetscAbsReal(inckpt - now) > 1e-9 * PetscMax(PetscAbsReal(inckpt), PetscAbsReal(now)) ? 10 : 17; /* as many as tell them apart */
  PetscCheck(inckpt == now, PETSC_COMM_SELF, PETSC_ERR_USER, "checkpoint '%s' does not match the scene: %s is %.*g in the checkpoint and %.*g now", path, what, digits, inckpt, digits, now);
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode MpsCheckpointRead(MpsSim *s, const char path[])
{
  hid_t      file, st128, ds, sp;
  int        marker, dim, ranks, ncell, ng;
  double     l0, state[NSTATE], *rig;
  char       name[128] = {0};
  hsize_t    dims[2];
  PetscErrorCode ierr;

  PetscFunctionBegin;
  PetscCall(MpsH5Open(s->comm, path, &file));
  PetscCheck(file >= 0, PETSC_COMM_SELF, PETSC_ERR_USER, "cannot read checkpoint '%s': missing, not HDF5, truncated or damaged", path);
  H5E_BEGIN_TRY { ierr = MpsH5ReadAttr(file, path, "mpsfloat_checkpoint", H5T_NATIVE_INT, 1, &marker); }
  H5E_END_TRY;
  PetscCheck(!ierr, PETSC_COMM_SELF, PETSC_ERR_USER, "'%s' is not an mpsfloat checkpoint", path);
  PetscCall(MpsH5ReadAttr(file, path, "state", H5T_NATIVE_DOUBLE, NSTATE, state));
  PetscCall(MpsH5ReadAttr(file, path, "dimension", H5T_NATIVE_INT, 1, &dim));
  PetscCall(MpsH5ReadAttr(file, path, "spacing", H5T_NATIVE_DOUBLE, 1, &l0));
  PetscCall(MpsH5ReadAttr(file, path, "ranks", H5T_NATIVE_INT, 1, &ranks));
  PetscCall(MpsH5ReadAttr(file, path, "ncell", H5T_NATIVE_INT, 1, &ncell));
  PetscCall(MpsH5ReadAttr(file, path, "ngroup", H5T_NATIVE_INT, 1, &ng));
  PetscCall(StringType(&st128, sizeof(name)));
  PetscCall(MpsH5ReadAttr(file, path, "scene", st128, 1, name));
  MpsH5Call(H5Tclose(st128));
  PetscCheck(!strcmp(name, s->scene.name), PETSC_COMM_SELF, PETSC_ERR_USER, "checkpoint '%s' was written for scene '%s', not '%s'", path, name, s->scene.name);
  { /* the series row the checkpoint's run wrote at its time (none in a checkpoint older than this check) */
    htri_t has;
    H5E_BEGIN_TRY { has = H5Aexists(file, "series_row"); }
    H5E_END_TRY;
    PetscCheck(has >= 0, PETSC_COMM_SELF, PETSC_ERR_USER, "checkpoint '%s' is damaged: its attributes cannot be read", path);
    if (has) {
      hid_t  at, ty;
      size_t n = 0;
      int    fixed;
      MpsH5Call(at = H5Aopen(file, "series_row", H5P_DEFAULT));
      MpsH5Call(ty = H5Aget_type(at));
      fixed = H5Tget_class(ty) == H5T_STRING && H5Tis_variable_str(ty) == 0;
      if (fixed) n = H5Tget_size(ty);
      MpsH5Call(H5Tclose(ty));
      MpsH5Call(H5Aclose(at));
      PetscCheck(fixed && n > 1 && n < (size_t)1 << 24, PETSC_COMM_SELF, PETSC_ERR_USER, "checkpoint '%s' is damaged: its series row is not a string of a row's size", path);
      s->out.row = (char *)calloc(n + 1, 1);
      PetscCheck(s->out.row, PETSC_COMM_SELF, PETSC_ERR_MEM, "checkpoint '%s': no memory for its series row", path);
      PetscCall(StringType(&st128, n));
      PetscCall(MpsH5ReadAttr(file, path, "series_row", st128, 1, s->out.row));
      MpsH5Call(H5Tclose(st128));
    }
  }
  PetscCall(Match(path, "key 'dimension'", dim, (double)s->scene.dim));
  PetscCall(Match(path, "key 'spacing'", l0, (double)s->scene.l0));
  PetscCall(Match(path, "the number of cells", ncell, (double)s->grid.ncell));
  PetscCall(Match(path, "the number of bodies and moving walls", ng, (double)s->ngroup));
  PetscCall(Match(path, "the particle count", state[10], (double)s->nglobal0));

  H5E_BEGIN_TRY { ds = H5Dopen2(file, "position", H5P_DEFAULT); }
  H5E_END_TRY;
  PetscCheck(ds >= 0, PETSC_COMM_SELF, PETSC_ERR_USER, "checkpoint '%s': dataset 'position' missing (damaged)", path);
  MpsH5Call(sp = H5Dget_space(ds));
  MpsH5Call(H5Sget_simple_extent_dims(sp, dims, NULL));
  MpsH5Call(H5Sclose(sp));
  MpsH5Call(H5Dclose(ds));
  const hsize_t n = dims[0], off = n * (hsize_t)s->rank / (hsize_t)s->size, nloc = n * (hsize_t)(s->rank + 1) / (hsize_t)s->size - off;
  MpsParticles *P = &s->P;
  P->nown = P->nghost = 0;
  PetscCall(MpsParticlesReserve(P, (PetscInt)nloc + 1));
  PetscCall(MpsH5ReadSlice(file, path, "position", H5T_NATIVE_DOUBLE, n, off, nloc, 3, P->x));
  PetscCall(MpsH5ReadSlice(file, path, "velocity", H5T_NATIVE_DOUBLE, n, off, nloc, 3, P->v));
  PetscCall(MpsH5ReadSlice(file, path, "pressure", H5T_NATIVE_DOUBLE, n, off, nloc, 1, P->p));
  PetscCall(MpsH5ReadSlice(file, path, "kind", H5T_NATIVE_INT, n, off, nloc, 1, P->kind));
  PetscCall(MpsH5ReadSlice(file, path, "id", H5T_NATIVE_INT64, n, off, nloc, 1, P->id));
  if (P->rigid) {
    PetscCall(MpsH5ReadSlice(file, path, "group", H5T_NATIVE_INT, n, off, nloc, 1, P->group));
    PetscCall(MpsH5ReadSlice(file, path, "offset", H5T_NATIVE_DOUBLE, n, off, nloc, 3, P->r0));
    PetscCall(MpsH5ReadSlice(file, path, "normal", H5T_NATIVE_DOUBLE, n, off, nloc, 3, P->nrm));
  }
  P->nown = (PetscInt)nloc;
  { /* values that would index arrays or poison the run: each rank checks its slice, all stop together */
    PetscInt bad = (double)n != state[10] ? 1 : !(state[7] >= 0 && state[7] < 1e8 && state[7] == PetscFloorReal(state[7])) ? 2 : 0;
    for (PetscInt i = 0; i < P->nown && !bad; i++) {
      if (P->kind[i] < MPS_FLUID || P->kind[i] > MPS_DUMMY) bad = 3;
      else if (P->rigid && (P->group[i] < -1 || P->group[i] >= ng)) bad = 4;
      for (int d = 0; d < 3 && !bad; d++)
        if (!isfinite(P->x[3 * i + d]) || !isfinite(P->v[3 * i + d])) bad = 5;
    }
    const char *why[] = {"", "its particle arrays do not hold its particle count", "its snapshot count is not a count", "a particle's kind is out of range", "a particle's body or wall group is out of range", "a position or velocity is not finite"};
    PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, &bad, 1, MPIU_INT, MPI_MAX, s->comm));
    PetscCheck(!bad, PETSC_COMM_SELF, PETSC_ERR_USER, "checkpoint '%s' is damaged: %s", path, why[bad]);
  }
  for (PetscInt i = 0; i < P->nown; i++) {
    P->n[i]    = 0;
    P->flag[i] = MPS_INNER;
    P->gidx[i] = -1;
  }
  /* the same rank count continues on the same partition: identical results */
  s->same_partition = (PetscBool)(ranks == s->size);
  if (s->same_partition) PetscCall(MpsH5ReadSlice(file, path, "owner", H5T_NATIVE_INT, (hsize_t)ncell, 0, (hsize_t)ncell, 1, s->owner));
  PetscCall(PetscMalloc1(NRIGID * ng + 1, &rig));
  PetscCall(MpsH5ReadSlice(file, path, "rigid", H5T_NATIVE_DOUBLE, (hsize_t)ng, 0, (hsize_t)ng, NRIGID, rig));
  for (int g = 0; g < ng; g++) {
    MpsRigidUnpack(&rig[NRIGID * g], &s->rigid[g]);
  }
  PetscCall(PetscFree(rig));
  s->out.nsnap    = (PetscInt)state[7];
  s->out.snap_cap = s->out.nsnap + 16;
  PetscCall(PetscRealloc(sizeof(PetscReal) * s->out.snap_cap, &s->out.snap_time));
  PetscCall(PetscRealloc(sizeof(PetscInt) * s->out.snap_cap, &s->out.snap_count));
  PetscCall(MpsH5ReadSlice(file, path, "snapshot_time", H5T_NATIVE_DOUBLE, (hsize_t)s->out.nsnap, 0, (hsize_t)s->out.nsnap, 1, s->out.snap_time));
  PetscCall(MpsH5ReadSlice(file, path, "snapshot_count", H5T_NATIVE_INT, (hsize_t)s->out.nsnap, 0, (hsize_t)s->out.nsnap, 1, s->out.snap_count));
  MpsH5Call(H5Fclose(file));
  s->t          = state[0];
  s->dt         = state[1];
  s->t_out      = state[2];
  s->t_ckpt     = state[3];
  s->pstep      = (PetscInt64)state[4];
  s->total_its  = (PetscInt64)state[5];
  s->step       = (PetscInt)state[6];
  s->nrebalance = (PetscInt)state[8];
  s->halo.lost  = (PetscInt)state[9];
  s->noise      = state[11]; /* the noise's running mean goes on where it was: a restarted run stops when the straight one would */
  s->noise_avg  = state[12];
  s->noise_max  = state[13];
  s->noise_tmax = state[14];
  s->zero       = state[15];
  s->zero_avg   = state[16];
  s->zero_max   = state[17];
  s->restarted  = PETSC_TRUE;
  PetscFunctionReturn(PETSC_SUCCESS);
}
