/* params.h - every setting one run of the walker uses.
 *
 * A lesson file's sections ([model], [impact], [events], [actuation],
 * [solver], [render]) fill one struct kick_params; each [run NAME] section
 * starts from a copy of it, sets its initial state (section "run": phi1,
 * dphi1, ...) and may override any other setting as `section.key = value`.
 * Because the initial state is a setting like any other, a sweep axis can
 * name `run.phi1` as easily as `actuation.delay`.
 *
 * Units are SI throughout; angles follow the paper (docs/physics.md): the hip is
 * at l1 (sin phi1, cos phi1) from the stance foot, the swing foot at
 * hip + l2 (sin phi2, -cos phi2), and the walker advances toward -x.
 */
#ifndef KICK_PARAMS_H
#define KICK_PARAMS_H

#include <stdbool.h>

enum kick_equations {
    KICK_EQ_DERIVED, /* our own derivation from the Lagrangian (default) */
    KICK_EQ_PAPER    /* the paper's Eqs. (2)-(5) exactly as printed */
};

enum kick_scuffing {
    KICK_SCUFF_IGNORE, /* the swing foot may pass through the floor at mid-stance */
    KICK_SCUFF_FALL    /* touching the floor anywhere but ahead ends the run */
};

enum kick_profile {
    KICK_PROFILE_NONE,  /* constant legs, l = l0 */
    KICK_PROFILE_SINE,  /* both legs l0 + A sin(omega t + phase), one clock */
    KICK_PROFILE_PULSE  /* a sin^2 bump per heel strike on the chosen legs */
};

enum kick_legs {
    KICK_LEGS_BOTH,   /* both legs get the bump */
    KICK_LEGS_STANCE, /* the leg that is the stance leg after the strike */
    KICK_LEGS_SWING   /* the leg that is the swing leg after the strike */
};

enum kick_pushoff_timing {
    KICK_PUSH_BEFORE, /* just before the heel strike, the leading foot still in the air */
    KICK_PUSH_AFTER   /* just after it, the new stance foot pinned */
};

enum kick_events_backward {
    KICK_BACKWARD_FALL, /* the stance leg rotating back past its start ends the run */
    KICK_BACKWARD_ALLOW /* it may rock back and walk on */
};

/* The setting a feedback drive sets after each strike. */
enum kick_feedback_setting {
    KICK_FEEDBACK_NONE,            /* no feedback */
    KICK_FEEDBACK_PUSHOFF_IMPULSE, /* pushoff.impulse */
    KICK_FEEDBACK_AMPLITUDE,       /* actuation.amplitude of the pulses */
    KICK_FEEDBACK_HIP_TORQUE       /* hip.torque */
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
    KICK_PIC_ALL = 0x11fu,     /* `all`: every PNG picture (videos are asked by name) */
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
    KICK_AXES_SHARED /* one range for all runs, so they compare at a glance */
};

/* Units of the labels (render.units). */
enum kick_render_units {
    KICK_UNITS_AUTO,  /* scaled when g = l0 = 1 (the lesson is written in scaled units), else SI */
    KICK_UNITS_SI,    /* s, J, m */
    KICK_UNITS_SCALED /* time in sqrt(l0/g), energy in M g l0 */
};

struct kick_model {
    double hip_mass;   /* M, kg, > 0 */
    double foot_mass;  /* m, kg, > 0 (each foot) */
    double leg_length; /* l0, m, > 0: the unactuated length of both legs */
    double gravity;    /* g, m/s^2, > 0 */
    double slope;      /* gamma, rad, floor tilt, downhill toward -x */
    enum kick_equations equations;
};

struct kick_impact {
    double restitution; /* eta, 0..1: v_n+ = -eta v_n- at the striking foot */
};

struct kick_events {
    enum kick_scuffing scuffing;
    double min_step;      /* rad: a strike counts when phi1 <= -min_step */
    double max_step_time; /* s: no heel strike within this long is a fall */
    enum kick_events_backward backward; /* what tipping back past the start means */
};

struct kick_actuation {
    enum kick_profile profile;
    double amplitude; /* A, m, |A| < l0 */
    double omega;     /* sine: rad/s */
    double phase;     /* sine: rad */
    double delay;     /* pulse: s after the strike the bump starts, >= 0 */
    double width;     /* pulse: s the bump lasts, > 0 */
    enum kick_legs legs; /* pulse: which role gets the bump */
};

/* A push along the trailing leg at each heel strike (Kuo 2002). */
struct kick_pushoff {
    double impulse; /* P, N s, >= 0: delivered along the trailing leg */
    enum kick_pushoff_timing timing;
};

/* Torques between the legs: a spring and a sin^2 pulse after each strike. */
struct kick_hip {
    double stiffness;  /* k, N m/rad, >= 0: torque -k (theta - rest_angle) */
    double rest_angle; /* theta0, rad: the spring's rest angle between the legs */
    double torque;     /* N m, peak of the pulse; > 0 swings the swing leg forward */
    double delay;      /* s from the heel strike to the pulse's start, >= 0 */
    double width;      /* s the pulse lasts, > 0 (cut short by the next strike) */
};

/* The target of a feedback: the open-loop gait, or a given post-strike state. */
struct kick_feedback_target {
    int fixpoint;    /* 1: the open-loop periodic gait's post-strike state */
    double value[3]; /* alpha (rad), dphi1, dphi2 (rad/s) when not fixpoint, or once resolved */
    int resolved;    /* 1: value[] holds the target (set by analysis for fixpoint) */
};

/* Step-to-step feedback: after each strike one setting becomes its lesson
 * value plus the gains times the post-strike state's distance from target. */
struct kick_feedback {
    enum kick_feedback_setting setting;
    double gain_alpha;             /* setting's unit per rad */
    double gain_dphi1, gain_dphi2; /* setting's unit per rad/s */
    struct kick_feedback_target target;
    double min, max;               /* the setting is clamped to [min, max] */
};

/* The integrator (sim/integrator.h). */
enum kick_method {
    KICK_METHOD_ADAMS,   /* CVODE, variable-order Adams-Moulton, fixed-point iteration */
    KICK_METHOD_DOPRI,   /* ARKODE ERKStep, Dormand-Prince 7-stage 5(4) */
    KICK_METHOD_VERNER,  /* ARKODE ERKStep, Verner 8-stage 6(5) */
    KICK_METHOD_FEHLBERG /* ARKODE ERKStep, Fehlberg 13-stage 8(7) */
};

struct kick_solver {
    double rtol;     /* CVODE relative tolerance */
    double atol;     /* CVODE absolute tolerance (rad, rad/s) */
    double max_time; /* s, hard cap on a run's simulated time */
    int max_steps;   /* CVODE steps allowed between two outputs (mxstep) */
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
    enum kick_render_axes axes;   /* own or shared plot ranges on side-by-side slides */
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
    struct kick_model model;
    struct kick_impact impact;
    struct kick_events events;
    struct kick_actuation actuation;
    struct kick_pushoff pushoff;
    struct kick_hip hip;
    struct kick_feedback feedback;
    struct kick_solver solver;
    struct kick_render render;
    struct kick_start run;
};

/* The defaults every lesson starts from (the paper's biped, level floor). */
void kick_params_default(struct kick_params *p);

#endif
