#include <dirent.h>
#include <errno.h>
#include <sys/stat.h>
#include <unistd.h>
#include "mps_h5.h"
#include <petscviewer.h>
#include "mps_output.h"

static const char *earlier[] = {"summary.json", "series.csv", "particles.xmf", "options.txt", "options_restart.txt", "series.csv.tmp", "particles.xmf.tmp", "summary.json.tmp"};

/* A file of an earlier run numbered by the run (snapshots, checkpoints). */
static PetscBool Numbered(const char *name)
{
  const char *pre[] = {"snap_", "checkpoint_"};
  for (size_t i = 0; i < sizeof(pre) / sizeof(pre[0]); i++) {
    const size_t n = strlen(pre[i]), l = strlen(name);
    if (!strncmp(name, pre[i], n) && ((l > n + 3 && !strcmp(name + l - 3, ".h5")) || (l > n + 7 && !strcmp(name + l - 7, ".h5.tmp")))) return PETSC_TRUE; /* .tmp: one a kill left half written */
  }
  return PETSC_FALSE;
}

static int MkdirP(const char *dir)
{
  char   buf[PETSC_MAX_PATH_LEN];
  size_t n = strlen(dir);
  if (n >= sizeof(buf)) return ENAMETOOLONG;
  memcpy(buf, dir, n + 1);
  for (size_t i = 1; i <= n; i++)
    if (buf[i] == '/' || buf[i] == 0) {
      const char c = buf[i];
      buf[i]       = 0;
      if (mkdir(buf, 0775) && errno != EEXIST) return errno;
      buf[i] = c;
    }
  return 0;
}

/* series.csv's header line, with its newline, as this scene writes it (a
 * stream: its length grows with the probes and bodies; free() it). */
static char *HeaderText(const MpsScene *sc)
{
  char  *txt = NULL;
  size_t len = 0;
  FILE  *f   = open_memstream(&txt, &len);
  if (!f) return NULL;
  fprintf(f, "t,dt,ksp_its,ksp_rnorm,n_particles%s", sc->noise_limit > 0 ? ",p_noise,p_zero" : "");
  for (PetscInt q = 0; q < sc->nprobe; q++) {
    const char *suffix[] = {"_p", "_eta", "_x", "_energy", "_kinetic"};
    fprintf(f, ",%s%s", sc->probe[q].name, suffix[sc->probe[q].type]);
  }
  for (PetscInt b = 0; b < sc->nbody; b++) {
    const char *n = sc->body[b].name;
    if (sc->dim == 3) fprintf(f, ",%s_x,%s_y,%s_z,%s_roll,%s_pitch,%s_yaw,%s_fx,%s_fy,%s_fz,%s_mx,%s_my,%s_mz", n, n, n, n, n, n, n, n, n, n, n, n);
    else fprintf(f, ",%s_x,%s_z,%s_roll,%s_fx,%s_fz,%s_m,%s_contact_fx,%s_contact_fz,%s_contact_m", n, n, n, n, n, n, n, n, n);
  }
  fprintf(f, "\n");
  fclose(f);
  return txt;
}

