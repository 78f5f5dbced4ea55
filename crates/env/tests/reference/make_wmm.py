#!/usr/bin/env python3
"""Generate wmm.json: World Magnetic Model main field, geodetic NED frame, nT.

WMM2020 coefficients (pygeomag's wmm/WMM_2020.COF) for 2020-01-01..2024-12-31,
WMM2025 coefficients (pygeomag's wmm/WMM_2025.COF) for 2025-01-01..2026-12-31.

Re-run:  python3 make_wmm.py   (needs `pip install pygeomag==1.1.0`)
Deterministic: random.Random(SEED) plus fixed edge-case points.
"""
import datetime as dt
import json
import os
import random

from pygeomag import GeoMag

SEED = 20250101
HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "wmm.json")

MODELS = {
    "WMM2020": GeoMag(coefficients_file="wmm/WMM_2020.COF"),
    "WMM2025": GeoMag(coefficients_file="wmm/WMM_2025.COF"),
}
assert MODELS["WMM2020"].model == "WMM-2020" and MODELS["WMM2020"].life_span == (2020.0, 2025.0)
assert MODELS["WMM2025"].model == "WMM-2025" and MODELS["WMM2025"].life_span == (2025.0, 2030.0)


def decimal_year(t):
    """year + (seconds since Jan 1 00:00 UTC) / (seconds in that year); no leap seconds."""
    y0 = dt.datetime(t.year, 1, 1)
    y1 = dt.datetime(t.year + 1, 1, 1)
    return t.year + (t - y0).total_seconds() / (y1 - y0).total_seconds()


def model_for(t):
    return "WMM2020" if t.year <= 2024 else "WMM2025"


def rand_time(rnd, start, end):
    span = int((end - start).total_seconds())
    return start + dt.timedelta(seconds=int(rnd.random() * span))


def make_points():
    rnd = random.Random(SEED)
    pts = []
    full_lo = dt.datetime(2020, 1, 1)
    full_hi = dt.datetime(2026, 12, 31, 23, 59, 59)
    wmm2020_hi = dt.datetime(2024, 12, 31, 23, 59, 59)
    wmm2025_lo = dt.datetime(2025, 1, 1)
    wk_lo = dt.datetime(2024, 7, 11)
    wk_hi = dt.datetime(2024, 7, 18)

    def geo(alt_lo_m, alt_hi_m):
        lat = round(-89 + 178 * rnd.random(), 6)
        lon = round(-180 + 360 * rnd.random(), 6)
        alt = float(round(alt_lo_m + (alt_hi_m - alt_lo_m) * rnd.random()))
        return lat, lon, alt

    for i in range(16):  # the 2024-07-11..18 week
        t = rand_time(rnd, wk_lo, wk_hi)
        pts.append((t,) + (geo(650e3, 750e3) if i < 10 else geo(0.0, 850e3)))
    # the rest split evenly between the two model periods
    for lo, hi in ((full_lo, wmm2020_hi), (wmm2025_lo, full_hi)):
        for _ in range(6):  # near 650-750 km
            pts.append((rand_time(rnd, lo, hi),) + geo(650e3, 750e3))
        for _ in range(13):  # wide
            pts.append((rand_time(rnd, lo, hi),) + geo(0.0, 850e3))

    fixed = [
        (dt.datetime(2020, 1, 1, 0, 0, 0), 0.0, 0.0, 0.0),
        (dt.datetime(2022, 6, 15, 12, 0, 0), 89.0, 180.0, 850e3),
        (dt.datetime(2024, 12, 31, 23, 59, 59), -89.0, -180.0, 700e3),
        (dt.datetime(2024, 7, 14, 6, 30, 0), 45.0, -75.5, 700e3),
        (dt.datetime(2025, 1, 1, 0, 0, 0), -33.865, 151.2094, 0.0),
        (dt.datetime(2026, 12, 31, 23, 59, 59), 64.0, -150.0, 720e3),
    ]
    pts.extend(fixed)
    return pts


def main():
    records = []
    for t, lat, lon, alt_m in make_points():
        name = model_for(t)
        dy = decimal_year(t)
        r = MODELS[name].calculate(glat=lat, glon=lon, alt=alt_m / 1000.0, time=dy,
                                   allow_date_outside_lifespan=False,
                                   raise_in_warning_zone=False)
        records.append({
            "utc": t.strftime("%Y-%m-%dT%H:%M:%SZ"),
            "decimal_year": dy,
            "model": name,
            "lat_deg": lat,
            "lon_deg": lon,
            "alt_m": alt_m,
            "b_ned_nt": [r.x, r.y, r.z],
        })
    with open(OUT, "w") as fh:
        json.dump(records, fh, indent=1)
        fh.write("\n")
    print(f"wrote {len(records)} points to {OUT}")


if __name__ == "__main__":
    main()
