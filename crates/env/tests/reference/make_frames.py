#!/usr/bin/env python3
"""Reference GCRS -> ITRS rotation matrices (IAU 2006/2000A, CIO based) from pyerfa.

Writes frames.json next to this script.  Deterministic; needs no network.

Conventions
  * Earth orientation data are NOT used: UT1 = UTC (dUT1 = 0), polar motion
    xp = yp = 0, no celestial-pole offsets (dX = dY = 0).
  * TT from UTC by erfa.utctai + erfa.taitt (two-part Julian dates), the UTC
    two-part JD from erfa.dtf2d("UTC", ...).
  * M = erfa.c2t06a(tt1, tt2, ut11, ut12, 0.0, 0.0) with (ut11, ut12) = the
    UTC two-part JD.  r_itrf = M @ r_gcrf.
  * TDB - TT from erfa.dtdb at the geocentre (elong = u = v = 0), called with the
    TT two-part date (the difference TDB vs TT in the argument is negligible) and
    ut = fraction of the UT1 (= UTC) day.
"""
import datetime as dt
import json
import os

import erfa
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "frames.json")


def times():
    out = []
    # 60 epochs over 2020-01-01 .. 2026-12-31: every 42 days plus varied time
    # of day.
    t0 = dt.datetime(2020, 1, 1, 0, 0, 0)
    for k in range(60):
        t = t0 + dt.timedelta(days=42 * k, hours=(5 * k) % 24,
                              minutes=(11 * k) % 60, seconds=(23 * k) % 60)
        assert t <= dt.datetime(2026, 12, 31, 23, 59, 59)
        out.append(t)
    out.append(dt.datetime(2026, 12, 31, 23, 0, 0))
    # 14 epochs in 2024-07-11 .. 2024-07-18: every 12 h from 2024-07-11T02:00Z
    t1 = dt.datetime(2024, 7, 11, 2, 0, 0)
    for k in range(14):
        out.append(t1 + dt.timedelta(hours=12 * k))
    return out


def main():
    recs = []
    max_orth = 0.0
    max_eq = 0.0
    for t in times():
        utc1, utc2 = erfa.dtf2d("UTC", t.year, t.month, t.day,
                                t.hour, t.minute, float(t.second))
        tai1, tai2 = erfa.utctai(utc1, utc2)
        tt1, tt2 = erfa.taitt(tai1, tai2)
        # TT - UTC in seconds, computed from the part differences to keep
        # precision (utc1 == tai1 == tt1 here since dtf2d puts the day
        # number in part 1).
        tt_minus_utc_parts = ((tt1 - utc1) + (tt2 - utc2)) * 86400.0
        # Exact value: TAI-UTC from erfa.dat (leap-second table) + 32.184 s.
        fd = (t.hour * 3600 + t.minute * 60 + t.second) / 86400.0
        tt_minus_utc = erfa.dat(t.year, t.month, t.day, fd) + 32.184
        assert abs(tt_minus_utc - tt_minus_utc_parts) < 1e-5
        ut11, ut12 = utc1, utc2  # UT1 = UTC
        m = erfa.c2t06a(tt1, tt2, ut11, ut12, 0.0, 0.0)
        # fraction of the UT1 day (ut argument of dtdb)
        ut_frac = ((ut11 - 0.5) % 1.0 + ut12) % 1.0
        tdb_minus_tt = erfa.dtdb(tt1, tt2, ut_frac, 0.0, 0.0, 0.0)
        # Consistency check via the equinox-based path: R3(GST) @ NPB.
        m_eq = erfa.rz(erfa.gst06a(ut11, ut12, tt1, tt2), erfa.pnm06a(tt1, tt2))
        max_eq = max(max_eq, float(np.abs(m - m_eq).max()))
        max_orth = max(max_orth, float(np.abs(m @ m.T - np.eye(3)).max()))
        recs.append({
            "utc": t.strftime("%Y-%m-%dT%H:%M:%SZ"),
            "gcrf_to_itrf": [[float(x) for x in row] for row in m],
            "tt_minus_utc_s": float(tt_minus_utc),
            "tdb_minus_tt_s": float(tdb_minus_tt),
            "jd_tt": float(tt1 + tt2),
            "jd_tt_parts": [float(tt1), float(tt2)],
            "jd_utc_parts": [float(utc1), float(utc2)],
        })
    out = {
        "description": "GCRS->ITRS rotation by IAU 2006/2000A (CIO based), "
                       "erfa.c2t06a(tt1, tt2, ut11, ut12, xp=0, yp=0) with "
                       "UT1 = UTC and no EOP (no polar motion, no dX/dY). "
                       "r_itrf = gcrf_to_itrf @ r_gcrf (rows listed in order). "
                       "TT from erfa.utctai/erfa.taitt; tdb_minus_tt_s from "
                       "erfa.dtdb at the geocentre.",
        "generator": "make_frames.py",
        "max_abs_orthogonality_error": max_orth,
        "max_abs_diff_vs_equinox_based_rz_gst06a_pnm06a": max_eq,
        "records": recs,
    }
    with open(OUT, "w") as f:
        json.dump(out, f, indent=1)
        f.write("\n")
    print("wrote", OUT, len(recs), "records; max |M M^T - I| =", max_orth,
          "; max |M - Rz(GST06A) NPB06A| =", max_eq)


if __name__ == "__main__":
    main()
