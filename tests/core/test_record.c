/* test_record.c - what a run records is what happened (issue 31): the floor
 * is solid (a scuff may go only so deep), the lowest point of the swing
 * foot is on record. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "common.h"
#include "model/biped.h"
#include "model/drive.h"
#include "sim/sim.h"

static void simulate(const struct kick_params *p, double dt, struct kick_trajectory *tr)
{
    const struct kick_sim_options o = {.sample_dt = dt, .record_samples = dt > 0};
    assert_int_equal(kick_simulate(p, &o, tr), 0);
}

/* ---- a solid floor -------------------------------------------------------- */

/* Lesson 1's Q3 edit (the paper's Figure 2 start with dphi1 = -1.8): the
 * light hip lets the stance leg run ahead, the swing foot passes below the
 * floor at mid-stance and never comes back up. It used to swing a metre
 * through the floor until the hip hit it; now the run ends where the foot
 * is KICK_SCUFF_DEPTH l0 deep, located by the root finder (to CVODE's root
 * tolerance in t: far below 1e-9 m at the foot's speed of a few m/s), and
 * no sample is deeper. */
static void a_foot_deeper_than_a_scuff_ends_the_run_as_a_fall(void **state)
{
    (void)state;
    struct kick_params p;
    struct kick_trajectory tr;
    paper_biped(&p);
    p.run = (struct kick_start){.phi1 = 0.1, .dphi1 = -1.8, .phi2 = 0.1, .dphi2 = 0.0,
                                .steps = 4, .duration = 2.0, .start = KICK_START_INITIAL};
    simulate(&p, 0.001, &tr);
    assert_int_equal(tr.outcome, KICK_OUTCOME_FELL);
    assert_int_equal(tr.n_strikes, 0);
    assert_non_null(strstr(tr.reason, "fell: the swing foot went through the floor at t = "));
    const double depth = KICK_SCUFF_DEPTH * p.model.leg_length;
    double lowest = INFINITY;
    for (size_t i = 0; i < tr.n_samples; i++)
        lowest = fmin(lowest, tr.samples[i].foot_y);
    assert_near(lowest, -depth, 1e-9);
    assert_near(tr.samples[tr.n_samples - 1].foot_y, -depth, 1e-9);
    assert_near(tr.t_end, tr.samples[tr.n_samples - 1].t, 0.0);
    assert_near(tr.foot_clearance_min, -depth, 1e-9);
    assert_near(tr.foot_clearance_min_t, tr.t_end, 0.0);
    kick_trajectory_free(&tr);
}

/* The same start with scuffing a fall ends at the first touch, as before:
 * the depth rule is ignore's. */
static void a_scuff_that_is_a_fall_ends_at_the_floor(void **state)
{
    (void)state;
    struct kick_params p;
    struct kick_trajectory tr;
    paper_biped(&p);
    p.events.scuffing = KICK_SCUFF_FALL;
    p.run = (struct kick_start){.phi1 = 0.1, .dphi1 = -1.8, .phi2 = 0.1, .dphi2 = 0.0,
                                .steps = 4, .duration = 2.0, .start = KICK_START_INITIAL};
    simulate(&p, 0.001, &tr);
    assert_int_equal(tr.outcome, KICK_OUTCOME_FELL);
    assert_non_null(strstr(tr.reason, "scuffed the floor"));
    assert_near(tr.samples[tr.n_samples - 1].foot_y, 0.0, 1e-9);
    kick_trajectory_free(&tr);
}

/* Lesson 3's plastic strike: the swing foot dips 2 mm under the floor at
 * mid-stance, a scuff within the rule, and the step goes on to its strike. */
static void a_shallow_scuff_is_ignored(void **state)
{
    (void)state;
    struct kick_params p;
    struct kick_trajectory tr;
    paper_biped(&p);
    p.impact.restitution = 0.0;
    simulate(&p, 0.001, &tr);
    assert_true(tr.n_strikes >= 1);
    assert_null(strstr(tr.reason, "through the floor"));
    assert_true(tr.foot_clearance_min < -1e-3);
    assert_true(tr.foot_clearance_min > -KICK_SCUFF_DEPTH * p.model.leg_length);
    kick_trajectory_free(&tr);
}

