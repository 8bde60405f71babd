/* params.h - the physical settings of a run: what model/ reads.
 *
 * The walker (masses, leg length, gravity, slope, which equations), the
 * heel-strike law, and the drives' settings (leg-length actuation,
 * push-off, hip torques, feedback). The parser fills them (sim/params.h
 * composes them with the run's events, solver, picture and start settings
 * into struct kick_params), but they are the model's: model/ includes
 * nothing of lesson/, so the physics builds and reads without the parser.
 *
 * Units are SI throughout; angles follow the paper (docs/physics.md).
 */
#ifndef KICK_MODEL_PARAMS_H
#define KICK_MODEL_PARAMS_H

enum kick_equations {
    KICK_EQ_DERIVED, /* our own derivation from the Lagrangian (default) */
    KICK_EQ_PAPER    /* the paper's Eqs. (2)-(5) exactly as printed */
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

/* The setting a feedback drive sets after each strike. */
enum kick_feedback_setting {
    KICK_FEEDBACK_NONE,            /* no feedback */
    KICK_FEEDBACK_PUSHOFF_IMPULSE, /* pushoff.impulse */
    KICK_FEEDBACK_AMPLITUDE,       /* actuation.amplitude of the pulses */
    KICK_FEEDBACK_HIP_TORQUE       /* hip.torque */
};

/* The walker and its floor (model/biped.h). */
struct kick_model {
    double hip_mass;   /* M, kg, > 0 */
    double foot_mass;  /* m, kg, > 0 (each foot) */
    double leg_length; /* l0, m, > 0: the unactuated length of both legs */
    double gravity;    /* g, m/s^2, > 0 */
    double slope;      /* gamma, rad, floor tilt, downhill toward -x */
    enum kick_equations equations; /* which equations of motion model/eom.c integrates */
};

/* The heel-strike law (model/impact.h). */
struct kick_impact {
    double restitution; /* eta, 0..1: v_n+ = -eta v_n- at the striking foot */
};

/* The leg-length actuators (drive_sine.c, drive_pulse.c). */
struct kick_actuation {
    enum kick_profile profile; /* which one, or none */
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
    enum kick_pushoff_timing timing; /* before or after the strike */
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
    enum kick_feedback_setting setting; /* the one setting it sets */
    double gain_alpha;             /* setting's unit per rad */
    double gain_dphi1, gain_dphi2; /* setting's unit per rad/s */
    struct kick_feedback_target target; /* the state it steers toward */
    double min, max;               /* the setting is clamped to [min, max] */
};

/* What the drives read of one run's settings (model/drive.h): the sections
 * that configure actuators, as pointers into the settings that hold them
 * (sim/params.h's kick_params_drives gives them for a struct kick_params). */
struct kick_drive_settings {
    const struct kick_actuation *actuation; /* [actuation]: sine or pulse leg lengths */
    const struct kick_pushoff *pushoff;     /* [pushoff] */
    const struct kick_hip *hip;             /* [hip] */
    const struct kick_feedback *feedback;   /* [feedback] */
};

#endif
