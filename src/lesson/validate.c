/* validate.c - checks of settings taken together, which no single key's
 * range can express: the actuation the model can represent (docs/physics.md,
 * "Actuation that the model can represent"), the printed equations' limits,
 * a start the walker can have, and budgets of time and frames. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "lesson/lesson.h"

#define MSG_LEN 512
#define MAX_PIXELS (8192.0 * 8192.0)
#define FOOT_TOLERANCE 1e-9 /* m: a start exactly on the floor is allowed */

static const char *legs_name(enum kick_legs legs)
{
    return legs == KICK_LEGS_STANCE ? "stance" : legs == KICK_LEGS_SWING ? "swing" : "both";
}

int kick_params_check(const struct kick_params *p, kick_report_fn report, void *ctx)
{
    const struct kick_model *mo = &p->model;
    const struct kick_actuation *a = &p->actuation;
    const struct kick_start *r = &p->run;
    char m[MSG_LEN];
    int n = 0;
#define REPORT(...)                          \
    do {                                     \
        snprintf(m, sizeof m, __VA_ARGS__);  \
        if (report)                          \
            report(ctx, m);                  \
        n++;                                 \
    } while (0)

    /* A leg that would reach zero or negative length. */
    if (a->profile != KICK_PROFILE_NONE && !(fabs(a->amplitude) < mo->leg_length))
        REPORT("|actuation.amplitude| = %g m must be less than model.leg_length = %g m "
               "(a leg cannot shrink to nothing): lower the amplitude or lengthen the legs",
               fabs(a->amplitude), mo->leg_length);

    if (a->profile == KICK_PROFILE_SINE && a->legs != KICK_LEGS_BOTH)
        REPORT("actuation.legs = %s with profile = sine: a sine on one role would make both "
               "legs' lengths jump at every heel strike (docs/physics.md, \"Actuation that the "
               "model can represent\": a leg whose length jumps is an impulse the model cannot "
               "represent); use profile = pulse to kick one leg",
               legs_name(a->legs));

    if (a->profile == KICK_PROFILE_PULSE && a->legs != KICK_LEGS_BOTH &&
        mo->equations == KICK_EQ_PAPER)
        REPORT("actuation.legs = %s with model.equations = paper: the printed equations have "
               "one leg length for both legs; use equations = derived for a kick on one leg",
               legs_name(a->legs));

    const struct kick_feedback *fb = &p->feedback;
    if (mo->equations == KICK_EQ_PAPER
        && (p->pushoff.impulse != 0 || p->hip.stiffness != 0 || p->hip.torque != 0
            || fb->setting != KICK_FEEDBACK_NONE))
        REPORT("[pushoff], [hip] and [feedback] with model.equations = paper: the printed "
               "equations have no place for a push-off or a hip torque; use equations = derived");

    if (fb->setting != KICK_FEEDBACK_NONE && fb->min > fb->max)
        REPORT("feedback.min = %g is more than feedback.max = %g: the setting would have no "
               "value to take; swap them or widen the range", fb->min, fb->max);

    if (fb->setting == KICK_FEEDBACK_PUSHOFF_IMPULSE && fb->min < 0)
        REPORT("feedback.min = %g with setting = pushoff.impulse: an impulse along the leg can "
               "only push, so the feedback must keep it >= 0; set feedback.min = 0 or more",
               fb->min);

    if (fb->setting == KICK_FEEDBACK_AMPLITUDE && a->profile != KICK_PROFILE_PULSE)
        REPORT("feedback.setting = actuation.amplitude needs actuation.profile = pulse: only "
               "a bump that starts and ends at rest can change its amplitude between steps "
               "without a jump in the legs' length");

    if (fb->setting == KICK_FEEDBACK_AMPLITUDE
        && !(fabs(fb->min) < mo->leg_length && fabs(fb->max) < mo->leg_length))
        REPORT("feedback.min = %g and max = %g with setting = actuation.amplitude: the "
               "amplitude must stay below model.leg_length = %g m in size; narrow the range",
               fb->min, fb->max, mo->leg_length);

    if (mo->equations == KICK_EQ_PAPER && mo->slope != 0)
        REPORT("model.slope = %g rad with model.equations = paper: the printed equations are "
               "for a level floor; use equations = derived or slope = 0",
               mo->slope);

    if (r->duration > p->solver.max_time)
        REPORT("run.duration = %g s is longer than solver.max_time = %g s: raise "
               "solver.max_time or shorten duration",
               r->duration, p->solver.max_time);

    /* Both legs start at the same length: l0, plus the sine's value at t = 0. */
    double l = mo->leg_length + (a->profile == KICK_PROFILE_SINE ? a->amplitude * sin(a->phase) : 0);
    double height = l * (cos(r->phi1) - cos(r->phi2));
    if (height < -FOOT_TOLERANCE)
        REPORT("the swing foot starts %.3g m below the floor: with equal legs it needs "
               "|phi2| >= |phi1| (here phi1 = %g rad, phi2 = %g rad); raise |phi2| or lower |phi1|",
               -height, r->phi1, r->phi2);

    const struct kick_render *re = &p->render;
    double frames = r->duration * re->fps * re->slowdown;
    if (re->pictures != 0 && frames > KICK_MAX_FRAMES)
        REPORT("duration %g s x fps %g x slowdown %g is %.0f frames; the limit is %d: lower "
               "fps, slowdown or duration (or set render.pictures = none)",
               r->duration, re->fps, re->slowdown, ceil(frames), KICK_MAX_FRAMES);

    if ((double)re->width * re->height > MAX_PIXELS)
        REPORT("render.width x render.height = %d x %d px is too many pixels; the limit is "
               "8192 x 8192: lower width or height",
               re->width, re->height);

    /* yuv420p stores colour at half resolution in both directions. */
    if ((re->pictures & (KICK_PIC_MP4 | KICK_PIC_WEBM)) && (re->width % 2 || re->height % 2))
        REPORT("render.width x render.height = %d x %d px: mp4 and webm need an even width "
               "and height (yuv420p keeps colour for 2 x 2 pixels); use %d x %d",
               re->width, re->height, re->width + re->width % 2, re->height + re->height % 2);

    if ((re->pictures & KICK_PIC_GIF) && re->gif_width != 0 &&
        (re->gif_width < 16 || re->gif_width > re->width))
        REPORT("render.gif_width = %d px: slide.gif is scaled down from the %d px wide slide, "
               "so its width must be 16..%d px (or 0 for half the slide's width)",
               re->gif_width, re->width, re->width);
#undef REPORT
    return n;
}

struct first_message {
    char *err;
    size_t errlen;
    int seen;
};

static void keep_first(void *ctx, const char *message)
{
    struct first_message *f = ctx;
    if (!f->seen++ && f->err && f->errlen)
        snprintf(f->err, f->errlen, "%s", message);
}

int kick_params_validate(const struct kick_params *p, char *err, size_t errlen)
{
    struct first_message f = { err, errlen, 0 };
    if (err && errlen)
        err[0] = '\0';
    return kick_params_check(p, keep_first, &f) ? -1 : 0;
}