/* Lesson 5's kicked hip-heavy walker near its gait, scuffs a fall: with
 * equal legs its swing foot dips some 55 nm below the floor as the legs
 * pass each other at mid-stance (0.6 s). The dip lies inside one of the
 * integrator's steps; it used to be seen only when a sample of the frame
 * clock fell into it (kick run scuffed, a sweep's unsampled cell walked).
 * The simulator stops at the foot's lowest point, so every run sees it. */
static void a_scuff_is_seen_whether_or_not_the_run_is_sampled(void **state)
{
    (void)state;
    struct kick_params p;
    kicked_hip_heavy(&p, 0.5, KICK_LEGS_BOTH, 0.09, 0.6, 0.25);
    p.events.scuffing = KICK_SCUFF_FALL;
    p.run = (struct kick_start){.phi1 = 0.0385, .dphi1 = -0.141, .phi2 = 0.0385,
                                .dphi2 = 0.141, .steps = 1, .duration = 4.0,
                                .start = KICK_START_INITIAL};
    const double dts[] = {0.0, 1.0 / 120.0, 1e-3};
    for (size_t k = 0; k < sizeof dts / sizeof dts[0]; k++) {
        struct kick_trajectory tr;
        const struct kick_sim_options o = {.sample_dt = dts[k], .record_samples = 1};
        assert_int_equal(kick_simulate(&p, &o, &tr), 0);
        print_message("sampled every %g s: %s\n", dts[k], tr.reason);
        assert_int_equal(tr.n_strikes, 0);
        assert_non_null(strstr(tr.reason, "scuffed the floor at t = 0.598 s"));
        kick_trajectory_free(&tr);
    }
}

/* ---- the swing foot's lowest point ---------------------------------------- */

/* The lowest local minimum of the foot's height in a trajectory sampled
 * every DT (its ends and the strikes' instants are no minima). */
static double sampled_lowest_minimum(const struct kick_trajectory *tr, double *t_at)
{
    double lowest = NAN;
    for (size_t i = 1; i + 1 < tr->n_samples; i++) {
        const struct kick_sample *a = &tr->samples[i - 1], *b = &tr->samples[i],
                                 *c = &tr->samples[i + 1];
        if (a->step != b->step || b->step != c->step)
            continue;
        if (b->foot_y < a->foot_y && b->foot_y <= c->foot_y && !(b->foot_y >= lowest)) {
            lowest = b->foot_y;
            *t_at = b->t;
        }
    }
    return lowest;
}

/* foot_clearance_min is the lowest point of the swing foot's path, found by
 * the root finder on its vertical velocity: a trajectory sampled every
 * 0.1 ms has its lowest sampled minimum at most |h''| dt^2 / 2 above it
 * (|h''| < 30 m/s^2 here: 1.5e-7 m) and never below it (beyond the
 * integrator's 1e-9). Lesson 4's gait lifts the foot clear of the floor
 * in mid-swing (by about 2 cm); Garcia's gait scuffs. */
static void check_lowest_point(const struct kick_params *p)
{
    struct kick_trajectory tr;
    simulate(p, 1e-4, &tr);
    assert_true(tr.n_strikes >= 2);
    double t_s = NAN;
    const double sampled = sampled_lowest_minimum(&tr, &t_s);
    print_message("foot_clearance_min %.9g m at %.6f s, sampled %.9g m at %.6f s\n",
                  tr.foot_clearance_min, tr.foot_clearance_min_t, sampled, t_s);
    assert_true(sampled >= tr.foot_clearance_min - 1e-9);
    assert_true(sampled <= tr.foot_clearance_min + 1.5e-7);
    assert_near(t_s, tr.foot_clearance_min_t, 2e-4);
    kick_trajectory_free(&tr);
}

/* Lesson 4's pushed_off: the paper's biped with a push-off before each
 * strike, a 60 N m/rad hip spring and the swing leg shortened by a 4 cm
 * bump 0.1 s after each strike, near its gait. */
