/* trajectory.h - what one simulated run produced: samples, strikes, outcome.
 *
 * This is the only thing the renderer and the writers read of a run; it
 * holds nothing of CVODE. Positions are in the floor frame (x along the
 * floor, toward -x is forward; y normal to the floor, up), measured from the
 * first stance foot, so the slope only tilts gravity, not the coordinates.
 */
#ifndef KICK_TRAJECTORY_H
#define KICK_TRAJECTORY_H

#include <stddef.h>

#include "model/biped.h"
#include "model/drive.h"

/* One instant of the run. Samples come on the frame clock plus every event
 * instant; a heel strike gives two samples with the same t (pre, post). */
struct kick_sample {
    double t;            /* s since the start of the run */
    long tick;           /* k for the k-th instant of the sampling clock (t = k dt),
                            -1 for an event instant (a strike, the end) */
    int step;            /* heel strikes so far */
    int stance_leg;      /* physical leg (0 or 1) that is the stance leg */
    double phi1, phi2;   /* rad, stance and swing leg angles (paper's) */
    double dphi1, dphi2; /* rad/s */
    double l1, l2;       /* m, stance and swing leg lengths */
    double dl1, dl2;     /* m/s, their rates (> 0: the leg extends) */
    /* positions in the floor frame, forward +x (the paper's x mirrored:
     * docs/physics.md), from the first stance foot */
    double stance_x;     /* m, stance foot (on the floor, y = 0) */
    double hip_x, hip_y; /* m */
    double foot_x, foot_y; /* m, swing foot */
    double energy;       /* J, kinetic + gravitational (zero at the first stance foot)
                            + the hip spring's stored energy: the walker's energy */
    double kinetic;      /* J, of that the kinetic energy */
    double hip_torque;   /* N m between the legs from the drives (Q1 = Q2), > 0 opens them */
    double work;         /* J, the drives' work since the run's start (pushes included;
                            a spring's is not work: its energy is in `energy`) */
};

/* One heel strike: the state just before the impulse and just after it,
 * after the legs swapped roles (paper's convention both times). */
struct kick_strike {
    int step;              /* 1 for the first strike */
    double t;              /* s */
    struct kick_state pre;  /* just before the impulse */
    struct kick_state post; /* just after it, roles swapped */
    double energy_pre, energy_post; /* J, kinetic + gravitational + spring */
    double impact_loss;    /* J, energy_pre - energy_post, plus what the drives put in
                              at the strike (the push-offs) */
    double actuator_work;  /* J, done by the actuators over the step ending here,
                              the push-offs at this strike included: the sum of
                              work[] over the drives on record, in table order */
    double work[KICK_N_DRIVES]; /* J, of that each drive's (enum kick_drive_id) */
    double feedback_value; /* the value the feedback set at this strike, from its
                              post-strike state, for the step that starts here (in the
                              setting's unit); NaN without feedback */
    double push_work;      /* J, of that the push-offs' at this strike */
    double impulse_normal; /* N s, the floor's normal impulse on the striking foot */
    double friction_needed; /* |tangential| / normal impulse: the friction coefficient
                               the no-slip strike needs */
    double impulse_tangential; /* N s, the floor's impulse along it on the striking foot
                                  (> 0: forward, +x) */
    double push_impulse;   /* N s, the push-off at this strike (0: none) */
    int push_after;        /* 1: the push came just after the strike, 0: before */
    /* kinetic energy per mass, J: [0] hip, [1] striking foot, [2] trailing
     * foot; just before, right after the impulse (before the pin of the new
     * stance foot), and after the pin (model/impact.h) */
    double ke_pre[3], ke_free[3], ke_post[3];
    double step_length;    /* m, old stance foot to new stance foot */
    double stance_x;       /* m, where the new stance foot is (forward +x) */
    /* Rocking back over the step ending here (the walker advances as phi1
     * decreases, so these do not depend on which way x points): the time
     * the stance leg rotated backwards (dphi1 > 0), that time's share of
     * the step, and the hip's travel against the walking direction (the sum
     * of every stretch where it moved back, m), each found from the roots
     * of dphi1 and of the hip's velocity, not from samples. */
    double rock_back_time;     /* s */
    double rock_back_share;    /* rock_back_time / the step's duration */
    double rock_back_distance; /* m */
};

enum kick_outcome {
    KICK_OUTCOME_WALKING,        /* reached its step or time budget */
    KICK_OUTCOME_FELL,           /* hip down, tipped back, no strike in time, scuffed, foot
                                    through the floor */
    KICK_OUTCOME_DOUBLE_SUPPORT, /* the trailing foot would be pushed into the floor */
    KICK_OUTCOME_SOLVER_FAILED,  /* CVODE gave up; reason holds its message */
    KICK_OUTCOME_INTERRUPTED     /* a signal asked us to stop */
};

struct kick_trajectory {
    struct kick_sample *samples;
    size_t n_samples, cap_samples;
    struct kick_strike *strikes;
    size_t n_strikes, cap_strikes;
    enum kick_outcome outcome;
    enum kick_feedback_setting feedback; /* what the feedback sets (NONE: no feedback) */
    char reason[256];      /* one sentence for a person: why the run ended */
    double t_end;          /* s */
    double distance;       /* m walked forward (positive), first to last stance foot */
    double actuator_work;  /* J over the steps that ended with a strike */
    double work_unfinished; /* J over the step the end cut short (the run's total is
                               actuator_work + work_unfinished) */
    /* The drives whose work is on record (steps.csv's work_<drive>): every
     * active drive that moves a leg, has a force or pushes at strikes, in
     * table order; feedback only sets another's value. */
    int n_work;
    enum kick_drive_id work_id[KICK_N_DRIVES];
    double drive_work[KICK_N_DRIVES];            /* J, each drive's over the finished steps */
    double drive_work_unfinished[KICK_N_DRIVES]; /* J, and over the step the end cut short */
    double feedback_start; /* its value at the run's start, set from the initial state */
    /* m, the lowest the swing foot came: the least of its height at the
     * lowest points of its path (gait analysis's minimum foot clearance,
     * in mid-swing) and at the run's end if that came mid-swing; < 0 where
     * it passed below the floor (a scuff); NaN when it had no such point.
     * The heel strikes, where it is on the floor by definition, do not
     * count. */
    double foot_clearance_min;
    double foot_clearance_min_t; /* s, when (NaN with it) */
    /* Rocking back over the whole run, the step the end cut short included
     * (kick_strike's rock_back_* for each finished step); NaN without
     * events (no_events). */
    double rock_back_time;     /* s with the stance leg rotating backwards */
    double rock_back_distance; /* m the hip travelled against the walking direction */
    double energy_start;   /* J at t = 0 */
    double energy_end;     /* J at t_end */
    /* Solver statistics, for the benchmark and summary.txt. */
    long cvode_steps, rhs_evals, root_evals;
};

const char *kick_outcome_name(enum kick_outcome o); /* "walking", "fell", ... */
void kick_trajectory_free(struct kick_trajectory *tr);

#endif
