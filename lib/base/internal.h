/*
 * libchute internal helpers shared by every module: error messages kept per handle,
 * argument checks. Not installed. Internal symbols use the chute_i_ prefix: hidden in the shared library,
 * and still namespaced in the static one, where they are global.
 */
#ifndef CHUTE_INTERNAL_H
#define CHUTE_INTERNAL_H

#include <math.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include "chute/chute.h"

#define CH_ERRMSG_SIZE 512

/* Each handle embeds one of these: the message of the last failure on that handle. */
typedef struct chute_i_error {
    char msg[CH_ERRMSG_SIZE];
} chute_i_error;

#if defined(__GNUC__)
#define CH_PRINTF(a, b) __attribute__((format(printf, a, b)))
#else
#define CH_PRINTF(a, b)
#endif

/* Formats the message into err (if not NULL) and returns status, so callers can write
 * `return chute_i_fail(&h->err, CHUTE_E_INVALID_ARG, "...", ...);`. */
int chute_i_fail(chute_i_error *err, int status, const char *fmt, ...) CH_PRINTF(3, 4);
int chute_i_vfail(chute_i_error *err, int status, const char *fmt, va_list ap);
/* Copies a message into a caller's buffer (NULL or size 0 accepted). */
void chute_i_copy_message(char *buf, size_t size, const char *msg);
/* A constructor's failure: *out = NULL (if out), message into the caller's errbuf, status back. */
int chute_i_create_fail(char *errbuf, size_t size, int status, const char *fmt, ...) CH_PRINTF(4, 5);
static inline void chute_i_clear(chute_i_error *err) { if (err) err->msg[0] = '\0'; }

/* Argument checks: each returns CHUTE_OK or fails with a message naming `name` and the value. */
int chute_i_check_finite(chute_i_error *err, const char *name, double v);
int chute_i_check_positive(chute_i_error *err, const char *name, double v);      /* finite and > 0 */
int chute_i_check_nonnegative(chute_i_error *err, const char *name, double v);   /* finite and >= 0 */
int chute_i_check_vec3(chute_i_error *err, const char *name, const double *v);   /* non-NULL, finite */
int chute_i_check_table_x(chute_i_error *err, const char *name, size_t n, const double *x, size_t min_n);
int chute_i_check_array_finite(chute_i_error *err, const char *name, size_t n, const double *v);
/* Symmetric (to 1e-9 relative) positive definite 3x3, via Cholesky. */
int chute_i_check_inertia(chute_i_error *err, const char *name, const double J[9]);

/*
 * The numerical settings of chute_param (params.c): the one place where their defaults and
 * bounds live. chute_i_param_default gives the default; chute_i_check_param fails with
 * "<label> must be in [min, max], got v" (label NULL: the setting's dotted name) when v is
 * out of bounds, NaN, or not whole for an integer setting.
 */
double chute_i_param_default(int param);
int chute_i_check_param(chute_i_error *err, int param, const char *label, double v);

/*
 * Physical ranges: the one place where the library states which values of a physical
 * quantity it accepts (docs/api.md, "Physical ranges"). They are not tuning knobs (those are
 * the chute_param settings of params.c) but sanity bounds, a few orders of magnitude beyond
 * any parachute system on either side, chosen so that no product the equations of motion
 * form from them (k e, rho v^2 S, m g, J w x w) can overflow or lose every digit to
 * underflow, and so that a denormal or a 1e200 typed by mistake is refused with its range and
 * unit instead of turning into inf or 0 in mid-run. The model's own validity is narrower
 * (docs/model.md); inside these bounds the library computes, outside it refuses.
 */
