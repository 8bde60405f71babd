/* scene.h - what one picture of one instant holds, and where.
 *
 * A scene is one or more runs on one frame clock. Plot limits are fixed for
 * the whole sequence: each run's own (computed from its samples) or, when
 * the first run's render.axes is shared, one set computed from every run's. It renders any
 * of its views at any frame into memory; render.c streams those to PNG.
 * The layout and projection functions are public so tests can find the
 * pixel a world point or a data point lands on; each kind's are in its own
 * file (render/picture.h lists them).
 */
#ifndef KICK_RENDER_SCENE_H
#define KICK_RENDER_SCENE_H

#include <stddef.h>
#include <stdint.h>

#include "render/canvas.h"
#include "render/curve.h"
#include "render/input.h"
#include "render/plot.h"
#include "render/theme.h"
#include "render/walker.h"

enum kick_view {
    KICK_VIEW_WALKER, /* the stick figure of one run */
    KICK_VIEW_PHASE,  /* its phase portrait */
    KICK_VIEW_ANGLES, /* its angles against time */
    KICK_VIEW_SLIDE,  /* 16:9: title, then every run's walker, phase, angles */
    KICK_VIEW_POSTER, /* one still of one run: chronophotograph over its plots */
    KICK_VIEW_ENERGY, /* one still of one run: its energies, the ledger per step and mass */
    KICK_VIEW_COUNT
};

struct kick_track {
    struct kick_render_run_input in;
    size_t n_clock;       /* frames on the clock, 0..n_clock-1 (the rest hold the end) */
    size_t *frame_sample; /* sample shown at each clock frame */
    double *cam_u;        /* smoothed camera (forward floor coordinate, m) per clock frame */
    double l_max;         /* m: longest leg over the run */
    struct kick_axis phi, dphi, angle, time; /* its plot axes: its own, or the scene's shared */
    struct kick_axis length; /* m: the legs' lengths panel under the angle plot */
    int lengths_vary;     /* 1: a leg changes length, so the angle plot has a lengths panel */
    struct kick_axis foot; /* m: the swing foot's height panel under the angle plot */
    int foot_matters;     /* 1: the swing foot touches the floor mid-step (it dips below it,
                             or events.scuffing = fall): the angle plot has a foot panel */
    double window;        /* s of the plots against time a many-step run shows, up to the
                             frame's time (the last few steps); 0: the whole run */
    int kick_windows[2];  /* 1: physical leg A's, B's length-change windows are shaded (it
                             changes length, but not all through the run) */
    int kick_shaded[2];   /* 1: its kicks are shaded at all (those windows or its push-offs) */
    int scaled;           /* 1: labels in scaled units (render.units) */
    double t_unit;        /* s per unit of its time labels: 1, or sqrt(l0/g) scaled */
    double e_unit;        /* J per unit of its energy labels: 1, or M g l0 scaled */
    double r_unit;        /* rad/s per unit of its rate labels: 1, or sqrt(g/l0) scaled */
    double l_unit;        /* m per unit of its length labels: 1, or l0 scaled */
    double widest_t, widest_e; /* s, J: the numbers of its longest readout (its last time, */
    int widest_step;           /* its last step, the energy of the most digits) */
    double widest_w[KICK_VIEW_COUNT]; /* px: that readout's width at the scene's readout_fs */
};

/* Curves a run keeps in a layer: phase phi2, phi1; angles phi2, phi1; lengths A, B;
 * the swing foot's height. */
#define KICK_CURVES_PER_RUN 7

/* A picture kept between frames (see enum kick_pass below). */
struct kick_base {
    int layer;                       /* gl layer id, 0: none yet */
    int valid;                       /* holds the static part */
    size_t committed;                /* frames whose curves it holds: 0..committed-1 */
    struct kick_curve_state *curves; /* KICK_CURVES_PER_RUN per run */
};

struct kick_scene {
    const char *title;
    struct kick_track *tracks;
    size_t n;
    int w, h;             /* px of every picture */
    double fps, dt;       /* playback frames per second; simulated s per frame */
    size_t n_frames;      /* clock frames of the longest run + the hold */
    double t_max;         /* s: the longest run's end */
    struct kick_axis phi, dphi, angle, time; /* plot axes over every run (render.axes = shared) */
    double l_max, mass_max;
    double impulse_max;   /* N s: the largest impulse of any run, heel strike or push (arrows) */
    double torque_max;    /* N m: the largest |hip torque| of any run (its arc) */
    const struct kick_theme *th;
    struct kick_canvas canvas;
    struct kick_base base[4];        /* phase, angles, slide, walker pictures */
    int shared_axes;                 /* 1: render.axes = shared (the tracks' axes are the scene's) */
    int legend_rows[KICK_VIEW_COUNT];   /* rows of the walker panels' legend in view V (every
                                         * item on one of them; the most any run needs) */
    int label_lines[KICK_VIEW_COUNT];   /* lines under the readout for the runs' labels (what
                                         * each changes, wrapped; 0: none) */
    double readout_fs[KICK_VIEW_COUNT]; /* px of the walker panels' readouts in the walker
                                         * picture and the slide, one size for every frame */
};

