/* Private: the slab-track model (docs/track.md). Never installed. */
#ifndef VTGEAR_SRC_TRACK_INTERNAL_H
#define VTGEAR_SRC_TRACK_INTERNAL_H

#include <stddef.h>
#include <gsl/gsl_fft_real.h>
#include "vtgear/track.h"

/* Rail section constants (SI). */
typedef struct {
  double m, E, G, rho, A, Iy, Iz, I0, GK, kappa_z, kappa_y;
} vtg__rail_section;

/* Built-in profile tables; returns 0 on success, -1 for an unknown name. */
int vtg__rail_profile(const char *name, vtg__rail_section *s);

/* Timoshenko simply supported beam, mode wavenumber kw = k pi / L (docs/track.md, Rails):
 * the 2x2 modal stiffness [[a, -c], [-c, b]] of eqs. 5-6 (unit modal mass) and its branches (rad/s). */
void vtg__timoshenko_block(double m, double rhoI, double EI, double kGA, double kw, double *a, double *b, double *c);
void vtg__timoshenko_branches(double a, double b, double c, double *w_lower, double *w_upper);

/* Free-free beam functions on [0, len] normalised to int X^2 = len (index 0: rigid translation,
 * 1: rigid rotation, >= 2: elastic, roots of cos l cosh l = 1). Value, first and second derivative. */
void vtg__ff_beam(size_t index, double len, double x, double *X, double *dX, double *ddX);

/* DST-I of size M-1 through a real FFT of length M (even M) or 2M (odd M): out_k = sum_n in_n sin(pi k n / M),
 * k,n = 1..M-1. */
typedef struct {
  size_t M;
  gsl_fft_real_wavetable *wt;
  gsl_fft_real_workspace *ws;
  double *buf;  /* 2M */
  double *sinv; /* M: sin(pi j / M) */
} vtg__dst;

int vtg__dst_init(vtg_context *ctx, vtg__dst *d, size_t M);
void vtg__dst_free(vtg__dst *d);
int vtg__dst_apply(vtg__dst *d, const double *in, double *out);

/* Irregularity synthesis (irregularity.c) and short-wave rail roughness (roughness.c, docs/track.md). */
typedef struct vtg__psd_band {
  double (*psd)(const struct vtg__psd_band *b, int comp, double W); /* m^2/(rad/m) at W rad/m */
  double p0, p1;      /* the spectrum's own two numbers (spectrum id and rail span; Sato A and patch half-length) */
  double lmin, lmax;  /* wavelength band kept, m */
  double scale;       /* amplitude factor */
} vtg__psd_band;

size_t vtg__fft_friendly(size_t n);
int vtg__synthesise(vtg_context *ctx, unsigned long seed, const vtg__psd_band *band, size_t n, double dx, double **z,
                    int ncomp);

typedef struct {
  size_t n;     /* samples per rail; 0 = no roughness */
  double dx;    /* spacing, m (periodic with n dx) */
  double *z[2]; /* left, right rail */
  double *y[2]; /* their lateral roughness (track.roughness.lateral_probe = sato; NULL when off) */
} vtg__roughness;

double vtg__contact_filter(double k, double a);
double vtg__roughness_psd(double A, double W, double a);
double vtg__roughness_psd_band(const vtg__psd_band *b, int comp, double W);
int vtg__roughness_create(vtg_context *ctx, const vtg_params *p, vtg__roughness *r);
void vtg__roughness_destroy(vtg__roughness *r);

#define VTG__EVAL_CACHE 4

