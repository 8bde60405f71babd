/* params.h - every setting one run of the walker uses.
 *
 * The simulator's input (sim/sim.h: kick_simulate), so it lives with the
 * simulator, below the lesson parser (lesson/), which fills it. The
 * simulator reads every section but [render]: the pictures' settings ride
 * along for render/ and io/, and the frame clock made from them is the
 * caller's (lesson.h: kick_sample_dt), handed in as kick_sim_options
 * (tests/layers/check_includes.sh keeps sim/ from reading render.*).
 *
 * A lesson file's sections ([model], [impact], [events], [actuation],
 * [solver], [render]) fill one struct kick_params; each [run NAME] section
 * starts from a copy of it, sets its initial state (section "run": phi1,
 * dphi1, ...) and may override any other setting as `section.key = value`.
 * Because the initial state is a setting like any other, a sweep axis can
 * name `run.phi1` as easily as `actuation.delay`.
 *
 * The physical sections' types (the walker, the strike, the drives) are the
 * model's, in model/params.h; this header adds the run's events, solver,
 * pictures and start, and composes them.
 *
 * Units are SI throughout; angles follow the paper (docs/physics.md): the hip is
 * at l1 (sin phi1, cos phi1) from the stance foot, the swing foot at
 * hip + l2 (sin phi2, -cos phi2), and the walker advances toward -x.
 */
#ifndef KICK_SIM_PARAMS_H
#define KICK_SIM_PARAMS_H

#include <stdbool.h>

#include "model/params.h"

enum kick_scuffing {
    KICK_SCUFF_IGNORE, /* the swing foot may pass below the floor at mid-stance, by at
                          most KICK_SCUFF_DEPTH l0; deeper is a fall */
    KICK_SCUFF_FALL    /* touching the floor anywhere but ahead ends the run */
};

/* How deep an ignored scuff may go, in leg lengths l0: a point foot on a
 * rigid leg dips below the floor as the legs pass each other unless the
 * swing leg is the shorter (l (cos phi1 - cos phi2) < 0 while |phi1| >
 * |phi2|); the simplest walking model ignores it as if a knee lifted the
 * foot. 5 % of the leg is what a knee bent by 36 degrees takes off a leg
 * of two equal segments (l (1 - cos 18 deg)); people bend theirs about 60
 * degrees in mid-swing. The lessons' own gaits dip less than 0.2 %.
 * Deeper, the foot has gone through the floor: the run ends as a fall
 * (sim.c). events.scuffing's help in lesson/keys.c states this number. */
#define KICK_SCUFF_DEPTH 0.05

/* Lowest points of the swing foot's path that lie within this fraction of
 * l0 of one another tie: foot_clearance_min_t is the first lowest point
 * within KICK_CLEARANCE_TIE l0 of foot_clearance_min (sim.c). A gait's steps
 * have lowest points equal but for the integrator's and the maths
 * library's last digits (lesson 8's are zeros, -7e-19 against -6.5e-19),
 * which differ between machines by far less than 1 um a metre of leg and
 * picked any step as "the" lowest; a class reads clearances in mm. */
#define KICK_CLEARANCE_TIE 1e-6

enum kick_events_backward {
    KICK_BACKWARD_FALL, /* the stance leg rotating back past its start ends the run */
    KICK_BACKWARD_ALLOW /* it may rock back and walk on */
};

enum kick_start_kind {
    KICK_START_INITIAL, /* start from phi1, dphi1, phi2, dphi2 as given */
    KICK_START_FIXPOINT /* search the periodic gait first, start on it */
};

/* Pictures a run can write, as bits of kick_render.pictures. */
enum kick_picture {
    KICK_PIC_WALKER = 1u << 0, /* walker/frame_NNNNN.png */
    KICK_PIC_PHASE = 1u << 1,  /* phase/ */
    KICK_PIC_ANGLES = 1u << 2, /* angles/ */
    KICK_PIC_SLIDE = 1u << 3,  /* slide/ */
    KICK_PIC_POSTER = 1u << 4, /* poster.png */
    KICK_PIC_PNGS = 0x11fu,    /* `all`: every PNG picture (videos are asked by name) */
    KICK_PIC_MP4 = 1u << 5,    /* slide.mp4: the slide as H.264 */
    KICK_PIC_WEBM = 1u << 6,   /* slide.webm: VP9 */
    KICK_PIC_GIF = 1u << 7,    /* slide.gif: scaled to render.gif_width at render.gif_fps */
    KICK_PIC_VIDEOS = 0xe0u,   /* the three videos; they need a build with video */
    KICK_PIC_ENERGY = 1u << 8  /* energy.png: energies, the ledger per step and per mass */
};

