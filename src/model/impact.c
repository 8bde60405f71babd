/* impact.c - the heel-strike map; the law is stated in impact.h. */
#include "model/impact.h"

#include <math.h>

/* Solves A x = b in place for a small dense n x n system (n <= 4) with
 * partial pivoting; the impact's mass matrix is symmetric positive definite,
 * so the pivots never vanish for positive masses. */
static void solve_small(int n, double A[4][4], double *b)
{
    for (int k = 0; k < n; k++) {
        int p = k;
        for (int i = k + 1; i < n; i++)
            if (fabs(A[i][k]) > fabs(A[p][k]))
                p = i;
        if (p != k) {
            for (int j = 0; j < n; j++) {
                double t = A[k][j];
                A[k][j] = A[p][j];
                A[p][j] = t;
            }
            double t = b[k];
            b[k] = b[p];
            b[p] = t;
        }
        for (int i = k + 1; i < n; i++) {
            double f = A[i][k] / A[k][k];
            for (int j = k; j < n; j++)
                A[i][j] -= f * A[k][j];
            b[i] -= f * b[k];
        }
    }
    for (int k = n - 1; k >= 0; k--) {
        for (int j = k + 1; j < n; j++)
            b[k] -= A[k][j] * b[j];
        b[k] /= A[k][k];
    }
}

/* The strike proper. dl1_pre is the stance leg's rate just before the
 * impulse: L->dl1 but after a push-off before the strike, when it is the
 * push's u and returns to L->dl1 through the strike. */
