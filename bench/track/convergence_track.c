/* convergence_track: the study behind the defaults of track.rail.cutoff_Hz, track.slab.cutoff_Hz
 * and track.window_slabs (docs/track.md). Vertical and lateral point receptances at a fastener and
 * at mid-span, 50-5000 Hz, of each variant against a reference model with more of everything.
 * Prints the largest and the median relative difference over the band. No assertions.
 *
 *   convergence_track            the study of the defaults (docs/track.md, "Convergence study")
 *   convergence_track reduced    the reduced tracks of the coupled run's default case (shear branches dropped):
 *                                fewer rail modes against the full modal track of that case and against a
 *                                converged reference (docs/performance.md, "A cheaper track")
 *   convergence_track residual   fewer torsion modes with the static flexibility of the dropped ones on the
 *                                head-lateral receptance, against the full modal track (docs/performance.md)
 *   convergence_track window     shorter windows for the coupled run: the receptances at the wheel that comes
 *                                nearest to a window end, against a 24-slab window (docs/performance.md,
 *                                "A shorter window") */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "vtgear/vtgear.h"
#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

#define NF 48
static double freq[NF];

static int with_residual = 0;

static int receptance(vtg_context *ctx, int slabs, double rail_cut, double slab_cut, double *re, double *im)
{
  vtg_params *p = NULL;
  vtg_track *t = NULL;
  vtg_params_create(ctx, &p);
  vtg_params_set(p, "track.window_slabs", slabs);
  vtg_params_set(p, "track.window_start", -0.5 * slabs * 6.5);
  vtg_params_set(p, "track.rail.cutoff_Hz", rail_cut);
  vtg_params_set(p, "track.slab.cutoff_Hz", slab_cut);
  int rc = vtg_track_create(ctx, p, &t);
  double x[4] = {0.0, 0.325, 0.0, 0.325};
  int dirs[4] = {VTG_TRACK_VERTICAL, VTG_TRACK_VERTICAL, VTG_TRACK_LATERAL, VTG_TRACK_LATERAL};
  if (!rc) rc = vtg_track_receptance(t, 4, x, dirs, NF, freq, re, im);
  if (rc) fprintf(stderr, "convergence_track: %s\n", vtg_context_last_message(ctx));
  if (!rc && with_residual)
    for (int j = 0; j < 4; ++j) {
      double r = 0;
      vtg_track_residual_flexibility(t, dirs[j], &r);
      for (int i = 0; i < NF; ++i) re[j * NF + i] += r;
    }
  vtg_track_destroy(t);
  vtg_params_destroy(p);
  return rc;
}

static int cmp(const void *a, const void *b)
{
  double x = *(const double *)a, y = *(const double *)b;
  return x < y ? -1 : x > y;
}

/* max up to 2.5 kHz, max up to 5 kHz and median of |H - H_ref| / |H_ref| for receptance p */
static void print_errors(const double *re, const double *im, const double *rre, const double *rim, int p)
{
  double e[NF], mx = 0, mx25 = 0;
  for (int i = 0; i < NF; ++i) {
    double dr = re[p * NF + i] - rre[p * NF + i], di = im[p * NF + i] - rim[p * NF + i];
    e[i] = hypot(dr, di) / hypot(rre[p * NF + i], rim[p * NF + i]);
    mx = e[i] > mx ? e[i] : mx;
    if (freq[i] <= 2500.0) mx25 = e[i] > mx25 ? e[i] : mx25;
  }
  qsort(e, NF, sizeof e[0], cmp);
  printf(" %7.2f%% %7.2f%% %7.3f%% ", 100 * mx25, 100 * mx, 100 * e[NF / 2]);
}

/* The default case's track (shear branches dropped) with the assignments set[0..nset); *h (may be NULL): the
 * head's lever track.rail.head_to_shear_centre. The caller destroys *p and *t (also on failure). */
