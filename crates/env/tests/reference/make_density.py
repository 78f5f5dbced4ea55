#!/usr/bin/env python3
"""Generate density.json: NRLMSISE-00 effective total mass density (gtd7d d[5],
i.e. INCLUDING anomalous oxygen) from pymsis with version=0.

Re-run:  python3 make_density.py   (needs `pip install pymsis==0.13.0 numpy`)

Deterministic: the point list comes from random.Random(SEED) (Mersenne Twister,
stable across CPython versions) plus a few fixed edge-case points.

All inputs are quantised so that they are exactly representable in float32
(pymsis packs inputs into a float32 array and the MSIS-00 Fortran is REAL*4):
  lat/lon  -> multiples of 1/8 deg
  altitude -> multiples of 1/8 km (125 m)
  f107/f107a -> multiples of 1/4 sfu
  ap       -> integers
  time     -> whole seconds
so the JSON inputs are exactly what the model saw.
"""
import datetime as dt
import json
import os
import random

import numpy as np
import pymsis
from pymsis import msis as pymsis_msis

SEED = 20240711
HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "density.json")

AMU_KG = 1.66e-27  # the constant MSIS-00 itself uses (1.66e-24 g)


def q(x, step):
    return round(x / step) * step


def rand_time(rnd, start, end):
    span = int((end - start).total_seconds())
    return start + dt.timedelta(seconds=int(rnd.random() * span))


def make_points():
    rnd = random.Random(SEED)
    pts = []

    full_lo = dt.datetime(2020, 1, 1, 0, 0, 0)
    full_hi = dt.datetime(2026, 6, 30, 23, 59, 59)
    wk_lo = dt.datetime(2024, 7, 11, 0, 0, 0)
    wk_hi = dt.datetime(2024, 7, 18, 0, 0, 0)

    def drivers():
        f107 = q(65 + 185 * rnd.random(), 0.25)
        f107a = q(65 + 155 * rnd.random(), 0.25)
        ap = float(round(150 * rnd.random() ** 2))  # skew to quiet values, 0..150
        return f107, f107a, ap

    def geo(alt_lo, alt_hi):
        lat = q(-85 + 170 * rnd.random(), 0.125)
        lon = q(-180 + 360 * rnd.random(), 0.125)
        alt = q(alt_lo + (alt_hi - alt_lo) * rnd.random(), 0.125)
        return lat, lon, alt

    # 1) 16 points in the 2024-07-11..2024-07-18 week, near 650-750 km (10) and wide (6)
    for i in range(16):
        t = rand_time(rnd, wk_lo, wk_hi)
        lat, lon, alt = geo(650, 750) if i < 10 else geo(200, 1000)
        pts.append((t, lat, lon, alt) + drivers())

    # 2) 14 more points near 650-750 km over the whole period
    for _ in range(14):
        t = rand_time(rnd, full_lo, full_hi)
        pts.append((t,) + geo(650, 750) + drivers())

    # 3) 26 wide points 200-1000 km over the whole period
    for _ in range(26):
        t = rand_time(rnd, full_lo, full_hi)
        pts.append((t,) + geo(200, 1000) + drivers())

    # 4) fixed edge cases
    fixed = [
        # utc, lat, lon, alt_km, f107, f107a, ap
        (dt.datetime(2020, 1, 1, 0, 0, 0), 0.0, 0.0, 200.0, 65.0, 65.0, 0.0),
        (dt.datetime(2020, 12, 31, 23, 59, 59), 85.0, 180.0, 1000.0, 250.0, 220.0, 150.0),
        (dt.datetime(2024, 2, 29, 12, 0, 0), -85.0, -180.0, 700.0, 150.0, 150.0, 4.0),
        (dt.datetime(2024, 7, 14, 6, 30, 0), 45.0, -75.5, 700.0, 180.0, 170.0, 15.0),
        (dt.datetime(2026, 6, 30, 18, 0, 0), -30.0, 120.0, 500.0, 120.0, 130.0, 27.0),
        (dt.datetime(2025, 3, 20, 9, 0, 0), 10.0, 90.0, 1000.0, 65.0, 220.0, 80.0),
    ]
    pts.extend(fixed)
    return pts


def main():
    pts = make_points()
    n = len(pts)
    dates = np.array([np.datetime64(p[0].strftime("%Y-%m-%dT%H:%M:%S"), "s") for p in pts])
    lats = np.array([p[1] for p in pts], dtype=float)
    lons = np.array([p[2] for p in pts], dtype=float)
    alts_km = np.array([p[3] for p in pts], dtype=float)
    f107 = np.array([p[4] for p in pts], dtype=float)
    f107a = np.array([p[5] for p in pts], dtype=float)
    ap = np.array([p[6] for p in pts], dtype=float)
    aps = np.repeat(ap[:, None], 7, axis=1)  # 7 equal values; only [0] used with daily-Ap switch

    # All switches default (= 1); geomagnetic_activity=1 is the daily-Ap mode (C switch 9 = 1).
    opts = pymsis_msis.create_options()
    assert opts == [1] * 25
    out = pymsis.calculate(dates, lons, lats, alts_km, f107, f107a, aps,
                           version=0, options=opts)
    assert out.shape == (n, 11)

    V = pymsis.Variable
    rho = out[:, V.MASS_DENSITY].astype(np.float64)

    # Sanity check: pymsis' version-0 MASS_DENSITY is gtd7d's d(6) and already includes
    # anomalous oxygen. Reconstruct from number densities both ways and verify.
    nd = {k: out[:, getattr(V, k)].astype(np.float64) for k in
          ("HE", "O", "N2", "O2", "AR", "H", "N", "ANOMALOUS_O")}
    no_anom = AMU_KG * (4 * nd["HE"] + 16 * nd["O"] + 28 * nd["N2"] + 32 * nd["O2"]
                        + 40 * nd["AR"] + 1 * nd["H"] + 14 * nd["N"])
    with_anom = no_anom + AMU_KG * 16 * nd["ANOMALOUS_O"]
    rel_with = np.max(np.abs(with_anom / rho - 1))
    rel_without = np.max(np.abs(no_anom / rho - 1))
    print(f"max |sum(with anomalous O)/rho - 1| = {rel_with:.3e}")
    print(f"max |sum(without anomalous O)/rho - 1| = {rel_without:.3e}")
    assert rel_with < 1e-5, "pymsis v0 mass density does not include anomalous O?"

    records = []
    for i, p in enumerate(pts):
        records.append({
            "utc": p[0].strftime("%Y-%m-%dT%H:%M:%SZ"),
            "lat_deg": float(lats[i]),
            "lon_deg": float(lons[i]),
            "alt_m": float(alts_km[i] * 1000.0),
            "f107": float(f107[i]),
            "f107a": float(f107a[i]),
            "ap": float(ap[i]),
            # float32 model output widened to float64 (repr of the float32 value)
            "density_kg_m3": float(rho[i]),
        })
    with open(OUT, "w") as fh:
        json.dump(records, fh, indent=1)
        fh.write("\n")
    print(f"wrote {len(records)} points to {OUT}")


if __name__ == "__main__":
    main()
