#!/usr/bin/python3
"""The paper's biped's Figure 3 step with scipy's solve_ivp (DOP853), for
bench_sim's comparison: the same equations (derived, constant legs, level
floor), the same strike rule (the swing foot reaches the floor falling, ahead
of the stance foot, phi1 <= -0.01; other crossings are scuffs and the
integration goes on), rtol = atol = 1e-9. Prints `scipy STRIKES_PER_S T_STRIKE`.
usage: bench_scipy.py [REPEATS]"""
import math, sys, time
from scipy.integrate import solve_ivp

M, m, l, g = 0.1, 1.0, 1.0, 9.8

def rhs(t, y):
    p1, p2, d1, d2 = y
    C, S = math.cos(p1 + p2), math.sin(p1 + p2)
    M11, M12, M22 = (M + m) * l * l, m * l * l * C, m * l * l
    r1 = (M + m) * g * l * math.sin(p1) + m * l * l * d2 * d2 * S
    r2 = -m * g * l * math.sin(p2) + m * l * l * d1 * d1 * S
    det = M11 * M22 - M12 * M12
    return [d1, d2, (r1 * M22 - M12 * r2) / det, (M11 * r2 - M12 * r1) / det]

def height(t, y):
    return l * math.cos(y[0]) - l * math.cos(y[1])
height.terminal = True
height.direction = -1

def step():
    t, y = 0.0, [0.2, 0.2, -2.165, 0.0]
    t0 = 0.0
    while True:
        sol = solve_ivp(rhs, (t, 3.0), y, method="DOP853", rtol=1e-9, atol=1e-9,
                        events=height, first_step=1e-6 if t == t0 else None)
        if not sol.t_events[0].size:
            return None
        t, y = sol.t_events[0][0], list(sol.y_events[0][0])
        foot_x = l * math.sin(y[0]) + l * math.sin(y[1])
        if foot_x < 0 and y[1] < 0 and y[0] <= -0.01:
            return t
        t += 1e-9  # a scuff: go on past it

n = int(sys.argv[1]) if len(sys.argv) > 1 else 200
t_strike = step()
t0 = time.perf_counter()
for _ in range(n):
    step()
dt = time.perf_counter() - t0
print(f"scipy {n / dt:.1f} {t_strike:.9f}")
