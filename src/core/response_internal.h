/* response_internal.h - private to the response module (response*.c): the
 * object's layout and the functions the files of the module share.
 *
 * Files: response.c (grid, tables, lifecycle), response_record.c (one
 * instant: static part, modal part, running extremes), response_peak.c (the
 * maxima between samples), response_daf.c (static extremes, DAF, envelope).
 */
#ifndef BD_RESPONSE_INTERNAL_H
#define BD_RESPONSE_INTERNAL_H

#include <stddef.h>

#include "bridgedyn/bridge.h"
#include "bridgedyn/influence.h"
#include "bridgedyn/modes.h"
#include "bridgedyn/response.h"

/* Gauss-Legendre points per grid interval for the modal reactions: 10 points
 * integrate polynomials of degree 19 exactly; the integrand (sine mode or
 * piecewise-cubic FE shape, times a cubic influence line) is smooth or has
 * only curvature jumps inside an interval. */
#define BD_RESPONSE_GAUSS_POINTS 10
/* Two sections closer than this fraction of the bridge length are one. */
#define BD_RESPONSE_MERGE_REL 1e-9
/* A static hogging moment smaller in magnitude than this fraction of the
 * sagging maximum is treated as "no hogging" (simple spans give exactly 0,
 * rounding gives ~1e-16). */
#define BD_RESPONSE_HOGGING_REL 1e-9

typedef struct {
  double max, t_max, min, t_min;
} bd_track;

/* Points per block of the record's modal sum: the widest block of bd_cols_dot (cols_dot.h), so
 * that a padded row runs in whole blocks. */
#define BD_RESPONSE_MODAL_BLOCK 8

/* Peaks between samples (bd_response_record): the last recorded instant,
 * per point the dynamic part and the total there and one sample before, and
 * the state of the last interval at the point (BD_PEAK_ROUGH: it had a
 * kink, or was not refined; else the sign of its rise). */
#define BD_RESPONSE_PEAK_FORCES 64 /* more forces than this: samples only */
#define BD_PEAK_ROUGH 2            /* state: no smooth peak can end this interval */
/* n_ev of a record whose event sections did not fit in ev_sec (more forces than
 * BD_RESPONSE_PEAK_FORCES): acc is then cleared whole. */
#define BD_RESPONSE_EV_OVERFLOW ((size_t)-1)
typedef struct {
  double t1, t2;                 /* last and previous recorded times [s] */
  size_t nf;                     /* forces at t1 */
  double x1[BD_RESPONSE_PEAK_FORCES], f1[BD_RESPONSE_PEAK_FORCES];
  double *buf;                   /* the allocation of the five arrays below */
  double *dyn, *dnew;            /* dynamic part at t1 and at t: w[ns], m[ns], r[nsup]
                                  * (np_pad entries each) */
  double *v0, *v1, *v2;          /* totals at t, t1, t2 (same layout; rotated) */
  signed char *state;            /* per point, of the interval that ends at the last
                                  * recorded instant: -1, 0, +1 the sign of its rise
                                  * v(t1) - v(t2) (written while recording), or
                                  * BD_PEAK_ROUGH (written by the refinement: a kink
                                  * at the point, or the instant not refined) */
  size_t *cand, n_cand;          /* work (np allocation): the points whose sample at
                                  * t1 is an extreme of the last three, found while
                                  * recording t (in the record's order) */
} bd_peak;

