/* drive.h - the walker's actuators ("drives"), each behind one interface.
 *
 * A drive is one actuator. Each is one file (drive_sine.c, drive_pulse.c,
 * drive_pushoff.c, drive_hip.c, drive_feedback.c) that fills one constant
 * struct kick_drive_type, in the manner of REBOUND's integrators: its name
 * and the contributions it can make, any of which may be NULL (its keys and
 * their documentation are rows of the one key table, lesson/keys.c, which
 * lies above model/):
 *
 *   leg        lengths of the physical legs l, l', l'' (added to l0; the
 *              lengths and rates must stay continuous, docs/physics.md)
 *   force      a generalised force (Q1, Q2) on (phi1, phi2), N m; its power
 *              Q . dphi is the drive's work rate
 *   stored     the energy the drive stores, J (a spring's), and its gradient
 *              dU/d(phi1, phi2): its force on the walker is -dU, which does
 *              no work but moves energy into U; the walker's energy is
 *              kinetic + gravitational + every drive's U (docs/physics.md)
 *   pushoff    an impulse along the trailing leg at a heel strike, just
 *              before it or just after it (model/impact.h says the law)
 *   next_break the next instant where the contributions' smoothness breaks,
 *              so the integrator restarts there
 *   segment    fix, from the middle of [t0, t1], which pieces of the drive
 *              run between two breaks (so an evaluation a few ulps past a
 *              break sees the same smooth formula)
 *   strike     a hook after each heel strike (and once at the run's start,
 *              which counts as a strike): schedule what the strike starts
 *   carry      what of the drive crosses the stride map's section, beyond
 *              the post-strike state (analysis/stride.h)
 *   owns, setting, set
 *              the one setting of the drive that feedback may set
 *              (drive_feedback.c), its lesson value, and how the drive
 *              takes a new value of it; feedback asks the owner through
 *              these and knows nothing of the other drives' state
 *
 * Several drives act at once: lengths add, forces add, impulses of the
 * same timing add. The one switch over drives is the table in drive.c.
 * A new actuator is one new file and its row there, and its settings,
 * keys, section and state in the places docs/design.md, "Adding a drive"
 * lists (about a dozen).
 *
 * Options weighed: a union of per-drive states behind an enum (Box2D's
 * joints) against opaque per-drive allocations (REBOUND). The union wins:
 * a struct kick_drives is copied by value into every stride-map
 * evaluation and sweep cell, with no allocation and no free.
 */
#ifndef KICK_DRIVE_H
#define KICK_DRIVE_H

#include "model/params.h"
#include "model/biped.h"

#define KICK_MAX_BUMPS 64 /* pulses pending or running at one time */

/* What a drive carries across the section just after a heel strike. */
enum kick_carry {
    KICK_CARRY_NONE,     /* nothing: the post-strike state says it all */
    KICK_CARRY_PHASE,    /* the sine's phase at the strike, rad (wraps) */
    KICK_CARRY_DURATIONS /* durations of the previous steps (pulses running through strikes) */
};

/* sine: both legs l0 + A sin(omega t + phase) on the run's own clock. */
struct kick_drive_sine {
    double amplitude; /* A, m */
    double omega;     /* rad/s */
    double phase;     /* rad at t = 0 */
};

/* One sin^2 bump of the pulse drive, on one physical leg. */
struct kick_bump {
    int leg;          /* physical leg 0 or 1 */
    double t_start;   /* s */
    double amplitude; /* m, fixed when the bump is scheduled */
    int on;           /* running in the current segment */
};

/* pulse: after each strike, bumps A sin^2(pi (t - t_s) / width) on the
 * legs with the chosen role, t_s = t_strike + delay; a bump stays on its
 * physical leg until it ends, through a strike if need be. */
struct kick_drive_pulse {
    double amplitude;    /* A, m, for the bumps scheduled next (feedback may change it) */
    double delay, width; /* s */
    enum kick_legs legs;
    struct kick_bump bumps[KICK_MAX_BUMPS];
    int n_bumps;
    int segment;         /* 1: the bumps' `on` flags hold for the current segment */
};

/* pushoff: an impulse along the trailing leg at each strike. */
struct kick_drive_pushoff {
    double impulse; /* P, N s, for the next strike (feedback may change it) */
    enum kick_pushoff_timing timing;
};

/* hip: a spring between the legs and a sin^2 torque pulse after each strike. */
struct kick_drive_hip {
    double stiffness, rest_angle; /* N m/rad, rad */
    double torque;                /* N m, of the pulse started at the last strike */
    double delay, width;          /* s */
    double t_start;               /* s, the current pulse's start (strike + delay) */
    int on;                       /* the pulse runs in the current segment */
    int segment;                  /* 1: `on` holds for the current segment */
};

/* feedback: after each strike, one setting = base + gains . (post - target). */
struct kick_drive_feedback {
    enum kick_feedback_setting setting;
    const struct kick_drive_type *owner; /* the drive that owns the setting (NULL: none) */
    double base;          /* the setting's lesson value */
    double gain[3];       /* per rad, per rad/s, per rad/s */
    double target[3];     /* alpha, dphi1, dphi2 */
    double min, max;      /* clamp */
    double value;         /* the setting's value set at the last strike */
};