static void lesson4_gait(struct kick_params *p)
{
    paper_biped(p);
    p->pushoff = (struct kick_pushoff){.impulse = 0.6, .timing = KICK_PUSH_BEFORE};
    p->hip.stiffness = 60.0;
    p->actuation = (struct kick_actuation){.profile = KICK_PROFILE_PULSE, .amplitude = -0.04,
                                           .omega = 10.0, .delay = 0.1, .width = 0.2,
                                           .legs = KICK_LEGS_SWING};
    p->events.scuffing = KICK_SCUFF_FALL;
    p->run = (struct kick_start){.phi1 = 0.1402, .dphi1 = -2.038, .phi2 = 0.1402,
                                 .dphi2 = 1.949, .steps = 6, .duration = 40.0,
                                 .start = KICK_START_INITIAL};
}

static void foot_clearance_min_is_the_lowest_point_of_the_swing(void **state)
{
    (void)state;
    struct kick_params p;
    lesson4_gait(&p);
    check_lowest_point(&p);
    simplest_walker(&p);
    p.run.steps = 3;
    p.solver.max_time = 1000.0;
    check_lowest_point(&p);
}

/* Garcia's gait (lesson 6's, slope 0.009) from its post-strike state to 12
 * digits (kick fixpoint): every step's lowest point is the same to about
 * 1e-9 m, and the last digits decided which step was "the" lowest (the
 * second here, at 5.74 s; lesson 8's zeros gave 24.9 s or 9.6 s with or
 * without glibc's FMA code paths). The first of the ties is the time now. */
static void garcia_gait(struct kick_params *p, int steps)
{
    simplest_walker(p);
    p->solver.rtol = 1e-10;
    p->solver.atol = 1e-10;
    p->run.phi1 = p->run.phi2 = 0.200310795939;
    p->run.dphi1 = -0.199832408543;
    p->run.dphi2 = 0.184009430019;
    p->run.steps = steps;
}

static void tied_lowest_points_give_the_first_time(void **state)
{
    (void)state;
    struct kick_params p;
    struct kick_trajectory tr, one;
    garcia_gait(&p, 20);
    simulate(&p, 0, &tr);
    assert_int_equal(tr.n_strikes, 20);
    garcia_gait(&p, 1);
    simulate(&p, 0, &one);
    print_message("20 steps: lowest %.12g m at %.6f s; the first step's %.12g m at %.6f s "
                  "(strike at %.6f s)\n", tr.foot_clearance_min, tr.foot_clearance_min_t,
                  one.foot_clearance_min, one.foot_clearance_min_t, tr.strikes[0].t);
    /* the ties are real: the first step's lowest point is within 1e-8 m of the
     * run's (the 12 digits of the start and the gait's slow drift onto it:
     * 1.2e-9 m), a hundredth of the tie, and the time is the first step's */
    assert_true(fabs(one.foot_clearance_min - tr.foot_clearance_min) < 1e-8);
    assert_true(one.foot_clearance_min >= tr.foot_clearance_min);
    assert_true(tr.foot_clearance_min_t < tr.strikes[0].t);
    assert_near(tr.foot_clearance_min_t, one.foot_clearance_min_t, 0.0);
    kick_trajectory_free(&tr);
    kick_trajectory_free(&one);
}

/* Off the gait, the steps' lowest points differ by more than the tie: the
 * time is in the first step whose lowest point comes within
 * KICK_CLEARANCE_TIE l0 of the run's least. The runs cut short after k
 * strikes give the least of the first k steps (the same integration, bit
 * for bit, up to there), so that step is found without the rule. */
static void a_clearly_lower_point_later_is_the_time(void **state)
{
    (void)state;
    struct kick_params p;
    struct kick_trajectory tr;
    enum { N = 12 };
    simplest_walker(&p); /* the gait's rough start: it converges over the steps */
    p.run.steps = N;
    simulate(&p, 0, &tr);
    assert_int_equal(tr.n_strikes, N);
    const double least = tr.foot_clearance_min, tie = KICK_CLEARANCE_TIE * p.model.leg_length;
    int first = -1;
    double first_least = NAN, prev = INFINITY;
    for (int k = 1; k <= N; k++) {
        struct kick_trajectory cut;
        p.run.steps = k;
        simulate(&p, 0, &cut);
        print_message("first %2d steps: least %.12g m\n", k, cut.foot_clearance_min);
        assert_true(cut.foot_clearance_min <= prev);
        prev = cut.foot_clearance_min;
        if (first < 0 && cut.foot_clearance_min <= least + tie) {
            first = k;
            first_least = cut.foot_clearance_min;
        }
        kick_trajectory_free(&cut);
    }
    assert_near(prev, least, 0.0);
    /* the steps differ by more than the tie (else this case shows nothing) */
    assert_true(first > 1);
    const double from = tr.strikes[first - 2].t, to = tr.strikes[first - 1].t;
    print_message("the time: %.6f s, in step %d (%.6f to %.6f s, least %.12g m)\n",
                  tr.foot_clearance_min_t, first, from, to, first_least);
    assert_true(tr.foot_clearance_min_t > from && tr.foot_clearance_min_t < to);
    kick_trajectory_free(&tr);
}

