/* sim_watch.c - what a run watches as it goes, besides its events: the swing
 * foot's lowest points (foot_clearance_min) and rocking back (rock_back_*);
 * and the arrays' growth. See sim_state.h. */
#include "sim/sim_state.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>

/* Grows the array *v of *cap elements of SIZE bytes to hold NEED. From
 * 2 MiB on it lies in 2 MiB pages where the kernel gives them (transparent
 * huge pages, asked for with madvise): a sampled run's samples (160 bytes
 * each, 10 MB for 2000 strikes of the simplest walker at 30 fps) then cost
 * a few page faults instead of one every 4 KiB, which on this project's
 * shared machine took 40 us each (issue 34). free() frees either kind. */
int kick_sim_grow(void **v, size_t *cap, size_t need, size_t size)
{
    if (need <= *cap)
        return 0;
    size_t nc = *cap ? *cap * 2 : 256;
    while (nc < need)
        nc *= 2;
    const size_t huge = (size_t)2 << 20;
    void *nv = NULL;
#ifdef MADV_HUGEPAGE
    if (nc * size >= huge) {
        const size_t bytes = (nc * size + huge - 1) / huge * huge;
        nv = aligned_alloc(huge, bytes);
        if (!nv)
            return -1;
        (void)madvise(nv, bytes, MADV_HUGEPAGE); /* a hint: without it, small pages */
        if (*v)
            memcpy(nv, *v, *cap * size);
        free(*v);
    }
#endif
    if (!nv && !(nv = realloc(*v, nc * size)))
        return -1;
    *v = nv;
    *cap = nc;
    return 0;
}

/* The swing foot's height at t, m. */
static double foot_height(struct sim *s, double t, const struct kick_state *st)
{
    struct kick_leg_lengths L;
    kick_drives_lengths(&s->drv, t, s->stance_leg, &L);
    return kick_swing_foot_height(st, &L);
}

/* A lowest point of the swing foot's path at t. foot_clearance_min is the
 * least height of them all; foot_clearance_min_t the first of them within
 * KICK_CLEARANCE_TIE l0 of it, so that a gait's equal steps give their
 * first on every machine (not whichever the last digits made lowest). Only
 * a point lower than every one before it can be that first (an earlier
 * one is at least as low), and once it is more than the tie above the
 * least so far it never will be again: the candidates are those points
 * within the tie, the earliest of them the time. */
void kick_sim_lowest_point(struct sim *s, struct kick_trajectory *tr, double t,
                           const struct kick_state *st)
{
    const double h = foot_height(s, t, st);
    if (isnan(h) || h >= tr->foot_clearance_min) /* the first: min is NaN */
        return;
    tr->foot_clearance_min = h;
    while (s->low_first < s->n_lows && s->lows[s->low_first].h > h + s->clearance_tie)
        s->low_first++;
    if (s->low_first > 0 && s->low_first >= s->n_lows / 2) { /* reuse the room in front */
        memmove(s->lows, s->lows + s->low_first, (s->n_lows - s->low_first) * sizeof *s->lows);
        s->n_lows -= s->low_first;
        s->low_first = 0;
    }
    if (kick_sim_grow((void **)&s->lows, &s->cap_lows, s->n_lows + 1, sizeof *s->lows)) {
        /* no memory for one more: this one stands alone (it is the least) */
        s->low_first = s->n_lows = 0;
        if (!s->lows) {
            tr->foot_clearance_min_t = t;
            return;
        }
    }
    s->lows[s->n_lows++] = (struct low){t, h};
    tr->foot_clearance_min_t = s->lows[s->low_first].t;
}

/* Rocking back: a step begins at t in state st. */
void kick_sim_rock_begin(struct sim *s, double t, const struct kick_state *st)
{
    struct kick_leg_lengths L;
    kick_drives_lengths(&s->drv, t, s->stance_leg, &L);
    s->t_step = t;
    s->rocking = st->dphi1 > 0.0;
    s->rock_t = t;
    s->hip_back = kick_hip_back_rate(st, &L) > 0.0;
    s->back_from = kick_hip_behind(st, &L);
    s->step_rock_time = s->step_back_distance = 0.0;
    s->rock_booked = 0;
}

/* A root of dphi1 (rock) or of the hip's backward velocity (back) at t,
 * DIR the way it crossed zero (+1 rising, -1 falling, 0 none). */
void kick_sim_rock_root(struct sim *s, double t, const struct kick_state *st, int rock,
                        int back)
{
    if (rock > 0 && !s->rocking) {
        s->rocking = 1;
        s->rock_t = t;
    } else if (rock < 0 && s->rocking) {
        s->rocking = 0;
        s->step_rock_time += t - s->rock_t;
    }
    if (back == 0)
        return;
    struct kick_leg_lengths L;
    kick_drives_lengths(&s->drv, t, s->stance_leg, &L);
    const double behind = kick_hip_behind(st, &L);
    if (back > 0 && !s->hip_back) {
        s->hip_back = 1;
        s->back_from = behind;
    } else if (back < 0 && s->hip_back) {
        s->hip_back = 0;
        s->step_back_distance += behind - s->back_from;
    }
}

/* The step's rocking back up to t (state st), the stretches still open
 * counted up to t. */
void kick_sim_rock_so_far(struct sim *s, double t, const struct kick_state *st,
                          double *time, double *distance)
{
    *time = s->step_rock_time + (s->rocking ? t - s->rock_t : 0.0);
    *distance = s->step_back_distance;
    if (s->hip_back) {
        struct kick_leg_lengths L;
        kick_drives_lengths(&s->drv, t, s->stance_leg, &L);
        *distance += kick_hip_behind(st, &L) - s->back_from;
    }
}