enum kick_drive_id {
    KICK_DRIVE_FEEDBACK, /* first: its strike hook sets what the others schedule */
    KICK_DRIVE_SINE,
    KICK_DRIVE_PULSE,
    KICK_DRIVE_PUSHOFF,
    KICK_DRIVE_HIP,
    KICK_N_DRIVES
};

/* Every drive's state and which drives a run has. */
struct kick_drives {
    double l0; /* m, the unactuated leg length */
    struct kick_drive_feedback feedback;
    struct kick_drive_sine sine;
    struct kick_drive_pulse pulse;
    struct kick_drive_pushoff pushoff;
    struct kick_drive_hip hip;
    const struct kick_drive_type *on[KICK_N_DRIVES]; /* the active drives, table order */
    int n_on;
    int has_lengths; /* some active drive moves the legs */
    int has_force;   /* some active drive has a generalised force or stores energy */
    int has_pushoff; /* some active drive pushes at strikes */
    /* Counts the changes of the drives' state (restarts, strikes; 0 after init):
     * the lengths at t are the same while it is, so a caller may keep them
     * (sim.c does, for the integrator's calls at one t). */
    unsigned long generation;
};

struct kick_drive_type {
    const char *name; /* as in lesson files: the section or profile that turns it on */
    int (*active)(const struct kick_drive_settings *p);
    void (*init)(struct kick_drives *d, const struct kick_drive_settings *p);
    void (*leg)(const struct kick_drives *d, double t, int leg, double *l, double *dl,
                double *ddl);
    void (*force)(const struct kick_drives *d, double t, const struct kick_state *s,
                  double Q[2]);
    double (*stored)(const struct kick_drives *d, const struct kick_state *s, double dU[2]);
    double (*pushoff)(const struct kick_drives *d, enum kick_pushoff_timing when);
    double (*next_break)(const struct kick_drives *d, double t);
    void (*segment)(struct kick_drives *d, double t0, double t1);
    int (*strike)(struct kick_drives *d, double t, int stance_leg, const struct kick_state *post);
    enum kick_carry (*carry)(const struct kick_drive_settings *p);
    enum kick_feedback_setting owns; /* the setting feedback may set here (NONE: none) */
    double (*setting)(const struct kick_drive_settings *p); /* its lesson value */
    void (*set)(struct kick_drives *d, double value);       /* takes a new value at a strike */
};

extern const struct kick_drive_type kick_drive_sine_type, kick_drive_pulse_type,
    kick_drive_pushoff_type, kick_drive_hip_type, kick_drive_feedback_type;

/* The drive of each id, and the id of a name ("sine", "pushoff", ...; -1 if none). */
const struct kick_drive_type *kick_drive_type_of(enum kick_drive_id id);

/* The word of feedback setting S, as feedback.setting writes it
 * ("hip.torque"; "none" for KICK_FEEDBACK_NONE): drive_feedback.c's list,
 * the key table's choices in the enum's order (tests/lesson/test_keys.c). */
const char *kick_feedback_setting_word(enum kick_feedback_setting s);

/* The drive that owns feedback setting S (NULL for KICK_FEEDBACK_NONE). */
const struct kick_drive_type *kick_drive_owner_of(enum kick_feedback_setting s);

/* Sets up the drives the settings p switch on, with legs of length l0. */
void kick_drives_init(struct kick_drives *d, const struct kick_drive_settings *p, double l0);

/* Length, rate and acceleration of physical leg `leg` at t. */
void kick_drives_leg(const struct kick_drives *d, double t, int leg, double *l, double *dl,
                     double *ddl);

/* Both legs by role at t (stance_leg is the physical stance leg). */
void kick_drives_lengths(const struct kick_drives *d, double t, int stance_leg,
                         struct kick_leg_lengths *L);

/* The drives' generalised force on (phi1, phi2) at t, N m (zero if none):
 * every force, less the gradient of every stored energy. */
void kick_drives_force(const struct kick_drives *d, double t, const struct kick_state *s,
                       double Q[2]);

/* The energy the drives store in state s, J (0 if none). */
double kick_drives_stored(const struct kick_drives *d, const struct kick_state *s);

/* The impulse along the trailing leg at this strike, N s, for the timing. */
double kick_drives_pushoff(const struct kick_drives *d, enum kick_pushoff_timing when);

/* The first break after t (INFINITY if none). */
double kick_drives_next_break(const struct kick_drives *d, double t);

/* At a break or strike at t: drops what has ended and fixes what runs until
 * the next break. */
void kick_drives_restart(struct kick_drives *d, double t);

/* The hook after a heel strike at t; post may be NULL for strikes before
 * the run's start (kicks still pending at t = 0). Returns 0, or -1 when a
 * drive cannot schedule (more than KICK_MAX_BUMPS pulses overlap). */
int kick_drives_strike(struct kick_drives *d, double t, int stance_leg,
                       const struct kick_state *post);

/* What the run's drives carry across the section (the first that carries). */
enum kick_carry kick_drives_carry(const struct kick_drive_settings *p);

#endif