static void strike(const struct kick_biped *b, double restitution,
                   const struct kick_state *pre, const struct kick_leg_lengths *L,
                   double dl1_pre, struct kick_impact_result *out)
{
    const double M = b->hip_mass, m = b->foot_mass;
    const double s1 = sin(pre->phi1), c1 = cos(pre->phi1);
    const double s2 = sin(pre->phi2), c2 = cos(pre->phi2);
    const double n1[2] = {c1, -s1}, n2[2] = {c2, s2};

    /* Jacobians d(point velocity)/du, u = (dxS, dyS, dphi1, dphi2) */
    double JS[2][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}};
    double JH[2][4] = {{1, 0, L->l1 * n1[0], 0}, {0, 1, L->l1 * n1[1], 0}};
    double JF[2][4] = {{1, 0, L->l1 * n1[0], L->l2 * n2[0]},
                       {0, 1, L->l1 * n1[1], L->l2 * n2[1]}};

    /* generalized mass matrix D = sum_i m_i J_i^T J_i */
    double D[4][4];
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) {
            double d = 0;
            for (int k = 0; k < 2; k++)
                d += m * JS[k][i] * JS[k][j] + M * JH[k][i] * JH[k][j]
                   + m * JF[k][i] * JF[k][j];
            D[i][j] = d;
        }

    /* X = D^-1 J_F^T, one column per impulse component */
    double X[2][4];
    for (int c = 0; c < 2; c++) {
        double A[4][4], rhs[4];
        for (int i = 0; i < 4; i++) {
            for (int j = 0; j < 4; j++)
                A[i][j] = D[i][j];
            rhs[i] = JF[c][i];
        }
        solve_small(4, A, rhs);
        for (int i = 0; i < 4; i++)
            X[c][i] = rhs[i];
    }

    /* velocity of F before: J_F u- + w_F, w_F = dl1 e1 + dl2 e2 */
    const double u_pre[4] = {0, 0, pre->dphi1, pre->dphi2};
    const double wF[2] = {L->dl1 * s1 + L->dl2 * s2, L->dl1 * c1 - L->dl2 * c2};
    const int pushed = dl1_pre != L->dl1;
    const double wFpre[2] = {dl1_pre * s1 + L->dl2 * s2, dl1_pre * c1 - L->dl2 * c2};
    double vF[2];
    for (int k = 0; k < 2; k++) {
        vF[k] = pushed ? wFpre[k] : wF[k];
        for (int i = 0; i < 4; i++)
            vF[k] += JF[k][i] * u_pre[i];
    }
    const double target[2] = {0.0, -restitution * vF[1]};

    /* (J_F D^-1 J_F^T) Lambda = target - vF */
    double A2[4][4] = {{0}}, lam[4] = {target[0] - vF[0], target[1] - vF[1], 0, 0};
    /* After a push the stance leg's prescribed rate changes through the
     * strike (u before, L->dl1 after), and so does the momentum its rate
     * carries, B = sum_k m_k J_k^T w_k: D u+ + B+ = D u- + B- + J_F^T Lambda
     * (docs/physics.md). With y = D^-1 (B+ - B-),
     *   u+ = u- - y + X Lambda,  J_F X Lambda = target - (J_F u- + w_F+) + J_F y. */
    double y[4] = {0, 0, 0, 0};
    if (pushed) {
        const double dd = L->dl1 - dl1_pre;
        double A[4][4];
        for (int i = 0; i < 4; i++) {
            y[i] = dd * (M * (JH[0][i] * s1 + JH[1][i] * c1) + m * (JF[0][i] * s1 + JF[1][i] * c1));
            for (int j = 0; j < 4; j++)
                A[i][j] = D[i][j];
        }
        solve_small(4, A, y);
        for (int k = 0; k < 2; k++) {
            double r = target[k] - wF[k];
            for (int i = 0; i < 4; i++)
                r += JF[k][i] * (y[i] - u_pre[i]);
            lam[k] = r;
        }
    }
    for (int r = 0; r < 2; r++)
        for (int c = 0; c < 2; c++) {
            double a = 0;
            for (int i = 0; i < 4; i++)
                a += JF[r][i] * X[c][i];
            A2[r][c] = a;
        }
    solve_small(2, A2, lam);

    double u[4];
    for (int i = 0; i < 4; i++)
        u[i] = pushed ? u_pre[i] - y[i] + X[0][i] * lam[0] + X[1][i] * lam[1]
                      : u_pre[i] + X[0][i] * lam[0] + X[1][i] * lam[1];

    /* after the impulse: F moves with target (its rebound), S with (u0, u1).
     * Pinning the new stance foot removes F's velocity from every mass. */
    out->trailing_vy = u[1] - target[1];
    out->impulse[0] = lam[0];
    out->impulse[1] = lam[1];
    const double *J[3][2] = {{JS[0], JS[1]}, {JH[0], JH[1]}, {JF[0], JF[1]}};
    const double w[3][2] = {{0, 0}, {L->dl1 * s1, L->dl1 * c1}, {wF[0], wF[1]}};
    for (int b3 = 0; b3 < 3; b3++)
        for (int k = 0; k < 2; k++) {
            double v = w[b3][k];
            for (int i = 0; i < 4; i++)
                v += J[b3][k][i] * u[i];
            out->v_free[b3][k] = v;
        }
    out->foot_step[0] = L->l1 * s1 + L->l2 * s2;
    out->foot_step[1] = L->l1 * c1 - L->l2 * c2;

    /* swap: the old swing leg is the new stance leg (phi1' = -phi2) and the
     * old stance leg hangs from the hip as the new swing leg (phi2' = -phi1) */
    out->post.phi1 = -pre->phi2;
    out->post.phi2 = -pre->phi1;
    out->post.dphi1 = -u[3];
    out->post.dphi2 = -u[2];

    const struct kick_leg_lengths swapped = {L->l2, L->dl2, L->ddl2, L->l1, L->dl1, L->ddl1};
    out->kinetic_pre = kick_kinetic_energy(b, pre, L);
    out->kinetic_post = kick_kinetic_energy(b, &out->post, &swapped);
}

static double ke(double mass, const double v[2])
{
    return 0.5 * mass * (v[0] * v[0] + v[1] * v[1]);
}

/* Fills ke_pre, ke_free and ke_post of out (see impact.h). */
static void energy_per_mass(const struct kick_biped *b, const struct kick_state *pre,
                            const struct kick_leg_lengths *L, struct kick_impact_result *out)
{
    const double M = b->hip_mass, m = b->foot_mass;
    const struct kick_leg_lengths swapped = {L->l2, L->dl2, L->ddl2, L->l1, L->dl1, L->ddl1};
    struct kick_points a, z;
    kick_biped_points(pre, L, &a);
    kick_biped_points(&out->post, &swapped, &z);
    out->ke_pre[0] = ke(M, a.dhip);
    out->ke_pre[1] = ke(m, a.dfoot);
    out->ke_pre[2] = 0.0; /* the stance foot is pinned */
    out->ke_free[0] = ke(M, out->v_free[1]);
    out->ke_free[1] = ke(m, out->v_free[2]);
    out->ke_free[2] = ke(m, out->v_free[0]);
    out->ke_post[0] = ke(M, z.dhip);
    out->ke_post[1] = 0.0; /* pinned */
    out->ke_post[2] = ke(m, z.dfoot);
}

