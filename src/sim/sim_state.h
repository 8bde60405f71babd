/* sim_state.h - the simulator's state, shared by sim.c (the integration, the
 * strikes and falls) and sim_watch.c (what a run watches as it goes: the
 * swing foot's lowest points, rocking back). Inside sim/ only.
 */
#ifndef KICK_SIM_STATE_H
#define KICK_SIM_STATE_H

#include <stddef.h>

#include <sundials/sundials_nvector.h>

#include "model/biped.h"
#include "model/drive.h"
#include "sim/params.h"
#include "sim/trajectory.h"

#define TIP_MARGIN 1e-6 /* rad past the starting stance angle that is a tip-back */

/* The root functions, in CVODE's order. The first four end a step or the
 * run; the others only observe (they stop the integrator at their root,
 * which is recorded, and it goes on: CVODE keeps its steps through a root
 * return, so they move no other event).
 *   ROOT_FOOT     swing foot height, falling: a heel strike or a scuff
 *   ROOT_HIP      hip height, falling: the hip is on the floor
 *   ROOT_TIP      phi1 - phi1(step start), rising: tipped backwards
 *                 (events.backward = fall; else a constant)
 *   ROOT_DEEP     swing foot height + the scuff depth, falling: the foot
 *                 went through the floor (events.scuffing = ignore; else
 *                 a constant)
 *   ROOT_FOOT_MIN the swing foot's vertical velocity, rising: a lowest
 *                 point of its path (foot_clearance_min)
 *   ROOT_ROCK     dphi1, either way: the stance leg starts or stops
 *                 rotating backwards (rock_back_time)
 *   ROOT_HIP_BACK the hip's velocity against the walking direction, either
 *                 way: it starts or stops moving back (rock_back_distance) */
enum sim_root { ROOT_FOOT, ROOT_HIP, ROOT_TIP, ROOT_DEEP, ROOT_FOOT_MIN, ROOT_ROCK,
                ROOT_HIP_BACK, N_ROOTS };
#define KICK_FIRST_STEP 1e-6 /* s, CVODE's first step after every (re)start */
#define Y_WORK 5             /* y[Y_WORK + k]: drive k's work (see the header) */

struct sim {
    struct kick_biped biped;
    struct kick_drives drv;
    const struct kick_params *p;
    int stance_leg;  /* physical leg 0 or 1 */
    const sunrealtype *y; /* CVODE's state; y[Y_WORK + k] drive k's work of the step so far */
    N_Vector dense;       /* the state at a sample inside the last step (sampled runs) */
    double work_done; /* J, the drives' work over the finished steps, pushes included */
    /* The drives whose work is on record, in table order: every active
     * drive that moves a leg, has a force or pushes at strikes (not
     * feedback, which only sets another drive's value). slot[k] is the
     * component of y that integrates drive k's work between strikes (-1:
     * it works only at strikes). */
    int n_work;
    enum kick_drive_id work_id[KICK_N_DRIVES];
    int slot[KICK_N_DRIVES];
    int n_slots;             /* components of y after Y_WORK */
    int n_leg_drives;        /* of those, drives that move a leg */
    double stance_x; /* m, floor frame */
    double phi1_start;
    double scuff_depth; /* m below the floor an ignored scuff may reach (KICK_SCUFF_DEPTH l0) */
    /* The candidates for foot_clearance_min_t (lowest_point): lowest points
     * each lower than all before them, within clearance_tie of the least
     * so far, earliest first, from lows[low_first] to lows[n_lows - 1]. */
    double clearance_tie; /* m, KICK_CLEARANCE_TIE l0 */
    struct low {
        double t, h;
    } *lows;
    size_t low_first, n_lows, cap_lows;
    int on_floor;     /* 1 from a heel strike on: the run ends with the swing foot on the floor */
    /* Rocking back in the step so far (trajectory.h's rock_back_*): since
     * rock_t the stance leg rotates backwards (rocking = 1), since
     * back_from (kick_hip_behind) the hip moves back (hip_back = 1); what
     * the finished stretches of the step added up to. */
    double t_step;       /* s, when the step began */
    int rocking, hip_back;
    int rock_booked;     /* 1: the step's rocking back is in the trajectory's totals */
    double rock_t, back_from;
    double step_rock_time, step_back_distance;
    int no_events;   /* integrate only: no root functions, no step time limit */
    char cvode_msg[200];
    /* The leg lengths last asked for by the integrator, at len_t with that
     * stance leg and drives' generation: CVODE asks for the derivatives two
     * or three times at one t (its corrector's iterations, then the root
     * functions at the step's end), and the lengths are the same each time
     * (bit for bit: the same function of the same numbers). */
    int len_ok;
    double len_t;
    int len_stance;
    unsigned long len_generation;
    struct kick_leg_lengths len;
};

/* Grows the array *V of *CAP elements of SIZE bytes to hold NEED (0), or -1
 * without memory (*V unchanged); see sim_watch.c. */
int kick_sim_grow(void **v, size_t *cap, size_t need, size_t size);

/* A lowest point of the swing foot's path at T in state ST (foot_clearance_min
 * and its time in TR). */
void kick_sim_lowest_point(struct sim *s, struct kick_trajectory *tr, double t,
                           const struct kick_state *st);

/* Rocking back: a step begins at T in state ST. */
void kick_sim_rock_begin(struct sim *s, double t, const struct kick_state *st);

/* A root of dphi1 (ROCK) or of the hip's backward velocity (BACK) at T, each
 * the way it crossed zero (+1 rising, -1 falling, 0 none). */
void kick_sim_rock_root(struct sim *s, double t, const struct kick_state *st, int rock,
                        int back);

/* The step's rocking back up to T (state ST): its *TIME and *DISTANCE. */
void kick_sim_rock_so_far(struct sim *s, double t, const struct kick_state *st,
                          double *time, double *distance);

#endif
