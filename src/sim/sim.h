/* sim.h - one run of the walker: hybrid integration of steps and strikes.
 *
 * Each call owns its own SUNContext and CVODE memory, so runs on different
 * threads need no locks.
 */
#ifndef KICK_SIM_H
#define KICK_SIM_H

#include <signal.h>

#include "sim/params.h"
#include "sim/trajectory.h"

struct kick_sim_options {
    double sample_dt;   /* s between samples on the frame clock (lesson.h: kick_sample_dt,
                           over kick_samples_per_frame for pictures); 0: only events */
    int record_samples; /* 0: keep strikes and outcome only (sweeps, benchmarks) */
    volatile sig_atomic_t *stop; /* when non-NULL and set, end as interrupted */
    int no_events;      /* 1: the equations of motion only, no strikes or falls
                           (the free double pendulum, for conservation checks) */
    /* Heel strikes before the run's start whose kicks may still be pending
     * or running at t = 0 (pulse profile), as times < 0, most recent first;
     * the stance leg after the most recent one is leg 1, then 0, 1, ...
     * (t = 0 itself counts as a strike with leg 0 as the stance leg). This
     * starts a run in the middle of a gait whose kicks run through strikes. */
    const double *prior_strikes;
    int n_prior_strikes;
};

/* Simulates the run described by p from p->run. Always fills *out (free it
 * with kick_trajectory_free); returns 0 when the run could be simulated
 * (whatever its outcome) and -1 only on solver failure or out of memory,
 * with the reason in out->reason. */
int kick_simulate(const struct kick_params *p, const struct kick_sim_options *o,
                  struct kick_trajectory *out);

#endif
