/* bridgedyn/bridge.h - the structural description of a beam bridge.
 *
 * A bridge is a straight Euler-Bernoulli beam over n_spans spans, with a
 * support at each end of every span (n_spans + 1 supports), and a
 * piecewise-constant section given as segments along the beam.  The struct is
 * transparent and holds no pointers: it is filled by the io layer (or by hand
 * in tests) and checked by bd_bridge_check().
 *
 * Conventions (used by every module): x [m] runs from the left end support
 * (x = 0) to the right end support (x = bd_bridge_length()).  Deflection w is
 * positive DOWNWARD, loads are positive downward (gravity), bending moment is
 * positive SAGGING (M = -EI w''), shear V = dM/dx.
 */
#ifndef BRIDGEDYN_BRIDGE_H
#define BRIDGEDYN_BRIDGE_H

#include <stddef.h>

#include "bridgedyn/deck.h"
#include "bridgedyn/error.h"

#ifdef __cplusplus
extern "C" {
#endif

#define BD_MAX_SPANS 16
#define BD_MAX_SEGMENTS 64
/* Longest span accepted [m]: catches unit slips (the longest spans built are
 * about 2 km) before they reach the eigen solver. */
#define BD_BRIDGE_MAX_SPAN 5000.0

typedef enum {
  BD_SUPPORT_PINNED = 0, /* w = 0, rotation free (hinge or roller) */
  BD_SUPPORT_FIXED = 1,  /* w = 0, rotation = 0 (built in) */
  BD_SUPPORT_FREE = 2    /* no restraint (cantilever tip); end supports only */
} bd_support_kind;

/* One segment of constant section. */
typedef struct {
  double length; /* [m] */
  double EI;     /* flexural rigidity [N m^2] */
  double mass;   /* mass per length incl. superimposed dead load [kg/m] */
} bd_segment;

typedef struct {
  size_t n_spans;
  double span[BD_MAX_SPANS];                 /* span lengths [m] */
  bd_support_kind support[BD_MAX_SPANS + 1]; /* left to right */
  size_t n_segments;
  bd_segment segment[BD_MAX_SEGMENTS];       /* lengths sum to the total length */
  double damping_ratio;                      /* modal damping ratio, all modes [-] */
  /* The deck across its width (deck.h); zero = the beam of every example. */
  bd_deck_type type;
  double width;                              /* deck width [m]; 0 = not given (beam) */
  bd_plate_props plate;                      /* BD_DECK_PLATE only */
  /* BD_DECK_BEAM_TORSION only, per segment (0 otherwise): */
  double GJ[BD_MAX_SEGMENTS];            /* Saint-Venant torsional rigidity [N m^2] */
  double polar_inertia[BD_MAX_SEGMENTS]; /* polar mass moment of inertia per length [kg m^2/m] */
} bd_bridge;

/* A simply supported uniform single span (convenience for tests, examples). */
bd_bridge bd_bridge_simple(double L, double EI, double mass, double zeta);

/* A uniform continuous beam over n equal or unequal spans, pinned supports. */
bd_bridge bd_bridge_continuous(size_t n_spans, const double *spans, double EI,
                               double mass, double zeta);

/* Total length [m]. */
double bd_bridge_length(const bd_bridge *b);

/* The longest of span[n] [m]: its index, the first of spans equal within a
 * relative 1e-12 (so that equal spans entered in different units pick the
 * same one); 0 when n is 0.  The one rule for "the longest span" (the 1959
 * method's reference span, the frequency band's L, the resonance alpha). */
size_t bd_span_longest(const double *span, size_t n);

/* bd_span_longest of the bridge's spans. */
size_t bd_bridge_longest_span(const bd_bridge *b);

/* Fundamental bending frequency [Hz] of a simply supported uniform span,
 * f1 = pi / (2 L^2) sqrt(EI / m): L [m], EI [N m^2], mass m [kg/m].  The one
 * copy of the formula (the design's cross-check f1_formula, the work budget's
 * frequency bound). */
double bd_span_f1_simple(double L, double EI, double mass);

/* Speed parameter alpha = v / (2 L f1) [-] of [HumarKashif1993] (the crossing
 * frequency v / (2 L) over f1): v [m/s], L [m], f1 [Hz].  The one copy of the
 * formula (simulate's results[].alpha on the longest span, the resonance alpha rows, the design's Humar-Kashif alphas). */
double bd_span_alpha(double v, double L, double f1);
/* Its inverse: the speed v = 2 alpha L f1 [m/s] at which a span of L [m]
 * and first frequency f1 [Hz] has the speed parameter alpha [-] (the
 * resonance check's speed at the peak alpha). */
double bd_span_alpha_speed(double alpha, double L, double f1);

/* Position of support k (0..n_spans) [m]. */
double bd_bridge_support_x(const bd_bridge *b, size_t k);

/* Section properties at x (the segment containing x; at a segment boundary
 * the segment to the right, at the right end the last one). */
const bd_segment *bd_bridge_segment_at(const bd_bridge *b, double x);

/* Total mass [kg]. */
double bd_bridge_mass(const bd_bridge *b);

/* 1 when the bridge is one span, pinned at both ends, uniform section (the
 * case with closed-form sine modes). */
int bd_bridge_is_simple_uniform(const bd_bridge *b);

/* Validate: counts, positive finite lengths/EI/mass, segment lengths summing
 * to the span total (relative 1e-9), spans <= BD_BRIDGE_MAX_SPAN, damping in
 * [0, 1), a stable structure; for the deck types of deck.h also the width,
 * GJ and polar inertia (beam_torsion: > 0 per segment), the plate rigidities
 * (Dx, Dy, Dxy, mass > 0, D1 >= 0, D1^2 <= Dx Dy) and the plate's one simply
 * supported span.
 * `where` prefixes the JSON path in messages (e.g. "$.bridge"). */
bd_status bd_bridge_check(const bd_bridge *b, const char *where, bd_error *err);

#ifdef __cplusplus
}
#endif

#endif
