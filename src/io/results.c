/* results.c - CSV and summary writers; see results.h. */
#include "io/results.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "analysis/settle.h"
#include "io/fastfmt.h"
#include "io/outdir.h"
#include "io/paths.h"
#include "lesson/lesson.h"
#include "model/drive.h"

const char kick_steps_header[] =
    "step,t,phi1_pre,phi2_pre,dphi1_pre,dphi2_pre,phi1_post,phi2_post,dphi1_post,"
    "dphi2_post,energy_pre,energy_post,impact_loss,actuator_work,step_length,"
    "impulse_normal,friction_needed";
const char kick_trajectory_header[] =
    "t,step,phi1,phi2,dphi1,dphi2,l1,l2,hip_x,hip_y,foot_x,foot_y,energy";

static FILE *open_in(const char *dir, const char *name, char *err, size_t errlen)
{
    char path[KICK_PATH_MAX];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    FILE *f = fopen(path, "w");
    if (!f)
        snprintf(err, errlen, "cannot write %s: %s", name, strerror(errno));
    return f;
}

static int close_checked(FILE *f, const char *name, char *err, size_t errlen)
{
    int bad = ferror(f);
    if (fclose(f) || bad) {
        snprintf(err, errlen, "cannot write %s: %s", name, strerror(errno));
        return -1;
    }
    return 0;
}

/* The column of what feedback sets: "feedback_" and the setting's word,
 * its dot an underscore (feedback_hip_torque, feedback_pushoff_impulse,
 * feedback_actuation_amplitude). */
static const char *feedback_column(enum kick_feedback_setting fs, char *buf, size_t n)
{
    snprintf(buf, n, "feedback_%s", kick_feedback_setting_word(fs));
    for (char *c = buf; *c; c++)
        if (*c == '.')
            *c = '_';
    return buf;
}

static int write_steps(const char *dir, const struct kick_trajectory *tr, char *err, size_t n)
{
    FILE *f = open_in(dir, KICK_FILE_STEPS, err, n);
    if (!f)
        return -1;
    /* the stable columns, then one work_<drive> per drive on record
     * (docs/design.md, "Output (stable)": appended, never inserted):
     * work_sine, work_pulse, work_pushoff, work_hip in table order, the
     * feedback's column, then the step's rocking back (sim/trajectory.h) */
    fputs(kick_steps_header, f);
    for (int k = 0; k < tr->n_work; k++)
        fprintf(f, ",work_%s", kick_drive_type_of(tr->work_id[k])->name);
    if (tr->feedback != KICK_FEEDBACK_NONE) {
        char col[64];
        fprintf(f, ",%s", feedback_column(tr->feedback, col, sizeof col));
    }
    fputs(",rock_back_share,rock_back_distance\n", f);
    for (size_t i = 0; i < tr->n_strikes; i++) {
        const struct kick_strike *s = &tr->strikes[i];
        fprintf(f, "%d,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,"
                   "%.12g,%.12g,%.12g,%.12g,%.12g",
                s->step, s->t, s->pre.phi1, s->pre.phi2, s->pre.dphi1, s->pre.dphi2, s->post.phi1,
                s->post.phi2, s->post.dphi1, s->post.dphi2, s->energy_pre, s->energy_post,
                s->impact_loss, s->actuator_work, s->step_length, s->impulse_normal,
                s->friction_needed);
        for (int k = 0; k < tr->n_work; k++)
            fprintf(f, ",%.12g", s->work[tr->work_id[k]]);
        if (tr->feedback != KICK_FEEDBACK_NONE)
            fprintf(f, ",%.12g", s->feedback_value);
        fprintf(f, ",%.12g,%.12g\n", s->rock_back_share, s->rock_back_distance);
    }
    return close_checked(f, KICK_FILE_STEPS, err, n);
}

/* Appends "%.12g," (or the last column's "\n") for x to the row. */
static char *put_g12(char *at, double x, char end)
{
    at += kick_fmt_g12(x, at);
    *at++ = end;
    return at;
}

/* The samples on the frame clock (every spf-th tick) and every event. The
 * rows are formatted by io/fastfmt (the same bytes as "%.12g", about ten
 * times faster than fprintf) into a buffer written in large blocks. */
