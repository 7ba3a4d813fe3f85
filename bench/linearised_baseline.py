#!/usr/bin/python3
"""SciPy baseline of issue 4's benchmark: the linearised equations of the same case as
bench/simulation_bench.cpp BM_CraneLoadingAndBallastOneHour (box barge L=100 B=20 D=10
T=5 KG=6, added mass, damping, three 50 t containers handed over by crane over 30 s at
60/180/300 s, 40 m^3 moved from the port to the starboard wing tank from 600 s at
0.2 m^3/s), 1 h, solve_ivp RK45 at rtol 1e-6. Prints the wall time and real-time factor.

Each degree of freedom is (M + A)(t) x'' + b x' + C(t) x = f(t), with the mass and the
hydrostatic stiffness of the current loading condition (PHYSICS.md section 3, model B).
"""
import math
import time

import numpy as np
from scipy.integrate import solve_ivp

L, B, D, T, KG, RHO, G = 100.0, 20.0, 10.0, 5.0, 6.0, 1025.0, 9.81
MASS = RHO * L * B * T
ITEMS = [(-30.0, 5.0), (0.0, -3.0), (30.0, 2.0)]  # (x, y) of each 50 t item, z = D + 1.3
ITEM_MASS, ITEM_Z = 5e4, D + 1.3
LOAD_TIMES, HAND_OVER = [60.0, 180.0, 300.0], 30.0
WATER_START, WATER_RATE, WATER_VOLUME = 600.0, 0.2, 40.0

ADDED = np.array([0.05 * MASS, MASS, MASS, 0.2 * MASS * 64, MASS * 625, MASS * 676])
INERTIA = np.array([MASS, MASS, MASS, MASS * 64, MASS * 625, MASS * 676]) + ADDED
C44 = RHO * G * L * B * T * (T / 2 + B * B / (12 * T) - KG)
DAMPING = np.array([1e5, 1e6, 2e6, 2 * 0.05 * math.sqrt(C44 * 1.2 * MASS * 64), 1e9, 1e8])


def supported(i, t):
    """share of item i's weight on the hull (crane ramp)"""
    return min(max((t - LOAD_TIMES[i]) / HAND_OVER, 0.0), 1.0)


def coefficients(t):
    on_board = sum(ITEM_MASS for i in range(3) if t >= LOAD_TIMES[i])
    delta = MASS + on_board + RHO * 160.0
    draft = delta / (RHO * L * B)
    kg = (MASS * KG + on_board * ITEM_Z + RHO * 160.0 * 1.0) / delta
    gm_t = draft / 2 + B * B / (12 * draft) - kg
    gm_l = draft / 2 + L * L / (12 * draft) - kg
    inertia = INERTIA.copy()
    inertia[:3] += on_board
    stiffness = np.array([0.0, 0.0, RHO * G * L * B, RHO * G * delta / RHO * gm_t,
                          RHO * G * delta / RHO * gm_l, 0.0])
    return inertia, stiffness


def forcing(t):
    f = np.zeros(6)
    for i, (x, y) in enumerate(ITEMS):
        w = supported(i, t) * ITEM_MASS * G
        f[2] -= w
        f[3] -= w * y
        f[4] += w * x
    moved = min(max((t - WATER_START) * WATER_RATE, 0.0), WATER_VOLUME)
    f[3] -= RHO * G * moved * 14.0
    return f


def rhs(t, y):
    inertia, stiffness = coefficients(t)
    x, v = y[:6], y[6:]
    return np.concatenate([v, (forcing(t) - DAMPING * v - stiffness * x) / inertia])


def main():
    start, start_cpu = time.perf_counter(), time.process_time()
    solution = solve_ivp(rhs, (0.0, 3600.0), np.zeros(12), method="RK45", rtol=1e-6,
                         t_eval=np.arange(0.0, 3600.0 + 1e-9, 1.0))
    wall, cpu = time.perf_counter() - start, time.process_time() - start_cpu
    print(f"scipy solve_ivp RK45 rtol 1e-6, 1 h: wall {wall:.3f} s, cpu {cpu:.3f} s, real-time factor "
          f"{3600.0 / wall:.0f}x, {solution.nfev} evaluations, final roll "
          f"{math.degrees(solution.y[3, -1]):.4f} deg")


if __name__ == "__main__":
    main()
