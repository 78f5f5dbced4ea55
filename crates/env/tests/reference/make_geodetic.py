#!/usr/bin/env python3
"""Generate geodetic.json: WGS-84 geodetic (lat, lon, ellipsoidal height) <-> ITRF/ECEF.

Forward: erfa.gd2gc(1, lon_rad, lat_rad, h_m) -> [x, y, z] m   (n=1 is WGS-84)
Inverse check: erfa.gc2gd(1, xyz) must give back lat/h (and lon except at the poles).

Re-run:  python3 make_geodetic.py   (needs `pip install pyerfa==2.0.1.5`)
Deterministic: random.Random(SEED) plus fixed edge-case points.
"""
import json
import math
import os
import random

import erfa
import numpy as np

SEED = 84
HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "geodetic.json")
WGS84 = 1  # erfa ellipsoid identifier


def make_points():
    fixed = [
        # lat, lon, h_m
        (0.0, 0.0, 0.0),
        (90.0, 0.0, 0.0),
        (-90.0, 0.0, 0.0),
        (90.0, 45.0, 500e3),
        (-90.0, -120.0, 40000e3),
        (0.0, 180.0, 0.0),
        (0.0, -180.0, 700e3),
        (0.0, 90.0, -1000.0),
        (0.0, -90.0, 35786e3),
        (45.0, 45.0, 0.0),
        (-45.0, -135.0, 1000.0),
        (89.999, 10.0, 100.0),
        (-0.001, 0.001, 0.0),
        (51.4769, -0.0005, 45.0),
        (30.0, 60.0, 40000e3),
        (-60.0, 150.0, -1000.0),
        (64.0, -150.0, 720e3),
        (-33.865, 151.2094, 58.0),
    ]
    rnd = random.Random(SEED)
    pts = list(fixed)
    for _ in range(24):
        lat = round(-90 + 180 * rnd.random(), 6)
        lon = round(-180 + 360 * rnd.random(), 6)
        u = rnd.random()
        if u < 0.4:
            h = round(-1000 + 11000 * rnd.random(), 3)  # -1 km .. 10 km
        elif u < 0.75:
            h = round(200e3 + 1000e3 * rnd.random(), 3)  # LEO
        else:
            h = round(10 ** (3 + (math.log10(40000e3) - 3) * rnd.random()), 3)  # 1 km .. 40000 km
        pts.append((lat, lon, h))
    return pts


def main():
    records = []
    worst_ang = worst_h = 0.0
    for lat, lon, h in make_points():
        xyz = erfa.gd2gc(WGS84, math.radians(lon), math.radians(lat), h)
        xyz = [float(v) for v in np.asarray(xyz)]
        # inverse check
        elong, phi, hh = erfa.gc2gd(WGS84, np.array(xyz))
        worst_h = max(worst_h, abs(float(hh) - h))
        worst_ang = max(worst_ang, abs(math.degrees(float(phi)) - lat))
        if abs(lat) != 90.0:
            dlon = (math.degrees(float(elong)) - lon + 180.0) % 360.0 - 180.0
            worst_ang = max(worst_ang, abs(dlon))
        records.append({"lat_deg": lat, "lon_deg": lon, "alt_m": h, "itrf_m": xyz})
    print(f"gc2gd round trip: max |dlat|,|dlon| = {worst_ang:.3e} deg, max |dh| = {worst_h:.3e} m")
    assert worst_ang < 1e-9 and worst_h < 1e-6
    with open(OUT, "w") as fh:
        json.dump(records, fh, indent=1)
        fh.write("\n")
    print(f"wrote {len(records)} points to {OUT}")


if __name__ == "__main__":
    main()
