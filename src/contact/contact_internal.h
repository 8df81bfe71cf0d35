/* Private declarations of the contact subsystem. Never installed. */
#ifndef VTGEAR_SRC_CONTACT_INTERNAL_H
#define VTGEAR_SRC_CONTACT_INTERNAL_H

#include <stddef.h>
#include "vtgear/contact.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* A parameter value from the set, or the registry default when params is NULL. */
int vtg__contact_param(vtg_context *ctx, const vtg_params *params, const char *key, double *out);
/* Text parameter (STRING/CHOICE) from the set or its default; NULL when unknown (error recorded). */
const char *vtg__contact_param_text(vtg_context *ctx, const vtg_params *params, const char *key);

/* Hertz coefficients without argument checks (A, B > 0): m_x, n_y such that a = m_x c, b = n_y c,
 * and the approach factor r. Returns VTG_OK or VTG_E_NUMERIC. */
int vtg__hertz_coeffs(double A, double B, double *mx, double *ny, double *r);

/* Zhai's simplified normal contact law delta = G N^(2/3) with G = A R^B in m/N^(2/3), R the wheel radius in m
 * (Zhai 2009, docs/contact.md "Normal contact"): the one place of these constants (vtg_hertz_zhai_constant and
 * the wheel-rail element's "zhai" normal model both read them). */
#define VTG__ZHAI_CONICAL_A 4.57e-8
#define VTG__ZHAI_CONICAL_B (-0.149)
#define VTG__ZHAI_WORN_A 3.86e-8
#define VTG__ZHAI_WORN_B (-0.115)

/* Kalker coefficients without checks: g = a/b > 0, 0 <= nu <= 0.5. */
void vtg__kalker(double a_over_b, double nu, double c[4]);

/* Creep forces without checks (all inputs finite and valid); nx, ny for FASTSIM. */
void vtg__creep(int model, double a, double b, double N, double mu, double G, const double C[4], double xi,
                double eta, double phi, int nx, int ny, double out[3]);

/* Shen-Hedrick-Elkins factor without checks (beta >= 0). */
double vtg__she_factor(double beta);

/* The creep law of one contact linearised in its tangential slip velocities, kept by the wheel-rail element for
 * the linearly-implicit creep update (creep_implicit.c, docs/timestep.md §8). Side frame of the element (the right
 * side mirrored); s1 = slip velocity along x, s2 along the lateral tangent e2. */
typedef struct vtg__creep_lin {
  int active;        /* the contact carries a normal force */
  double r[3];       /* contact point from the true wheelset centre */
  double axle[3];    /* axle direction */
  double cy, cz;     /* contact point from the rail's actual torsion centre */
  double e2[3];      /* lateral tangent of the contact plane */
  double D[4];       /* d(F1, F2) / d(s1, s2), N s/m, row-major (F2 = creep force along e2) */
} vtg__creep_lin;

/* D of l by central differences of vtg__creep in (xi, eta) at the contact's creepages (vref: the speed that
 * divides the slip velocities); the other arguments as for vtg__creep. */
void vtg__creep_lin_jacobian(vtg__creep_lin *l, int model, double a, double b, double N, double mu, double G,
                             const double C[4], double xi, double eta, double phi, int nx, int ny, double vref);

/* Slip velocities (s1, s2) of the contact of l for the velocity slots of ws (VTG_WS_*), rail (VTG_RS_*) and
 * extra (may be NULL), without the rolling speed's constant parts (a linear map: velocities or accelerations). */
void vtg__creep_lin_slip(const vtg__creep_lin *l, const double *ws, const double *rs, const double *ex, double s[2]);

/* The linearly-implicit correction of the creep force of one contact (docs/timestep.md §8):
 *   dF = (I - h D W)^-1 h D a_s,   W = diag(0, g^T R g),   h = max(0, dt / target - 1 / lambda), lambda = -D22 w
 * with a_s the slip acceleration (s1, s2 rates), dt the step, target the rate x dt left to the explicit update,
 * R[3] the rail's diagonal point mobility (Y, Z, roll; 1/kg, 1/(kg m^2)) and g the generalized direction of a unit
 * force along e2 on the rail. f[3], m[3]: the correction force and moment on the wheel (side frame, about the
 * wheelset centre); rail[3]: the load (fy, fz, mx) on the rail. */