static int default_track(vtg_context *ctx, const char *const *set, int nset, vtg_params **p, vtg_track **t, double *h)
{
  int rc = vtg_params_create(ctx, p);
  if (!rc) rc = vtg_params_assign(*p, "track.rail.shear_branch=dropped");
  for (int i = 0; !rc && i < nset; ++i) rc = vtg_params_assign(*p, set[i]);
  if (!rc && h) rc = vtg_params_get(*p, "track.rail.head_to_shear_centre", h);
  if (!rc) rc = vtg_track_create(ctx, *p, t);
  if (rc) fprintf(stderr, "convergence_track: %s\n", vtg_context_last_message(ctx));
  return rc;
}

/* vertical and head-lateral receptances (the wheel's view) at the fastener x and the mid-span after it of the
 * default case's track with the assignments set[0..nset) */
static int point_receptances(vtg_context *ctx, const char *const *set, int nset, double x, double *re, double *im)
{
  vtg_params *p = NULL;
  vtg_track *t = NULL;
  int rc = default_track(ctx, set, nset, &p, &t, NULL);
  const double xs[4] = {x, x + 0.325, x, x + 0.325};
  const int dirs[4] = {VTG_TRACK_VERTICAL, VTG_TRACK_VERTICAL, VTG_TRACK_LATERAL_HEAD, VTG_TRACK_LATERAL_HEAD};
  if (!rc) rc = vtg_track_receptance(t, 4, xs, dirs, NF, freq, re, im);
  if (rc) fprintf(stderr, "convergence_track: %s\n", vtg_context_last_message(ctx));
  vtg_track_destroy(t);
  vtg_params_destroy(p);
  return rc;
}

/* the same at the window centre (a fastener) */
static int reduced_receptance(vtg_context *ctx, const char *const *set, int nset, double *re, double *im)
{
  return point_receptances(ctx, set, nset, 0.0, re, im);
}

/* the static flexibility of the torsion modes above the first nt of the default case's track (0: the track's own
 * count), rad/(N m), and the head's lever h (m; may be NULL) */
static int torsion_tail(vtg_context *ctx, int nt, double *tail, double *h)
{
  vtg_params *p = NULL;
  vtg_track *t = NULL;
  char a[64];
  snprintf(a, sizeof a, "track.rail.modes_torsion=%d", nt);
  const char *set[] = {a};
  int rc = default_track(ctx, set, nt > 0 ? 1 : 0, &p, &t, h);
  if (!rc) rc = vtg_track_residual_flexibility(t, 2, tail);
  if (rc) fprintf(stderr, "convergence_track: %s\n", vtg_context_last_message(ctx));
  vtg_track_destroy(t);
  vtg_params_destroy(p);
  return rc;
}

/* Fewer torsion modes with the static flexibility of the dropped ones (between the kept count and the full track's)
 * added to the head-lateral receptance, h^2 times the torsion tail (sin^2 averaged to 1/2): against the full modal
 * track. A study for a residual-corrected contact, not a model of the coupled run. */
static int residual_study(vtg_context *ctx)
{
  static double fre[4 * NF], fim[4 * NF], re[4 * NF], im[4 * NF];
  double full_tail = 0, h = 0;
  if (reduced_receptance(ctx, NULL, 0, fre, fim) || torsion_tail(ctx, 0, &full_tail, &h)) return 1;
  const int counts[] = {1000, 700, 400};
  printf("fewer torsion modes + the static flexibility of the dropped ones (h = %.4g m) on the head-lateral\n"
         "receptance, against the full modal track (7.5 kHz); max to 2.5 kHz / max to 5 kHz / median\n", h);
  printf("%-28s | %-26s %-26s\n", "variant", "head lateral fastener", "head lateral mid-span");
  for (size_t c = 0; c < sizeof counts / sizeof counts[0]; ++c) {
    char a[64];
    snprintf(a, sizeof a, "track.rail.modes_torsion=%d", counts[c]);
    const char *set[] = {a};
    double tail = 0;
    if (reduced_receptance(ctx, set, 1, re, im) || torsion_tail(ctx, counts[c], &tail, NULL)) return 1;
    for (int pass = 0; pass < 2; ++pass) {
      if (pass == 1)
        for (int p = 2; p < 4; ++p)
          for (int i = 0; i < NF; ++i) re[p * NF + i] += h * h * (tail - full_tail);
      printf("torsion %4d%-15s |", counts[c], pass ? " + residual" : "");
      for (int p = 2; p < 4; ++p) print_errors(re, im, fre, fim, p);
      printf("\n");
      fflush(stdout);
    }
  }
  return 0;
}

