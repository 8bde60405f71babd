/* eom.c - equations of motion of the walker in mass-matrix form.
 *
 *     [ M11 M12 ] [ ddphi1 ]   [ r1 ]
 *     [ M12 M22 ] [ ddphi2 ] = [ r2 ]
 *
 * DERIVED (equations = derived, the default). Lagrange's equations for
 * L = T - V with the positions of biped.c and prescribed leg lengths l1(t),
 * l2(t). For a holonomic system with time-dependent constraints they are
 * Newton's second law for each mass projected on dr_i/dphi_j:
 *     phi1:  l1 n1 . (M H'' + m F'') = l1 n1 . (M + m) g_vec
 *     phi2:  l2 n2 . (m F'')         = l2 n2 . m g_vec
 * with (C = cos(phi1+phi2), S = sin(phi1+phi2); n1.e2 = n2.e1 = S,
 * n1.n2 = C, n1.e1 = n2.e2 = 0)
 *     H'' = ddl1 e1 + 2 dl1 dphi1 n1 + l1 ddphi1 n1 - l1 dphi1^2 e1
 *     F'' = H'' + ddl2 e2 + 2 dl2 dphi2 n2 + l2 ddphi2 n2 - l2 dphi2^2 e2
 *     n1 . g_vec = g sin(phi1 - gamma),  n2 . g_vec = -g sin(phi2 + gamma).
 * Term by term:
 *     M11 = (M + m) l1^2        M12 = m l1 l2 C        M22 = m l2^2
 *     r1 = (M + m) g l1 sin(phi1 - gamma)        gravity on hip and swing foot
 *          + m l1 l2 dphi2^2 S                   centripetal pull of the swing foot
 *          - 2 (M + m) l1 dl1 dphi1              Coriolis: a lengthening stance leg slows its rotation
 *          - 2 m l1 dl2 dphi2 C                  Coriolis of the lengthening swing leg
 *          - m l1 ddl2 S                         the swing leg's own extension acceleration
 *     r2 = - m g l2 sin(phi2 + gamma)            the swing leg hangs from the hip like a pendulum
 *          + m l1 l2 dphi1^2 S                   centripetal acceleration of the hip
 *          - 2 m l2 dl2 dphi2                    Coriolis of the lengthening swing leg
 *          - 2 m l2 dl1 dphi1 C                  Coriolis of the lengthening stance leg
 *          - m l2 ddl1 S                         the stance leg's extension accelerates the hip
 * With l1 = l2 = l constant and gamma = 0 this is the paper's Eq. (2) and,
 * up to the sign of its gravity term, Eq. (3) (docs/physics.md, section 3).
 *
 * PAPER (equations = paper). The printed Eqs. (2)-(5) exactly as printed,
 * with one length l = l1 = l2 (the lesson validator ensures it) on a level
 * floor. Eq. (4)'s `2 M l l_1'` is read as 2 M l dl dphi1 (the printed
 * subscript belongs to the dphi1 the typesetting lost); its `i` is dl.
 */
#include "model/biped.h"

#include <math.h>
#include <stddef.h>

static void accel_derived(const struct kick_biped *b, const struct kick_state *s,
                          const struct kick_leg_lengths *L, double *M11, double *M12,
                          double *M22, double *r1, double *r2)
{
    const double M = b->hip_mass, m = b->foot_mass, g = b->gravity;
    const double l1 = L->l1, l2 = L->l2;
    const double C = cos(s->phi1 + s->phi2), S = sin(s->phi1 + s->phi2);
    /* sin(phi1 - gamma) and sin(phi2 + gamma) */
    const double sg1 = sin(s->phi1) * b->cos_slope - cos(s->phi1) * b->sin_slope;
    const double sg2 = sin(s->phi2) * b->cos_slope + cos(s->phi2) * b->sin_slope;

    *M11 = (M + m) * l1 * l1;
    *M12 = m * l1 * l2 * C;
    *M22 = m * l2 * l2;
    *r1 = (M + m) * g * l1 * sg1
        + m * l1 * l2 * s->dphi2 * s->dphi2 * S
        - 2.0 * (M + m) * l1 * L->dl1 * s->dphi1
        - 2.0 * m * l1 * L->dl2 * s->dphi2 * C
        - m * l1 * L->ddl2 * S;
    *r2 = -m * g * l2 * sg2
        + m * l1 * l2 * s->dphi1 * s->dphi1 * S
        - 2.0 * m * l2 * L->dl2 * s->dphi2
        - 2.0 * m * l2 * L->dl1 * s->dphi1 * C
        - m * l2 * L->ddl1 * S;
}

