#include <ctype.h>
#include <errno.h>
#include <sys/stat.h>
#include <yaml.h>
#include "mps_scene.h"
#include "mps_rigid.h"

/* ---------- schema ---------- */

typedef enum { T_INT, T_REAL, T_BOOL, T_STRING, T_REALS, T_CHOICE } KeyType;

typedef struct {
  const char *key; /* '#' stands for a list index */
  KeyType     type;
  const char *def; /* NULL: required */
  const char *choices;
  const char *help;
} KeySpec;

static const KeySpec schema[] = {
  {"name", T_STRING, "scene", NULL, "scene name, used in output metadata"},
  {"description", T_STRING, "", NULL, "free text"},
  {"dimension", T_INT, NULL, NULL, "2 or 3; the last axis is vertical"},
  {"spacing", T_REAL, NULL, NULL, "initial particle spacing l0 [m]"},
  {"density", T_REAL, "1000", NULL, "fluid density [kg/m^3]"},
  {"gravity", T_REALS, "auto", NULL, "gravity vector [m/s^2] (auto: -9.81 along the last axis)"},
  {"viscosity", T_REAL, "0", NULL, "kinematic viscosity [m^2/s]; 0 switches the viscous term off"},
  {"end_time", T_REAL, NULL, NULL, "simulated end time [s]"},
  {"output_interval", T_REAL, "0.05", NULL, "simulated time between snapshots [s]"},
  {"courant", T_REAL, "0.2", NULL, "Courant number u_max dt / l0 of the adaptive time step"},
  {"signal_speed", T_REAL, "0", NULL, "a speed the pressure response must outrun [m/s]: dt <= courant l0 / signal_speed (the relaxed source makes the water compressible, its sound speed ~ l0/dt; waves need it well above their celerity); 0 = off"},
  {"dt_max", T_REAL, "1e-3", NULL, "largest time step [s]"},
  {"radius_n", T_REAL, "2.1", NULL, "influence radius of number density and gradient [l0]"},
  {"radius_lap", T_REAL, "3.1", NULL, "influence radius of the Laplacian [l0]"},
  {"surface_beta", T_REAL, "0.97", NULL, "free surface where n* < beta n0 ..."},
  {"surface_count_ratio", T_REAL, "0.85", NULL, "... and neighbour count < ratio * full count"},
  {"collision_distance", T_REAL, "0.5", NULL, "collision model acts on pairs closer than this [l0]; 0 = off"},
  {"collision_distance_wall", T_STRING, "auto", NULL, "the collision model's distance between a fluid particle and a wall or body particle [l0] (auto: collision_distance); 0 = off for such pairs"},
  {"collision_restitution", T_REAL, "0.2", NULL, "coefficient of restitution of the collision model"},
  {"compressibility", T_REAL, "4.5e-10", NULL, "artificial compressibility of the PPE [1/Pa] (Ikeda et al. 2001); keeps a closed tank solvable"},
  {"ppe_reuse", T_INT, "10", NULL, "steps a pressure preconditioner (GAMG hierarchy) may be kept while the particles it was built for stay on their ranks; 0 = a new one each step"},
  {"ppe_reuse_growth", T_REAL, "1.5", NULL, "build a new preconditioner once a solve needs more than this times the iterations of the first solve with the kept one"},
  {"halo_slack", T_REAL, "1", NULL, "while a preconditioner is kept (more than one rank), how far a particle may stray outside its rank's cells before it migrates, in cell sizes (the largest influence radius) from 0 to 1; the ghost layer is 1 + halo_slack cells deep"},
  {"clamp_negative_pressure", T_BOOL, "true", NULL, "set negative pressures to zero after the solve"},
  {"source", T_CHOICE, "standard", "standard|mixed|hs|ecs", "PPE source: number density (standard), mixed with velocity divergence (Tanaka & Masunaga 2010), higher-order Dn/Dt (hs, Khayyer & Gotoh 2009) or hs with error compensation (ecs, Khayyer & Gotoh 2011)"},
  {"source_relaxation", T_REAL, "0.2", NULL, "relaxation factor of the number-density source (0.2 as in Koshizuka's MPS codes)"},
  {"source_relaxation_dt", T_REAL, "0", NULL, "standard source: the step [s] source_relaxation applies at; a shorter step scales the factor by dt/source_relaxation_dt, so that the number-density error relaxes at a fixed rate per unit time, not per step, and a step shortened by a splash raises the pressure noise as 1/dt, not 1/dt^2 (docs/numerics.md); 0 = the factor at every step"},
  {"mixed_gamma", T_REAL, "0.01", NULL, "weight of the number-density term in the mixed source"},
  {"gradient", T_CHOICE, "standard", "standard|symmetric|corrected", "pressure gradient: standard (K&O 1996, P_j - min P), symmetric (P_i + P_j: momentum-conserving, in the spirit of Khayyer & Gotoh's CMPS 2008) or corrected (the standard one times the inverse of the neighbourhood's moment matrix: exact for a linear P on any neighbourhood, Khayyer & Gotoh 2011; docs/pressure_bias.md)"},
  {"surface_pressure", T_CHOICE, "zero", "zero|hydrostatic", "Dirichlet value of free-surface fluid particles: zero (K&O 1996), or the hydrostatic pressure of the half spacing between the particle and the surface, rho g.n l0/2 with n the surface's inward normal (0 where gravity points out of the water; docs/pressure_bias.md)"},
  {"laplacian", T_CHOICE, "standard", "standard|hl", "PPE Laplacian: standard (K&O 1996) or higher-order (hl, Khayyer & Gotoh 2010)"},
  {"body_pressure", T_CHOICE, "fluid", "fluid|wall", "pressure on rigid surfaces for their force: taken from the fluid next to them and moved hydrostatically to the surface (fluid; docs/bodies.md), or the wall particles' own PPE pressure (wall, the paper's eq. 10 as printed)"},
  {"shifting", T_REAL, "0", NULL, "particle shifting coefficient C of inner fluid (Xu et al. 2009; 0 = off)"},
  {"rebalance_threshold", T_REAL, "1.2", NULL, "repartition with METIS when max/mean load exceeds this"},
  {"rebalance_every", T_INT, "20", NULL, "steps between load-imbalance checks"},
  {"max_speed", T_REAL, "100", NULL, "stop with a diagnosis when a particle is faster than this [m/s]"},
  {"headroom", T_REAL, "3", NULL, "room above the scene for splashes, in heights of the scene; a particle beyond it stops the run"},
  {"min_distance", T_REAL, "0.05", NULL, "stop with a diagnosis when two particles come closer than this [l0]"},
  {"max_density_ratio", T_REAL, "3", NULL, "stop with a diagnosis when a number density exceeds this times n0"},
  {"pressure_noise_limit", T_REAL, "0", NULL, "stop with a diagnosis when the pressure noise (series column p_noise: rms of P_i less its neighbours' mean over inner fluid, in rho g l0), averaged over 0.02 s, exceeds this; 0 = off: neither measured nor written"},
  {"wall_clamp", T_CHOICE, "auto", "auto|on|off", "put fluid that crossed the surface of a wall or a solid body back on it (auto: in 3D, where particles slip between the wall's particles at the waterline, and in 2D where a wall or solid body has a polygon edge off the lattice's axes, whose staircase of particles has gaps as wide)"},
  {"leak_check", T_BOOL, "true", NULL, "stop with a diagnosis when fluid has gone through a wall or a solid body"},
  {"contact", T_BOOL, "true", NULL, "contact of bodies with walls and each other (only scenes with bodies pay for it)"},
  {"contact_stiffness", T_REAL, "1", NULL, "contact stiffness as a multiple of m_p (0.5/dt_max)^2, m_p the body's mass per surface particle"},
  {"contact_damping", T_REAL, "0.5", NULL, "damping ratio of the contact dashpot"},
  {"contact_gap", T_REAL, "0.1", NULL, "contact begins at this gap between the surfaces [l0]"},
  {"contact_friction", T_REAL, "0.3", NULL, "Coulomb friction coefficient of contacts"},
  {"fluid_#_min", T_REALS, NULL, NULL, "fluid block: lower corner [m]"},
  {"fluid_#_max", T_REALS, NULL, NULL, "fluid block: upper corner [m]"},
  {"walls_#_type", T_CHOICE, NULL, "tank|box|polygon", "wall kind: tank (container around min..max), box (solid block), polygon (2D solid)"},
  {"walls_#_min", T_REALS, NULL, NULL, "tank interior / box: lower corner [m]"},
  {"walls_#_max", T_REALS, NULL, NULL, "tank interior / box: upper corner [m]"},
  {"walls_#_vertices", T_REALS, NULL, NULL, "polygon vertices, counter-clockwise [[x,y],...] [m]"},
  {"walls_#_wall_layers", T_INT, "1", NULL, "layers of wall particles (in the PPE)"},
  {"walls_#_dummy_layers", T_INT, "3", NULL, "layers of dummy particles (number density only)"},
  {"walls_#_open_top", T_BOOL, "true", NULL, "tank without a lid"},
  {"walls_#_motion", T_CHOICE, "none", "none|sway|heave|roll|piston|series", "prescribed motion of this wall; piston: a wave maker driven for a target wave height; series: a time series from a CSV file"},
  {"walls_#_series_file", T_STRING, "", NULL, "series: CSV file of rows t, q (q: displacement [m], roll: angle [deg]); relative to the scene file"},
  {"walls_#_series_dof", T_CHOICE, "sway", "sway|heave|roll", "series: the degree of freedom the series drives"},
  {"walls_#_amplitude", T_REAL, "0", NULL, "motion amplitude [m] (roll: [deg]); half the stroke"},
  {"walls_#_period", T_REAL, "1", NULL, "motion period [s]"},
  {"walls_#_ramp", T_REAL, "-1", NULL, "ramp-up time of the motion [s] (negative: two periods)"},
  {"walls_#_hinge", T_REALS, "auto", NULL, "roll: hinge point [m] (auto: bottom centre of the wall)"},
  {"walls_#_wave_height", T_REAL, "0", NULL, "piston: target wave height H [m]; the stroke follows from Biesel's transfer"},
  {"walls_#_depth", T_REAL, "0", NULL, "piston: still-water depth h [m]"},
  {"bodies_#_name", T_STRING, NULL, NULL, "body name (column prefix in series.csv)"},
  {"bodies_#_type", T_CHOICE, NULL, "box|polygon", "body shape in its upright position"},
  {"bodies_#_min", T_REALS, NULL, NULL, "box: lower corner [m]"},
  {"bodies_#_max", T_REALS, NULL, NULL, "box: upper corner [m]"},
  {"bodies_#_vertices", T_REALS, NULL, NULL, "polygon vertices [[x,y],...] in 2D; in 3D the section [[y,z],...], extruded along x over 'span' [m]"},
  {"bodies_#_span", T_REALS, "none", NULL, "3D polygon: [x0, x1], the extent of the extruded section along x [m]"},
  {"bodies_#_shell", T_INT, "0", NULL, "0: solid body; N: hollow shell N layers thick"},
  {"bodies_#_wall_layers", T_INT, "1", NULL, "surface layers (in the PPE; their pressure makes the force)"},
  {"bodies_#_dummy_layers", T_INT, "3", NULL, "dummy layers inside a solid body"},
  {"bodies_#_mass", T_REAL, "0", NULL, "mass [kg] (per metre of span in 2D); or give density"},
  {"bodies_#_density", T_REAL, "0", NULL, "mass / enclosed volume (area in 2D) [kg/m^3]"},
  {"bodies_#_cog", T_REALS, "auto", NULL, "centre of gravity [m] (auto: centroid of the shape)"},
  {"bodies_#_inertia", T_REAL, "0", NULL, "moment of inertia about the centre of gravity [kg m^2] (0: uniform solid shape)"},
  {"bodies_#_heel", T_REAL, "0", NULL, "initial heel (roll; about x in 3D) [deg], about the centre of gravity"},
  {"bodies_#_velocity", T_REALS, "auto", NULL, "initial velocity [m/s] (auto: at rest)"},
  {"bodies_#_mooring", T_REAL, "0", NULL, "soft mooring: a linear spring pulling the centre of gravity horizontally towards its initial position [N/m, per metre of span in 2D]; 0 = none. Against the waves' mean drift, with the sway at the wave period nearly free when 2 pi sqrt(m / k) is well above it"},
  {"bodies_#_fix", T_STRING, "", NULL, "degrees of freedom held fixed: a comma list of x, z, roll (2D) or x, y, z, rotation (3D)"},
  {"bodies_#_release", T_REAL, "0", NULL, "time [s] at which the degrees of freedom in 'fix' are let go (a hull held at a heel while it floods, then released); 0 = held for the whole run"},
  {"bodies_#_added_mass", T_REAL, "0", NULL, "artificial added mass of the stabilised coupling [kg] (per metre of span in 2D): (m + m_a) a = F + m g + m_a a_previous; for light bodies; 0 = plain explicit coupling"},
  {"bodies_#_opening_side", T_CHOICE, "none", "none|left|right", "damage opening: a gap in the shell on this side"},
  {"bodies_#_opening_bottom", T_REAL, "0", NULL, "height of the opening's lower edge above the body's bottom [m]"},
  {"bodies_#_opening_size", T_REAL, "0", NULL, "height of the opening [m]"},
  {"damping_#_from", T_REAL, NULL, NULL, "damping zone: x where the relaxation starts [m]"},
  {"damping_#_to", T_REAL, NULL, NULL, "damping zone: x where it reaches full strength [m]"},
  {"damping_#_rate", T_REAL, "20", NULL, "damping zone: full relaxation rate [1/s]"},
  {"probes_#_name", T_STRING, NULL, NULL, "probe name (column prefix in series.csv)"},
  {"probes_#_type", T_CHOICE, NULL, "pressure|gauge|front|energy|kinetic", "pressure at a point, free-surface elevation at a station, surge front, mechanical energy of the fluid (kinetic + potential above z = 0, per metre of span in 2D), its kinetic part"},
  {"probes_#_at", T_REALS, NULL, NULL, "pressure: point; gauge: horizontal position(s) [m]"},
  {"probes_#_axis", T_INT, "0", NULL, "front: axis along which the front advances"},
  {"probes_#_width", T_REAL, "0", NULL, "gauge: half-width [m] of the triangular window over which the water column's volume is averaged (surface = bed + volume / window area, smooth in the particle positions; the bed is the top of the wall particles under the window at least l0/4 below the lowest fluid particle, or that particle's bottom where there are none; at least l0); 0: the highest fluid particle within l0/2 of the station"},
};
static const int nschema = sizeof(schema) / sizeof(schema[0]);

