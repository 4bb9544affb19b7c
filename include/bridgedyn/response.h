/* bridgedyn/response.h - bridge responses at sections and the DAF.
 *
 * A bd_response holds a grid of sections along the bridge and, for each, the
 * influence lines (deflection, moment) and modal values needed to turn modal
 * coordinates q_i(t) plus the current point forces into total responses.
 *
 * Method ("static + dynamic correction", Ref: [GonzalezSchmidt2017] eq. (14)-(15)):
 *   R(x,t) = R_static(x; forces at t) + sum_i R_i(x) (q_i(t) - q_i^s(t)),
 *   q_i^s = sum_j F_j phi_i(x_j) / w_i^2,
 * where R_static is exact (influence lines) and R_i is the modal response
 * (phi_i for deflection, -EI phi_i'' for moment).  With all modes this equals
 * the modal sum; with few modes it converges much faster for moments.
 * Support reactions (shear at the supports) are tracked the same way.
 *
 * DAF definitions (stated in every output):
 *   daf_* at the section of maximum static response (DAmF of [GonzalezSchmidt2017]):
 *       max_t R(x*, t) / max_pos R_static(x*),  x* = argmax_x max_pos R_static(x);
 *   fdaf_* anywhere: max_{x,t} R(x,t) / max_{x,pos} R_static(x) (FDAmF).
 * The static maxima are exact (bd_influence_extreme with the static axle
 * loads), not sampled from the time steps.  The time window is whatever the
 * caller records: the moving-force and VBI solvers record from the first axle's
 * entry until the last axle leaves, plus an optional free-vibration time.
 *
 * Ownership: bd_response_alloc allocates; bd_response_free (NULL-safe).
 * The bd_modes passed in must outlive the bd_response.  Not thread-safe: use
 * one bd_response per thread.  bd_response_record does not allocate.
 */
#ifndef BRIDGEDYN_RESPONSE_H
#define BRIDGEDYN_RESPONSE_H

#include <stddef.h>

#include "bridgedyn/bridge.h"
#include "bridgedyn/error.h"
#include "bridgedyn/influence.h"
#include "bridgedyn/modes.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct bd_response bd_response;

typedef struct {
  size_t sections_per_span;  /* uniform grid per span incl. ends (default 40) */
  size_t elements_per_span;  /* influence-line mesh (default 40) */
} bd_response_params;

bd_response_params bd_response_params_default(void);

/* Grid: sections_per_span equal divisions of every span (end points
 * included once), plus the extra sections x_extra[n_extra] [m] (output
 * sections asked for by the user; may be NULL). */
bd_status bd_response_alloc(const bd_modes *m, const bd_response_params *p,
                            const double *x_extra, size_t n_extra,
                            bd_response **out, bd_error *err);
void bd_response_free(bd_response *r);

size_t bd_response_sections(const bd_response *r);
double bd_response_section_x(const bd_response *r, size_t s); /* [m] */
/* Index of the grid section closest to x. */
size_t bd_response_find(const bd_response *r, double x);

/* Forget recorded maxima (start of a new crossing). */
void bd_response_reset(bd_response *r);

/* Record one instant t [s]: modal coordinates q[n_modes] [m kg^1/2] and
 * n_forces point forces force[j] [N, downward] at x_force[j] [m]; forces off
 * the bridge are ignored.  Updates the running maxima/minima and the "current"
 * values.  No allocation.  The maxima/minima are also refined between this
 * instant and the previous one (positions and forces taken as linear in t
 * between them): the exact static value where a force passes a section or a
 * support or enters/leaves the bridge (the kinks of the static response, with
 * the dynamic part interpolated), and the vertex of the parabola through the
 * last three instants at a smooth extreme; so a coarse time step loses no
 * peak.  Calls of one crossing must pass the same forces in the same order
 * (up to 64 forces refine; more: samples only). */
void bd_response_record(bd_response *r, double t, const double *q,
                        size_t n_forces, const double *x_force,
                        const double *force);
/* The same with the mode shapes at the forces given by the caller (a
 * solver that has them): phi[j * n_modes + i] = phi_i(x_force[j]) for the
 * forces on the bridge (other rows unused); NULL = evaluated here. */
void bd_response_record_phi(bd_response *r, double t, const double *q, size_t n_forces,
                            const double *x_force, const double *force, const double *phi);

/* Current (last recorded) values at section s. */
double bd_response_current_deflection(const bd_response *r, size_t s); /* [m] */
double bd_response_current_moment(const bd_response *r, size_t s);     /* [N m] */
/* Current reaction at support k (positive upward) [N]. */
double bd_response_current_reaction(const bd_response *r, size_t k);

/* Extremes of one span, as the envelopes of a continuous-beam program report
 * them: the largest sagging moment and deflection among the span's sections,
 * the recorded dynamic maximum at that same section and their ratio.  has_*
 * is 0 when no section of the span has a positive static value (a
 * cantilever's sagging moment). */
typedef struct {
  double x_left, x_right;          /* span ends [m] */
  int has_sagging;
  double static_max_moment;        /* [N m] */
  double x_static_moment;          /* its section [m] */
  double dynamic_max_moment;       /* max over t at that section [N m] */
  double daf_moment;               /* [-] */
  int has_deflection;
  double static_max_deflection;    /* [m] */
  double x_static_deflection;      /* [m] */
  double dynamic_max_deflection;   /* [m] */
  double daf_deflection;           /* [-] */
} bd_daf_span;

