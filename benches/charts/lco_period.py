"""The settled limit cycle of the N-mode panel by scipy's DOP853, independent of hopf's code.

The equations are written afresh from docs/conventions.md ("The N-mode Galerkin model of the
panel"): q'' + p2 q' + K q + F(q) = 0 with K_ii = (i pi)^4 - R_T (i pi)^2,
K_ij = p1 2ij (1 - (-1)^(i+j)) / (i^2 - j^2) (i != j), F_i = 3 pi^4 i^2 q_i sum_j j^2 q_j^2.
The run starts from q1 = 1e-3 (the flat state displaced), integrates to --t-end at --rtol, and
locates every maximum of q1 as an event (q1' = 0, falling) to the solver's precision. Over the
last --window maxima it prints the period (mean spacing of the maxima), the spread of their
values (a period-1 cycle has none) and half the range of q1: its largest maximum less its
smallest minimum over the window, both located as events (a sampled range reads low: on 200
samples a period the extrema are missed by up to 1.2e-4 of the amplitude).

    python3 -m venv /tmp/venv && /tmp/venv/bin/pip install scipy
    /tmp/venv/bin/python benches/charts/lco_period.py --modes 4 --p2 0.1 --rt 20 --p1 200
"""

import argparse

import numpy as np
from scipy.integrate import solve_ivp


def panel(modes, p1, p2, r_t):
    """The right-hand side of x' = f(x), x = (q, q')."""
    i = np.arange(1, modes + 1, dtype=float)
    k = np.diag((i * np.pi) ** 4 - r_t * (i * np.pi) ** 2)
    for a in range(modes):
        for b in range(modes):
            if a != b:
                ia, ib = a + 1, b + 1
                k[a, b] = p1 * 2 * ia * ib * (1 - (-1) ** (ia + ib)) / (ia**2 - ib**2)
    w = i**2

    def f(_t, x):
        q, v = x[:modes], x[modes:]
        force = 3 * np.pi**4 * w * q * np.dot(w, q * q)
        return np.concatenate([v, -p2 * v - k @ q - force])

    return f


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--modes", type=int, default=4)
    ap.add_argument("--p1", type=float, required=True)
    ap.add_argument("--p2", type=float, required=True)
    ap.add_argument("--rt", type=float, required=True)
    ap.add_argument("--t-end", type=float, default=600.0)
    ap.add_argument("--rtol", type=float, default=1e-12)
    ap.add_argument("--window", type=int, default=200)
    args = ap.parse_args()
    n = args.modes
    f = panel(n, args.p1, args.p2, args.rt)

    def maximum(_t, x):
        return x[n]

    maximum.direction = -1

    def minimum(_t, x):
        return x[n]

    minimum.direction = 1
    x0 = np.zeros(2 * n)
    x0[0] = 1e-3
    run = solve_ivp(f, (0.0, args.t_end), x0, method="DOP853", rtol=args.rtol,
                    atol=args.rtol * 1e-2, events=[maximum, minimum])
    times = run.t_events[0][-args.window:]
    peaks = run.y_events[0][-args.window:, 0]
    troughs = run.y_events[1][-args.window:, 0]
    print(f"p1 = {args.p1}: period {np.mean(np.diff(times)):.9f} "
          f"(spacings {np.min(np.diff(times)):.9f}..{np.max(np.diff(times)):.9f}), "
          f"maxima spread {np.ptp(peaks):.3e}, half range {(np.max(peaks) - np.min(troughs)) / 2:.9f}, "
          f"maxima {len(run.t_events[0])}, status {run.status}")


if __name__ == "__main__":
    main()
