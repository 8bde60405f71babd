/* drive_sine.c - the paper's actuation: both legs l0 + A sin(omega t + phase).
 *
 * One clock for the whole run, so both legs always have the same length and
 * the swap at a strike changes nothing (docs/physics.md, "Actuation that the
 * model can represent"). Across the stride map's section it carries its
 * phase at the strike.
 */
#include "model/drive.h"

#include <math.h>

static int sine_active(const struct kick_drive_settings *p)
{
    return p->actuation->profile == KICK_PROFILE_SINE;
}

static void sine_init(struct kick_drives *d, const struct kick_drive_settings *p)
{
    d->sine = (struct kick_drive_sine){
        .amplitude = p->actuation->amplitude,
        .omega = p->actuation->omega,
        .phase = p->actuation->phase,
    };
}

static void sine_leg(const struct kick_drives *d, double t, int leg, double *l, double *dl,
                     double *ddl)
{
    (void)leg;
    const struct kick_drive_sine *s = &d->sine;
    const double w = s->omega, arg = w * t + s->phase;
    *l += s->amplitude * sin(arg);
    *dl += s->amplitude * w * cos(arg);
    *ddl += -s->amplitude * w * w * sin(arg);
}

static enum kick_carry sine_carry(const struct kick_drive_settings *p)
{
    return p->actuation->amplitude != 0.0 && p->actuation->omega != 0.0 ? KICK_CARRY_PHASE
                                                                       : KICK_CARRY_NONE;
}

const struct kick_drive_type kick_drive_sine_type = {
    .name = "sine",
    .active = sine_active,
    .init = sine_init,
    .leg = sine_leg,
    .carry = sine_carry,
};