static int write_trajectory(const char *dir, const struct kick_trajectory *tr, long spf,
                            char *err, size_t n)
{
    FILE *f = open_in(dir, KICK_FILE_TRAJECTORY, err, n);
    if (!f)
        return -1;
    fprintf(f, "%s\n", kick_trajectory_header);
    enum { ROW_MAX = 13 * KICK_FMT_G12_MAX, BLOCK = 1 << 16 };
    static _Thread_local char block[BLOCK + ROW_MAX];
    char *at = block;
    for (size_t i = 0; i < tr->n_samples; i++) {
        const struct kick_sample *s = &tr->samples[i];
        if (s->tick >= 0 && s->tick % spf != 0)
            continue;
        at = put_g12(at, s->t, ',');
        at += kick_fmt_int(s->step, at);
        *at++ = ',';
        const double v[11] = {s->phi1, s->phi2, s->dphi1, s->dphi2, s->l1, s->l2,
                              s->hip_x, s->hip_y, s->foot_x, s->foot_y, s->energy};
        for (int c = 0; c < 11; c++)
            at = put_g12(at, v[c], c == 10 ? '\n' : ',');
        if (at - block >= BLOCK) {
            fwrite(block, 1, (size_t)(at - block), f);
            at = block;
        }
    }
    fwrite(block, 1, (size_t)(at - block), f);
    return close_checked(f, KICK_FILE_TRAJECTORY, err, n);
}

/* One `key = value` line of summary.txt, the value with every control
 * character (and the backslash that escapes them) written as an escape:
 * \n, \r, \t, \\ or \xNN. A lesson path holding a newline then stays one
 * line, and cannot add a line of its own (`steps = 999`) that a reader of
 * the file, the lesson page among them, would take for the run's. */
static void put_kv(FILE *f, const char *key, const char *value)
{
    fprintf(f, "%s = ", key);
    for (const unsigned char *c = (const unsigned char *)value; *c; c++) {
        if (*c == '\\')
            fputs("\\\\", f);
        else if (*c == '\n')
            fputs("\\n", f);
        else if (*c == '\r')
            fputs("\\r", f);
        else if (*c == '\t')
            fputs("\\t", f);
        else if (*c < 0x20 || *c == 0x7f)
            fprintf(f, "\\x%02x", *c);
        else
            fputc(*c, f);
    }
    fputc('\n', f);
}

/* summary.txt's record of how the run was made: kick's version, the
 * lesson and its SHA-256, then every setting of the run with its effective
 * value (the key table's order, defaults included). */
static void write_how(FILE *f, const struct kick_provenance *how)
{
    const struct kick_params *p = how->settings;
    put_kv(f, "kick_version", how->version);
    put_kv(f, "lesson_sha256", how->lesson_sha256);
    size_t nk;
    const struct kick_key_doc *k = kick_key_docs(&nk);
    for (size_t i = 0; i < nk; i++) {
        char v[256];
        char key[128];
        snprintf(key, sizeof key, "%s.%s", k[i].section, k[i].key);
        if (kick_params_format(p, i, v, sizeof v) == 0)
            put_kv(f, key, v);
    }
    {
        char hash[KICK_GAIT_HASH_LEN];
        kick_params_gait_hash(p, hash);
        put_kv(f, KICK_GAIT_HASH_KEY, hash);
    }
}

/* Whether the walk settled (analysis/settle.h states the rule). */
static void write_settled(FILE *f, const struct kick_trajectory *tr)
{
    struct kick_settle st;
    kick_settle_assess(tr, &st);
    fprintf(f, "settled = %s\n", st.settled ? "yes" : "no");
    put_kv(f, "settled_why", st.why);
    fprintf(f, "settled_rule = max change of the post-strike state (rad, rad/s) between "
               "consecutive strikes over the last %d strikes < %g, and the last change <= "
               "2 x the first (or < %g)\n",
            KICK_SETTLE_WINDOW, KICK_SETTLE_TOLERANCE, KICK_SETTLE_NOISE);
    fprintf(f, "settled_changes = %zu\n", st.changes);
    fprintf(f, "settled_max_change = %.3g\n", st.max_change);
    fprintf(f, "settled_first_change = %.3g\n", st.first_change);
    fprintf(f, "settled_last_change = %.3g\n", st.last_change);
}

/* How much the walker rocked back (sim/trajectory.h): the share of the
 * run with the stance leg rotating backwards, that time, and the hip's
 * travel against the walking direction, per finished step and in all. */
static void write_rock_back(FILE *f, const struct kick_trajectory *tr)
{
    double per_step = 0.0;
    for (size_t i = 0; i < tr->n_strikes; i++)
        per_step += tr->strikes[i].rock_back_distance;
    per_step = tr->n_strikes ? per_step / (double)tr->n_strikes : NAN;
    fprintf(f, "rock_back_share = %.9g\n",
            tr->t_end > 0.0 ? tr->rock_back_time / tr->t_end : NAN);
    fprintf(f, "rock_back_time = %.9g\n", tr->rock_back_time);
    fprintf(f, "rock_back_distance = %.9g\n", per_step);
    fprintf(f, "rock_back_distance_total = %.9g\n", tr->rock_back_distance);
    fprintf(f, "rock_back_definition = the stance leg rotating backwards (dphi1 > 0): "
               "rock_back_share of the run's time (rock_back_time s); the hip moving "
               "against the walking direction: rock_back_distance m per finished step "
               "(steps.csv's rows), rock_back_distance_total m in all\n");
}