static int reduced_study(vtg_context *ctx)
{
  static double fre[4 * NF], fim[4 * NF], cre[4 * NF], cim[4 * NF], re[4 * NF], im[4 * NF];
  const char *conv[] = {"track.rail.cutoff_Hz=10000", "track.slab.cutoff_Hz=3000"};
  if (reduced_receptance(ctx, NULL, 0, fre, fim) || reduced_receptance(ctx, conv, 2, cre, cim)) return 1;
  struct {
    const char *name, *set[2];
    int nset;
  } v[] = {{"full modal track (7.5 kHz)", {NULL, NULL}, 0},
           {"torsion 1000 modes", {"track.rail.modes_torsion=1000", NULL}, 1},
           {"torsion 700 modes", {"track.rail.modes_torsion=700", NULL}, 1},
           {"torsion 400 modes", {"track.rail.modes_torsion=400", NULL}, 1},
           {"rail cut-off 5 kHz", {"track.rail.cutoff_Hz=5000", NULL}, 1},
           {"5 kHz, torsion 400", {"track.rail.cutoff_Hz=5000", "track.rail.modes_torsion=400"}, 2}};
  printf("reduced tracks of the default case (shear branches dropped); %d frequencies 50-5000 Hz\n", NF);
  printf("|H - H_ref| / |H_ref|: max up to 2.5 kHz, max up to 5 kHz, median; against the full modal track (7.5 kHz), "
         "then against the converged reference (rail 10 kHz, slab 3 kHz)\n");
  printf("%-28s | %-26s %-26s %-26s %-26s\n", "variant", "vertical fastener", "vertical mid-span",
         "head lateral fastener", "head lateral mid-span");
  for (size_t c = 0; c < sizeof v / sizeof v[0]; ++c) {
    if (reduced_receptance(ctx, v[c].set, v[c].nset, re, im)) return 1;
    for (int ref = 0; ref < 2; ++ref) {
      if (c == 0 && ref == 0) continue;
      printf("%-28s |", ref == 0 ? v[c].name : "  against the converged ref.");
      for (int p = 0; p < 4; ++p) print_errors(re, im, ref == 0 ? fre : cre, ref == 0 ? fim : cim, p);
      printf("\n");
      fflush(stdout);
    }
  }
  return 0;
}

/* vertical and head-lateral receptances of the default case's track on a window of `slabs` slabs starting at
 * x0 (a whole number of slab pitches, so the layout is the same), at the fastener x and the mid-span after it */
static int window_receptance(vtg_context *ctx, int slabs, double x0, double x, double *re, double *im)
{
  char a[64], b[64];
  snprintf(a, sizeof a, "track.window_slabs=%d", slabs);
  snprintf(b, sizeof b, "track.window_start=%.17g", x0);
  const char *set[] = {a, b};
  return point_receptances(ctx, set, 2, x, re, im);
}

/* The coupled run keeps the loads' centre within half a slab pitch of the window centre (docs/track.md, "Runs of
 * any length") and the motor car's wheels span 20 m, so the outermost wheel comes within
 * 3.25 (N - 1) - 10 m of an end of an N-slab window. The receptances there against a 24-slab window. */
static int window_study(vtg_context *ctx)
{
  static double rre[4 * NF], rim[4 * NF], re[4 * NF], im[4 * NF];
  const double pitch = 6.5, spacing = 0.65;
  const int ns[] = {7, 8, 9, 10, 12};
  printf("shorter windows (default case's track, shear branches dropped); %d frequencies 50-5000 Hz\n", NF);
  printf("at the fastener nearest the window's end that the outermost wheel reaches, and the mid-span after it;\n"
         "|H - H_ref| / |H_ref| against a 24-slab window at the same place: max to 2.5 kHz, max to 5 kHz, median\n");
  printf("%6s %9s | %-26s %-26s %-26s %-26s\n", "slabs", "end_m", "vertical fastener", "vertical mid-span",
         "head lateral fastener", "head lateral mid-span");
  for (size_t c = 0; c < sizeof ns / sizeof ns[0]; ++c) {
    const double d = 0.5 * pitch * (ns[c] - 1) - 10.0;
    const double x = floor(d / spacing) * spacing;
    if (window_receptance(ctx, 24, -8.0 * pitch, x, rre, rim) || window_receptance(ctx, ns[c], 0.0, x, re, im))
      return 1;
    printf("%6d %9.2f |", ns[c], x);
    for (int p = 0; p < 4; ++p) print_errors(re, im, rre, rim, p);
    /* where the head-lateral mid-span difference peaks */
    int at = 0;
    double worst = 0.0;
    for (int i = 0; i < NF; ++i) {
      const int k = 3 * NF + i;
      const double e = hypot(re[k] - rre[k], im[k] - rim[k]) / hypot(rre[k], rim[k]);
      if (e > worst) worst = e, at = i;
    }
    printf(" head lateral mid-span peak at %.0f Hz\n", freq[at]);
    fflush(stdout);
  }
  return 0;
}

