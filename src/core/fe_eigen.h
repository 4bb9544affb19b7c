/* fe_eigen.h - private: lowest modes of the constrained FE beam eigenproblem
 * K v = lambda M v (used by modes.c; not part of the public API).
 */
#ifndef BRIDGEDYN_FE_EIGEN_H
#define BRIDGEDYN_FE_EIGEN_H

#include <stddef.h>

#include <gsl/gsl_matrix.h>

#include "bridgedyn/error.h"
#include "fe_beam.h"

typedef enum {
  BD_FE_EIGEN_AUTO = 0,     /* dense up to BD_FE_EIGEN_DENSE_MAX DOFs, else subspace */
  BD_FE_EIGEN_DENSE = 1,    /* gsl_eigen_gensymmv on the dense matrices */
  BD_FE_EIGEN_SUBSPACE = 2  /* banded subspace iteration, Sturm-checked */
} bd_fe_eigen_method;

/* Above this many free DOFs AUTO uses subspace iteration (dense gensymmv
 * costs O(n^3): ~0.3 s at 400 DOFs, ~9 s at 1300 on a 2-core machine). */
#define BD_FE_EIGEN_DENSE_MAX 400

/* The q lowest eigenpairs, ascending: lambda[q] [rad^2/s^2] and V (n_free x q,
 * caller-allocated) with columns mass-normalised (v^T M v = 1).  SUBSPACE
 * falls back to DENSE when it does not converge or the Sturm count of
 * eigenvalues below the q-th disagrees.  *used (may be NULL) gets the
 * method that produced the result. */
bd_status bd_fe_eigen_lowest(const bd_fe_mesh *mesh, size_t q,
                             bd_fe_eigen_method method, double *lambda,
                             gsl_matrix *V, bd_fe_eigen_method *used,
                             bd_error *err);

#endif