/* ---- forward is +x ------------------------------------------------------------ */

/* Every output has forward +x (issue 31 item 7; docs/physics.md): the
 * samples' and strikes' x are the paper's mirrored, its angles kept, so the
 * hip starts behind the stance foot at -l sin(phi1(0)), each strike puts
 * the new stance foot step_length further on, and distance is where the
 * last one stands. Garcia's walker on its slope, three steps. */
static void forward_is_plus_x(void **state)
{
    (void)state;
    struct kick_params p;
    struct kick_trajectory tr;
    simplest_walker(&p);
    p.run.steps = 3;
    simulate(&p, 0.05, &tr);
    assert_int_equal(tr.n_strikes, 3);
    const double l = p.model.leg_length;
    assert_near(tr.samples[0].hip_x, -l * sin(p.run.phi1), 1e-12);
    assert_true(tr.samples[0].hip_x < 0);
    double worst = 0;
    for (size_t i = 0; i < tr.n_samples; i++) {
        const struct kick_sample *s = &tr.samples[i];
        worst = fmax(worst, fabs(s->hip_x - (s->stance_x - s->l1 * sin(s->phi1))));
        worst = fmax(worst, fabs(s->foot_x - (s->hip_x - s->l2 * sin(s->phi2))));
        worst = fmax(worst, fabs(s->hip_y - s->l1 * cos(s->phi1)));
    }
    assert_true(worst < 1e-12);
    double stance = 0;
    for (size_t k = 0; k < tr.n_strikes; k++) {
        const struct kick_strike *st = &tr.strikes[k];
        assert_true(st->step_length > 0.3);
        assert_near(st->stance_x, stance + st->step_length, 1e-12);
        stance = st->stance_x;
    }
    assert_near(tr.distance, stance, 0.0);
    assert_true(tr.samples[tr.n_samples - 1].hip_x > stance - 0.3 * l);
    print_message("hip from %.4f to %.4f m, distance %.4f m\n", tr.samples[0].hip_x,
                  tr.samples[tr.n_samples - 1].hip_x, tr.distance);
    kick_trajectory_free(&tr);
}

/* ---- rocking back ------------------------------------------------------------ */

/* From the samples: for each step (the samples with .step = k, k < n), the
 * time with dphi1 > 0 (zero crossings interpolated linearly) and the hip's
 * hip's moves in the direction BACK (+1: +x is backwards, -1: -x is),
 * summed. */
static void sampled_rock_back(const struct kick_trajectory *tr, double back, int n,
                              double *time, double *distance)
{
    for (int k = 0; k < n; k++)
        time[k] = distance[k] = 0.0;
    for (size_t i = 1; i < tr->n_samples; i++) {
        const struct kick_sample *a = &tr->samples[i - 1], *b = &tr->samples[i];
        if (a->step != b->step || a->step >= n)
            continue;
        const double h = b->t - a->t;
        if (a->dphi1 > 0.0 && b->dphi1 > 0.0)
            time[a->step] += h;
        else if (a->dphi1 > 0.0 || b->dphi1 > 0.0)
            time[a->step] += h * fmax(a->dphi1, b->dphi1) / fabs(b->dphi1 - a->dphi1);
        distance[a->step] += fmax(0.0, back * (b->hip_x - a->hip_x));
    }
}

/* Lesson 4's gait: each step's rock_back_time, _share and _distance (from
 * the roots of dphi1 and of the hip's backward velocity) are what a
 * trajectory sampled every 0.1 ms shows: the time to 1e-6 s (the linear
 * interpolation of a crossing: |dphi1''| h^2 / 8 / |dphi1'| ~ 1e-9 s), the
 * distance to 1e-7 m (the samples miss the part of a turn of the hip inside
 * one interval: |a| h^2 / 8 with |a| ~ 10 m/s^2); the run's totals are the steps' sums (it ends at a
 * strike). The stance leg rotates back for about a third of each step and
 * the hip goes back about 6 cm (issue 31 item 6). */
