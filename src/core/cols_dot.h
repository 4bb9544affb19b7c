/* cols_dot.h - the product of a small dense matrix stored by columns with a
 * vector, in the summation order of one dot product per row (core-internal:
 * the interaction step's vehicle solve and damping, vbi_*.c, and the beam
 * record's modal sum, response_record.c).  Written out by hand rather than
 * through a BLAS dgemv: the sizes are 5-100, called once or twice per time
 * step, where a library call's overhead and its own summation order (results
 * would depend on the BLAS) cost more than the arithmetic. */
#ifndef BD_COLS_DOT_H
#define BD_COLS_DOT_H

#include <stddef.h>

/* s[p] (+)= sum_q At[q ldt + p] x[q] for p < np, q < nq (add: onto s,
 * else from 0.0): the product with a matrix stored by columns (column q at
 * At + q ldt), q ascending per row:
 * the order of one dot product, so the same rounding as the row-by-row
 * product.  Eight rows at a time, then four, two and one: independent sums
 * that the compiler keeps in vector registers, one load of x[q] for all of
 * them (the row-major form, four rows at once, took about twice the
 * instructions, and its leftover rows ran as one chain of additions).  The
 * blocks are written out one by one on purpose: one block function looping
 * over its width kept the sums in memory (5 % more instructions per
 * crossing in bench_vbi). */
static inline void bd_cols_dot(const double *restrict At, size_t ldt, const double *restrict x,
                               size_t nq, size_t np, int add, double *restrict s) {
  size_t p = 0;
  for (; p + 8 <= np; p += 8) {
    double a0 = add ? s[p] : 0.0, a1 = add ? s[p + 1] : 0.0, a2 = add ? s[p + 2] : 0.0;
    double a3 = add ? s[p + 3] : 0.0, a4 = add ? s[p + 4] : 0.0, a5 = add ? s[p + 5] : 0.0;
    double a6 = add ? s[p + 6] : 0.0, a7 = add ? s[p + 7] : 0.0;
    for (size_t q = 0; q < nq; q++) {
      const double *c = At + q * ldt + p, xq = x[q];
      a0 += c[0] * xq;
      a1 += c[1] * xq;
      a2 += c[2] * xq;
      a3 += c[3] * xq;
      a4 += c[4] * xq;
      a5 += c[5] * xq;
      a6 += c[6] * xq;
      a7 += c[7] * xq;
    }
    s[p] = a0;
    s[p + 1] = a1;
    s[p + 2] = a2;
    s[p + 3] = a3;
    s[p + 4] = a4;
    s[p + 5] = a5;
    s[p + 6] = a6;
    s[p + 7] = a7;
  }
  for (; p + 4 <= np; p += 4) {
    double a0 = add ? s[p] : 0.0, a1 = add ? s[p + 1] : 0.0, a2 = add ? s[p + 2] : 0.0;
    double a3 = add ? s[p + 3] : 0.0;
    for (size_t q = 0; q < nq; q++) {
      const double *c = At + q * ldt + p, xq = x[q];
      a0 += c[0] * xq;
      a1 += c[1] * xq;
      a2 += c[2] * xq;
      a3 += c[3] * xq;
    }
    s[p] = a0;
    s[p + 1] = a1;
    s[p + 2] = a2;
    s[p + 3] = a3;
  }
  for (; p + 2 <= np; p += 2) {
    double a0 = add ? s[p] : 0.0, a1 = add ? s[p + 1] : 0.0;
    for (size_t q = 0; q < nq; q++) {
      const double *c = At + q * ldt + p, xq = x[q];
      a0 += c[0] * xq;
      a1 += c[1] * xq;
    }
    s[p] = a0;
    s[p + 1] = a1;
  }
  for (; p < np; p++) {
    double a = add ? s[p] : 0.0;
    for (size_t q = 0; q < nq; q++) a += At[q * ldt + p] * x[q];
    s[p] = a;
  }
}

/* s += At x (bd_cols_dot onto s). */
static inline void bd_cols_dot_add(const double *restrict At, size_t ldt,
                                   const double *restrict x, size_t nq, size_t np,
                                   double *restrict s) {
  bd_cols_dot(At, ldt, x, nq, np, 1, s);
}

#endif