/* The plots are drawn in passes: what never changes (KICK_PASS_STATIC) and
 * the finished part of the curves (KICK_PASS_COMMIT, once per frame, in
 * frame order) go into a layer kept between frames; each frame copies the
 * layer and adds the curves' unfinished ends, the current state and the
 * cursor (KICK_PASS_DYNAMIC). A still draws everything at once
 * (KICK_PASS_FULL). */
enum kick_pass { KICK_PASS_STATIC, KICK_PASS_COMMIT, KICK_PASS_DYNAMIC, KICK_PASS_FULL };

struct kick_layout;

/* One kind of picture, listed once (scene.c's table; each kind is one file,
 * render/picture.h): the lesson's word and bit for it, where its files go,
 * how it is laid out and drawn. Every kind is the scene's w x h. */
struct kick_picture_kind {
    const char *name;    /* its word in render.pictures */
    const char *folder;  /* frames go to <run dir>/<folder>/frame_%05d.png; NULL: a still */
    const char *file;    /* a still's file in <run dir> (io/paths.h's name); NULL for frames */
    enum kick_view view; /* its index in the table */
    unsigned bit;        /* its enum kick_picture bit in kick_render.pictures */
    int base;            /* index in kick_scene.base of the picture kept between frames;
                            -1: drawn whole each time (a still) */
    int still;           /* 1: one picture of the whole run (camera fitted to its path) */
    int all_runs;        /* 1: shows every run of the scene side by side; 0: run 0 only */
    int legend_in_title; /* 1: the plots' legend and the legs' stand once in the title bar */
    double walker_inset; /* px at 1920 x 1080 between the walker panel's sides and its text */
    /* Where its panels go for run RUN (L is cleared first). */
    void (*layout)(const struct kick_scene *sc, size_t run, struct kick_layout *L);
    /* Draws it, for run RUN at FRAME, in pass PASS. */
    void (*draw)(struct kick_canvas *c, struct kick_scene *sc, size_t run, size_t frame,
                 enum kick_pass pass);
};

/* The kind of V (an unknown V: the walker's). */
const struct kick_picture_kind *kick_picture_kind(enum kick_view v);

/* The kinds, one file each (as model/drive.h's drives are), listed in
 * scene.c's table; render/picture.h is what their files share. */
extern const struct kick_picture_kind kick_picture_walker_kind; /* picture_walker.c */
extern const struct kick_picture_kind kick_picture_phase_kind;  /* picture_phase.c */
extern const struct kick_picture_kind kick_picture_angles_kind; /* picture_angles.c */
extern const struct kick_picture_kind kick_picture_slide_kind;  /* picture_slide.c */
extern const struct kick_picture_kind kick_picture_poster_kind; /* picture_poster.c */
extern const struct kick_picture_kind kick_picture_energy_kind; /* picture_energy.c */
/* The walker panels' readout size in the walker picture and the slide, and
 * each run's widest readout at it (picture_walker.c; kick_scene_init calls
 * it once per scene). */
void kick_picture_readouts(struct kick_scene *sc);
/* Which legs' kicks the plots against time shade (kick_track.kick_windows,
 * kick_shaded; picture_angles.c; kick_scene_init calls it once). */
void kick_picture_kick_shading(struct kick_scene *sc);
/* The curves run RUN keeps in view V's kept picture (KICK_CURVES_PER_RUN:
 * phase phi2, phi1; angles phi2, phi1; lengths A, B; foot), NULL for a still. */
struct kick_curve_state *kick_scene_curves(struct kick_scene *sc, enum kick_view v, size_t run);

/* Builds a scene over RUNS (the first run's params give size and clock).
 * 0, or -1 with a message (e.g. a trajectory without samples). */
int kick_scene_init(struct kick_scene *sc, const char *title,
                    const struct kick_render_run_input *runs, size_t n, char *err, size_t errlen);
void kick_scene_free(struct kick_scene *sc);

/* The sample run RUN shows at FRAME (frames past its end: its last sample). */
size_t kick_scene_sample(const struct kick_scene *sc, size_t run, size_t frame);
/* 1 when FRAME is past the end of run RUN. */
int kick_scene_ended(const struct kick_scene *sc, size_t run, size_t frame);

/* Where things go in view V (RUN: which run, ignored for the slide's title). */
struct kick_layout {
    struct kick_rect title;  /* title bar (w = 0: none) */
    struct kick_rect header; /* run name line above the panels (w = 0: none) */
    struct kick_rect walker, phase, angles; /* w = 0: not in this view */
    struct kick_rect energy, ledger, masses; /* the energy picture's three plots */
};
void kick_scene_layout(const struct kick_scene *sc, enum kick_view v, size_t run,
                       struct kick_layout *L);
