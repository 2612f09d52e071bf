#!/usr/bin/env python3
"""The lifted model's force column on closed-loop data, offline (docs/control.md,
"The adaptive law, im-smc-adaptive").

Reads a run's timeseries.csv (elevsim run ... --out DIR), whose gap columns are
the engine's, without sensor noise, and fits the regression of
LiftedLoadEstimator in batch: block means of 10 ticks, p = 2 past blocks,
inputs F, M, G_F, G_M (block means) and G_F, G_M (block ends), output the
centre-of-mass accelerometer. It prints the car's mass read off the force
column (1 / D(a, F)) by least squares, then with white noise of SD metres per
tick added to every gap (the typical set's gap sensor: 3e-7 m/sqrt(Hz) at
1 kHz, 6.7e-6 m), by least squares and by instrumental variables (the
regressor d blocks before).
  scripts/dev/lifted-bias.py DIR [SD] [FROM TO]   (defaults 6.7e-6 m, 2-14.5 s)
"""
import sys

import numpy as np


def main():
    if len(sys.argv) < 2:
        print(__doc__, file=sys.stderr)
        sys.exit(2)
    folder = sys.argv[1]
    sd = float(sys.argv[2]) if len(sys.argv) > 2 else 6.7e-6
    t0, t1 = (float(sys.argv[3]), float(sys.argv[4])) if len(sys.argv) > 4 else (2.0, 14.5)
    d = np.genfromtxt(folder + "/timeseries.csv", delimiter=",", names=True)
    t = d["t"]
    h = np.array([2.0, -1.5, 2.0, -1.5])  # Table 2: l1, -l2
    U = np.vstack([d["u%d" % i] for i in range(1, 5)]).T
    G0 = np.vstack([d["gap%d" % i] for i in range(1, 5)]).T
    a = d["a_com_sensor"]
    rng = np.random.default_rng(1)
    block, p = 10, 2
    n = len(t) // block

    def fit(G):
        F, M, GF, GM = U.sum(1), U @ h, G.sum(1), G @ h
        mean = lambda x: x[: n * block].reshape(n, block).mean(1)
        end = lambda x: x[: n * block].reshape(n, block)[:, -1]
        f = np.vstack([mean(F) / 100, mean(M) / 100, mean(GF) / 1e-4, mean(GM) / 1e-4, end(GF) / 1e-4, end(GM) / 1e-4]).T
        y, tb = mean(a) / 1e-2, mean(t)
        rows = [np.concatenate([f[k - j] for j in range(p, 0, -1)] + [[y[k - j]] for j in range(p, 0, -1)] + [f[k]])
                for k in range(p, n)]
        Phi, Y, T = np.array(rows), y[p:], tb[p:]
        sel = (T > t0) & (T < t1)
        column = -6  # D(a, F): the first input of f(k)
        mass = lambda c: 1 / (c[column] * 1e-2 / 100)
        c, *_ = np.linalg.lstsq(Phi[sel], Y[sel], rcond=None)
        out = {"least squares": mass(c)}
        for lag in (1, 2, 3, 4, 6):
            Z = np.roll(Phi, lag, axis=0)
            s = sel.copy()
            s[:lag] = False
            out["instrumental variables, %d blocks before" % lag] = mass(np.linalg.solve(Z[s].T @ Phi[s], Z[s].T @ Y[s]))
        return out

    print("window %.1f-%.1f s; the mass read off the force column (kg)" % (t0, t1))
    for k, v in fit(G0).items():
        print("  gaps as the engine has them, %s: %.0f" % (k, v))
    for k, v in fit(G0 + rng.normal(0, sd, G0.shape)).items():
        print("  gaps with %.2g m of white noise, %s: %.0f" % (sd, k, v))


if __name__ == "__main__":
    main()
