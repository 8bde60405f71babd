/* stride.h - the step-to-step (stride) map on the section just after a heel strike.
 *
 * The section. Just after a heel strike, after the legs swapped roles, the
 * new swing foot (the old stance foot) is still on the floor, so
 *     l1 cos phi1 = l2 cos phi2
 * ties phi2 to phi1 and the leg lengths at that instant. With equal legs
 * phi2 = phi1 (= alpha); when a kick on one leg runs through the strike
 * the legs differ and phi2 = acos(l1 cos phi1 / l2) (same sign as phi1).
 * Either way phi2 is not a free coordinate of the section, so the state is
 *
 *     x = (phi1, dphi1, dphi2, carry...)
 *
 * where carry is what of the actuation crosses a strike:
 *   - profile = sine: its phase at the strike, theta = omega t + phase
 *     (mod 2 pi); one coordinate. The gait is period-one when the phase
 *     comes back the same modulo 2 pi (the step lasts a whole number of
 *     periods).
 *   - profile = pulse whose bumps (delay + width) can last longer than a
 *     step: the durations tau_1..tau_K of the K steps before this one (most
 *     recent first), which place the earlier strikes' bumps that are still
 *     pending or running. K is the smallest number that covers delay +
 *     width (with a margin, see kick_stride_init); the map is only defined
 *     where delay + width <= tau_1 + ... + tau_K (older bumps are over).
 *   - otherwise nothing.
 *
 * One application: simulate from the section state for exactly one step
 * (run.steps = 1; for the sine actuation.phase = theta; for pulses the
 * earlier strikes at -tau_1, -tau_1 - tau_2, ...) and read the state just
 * after the heel strike that ends it; the carry moves on (theta + omega T,
 * or (T, tau_1, ..., tau_{K-1})).
 */
#ifndef KICK_STRIDE_H
#define KICK_STRIDE_H

#include "sim/params.h"
#include "model/drive.h" /* enum kick_carry: what the drives carry */
#include "sim/trajectory.h"

#define KICK_STRIDE_MAX_CARRY 4                      /* step durations carried */
#define KICK_STRIDE_MAX_DIM (3 + KICK_STRIDE_MAX_CARRY) /* phi1, dphi1, dphi2, carry */


struct kick_stride_map {
    struct kick_params p; /* the run's settings */
    int n;                /* dimension of x: 3 + carry */
    enum kick_carry carry;
    int n_durations;      /* K (KICK_CARRY_DURATIONS) */
    int first_step_known; /* 1: first_step holds the step simulated from p->run */
    double first_step;    /* s, that step's duration (0 when it fell) */
};

/* What one application of the map gives. */
struct kick_stride {
    double x_next[KICK_STRIDE_MAX_DIM]; /* the next section state */
    double phi2;            /* rad, the swing angle of the section state x (derived) */
    double period;          /* s, the step's duration */
    double step_length;     /* m */
    double impact_loss;     /* J, at the strike that ends the step */
    double actuator_work;   /* J, over the step */
    struct kick_state pre, post; /* the strike, as in struct kick_strike */
    enum kick_outcome outcome; /* walking when the step ended with a heel strike */
    char reason[256];
};

/* Sets the map up for the run's settings p (p->run is only used to size
 * the carry: for pulses one step T0 is simulated from it, and K is 0 when
 * delay + width <= 0.7 T0, else ceil((delay + width) / (0.7 T0))). Returns
 * 0, or -1 with a message (the kicks would need more carried durations
 * than KICK_STRIDE_MAX_CARRY). */
int kick_stride_init(struct kick_stride_map *m, const struct kick_params *p, char *err,
                     size_t errlen);

/* Sets the map up with an explicit number of carried durations (pulses;
 * ignored otherwise). K = 0 is the map of kicks that end within the step. */
int kick_stride_init_k(struct kick_stride_map *m, const struct kick_params *p, int k,
                       char *err, size_t errlen);

/* The section state nearest the run's initial state: (phi1, dphi1, dphi2)
 * from p->run, the sine's phase at t = 0, and for carried durations the
 * duration of the first step simulated from p->run (or 1 s if it falls). */
void kick_stride_guess(const struct kick_stride_map *m, double *x);

/* The settings and earlier strikes that start a run on section state x:
 * *p = the map's settings with p->run set from x (phi2 derived) and, for
 * the sine, actuation.phase = x[3]; prior[0..*n_prior) = the times (< 0,
 * most recent first) of earlier strikes whose bumps are still pending or
 * running at t = 0. Returns 0, or -1 with a message when x is not a state
 * of the section (e.g. no phi2 satisfies l1 cos phi1 = l2 cos phi2). */
int kick_stride_start(const struct kick_stride_map *m, const double *x,
                      struct kick_params *p, double *prior, int *n_prior, char *err,
                      size_t errlen);

/* Applies the map once. Returns 0 when the step ended with a heel strike
 * (out->x_next is the next state), 1 when it did not (the walker fell, or
 * x is outside the map's domain; out->reason says why), -1 on a solver
 * failure. */
int kick_stride_apply(const struct kick_stride_map *m, const double *x,
                      struct kick_stride *out);

/* x_next - x with angle-valued coordinates (the sine's phase) wrapped to
 * (-pi, pi]: zero at a fixed point. */
void kick_stride_residual(const struct kick_stride_map *m, const double *x,
                          const double *x_next, double *r);

/* 1 when coordinate i of x is a phase (differences wrap modulo 2 pi). */
int kick_stride_is_phase(const struct kick_stride_map *m, int i);

/* The name of coordinate i ("phi1", "dphi1", "dphi2", "phase", "tau1", ...). */
const char *kick_stride_coord_name(const struct kick_stride_map *m, int i);

/* Wraps an angle to (-pi, pi]. */
double kick_wrap_angle(double a);

#endif