static void rock_back_is_what_the_samples_show(void **state)
{
    (void)state;
    struct kick_params p;
    struct kick_trajectory tr;
    lesson4_gait(&p);
    simulate(&p, 1e-4, &tr);
    assert_int_equal((int)tr.n_strikes, 6);
    /* backwards is the way the stance foot does not go */
    const double back = tr.strikes[tr.n_strikes - 1].stance_x > tr.samples[0].stance_x ? -1.0
                                                                                        : 1.0;
    double time[6], distance[6], sum_t = 0.0, sum_d = 0.0;
    sampled_rock_back(&tr, back, 6, time, distance);
    for (int k = 0; k < 6; k++) {
        const struct kick_strike *s = &tr.strikes[k];
        const double dur = s->t - (k ? tr.strikes[k - 1].t : 0.0);
        print_message("step %d: rock_back_time %.9f s (samples %.9f), share %.6f, distance "
                      "%.9f m (samples %.9f)\n",
                      k + 1, s->rock_back_time, time[k], s->rock_back_share,
                      s->rock_back_distance, distance[k]);
        assert_near(s->rock_back_time, time[k], 1e-6);
        assert_near(s->rock_back_share, s->rock_back_time / dur, 1e-12);
        assert_near(s->rock_back_distance, distance[k], 1e-7);
        assert_true(s->rock_back_share > 0.3 && s->rock_back_share < 0.4);
        assert_true(s->rock_back_distance > 0.05);
        sum_t += s->rock_back_time;
        sum_d += s->rock_back_distance;
    }
    assert_near(tr.rock_back_time, sum_t, 1e-12);
    assert_near(tr.rock_back_distance, sum_d, 1e-12);
    kick_trajectory_free(&tr);
}

/* Garcia's gait never rocks back (the stance leg is an inverted pendulum
 * that only goes forward): zero time and distance, as the samples say. */
static void the_simplest_walker_does_not_rock_back(void **state)
{
    (void)state;
    struct kick_params p;
    struct kick_trajectory tr;
    simplest_walker(&p);
    p.run.steps = 3;
    simulate(&p, 1e-3, &tr);
    assert_int_equal((int)tr.n_strikes, 3);
    for (size_t i = 0; i < tr.n_samples; i++)
        assert_true(tr.samples[i].dphi1 < 0.0);
    for (size_t k = 0; k < tr.n_strikes; k++) {
        assert_true(tr.strikes[k].rock_back_time == 0.0);
        assert_true(tr.strikes[k].rock_back_distance == 0.0);
    }
    assert_true(tr.rock_back_time == 0.0 && tr.rock_back_distance == 0.0);
    kick_trajectory_free(&tr);
}

/* A run that stops and tips back before its first strike: the run's
 * totals count the step the end cut short, from the instant dphi1 turned
 * positive to the end, and the hip's travel back is l (sin phi1_end -
 * sin phi1_turn) with the legs' constant length. */
static void a_tip_back_rocks_back_until_the_end(void **state)
{
    (void)state;
    struct kick_params p;
    struct kick_trajectory tr;
    paper_biped(&p);
    p.run.dphi1 = -0.8; /* too slow to get over the top */
    simulate(&p, 1e-4, &tr);
    assert_int_equal((int)tr.n_strikes, 0);
    assert_non_null(strstr(tr.reason, "tipped backwards"));
    /* phi1 > 0 at the start: the hip is behind the stance foot */
    const double back = tr.samples[0].hip_x > tr.samples[0].stance_x ? 1.0 : -1.0;
    double time[1], distance[1];
    sampled_rock_back(&tr, back, 1, time, distance);
    double t_turn = NAN, phi_turn = NAN;
    for (size_t i = 1; i < tr.n_samples && isnan(t_turn); i++)
        if (tr.samples[i - 1].dphi1 <= 0.0 && tr.samples[i].dphi1 > 0.0) {
            t_turn = tr.samples[i].t;
            phi_turn = tr.samples[i].phi1;
        }
    const double phi_end = tr.samples[tr.n_samples - 1].phi1;
    print_message("rock_back_time %.9f s (samples %.9f, t_end - t_turn %.9f), distance "
                  "%.9f m (samples %.9f, l (sin - sin) %.9f)\n",
                  tr.rock_back_time, time[0], tr.t_end - t_turn, tr.rock_back_distance,
                  distance[0], sin(phi_end) - sin(phi_turn));
    assert_true(tr.rock_back_time > 0.02);
    assert_near(tr.rock_back_time, time[0], 1e-6);
    assert_near(tr.rock_back_time, tr.t_end - t_turn, 1e-4);
    assert_near(tr.rock_back_distance, distance[0], 1e-8);
    assert_near(tr.rock_back_distance, sin(phi_end) - sin(phi_turn), 1e-6);
    kick_trajectory_free(&tr);
}