/* The walker's view of run RUN at FRAME in view V (camera included). */
void kick_scene_walker_view(const struct kick_scene *sc, enum kick_view v, size_t run,
                            size_t frame, struct kick_walker_view *wv);
/* The phase portrait's and the angle plot's axes and area for run RUN in V. */
void kick_scene_phase_plot(const struct kick_scene *sc, enum kick_view v, size_t run,
                           struct kick_plot *p);
void kick_scene_angles_plot(const struct kick_scene *sc, enum kick_view v, size_t run,
                            struct kick_plot *p);
/* The legs' lengths under the angle plot (0: the run's legs keep their
 * length, so there is no such panel). */
int kick_scene_lengths_plot(const struct kick_scene *sc, enum kick_view v, size_t run,
                            struct kick_plot *p);
/* The angle plot and the panels under it at FRAME: a windowed run's
 * (kick_track.window) time axis moves with the frame's time, the others'
 * are the same at every frame (what the functions above give). The lengths
 * panel when the legs change length, the swing foot's height when it
 * matters (kick_track.foot_matters), as room allows (the foot first). */
struct kick_angle_plots {
    struct kick_plot angles, lengths, foot;
    int has_lengths, has_foot;
};
void kick_scene_angle_plots(const struct kick_scene *sc, enum kick_view v, size_t run,
                            size_t frame, struct kick_angle_plots *out);
/* The instants the swing foot of run RUN goes down through the floor
 * mid-step (a scuff), up to MAX of them in T[]; the count returned. */
size_t kick_scene_scuffs(const struct kick_scene *sc, size_t run, double *t, size_t max);
/* The energy picture's plots of run RUN: energies against time, the
 * ledger per step, the first strike's energy per mass. */
void kick_scene_energy_plots(const struct kick_scene *sc, size_t run, struct kick_plot *energy,
                             struct kick_plot *ledger, struct kick_plot *masses);
/* Physical leg P (0: A, 1: B) of run RUN changes length or pushes off at
 * time T (s): what the angle plot shades. */
int kick_scene_leg_kicks(const struct kick_scene *sc, size_t run, int leg, double t);
/* Which unit run RUN's labels use for time, energy, rate, distance and
 * speed ("s", "J", ... or the scaled ones). */
enum kick_quantity { KICK_Q_TIME, KICK_Q_ENERGY, KICK_Q_RATE, KICK_Q_LENGTH, KICK_Q_SPEED };
const char *kick_scene_unit(const struct kick_scene *sc, size_t run, enum kick_quantity q);
/* The poster's caption under its poses ("a pose every 0.2 s, ..."), the
 * time between them in the labels' units. */
void kick_scene_poster_caption(const struct kick_scene *sc, size_t run, char *buf, size_t len);
/* The line under a poster's title: why run RUN ended, its strikes, how far
 * it went in how long and how fast, in its labels' units. */
void kick_scene_poster_summary(const struct kick_scene *sc, size_t run, char *buf, size_t n);
/* Run RUN's feedback label at time T (s) into BUF: what its feedback set at
 * the last strike by T (at the run's start before the first), in its
 * labels' units ("feedback \u03c4 = 3.1\u00d710\u207b\u00b9\u00b9 M g l"); 1, or
 * 0 (and "") when the run has no feedback. The walker panel draws it
 * beside the hip. */
int kick_scene_feedback_label(const struct kick_scene *sc, size_t run, double t, char *buf,
                              size_t n);
/* An impulse arrow's label: J (N s) in run RUN's labels' units, "push "
 * before it for a push-off (PUSH 1), else "total " (the floor's impulse at a
 * strike, normal and friction together: more than steps.csv's
 * impulse_normal). */
void kick_scene_impulse_label(const struct kick_scene *sc, size_t run, double j, int push,
                              char *buf, size_t n);
/* Strikes of run RUN whose impulses are drawn at FRAME (held a few frames
 * after they act): the first index in *first, the count returned. */
size_t kick_scene_held_strikes(const struct kick_scene *sc, size_t run, size_t frame,
                               size_t *first);
/* How a pose is drawn (disc sizes shared by the scene's runs). */
void kick_scene_pose_style(const struct kick_scene *sc, struct kick_pose_style *ps);
/* Picture scale of the scene (theme lengths are multiplied by it). */
double kick_scene_scale(const struct kick_scene *sc);

/* Renders view V of run RUN at FRAME (the poster ignores FRAME) into RGBA.
 * Phase, angle and slide pictures keep what they have drawn of the curves
 * between calls: in frame order each frame costs only what is new; frames
 * out of order are still exact (the kept part is rebuilt from the start).
 * (KICK_SCENE_CHANNELS * w * h bytes, rows top first, alpha 255).
 * 0, or -1 with a message. */
#define KICK_SCENE_CHANNELS 4
int kick_scene_render(struct kick_scene *sc, enum kick_view v, size_t run, size_t frame,
                      uint8_t *rgba, char *err, size_t errlen);

#endif
