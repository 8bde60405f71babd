/* biped.c - kinematics and energy of the walker (see biped.h for the frame).
 *
 * With e1 = (sin phi1, cos phi1), n1 = de1/dphi1 = (cos phi1, -sin phi1),
 *      e2 = (sin phi2, -cos phi2), n2 = de2/dphi2 = (cos phi2,  sin phi2):
 *
 *     H  = l1 e1                 dH/dt = dl1 e1 + l1 dphi1 n1
 *     F  = H + l2 e2             dF/dt = dH/dt + dl2 e2 + l2 dphi2 n2
 *
 * T = 1/2 M |dH/dt|^2 + 1/2 m |dF/dt|^2 (the stance foot is at rest), which
 * for constant legs l1 = l2 = l is the paper's Eq. (1) kinetic part:
 * 1/2 M l^2 dphi1^2 + 1/2 m l^2 (dphi1^2 + dphi2^2 + 2 dphi1 dphi2 cos(phi1+phi2)).
 * V = g sum_i m_i (x_i sin gamma + y_i cos gamma), gravity (-sin g, -cos g) g.
 */
#include "model/biped.h"

#include <math.h>

void kick_biped_init(struct kick_biped *b, const struct kick_model *m)
{
    b->hip_mass = m->hip_mass;
    b->foot_mass = m->foot_mass;
    b->gravity = m->gravity;
    b->sin_slope = sin(m->slope);
    b->cos_slope = cos(m->slope);
    b->equations = m->equations;
}

void kick_biped_points(const struct kick_state *s, const struct kick_leg_lengths *L,
                       struct kick_points *o)
{
    const double s1 = sin(s->phi1), c1 = cos(s->phi1);
    const double s2 = sin(s->phi2), c2 = cos(s->phi2);

    o->hip[0] = L->l1 * s1;
    o->hip[1] = L->l1 * c1;
    o->dhip[0] = L->dl1 * s1 + L->l1 * s->dphi1 * c1;
    o->dhip[1] = L->dl1 * c1 - L->l1 * s->dphi1 * s1;
    o->foot[0] = o->hip[0] + L->l2 * s2;
    o->foot[1] = o->hip[1] - L->l2 * c2;
    o->dfoot[0] = o->dhip[0] + L->dl2 * s2 + L->l2 * s->dphi2 * c2;
    o->dfoot[1] = o->dhip[1] - L->dl2 * c2 + L->l2 * s->dphi2 * s2;
}

double kick_swing_foot_height(const struct kick_state *s, const struct kick_leg_lengths *L)
{
    /* l1 cos phi1 - l2 cos phi2, written so that it keeps its precision
     * near mid-stance where both cosines are close to 1 (the root finder
     * needs the sign of a height of a few ulps there):
     * cos a - cos b = -2 sin((a+b)/2) sin((a-b)/2). */
    return (L->l1 - L->l2) * cos(s->phi1)
         - 2.0 * L->l2 * sin(0.5 * (s->phi1 + s->phi2)) * sin(0.5 * (s->phi1 - s->phi2));
}

double kick_swing_foot_rise_rate(const struct kick_state *s, const struct kick_leg_lengths *L)
{
    return L->dl1 * cos(s->phi1) - L->l1 * s->dphi1 * sin(s->phi1)
         - L->dl2 * cos(s->phi2) + L->l2 * s->dphi2 * sin(s->phi2);
}

double kick_hip_behind(const struct kick_state *s, const struct kick_leg_lengths *L)
{
    return L->l1 * sin(s->phi1);
}

double kick_hip_back_rate(const struct kick_state *s, const struct kick_leg_lengths *L)
{
    return L->dl1 * sin(s->phi1) + L->l1 * cos(s->phi1) * s->dphi1;
}

double kick_kinetic_energy(const struct kick_biped *b, const struct kick_state *s,
                           const struct kick_leg_lengths *L)
{
    struct kick_points p;
    kick_biped_points(s, L, &p);
    const double vh2 = p.dhip[0] * p.dhip[0] + p.dhip[1] * p.dhip[1];
    const double vf2 = p.dfoot[0] * p.dfoot[0] + p.dfoot[1] * p.dfoot[1];
    return 0.5 * b->hip_mass * vh2 + 0.5 * b->foot_mass * vf2;
}

double kick_potential_energy(const struct kick_biped *b, const struct kick_state *s,
                             const struct kick_leg_lengths *L, double stance_x)
{
    struct kick_points p;
    kick_biped_points(s, L, &p);
    const double gs = b->gravity * b->sin_slope, gc = b->gravity * b->cos_slope;
    const double M = b->hip_mass, m = b->foot_mass;
    /* stance foot (y = 0), hip, swing foot */
    return m * gs * stance_x
         + M * (gs * (stance_x + p.hip[0]) + gc * p.hip[1])
         + m * (gs * (stance_x + p.foot[0]) + gc * p.foot[1]);
}

double kick_angular_momentum(const struct kick_biped *b, const struct kick_state *s,
                             const struct kick_leg_lengths *L, const double P[2])
{
    struct kick_points p;
    kick_biped_points(s, L, &p);
    const double hx = p.hip[0] - P[0], hy = p.hip[1] - P[1];
    const double fx = p.foot[0] - P[0], fy = p.foot[1] - P[1];
    /* the stance foot is at rest: no contribution */
    return b->hip_mass * (hx * p.dhip[1] - hy * p.dhip[0])
         + b->foot_mass * (fx * p.dfoot[1] - fy * p.dfoot[0]);
}
