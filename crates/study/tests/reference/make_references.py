#!/usr/bin/env python3
"""Regenerate the reference data used by crates/study/tests/sampling.rs.

Needs numpy, scipy and SALib (see README.md next to this file).  Every output is
deterministic: fixed seeds, no time or machine dependence.  Run from anywhere:

    python3 make_references.py

Outputs (next to this script):
  sobol_unscrambled_d64_n256.json  scipy's unscrambled Sobol' points (Joe & Kuo
                                   new-joe-kuo-6.21201), as exact integers
  joe_kuo_table.txt                the first 1024 dimensions of new-joe-kuo-6.21201,
                                   re-derived from the table scipy ships (the
                                   same text is embedded in src/sampling.rs)
  salib_sobol_ishigami.json        SALib Saltelli/Sobol' sample, outputs and indices
                                   (ungrouped and grouped) for the Ishigami function
  salib_morris_ishigami.json       SALib Morris sample, outputs and effects for
                                   the Ishigami function
  run_seed.json                    splitmix64-based run seeds for a few inputs
  distributions.json               scipy's normal quantile (ndtri) and mpmath's
                                   truncated-normal quantiles and moments (with scipy's
                                   truncnorm values alongside, for comparison)
"""
import json
import os
import sys

from mpmath import mp
import numpy as np
from mpmath import mpf
import scipy
import SALib
from importlib.metadata import version
from scipy.stats import qmc
from SALib.sample import sobol as salib_sobol_sample
from SALib.sample import morris as salib_morris_sample
from SALib.analyze import sobol as salib_sobol_analyze
from SALib.analyze import morris as salib_morris_analyze

HERE = os.path.dirname(os.path.abspath(__file__))
VERSIONS = {
    "python": sys.version.split()[0],
    "numpy": np.__version__,
    "scipy": scipy.__version__,
    "SALib": version("SALib"),
    "mpmath": version("mpmath"),
}
A_ISH, B_ISH = 7.0, 0.1


def write(name, obj):
    path = os.path.join(HERE, name)
    with open(path, "w") as f:
        json.dump(obj, f, separators=(",", ":"))
        f.write("\n")
    print("wrote", path)


def ishigami(x):
    return np.sin(x[:, 0]) + A_ISH * np.sin(x[:, 1]) ** 2 + B_ISH * x[:, 2] ** 4 * np.sin(x[:, 0])


def sobol_reference():
    d, n = 64, 256
    # scipy's default is bits=30; for n < 2^30 the 32-bit points are exactly these
    # values (the direction numbers only gain two trailing zero bits), so store
    # round(x * 2^32) as exact integers.
    pts = qmc.Sobol(d, scramble=False).random(n)
    ints = np.rint(pts * 2.0**32).astype(np.uint64)
    assert np.all(ints.astype(np.float64) / 2.0**32 == pts)
    write(
        "sobol_unscrambled_d64_n256.json",
        {
            "generator": "scipy.stats.qmc.Sobol(d=64, scramble=False).random(256)",
            "versions": VERSIONS,
            "d": d,
            "n": n,
            "points_times_2_pow_32": ints.tolist(),
        },
    )


def joe_kuo_table(dims=1024):
    z = np.load(os.path.join(os.path.dirname(scipy.__file__), "stats", "_sobol_direction_numbers.npz"))
    poly, vinit = z["poly"], z["vinit"]
    lines = ["d s a m_i"]
    for j in range(1, dims):  # dimension 1 (van der Corput) has no line in the file
        p = int(poly[j])
        s = p.bit_length() - 1
        a = (p >> 1) & ((1 << (s - 1)) - 1)
        m = [int(v) for v in vinit[j][:s]]
        lines.append(" ".join(str(t) for t in [j + 1, s, a] + m))
    path = os.path.join(HERE, "joe_kuo_table.txt")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")
    print("wrote", path)


def salib_sobol():
    out = {"versions": VERSIONS, "a": A_ISH, "b": B_ISH, "cases": []}
    bounds = [[-np.pi, np.pi]] * 3
    for name, groups, seed in [("ungrouped", None, 12345), ("grouped", ["x1", "x23", "x23"], 54321)]:
        problem = {"num_vars": 3, "names": ["x1", "x2", "x3"], "bounds": bounds}
        if groups:
            problem["groups"] = groups
        n = 512
        x = salib_sobol_sample.sample(problem, n, calc_second_order=False, seed=seed)
        y = ishigami(x)
        si = salib_sobol_analyze.analyze(problem, y, calc_second_order=False, num_resamples=200, seed=seed)
        out["cases"].append(
            {
                "name": name,
                "factor_dims": [1, 1, 1] if groups is None else [1, 2],
                "n": n,
                "sample_call": f"SALib.sample.sobol.sample(problem, {n}, calc_second_order=False, seed={seed})",
                "analyze_call": f"SALib.analyze.sobol.analyze(problem, Y, calc_second_order=False, num_resamples=200, seed={seed})",
                "x": x.tolist(),
                "y": y.tolist(),
                "S1": np.asarray(si["S1"]).tolist(),
                "ST": np.asarray(si["ST"]).tolist(),
                "S1_conf": np.asarray(si["S1_conf"]).tolist(),
                "ST_conf": np.asarray(si["ST_conf"]).tolist(),
            }
        )
    write("salib_sobol_ishigami.json", out)


