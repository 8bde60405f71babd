/* validate.c - checks of settings taken together, which no single key's
 * range can express: the actuation the model can represent (docs/physics.md,
 * "Actuation that the model can represent"), the printed equations' limits,
 * a start the walker can have, and budgets of time and frames. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "lesson/lesson.h"
#include "sim/trajectory.h"

#define KICK_SAMPLE_BYTES ((double)sizeof(struct kick_sample))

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

int kick_params_extremes(const struct kick_params *p, char *buf, size_t n)
{
    const struct kick_model *mo = &p->model;
    const double T = sqrt(mo->leg_length / mo->gravity);  /* s */
    const double E = mo->hip_mass * mo->gravity * mo->leg_length; /* J */
    const double I = mo->hip_mass * sqrt(mo->gravity * mo->leg_length); /* N s */
    const struct {
        const char *key, *unit, *scale;
        double value, ratio; /* ratio: the value in the walker's units */
        int small;           /* 1: too small is the trouble (a duration) */
    } s[] = {
        {"hip.stiffness", "N m/rad", "M g l0 per rad", p->hip.stiffness, p->hip.stiffness / E, 0},
        {"hip.torque", "N m", "M g l0", p->hip.torque, fabs(p->hip.torque) / E, 0},
        {"pushoff.impulse", "N s", "M sqrt(g l0)", p->pushoff.impulse, p->pushoff.impulse / I, 0},
        {"actuation.omega", "rad/s", "per sqrt(l0/g)", p->actuation.omega,
         p->actuation.profile == KICK_PROFILE_SINE ? p->actuation.omega * T : 0, 0},
        {"actuation.width", "s", "sqrt(l0/g)", p->actuation.width,
         p->actuation.profile == KICK_PROFILE_PULSE ? p->actuation.width / T : 1, 1},
        {"hip.width", "s", "sqrt(l0/g)", p->hip.width, p->hip.torque != 0 ? p->hip.width / T : 1,
         1},
        {"model.foot_mass", "kg", "M", mo->foot_mass, mo->foot_mass / mo->hip_mass, 0},
    };
    const double far = 1e3;
    int count = 0;
    size_t at = 0;
    buf[0] = '\0';
    for (size_t i = 0; i < sizeof s / sizeof s[0]; i++) {
        const int out = s[i].small ? s[i].ratio < 1 / far : s[i].ratio > far;
        if (!out || at >= n)
            continue;
        at += (size_t)snprintf(buf + at, n - at, "%s%s = %g %s (%.3g %s)", count ? "; " : "",
                               s[i].key, s[i].value, s[i].unit, s[i].ratio, s[i].scale);
        count++;
    }
    return count;
}

/* "370 GB", "12 MB": BYTES rounded, for a message. */
static void say_bytes(char *buf, size_t n, double bytes)
{
    static const char *const unit[] = {"bytes", "KB", "MB", "GB", "TB", "PB"};
    int u = 0;
    while (bytes >= 1000 && u < 5) {
        bytes /= 1000;
        u++;
    }
    snprintf(buf, n, "%.*f %s", bytes < 10 && u ? 1 : 0, bytes, unit[u]);
}

int kick_params_check_record(const struct kick_params *p, kick_report_fn report, void *ctx)
{
    /* drawing, the frame count's limit and kick_samples_per_frame bound it */
    const double samples = kick_recorded_samples(p);
    if (p->render.pictures || !(samples > KICK_MAX_SAMPLES))
        return 0;
    char mem[32], csv[32], mem_max[32], csv_max[32], m[MSG_LEN];
    say_bytes(mem, sizeof mem, samples * KICK_SAMPLE_BYTES);
    say_bytes(csv, sizeof csv, samples * KICK_ROW_BYTES);
    say_bytes(mem_max, sizeof mem_max, KICK_MAX_SAMPLES * KICK_SAMPLE_BYTES);
    say_bytes(csv_max, sizeof csv_max, KICK_MAX_SAMPLES * KICK_ROW_BYTES);
    const double duration = fmin(p->run.duration, p->solver.max_time);
    snprintf(m, sizeof m,
             "run.duration %g s x render.fps %g x render.slowdown %g records %.3g samples "
             "(about %s in memory and %s of trajectory.csv); a run records at most %.0f (%s, "
             "%s): lower render.fps or render.slowdown (a sample every 1 / (fps x slowdown) s "
             "of the walker's time, pictures or not) or run.duration, to at most %.4g s here",
             duration, p->render.fps, p->render.slowdown, samples, mem, csv, KICK_MAX_SAMPLES,
             mem_max, csv_max, KICK_MAX_SAMPLES * kick_sample_dt(p));
    if (report)
        report(ctx, m);
    return 1;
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