/* How the walker's camera moves (render.view). */
enum kick_render_view {
    KICK_RENDER_FOLLOW, /* follows the hip, smoothly, a window of a few steps wide */
    KICK_RENDER_FIXED   /* stands still, fitted to the whole run's path */
};

/* Axes of the runs of a side-by-side slide (render.axes). */
enum kick_render_axes {
    KICK_AXES_OWN,   /* each run's plots fitted to its own ranges */
    KICK_AXES_TIME,  /* its own ranges, but one time axis for the runs that show all of theirs */
    KICK_AXES_SHARED /* one range for all runs, so they compare at a glance */
};

/* Units of the labels (render.units). */
enum kick_render_units {
    KICK_UNITS_AUTO,  /* scaled when g = l0 = 1 (the lesson is written in scaled units), else SI */
    KICK_UNITS_SI,    /* s, J, m */
    KICK_UNITS_SCALED /* time in sqrt(l0/g), energy in M g l0 */
};

struct kick_events {
    enum kick_scuffing scuffing;
    double min_step;      /* rad: a strike counts when phi1 <= -min_step */
    double max_step_time; /* s: no heel strike within this long is a fall */
    enum kick_events_backward backward; /* what tipping back past the start means */
};

/* The integrator (sim/integrator.h). ARKODE's Verner 6(5) and Fehlberg
 * 8(7) pairs were here too: slower than Dormand-Prince on the walker's step
 * and off the physics tests' energy bound (tests/core/meson.build runs them
 * with each method): at rtol 1e-9 over 10 s of the free double pendulum
 * the energy drifts 1.8e-6 (Adams), 3.3e-7 (Dormand-Prince), 6.1e-6
 * (Fehlberg), 7.2e-5 (Verner), relative. */
enum kick_method {
    KICK_METHOD_ADAMS, /* CVODE, variable-order Adams-Moulton, fixed-point iteration */
    KICK_METHOD_DOPRI  /* ARKODE ERKStep, Dormand-Prince 7-stage 5(4) */
};

struct kick_solver {
    double rtol;     /* the integrator's relative tolerance */
    double atol;     /* its absolute tolerance (rad, rad/s) */
    double max_time; /* s, hard cap on a run's simulated time */
    int max_steps;   /* integrator steps allowed between two outputs (mxstep) */
    enum kick_method method;
};

struct kick_render {
    int width, height; /* px of every picture (slide: the whole composite) */
    double fps;        /* frames per second of playback */
    double slowdown;   /* playback is this many times slower than real time */
    unsigned pictures; /* enum kick_picture bits */
    int compression;   /* PNG zlib level 0..9 */
    int gif_width;     /* px of slide.gif, 0: half of width */
    double gif_fps;    /* frames per second of slide.gif (at most fps) */
    enum kick_render_view view;   /* the walker's camera */
    enum kick_render_axes axes;   /* own, time or shared plot ranges on side-by-side slides */
    enum kick_render_units units; /* SI or scaled labels */
};

/* The initial state and budget of one run (section "run"). */
struct kick_start {
    double phi1, dphi1, phi2, dphi2; /* rad, rad/s, paper's convention */
    int steps;                       /* heel strikes to simulate */
    double duration;                 /* s of simulated time */
    enum kick_start_kind start;
};

struct kick_params {
    struct kick_model model;         /* [model]: the walker and its floor (model/params.h) */
    struct kick_impact impact;       /* [impact]: the heel-strike law (model/params.h) */
    struct kick_events events;       /* [events]: what ends a step or the run */
    struct kick_actuation actuation; /* [actuation]: leg lengths (model/params.h) */
    struct kick_pushoff pushoff;     /* [pushoff] (model/params.h) */
    struct kick_hip hip;             /* [hip] (model/params.h) */
    struct kick_feedback feedback;   /* [feedback] (model/params.h) */
    struct kick_solver solver;       /* [solver]: the integrator's settings */
    struct kick_render render;       /* [render]: the pictures */
    struct kick_start run;           /* [run NAME]: the initial state and budget */
};

/* The drives' view of P (model/drive.h): pointers into it. */
static inline struct kick_drive_settings kick_params_drives(const struct kick_params *p)
{
    return (struct kick_drive_settings){
        .actuation = &p->actuation,
        .pushoff = &p->pushoff,
        .hip = &p->hip,
        .feedback = &p->feedback,
    };
}

/* 1 when a run with settings P draws any picture, and so is on its
 * lesson's side-by-side slide (render.pictures = none leaves a run off it,
 * as lesson 6's run for its sweep only). The renderer draws by it, `kick run` links the
 * side-by-side of one such run to that run's files by it, and the page
 * marks the side-by-side's timeline by it. */
static inline int kick_params_draws(const struct kick_params *p)
{
    return p->render.pictures != 0;
}

#endif