#define CH_MASS_MIN_KG 1e-6         /* a milligram: below it nothing flies as a rigid body */
#define CH_MASS_MAX_KG 1e7          /* 10 000 t, 400 times the heaviest air drop */
#define CH_INERTIA_MIN_KG_M2 1e-12  /* principal moments: a 1 mg body of 1 mm */
#define CH_INERTIA_MAX_KG_M2 1e12   /* 1e7 kg at 300 m of gyration radius */
#define CH_LENGTH_MIN_M 1e-5        /* line lengths: 10 um (the stress tests use 0.1 mm lines) */
#define CH_LENGTH_MAX_M 1e4         /* 10 km of line; also bounds body-frame points and offsets */
#define CH_DIAMETER_MIN_M 1e-3      /* canopy diameter D0: 1 mm .. 1 km */
#define CH_DIAMETER_MAX_M 1e3
#define CH_AREA_MIN_M2 1e-8         /* reference areas: 0 (no drag) or 1 cm^2/10^4 .. 1 km^2 */
#define CH_AREA_MAX_M2 1e6
#define CH_STIFFNESS_MIN_N_M 1e-6   /* line stiffness, also the steepest segment of a line law */
#define CH_STIFFNESS_MAX_N_M 1e12
#define CH_DAMPING_MAX_N_S_M 1e9    /* line damping: 0 .. 1e9 N s/m */
#define CH_TENSION_MAX_N 1e12       /* line-law tensions */
#define CH_COEF_MAX 100.0           /* |c_t|, |c_n|, c_d, coefficient scales, added-mass factors */
#define CH_SPEED_MAX_M_S 300.0      /* wind components: |v| <= 300 m/s (no wind on Earth is faster) */
#define CH_PSI_MAX_M_S 200.0        /* gust amplitude psi */
#define CH_WIND_SCALE_MAX 100.0     /* |mean wind scale| */
#define CH_WIND_VERTICAL_MAX 100.0  /* |vertical wind offset|, m/s: beyond the strongest convective updrafts (~50 m/s) */
#define CH_ALTITUDE_MIN_M (-1e4)    /* altitudes (wind and atmosphere tables, gust zones, anchor z): */
#define CH_ALTITUDE_MAX_M 1e6       /* 10 km below sea level .. 1000 km (US1976 itself: -5 .. 86 km) */
#define CH_HORIZONTAL_MAX_M 1e7     /* |x|, |y| of an inertial point: a quarter of the Earth's girth */
#define CH_DENSITY_MAX_KG_M3 1e4    /* air density 0 .. 1e4 kg/m^3 (water is 1e3) */
#define CH_TEMPERATURE_MIN_K 1.0    /* temperature 1 K .. 1e4 K */
#define CH_TEMPERATURE_MAX_K 1e4
#define CH_PRESSURE_MAX_PA 1e8      /* pressure 0 .. 1000 bar */

/*
 * Range checks: each fails with "<name> must be in [lo, hi] <unit>, got v" (or "must be 0 or
 * in [lo, hi] <unit>" for the _or_zero form, "|<name>| must be at most hi <unit>" for the
 * magnitude form), NaN and infinities included. unit may be "" for a pure number.
 */
int chute_i_check_range(chute_i_error *err, const char *name, double v, double lo, double hi, const char *unit);
int chute_i_check_range_or_zero(chute_i_error *err, const char *name, double v, double lo, double hi,
                                const char *unit);
int chute_i_check_magnitude(chute_i_error *err, const char *name, double v, double max, const char *unit);
/* Every element of v[0..n-1] in [lo, hi], the message naming "name[i]". v non-NULL. */
int chute_i_check_array_range(chute_i_error *err, const char *name, size_t n, const double *v, double lo, double hi,
                              const char *unit);
/* Each component of a (non-NULL) 3-vector: |v[i]| <= max. */
int chute_i_check_vec3_magnitude(chute_i_error *err, const char *name, const double *v, double max, const char *unit);
/* An inertia (chute_i_check_inertia) whose principal diagonal is within the physical range. */
int chute_i_check_body_inertia(chute_i_error *err, const char *name, const double J[9]);

/*
 * Opens path for reading as a text file: a regular file only. A directory, FIFO, device or
 * socket is CHUTE_E_IO with a message saying so ("cannot read <what> <path>: ..."): a FIFO
 * without a writer would block the caller for ever, /dev/zero would never end. O_CLOEXEC: a
 * library must not hand its descriptors to the caller's child processes.
 */
int chute_i_open_regular(chute_i_error *err, const char *path, const char *what, FILE **out);

/* Index of name in names[0 .. n-1] into *out: the _find() functions of the runtime enums. */
int chute_i_find_name(const char *const *names, int n, const char *name, int *out);

#define CH_TRY(expr) do { int chute_i_try_rc_ = (expr); if (chute_i_try_rc_ != CHUTE_OK) return chute_i_try_rc_; } while (0)

#endif