PetscErrorCode MpsOutputCheckColumns(const MpsScene *sc)
{
  char *txt = HeaderText(sc), *save = NULL, **col;
  PetscInt n = 0;

  PetscFunctionBegin;
  PetscCheck(txt, PETSC_COMM_SELF, PETSC_ERR_MEM, "cannot build series.csv's header");
  txt[strcspn(txt, "\n")] = 0;
  PetscCall(PetscMalloc1(strlen(txt) / 2 + 2, &col));
  for (char *tok = strtok_r(txt, ",", &save); tok; tok = strtok_r(NULL, ",", &save)) {
    for (PetscInt j = 0; j < n; j++)
      if (!strcmp(col[j], tok)) {
        char msg[256];
        PetscCall(PetscSNPrintf(msg, sizeof(msg), "scene '%s': series.csv would hold column '%s' twice: the names of two probes or bodies make it with their columns' suffixes (keys probes_#_name, bodies_#_name); rename one", sc->file, tok));
        PetscCall(PetscFree(col));
        free(txt);
        SETERRQ(PETSC_COMM_SELF, PETSC_ERR_USER, "%s", msg);
      }
    col[n++] = tok;
  }
  PetscCall(PetscFree(col));
  free(txt);
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The checkpoint's time as its series row printed it. */
static double RowTime(PetscReal t)
{
  char tstr[32];
  snprintf(tstr, sizeof(tstr), "%.10g", (double)t);
  return strtod(tstr, NULL);
}

/* The series a restart at time t would continue must be the one its run
 * wrote: the columns this scene writes, and a row at the checkpoint's time
 * (another run's rows after it would be cut, and its snapshots overwritten). */
static void ResumeCheck(const char *path, const MpsScene *sc, PetscReal t, const char *want_row, char *msg, size_t len)
{
  char  *want = HeaderText(sc), *line = NULL;
  size_t cap  = 0;
  FILE  *in   = fopen(path, "r");
  int    row = 0, same = 0;
  if (!want || !in) snprintf(msg, len, "cannot read '%s': %s", path, strerror(errno));
  else if (getline(&line, &cap, in) <= 0 || strcmp(line, want))
    snprintf(msg, len, "cannot restart into '%s': its columns are not those this scene writes (a probe or body added or removed, or pressure_noise_limit switched on or off, since the checkpoint?)", path);
  else {
    const double tc = RowTime(t);
    while (!same && getline(&line, &cap, in) > 0)
      if (strtod(line, NULL) == tc) {
        row  = 1;
        same = !want_row || !strcmp(line, want_row);
      }
    if (!row) snprintf(msg, len, "cannot restart into '%s': it has no row at the checkpoint's time t = %.10g s, so it holds another run's series (restart into the output directory of the run that wrote the checkpoint)", path, (double)t);
    else if (!same) snprintf(msg, len, "cannot restart into '%s': its row at the checkpoint's time t = %.10g s is not the checkpoint's: another run of the same scene and steps wrote it (restart into the output directory of the run that wrote the checkpoint)", path, (double)t);
  }
  if (in) fclose(in);
  free(line);
  free(want);
}

/* Rank 0 prepares the directory; every rank learns the verdict. */
static void Prepare(const char *dir, PetscBool overwrite, PetscBool resume, const MpsScene *sc, PetscReal t, const char *row, char *msg, size_t len)
{
  char path[PETSC_MAX_PATH_LEN + 64];
  msg[0] = 0;
  if (resume) { /* a restart continues the run that is there, and only that one */
    snprintf(path, sizeof(path), "%s/series.csv", dir);
    if (access(path, W_OK)) snprintf(msg, len, "cannot restart into '%s': no writable series.csv of the earlier run there", dir);
    else if (access(dir, W_OK | X_OK)) snprintf(msg, len, "cannot restart into '%s': the directory is not writable (the restart writes its options, snapshots and a new series there)", dir);
    else ResumeCheck(path, sc, t, row, msg, len);
    return;
  }
  for (size_t i = 0; i < sizeof(earlier) / sizeof(earlier[0]); i++) {
    snprintf(path, sizeof(path), "%s/%s", dir, earlier[i]);
    if (access(path, F_OK) == 0 && !overwrite) {
      snprintf(msg, len, "output directory '%s' holds an earlier run (%s); choose another directory or pass -overwrite", dir, earlier[i]);
      return;
    }
  }
  DIR *dp = opendir(dir);
  for (struct dirent *e; dp && !overwrite && (e = readdir(dp));)
    if (Numbered(e->d_name)) {
      snprintf(msg, len, "output directory '%s' holds an earlier run (%s); choose another directory or pass -overwrite", dir, e->d_name);
      break;
    }
  if (dp) closedir(dp);
  if (msg[0]) return;
  int err = MkdirP(dir);
  if (err) {
    snprintf(msg, len, "cannot create output directory '%s': %s", dir, strerror(err));
    return;
  }
  snprintf(path, sizeof(path), "%s/.mpsfloat_write_test", dir);
  FILE *fp = fopen(path, "w");
  if (!fp) {
    snprintf(msg, len, "cannot write in output directory '%s': %s", dir, strerror(errno));
    return;
  }
  fclose(fp);
  remove(path);
  if (overwrite) { /* never mix two runs: drop what the earlier one left */
    for (size_t i = 0; i < sizeof(earlier) / sizeof(earlier[0]); i++) {
      snprintf(path, sizeof(path), "%s/%s", dir, earlier[i]);
      remove(path);
    }
    for (size_t removed = 1; removed;) { /* the snapshots and the checkpoints, which a restart could otherwise take for this run's;
                                           names are read first and removed after, a batch at a time, not while the directory is read */
      char  *name[256];
      size_t n = 0;
      DIR   *d = opendir(dir);
      for (struct dirent *e; d && n < 256 && (e = readdir(d));)
        if (Numbered(e->d_name) && (name[n] = strdup(e->d_name))) n++;
      if (d) closedir(d);
      removed = 0;
      for (size_t k = 0; k < n; k++) {
        snprintf(path, sizeof(path), "%s/%s", dir, name[k]);
        if (!remove(path)) removed++;
        else if (!msg[0]) snprintf(msg, len, "cannot remove the earlier run's '%s' (-overwrite): %s", path, strerror(errno));
        free(name[k]);
      }
      if (msg[0]) return;
    }
  }
}

PetscErrorCode MpsOutputCreate(MPI_Comm comm, const char dir[], PetscBool overwrite, PetscBool resume, const MpsScene *sc, PetscReal t, MpsOutput *o)
{
  PetscMPIInt rank;
  char        msg[PETSC_MAX_PATH_LEN + 512], path[PETSC_MAX_PATH_LEN + 32];
  PetscViewer v;
  MpsOutput   kept;

  PetscFunctionBegin;
  if (resume) kept = *o;
  PetscCall(PetscMemzero(o, sizeof(*o)));
  if (resume) { /* what the checkpoint brought */
    o->nsnap      = kept.nsnap;
    o->snap_cap   = kept.snap_cap;
    o->snap_time  = kept.snap_time;
    o->snap_count = kept.snap_count;
    o->row        = kept.row;
  }
  o->comm = comm;
  PetscCall(PetscStrncpy(o->dir, dir, sizeof(o->dir)));
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  if (rank == 0) Prepare(dir, overwrite, resume, sc, t, o->row, msg, sizeof(msg));
  PetscCallMPI(MPI_Bcast(msg, sizeof(msg), MPI_CHAR, 0, comm));
  PetscCheck(!msg[0], PETSC_COMM_SELF, PETSC_ERR_FILE_WRITE, "%s", msg);
  PetscCall(PetscSNPrintf(path, sizeof(path), "%s/%s", dir, resume ? "options_restart.txt" : "options.txt"));
  PetscCall(PetscViewerASCIIOpen(comm, path, &v));
  PetscCall(PetscOptionsView(NULL, v));
  PetscCall(PetscViewerDestroy(&v));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode MpsOutputSeriesHeader(MpsOutput *o, const MpsScene *sc)
{
  PetscMPIInt rank;
  char        path[PETSC_MAX_PATH_LEN + 32], *txt;

  PetscFunctionBegin;
  PetscCallMPI(MPI_Comm_rank(o->comm, &rank));
  if (rank) PetscFunctionReturn(PETSC_SUCCESS);
  PetscCall(PetscSNPrintf(path, sizeof(path), "%s/series.csv", o->dir));
  o->series = fopen(path, "w");
  PetscCheck(o->series, PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "cannot write '%s': %s", path, strerror(errno));
  txt = HeaderText(sc);
  PetscCheck(txt, PETSC_COMM_SELF, PETSC_ERR_MEM, "cannot build the header of '%s'", path);
  fputs(txt, o->series);
  free(txt);
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode MpsOutputSeriesResume(MpsOutput *o, PetscReal t)
{
  PetscMPIInt rank;
  char        path[PETSC_MAX_PATH_LEN + 32], tmp[PETSC_MAX_PATH_LEN + 40], *line = NULL;
  size_t      cap = 0;
  FILE       *in, *out;

  PetscFunctionBegin;
  PetscCallMPI(MPI_Comm_rank(o->comm, &rank));
  if (rank) PetscFunctionReturn(PETSC_SUCCESS);
  PetscCall(PetscSNPrintf(path, sizeof(path), "%s/series.csv", o->dir));
  PetscCall(PetscSNPrintf(tmp, sizeof(tmp), "%s.tmp", path));
  in = fopen(path, "r");
  PetscCheck(in, PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "cannot read '%s': %s", path, strerror(errno));
  out = fopen(tmp, "w");
  PetscCheck(out, PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "cannot write '%s': %s", tmp, strerror(errno));
  { /* the rows written after the checkpoint go */
    const double tlast = RowTime(t);
    for (int first = 1; getline(&line, &cap, in) > 0; first = 0)
      if (first || strtod(line, NULL) <= tlast) fputs(line, out);
  }
  free(line);
  fclose(in);
  fclose(out);
  PetscCheck(!rename(tmp, path), PETSC_COMM_SELF, PETSC_ERR_FILE_WRITE, "cannot rename '%s': %s", tmp, strerror(errno));
  o->series = fopen(path, "a");
  PetscCheck(o->series, PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "cannot append to '%s': %s", path, strerror(errno));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode MpsOutputSeriesRow(MpsOutput *o, PetscReal t, PetscReal dt, PetscInt its, PetscReal rnorm, PetscInt64 np, PetscInt nv, const PetscReal v[])
{
  char  *txt = NULL;
  size_t len = 0;
  FILE  *f;

  PetscFunctionBegin;
  if (!o->series) PetscFunctionReturn(PETSC_SUCCESS);
  f = open_memstream(&txt, &len);
  PetscCheck(f, PETSC_COMM_SELF, PETSC_ERR_MEM, "cannot build a row of '%s/series.csv'", o->dir);
  fprintf(f, "%.10g,%.6g,%" PetscInt_FMT ",%.6g,%" PetscInt64_FMT, (double)t, (double)dt, its, (double)rnorm, np);
  for (PetscInt q = 0; q < nv; q++) fprintf(f, ",%.8g", (double)v[q]);
  fprintf(f, "\n");
  fclose(f);
  fputs(txt, o->series);
  free(o->row);
  o->row = txt;
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode WriteXdmf(MpsOutput *o)
{
  char  path[PETSC_MAX_PATH_LEN + 32], tmp[PETSC_MAX_PATH_LEN + 40];
  FILE *fp;

  PetscFunctionBegin;
  PetscCall(PetscSNPrintf(path, sizeof(path), "%s/particles.xmf", o->dir));
  PetscCall(PetscSNPrintf(tmp, sizeof(tmp), "%s.tmp", path));
  fp = fopen(tmp, "w");
  PetscCheck(fp, PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "cannot write '%s': %s", tmp, strerror(errno));
  fprintf(fp, "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n <Domain>\n  <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n");
  for (PetscInt s = 0; s < o->nsnap; s++) {
    const long long n = (long long)o->snap_count[s];
    char            f[32];
    snprintf(f, sizeof(f), "snap_%05d.h5", (int)s);
    fprintf(fp, "   <Grid Name=\"step\" GridType=\"Uniform\">\n    <Time Value=\"%.9g\"/>\n", (double)o->snap_time[s]);
    fprintf(fp, "    <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"%lld\" NodesPerElement=\"1\"/>\n", n);
    fprintf(fp, "    <Geometry GeometryType=\"XYZ\"><DataItem Dimensions=\"%lld 3\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">%s:/position</DataItem></Geometry>\n", n, f);
    fprintf(fp, "    <Attribute Name=\"velocity\" AttributeType=\"Vector\" Center=\"Node\"><DataItem Dimensions=\"%lld 3\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">%s:/velocity</DataItem></Attribute>\n", n, f);
    const char *sc[][3] = {{"pressure", "Float", "8"}, {"number_density", "Float", "8"}, {"kind", "Int", "4"}, {"id", "Int", "8"}, {"rank", "Int", "4"}};
    for (int a = 0; a < 5; a++)
      fprintf(fp, "    <Attribute Name=\"%s\" AttributeType=\"Scalar\" Center=\"Node\"><DataItem Dimensions=\"%lld\" NumberType=\"%s\" Precision=\"%s\" Format=\"HDF\">%s:/%s</DataItem></Attribute>\n", sc[a][0], n, sc[a][1], sc[a][2], f, sc[a][0]);
    fprintf(fp, "   </Grid>\n");
  }
  fprintf(fp, "  </Grid>\n </Domain>\n</Xdmf>\n");
  fclose(fp);
  PetscCheck(!rename(tmp, path), PETSC_COMM_SELF, PETSC_ERR_FILE_WRITE, "cannot rename '%s': %s", tmp, strerror(errno));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode MpsOutputSnapshot(MpsOutput *o, const MpsScene *sc, const MpsParticles *P, PetscReal t)
{
  PetscMPIInt rank;
  PetscInt64  nloc = P->nown, off = 0, nglob = 0;
  char        path[PETSC_MAX_PATH_LEN + 32], tmp[PETSC_MAX_PATH_LEN + 40];
  hid_t       file;
  int        *rk;

  PetscFunctionBegin;
  (void)sc;
  PetscCallMPI(MPI_Comm_rank(o->comm, &rank));
  PetscCallMPI(MPI_Exscan(&nloc, &off, 1, MPIU_INT64, MPI_SUM, o->comm));
  if (rank == 0) off = 0;
  PetscCall(MPIU_Allreduce(&nloc, &nglob, 1, MPIU_INT64, MPI_SUM, o->comm));
  PetscCall(PetscSNPrintf(path, sizeof(path), "%s/snap_%05d.h5", o->dir, (int)o->nsnap));
  PetscCall(PetscSNPrintf(tmp, sizeof(tmp), "%s.tmp", path));
  const double t0 = MPI_Wtime();
  PetscCall(MpsH5Create(o->comm, tmp, &file));
  PetscCall(PetscMalloc1(nloc + 1, &rk));
  for (PetscInt64 i = 0; i < nloc; i++) rk[i] = rank;
  PetscCall(MpsH5WriteSlice(file, "position", H5T_NATIVE_DOUBLE, nglob, off, nloc, 3, P->x));
  PetscCall(MpsH5WriteSlice(file, "velocity", H5T_NATIVE_DOUBLE, nglob, off, nloc, 3, P->v));
  PetscCall(MpsH5WriteSlice(file, "pressure", H5T_NATIVE_DOUBLE, nglob, off, nloc, 1, P->p));
  PetscCall(MpsH5WriteSlice(file, "number_density", H5T_NATIVE_DOUBLE, nglob, off, nloc, 1, P->n));
  PetscCall(MpsH5WriteSlice(file, "kind", H5T_NATIVE_INT, nglob, off, nloc, 1, P->kind));
  PetscCall(MpsH5WriteSlice(file, "id", H5T_NATIVE_INT64, nglob, off, nloc, 1, P->id));
  PetscCall(MpsH5WriteSlice(file, "rank", H5T_NATIVE_INT, nglob, off, nloc, 1, rk));
  PetscCall(PetscFree(rk));
  {
    const double tt = (double)t;
    PetscCall(MpsH5WriteAttr(file, "time", H5T_NATIVE_DOUBLE, 1, &tt));
  }
  MpsH5Call(H5Fclose(file));
  PetscCallMPI(MPI_Barrier(o->comm));
  o->snap_seconds += MPI_Wtime() - t0;
  o->snap_bytes += (double)nglob * (8 * 8 + 2 * 4 + 8); /* 8 doubles, 2 ints, an int64 per particle */
  if (o->nsnap == o->snap_cap) {
    o->snap_cap = 2 * o->snap_cap + 16;
    PetscCall(PetscRealloc(sizeof(PetscReal) * o->snap_cap, &o->snap_time));
    PetscCall(PetscRealloc(sizeof(PetscInt) * o->snap_cap, &o->snap_count));
  }
  o->snap_time[o->nsnap]  = t;
  o->snap_count[o->nsnap] = (PetscInt)nglob;
  o->nsnap++;
  if (rank == 0) { /* the XDMF index names complete snapshots only */
    PetscCheck(!rename(tmp, path), PETSC_COMM_SELF, PETSC_ERR_FILE_WRITE, "cannot rename '%s': %s", tmp, strerror(errno));
    PetscCall(WriteXdmf(o));
    if (o->series) fflush(o->series);
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode MpsOutputDestroy(MpsOutput *o)
{
  PetscFunctionBegin;
  if (o->series) fclose(o->series);
  o->series = NULL;
  free(o->row);
  o->row = NULL;
  PetscCall(PetscFree(o->snap_time));
  PetscCall(PetscFree(o->snap_count));
  PetscFunctionReturn(PETSC_SUCCESS);
}