int main(int argc, char **argv)
{
  vtg_context *ctx = NULL;
  vtg_context_create(&ctx);
  for (int i = 0; i < NF; ++i) freq[i] = 50.0 * pow(100.0, i / (NF - 1.0));
  if (argc > 1) { /* a study by name: one of the modes of the file comment */
    static const struct {
      const char *name;
      int (*run)(vtg_context *);
    } modes[] = {{"reduced", reduced_study}, {"residual", residual_study}, {"window", window_study}};
    for (size_t m = 0; m < sizeof modes / sizeof modes[0]; ++m)
      if (strcmp(argv[1], modes[m].name) == 0) {
        int rc = modes[m].run(ctx);
        vtg_context_destroy(ctx);
        return rc;
      }
    fprintf(stderr, "convergence_track: unknown study '%s' (none for the defaults, reduced, residual or window)\n",
            argv[1]);
    vtg_context_destroy(ctx);
    return 2;
  }
  static double rre[4 * NF], rim[4 * NF], re[4 * NF], im[4 * NF];
  const int ref_slabs = 12;
  const double ref_rail = 10000.0, ref_slab = 3000.0;
  if (receptance(ctx, ref_slabs, ref_rail, ref_slab, rre, rim)) return 1;
  struct {
    int slabs;
    double rail, slab;
  } v[] = {{12, 3750, 3000}, {12, 5000, 3000}, {12, 6250, 3000}, {12, 7500, 3000}, {12, 10000, 600},
           {12, 10000, 1000}, {12, 10000, 1500}, {12, 10000, 2000}, {6, 10000, 3000}, {8, 10000, 3000},
           {10, 10000, 3000}, {8, 7500, 2000}, {8, 6250, 1500}, {-12, 3750, 3000}, {-12, 5000, 3000},
           {-12, 7500, 3000}};
  printf("reference: %d slabs, rail cut-off %.0f Hz, slab cut-off %.0f Hz; %d frequencies 50-5000 Hz\n", ref_slabs,
         ref_rail, ref_slab, NF);
  printf("relative difference |H - H_ref| / |H_ref|: max up to 2.5 kHz, max up to 5 kHz, median\n");
  printf("%6s %8s %8s | %-26s %-26s %-26s %-26s\n", "slabs", "rail_Hz", "slab_Hz", "vertical fastener",
         "vertical mid-span", "lateral fastener", "lateral mid-span");
  for (size_t c = 0; c < sizeof v / sizeof v[0]; ++c) {
    /* slabs < 0: both the variant and the reference with the residual flexibility added */
    if (v[c].slabs < 0 && !with_residual) {
      with_residual = 1;
      if (receptance(ctx, ref_slabs, ref_rail, ref_slab, rre, rim)) return 1;
      printf("with vtg_track_residual_flexibility added to variant and reference:\n");
    }
    int sl = v[c].slabs < 0 ? -v[c].slabs : v[c].slabs;
    if (receptance(ctx, sl, v[c].rail, v[c].slab, re, im)) return 1;
    printf("%6d %8.0f %8.0f |", sl, v[c].rail, v[c].slab);
    for (int p = 0; p < 4; ++p) print_errors(re, im, rre, rim, p);
    printf("\n");
    fflush(stdout);
  }
  vtg_context_destroy(ctx);
  return 0;
}
