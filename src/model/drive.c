/* drive.c - the table of drives and what all of them contribute together;
 * see drive.h. */
#include "model/drive.h"

#include <math.h>
#include <string.h>

/* Table order is evaluation order: feedback first, so that what it sets
 * at a strike is what the other drives schedule there. */
static const struct kick_drive_type *const drive_table[KICK_N_DRIVES] = {
    [KICK_DRIVE_FEEDBACK] = &kick_drive_feedback_type,
    [KICK_DRIVE_SINE] = &kick_drive_sine_type,
    [KICK_DRIVE_PULSE] = &kick_drive_pulse_type,
    [KICK_DRIVE_PUSHOFF] = &kick_drive_pushoff_type,
    [KICK_DRIVE_HIP] = &kick_drive_hip_type,
};

const struct kick_drive_type *kick_drive_type_of(enum kick_drive_id id)
{
    return (int)id >= 0 && id < KICK_N_DRIVES ? drive_table[id] : NULL;
}

const struct kick_drive_type *kick_drive_owner_of(enum kick_feedback_setting s)
{
    for (int i = 0; i < KICK_N_DRIVES; i++)
        if (s != KICK_FEEDBACK_NONE && drive_table[i]->owns == s)
            return drive_table[i];
    return NULL;
}

void kick_drives_init(struct kick_drives *d, const struct kick_drive_settings *p, double l0)
{
    memset(d, 0, sizeof *d);
    d->l0 = l0;
    for (int i = 0; i < KICK_N_DRIVES; i++) {
        const struct kick_drive_type *t = drive_table[i];
        if (!t->active(p))
            continue;
        t->init(d, p);
        d->on[d->n_on++] = t;
        d->has_lengths |= t->leg != NULL;
        d->has_force |= t->force != NULL || t->stored != NULL;
        d->has_pushoff |= t->pushoff != NULL;
    }
}

void kick_drives_leg(const struct kick_drives *d, double t, int leg, double *l, double *dl,
                     double *ddl)
{
    *l = d->l0;
    *dl = 0.0;
    *ddl = 0.0;
    for (int i = 0; i < d->n_on; i++)
        if (d->on[i]->leg)
            d->on[i]->leg(d, t, leg, l, dl, ddl);
}

void kick_drives_lengths(const struct kick_drives *d, double t, int stance_leg,
                         struct kick_leg_lengths *L)
{
    kick_drives_leg(d, t, stance_leg, &L->l1, &L->dl1, &L->ddl1);
    kick_drives_leg(d, t, 1 - stance_leg, &L->l2, &L->dl2, &L->ddl2);
}

void kick_drives_force(const struct kick_drives *d, double t, const struct kick_state *s,
                       double Q[2])
{
    Q[0] = 0.0;
    Q[1] = 0.0;
    for (int i = 0; i < d->n_on; i++)
        if (d->on[i]->force)
            d->on[i]->force(d, t, s, Q);
    /* the stored energies' forces after the others (the hip's spring after
     * its pulse: the same sum, in the same bits, as when one drive added
     * both) */
    for (int i = 0; i < d->n_on; i++)
        if (d->on[i]->stored) {
            double dU[2] = {0.0, 0.0};
            d->on[i]->stored(d, s, dU);
            Q[0] -= dU[0];
            Q[1] -= dU[1];
        }
}

double kick_drives_stored(const struct kick_drives *d, const struct kick_state *s)
{
    double U = 0.0;
    for (int i = 0; i < d->n_on; i++)
        if (d->on[i]->stored) {
            double dU[2] = {0.0, 0.0};
            U += d->on[i]->stored(d, s, dU);
        }
    return U;
}

double kick_drives_pushoff(const struct kick_drives *d, enum kick_pushoff_timing when)
{
    double P = 0.0;
    for (int i = 0; i < d->n_on; i++)
        if (d->on[i]->pushoff)
            P += d->on[i]->pushoff(d, when);
    return P;
}

double kick_drives_next_break(const struct kick_drives *d, double t)
{
    double next = INFINITY;
    for (int i = 0; i < d->n_on; i++)
        if (d->on[i]->next_break)
            next = fmin(next, d->on[i]->next_break(d, t));
    return next;
}

void kick_drives_restart(struct kick_drives *d, double t)
{
    /* what a segment hook drops (ended before t) has no break after t, so
     * the next break is the same before and after */
    const double t1 = kick_drives_next_break(d, t);
    for (int i = 0; i < d->n_on; i++)
        if (d->on[i]->segment)
            d->on[i]->segment(d, t, t1);
    d->generation++;
}

int kick_drives_strike(struct kick_drives *d, double t, int stance_leg,
                       const struct kick_state *post)
{
    int rc = 0;
    for (int i = 0; i < d->n_on; i++)
        if (d->on[i]->strike)
            rc |= d->on[i]->strike(d, t, stance_leg, post);
    d->generation++;
    return rc;
}

enum kick_carry kick_drives_carry(const struct kick_drive_settings *p)
{
    for (int i = 0; i < KICK_N_DRIVES; i++) {
        const struct kick_drive_type *t = drive_table[i];
        if (t->carry && t->active(p)) {
            const enum kick_carry c = t->carry(p);
            if (c != KICK_CARRY_NONE)
                return c;
        }
    }
    return KICK_CARRY_NONE;
}
