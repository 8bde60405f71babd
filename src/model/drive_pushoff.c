/* drive_pushoff.c - a push along the trailing leg at every heel strike.
 *
 * Kuo (2002), Donelan, Kram and Kuo (2002): the trailing leg's actuator
 * delivers an impulse P along that leg while its foot is on the floor,
 * just before the strike (the leading foot still in the air) or just after
 * it (the new stance foot pinned). What the impulse does to the walker is
 * the heel-strike law's (model/impact.h); this drive only says how much
 * and when. Feedback may change P from strike to strike.
 */
#include "model/drive.h"

static int pushoff_active(const struct kick_drive_settings *p)
{
    return p->pushoff->impulse != 0.0 || p->feedback->setting == KICK_FEEDBACK_PUSHOFF_IMPULSE;
}

static void pushoff_init(struct kick_drives *d, const struct kick_drive_settings *p)
{
    d->pushoff = (struct kick_drive_pushoff){
        .impulse = p->pushoff->impulse,
        .timing = p->pushoff->timing,
    };
}

static double pushoff_impulse(const struct kick_drives *d, enum kick_pushoff_timing when)
{
    return d->pushoff.timing == when ? d->pushoff.impulse : 0.0;
}

static double pushoff_setting(const struct kick_drive_settings *p)
{
    return p->pushoff->impulse;
}

static void pushoff_set(struct kick_drives *d, double impulse)
{
    d->pushoff.impulse = impulse;
}

const struct kick_drive_type kick_drive_pushoff_type = {
    .name = "pushoff",
    .active = pushoff_active,
    .init = pushoff_init,
    .pushoff = pushoff_impulse,
    .owns = KICK_FEEDBACK_PUSHOFF_IMPULSE,
    .setting = pushoff_setting,
    .set = pushoff_set,
};