def salib_morris():
    problem = {"num_vars": 3, "names": ["x1", "x2", "x3"], "bounds": [[-np.pi, np.pi]] * 3}
    levels, r, seed = 4, 100, 2024
    x = salib_morris_sample.sample(problem, r, num_levels=levels, seed=seed)
    y = ishigami(x)
    si = salib_morris_analyze.analyze(problem, x, y, num_levels=levels, num_resamples=200, seed=seed)
    u = (x + np.pi) / (2 * np.pi)
    write(
        "salib_morris_ishigami.json",
        {
            "versions": VERSIONS,
            "a": A_ISH,
            "b": B_ISH,
            "levels": levels,
            "trajectories": r,
            "sample_call": f"SALib.sample.morris.sample(problem, {r}, num_levels={levels}, seed={seed})",
            "analyze_call": f"SALib.analyze.morris.analyze(problem, X, Y, num_levels={levels}, num_resamples=200, seed={seed})",
            "unit_points": np.round(u * (levels - 1)).astype(int).tolist(),
            "y": y.tolist(),
            "mu": np.asarray(si["mu"]).tolist(),
            "mu_star": np.asarray(si["mu_star"]).tolist(),
            "sigma": np.asarray(si["sigma"]).tolist(),
            "mu_star_conf": np.asarray(si["mu_star_conf"]).tolist(),
        },
    )


M64 = (1 << 64) - 1


def splitmix64(x):
    z = (x + 0x9E3779B97F4A7C15) & M64
    z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & M64
    z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & M64
    return z ^ (z >> 31)


def run_seeds():
    cases = [(0, 0), (0, 1), (42, 0), (42, 7), (2**64 - 1, 123456789), (0xDEADBEEF, 2**40)]
    write(
        "run_seed.json",
        {
            "formula": "splitmix64(study_seed ^ splitmix64(run_index))",
            "cases": [{"study_seed": str(s), "run_index": str(i), "run_seed": str(splitmix64(s ^ splitmix64(i)))} for s, i in cases],
        },
    )


def distributions():
    from scipy import special, stats

    ps = [1e-300, 1e-100, 1e-20, 1e-12, 1e-6, 0.001, 0.02425, 0.1, 0.3, 0.425 - 1e-9, 0.5,
          0.575, 0.7, 0.9, 0.97575, 0.999, 1 - 1e-6, 1 - 1e-12]
    normal = [{"p": p, "x": float(special.ndtri(p))} for p in ps]
    # Truncated normals, including truncation far in either tail and narrow windows.
    tn_cases = [(0.0, 1.0, -1.0, 2.0), (5.0, 2.0, 0.0, 100.0), (0.0, 1.0, 8.0, 9.0),
                (0.0, 1.0, -30.0, -25.0), (1.0, 0.1, 0.0, 0.5), (0.0, 1.0, 3.0, 3.001),
                (10.0, 3.0, 0.0, 1.0)]
    us = [0.0, 1e-9, 0.01, 0.25, 0.5, 0.75, 0.99, 1 - 1e-9, 1.0]
    # scipy's truncnorm loses digits for narrow windows and far tails (its variance for
    # [3, 3.001] keeps five digits, its ppf at u = 1 - 1e-9 on [0, 100] about nine), so
    # the truncated-normal references come from mpmath at 60 digits: quantiles by
    # bisection on the exact CDF, moments in closed form.
    mp.dps = 60
    trunc = []
    for mean, std, lo, hi in tn_cases:
        a, b = mpf(lo - mean) / std, mpf(hi - mean) / std
        pa, pb = mp.ncdf(a), mp.ncdf(b)
        xs = []
        for u in us:
            if u in (0.0, 1.0):
                xs.append(lo if u == 0.0 else hi)
                continue
            target = pa + mpf(u) * (pb - pa)
            left, right = a, b
            for _ in range(200):
                mid = (left + right) / 2
                if mp.ncdf(mid) < target:
                    left = mid
                else:
                    right = mid
            xs.append(float(mean + std * (left + right) / 2))
        # Closed form (Johnson, Kotz & Balakrishnan §13.10); at 60 digits its
        # cancellation (up to ~1e8 here) costs nothing.
        z = pb - pa
        fa, fb = mp.npdf(a), mp.npdf(b)
        zm = (fa - fb) / z
        zv = 1 + (a * fa - b * fb) / z - zm**2
        d = stats.truncnorm(float(a), float(b), loc=mean, scale=std)
        trunc.append({"mean": mean, "std": std, "min": lo, "max": hi,
                      "u": us, "x": xs,
                      "dist_mean": float(mean + std * zm), "dist_var": float(std * std * zv),
                      "scipy_x": [float(d.ppf(u)) for u in us],
                      "scipy_mean": float(d.mean()), "scipy_var": float(d.var())})
    write("distributions.json", {"versions": VERSIONS, "normal_quantile": normal, "truncated_normal": trunc})


if __name__ == "__main__":
    distributions()
    sobol_reference()
    joe_kuo_table()
    salib_sobol()
    salib_morris()
    run_seeds()
