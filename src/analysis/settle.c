/* settle.c - has the post-strike state stopped changing; see settle.h. */
#include "analysis/settle.h"

#include <math.h>

/* c_k: the largest change of the post-strike state from strike k-1 to k. */
static double change(const struct kick_strike *a, const struct kick_strike *b)
{
    double c = fabs(b->post.phi1 - a->post.phi1);
    c = fmax(c, fabs(b->post.phi2 - a->post.phi2));
    c = fmax(c, fabs(b->post.dphi1 - a->post.dphi1));
    return fmax(c, fabs(b->post.dphi2 - a->post.dphi2));
}

void kick_settle_assess(const struct kick_trajectory *tr, struct kick_settle *out)
{
    *out = (struct kick_settle){
        .settled = 0, .changes = 0, .max_change = NAN, .first_change = NAN,
        .last_change = NAN, .why = "too few heel strikes",
    };
    const size_t n = tr->n_strikes;
    const size_t w = n > KICK_SETTLE_WINDOW ? KICK_SETTLE_WINDOW : (n ? n - 1 : 0);
    for (size_t k = n - w; k < n; k++) {
        const double c = change(&tr->strikes[k - 1], &tr->strikes[k]);
        if (k == n - w)
            out->first_change = c;
        out->last_change = c;
        out->max_change = k == n - w ? c : fmax(out->max_change, c);
    }
    out->changes = w;
    if (tr->outcome != KICK_OUTCOME_WALKING) {
        out->why = "fell";
        return;
    }
    if (w < KICK_SETTLE_WINDOW)
        return;
    if (!(out->max_change < KICK_SETTLE_TOLERANCE)) {
        out->why = "still changing";
        return;
    }
    if (out->last_change > KICK_SETTLE_NOISE && out->last_change > 2.0 * out->first_change) {
        out->why = "changes growing";
        return;
    }
    out->settled = 1;
    out->why = "steady";
}