/* ---- which drive did the work ---------------------------------------------- */

/* Lesson 4's gait with a hip torque pulse too (1.5 N m, 0.05 s after the
 * strike, for 0.2 s): four drives at once, three of them working (the
 * shortening pulse, the push-off and the hip's pulse; the spring stores,
 * it does not work). At every strike actuator_work is the sum of the drives' works
 * (the same additions, exactly), the push-off's is its push at that
 * strike, and the hip's is its pulse's torque times the rate of the angle
 * between the legs, integrated independently here from a trajectory
 * sampled every 0.1 ms (trapezoid rule: its error, dt^2/12 x 0.4 s x the
 * power's second derivative, stays below 1e-6 J; the hip's pulse does
 * about 0.34 J a step, the legs' 0.13-0.15 J, the push-off 0.3 J, so a
 * work booked to the wrong drive misses by 0.1 J or more). And the step's
 * energy change is the work done in it (1e-7 J at 1e-11, as
 * test_drives.c). */
static void every_drive_s_work_is_on_record(void **state)
{
    (void)state;
    struct kick_params p;
    lesson4_gait(&p);
    p.hip.torque = 1.5;
    p.hip.delay = 0.05;
    p.hip.width = 0.2;
    p.solver.rtol = p.solver.atol = 1e-11;
    p.run.steps = 3;
    struct kick_trajectory tr;
    simulate(&p, 1e-4, &tr);
    assert_true(tr.n_strikes >= 2);
    assert_int_equal(tr.n_work, 3);
    assert_int_equal(tr.work_id[0], KICK_DRIVE_PULSE);
    assert_int_equal(tr.work_id[1], KICK_DRIVE_PUSHOFF);
    assert_int_equal(tr.work_id[2], KICK_DRIVE_HIP);
    size_t i = 0;
    double e_prev = tr.energy_start;
    for (size_t k = 0; k < tr.n_strikes; k++) {
        const struct kick_strike *st = &tr.strikes[k];
        double sum = 0.0;
        for (int d = 0; d < tr.n_work; d++)
            sum += st->work[tr.work_id[d]];
        assert_true(sum == st->actuator_work);
        assert_true(st->work[KICK_DRIVE_PUSHOFF] == st->push_work);
        assert_true(st->push_work > 0.1);
        assert_near(st->energy_pre - e_prev, st->actuator_work - st->push_work, 1e-7);
        e_prev = st->energy_post;
        /* the hip pulse's work over this step, from the samples */
        double w = 0.0;
        for (; i + 1 < tr.n_samples && tr.samples[i + 1].t <= st->t; i++) {
            const struct kick_sample *a = &tr.samples[i], *b = &tr.samples[i + 1];
            if (a->step != (int)k || b->step != (int)k)
                continue;
            const double ta = a->hip_torque + p.hip.stiffness * (a->phi1 + a->phi2);
            const double tb = b->hip_torque + p.hip.stiffness * (b->phi1 + b->phi2);
            w += 0.5 * (b->t - a->t) * (ta * (a->dphi1 + a->dphi2) + tb * (b->dphi1 + b->dphi2));
        }
        print_message("step %zu: pulse %.6f J, push-off %.6f J, hip %.9f J (sampled %.9f J)\n",
                      k + 1, st->work[KICK_DRIVE_PULSE], st->work[KICK_DRIVE_PUSHOFF],
                      st->work[KICK_DRIVE_HIP], w);
        assert_true(fabs(st->work[KICK_DRIVE_HIP]) > 0.01);
        assert_near(st->work[KICK_DRIVE_HIP], w, 1e-6);
    }
    kick_trajectory_free(&tr);
}

