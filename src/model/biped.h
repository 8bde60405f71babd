/* biped.h - the paper's walker: three point masses on two massless legs.
 *
 * Coordinates (docs/physics.md, the paper's own): the stance foot S is pinned at
 * the origin of the floor frame (x along the floor, y up from it); the hip
 * and the swing foot are
 *
 *     H = S + l1 e1,   e1 = ( sin phi1,  cos phi1)
 *     F = H + l2 e2,   e2 = ( sin phi2, -cos phi2)
 *
 * and the walker advances toward -x (phi1 decreases during a step). Gravity
 * in the floor frame is g (-sin gamma, -cos gamma) for a floor sloping down
 * by gamma toward -x. The leg lengths l1 (stance) and l2 (swing) may be
 * prescribed functions of time (actuators); their rates enter the velocities.
 */
#ifndef KICK_BIPED_H
#define KICK_BIPED_H

#include "model/params.h"

/* The constants of the equations of motion. */
struct kick_biped {
    double hip_mass;   /* M, kg */
    double foot_mass;  /* m, kg, each foot */
    double gravity;    /* g, m/s^2 */
    double sin_slope, cos_slope; /* of gamma */
    enum kick_equations equations;
};

/* The angles and their rates, paper's convention. */
struct kick_state {
    double phi1, phi2;   /* rad: stance, swing */
    double dphi1, dphi2; /* rad/s */
};

/* Leg lengths by role at one instant, with exact rates (from the drives, model/drive.h). */
struct kick_leg_lengths {
    double l1, dl1, ddl1; /* stance leg: m, m/s, m/s^2 */
    double l2, dl2, ddl2; /* swing leg */
};

/* Positions and velocities relative to the stance foot, floor frame. */
struct kick_points {
    double hip[2], dhip[2];   /* m, m/s */
    double foot[2], dfoot[2]; /* swing foot */
};

void kick_biped_init(struct kick_biped *b, const struct kick_model *m);

void kick_biped_points(const struct kick_state *s, const struct kick_leg_lengths *L,
                       struct kick_points *out);

/* Swing foot height above the floor, l1 cos phi1 - l2 cos phi2 (m). */
double kick_swing_foot_height(const struct kick_state *s, const struct kick_leg_lengths *L);

/* Its rate, m/s: d/dt (l1 cos phi1 - l2 cos phi2), the swing foot's
 * vertical velocity (zero at the lowest and highest points of its path). */
double kick_swing_foot_rise_rate(const struct kick_state *s, const struct kick_leg_lengths *L);

/* How far the hip is behind the stance foot along the floor, m: l1 sin phi1,
 * against the walking direction (the walker advances as phi1 decreases), so
 * it does not depend on which way x points in an output. */
double kick_hip_behind(const struct kick_state *s, const struct kick_leg_lengths *L);

/* Its rate, m/s: dl1 sin phi1 + l1 cos phi1 dphi1, the hip's velocity
 * against the walking direction (> 0: it moves back; rock_back_distance in
 * sim/trajectory.h). */
double kick_hip_back_rate(const struct kick_state *s, const struct kick_leg_lengths *L);

/* Kinetic energy (J) with the stance foot at rest. */
double kick_kinetic_energy(const struct kick_biped *b, const struct kick_state *s,
                           const struct kick_leg_lengths *L);

/* Potential energy (J) with the stance foot at x = stance_x on the floor;
 * zero for every mass at the floor frame's origin. */
double kick_potential_energy(const struct kick_biped *b, const struct kick_state *s,
                             const struct kick_leg_lengths *L, double stance_x);

/* Angular accelerations (rad/s^2) from the equations of motion chosen in b
 * (derived from the Lagrangian, or the paper's as printed). */
void kick_biped_accel(const struct kick_biped *b, const struct kick_state *s,
                      const struct kick_leg_lengths *L, double acc[2]);

/* The same with a generalised force Q (N m) on (phi1, phi2) from the drives
 * (model/drive.h); Q = NULL is no force. */
void kick_biped_accel_forced(const struct kick_biped *b, const struct kick_state *s,
                             const struct kick_leg_lengths *L, const double Q[2], double acc[2]);

/* Power (W) the two leg actuators deliver, f1 dl1 + f2 dl2, with the axial
 * leg forces found from Newton's second law for each mass given the
 * accelerations acc (not from the energy): the independent check of the
 * energy balance. */
double kick_actuator_power(const struct kick_biped *b, const struct kick_state *s,
                           const struct kick_leg_lengths *L, const double acc[2]);

/* The axial forces in the stance and swing legs, N (> 0 pushes the masses
 * apart), that kick_actuator_power multiplies by the legs' rates: one leg
 * drive's power is f . (its dl1, its dl2). */
void kick_leg_forces(const struct kick_biped *b, const struct kick_state *s,
                     const struct kick_leg_lengths *L, const double acc[2], double f[2]);

/* Angular momentum (kg m^2/s) of the three masses about the point P of the
 * floor frame (stance foot at the origin, at rest). */
double kick_angular_momentum(const struct kick_biped *b, const struct kick_state *s,
                             const struct kick_leg_lengths *L, const double P[2]);

#endif