void kick_impact_apply(const struct kick_biped *b, double restitution,
                       const struct kick_state *pre, const struct kick_leg_lengths *L,
                       struct kick_impact_result *out)
{
    strike(b, restitution, pre, L, L->dl1, out);
    out->push_work_before = out->push_work_after = 0.0;
    out->trailing_rate = L->dl1;
    energy_per_mass(b, pre, L, out);
}

/* Solves the 3 x 3 system D3 x = (P, 0, 0) of the push before the strike. */
static void push_before(const struct kick_biped *b, const struct kick_state *s,
                        const struct kick_leg_lengths *L, double P, double x[3])
{
    const double M = b->hip_mass, m = b->foot_mass;
    const double s1 = sin(s->phi1), c1 = cos(s->phi1);
    const double s2 = sin(s->phi2), c2 = cos(s->phi2);
    /* q = (l1, phi1, phi2): columns of dH/dq and dF/dq */
    const double JH[2][3] = {{s1, L->l1 * c1, 0}, {c1, -L->l1 * s1, 0}};
    const double JF[2][3] = {{s1, L->l1 * c1, L->l2 * c2}, {c1, -L->l1 * s1, L->l2 * s2}};
    double A[4][4] = {{0}};
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            for (int k = 0; k < 2; k++)
                A[i][j] += M * JH[k][i] * JH[k][j] + m * JF[k][i] * JF[k][j];
    x[0] = P;
    x[1] = 0.0;
    x[2] = 0.0;
    double r[4] = {x[0], x[1], x[2], 0};
    solve_small(3, A, r);
    x[0] = r[0];
    x[1] = r[1];
    x[2] = r[2];
}

void kick_impact_apply_push(const struct kick_biped *b, double restitution,
                            const struct kick_state *pre, const struct kick_leg_lengths *L,
                            const struct kick_impact_push *push,
                            struct kick_impact_result *out)
{
    struct kick_state s = *pre;
    double u = L->dl1, w_before = 0.0;
    if (push->before > 0.0) {
        double x[3];
        push_before(b, pre, L, push->before, x);
        u = L->dl1 + x[0];
        s.dphi1 += x[1];
        s.dphi2 += x[2];
        w_before = push->before * 0.5 * (L->dl1 + u);
    }
    strike(b, restitution, &s, L, u, out);
    out->kinetic_pre = kick_kinetic_energy(b, pre, L);
    out->trailing_rate = u;
    out->push_work_before = w_before;
    out->push_work_after = 0.0;
    if (!(push->after > 0.0)) {
        energy_per_mass(b, pre, L, out);
        return;
    }

    /* After the strike: the new stance foot is pinned and the lengths keep
     * their rates. The push reaches the hip along the trailing leg (the new
     * swing leg), e_t = -e2 from the trailing foot to the hip; on (phi1,
     * phi2) it is Q = (l1 n1 . e_t P, 0) = (-P l1 S, 0), S = sin(phi1 + phi2),
     * and the stance leg takes its part along itself. dq = D2^-1 Q with
     * eom.c's mass matrix. Its work is P times the mean rate at which the
     * hip recedes from the trailing foot's contact point,
     * v_H . e_t = dl1 C - l1 dphi1 S, before and after. */
    const double M = b->hip_mass, m = b->foot_mass, P = push->after;
    struct kick_state *q = &out->post;
    const double l1 = L->l2, l2 = L->l1, dl1 = L->dl2; /* by role after the swap */
    const double C = cos(q->phi1 + q->phi2), S = sin(q->phi1 + q->phi2);
    const double M11 = (M + m) * l1 * l1, M12 = m * l1 * l2 * C, M22 = m * l2 * l2;
    const double det = M11 * M22 - M12 * M12;
    const double Q1 = -P * l1 * S;
    const double rate_pre = dl1 * C - l1 * q->dphi1 * S;
    q->dphi1 += Q1 * M22 / det;
    q->dphi2 += -M12 * Q1 / det;
    const double rate_post = dl1 * C - l1 * q->dphi1 * S;
    out->push_work_after = P * 0.5 * (rate_pre + rate_post);
    const struct kick_leg_lengths swapped = {L->l2, L->dl2, L->ddl2, L->l1, L->dl1, L->ddl1};
    struct kick_points pt;
    kick_biped_points(q, &swapped, &pt);
    out->trailing_vy = pt.dfoot[1];
    out->kinetic_post = kick_kinetic_energy(b, q, &swapped);
    energy_per_mass(b, pre, L, out);
}