/* ---- what feedback set ------------------------------------------------------- */

/* Lesson 5's kicked hip-heavy walker near its gait, with a hip torque
 * pulse (0.3 s, 0.1 s after each strike) whose size feedback sets from the
 * post-strike stance rate: 0.5 N m per rad/s off -0.141 rad/s, up to
 * 8e-4 N m here. Each strike records the value set there, which is
 * base + gain x (dphi1+ - target), clamped (recomputed here from the
 * strike's own post-strike state), and is the torque the next step
 * applies: the pulse's peak in the samples of that step (every 0.1 ms,
 * sin^2 within 3e-6 of 1 at the sample nearest the middle) is it. */
static void each_strike_records_what_feedback_set(void **state)
{
    (void)state;
    struct kick_params p;
    kicked_hip_heavy(&p, 0.5, KICK_LEGS_BOTH, 0.09, 0.6, 0.25);
    p.run = (struct kick_start){.phi1 = 0.0385, .dphi1 = -0.141, .phi2 = 0.0385,
                                .dphi2 = 0.141, .steps = 5, .duration = 40.0,
                                .start = KICK_START_INITIAL};
    p.hip.delay = 0.1;
    p.hip.width = 0.3;
    p.feedback = (struct kick_feedback){
        .setting = KICK_FEEDBACK_HIP_TORQUE, .gain_dphi1 = 0.5,
        .target = {.fixpoint = 0, .value = {0.0385, -0.141, 0.141}, .resolved = 1},
        .min = -1.0, .max = 1.0};
    struct kick_trajectory tr;
    simulate(&p, 1e-4, &tr);
    assert_int_equal(tr.n_strikes, 5);
    assert_int_equal(tr.feedback, KICK_FEEDBACK_HIP_TORQUE);
    assert_near(tr.feedback_start, 0.5 * (p.run.dphi1 - -0.141), 1e-15);
    int distinct = 0;
    for (size_t k = 0; k < tr.n_strikes; k++) {
        const struct kick_strike *st = &tr.strikes[k];
        const double want = fmin(fmax(0.0 + 0.5 * (st->post.dphi1 - -0.141), -1.0), 1.0);
        assert_near(st->feedback_value, want, 1e-15);
        distinct += k > 0 && st->feedback_value != tr.strikes[k - 1].feedback_value;
        if (k + 1 == tr.n_strikes)
            break;
        double peak = 0.0; /* the pulse's torque, the hip_torque less the spring's (none) */
        for (size_t i = 0; i < tr.n_samples; i++)
            if (tr.samples[i].step == (int)k + 1 && fabs(tr.samples[i].hip_torque) > fabs(peak))
                peak = tr.samples[i].hip_torque;
        print_message("strike %zu: feedback set %.6g N m, the next step's pulse peaks at %.6g\n",
                      k + 1, st->feedback_value, -peak);
        assert_near(-peak, st->feedback_value, 1e-5 * fabs(st->feedback_value));
    }
    assert_true(distinct >= 3);
    kick_trajectory_free(&tr);
}

/* ---- the frame clock changes no number ------------------------------------- */

static void same_strike(const struct kick_strike *a, const struct kick_strike *b)
{
    const double x[] = {a->t, a->pre.phi1, a->pre.phi2, a->pre.dphi1, a->pre.dphi2,
                        a->post.phi1, a->post.phi2, a->post.dphi1, a->post.dphi2,
                        a->energy_pre, a->energy_post, a->actuator_work, a->impulse_normal,
                        a->friction_needed, a->step_length};
    const double y[] = {b->t, b->pre.phi1, b->pre.phi2, b->pre.dphi1, b->pre.dphi2,
                        b->post.phi1, b->post.phi2, b->post.dphi1, b->post.dphi2,
                        b->energy_pre, b->energy_post, b->actuator_work, b->impulse_normal,
                        b->friction_needed, b->step_length};
    for (size_t i = 0; i < sizeof x / sizeof x[0]; i++)
        if (memcmp(&x[i], &y[i], sizeof x[i]))
            fail_msg("strike %d, number %zu: %.17g against %.17g", a->step, i, x[i], y[i]);
}