struct vtg_track {
  vtg_context *ctx;
  vtg__rail_section rs;
  double a_pad, b_pad, h_head, seat_y;
  /* layout */
  double d;           /* fastener spacing */
  size_t nf;          /* fasteners per slab */
  double pitch;       /* slab pitch = nf d */
  size_t nslab;       /* slabs in the window */
  size_t M;           /* fasteners per rail = nf nslab; fastener i at x0 + i d */
  double L;           /* window length = M d */
  double x0;          /* window start (track frame) */
  size_t shift_slabs, shifts;
  /* pads */
  double kfz, cfz, kfy, cfy;
  /* rail modes */
  size_t Nz, Ny, Nt, Nmax;
  int rot;            /* track.rail.shear_branch = kept: rotation coordinates present */
  size_t Nzw, Nyw;    /* rotation coordinates per direction: Nz, Ny, or 0 when dropped */
  size_t rail_size, o_zq, o_zw, o_yq, o_yw, o_t;
  double *az, *bz, *cz, *ay, *by, *cy, *wt2;
  double cZ, cY, cT; /* sqrt(2/(m L)), sqrt(2/(m L)), sqrt(2/(rho I0 L)) */
  double cWz, cWy;   /* sqrt(2/(rho Iy L)), sqrt(2/(rho Iz L)) */
  /* slabs */
  size_t ns;          /* vertical plate modes per slab */
  size_t slab_size;   /* ns + 2 (lateral, yaw) */
  size_t o_slab;      /* offset of slab 0 */
  double slab_len, slab_wid, slab_rho_h, slab_mass, slab_jz;
  double *slab_w2, *slab_c; /* ns: omega^2 (plate + mortar), damping per unit modal mass */
  double *seat_w, *seat_t;  /* [nf][2][ns]: mode shape and dw/dy at the rail seats */
  double *seat_dx;          /* [nf]: fastener x relative to the slab centre */
  size_t nh, cls_off[5];    /* slab_coupling.c: seats of a quarter, ceil(nf/2); modes of parity class c at
                             * cls_off[c] .. cls_off[c+1] (the slab modes are stored class by class) */
  double *seat_a, *seat_at; /* per class [nc][R] and [R][nc]: W and dw/dy at the quarter's seats, R = 2 nh
                             * rounded up to a multiple of 4 (zero rows) */
  double *slab_y, *slab_yd, *slab_F; /* [4 nf][nslab] seat motions and seat forces */
  double lat_k, lat_c, yaw_k, yaw_c; /* per unit modal mass */
  size_t n;
  /* workspaces */
  vtg__dst dst;
  double *fold;   /* M: the DST input (bins 0..M-2) */
  double *fold_s; /* Nmax: the sign of mode k+1 on its DST bin (0 when it vanishes) */
  double *kplus;  /* Nmax: k + 1 (the slope factor of the point tables) */
  double *fold_sz, *fold_sy; /* Nz, Ny: the signs times gamma */
  double *gz, *gy; /* Nz, Ny: deflection share of the lower-branch mode (1 when rot) */
  double *cache_w; /* rot = 0: [cache][Sz Cz Sy Cy] weighted tables */
  double *dout;   /* M-1 */
  double *vz, *vp, *vy; /* [2][M] pad combos from the rails */
  double *Fz, *Mt, *Fy; /* [2][M] pad forces and moments on the rails */
  double *zero;   /* n zeros */
  double *shift_tmp; /* 4 Nmax */
  double *shift_sin; /* Nmax + 1 */
  double *shift_alt; /* Nmax + 1: (-1)^k */
  double *shift_rm;  /* 2 Nmax + 1: [m] = 1 / ((Nmax - m) pi), 0 at m = Nmax (window.c, project) */
  double *shift_rp;  /* 2 Nmax + 1: [m] = 1 / (m pi), 0 at m = 0 */
  /* moving-point table cache */
  double cache_x[VTG__EVAL_CACHE];
  int cache_ok[VTG__EVAL_CACHE];
  double *cache_s, *cache_c; /* [VTG__EVAL_CACHE][Nmax] */
  int cache_next;
  double max_freq_Hz;
  /* inside a coupled system (track_system.c) */
  size_t sys_first, sys_n;
  double *sys_f, *sys_q, *sys_qd;
};

/* slab_coupling.c: the slab modes (class by class) and seat tables from the plate modes (sr is consumed); the
 * seat motions slab_y, slab_yd from q, qd; f_slab -= the seat shapes times slab_F. */
struct vtg__slab_result;
int vtg__slab_seats_init(vtg_track *t, struct vtg__slab_result *sr);
void vtg__slab_seat_motion(vtg_track *t, const double *q, const double *qd);
void vtg__slab_seat_forces(vtg_track *t, double *f);

/* Internal forces; modal = 0: fastener coupling only (the system applies the modal diagonal). */
void vtg__track_forces(vtg_track *t, const double *q, const double *qd, double *f, int modal);

/* receptance.c: transfer receptances between the points on rail 0 (response at x[q] in dirs[q] to a unit load at
 * x[p] in dirs[p]) at re/im[(q npts + p) nfreq + f]; arguments as vtg_track_receptance. Used by bench programs. */
int vtg__track_transfer_receptance(vtg_track *t, size_t npts, const double *x, const int *dirs, size_t nfreq,
                                   const double *freq_Hz, double *re, double *im);

/* Shared argument check of the per-step calls. */
int vtg__track_check(vtg_track *t, const double *q, size_t n, const char *func);

#endif
