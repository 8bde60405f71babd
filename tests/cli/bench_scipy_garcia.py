#!/usr/bin/python3
"""Garcia et al.'s simplest walking model (1998), N heel strikes down a
slope of 0.009 with scipy's solve_ivp (DOP853, rtol = atol = 1e-10, lesson
6's tolerances), for bench_run's whole-run comparison. The equations are
Garcia's limit m/M -> 0 of the walker kick simulates with m/M = 1e-7
(theta: the stance leg from the slope's normal, phi: the angle between the
legs); the strike is theirs: phi = 2 theta with theta < 0, then theta+ =
-theta-, phi+ = -2 theta-, theta'+ = cos(2 theta-) theta'-, phi'+ =
(1 - cos 2 theta-) theta'+. The same gait as kick's lesson 6 (alpha 0.20031,
theta'+ = -0.19983). Nothing is written: the clock counts integration and
strikes only. Prints `scipy STRIKES_PER_S THETA_PLUS THETADOT_PLUS`.
usage: bench_scipy_garcia.py [STRIKES]"""
import math, sys, time
from scipy.integrate import solve_ivp

GAMMA = 0.009

def rhs(t, y):
    th, ph, dth, dph = y
    s = math.sin(th - GAMMA)
    return [dth, dph, s, s + (dth * dth - math.cos(th - GAMMA)) * math.sin(ph)]

def strike(t, y):
    return y[1] - 2.0 * y[0]
strike.terminal = True
strike.direction = 1  # phi - 2 theta rises through zero at the strike (theta < 0)

def past_mid(t, y):
    return y[0] + 0.05
past_mid.terminal = True
past_mid.direction = -1

def walk(n):
    y = [0.2, 0.4, -0.2, -0.2 * (1 - math.cos(0.4))]
    t = 0.0
    for k in range(n):
        # the swing foot passes the floor at mid-stance (theta ~ 0): start the
        # event search only once theta is clearly negative
        sol = solve_ivp(rhs, (t, t + 10.0), y, method="DOP853", rtol=1e-10, atol=1e-10,
                        events=past_mid)
        if not sol.status == 1:
            return None
        t, y = sol.t_events[0][0], list(sol.y_events[0][0])
        sol = solve_ivp(rhs, (t, t + 10.0), y, method="DOP853", rtol=1e-10, atol=1e-10,
                        events=strike)
        if not sol.t_events[0].size:
            return None
        t, y = sol.t_events[0][0], list(sol.y_events[0][0])
        th, dth = y[0], y[2]
        c = math.cos(2.0 * th)
        y = [-th, -2.0 * th, c * dth, c * (1.0 - c) * dth]
    return y

n = int(sys.argv[1]) if len(sys.argv) > 1 else 2000
t0 = time.perf_counter()
y = walk(n)
dt = time.perf_counter() - t0
if y is None:
    print("scipy 0 nan nan")
else:
    print(f"scipy {n / dt:.1f} {y[0]:.6f} {y[2]:.6f}")