/* Does key match pattern, '#' standing for one or more digits? */
static PetscBool Matches(const char *pat, const char *key)
{
  while (*pat && *key) {
    if (*pat == '#') {
      if (!isdigit((unsigned char)*key)) return PETSC_FALSE;
      while (isdigit((unsigned char)*key)) key++;
      pat++;
    } else if (*pat++ != *key++) return PETSC_FALSE;
  }
  return (*pat == 0 && *key == 0) ? PETSC_TRUE : PETSC_FALSE;
}

static const KeySpec *FindSpec(const char *key)
{
  for (int i = 0; i < nschema; i++)
    if (Matches(schema[i].key, key)) return &schema[i];
  return NULL;
}

static int EditDistance(const char *a, const char *b)
{
  int la = (int)strlen(a), lb = (int)strlen(b), d[64][64];
  if (la > 63 || lb > 63) return 99;
  for (int i = 0; i <= la; i++) d[i][0] = i;
  for (int j = 0; j <= lb; j++) d[0][j] = j;
  for (int i = 1; i <= la; i++)
    for (int j = 1; j <= lb; j++) {
      int c = d[i - 1][j - 1] + (a[i - 1] != b[j - 1]);
      if (d[i - 1][j] + 1 < c) c = d[i - 1][j] + 1;
      if (d[i][j - 1] + 1 < c) c = d[i][j - 1] + 1;
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] && d[i - 2][j - 2] + 1 < c) c = d[i - 2][j - 2] + 1; /* two letters swapped: one typo */
      d[i][j] = c;
    }
  return d[la][lb];
}

/* The driver's own options (main.c, sim.c), read before the scene's are checked. */
static const char *driver[] = {"scene", "output_dir", "overwrite", "quiet", "restart", "checkpoint_every", "checkpoint_keep", "max_particles"};

/* The schema key closest to an unknown one, with list indices kept, or on the
 * command line (driver_too) the driver option, if that is closer. */
static void Suggest(const char *key, PetscBool driver_too, char *out, size_t len)
{
  int best = 4;
  out[0]   = 0;
  for (int i = 0; i < nschema; i++) {
    char        cand[128];
    const char *p = schema[i].key, *k = key;
    size_t      n = 0;
    while (*p && n < sizeof(cand) - 8) { /* substitute the key's own indices */
      if (*p == '#') {
        while (*k && !isdigit((unsigned char)*k)) k++;
        if (isdigit((unsigned char)*k))
          while (isdigit((unsigned char)*k)) cand[n++] = *k++;
        else cand[n++] = '0';
        p++;
      } else cand[n++] = *p++;
    }
    cand[n] = 0;
    int d   = EditDistance(key, cand);
    if (d < best) {
      best = d;
      PetscCallAbort(PETSC_COMM_SELF, PetscStrncpy(out, cand, len));
    }
  }
  for (size_t i = 0; driver_too && i < sizeof(driver) / sizeof(driver[0]); i++) {
    const int d = EditDistance(key, driver[i]);
    if (d < best) {
      best = d;
      PetscCallAbort(PETSC_COMM_SELF, PetscStrncpy(out, driver[i], len));
    }
  }
}

static PetscBool ParseReal(const char *s, PetscReal *v)
{
  char *end;
  errno    = 0;
  double d = strtod(s, &end);
  while (*end == ' ') end++;
  if (end == s || *end || errno || !isfinite(d)) return PETSC_FALSE;
  *v = (PetscReal)d;
  return PETSC_TRUE;
}

