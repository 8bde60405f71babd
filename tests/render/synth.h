/* synth.h - hand-made trajectories for the render tests and benchmark.
 *
 * A plausible walk written down directly, not simulated: each step lasts
 * `period`, the stance angle goes from 0.2 to -0.2 rad, the swing leg swings
 * from 0.2 to -0.2 rad, positions follow the paper's convention (hip =
 * stance + l1 (sin phi1, cos phi1), foot = hip + l2 (sin phi2, -cos phi2)),
 * then x mirrored as the simulator records it: the walker goes toward +x.
 * Samples lie on the frame clock plus a pre/post pair at every heel
 * strike, as the simulator writes them.
 */
#ifndef KICK_TEST_SYNTH_H
#define KICK_TEST_SYNTH_H

#include "sim/params.h"
#include "sim/trajectory.h"

struct synth_opts {
    int steps;        /* heel strikes */
    double period;    /* s per step */
    double amplitude; /* m: a sin^2 kick on the stance leg in each step (0: none) */
    int fall;         /* 1: after the last strike the walker falls forward */
};

/* Settings for the pictures: the paper's biped, W x H, FPS, SLOWDOWN. */
void synth_params(struct kick_params *p, int w, int h, double fps, double slowdown);

/* Fills TR (free with synth_free). 0 or -1. */
int synth_walk(struct kick_trajectory *tr, const struct kick_params *p,
               const struct synth_opts *o);

/* A trajectory of one sample at t = 0 in the given state (stance foot at
 * STANCE_X), for pixel checks of a known pose. */
int synth_pose(struct kick_trajectory *tr, const struct kick_params *p, double phi1,
               double phi2, double l1, double l2, double stance_x);

/* Positions of a sample from its angles, lengths and stance foot. */
void synth_positions(struct kick_sample *s);

void synth_free(struct kick_trajectory *tr);

#endif