/* The wheel-rail element's linearly-implicit creep update (wheel_rail.c): right after vtg_wheel_rail_evaluate, for
 * the rates (accelerations) ws_rate, rail_rate, extra_rate (may be NULL) of the velocity slots of its inputs, and
 * R[0..2], R[3..5] the left and right rails' diagonal point mobilities (Y, Z, roll), the correction load on the
 * wheelset (load[12] as from evaluate) and on the rails (rail_load: fy, fz, mx of the left, then the right rail).
 * Adds the correction to the contact outputs (VTG_CO_FX, VTG_CO_FY). VTG_E_STATE when contact.creep.implicit is off
 * or nothing was evaluated (no message: internal). */
int vtg__wheel_rail_implicit(vtg_wheel_rail *e, double dt, const double ws_rate[VTG_WS_N],
                             const double rail_rate[2 * VTG_RS_N], const double *extra_rate, const double R[6],
                             double load[12], double rail_load[6]);
/* 1 when the element was created with contact.creep.implicit = on. */
int vtg__wheel_rail_implicit_on(const vtg_wheel_rail *e);

void vtg__creep_lin_correct(const vtg__creep_lin *l, double dt, double target, const double a_s[2], const double R[3],
                            double f[3], double m[3], double rail[3]);

/* VTG_PROFILE_WHEEL / VTG_PROFILE_RAIL for the name of a benchmark profile shipped in data/profiles
 * (profile_data.c), -1 for any other name. */
int vtg__data_profile_kind(const char *name);

/* Profile internals. */
struct vtg_profile {
  vtg_context *ctx;
  int kind;
  size_t n;        /* samples */
  double y0, dy;   /* uniform grid y_i = y0 + i dy */
  double *z, *dz, *d2z;
  /* raw sorted points (m), kept for the gauge point of rails */
  size_t nraw;
  double *yraw, *zraw;
};

/* Clone a profile into another context (used by the geometry). NULL on failure (error recorded). */
vtg_profile *vtg__profile_clone(vtg_context *ctx, const vtg_profile *p);
/* Interpolated z, dz, d2z at y (clamped to the range; no checks). */
void vtg__profile_at(const vtg_profile *p, double y, double *z, double *dz, double *d2z);

/* Contact geometry (both sides; computations are done for the left side, the right side mirrored). */
struct vtg_contact_geometry {
  vtg_context *ctx;
  /* per side (0 left, 1 right; the right side is computed mirrored, in left-side coordinates) */
  vtg_profile *wheel_s[2], *rail_s[2];
  double r0_s[2], rail_ty_s[2], rail_tz_s[2], rail_top_v_s[2];
  /* the side selected for the current computation (set by vtg__geom_side) */
  vtg_profile *wheel, *rail;
  double r0;          /* rolling radius of the selected side at its taping line */
  double half_taping; /* lateral distance of the taping lines from the wheelset centre */
  double gauge, gauge_depth, incl, torsion_depth, split;
  double rail_ty, rail_tz; /* nominal left rail: world = R(incl) (u, v) + (ty, tz) */
  double rail_top_v;       /* local v of the head top (for the torsion centre) */
  double z_nominal;        /* axle height at the centred, touching position */
  double conicity_step;    /* step of the Delta r function */
  int conicity_roll;       /* 1: Delta r with the rigid-contact roll; 0: roll held at zero */
  size_t dr_n;             /* cached Delta r function (built on first use), dr_y[i], dr_v[i] */
  double *dr_y, *dr_v;
  size_t nw, nr;       /* sizes of the selected side */
  double *wy, *wz, *wx, *gap; /* wheel points in the track frame, gap (sized for the larger side) */
  double *ry, *rz;            /* rail polyline in the track frame */
};

/* Side pose of the left-side computation (right side: mirrored inputs). */
#define VTG__SP_Y 0
#define VTG__SP_Z 1     /* axle height relative to z_nominal */
#define VTG__SP_ROLL 2
#define VTG__SP_YAW 3
#define VTG__SP_RY 4
#define VTG__SP_RZ 5
#define VTG__SP_RROLL 6
#define VTG__SP_N 7

/* Contact points of one wheel (side 0 left, 1 right) on its rail for a side pose given in left-side
 * coordinates (the right side mirrored): out[2 * VTG_CPG_N] (tread, flange), also in left-side
 * coordinates. Returns VTG_OK or VTG_E_RANGE (no overlap of wheel and rail, error recorded). */
int vtg__geom_side(vtg_contact_geometry *g, int side, const double sp[VTG__SP_N], double out[2 * VTG_CPG_N]);

#endif
