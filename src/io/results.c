/* results.c - CSV and summary writers; see results.h. */
#include "io/results.h"

#include <errno.h>
#include <stdio.h>
#include <string.h>

#include "io/outdir.h"
#include "io/paths.h"

const char kick_steps_header[] =
    "step,t,phi1_pre,phi2_pre,dphi1_pre,dphi2_pre,phi1_post,phi2_post,dphi1_post,"
    "dphi2_post,energy_pre,energy_post,impact_loss,actuator_work,step_length";
const char kick_trajectory_header[] =
    "t,step,phi1,phi2,dphi1,dphi2,l1,l2,hip_x,hip_y,foot_x,foot_y,energy";

static FILE *open_in(const char *dir, const char *name, char *err, size_t errlen)
{
    char path[KICK_PATH_MAX];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    FILE *f = fopen(path, "w");
    if (!f)
        snprintf(err, errlen, "%s: cannot write: %s", path, strerror(errno));
    return f;
}

static int close_checked(FILE *f, const char *dir, const char *name, char *err, size_t errlen)
{
    int bad = ferror(f);
    if (fclose(f) || bad) {
        snprintf(err, errlen, "%s/%s: write failed: %s", dir, name, strerror(errno));
        return -1;
    }
    return 0;
}

static int write_steps(const char *dir, const struct kick_trajectory *tr, char *err, size_t n)
{
    FILE *f = open_in(dir, KICK_FILE_STEPS, err, n);
    if (!f)
        return -1;
    fprintf(f, "%s\n", kick_steps_header);
    for (size_t i = 0; i < tr->n_strikes; i++) {
        const struct kick_strike *s = &tr->strikes[i];
        fprintf(f, "%d,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,"
                   "%.12g,%.12g,%.12g\n",
                s->step, s->t, s->pre[0], s->pre[1], s->pre[2], s->pre[3], s->post[0],
                s->post[1], s->post[2], s->post[3], s->energy_pre, s->energy_post,
                s->impact_loss, s->actuator_work, s->step_length);
    }
    return close_checked(f, dir, KICK_FILE_STEPS, err, n);
}

/* The samples on the frame clock (every spf-th tick) and every event. */
static int write_trajectory(const char *dir, const struct kick_trajectory *tr, long spf,
                            char *err, size_t n)
{
    FILE *f = open_in(dir, KICK_FILE_TRAJECTORY, err, n);
    if (!f)
        return -1;
    fprintf(f, "%s\n", kick_trajectory_header);
    for (size_t i = 0; i < tr->n_samples; i++) {
        const struct kick_sample *s = &tr->samples[i];
        if (s->tick >= 0 && s->tick % spf != 0)
            continue;
        fprintf(f, "%.12g,%d,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g\n",
                s->t, s->step, s->phi1, s->phi2, s->dphi1, s->dphi2, s->l1, s->l2,
                s->hip_x, s->hip_y, s->foot_x, s->foot_y, s->energy);
    }
    return close_checked(f, dir, KICK_FILE_TRAJECTORY, err, n);
}

static int write_summary(const char *dir, const char *lesson, const char *run,
                         const struct kick_params *p, const struct kick_trajectory *tr,
                         char *err, size_t n)
{
    FILE *f = open_in(dir, KICK_FILE_SUMMARY, err, n);
    if (!f)
        return -1;
    double loss = 0.0;
    for (size_t i = 0; i < tr->n_strikes; i++)
        loss += tr->strikes[i].impact_loss;
    const double e_end = tr->n_samples ? tr->samples[tr->n_samples - 1].energy
                       : tr->n_strikes ? tr->strikes[tr->n_strikes - 1].energy_post
                                       : tr->energy_start;
    fprintf(f, "lesson = %s\n", lesson);
    fprintf(f, "run = %s\n", run);
    fprintf(f, "steps = %zu\n", tr->n_strikes);
    fprintf(f, "outcome = %s\n", tr->outcome == KICK_OUTCOME_WALKING ? "walking" : "fell");
    fprintf(f, "end = %s\n", kick_outcome_name(tr->outcome));
    fprintf(f, "reason = %s\n", tr->reason);
    fprintf(f, "t_end = %.9g\n", tr->t_end);
    fprintf(f, "distance = %.9g\n", tr->distance);
    fprintf(f, "speed = %.9g\n", tr->t_end > 0 ? tr->distance / tr->t_end : 0.0);
    fprintf(f, "energy_start = %.9g\n", tr->energy_start);
    fprintf(f, "energy_end = %.9g\n", e_end);
    fprintf(f, "impact_loss = %.9g\n", loss);
    fprintf(f, "actuator_work = %.9g\n", tr->actuator_work + tr->work_unfinished);
    if (tr->work_unfinished != 0.0)
        fprintf(f, "actuator_work_unfinished_step = %.9g\n", tr->work_unfinished);
    fprintf(f, "equations = %s\n", p->model.equations == KICK_EQ_PAPER ? "paper" : "derived");
    fprintf(f, "cvode_steps = %ld\n", tr->cvode_steps);
    fprintf(f, "rhs_evals = %ld\n", tr->rhs_evals);
    return close_checked(f, dir, KICK_FILE_SUMMARY, err, n);
}

int kick_write_results(const char *dir, const char *lesson, const char *run,
                       const struct kick_params *p, const struct kick_trajectory *tr,
                       long ticks_per_frame, char *err, size_t errlen)
{
    if (write_steps(dir, tr, err, errlen) || write_trajectory(dir, tr, ticks_per_frame > 0 ? ticks_per_frame : 1, err, errlen)
        || write_summary(dir, lesson, run, p, tr, err, errlen))
        return -1;
    return 0;
}

int kick_write_fixpoint(const char *dir, const struct kick_fixpoint *fp, char *err,
                        size_t errlen)
{
    FILE *f = open_in(dir, KICK_FILE_FIXPOINT, err, errlen);
    if (!f)
        return -1;
    kick_fixpoint_write_rows(f, fp);
    return close_checked(f, dir, KICK_FILE_FIXPOINT, err, errlen);
}
