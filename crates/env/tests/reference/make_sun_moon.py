#!/usr/bin/env python3
"""Reference geocentric Sun and Moon positions (GCRS/ICRS axes) from skyfield + JPL DE421.

Writes sun_moon.json next to this script.  Deterministic; needs no network.

Packages (see README-ephem-frames.md for the exact pip freeze lines):
  skyfield        - ephemeris evaluation, light time, deflection, aberration
  skyfield-data   - ships the binary SPK file de421.bsp (JPL DE421)
  de421           - ships DE421 as legacy jplephem .npy Chebyshev arrays; used
                    only as an independent cross-check of the geometric vectors
  jplephem        - jplephem.ephem.Ephemeris reads the de421 .npy package

Note: the PyPI package `de421` does NOT contain a .bsp file (only the legacy
jplephem 1.x .npy arrays), so skyfield loads de421.bsp from `skyfield-data`.
"""
import hashlib
import json
import os
import warnings

import numpy as np
from skyfield.api import Loader
from skyfield_data import get_skyfield_data_path
import de421
from jplephem.ephem import Ephemeris

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "sun_moon.json")



def times():
    """List of (y, mo, d, h, mi, s) UTC tuples.  Deterministic."""
    out = []
    # 80 epochs spread over 2020-01-01 .. 2026-12-31: every 32 days starting
    # 2020-01-01 00:00:00, with the hour/minute/second varied so that the time
    # of day is not always midnight.
    import datetime as dt
    t0 = dt.datetime(2020, 1, 1, 0, 0, 0)
    for k in range(80):
        t = t0 + dt.timedelta(days=32 * k, hours=(7 * k) % 24,
                              minutes=(13 * k) % 60, seconds=(17 * k) % 60)
        assert t <= dt.datetime(2026, 12, 31, 23, 59, 59)
        out.append((t.year, t.month, t.day, t.hour, t.minute, t.second))
    # Final epoch pinned to the end of the range.
    out.append((2026, 12, 31, 12, 0, 0))
    # 24 epochs within 2024-07-11 .. 2024-07-18, every 7 hours from
    # 2024-07-11T02:00:00Z (last is 2024-07-17T19:00:00Z).
    t1 = dt.datetime(2024, 7, 11, 2, 0, 0)
    for k in range(24):
        t = t1 + dt.timedelta(hours=7 * k)
        out.append((t.year, t.month, t.day, t.hour, t.minute, t.second))
    return out


def main():
    with warnings.catch_warnings():
        # skyfield-data warns that its bundled finals2000A.all (EOP) is
        # expired; that file is not used here (builtin timescale, no UT1).
        warnings.simplefilter("ignore", RuntimeWarning)
        data_dir = get_skyfield_data_path()
    load = Loader(data_dir, verbose=False, expire=False)
    ts = load.timescale(builtin=True)
    bsp = os.path.join(data_dir, "de421.bsp")
    assert os.path.exists(bsp), bsp
    eph = load("de421.bsp")  # file exists in data_dir -> no download
    earth, sun, moon = eph["earth"], eph["sun"], eph["moon"]

    # Independent cross-check: DE421 from the `de421` .npy package via the
    # (deprecated) jplephem.ephem.Ephemeris evaluator.
    npy = Ephemeris(de421)

    recs = []
    max_cross_km = 0.0
    for (y, mo, d, h, mi, s) in times():
        t = ts.utc(y, mo, d, h, mi, s)
        sun_geo = (sun - earth).at(t).position.m
        moon_geo = (moon - earth).at(t).position.m
        e = earth.at(t)
        sun_app = e.observe(sun).apparent().position.m
        moon_app = e.observe(moon).apparent().position.m

        # cross-check with the npy package (positions in km, ICRF axes, TDB)
        tdb = t.whole + t.tdb_fraction  # two-part TDB JD used by skyfield
        emb = npy.position("earthmoon", t.whole, t.tdb_fraction).ravel()
        mgeo = npy.position("moon", t.whole, t.tdb_fraction).ravel()
        earth_bary = emb - mgeo * npy.earth_share
        sgeo = npy.position("sun", t.whole, t.tdb_fraction).ravel() - earth_bary
        dsun = np.linalg.norm(sgeo - sun_geo / 1e3)
        dmoon = np.linalg.norm(mgeo - moon_geo / 1e3)
        max_cross_km = max(max_cross_km, dsun, dmoon)

        recs.append({
            "utc": "%04d-%02d-%02dT%02d:%02d:%02dZ" % (y, mo, d, h, mi, s),
            "jd_tt": float(t.tt),
            "jd_tdb": float(tdb),
            "sun_geometric_m": [float(v) for v in sun_geo],
            "sun_apparent_m": [float(v) for v in sun_app],
            "moon_geometric_m": [float(v) for v in moon_geo],
            "moon_apparent_m": [float(v) for v in moon_app],
        })

    out = {
        "description": "Geocentric Sun and Moon position vectors in GCRS/ICRS axes "
                       "(metres) from skyfield with JPL DE421. geometric = "
                       "(body - earth).at(t) (no light time); apparent = "
                       "earth.at(t).observe(body).apparent() (light time, "
                       "deflection by Sun/Jupiter/Saturn, annual aberration; "
                       "no Earth deflection since the observer is the geocentre). "
                       "Time: UTC -> TT via builtin leap-second table "
                       "(TT = UTC + (TAI-UTC) + 32.184 s); TDB from TT by skyfield's "
                       "USNO Circular 179 eq. 2.6 series; DE421 is evaluated at TDB.",
        "generator": "make_sun_moon.py",
        "ephemeris": "JPL DE421 (de421.bsp from PyPI skyfield-data)",
        "ephemeris_file_sha256": hashlib.sha256(open(bsp, "rb").read()).hexdigest(),
        "ephemeris_file_size_bytes": os.path.getsize(bsp),
        "cross_check_max_diff_km_vs_de421_npy_package": max_cross_km,
        "records": recs,
    }
    with open(OUT, "w") as f:
        json.dump(out, f, indent=1)
        f.write("\n")
    print("wrote", OUT, len(recs), "records; max |skyfield bsp - de421 npy| =",
          "%.3e km" % max_cross_km)


if __name__ == "__main__":
    main()