static PetscErrorCode CheckValue(const char *file, size_t line, const KeySpec *spec, const char *key, const char *val)
{
  char at[64]; /* where the value came from: a line of the scene, or (line 0) the command line */

  PetscFunctionBegin;
  if (line) PetscCall(PetscSNPrintf(at, sizeof(at), ", line %zu", line));
  else PetscCall(PetscSNPrintf(at, sizeof(at), " (option -%.40s)", key));
  switch (spec->type) {
  case T_INT: {
    char *end;
    errno = 0;
    long v = strtol(val, &end, 10);
    PetscCheck(end != val && !*end && !errno && v >= PETSC_MIN_INT && v <= PETSC_MAX_INT, PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s'%s: key '%s' expects an integer of magnitude at most %" PetscInt_FMT ", got '%s'", file, at, key, (PetscInt)PETSC_MAX_INT, val);
  } break;
  case T_REAL: {
    PetscReal v;
    PetscCheck(ParseReal(val, &v), PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s'%s: key '%s' expects a number, got '%s'", file, at, key, val);
  } break;
  case T_BOOL: {
    const char *ok[] = {"true", "false", "yes", "no", "1", "0", "on", "off"};
    PetscBool   good = PETSC_FALSE;
    for (int i = 0; i < 8; i++) good = good || !strcasecmp(val, ok[i]);
    PetscCheck(good, PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s'%s: key '%s' expects true or false, got '%s'", file, at, key, val);
  } break;
  case T_CHOICE: {
    char        buf[256];
    PetscBool   good = PETSC_FALSE;
    const char *c    = spec->choices;
    while (*c && !good) {
      size_t n = strcspn(c, "|");
      good     = (strlen(val) == n && !strncmp(val, c, n)) ? PETSC_TRUE : PETSC_FALSE;
      c += n + (c[n] == '|');
    }
    PetscCall(PetscStrncpy(buf, spec->choices, sizeof(buf)));
    PetscCheck(good, PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s'%s: key '%s' must be one of %s, got '%s'", file, at, key, buf, val);
  } break;
  case T_REALS: {
    char  buf[8192], *save, *tok;
    PetscCall(PetscStrncpy(buf, val, sizeof(buf)));
    PetscCheck(buf[0], PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s'%s: key '%s' expects a list of numbers, got an empty value", file, at, key);
    for (tok = strtok_r(buf, ",", &save); tok; tok = strtok_r(NULL, ",", &save)) {
      PetscReal v;
      PetscCheck(ParseReal(tok, &v), PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s'%s: key '%s' expects a list of numbers, got '%s'", file, at, key, val);
    }
  } break;
  case T_STRING: break;
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* ---------- YAML -> options ---------- */

/* Names looked up exactly (PETSc's own lookup would also match
 * ppe_mg_levels_1_ksp_type to ppe_mg_levels_ksp_type, and count the
 * question as a use): the keys this scene file set, with the line of each
 * (a key reached twice, flat and in its list, would keep its first value),
 * and the options given before the file was read (the command line, which
 * overrides the file). A file's leaves are capped below the 512 options
 * PETSc 3.18's database holds (with the command line's; the shipped scenes
 * set at most 66), which also stops aliases of maps that would expand to
 * millions. */
#define MAX_LEAVES 400
typedef struct {
  char  **name;
  size_t *line, n;
} NameTable;
static NameTable seen, given;
static size_t    nvisit; /* nodes Flatten visited: empty maps, aliased, add no leaves */

static ssize_t NameFind(const NameTable *t, const char *name)
{
  for (size_t i = 0; i < t->n; i++)
    if (!strcmp(t->name[i], name)) return (ssize_t)i;
  return -1;
}

static PetscErrorCode NameAdd(NameTable *t, const char *name, size_t line)
{
  PetscFunctionBegin;
  PetscCall(PetscStrallocpy(name, &t->name[t->n]));
  t->line[t->n++] = line;
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode NameTableSetUp(NameTable *t, size_t cap)
{
  PetscFunctionBegin;
  t->n = 0;
  PetscCall(PetscCalloc2(cap, &t->name, cap, &t->line));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode NameTableDestroy(NameTable *t)
{
  PetscFunctionBegin;
  for (size_t i = 0; i < t->n; i++) PetscCall(PetscFree(t->name[i]));
  PetscCall(PetscFree2(t->name, t->line));
  t->n = 0;
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode SetLeaf(const char *file, size_t line, const char *key, const char *val, PetscBool passthrough)
{
  char      opt[300];
  PetscBool set;
  ssize_t   first;

  PetscFunctionBegin;
  first = NameFind(&seen, key);
  PetscCheck(first < 0, PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s', line %zu: key '%s' given twice (first at line %zu)", file, line, key, seen.line[first < 0 ? 0 : first]);
  PetscCheck(seen.n < MAX_LEAVES, PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s', line %zu: more than %d keys (PETSc's options database holds 512; aliases expanded?)", file, line, MAX_LEAVES);
  PetscCall(NameAdd(&seen, key, line));
  if (!passthrough) {
    const KeySpec *spec = FindSpec(key);
    if (!spec) {
      char sug[128];
      Suggest(key, PETSC_FALSE, sug, sizeof(sug));
      PetscCheck(PETSC_FALSE, PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s', line %zu: unknown key '%s'%s%s%s", file, line, key, sug[0] ? " (did you mean '" : "", sug, sug[0] ? "'?)" : "");
    }
    PetscCall(CheckValue(file, line, spec, key, val));
  }
  PetscCall(PetscSNPrintf(opt, sizeof(opt), "-%s", key));
  set = (PetscBool)(NameFind(&given, key) >= 0);
  if (!set) PetscCall(PetscOptionsSetValue(NULL, opt, val));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Appends the scalars of a (possibly nested) sequence as a comma list. */
static PetscErrorCode JoinScalars(const char *file, const char *key, yaml_document_t *doc, yaml_node_t *seq, char *buf, size_t len, int depth, size_t *count)
{
  PetscFunctionBegin;
  PetscCheck(depth < 16, PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s', line %zu: key '%s' nests lists too deeply", file, (size_t)seq->start_mark.line + 1, key);
  for (yaml_node_item_t *it = seq->data.sequence.items.start; it < seq->data.sequence.items.top; it++) {
    yaml_node_t *n = yaml_document_get_node(doc, *it);
    if (n->type == YAML_SEQUENCE_NODE) PetscCall(JoinScalars(file, key, doc, n, buf, len, depth + 1, count));
    else {
      PetscCheck(n->type == YAML_SCALAR_NODE, PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s', line %zu: key '%s' mixes maps into a list of values", file, (size_t)n->start_mark.line + 1, key);
      size_t l = strlen(buf);
      /* the count too: aliases of empty strings, nested, would make billions of items that add nothing to the length */
      PetscCheck(l + n->data.scalar.length + 2 < len && ++*count < len / 2, PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s', line %zu: key '%s' has too long a list", file, (size_t)n->start_mark.line + 1, key);
      if (l) buf[l++] = ',';
      memcpy(buf + l, n->data.scalar.value, n->data.scalar.length);
      buf[l + n->data.scalar.length] = 0;
    }
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode Flatten(const char *file, yaml_document_t *doc, yaml_node_t *node, const char *prefix, PetscBool passthrough, int depth)
{
  PetscFunctionBegin;
  size_t line = (size_t)node->start_mark.line + 1;
  PetscCheck(depth < 16, PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s', line %zu: maps nested too deeply", file, line);
  PetscCheck(++nvisit < 50 * MAX_LEAVES, PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s', line %zu: more than %d maps and lists (aliases expanded?)", file, line, 50 * MAX_LEAVES);
  PetscCheck(strlen(prefix) < 160, PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s', line %zu: key '%.40s...' is too long", file, line, prefix);
  if (node->type == YAML_SCALAR_NODE) {
    PetscCall(SetLeaf(file, line, prefix, (const char *)node->data.scalar.value, passthrough));
  } else if (node->type == YAML_SEQUENCE_NODE) {
    yaml_node_item_t *first = node->data.sequence.items.start;
    yaml_node_t      *n0    = first < node->data.sequence.items.top ? yaml_document_get_node(doc, *first) : NULL;
    PetscCheck(n0, PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s', line %zu: key '%s' is an empty list (leave the key out for none, or for its default)", file, line, prefix);
    if (n0 && n0->type == YAML_MAPPING_NODE) {
      int idx = 0;
      for (yaml_node_item_t *it = first; it < node->data.sequence.items.top; it++, idx++) {
        yaml_node_t *n = yaml_document_get_node(doc, *it);
        char         key[256];
        PetscCheck(n->type == YAML_MAPPING_NODE, PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s', line %zu: every entry of '%s' must be a map", file, (size_t)n->start_mark.line + 1, prefix);
        PetscCall(PetscSNPrintf(key, sizeof(key), "%s_%d", prefix, idx));
        PetscCall(Flatten(file, doc, n, key, passthrough, depth + 1));
      }
    } else {
      char *buf;
      PetscCall(PetscCalloc1(65536, &buf));
      size_t count = 0;
      PetscCall(JoinScalars(file, prefix, doc, node, buf, 65536, 0, &count));
      PetscCall(SetLeaf(file, line, prefix, buf, passthrough));
      PetscCall(PetscFree(buf));
    }
  } else if (node->type == YAML_MAPPING_NODE) {
    for (yaml_node_pair_t *pr = node->data.mapping.pairs.start; pr < node->data.mapping.pairs.top; pr++) {
      yaml_node_t *k = yaml_document_get_node(doc, pr->key), *v = yaml_document_get_node(doc, pr->value);
      char         key[256];
      PetscCheck(k->type == YAML_SCALAR_NODE, PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s', line %zu: keys must be plain words", file, (size_t)k->start_mark.line + 1);
      const char *ks = (const char *)k->data.scalar.value;
      for (yaml_node_pair_t *q = node->data.mapping.pairs.start; q < pr; q++) {
        yaml_node_t *kq = yaml_document_get_node(doc, q->key);
        PetscCheck(kq->type != YAML_SCALAR_NODE || strcmp((const char *)kq->data.scalar.value, ks), PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s', line %zu: key '%s' given twice", file, (size_t)k->start_mark.line + 1, ks);
      }
      if (!prefix[0] && !strcmp(ks, "petsc")) { /* PETSc options pass through unchecked */
        PetscCheck(v->type == YAML_MAPPING_NODE, PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s', line %zu: 'petsc' must be a map of PETSc options", file, (size_t)k->start_mark.line + 1);
        PetscCall(Flatten(file, doc, v, "", PETSC_TRUE, depth + 1));
        continue;
      }
      PetscCall(PetscSNPrintf(key, sizeof(key), "%s%s%s", prefix, prefix[0] ? "_" : "", ks));
      PetscCall(Flatten(file, doc, v, key, passthrough, depth + 1));
    }
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode MpsSceneLoad(const char file[])
{
  FILE           *fp;
  yaml_parser_t   parser;
  yaml_document_t doc;
  PetscErrorCode  ierr;

  PetscFunctionBegin;
  fp = fopen(file, "rb");
  PetscCheck(fp, PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "cannot read scene file '%s': %s", file, strerror(errno));
  {
    struct stat st;
    const PetscBool dir = (PetscBool)(!fstat(fileno(fp), &st) && S_ISDIR(st.st_mode)); /* opens, but reads nothing */
    if (dir) fclose(fp);
    PetscCheck(!dir, PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "cannot read scene file '%s': a directory", file);
  }
  PetscCheck(yaml_parser_initialize(&parser), PETSC_COMM_SELF, PETSC_ERR_MEM, "libyaml: cannot initialise a parser");
  yaml_parser_set_input_file(&parser, fp);
  if (!yaml_parser_load(&parser, &doc)) {
    char msg[512];
    PetscCall(PetscSNPrintf(msg, sizeof(msg), "scene '%s', line %zu, column %zu: not valid YAML: %s", file, (size_t)parser.problem_mark.line + 1, (size_t)parser.problem_mark.column + 1, parser.problem ? parser.problem : "syntax error"));
    yaml_parser_delete(&parser);
    fclose(fp);
    SETERRQ(PETSC_COMM_SELF, PETSC_ERR_USER, "%s", msg);
  }
  yaml_node_t *root = yaml_document_get_root_node(&doc);
  if (!root || root->type != YAML_MAPPING_NODE) {
    yaml_document_delete(&doc);
    yaml_parser_delete(&parser);
    fclose(fp);
    SETERRQ(PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': not a YAML map of scene keys", file);
  }
  { /* what is unused now is what the command line (or PETSC_OPTIONS) gives for the scene: the driver's and PETSc's own options were read already */
    PetscInt n;
    char   **names, **values;
    PetscCall(PetscOptionsLeftGet(NULL, &n, &names, &values));
    PetscCall(NameTableSetUp(&given, (size_t)n + 1));
    for (PetscInt i = 0; i < n; i++) PetscCall(NameAdd(&given, names[i], 0));
    PetscCall(PetscOptionsLeftRestore(NULL, &n, &names, &values));
  }
  PetscCall(NameTableSetUp(&seen, MAX_LEAVES));
  nvisit = 0;
  ierr = Flatten(file, &doc, root, "", PETSC_FALSE, 0);
  PetscCall(NameTableDestroy(&seen));
  PetscCall(NameTableDestroy(&given));
  yaml_document_delete(&doc);
  if (!ierr) { /* one scene per file: a second document ('---') would be ignored */
    const int loaded = yaml_parser_load(&parser, &doc);
    const size_t line = (size_t)parser.problem_mark.line + 1;
    yaml_node_t *more = loaded ? yaml_document_get_root_node(&doc) : NULL;
    const size_t at   = more ? (size_t)more->start_mark.line + 1 : line;
    if (loaded) yaml_document_delete(&doc);
    if (!loaded || more) {
      char msg[512];
      if (loaded) PetscCall(PetscSNPrintf(msg, sizeof(msg), "scene '%s', line %zu: a second YAML document: a scene file holds one scene (no '---' after the first)", file, at));
      else PetscCall(PetscSNPrintf(msg, sizeof(msg), "scene '%s', line %zu, column %zu: not valid YAML after the first document: %s", file, line, (size_t)parser.problem_mark.column + 1, parser.problem ? parser.problem : "syntax error"));
      yaml_parser_delete(&parser);
      fclose(fp);
      SETERRQ(PETSC_COMM_SELF, PETSC_ERR_USER, "%s", msg);
    }
  }
  yaml_parser_delete(&parser);
  fclose(fp);
  PetscCall(ierr);
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* ---------- options -> scene ---------- */

static const KeySpec *Spec(const char *key)
{
  const KeySpec *s = FindSpec(key);
  PetscCallAbort(PETSC_COMM_SELF, s ? PETSC_SUCCESS : PETSC_ERR_PLIB);
  return s;
}

static PetscErrorCode Has(const char *key, PetscBool *set)
{
  char opt[300];
  PetscFunctionBegin;
  PetscCall(PetscSNPrintf(opt, sizeof(opt), "-%s", key));
  PetscCall(PetscOptionsHasName(NULL, NULL, opt, set));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Value of key as a string: the option, else the schema default; missing
 * required keys are an error naming the file. */
static PetscErrorCode GetString(const char *file, const char *key, char *val, size_t len)
{
  char           opt[300];
  PetscBool      set;
  const KeySpec *s = Spec(key);

  PetscFunctionBegin;
  PetscCall(PetscSNPrintf(opt, sizeof(opt), "-%s", key));
  PetscCall(PetscOptionsGetString(NULL, NULL, opt, val, len, &set));
  if (!set) {
    PetscCheck(s->def, PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': missing required key '%s' (%s)", file, key, s->help);
    PetscCall(PetscStrncpy(val, s->def, len));
  } else if (s->type == T_CHOICE || s->type == T_INT) PetscCall(CheckValue(file, 0, s, key, val)); /* a command-line value: the scene's were checked as read */
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode GetReal(const char *file, const char *key, PetscReal *v)
{
  char buf[256];
  PetscFunctionBegin;
  PetscCall(GetString(file, key, buf, sizeof(buf)));
  PetscCheck(ParseReal(buf, v), PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': key '%s' expects a number, got '%s'", file, key, buf);
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode GetInt(const char *file, const char *key, PetscInt *v)
{
  char buf[256];
  PetscFunctionBegin;
  PetscCall(GetString(file, key, buf, sizeof(buf)));
  *v = (PetscInt)strtol(buf, NULL, 10); /* GetString checked it (CheckValue) */
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode GetBool(const char *file, const char *key, PetscBool *v)
{
  char buf[64];
  PetscFunctionBegin;
  PetscCall(GetString(file, key, buf, sizeof(buf)));
  if (!strcasecmp(buf, "true") || !strcasecmp(buf, "yes") || !strcmp(buf, "1") || !strcasecmp(buf, "on") || !buf[0]) *v = PETSC_TRUE;
  else if (!strcasecmp(buf, "false") || !strcasecmp(buf, "no") || !strcmp(buf, "0") || !strcasecmp(buf, "off")) *v = PETSC_FALSE;
  else SETERRQ(PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': key '%s' expects true or false, got '%s'", file, key, buf);
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* A list of exactly want numbers (want < 0: any even count, returned in *n). */
static PetscErrorCode GetReals(const char *file, const char *key, PetscInt want, PetscReal *v, PetscInt cap, PetscInt *n)
{
  char     *buf, *save, *tok;
  PetscInt  k = 0;

  PetscFunctionBegin;
  PetscCall(PetscMalloc1(65536, &buf));
  PetscCall(GetString(file, key, buf, 65536));
  for (tok = strtok_r(buf, ",", &save); tok; tok = strtok_r(NULL, ",", &save)) {
    PetscCheck(k < cap, PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': key '%s' has more than %" PetscInt_FMT " numbers", file, key, cap);
    PetscCheck(ParseReal(tok, &v[k]), PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': key '%s' expects numbers, got '%s'", file, key, tok);
    k++;
  }
  PetscCall(PetscFree(buf));
  if (want >= 0) PetscCheck(k == want, PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': key '%s' needs %" PetscInt_FMT " numbers (one per dimension), got %" PetscInt_FMT, file, key, want, k);
  if (n) *n = k;
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode CheckPositive(const char *file, const char *key, PetscReal v)
{
  PetscFunctionBegin;
  PetscCheck(v > 0, PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': key '%s' must be positive, got %g", file, key, (double)v);
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Twice the signed area of a polygon (x0,y0,x1,y1,...). */
static PetscReal PolygonArea2(const PetscReal *v, PetscInt n)
{
  PetscReal a = 0;
  for (PetscInt i = 0, j = n - 1; i < n; j = i++) a += v[2 * j] * v[2 * i + 1] - v[2 * i] * v[2 * j + 1];
  return a;
}

/* A body's or probe's name: it prefixes columns of series.csv, so a word
 * (letters, digits, '_', '-', '.'), shorter than the name's room. */
static PetscErrorCode GetName(const char *file, const char *key, char *name, size_t len)
{
  char buf[256];

  PetscFunctionBegin;
  PetscCall(GetString(file, key, buf, sizeof(buf)));
  PetscCheck(buf[0] && strlen(buf) < len, PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': key '%s' must be a name of 1 to %zu characters, got '%s'", file, key, len - 1, buf);
  for (const char *c = buf; *c; c++)
    PetscCheck(isalnum((unsigned char)*c) || strchr("_-.", *c), PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': key '%s': name '%s' may hold only letters, digits, '_', '-' and '.' (it prefixes columns of series.csv)", file, key, buf);
  PetscCall(PetscStrncpy(name, buf, len));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* A polygon's vertices [x, y], ... from key: at least 3, with an area, and no
 * edge of zero length (a repeated vertex, or the first one repeated at the
 * end, would give the edge's particles no normal). */
static PetscErrorCode GetPolygon(const char *file, const char *key, PetscReal **vert, PetscInt *nvert)
{
  PetscReal *v;
  PetscInt   n;

  PetscFunctionBegin;
  PetscCall(PetscMalloc1(4096, &v));
  PetscCall(GetReals(file, key, -1, v, 4096, &n));
  PetscCheck(n >= 6 && n % 2 == 0, PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': key '%s' needs at least 3 vertices [x, y]", file, key);
  n /= 2;
  for (PetscInt i = 0, j = n - 1; i < n; j = i++)
    PetscCheck(v[2 * i] != v[2 * j] || v[2 * i + 1] != v[2 * j + 1], PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': key '%s': vertices %" PetscInt_FMT " and %" PetscInt_FMT " coincide (the polygon closes by itself: do not repeat the first vertex)", file, key, j, i);
  PetscCheck(PetscAbsReal(PolygonArea2(v, n)) > 0, PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': key '%s': the polygon has no area", file, key);
  PetscCall(PetscMalloc1(2 * n, vert));
  PetscCall(PetscArraycpy(*vert, v, 2 * n));
  PetscCall(PetscFree(v));
  *nvert = n;
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The first key of the schema's list_#_* that entry idx of list has, or "" (any key: an entry's
 * own fields are all in the schema, so this is every key the entry can have). */
static PetscErrorCode EntryKey(const char *list, PetscInt idx, char *key, size_t len)
{
  char   pre[64];
  size_t np;

  PetscFunctionBegin;
  PetscCall(PetscSNPrintf(pre, sizeof(pre), "%s_#_", list));
  np = strlen(pre);
  for (int i = 0; i < nschema; i++) {
    PetscBool set;
    if (strncmp(schema[i].key, pre, np)) continue;
    PetscCall(PetscSNPrintf(key, len, "%s_%" PetscInt_FMT "_%s", list, idx, schema[i].key + np));
    PetscCall(Has(key, &set));
    if (set) PetscFunctionReturn(PETSC_SUCCESS);
  }
  key[0] = 0;
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The entries of list, numbered 0, 1, ... while each has its field. An
 * entry without it would be left out in silence: an error (one past a gap,
 * from the command line: MpsSceneCheckOptions). */
static PetscErrorCode CountEntries(const char *file, const char *list, const char *field, PetscInt *n)
{
  char key[160];

  PetscFunctionBegin;
  for (*n = 0;; (*n)++) {
    PetscBool set;
    PetscCall(PetscSNPrintf(key, sizeof(key), "%s_%" PetscInt_FMT "_%s", list, *n, field));
    PetscCall(Has(key, &set));
    if (!set) break;
  }
  PetscCall(EntryKey(list, *n, key, sizeof(key)));
  PetscCheck(!key[0], PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': entry %" PetscInt_FMT " of '%s' has no '%s' (it has '%s')", file, *n, list, field, key);
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode GetBox(const char *file, const char *prefix, PetscInt dim, PetscReal lo[3], PetscReal hi[3])
{
  char key[128];
  PetscFunctionBegin;
  lo[2] = hi[2] = 0;
  PetscCall(PetscSNPrintf(key, sizeof(key), "%s_min", prefix));
  PetscCall(GetReals(file, key, dim, lo, 3, NULL));
  PetscCall(PetscSNPrintf(key, sizeof(key), "%s_max", prefix));
  PetscCall(GetReals(file, key, dim, hi, 3, NULL));
  for (PetscInt d = 0; d < dim; d++) PetscCheck(hi[d] > lo[d], PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': '%s_max' must exceed '%s_min' in every component", file, prefix, prefix);
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* A motion time series: rows "t, q" (a header line and # comments are
 * skipped), t strictly increasing; q scaled by unit. The path is relative to
 * the scene file's folder unless absolute. */
static PetscErrorCode ReadSeries(const char *file, const char *key, PetscReal unit, MpsSolid *w)
{
  char        name[PETSC_MAX_PATH_LEN], path[2 * PETSC_MAX_PATH_LEN], line[512];
  FILE       *fp;
  size_t      lineno = 0;
  PetscInt    cap = 64, n = 0;
  PetscReal  *t, *q;
  const char *slash = strrchr(file, '/');

  PetscFunctionBegin;
  PetscCall(GetString(file, key, name, sizeof(name)));
  PetscCheck(name[0], PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': motion 'series' needs key '%s' (a CSV file of t, q)", file, key);
  if (name[0] == '/' || !slash) PetscCall(PetscStrncpy(path, name, sizeof(path)));
  else PetscCall(PetscSNPrintf(path, sizeof(path), "%.*s/%s", (int)(slash - file), file, name));
  fp = fopen(path, "r");
  PetscCheck(fp, PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': key '%s': cannot read '%s': %s", file, key, path, strerror(errno));
  PetscCall(PetscMalloc2(cap, &t, cap, &q));
  while (fgets(line, sizeof(line), fp)) {
    double a, b;
    char   extra;
    lineno++;
    if (line[strspn(line, " \t\r\n")] == 0 || line[strspn(line, " \t")] == '#') continue;
    const int got = sscanf(line, " %lf , %lf %c", &a, &b, &extra);
    if (got == 2 && !(isfinite(a) && isfinite(b))) {
      fclose(fp);
      PetscCall(PetscFree2(t, q));
      SETERRQ(PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': key '%s': '%s', line %zu: 't, q' must be finite numbers", file, key, path, lineno);
    }
    if (got != 2) {
      if (n == 0 && !strpbrk(line, "0123456789")) continue; /* a header */
      fclose(fp);
      PetscCall(PetscFree2(t, q));
      SETERRQ(PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': key '%s': '%s', line %zu: expected two numbers 't, q'", file, key, path, lineno);
    }
    if (n && !(a > t[n - 1])) {
      const double prev = (double)t[n - 1];
      fclose(fp);
      PetscCall(PetscFree2(t, q));
      SETERRQ(PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': key '%s': '%s', line %zu: times must increase (%g after %g)", file, key, path, lineno, a, prev);
    }
    if (n == cap) {
      PetscReal *t2, *q2;
      PetscCall(PetscMalloc2(2 * cap, &t2, 2 * cap, &q2));
      PetscCall(PetscArraycpy(t2, t, n));
      PetscCall(PetscArraycpy(q2, q, n));
      PetscCall(PetscFree2(t, q));
      t = t2, q = q2, cap *= 2;
    }
    t[n]   = a;
    q[n++] = b * unit;
  }
  fclose(fp);
  if (n < 2) PetscCall(PetscFree2(t, q));
  PetscCheck(n >= 2, PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': key '%s': '%s' has %" PetscInt_FMT " rows, at least 2 are needed", file, key, path, n);
  {
    MpsRigid r = {0};
    PetscReal q0, qd;
    r.series_t = t, r.series_q = q, r.nseries = n;
    MpsRigidPrescribed(&r, 0, &q0, &qd);
    if (PetscAbsReal(q0) > 1e-9) PetscCall(PetscFree2(t, q));
    PetscCheck(PetscAbsReal(q0) <= 1e-9, PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': key '%s': '%s' gives %g at t = 0; the series is the displacement from the scene's position and must start from 0", file, key, path, (double)(q0 / unit));
  }
  w->series_t = t;
  w->series_q = q;
  w->nseries  = n;
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* A polygon edge along neither lattice axis: its wall particles form a
 * staircase with gaps a fluid particle slips through (a 2D solid body's
 * round bilge let one into the hull at l0 = 2.5 mm). Shell bodies are not
 * clamped (MpsWallClamp). */
static PetscBool SlopedEdge(const PetscReal *v, PetscInt n)
{
  for (PetscInt i = 0, j = n - 1; i < n; j = i++)
    if (v[2 * i] != v[2 * j] && v[2 * i + 1] != v[2 * j + 1]) return PETSC_TRUE;
  return PETSC_FALSE;
}

static PetscBool HasSlopedWall(const MpsScene *s)
{
  for (PetscInt w = 0; w < s->nsolid; w++)
    if (s->solid[w].type == MPS_SOLID_POLYGON && SlopedEdge(s->solid[w].vert, s->solid[w].nvert)) return PETSC_TRUE;
  for (PetscInt b = 0; b < s->nbody; b++)
    if (!s->body[b].shell && s->body[b].type == MPS_SOLID_POLYGON && SlopedEdge(s->body[b].vert, s->body[b].nvert)) return PETSC_TRUE;
  return PETSC_FALSE;
}

PetscErrorCode MpsSceneFromOptions(const char file[], MpsScene *s)
{
  char key[128], buf[256], clamp[16];

  PetscFunctionBegin;
  PetscCall(PetscMemzero(s, sizeof(*s)));
  PetscCall(PetscStrncpy(s->file, file, sizeof(s->file)));
  PetscCall(GetString(file, "name", s->name, sizeof(s->name)));
  PetscCall(GetString(file, "description", buf, sizeof(buf)));
  PetscCall(GetInt(file, "dimension", &s->dim));
  PetscCheck(s->dim == 2 || s->dim == 3, PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': key 'dimension' must be 2 or 3, got %" PetscInt_FMT, file, s->dim);
  PetscCall(GetReal(file, "spacing", &s->l0));
  PetscCall(CheckPositive(file, "spacing", s->l0));
  PetscCall(GetReal(file, "density", &s->rho));
  PetscCall(CheckPositive(file, "density", s->rho));
  PetscCall(GetString(file, "gravity", buf, sizeof(buf)));
  if (!strcmp(buf, "auto")) s->g[s->dim - 1] = -9.81;
  else PetscCall(GetReals(file, "gravity", s->dim, s->g, 3, NULL));
  PetscCall(GetReal(file, "viscosity", &s->nu));
  PetscCheck(s->nu >= 0, PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': key 'viscosity' must not be negative", file);
  PetscCall(GetReal(file, "end_time", &s->end_time));
  PetscCall(CheckPositive(file, "end_time", s->end_time));
  PetscCall(GetReal(file, "output_interval", &s->output_interval));
  PetscCall(CheckPositive(file, "output_interval", s->output_interval));
  PetscCall(GetReal(file, "courant", &s->courant));
  PetscCall(GetReal(file, "signal_speed", &s->signal_speed));
  PetscCheck(s->signal_speed >= 0, PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': key 'signal_speed' must be >= 0, got %g", file, (double)s->signal_speed);
  PetscCheck(s->courant > 0 && s->courant <= 1, PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': key 'courant' must lie in (0, 1], got %g", file, (double)s->courant);
  PetscCall(GetReal(file, "dt_max", &s->dt_max));
  PetscCall(CheckPositive(file, "dt_max", s->dt_max));
  PetscCall(GetReal(file, "radius_n", &s->re_n));
  PetscCall(GetReal(file, "radius_lap", &s->re_lap));
  PetscCheck(s->re_n > 1 && s->re_lap > 1, PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': keys 'radius_n' and 'radius_lap' must exceed 1 (units of l0)", file);
  PetscCall(GetReal(file, "surface_beta", &s->surface_beta));
  PetscCheck(s->surface_beta > 0 && s->surface_beta < 1, PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': key 'surface_beta' must lie in (0, 1)", file);
  PetscCall(GetReal(file, "surface_count_ratio", &s->surface_count_ratio));
  PetscCall(CheckPositive(file, "surface_count_ratio", s->surface_count_ratio));
  PetscCall(GetReal(file, "collision_distance", &s->collision_distance));
  PetscCheck(s->collision_distance >= 0 && s->collision_distance < 1, PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': key 'collision_distance' must lie in [0, 1) (units of l0)", file);
  PetscCall(GetString(file, "collision_distance_wall", buf, sizeof(buf)));
  if (!strcmp(buf, "auto")) s->collision_distance_wall = s->collision_distance;
  else PetscCheck(ParseReal(buf, &s->collision_distance_wall), PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': key 'collision_distance_wall' expects a number or auto, got '%s'", file, buf);
  PetscCheck(s->collision_distance_wall >= 0 && s->collision_distance_wall < 1, PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': key 'collision_distance_wall' must lie in [0, 1) (units of l0)", file);
  PetscCall(GetReal(file, "collision_restitution", &s->restitution));
  PetscCheck(s->restitution >= 0 && s->restitution <= 1, PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': key 'collision_restitution' must lie in [0, 1]", file);
  PetscCall(GetReal(file, "compressibility", &s->compressibility));
  PetscCheck(s->compressibility >= 0, PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': key 'compressibility' must not be negative", file);
  PetscCall(GetInt(file, "ppe_reuse", &s->ppe_reuse));
  PetscCheck(s->ppe_reuse >= 0, PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': key 'ppe_reuse' must not be negative", file);
  PetscCall(GetReal(file, "ppe_reuse_growth", &s->ppe_reuse_growth));
  PetscCheck(s->ppe_reuse_growth >= 1, PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': key 'ppe_reuse_growth' must be at least 1", file);
  PetscCall(GetReal(file, "halo_slack", &s->halo_slack));
  PetscCheck(s->halo_slack >= 0 && s->halo_slack <= 1, PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': key 'halo_slack' must lie in [0, 1] (cell sizes)", file);
  PetscCall(GetBool(file, "clamp_negative_pressure", &s->clamp_negative));
  PetscCall(GetString(file, "source", buf, sizeof(buf)));
  if (!strcmp(buf, "standard")) s->source = MPS_SOURCE_STANDARD;
  else if (!strcmp(buf, "mixed")) s->source = MPS_SOURCE_MIXED;
  else if (!strcmp(buf, "hs")) s->source = MPS_SOURCE_HS;
  else if (!strcmp(buf, "ecs")) s->source = MPS_SOURCE_ECS;
  else SETERRQ(PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': key 'source' must be one of standard|mixed|hs|ecs, got '%s'", file, buf);
  PetscCall(GetReal(file, "source_relaxation", &s->relaxation));
  PetscCheck(s->relaxation > 0 && s->relaxation <= 1, PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': key 'source_relaxation' must lie in (0, 1]", file);
  PetscCall(GetReal(file, "source_relaxation_dt", &s->relaxation_dt));
  PetscCheck(s->relaxation_dt >= 0, PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': key 'source_relaxation_dt' must not be negative", file);
  PetscCheck(s->relaxation_dt == 0 || s->source == MPS_SOURCE_STANDARD, PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': key 'source_relaxation_dt' applies to the standard source only (source is '%s')", file, buf);
  PetscCall(GetReal(file, "mixed_gamma", &s->mixed_gamma));
  PetscCheck(s->mixed_gamma > 0 && s->mixed_gamma <= 1, PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': key 'mixed_gamma' must lie in (0, 1]", file);
  PetscCall(GetString(file, "gradient", buf, sizeof(buf)));
  if (!strcmp(buf, "standard")) s->gradient = MPS_GRADIENT_STANDARD;
  else if (!strcmp(buf, "symmetric")) s->gradient = MPS_GRADIENT_SYMMETRIC;
  else if (!strcmp(buf, "corrected")) s->gradient = MPS_GRADIENT_CORRECTED;
  else SETERRQ(PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': key 'gradient' must be one of standard|symmetric|corrected, got '%s'", file, buf);
  PetscCall(GetString(file, "surface_pressure", buf, sizeof(buf)));
  s->surface_hydrostatic = (PetscBool)!strcmp(buf, "hydrostatic");
  PetscCheck(s->surface_hydrostatic || !strcmp(buf, "zero"), PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': key 'surface_pressure' must be zero or hydrostatic, got '%s'", file, buf);
  PetscCall(GetString(file, "laplacian", buf, sizeof(buf)));
  s->hl = (PetscBool)!strcmp(buf, "hl");
  PetscCheck(s->hl || !strcmp(buf, "standard"), PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': key 'laplacian' must be standard or hl, got '%s'", file, buf);
  PetscCall(GetString(file, "wall_clamp", clamp, sizeof(clamp)));
  PetscCall(GetString(file, "body_pressure", buf, sizeof(buf)));
  s->body_pressure_fluid = (PetscBool)!strcmp(buf, "fluid");
  PetscCheck(s->body_pressure_fluid || !strcmp(buf, "wall"), PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': key 'body_pressure' must be wall or fluid, got '%s'", file, buf);
  PetscCall(GetReal(file, "shifting", &s->shifting));
  PetscCheck(s->shifting >= 0 && s->shifting <= 1, PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': key 'shifting' must lie in [0, 1], got %g", file, (double)s->shifting);
  PetscCall(GetReal(file, "rebalance_threshold", &s->rebalance_threshold));
  PetscCheck(s->rebalance_threshold >= 1, PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': key 'rebalance_threshold' must be at least 1", file);
  PetscCall(GetInt(file, "rebalance_every", &s->rebalance_every));
  PetscCheck(s->rebalance_every > 0, PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': key 'rebalance_every' must be positive", file);
  PetscCall(GetReal(file, "max_speed", &s->max_speed));
  PetscCall(CheckPositive(file, "max_speed", s->max_speed));
  PetscCall(GetReal(file, "headroom", &s->headroom));
  PetscCheck(s->headroom >= 0, PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': key 'headroom' must not be negative", file);
  PetscCall(GetReal(file, "min_distance", &s->min_distance));
  PetscCall(CheckPositive(file, "min_distance", s->min_distance));
  PetscCall(GetReal(file, "max_density_ratio", &s->max_density_ratio));
  PetscCall(GetReal(file, "pressure_noise_limit", &s->noise_limit));
  PetscCheck(s->noise_limit >= 0, PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': key 'pressure_noise_limit' must be >= 0, got %g", file, (double)s->noise_limit);
  PetscCall(GetBool(file, "leak_check", &s->leak_check));
  PetscCall(GetBool(file, "contact", &s->contact));
  PetscCall(GetReal(file, "contact_stiffness", &s->contact_stiffness));
  PetscCall(CheckPositive(file, "contact_stiffness", s->contact_stiffness));
  PetscCall(GetReal(file, "contact_damping", &s->contact_damping));
  PetscCheck(s->contact_damping >= 0, PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': key 'contact_damping' must not be negative", file);
  PetscCall(GetReal(file, "contact_gap", &s->contact_gap));
  PetscCheck(s->contact_gap >= 0 && s->contact_gap < 1, PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': key 'contact_gap' must lie in [0, 1) (units of l0)", file);
  PetscCall(GetReal(file, "contact_friction", &s->contact_friction));
  PetscCheck(s->contact_friction >= 0, PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': key 'contact_friction' must not be negative", file);
  PetscCheck(s->max_density_ratio > 1, PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': key 'max_density_ratio' must exceed 1", file);

  PetscCall(CountEntries(file, "fluid", "min", &s->nfluid));
  PetscCheck(s->nfluid > 0, PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': missing required key 'fluid' (a list of blocks with min and max)", file);
  PetscCall(PetscCalloc1(s->nfluid, &s->fluid));
  for (PetscInt i = 0; i < s->nfluid; i++) {
    PetscCall(PetscSNPrintf(key, sizeof(key), "fluid_%" PetscInt_FMT, i));
    PetscCall(GetBox(file, key, s->dim, s->fluid[i].min, s->fluid[i].max));
  }

  PetscCall(CountEntries(file, "walls", "type", &s->nsolid));
  PetscCheck(s->nsolid > 0, PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': missing required key 'walls' (a list with at least a tank)", file);
  PetscCheck(s->nsolid <= 64, PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': key 'walls' has %" PetscInt_FMT " entries, at most 64 are supported", file, s->nsolid);
  PetscCall(PetscCalloc1(s->nsolid, &s->solid));
  for (PetscInt i = 0; i < s->nsolid; i++) {
    MpsSolid *w = &s->solid[i];
    PetscCall(PetscSNPrintf(key, sizeof(key), "walls_%" PetscInt_FMT "_type", i));
    PetscCall(GetString(file, key, buf, sizeof(buf)));
    w->type = !strcmp(buf, "tank") ? MPS_SOLID_TANK : !strcmp(buf, "box") ? MPS_SOLID_BOX : MPS_SOLID_POLYGON;
    PetscCall(PetscSNPrintf(key, sizeof(key), "walls_%" PetscInt_FMT, i));
    if (w->type == MPS_SOLID_POLYGON) {
      PetscCheck(s->dim == 2, PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': 'walls_%" PetscInt_FMT "' is a polygon, which needs dimension 2", file, i);
      PetscCall(PetscSNPrintf(key, sizeof(key), "walls_%" PetscInt_FMT "_vertices", i));
      PetscCall(GetPolygon(file, key, &w->vert, &w->nvert));
    } else PetscCall(GetBox(file, key, s->dim, w->min, w->max));
    PetscCall(PetscSNPrintf(key, sizeof(key), "walls_%" PetscInt_FMT "_wall_layers", i));
    PetscCall(GetInt(file, key, &w->wall_layers));
    PetscCheck(w->wall_layers >= 1, PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': key '%s' must be at least 1", file, key);
    PetscCall(PetscSNPrintf(key, sizeof(key), "walls_%" PetscInt_FMT "_dummy_layers", i));
    PetscCall(GetInt(file, key, &w->dummy_layers));
    PetscCheck(w->dummy_layers >= 0, PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': key '%s' must not be negative", file, key);
    PetscCall(PetscSNPrintf(key, sizeof(key), "walls_%" PetscInt_FMT "_open_top", i));
    PetscCall(GetBool(file, key, &w->open_top));
  }

  for (PetscInt i = 0; i < s->nsolid; i++) {
    MpsSolid *w = &s->solid[i];
    PetscReal amp, H, h;
    PetscCall(PetscSNPrintf(key, sizeof(key), "walls_%" PetscInt_FMT "_motion", i));
    PetscCall(GetString(file, key, buf, sizeof(buf)));
    w->motion = !strcmp(buf, "none") ? -1 : !strcmp(buf, "heave") ? 1 : !strcmp(buf, "roll") ? 2 : 0;
    if (w->motion < 0) continue;
    if (!strcmp(buf, "series")) {
      PetscCall(PetscSNPrintf(key, sizeof(key), "walls_%" PetscInt_FMT "_series_dof", i));
      PetscCall(GetString(file, key, buf, sizeof(buf)));
      w->motion = !strcmp(buf, "heave") ? 1 : !strcmp(buf, "roll") ? 2 : 0;
      PetscCall(PetscSNPrintf(key, sizeof(key), "walls_%" PetscInt_FMT "_series_file", i));
      PetscCall(ReadSeries(file, key, w->motion == 2 ? PETSC_PI / 180 : 1, w));
    }
    PetscCheck(w->type != MPS_SOLID_POLYGON || w->motion != 2, PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': key '%s': polygon walls cannot roll", file, key);
    PetscCall(PetscSNPrintf(key, sizeof(key), "walls_%" PetscInt_FMT "_period", i));
    if (w->nseries) goto hinge; /* the series is the whole motion */
    PetscCall(GetReal(file, key, &w->period));
    PetscCall(CheckPositive(file, key, w->period));
    PetscCall(PetscSNPrintf(key, sizeof(key), "walls_%" PetscInt_FMT "_ramp", i));
    PetscCall(GetReal(file, key, &w->ramp));
    if (w->ramp < 0) w->ramp = 2 * w->period;
    PetscCall(PetscSNPrintf(key, sizeof(key), "walls_%" PetscInt_FMT "_amplitude", i));
    PetscCall(GetReal(file, key, &amp));
    w->amplitude = buf[0] == 'r' ? amp * PETSC_PI / 180 : amp;
    if (!strcmp(buf, "piston")) {
      PetscCall(PetscSNPrintf(key, sizeof(key), "walls_%" PetscInt_FMT "_wave_height", i));
      PetscCall(GetReal(file, key, &H));
      PetscCall(CheckPositive(file, key, H));
      PetscCall(PetscSNPrintf(key, sizeof(key), "walls_%" PetscInt_FMT "_depth", i));
      PetscCall(GetReal(file, key, &h));
      PetscCall(CheckPositive(file, key, h));
      PetscCheck(s->g[s->dim - 1] < 0, PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': key 'walls_%" PetscInt_FMT "_motion' is a piston, whose stroke needs gravity pointing down the last axis (key 'gravity')", file, i);
      w->amplitude = 0.5 * MpsPistonStroke(H, w->period, h, PetscAbsReal(s->g[s->dim - 1]), NULL);
    }
  hinge:
    PetscCall(PetscSNPrintf(key, sizeof(key), "walls_%" PetscInt_FMT "_hinge", i));
    PetscCall(GetString(file, key, buf, sizeof(buf)));
    if (!strcmp(buf, "auto")) {
      for (PetscInt d = 0; d < 3; d++) w->hinge[d] = d < s->dim ? 0.5 * (w->min[d] + w->max[d]) : 0;
      if (w->type != MPS_SOLID_POLYGON) w->hinge[s->dim - 1] = w->min[s->dim - 1];
    } else PetscCall(GetReals(file, key, s->dim, w->hinge, 3, NULL));
  }

  PetscCall(CountEntries(file, "bodies", "name", &s->nbody));
  PetscCheck(s->nbody <= 64, PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': key 'bodies' has %" PetscInt_FMT " entries, at most 64 are supported", file, s->nbody);
  PetscCall(PetscCalloc1(s->nbody + 1, &s->body));
  for (PetscInt i = 0; i < s->nbody; i++) {
    MpsBodySpec *b = &s->body[i];
    PetscReal    dens;
    PetscCall(PetscSNPrintf(key, sizeof(key), "bodies_%" PetscInt_FMT "_name", i));
    PetscCall(GetName(file, key, b->name, sizeof(b->name)));
    for (PetscInt j = 0; j < i; j++) PetscCheck(strcmp(b->name, s->body[j].name), PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': key '%s': body name '%s' used twice (it prefixes the body's series columns)", file, key, b->name);
    PetscCall(PetscSNPrintf(key, sizeof(key), "bodies_%" PetscInt_FMT "_type", i));
    PetscCall(GetString(file, key, buf, sizeof(buf)));
    b->type = !strcmp(buf, "box") ? MPS_SOLID_BOX : MPS_SOLID_POLYGON;
    b->dim  = s->dim;
    PetscCall(PetscSNPrintf(key, sizeof(key), "bodies_%" PetscInt_FMT, i));
    if (b->type == MPS_SOLID_BOX) PetscCall(GetBox(file, key, s->dim, b->min, b->max));
    else {
      const PetscInt u = s->dim == 3 ? 1 : 0; /* the section's first axis: y in 3D, x in 2D */
      PetscCall(PetscSNPrintf(key, sizeof(key), "bodies_%" PetscInt_FMT "_vertices", i));
      PetscCall(GetPolygon(file, key, &b->vert, &b->nvert));
      for (PetscInt d = 0; d < 2; d++) { /* the bounding box: the section's, and the span in 3D */
        b->min[u + d] = b->max[u + d] = b->vert[d];
        for (PetscInt k = 1; k < b->nvert; k++) b->min[u + d] = PetscMin(b->min[u + d], b->vert[2 * k + d]), b->max[u + d] = PetscMax(b->max[u + d], b->vert[2 * k + d]);
      }
      PetscCall(PetscSNPrintf(key, sizeof(key), "bodies_%" PetscInt_FMT "_span", i));
      PetscCall(GetString(file, key, buf, sizeof(buf)));
      if (s->dim == 3) {
        PetscCheck(strcmp(buf, "none"), PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': body 'bodies_%" PetscInt_FMT "' is a 3D polygon and needs key '%s' ([x0, x1], the extent of the section along x)", file, i, key);
        PetscReal span[2];
        PetscCall(GetReals(file, key, 2, span, 2, NULL));
        b->min[0] = span[0];
        b->max[0] = span[1];
        PetscCheck(span[1] > span[0], PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': key '%s' must be [x0, x1] with x1 > x0", file, key);
      } else PetscCheck(!strcmp(buf, "none"), PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': key '%s' is for 3D polygons only", file, key);
    }
    for (PetscInt d = 0; d < s->dim; d++) /* its lattice is counted in PetscInt: a body this large lies outside any tank anyway */
      PetscCheck((b->max[d] - b->min[d]) / s->l0 < 1e7, PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': body 'bodies_%" PetscInt_FMT "' is %g spacings across along axis %" PetscInt_FMT ", more than 1e7", file, i, (double)((b->max[d] - b->min[d]) / s->l0), d);
#define BODY_INT(field, name, lo) \
  do { \
    PetscCall(PetscSNPrintf(key, sizeof(key), "bodies_%" PetscInt_FMT "_" name, i)); \
    PetscCall(GetInt(file, key, &b->field)); \
    PetscCheck(b->field >= (lo), PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': key '%s' must be at least %d", file, key, (int)(lo)); \
  } while (0)
#define BODY_REAL(var, name) \
  do { \
    PetscCall(PetscSNPrintf(key, sizeof(key), "bodies_%" PetscInt_FMT "_" name, i)); \
    PetscCall(GetReal(file, key, &(var))); \
  } while (0)
    BODY_INT(shell, "shell", 0);
    BODY_INT(wall_layers, "wall_layers", 1);
    BODY_INT(dummy_layers, "dummy_layers", 0);
    PetscCheck(!b->shell || b->shell >= 2 * b->wall_layers, PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': key 'bodies_%" PetscInt_FMT "_shell' must be at least twice wall_layers (a surface on each face)", file, i);
    BODY_REAL(b->mass, "mass");
    BODY_REAL(dens, "density");
    PetscCheck((b->mass > 0) != (dens > 0), PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': body 'bodies_%" PetscInt_FMT "' needs exactly one positive value of 'mass' or 'density'", file, i);
    if (dens > 0) b->mass = -dens; /* resolved from the shape's area in the geometry */
    BODY_REAL(b->inertia, "inertia");
    PetscCheck(s->dim == 2 || b->inertia == 0, PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': key 'bodies_%" PetscInt_FMT "_inertia': in 3D the inertia tensor follows from the box and its centre of gravity", file, i);
    PetscCheck(b->inertia >= 0, PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': key 'bodies_%" PetscInt_FMT "_inertia' must not be negative", file, i);
    BODY_REAL(b->heel, "heel");
    b->heel *= PETSC_PI / 180;
    BODY_REAL(b->mooring, "mooring");
    PetscCheck(b->mooring >= 0, PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': key 'bodies_%" PetscInt_FMT "_mooring' must not be negative", file, i);
    BODY_REAL(b->opening_bottom, "opening_bottom");
    BODY_REAL(b->opening_size, "opening_size");
#undef BODY_INT
#undef BODY_REAL
    PetscCall(PetscSNPrintf(key, sizeof(key), "bodies_%" PetscInt_FMT "_cog", i));
    PetscCall(GetString(file, key, buf, sizeof(buf)));
    b->cog[0] = b->cog[1] = b->cog[2] = PETSC_MAX_REAL; /* auto: the geometry fills it */
    if (strcmp(buf, "auto")) {
      PetscCall(GetReals(file, key, s->dim, b->cog, 3, NULL));
      for (PetscInt d = s->dim; d < 3; d++) b->cog[d] = 0; /* unused components stay zero */
    }
    PetscCall(PetscSNPrintf(key, sizeof(key), "bodies_%" PetscInt_FMT "_velocity", i));
    PetscCall(GetString(file, key, buf, sizeof(buf)));
    if (strcmp(buf, "auto")) PetscCall(GetReals(file, key, s->dim, b->velocity, 3, NULL));
    PetscCall(PetscSNPrintf(key, sizeof(key), "bodies_%" PetscInt_FMT "_fix", i));
    PetscCall(GetString(file, key, buf, sizeof(buf)));
    if (s->dim == 2) {
      char *save, *tok;
      for (tok = strtok_r(buf, ", ", &save); tok; tok = strtok_r(NULL, ", ", &save)) {
        if (!strcmp(tok, "x")) b->fix[0] = PETSC_TRUE;
        else if (!strcmp(tok, "z") || !strcmp(tok, "y")) b->fix[1] = PETSC_TRUE;
        else if (!strcmp(tok, "roll")) b->fix[2] = PETSC_TRUE;
        else SETERRQ(PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': key '%s': unknown degree of freedom '%s' (x, z, roll)", file, key, tok);
      }
    } else {
      char     *save, *tok;
      PetscInt  nrot = 0;
      for (tok = strtok_r(buf, ", ", &save); tok; tok = strtok_r(NULL, ", ", &save)) {
        if (!strcmp(tok, "x") || !strcmp(tok, "y") || !strcmp(tok, "z")) b->fix[tok[0] - 'x'] = PETSC_TRUE;
        else if (!strcmp(tok, "roll") || !strcmp(tok, "pitch") || !strcmp(tok, "yaw")) nrot++;
        else if (!strcmp(tok, "rotation")) nrot = 3;
        else SETERRQ(PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': key '%s': unknown degree of freedom '%s' (x, y, z, rotation)", file, key, tok);
      }
      PetscCheck(nrot == 0 || nrot == 3, PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': key '%s': in 3D the rotation is held as a whole (roll, pitch, yaw together, or 'rotation')", file, key);
      b->fix_rotation = (PetscBool)(nrot == 3);
    }
    PetscCall(PetscSNPrintf(key, sizeof(key), "bodies_%" PetscInt_FMT "_release", i));
    PetscCall(GetReal(file, key, &b->release));
    PetscCheck(b->release >= 0, PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': key '%s' must not be negative", file, key);
    PetscCheck(b->release == 0 || b->fix[0] || b->fix[1] || b->fix[2] || b->fix_rotation, PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': key '%s': nothing to let go: give the degrees of freedom to hold in 'bodies_%" PetscInt_FMT "_fix'", file, key, i);
    PetscCall(PetscSNPrintf(key, sizeof(key), "bodies_%" PetscInt_FMT "_added_mass", i));
    PetscCall(GetReal(file, key, &b->added_mass));
    PetscCheck(b->added_mass >= 0, PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': key '%s' must not be negative", file, key);
    PetscCall(PetscSNPrintf(key, sizeof(key), "bodies_%" PetscInt_FMT "_opening_side", i));
    PetscCall(GetString(file, key, buf, sizeof(buf)));
    b->opening_side = !strcmp(buf, "left") ? -1 : !strcmp(buf, "right") ? 1 : 0;
    PetscCheck(!b->opening_side || (b->shell && (b->type == MPS_SOLID_BOX || s->dim == 3) && b->opening_size > 0), PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': key '%s': an opening needs a shell (a box, or a 3D polygon) and a positive opening_size", file, key);
    if (b->opening_side) { /* an opening that cuts no particle would leave the hull intact without a word */
      const PetscInt  up = s->dim - 1;
      const PetscReal height = b->max[up] - b->min[up];
      PetscBool       cuts   = PETSC_FALSE;
      PetscCheck(b->opening_bottom >= 0 && b->opening_bottom + s->l0 <= height, PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': key 'bodies_%" PetscInt_FMT "_opening_bottom' = %g must lie in [0, %g]: the opening starts above the body's bottom and at least a spacing below its top (the body is %g m high)", file, i, (double)b->opening_bottom, (double)(height - s->l0), (double)height);
      for (PetscInt k = 0; !cuts && (k + 0.5) * s->l0 < height; k++) cuts = MpsOpeningCuts(b, b->min[up] + (k + 0.5) * s->l0); /* the rows as the generator places them */
      PetscCheck(cuts, PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': keys 'bodies_%" PetscInt_FMT "_opening_bottom' and 'opening_size': the opening from %g to %g m above the body's bottom holds no row of its particles (rows at (k + 1/2) l0, l0 = %g): it would cut nothing", file, i, (double)b->opening_bottom, (double)(b->opening_bottom + b->opening_size), (double)s->l0);
    }
  }

  PetscCall(CountEntries(file, "damping", "from", &s->ndamping));
  PetscCall(PetscCalloc1(s->ndamping + 1, &s->damping));
  for (PetscInt i = 0; i < s->ndamping; i++) {
    PetscCall(PetscSNPrintf(key, sizeof(key), "damping_%" PetscInt_FMT "_from", i));
    PetscCall(GetReal(file, key, &s->damping[i].from));
    PetscCall(PetscSNPrintf(key, sizeof(key), "damping_%" PetscInt_FMT "_to", i));
    PetscCall(GetReal(file, key, &s->damping[i].to));
    PetscCheck(s->damping[i].to != s->damping[i].from, PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': keys 'damping_%" PetscInt_FMT "_from' and 'damping_%" PetscInt_FMT "_to' must differ (the zone's ramp runs from one to the other)", file, i, i);
    PetscCall(PetscSNPrintf(key, sizeof(key), "damping_%" PetscInt_FMT "_rate", i));
    PetscCall(GetReal(file, key, &s->damping[i].rate));
    PetscCall(CheckPositive(file, key, s->damping[i].rate));
  }

  PetscCall(CountEntries(file, "probes", "name", &s->nprobe));
  PetscCall(PetscCalloc1(s->nprobe + 1, &s->probe));
  for (PetscInt i = 0; i < s->nprobe; i++) {
    MpsProbe *p = &s->probe[i];
    PetscInt  n, want;
    PetscCall(PetscSNPrintf(key, sizeof(key), "probes_%" PetscInt_FMT "_name", i));
    PetscCall(GetName(file, key, p->name, sizeof(p->name)));
    for (PetscInt j = 0; j < i; j++) PetscCheck(strcmp(p->name, s->probe[j].name), PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': key '%s': probe name '%s' used twice", file, key, p->name);
    PetscCall(PetscSNPrintf(key, sizeof(key), "probes_%" PetscInt_FMT "_type", i));
    PetscCall(GetString(file, key, buf, sizeof(buf)));
    p->type = !strcmp(buf, "pressure") ? MPS_PROBE_PRESSURE : !strcmp(buf, "gauge") ? MPS_PROBE_GAUGE : !strcmp(buf, "front") ? MPS_PROBE_FRONT : !strcmp(buf, "energy") ? MPS_PROBE_ENERGY : MPS_PROBE_KINETIC;
    if (p->type == MPS_PROBE_PRESSURE || p->type == MPS_PROBE_GAUGE) {
      want = p->type == MPS_PROBE_PRESSURE ? s->dim : s->dim - 1;
      PetscCall(PetscSNPrintf(key, sizeof(key), "probes_%" PetscInt_FMT "_at", i));
      PetscCall(GetReals(file, key, -1, p->at, 3, &n));
      PetscCheck(n == want, PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': key '%s' needs %" PetscInt_FMT " numbers for a %s probe, got %" PetscInt_FMT, file, key, want, buf, n);
    }
    PetscCall(PetscSNPrintf(key, sizeof(key), "probes_%" PetscInt_FMT "_axis", i));
    PetscCall(GetInt(file, key, &p->axis));
    PetscCheck(p->axis >= 0 && p->axis < s->dim, PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': key '%s' must be an axis in [0, %" PetscInt_FMT ")", file, key, s->dim);
    PetscCall(PetscSNPrintf(key, sizeof(key), "probes_%" PetscInt_FMT "_width", i));
    PetscCall(GetReal(file, key, &p->width));
    PetscCheck(p->width == 0 || p->width >= s->l0, PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': key '%s' must be 0 or at least the spacing %g (a narrower window sees single particles)", file, key, (double)s->l0);
  }
  s->wall_clamp = (PetscBool)(!strcmp(clamp, "on") || (!strcmp(clamp, "auto") && (s->dim == 3 || HasSlopedWall(s))));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The entry index of a list key (walls_5_type: "walls", 5), or -1. */
static PetscInt EntryIndex(const char *key, char *list, size_t len)
{
  const char *u = strchr(key, '_');
  if (!u || !isdigit((unsigned char)u[1])) return -1;
  PetscCallAbort(PETSC_COMM_SELF, PetscStrncpy(list, key, PetscMin(len, (size_t)(u - key + 1))));
  return (PetscInt)strtol(u + 1, NULL, 10);
}

PetscErrorCode MpsSceneCheckOptions(MPI_Comm comm, const char file[], const MpsScene *sc)
{
  PetscInt n, idx = -1, count = 0;
  char   **names, **values, bad[128] = "", sug[128] = "", list[32] = "";
  const struct {
    const char *name;
    PetscInt    n;
  } lists[] = {{"fluid", sc->nfluid}, {"walls", sc->nsolid}, {"bodies", sc->nbody}, {"damping", sc->ndamping}, {"probes", sc->nprobe}};

  PetscFunctionBegin;
  PetscCall(PetscOptionsLeftGet(NULL, &n, &names, &values));
  for (PetscInt i = 0; i < n && !bad[0]; i++) {
    if (FindSpec(names[i])) { /* a scene key this scene does not read: a field that does not apply, or an entry the list lacks */
      idx = EntryIndex(names[i], list, sizeof(list));
      for (size_t l = 0; idx >= 0 && l < sizeof(lists) / sizeof(lists[0]); l++)
        if (!strcmp(list, lists[l].name) && idx >= lists[l].n) {
          count = lists[l].n;
          PetscCall(PetscStrncpy(bad, names[i], sizeof(bad)));
        }
      /* the value is ignored: say so (a type or motion overridden on the command line leaves the file's other fields unread, so no error) */
      if (!bad[0]) PetscCall(PetscFPrintf(comm, PETSC_STDERR, "mpsfloat: warning: scene '%s': key '%s' is not used here (it does not apply to this %s), its value '%s' is ignored\n", file, names[i], idx >= 0 ? "entry's type or motion" : "scene's choices", values[i] ? values[i] : ""));
      continue;
    }
    Suggest(names[i], PETSC_TRUE, sug, sizeof(sug)); /* a typo: within one edit per 8 characters; else PETSc's own (-ppe_ksp_type, -nox), read later */
    if (sug[0] && EditDistance(names[i], sug) <= 1 + (int)strlen(names[i]) / 8) PetscCall(PetscStrncpy(bad, names[i], sizeof(bad)));
    else sug[0] = 0;
  }
  PetscCall(PetscOptionsLeftRestore(NULL, &n, &names, &values));
  PetscCheck(!bad[0] || sug[0], PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': key '%s' belongs to entry %" PetscInt_FMT " of '%s', which has %" PetscInt_FMT " entr%s (numbered from 0, without gaps)", file, bad, idx, list, count, count == 1 ? "y" : "ies");
  PetscCheck(!bad[0], PETSC_COMM_SELF, PETSC_ERR_USER, "scene '%s': option '-%s' is no scene key or mpsfloat option (did you mean '-%s'?)", file, bad, sug);
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode MpsSceneDestroy(MpsScene *s)
{
  PetscFunctionBegin;
  for (PetscInt i = 0; i < s->nsolid; i++) {
    PetscCall(PetscFree(s->solid[i].vert));
    PetscCall(PetscFree2(s->solid[i].series_t, s->solid[i].series_q));
  }
  for (PetscInt i = 0; i < s->nbody; i++) PetscCall(PetscFree(s->body[i].vert));
  PetscCall(PetscFree(s->body));
  PetscCall(PetscFree(s->damping));
  PetscCall(PetscFree(s->solid));
  PetscCall(PetscFree(s->fluid));
  PetscCall(PetscFree(s->probe));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode MpsSceneHelp(MPI_Comm comm)
{
  PetscFunctionBegin;
  PetscCall(PetscPrintf(comm, "mpsfloat: MPS solver for free-surface flow\n"
                              "usage: mpiexec -n N mpsfloat -scene FILE.yaml -output_dir DIR [-end_time T] [-quiet] [-overwrite] [-KEY VALUE ...]\n"
                              "Scene keys (YAML; lists of maps are numbered, e.g. fluid: [{min: ..}] -> -fluid_0_min; any key can be given on the command line):\n"));
  for (int i = 0; i < nschema; i++) PetscCall(PetscPrintf(comm, "  %-28s %-12s %s\n", schema[i].key, schema[i].def ? (schema[i].def[0] ? schema[i].def : "\"\"") : "(required)", schema[i].help));
  PetscCall(PetscPrintf(comm, "A map 'petsc:' in the scene passes PETSc options through (e.g. ppe_ksp_rtol: 1e-8).\n"
                              "PPE solver options take the prefix ppe_ (default -ppe_ksp_type cg -ppe_pc_type gamg).\n"));
  PetscFunctionReturn(PETSC_SUCCESS);
}