/* Extremes at one support: the hogging moment over it (interior supports and
 * fixed ends; has_hogging 0 where the static moment there is never
 * negative) and the reaction (has_reaction 0 at a free end). */
typedef struct {
  double x;                        /* support position [m] */
  int has_hogging;
  double static_min_moment;        /* most negative static moment [N m] */
  double dynamic_min_moment;       /* most negative over t [N m] */
  double daf_hogging;              /* ratio of the two [-] */
  int has_reaction;
  double static_max_reaction;      /* [N], positive upward */
  double dynamic_max_reaction;     /* [N] */
  double daf_reaction;             /* [-] */
  double static_min_reaction;      /* smallest static reaction [N] (< 0: uplift) */
  double dynamic_min_reaction;     /* smallest over t [N] */
} bd_daf_support;

typedef struct {
  /* deflection [m] */
  double static_max_deflection;  /* max over sections and positions */
  double x_static_deflection;    /* section of it [m] */
  double dynamic_max_deflection; /* max over t at that section */
  double t_dynamic_deflection;   /* [s] */
  double daf_deflection;         /* ratio [-] */
  double fdaf_deflection;        /* max anywhere / static max anywhere */
  double x_fdaf_deflection;      /* [m] */
  /* sagging moment [N m] */
  double static_max_moment;
  double x_static_moment;
  double dynamic_max_moment;
  double t_dynamic_moment;
  double daf_moment;   /* DAmF */
  double fdaf_moment;  /* FDAmF */
  double x_fdaf_moment;
  /* hogging moment (continuous spans; 0 when none) [N m, negative] */
  double static_min_moment;
  double x_static_min_moment;
  double dynamic_min_moment;
  double daf_hogging;
  /* largest support reaction (end shear) [N] */
  double static_max_reaction;
  size_t support_static_reaction;
  double dynamic_max_reaction;
  double daf_reaction;
  /* per span and per support (left to right) */
  size_t n_spans;
  bd_daf_span span[BD_MAX_SPANS];
  size_t n_supports;
  bd_daf_support support[BD_MAX_SPANS + 1];
} bd_daf;

/* Validate a vehicle given as point forces: n_axles >= 1, finite loads with a
 * positive total [N], finite offsets >= 0 [m].  BD_ERR_INPUT with where = fn. */
bd_status bd_response_check_vehicle(const char *fn, const double *force, const double *offset,
                                    size_t n_axles, bd_error *err);

/* Combine the recorded dynamic maxima with the exact static extremes of the
 * vehicle with static axle loads force[j] at offset[j] (see influence.h)
 * travelling towards +x.  Non-finite or zero static maxima give daf = 0 and
 * BD_ERR_NUMERIC. */
/* The largest relative change |a - ref| / ref of the supports' reaction
 * DAFs of two records of the same bridge (the convergence checks: a at the
 * sweep's step or modes, ref at half the step or twice the modes) over the
 * supports with a reaction in both [-]; -1 when no support has one. */
double bd_daf_reaction_change(const bd_daf *a, const bd_daf *ref);

bd_status bd_response_daf(const bd_response *r, const double *force,
                          const double *offset, size_t n_axles, bd_daf *out,
                          bd_error *err);
/* The same for a vehicle travelling in `direction` (+1 towards +x, -1
 * towards -x); offset[j] is behind the front axle in the direction of
 * travel.  The static reference of a -x crossing is the forward extreme of
 * the mirrored axle order (bd_response_mirror_offsets). */
bd_status bd_response_daf_dir(const bd_response *r, const double *force,
                              const double *offset, size_t n_axles, int direction,
                              bd_daf *out, bd_error *err);

/* Offsets of the same axles seen from the other end: out[j] = max(offset) -
 * offset[j] (a vehicle travelling towards -x has the static extremes of
 * this one travelling towards +x).  out may not alias offset. */
void bd_response_mirror_offsets(const double *offset, size_t n_axles, double *out);

/* Compute and keep the exact static extremes of this vehicle (direction as
 * in bd_response_daf_dir) so that later bd_response_daf* calls and clones
 * reuse them.  The static part of a sweep is then paid once, not per
 * thread. */
bd_status bd_response_prepare_static(bd_response *r, const double *force,
                                     const double *offset, size_t n_axles, int direction,
                                     bd_error *err);

/* The exact static extremes alone (no crossing needed): per span the largest
 * sagging moment and deflection among its sections, per support the most
 * negative moment over it and the reaction range, for the vehicle travelling
 * in `direction`.  Fields as in bd_daf_span / bd_daf_support with the
 * dynamic and DAF fields 0. */
typedef struct {
  size_t n_spans;
  bd_daf_span span[BD_MAX_SPANS];
  size_t n_supports;
  bd_daf_support support[BD_MAX_SPANS + 1];
} bd_static_envelope;

bd_status bd_response_static_envelope(bd_response *r, const double *force,
                                      const double *offset, size_t n_axles, int direction,
                                      bd_static_envelope *out, bd_error *err);

/* A new bd_response for another thread sharing src's grid, influence lines
 * and modal tables (read-only after bd_response_alloc) and starting with a
 * copy of its static extremes; it has its own recording state.  src must
 * outlive the clone; free the clone with bd_response_free (it frees only
 * what it owns). */
bd_status bd_response_clone(const bd_response *src, bd_response **out, bd_error *err);

#ifdef __cplusplus
}
#endif

#endif