/* The samples come from the integrator's interpolant over the steps it
 * takes anyway (issue 34), so the frame clock chooses only where a run is
 * looked at: the strikes, the end and the integrator's work are those of
 * the unsampled run (a sweep's, a fixpoint search's) to the last bit, for
 * either method, and a sample at an instant two frame clocks share is the
 * same in both (1/30 s is 4 x 1/120 s exactly, so every fourth tick of
 * the one is a tick of the other). Before, each sample was a tout of the
 * integrator's, whose root search then stopped there too: the strikes
 * moved in their last bits with the frame clock (and steps.csv with
 * render.fps). */
static void the_frame_clock_moves_no_strike(void **state)
{
    (void)state;
    for (int w = 0; w < 2; w++)
        for (int m = 0; m < 2; m++) {
            struct kick_params p;
            if (w == 0) {
                simplest_walker(&p);
                p.solver.rtol = p.solver.atol = 1e-10;
            } else {
                lesson4_gait(&p); /* a pulse: restarts at its ends, on the frame clock or not */
            }
            p.solver.method = m ? KICK_METHOD_ADAMS : KICK_METHOD_DOPRI;
            struct kick_trajectory none, fine, coarse;
            simulate(&p, 0.0, &none);
            simulate(&p, 1.0 / 120.0, &fine);
            simulate(&p, 1.0 / 30.0, &coarse);
            print_message("walk %d, %s: %zu strikes, %s; %zu and %zu samples\n", w,
                          m ? "adams" : "dopri", none.n_strikes, none.reason, fine.n_samples,
                          coarse.n_samples);
            assert_true(none.n_strikes >= 3);
            const struct kick_trajectory *tr[2] = {&fine, &coarse};
            for (int k = 0; k < 2; k++) {
                assert_int_equal(tr[k]->n_strikes, none.n_strikes);
                for (size_t i = 0; i < none.n_strikes; i++)
                    same_strike(&none.strikes[i], &tr[k]->strikes[i]);
                assert_int_equal(tr[k]->outcome, none.outcome);
                assert_true(tr[k]->t_end == none.t_end);
                assert_true(tr[k]->cvode_steps == none.cvode_steps);
                assert_true(tr[k]->foot_clearance_min == none.foot_clearance_min);
            }
            size_t matched = 0;
            for (size_t i = 0, j = 0; i < coarse.n_samples; i++) {
                const struct kick_sample *c = &coarse.samples[i];
                if (c->tick < 0)
                    continue;
                while (j < fine.n_samples && fine.samples[j].tick != 4 * c->tick)
                    j++;
                assert_true(j < fine.n_samples);
                const struct kick_sample *f = &fine.samples[j];
                if (f->t != c->t || f->phi1 != c->phi1 || f->phi2 != c->phi2
                    || f->dphi1 != c->dphi1 || f->dphi2 != c->dphi2 || f->energy != c->energy
                    || f->work != c->work)
                    fail_msg("tick %ld at %.17g s: phi1 %.17g against %.17g", c->tick, c->t,
                             c->phi1, f->phi1);
                matched++;
            }
            assert_true(matched > 10);
            kick_trajectory_free(&none);
            kick_trajectory_free(&fine);
            kick_trajectory_free(&coarse);
        }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(a_foot_deeper_than_a_scuff_ends_the_run_as_a_fall),
        cmocka_unit_test(a_scuff_that_is_a_fall_ends_at_the_floor),
        cmocka_unit_test(a_shallow_scuff_is_ignored),
        cmocka_unit_test(a_scuff_is_seen_whether_or_not_the_run_is_sampled),
        cmocka_unit_test(foot_clearance_min_is_the_lowest_point_of_the_swing),
        cmocka_unit_test(tied_lowest_points_give_the_first_time),
        cmocka_unit_test(a_clearly_lower_point_later_is_the_time),
        cmocka_unit_test(forward_is_plus_x),
        cmocka_unit_test(every_drive_s_work_is_on_record),
        cmocka_unit_test(each_strike_records_what_feedback_set),
        cmocka_unit_test(the_frame_clock_moves_no_strike),
        cmocka_unit_test(rock_back_is_what_the_samples_show),
        cmocka_unit_test(the_simplest_walker_does_not_rock_back),
        cmocka_unit_test(a_tip_back_rocks_back_until_the_end),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