struct bd_response {
  const bd_modes *m;
  const bd_bridge *b;
  size_t nm, ns, nsup;
  double length;   /* [m] */
  double x_sup[BD_MAX_SPANS + 1]; /* support positions [m] */
  size_t sup_sec[BD_MAX_SPANS + 1]; /* the first section past each (ns if none) */
  size_t n_rs;     /* restrained (not free) supports, with a reaction */
  size_t rs_idx[BD_MAX_SPANS + 1]; /* their support indices */
  int uniform_ei;  /* one EI over the whole beam: deflections by statics */
  double EI0;      /* that EI [N m^2] */
  double *x;       /* ns section positions [m], ascending */
  bd_influence *il_w, *il_m, *il_r;
  size_t np;       /* points: ns deflections, ns moments, nsup reactions */
  double *reac_s;  /* nsup x nm modal reactions [N per unit q] */
  size_t np_pad;   /* np rounded up to a multiple of BD_RESPONSE_MODAL_BLOCK: the rows of
                    * modal_t, zero past np, so that the modal sum runs in whole blocks */
  double *modal_t; /* nm x np_pad: mode i's response at point p, modal_t[i * np_pad + p]
                    * (deflection [kg^-1/2], moment, reaction per unit q); mode-major
                    * so that the record's sum over the modes runs along the points */
  double *inv_w2;  /* nm: 1/w_i^2 [s^2] */
  /* Everything above is read-only after bd_response_alloc and shared by
   * clones (bd_response_clone); owns_tables is 0 in a clone.  Below: the
   * recording state, owned by every object. */
  int owns_tables;
  double *phi_buf; /* nm work */
  double *dq;      /* nm work: q - q^s */
  double *acc;     /* 4 ns work: the free-body sums that start at each section; all 0
                    * between records (a record clears the entries it wrote) */
  size_t ev_sec[BD_RESPONSE_PEAK_FORCES + BD_MAX_SPANS + 1]; /* work: the sections whose
                    * acc entries the record wrote (distinct), while they fit */
  size_t n_ev;     /* their count; BD_RESPONSE_EV_OVERFLOW when they did not fit */
  /* work: per force j < BD_RESPONSE_PEAK_FORCES, where its last searches
   * ended (the first section past it, its element of the reaction lines'
   * mesh): the next record's searches start there (any value is valid) */
  size_t hint_sec[BD_RESPONSE_PEAK_FORCES], hint_el[BD_RESPONSE_PEAK_FORCES];
  double *il_buf;  /* ns work: one influence line at all sections */
  bd_track *tr_w, *tr_m, *tr_r;  /* running extremes: one allocation (tr_w) of np,
                                  * in point order */
  size_t n_recorded;
  bd_peak pk;      /* refinement between samples (see "peaks between samples") */
  /* static extremes of the last vehicle given (forward offsets): per
   * section max deflection, max and min moment; per support max and min
   * reaction (0 at free supports) */
  double *st_wmax, *st_mmax, *st_mmin, *st_rmax, *st_rmin;
  double *veh;          /* key: force[0..veh_n) then offset[0..veh_n) */
  size_t veh_n;
  int veh_valid;
};

/* Index of the first of the n ascending positions x with x > xe (n if
 * none): bisection without branches (a select, i.e. a conditional move; the
 * forces' positions make the comparisons unpredictable). */
static inline size_t bd_response_first_above(const double *x, size_t n, double xe) {
  if (n == 0) return 0;
  const double *base = x;
  size_t len = n;
  while (len > 1) {
    size_t half = len / 2;
    base = base[half - 1] <= xe ? base + half : base;
    len -= half;
  }
  return (size_t)(base - x) + (*base <= xe);
}

/* The same index, walked to from `hint` (any value): a few comparisons for a
 * position that moved little since the hint was found (a NaN: bisection). */
static inline size_t bd_response_first_above_from(const double *x, size_t n, double xe,
                                                   size_t hint) {
  if (!(xe == xe)) return bd_response_first_above(x, n, xe);
  size_t s = hint < n ? hint : n;
  while (s > 0 && x[s - 1] > xe) s--;
  while (s < n && x[s] <= xe) s++;
  return s;
}

/* v into the running extremes of tr at time t [s]. */
static inline void bd_response_track(bd_track *tr, double v, double t) {
  if (v > tr->max) {
    tr->max = v;
    tr->t_max = t;
  }
  if (v < tr->min) {
    tr->min = v;
    tr->t_min = t;
  }
}

/* 1 when the instant t with nf forces can be refined against the last one
 * (the same forces, later in time). */
static inline int bd_response_peak_ok(const bd_response *r, double t, size_t nf) {
  const bd_peak *pk = &r->pk;
  return r->n_recorded > 0 && nf == pk->nf && nf <= BD_RESPONSE_PEAK_FORCES && t > pk->t1;
}

/* response_peak.c: refine the maxima inside (t1, t] (r->pk.v0 and r->pk.dnew
 * hold the totals and dynamic parts at t, point order; r->pk.cand the
 * candidates of a smooth peak when bd_response_peak_ok and a second
 * interval) and rotate the peak state: afterwards r->pk.v1 holds the
 * current totals. */
void bd_response_peak_refine(bd_response *r, double t, size_t nf, const double *x,
                             const double *f);

#endif