static int write_summary(const char *dir, const struct kick_provenance *how,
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
    put_kv(f, "lesson", how->lesson_path);
    put_kv(f, "run", how->run);
    if (how->start)
        put_kv(f, "start", how->start);
    fprintf(f, "steps = %zu\n", tr->n_strikes);
    fprintf(f, "outcome = %s\n", tr->outcome == KICK_OUTCOME_WALKING ? "walking" : "fell");
    put_kv(f, "end", kick_outcome_name(tr->outcome));
    put_kv(f, "reason", tr->reason);
    fprintf(f, "t_end = %.9g\n", tr->t_end);
    fprintf(f, "distance = %.9g\n", tr->distance);
    fprintf(f, "speed = %.9g\n", tr->t_end > 0 ? tr->distance / tr->t_end : 0.0);
    fprintf(f, "foot_clearance_min = %.9g\n", tr->foot_clearance_min);
    fprintf(f, "foot_clearance_min_t = %.9g\n", tr->foot_clearance_min_t);
    write_rock_back(f, tr);
    fprintf(f, "energy_definition = kinetic + gravitational + hip spring (J; the spring "
               "stores energy, its work is not actuator_work)\n");
    fprintf(f, "energy_start = %.9g\n", tr->energy_start);
    fprintf(f, "energy_end = %.9g\n", e_end);
    fprintf(f, "impact_loss = %.9g\n", loss);
    fprintf(f, "actuator_work = %.9g\n", tr->actuator_work + tr->work_unfinished);
    if (tr->work_unfinished != 0.0)
        fprintf(f, "actuator_work_unfinished_step = %.9g\n", tr->work_unfinished);
    if (tr->feedback != KICK_FEEDBACK_NONE) {
        char col[64];
        fprintf(f, "%s_start = %.9g\n", feedback_column(tr->feedback, col, sizeof col),
                tr->feedback_start);
    }
    for (int k = 0; k < tr->n_work; k++) { /* adding up to actuator_work */
        const enum kick_drive_id id = tr->work_id[k];
        fprintf(f, "work_%s = %.9g\n", kick_drive_type_of(id)->name,
                tr->drive_work[id] + tr->drive_work_unfinished[id]);
    }
    fprintf(f, "equations = %s\n", p->model.equations == KICK_EQ_PAPER ? "paper" : "derived");
    fprintf(f, "cvode_steps = %ld\n", tr->cvode_steps);
    fprintf(f, "rhs_evals = %ld\n", tr->rhs_evals);
    write_settled(f, tr);
    write_how(f, how);
    return close_checked(f, KICK_FILE_SUMMARY, err, n);
}

int kick_write_results(const char *dir, const struct kick_provenance *how,
                       const struct kick_params *p, const struct kick_trajectory *tr,
                       long ticks_per_frame, char *err, size_t errlen)
{
    if (write_steps(dir, tr, err, errlen)
        || write_trajectory(dir, tr, ticks_per_frame > 0 ? ticks_per_frame : 1, err, errlen)
        || write_summary(dir, how, p, tr, err, errlen))
        return -1;
    return 0;
}

int kick_fixpoint_hash_of(const char *text, char hex[KICK_GAIT_HASH_LEN])
{
    /* the column's place in the header, then the same field of the first row */
    const char *row = strchr(text, '\n');
    if (!row)
        return -1;
    int col = 0;
    const char *at = text;
    const size_t klen = strlen(KICK_GAIT_HASH_KEY);
    for (;;) {
        const size_t len = strcspn(at, ",\n");
        if (len == klen && !strncmp(at, KICK_GAIT_HASH_KEY, klen))
            break;
        if (at[len] != ',')
            return -1;
        at += len + 1;
        col++;
    }
    at = row + 1;
    for (int c = 0; c < col; c++) {
        at += strcspn(at, ",\n");
        if (*at != ',')
            return -1;
        at++;
    }
    const size_t len = strcspn(at, ",\n\r");
    if (len != KICK_GAIT_HASH_LEN - 1)
        return -1;
    memcpy(hex, at, len);
    hex[len] = '\0';
    return 0;
}

int kick_write_fixpoint(const char *dir, const struct kick_fixpoint *fp,
                        const struct kick_params *p, char *err, size_t errlen)
{
    FILE *f = open_in(dir, KICK_FILE_FIXPOINT, err, errlen);
    if (!f)
        return -1;
    char hash[KICK_GAIT_HASH_LEN];
    kick_params_gait_hash(p, hash);
    kick_fixpoint_write_rows(f, fp, KICK_GAIT_HASH_KEY, hash);
    return close_checked(f, KICK_FILE_FIXPOINT, err, errlen);
}
