/* small_vector.h - the simulator's state vector with the busiest
 * operations (linear sum, WRMS norm, scale-add-multi, linear combination)
 * written for vectors of a few numbers, the same arithmetic as SUNDIALS'
 * serial vector bit for bit but without its set-up for long vectors
 * (small_vector.c says how much that is). Vectors cloned from it (CVODE's
 * and ARKODE's own) carry the operations too. */
#ifndef KICK_SMALL_VECTOR_H
#define KICK_SMALL_VECTOR_H

#include <nvector/nvector_serial.h>

/* Puts the operations on V, a serial vector, after any N_VEnableFusedOps.
 * 0, or -1 when V is not a serial vector. */
int kick_small_vector_ops(N_Vector v);

/* The error weights W = 1 / (rtol |Y| + atol) in one pass, the numbers
 * CVODE's and ARKODE's scalar tolerances give (they take |Y|, scale it by
 * rtol, add atol and invert, four vector operations a step), for the first
 * TESTED components; the others get weight 0: the integrator carries them
 * but leaves them out of its error test and its iterations' convergence
 * test (the WRMS norm here divides by the weighted components' count, so
 * they change no step; quantities that follow the state, like the
 * simulator's per-drive works). 0, or -1 when atol is 0 and some rtol |y|
 * is too (as theirs). */
int kick_small_vector_weights(N_Vector y, N_Vector w, double rtol, double atol, long tested);

#endif
