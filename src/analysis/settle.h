/* settle.h - whether a walk settled: did the state just after each heel
 * strike stop changing, or is the walker still drifting (toward a fall,
 * often) when its step budget runs out?
 *
 * The rule (summary.txt's `settled`): let s_k be the post-strike state
 * (phi1, phi2, dphi1, dphi2) of strike k, and c_k = max_i |s_k[i] - s_{k-1}[i]|
 * (rad or rad/s) the change from one strike to the next. Over the last
 * KICK_SETTLE_WINDOW changes (so KICK_SETTLE_WINDOW + 1 strikes are needed):
 *
 *   settled  when max c_k < KICK_SETTLE_TOLERANCE  (every recent step repeats
 *            the one before it to within the tolerance)
 *            and the changes are not growing: c_last <= 2 c_first, or c_last
 *            is below KICK_SETTLE_NOISE (the integrator's noise floor, where
 *            a ratio means nothing).
 *
 * A walker that fell, or has too few strikes, has not settled. A period-two
 * gait (steps alternating) has not settled in this sense either: each step
 * differs from the one before it. The numbers are reported with the verdict,
 * so a reader can judge a case near the tolerance.
 */
#ifndef KICK_SETTLE_H
#define KICK_SETTLE_H

#include <stddef.h>

#include "sim/trajectory.h"

#define KICK_SETTLE_WINDOW 10       /* changes between strikes looked at */
#define KICK_SETTLE_TOLERANCE 1e-4  /* rad or rad/s: the largest change that counts as none */
#define KICK_SETTLE_NOISE 1e-8      /* rad or rad/s: below this a change is noise */

struct kick_settle {
    int settled;       /* 1: the rule above holds */
    size_t changes;    /* changes looked at (< KICK_SETTLE_WINDOW: too few strikes) */
    double max_change; /* max c_k over the window, rad or rad/s (NaN when no change) */
    double first_change, last_change; /* c_k at the window's ends (NaN when none) */
    const char *why;   /* one phrase: "steady", "still changing", "changes growing",
                          "fell", "too few heel strikes" */
};

/* Applies the rule to the run's strikes. */
void kick_settle_assess(const struct kick_trajectory *tr, struct kick_settle *out);

#endif
