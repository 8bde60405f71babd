/* impact.h - the heel-strike map (docs/physics.md, "Heel strike").
 *
 * At the instant the swing foot F reaches the floor ahead of the stance foot
 * S, an impulse acts at F only. The three masses are treated as a free
 * system with four degrees of freedom u = (dx_S, dy_S, dphi1, dphi2), the leg
 * lengths' prescribed rates entering the point velocities, and the
 * impulse-momentum equations D (u+ - u-) = J_F^T Lambda are solved with
 *   - no slip of F:             dF+/dt . x = 0,
 *   - Newton restitution on F:  dF+/dt . y = -eta dF-/dt . y.
 * The legs' angular rates then carry over, the legs swap roles, and the new
 * stance foot is pinned: its rebound velocity is removed from every mass
 * (that kinetic energy counts as impact loss). The trailing foot must then
 * leave the floor; the model has no double-support phase.
 */
#ifndef KICK_IMPACT_H
#define KICK_IMPACT_H

#include "model/biped.h"

/* Push-off impulses at a strike (model/drive_pushoff.c), N s, >= 0.
 *   before: along the trailing (stance) leg just before the strike, the
 *     leading foot still in the air. The stance foot stays pinned and the
 *     swing leg keeps its rate: a 3-DOF impulse on (l1, phi1, phi2) with
 *     generalised impulse (P, 0, 0), D3 dq = (P, 0, 0). The stance leg's
 *     rate jumps from its profile's dl1 to u; the strike follows at once and
 *     its impulse-momentum balance carries the prescribed velocity parts
 *     before (rate u) and after (rate dl1): D u+ + B+ = D u- + B- + J_F^T
 *     Lambda (docs/physics.md, "Push-off"). Work: P (dl1 + u) / 2.
 *   after: just after the strike and the pin, along the trailing leg (the
 *     new swing leg, whose foot is still at the floor): the hip receives P
 *     along the leg from its foot to the hip, the pinned stance leg takes
 *     the part along itself. Work: P times the mean, before and after, of
 *     the rate at which the hip recedes from the trailing foot's contact
 *     point (the trailing leg's extension rate with its foot at rest).
 * In the point-mass limit on level ground both give P = M v tan(alpha) on a
 * periodic gait, with work P^2 / 2M before and M v^2 sin^2(2 alpha) / 2
 * after (ratio 4 cos^4 alpha); the tests hold kick to these. The rest of
 * the event's energy change is the strike's loss. */
struct kick_impact_push {
    double before; /* N s */
    double after;  /* N s */
};

struct kick_impact_result {
    struct kick_state post;  /* after the swap, paper's convention */
    double foot_step[2];     /* m, the new stance foot relative to the old one */
    double trailing_vy;      /* m/s, normal velocity of the new swing foot after pinning */
    double impulse[2];       /* N s, the impulse on the striking foot */
    double v_free[3][2];     /* m/s, velocities of old stance foot, hip, striking
                                foot right after the impulse, before pinning */
    double kinetic_pre, kinetic_post; /* J, before the strike (and any push), after it all */
    double push_work_before, push_work_after; /* J, the pushes' work */
    /* Where the kinetic energy is, per mass: [0] the hip, [1] the striking
     * foot (the new stance foot), [2] the trailing foot (the new swing foot);
     * J. pre: just before the strike (before any push); free: right after
     * the impulse, before the pin; post: after the pin (and any push after). */
    double ke_pre[3], ke_free[3], ke_post[3];
    double trailing_rate;    /* m/s, the stance leg's rate just before the impulse (u) */
};

/* Applies the heel strike to state pre with leg lengths L (by role before
 * the strike; the rates are continuous through the impulse). post is given
 * with roles swapped: its lengths are (L->l2, L->l1). */
void kick_impact_apply(const struct kick_biped *b, double restitution,
                       const struct kick_state *pre, const struct kick_leg_lengths *L,
                       struct kick_impact_result *out);

/* The same with push-off impulses (see struct kick_impact_push); with both
 * zero it is kick_impact_apply. After a push after the strike,
 * trailing_vy is the new swing foot's normal velocity after the push. */
void kick_impact_apply_push(const struct kick_biped *b, double restitution,
                            const struct kick_state *pre, const struct kick_leg_lengths *L,
                            const struct kick_impact_push *push,
                            struct kick_impact_result *out);

#endif
