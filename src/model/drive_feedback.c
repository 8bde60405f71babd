/* drive_feedback.c - a kick that listens: step-to-step feedback.
 *
 * After each heel strike (and at the run's start) one setting of another
 * drive (the drive that owns it says which, model/drive.h) becomes
 *     value = base + g_alpha (alpha - a*) + g_1 (dphi1 - w1*) + g_2 (dphi2 - w2*),
 * clamped to [min, max], with (alpha, dphi1, dphi2) the post-strike state
 * and (a*, w1*, w2*) the target: the open-loop gait's post-strike state
 * (resolved by analysis/fixpoint.c before the run) or three given numbers.
 * With target = the open-loop gait the gait itself is unchanged and only
 * its stability moves. The value is a function of the section state, so
 * the stride map needs nothing more to carry: kick fixpoint's eigenvalues
 * are the closed loop's.
 */
#include "model/drive.h"

#include <math.h>

const char *kick_feedback_setting_word(enum kick_feedback_setting s)
{
    switch (s) {
    case KICK_FEEDBACK_NONE: return "none";
    case KICK_FEEDBACK_PUSHOFF_IMPULSE: return "pushoff.impulse";
    case KICK_FEEDBACK_AMPLITUDE: return "actuation.amplitude";
    case KICK_FEEDBACK_HIP_TORQUE: return "hip.torque";
    }
    return "?";
}

static int feedback_active(const struct kick_drive_settings *p)
{
    return p->feedback->setting != KICK_FEEDBACK_NONE;
}

static void feedback_init(struct kick_drives *d, const struct kick_drive_settings *p)
{
    const struct kick_feedback *f = p->feedback;
    const struct kick_drive_type *owner = kick_drive_owner_of(f->setting);
    const double base = owner ? owner->setting(p) : 0.0;
    d->feedback = (struct kick_drive_feedback){
        .setting = f->setting,
        .owner = owner,
        .base = base,
        .gain = {f->gain_alpha, f->gain_dphi1, f->gain_dphi2},
        .target = {f->target.value[0], f->target.value[1], f->target.value[2]},
        .min = f->min,
        .max = f->max,
        .value = base,
    };
}

static int feedback_strike(struct kick_drives *d, double t, int stance_leg,
                           const struct kick_state *post)
{
    (void)t;
    (void)stance_leg;
    struct kick_drive_feedback *f = &d->feedback;
    if (!post)
        return 0; /* earlier strikes' settings are not known: stride.c refuses the case */
    const double x[3] = {post->phi1, post->dphi1, post->dphi2};
    double v = f->base;
    for (int i = 0; i < 3; i++)
        v += f->gain[i] * (x[i] - f->target[i]);
    f->value = fmin(fmax(v, f->min), f->max);
    if (f->owner)
        f->owner->set(d, f->value);
    return 0;
}

const struct kick_drive_type kick_drive_feedback_type = {
    .name = "feedback",
    .active = feedback_active,
    .init = feedback_init,
    .strike = feedback_strike,
};