static void accel_paper(const struct kick_biped *b, const struct kick_state *s,
                        const struct kick_leg_lengths *L, double *M11, double *M12,
                        double *M22, double *r1, double *r2)
{
    const double M = b->hip_mass, m = b->foot_mass, g = b->gravity;
    const double l = L->l1, dl = L->dl1;
    const double p1 = s->phi1, p2 = s->phi2, d1 = s->dphi1, d2 = s->dphi2;
    const double C = cos(p1 + p2), S = sin(p1 + p2);

    /* Eq. (4): (M+m) l^2 ddphi1 = -m l^2 (ddphi2 C - d2 (d1 + d2) S)
     *            - m l^2 d1 d2 S + g l (M+m) sin phi1
     *            + 2 M l dl d1 + 2 m l dl (d1 + d2 C)            */
    *M11 = (M + m) * l * l;
    *M12 = m * l * l * C;
    *r1 = m * l * l * d2 * (d1 + d2) * S
        - m * l * l * d1 * d2 * S
        + g * l * (M + m) * sin(p1)
        + 2.0 * M * l * dl * d1
        + 2.0 * m * l * dl * (d1 + d2 * C);
    /* Eq. (5): m l^2 ddphi2 = -m l^2 (ddphi1 C - d1 (d1 + d2) S)
     *            - m l^2 d1 d2 S + m g l sin phi2
     *            + 2 m l dl (d2 + d1 C)                          */
    *M22 = m * l * l;
    *r2 = m * l * l * d1 * (d1 + d2) * S
        - m * l * l * d1 * d2 * S
        + m * g * l * sin(p2)
        + 2.0 * m * l * dl * (d2 + d1 * C);
}

void kick_biped_accel(const struct kick_biped *b, const struct kick_state *s,
                      const struct kick_leg_lengths *L, double acc[2])
{
    kick_biped_accel_forced(b, s, L, NULL, acc);
}

void kick_biped_accel_forced(const struct kick_biped *b, const struct kick_state *s,
                             const struct kick_leg_lengths *L, const double Q[2], double acc[2])
{
    double M11, M12, M22, r1, r2;
    if (b->equations == KICK_EQ_PAPER)
        accel_paper(b, s, L, &M11, &M12, &M22, &r1, &r2);
    else
        accel_derived(b, s, L, &M11, &M12, &M22, &r1, &r2);
    if (Q) {
        /* a generalised force enters Lagrange's equations on the right */
        r1 += Q[0];
        r2 += Q[1];
    }
    /* det = m l1^2 l2^2 (M + m S^2) > 0 for positive masses and lengths */
    const double det = M11 * M22 - M12 * M12;
    acc[0] = (r1 * M22 - M12 * r2) / det;
    acc[1] = (M11 * r2 - M12 * r1) / det;
}

void kick_leg_forces(const struct kick_biped *b, const struct kick_state *s,
                     const struct kick_leg_lengths *L, const double acc[2], double f[2])
{
    const double M = b->hip_mass, m = b->foot_mass;
    const double s1 = sin(s->phi1), c1 = cos(s->phi1);
    const double s2 = sin(s->phi2), c2 = cos(s->phi2);
    const double e1[2] = {s1, c1}, n1[2] = {c1, -s1};
    const double e2[2] = {s2, -c2}, n2[2] = {c2, s2};
    const double gv[2] = {-b->gravity * b->sin_slope, -b->gravity * b->cos_slope};
    double aH[2], aF[2];

    for (int k = 0; k < 2; k++) {
        aH[k] = L->ddl1 * e1[k] + 2.0 * L->dl1 * s->dphi1 * n1[k]
              + L->l1 * acc[0] * n1[k] - L->l1 * s->dphi1 * s->dphi1 * e1[k];
        aF[k] = aH[k] + L->ddl2 * e2[k] + 2.0 * L->dl2 * s->dphi2 * n2[k]
              + L->l2 * acc[1] * n2[k] - L->l2 * s->dphi2 * s->dphi2 * e2[k];
    }
    /* A massless leg hinged at both ends carries only an axial force.
     * Swing foot: m aF = m g + f2 e2 (f2 > 0 pushes the foot away from the hip).
     * Hip:        M aH = M g + f1 e1 - f2 e2 (f1 > 0 pushes the hip up the stance leg). */
    double f2 = 0.0, f1 = 0.0;
    for (int k = 0; k < 2; k++)
        f2 += m * (aF[k] - gv[k]) * e2[k];
    for (int k = 0; k < 2; k++)
        f1 += (M * (aH[k] - gv[k]) + f2 * e2[k]) * e1[k];
    f[0] = f1;
    f[1] = f2;
}

double kick_actuator_power(const struct kick_biped *b, const struct kick_state *s,
                           const struct kick_leg_lengths *L, const double acc[2])
{
    double f[2];
    kick_leg_forces(b, s, L, acc, f);
    return f[0] * L->dl1 + f[1] * L->dl2;
}
