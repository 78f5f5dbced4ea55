#!/usr/bin/env python3
"""Optional cross-check of density.json against the double-precision C port of
NRLMSISE-00 (Brodowski's nrlmsise-00.c, wrapped by PyPI package `nrlmsise00`).
Does not modify density.json. Re-run: python3 check_density_c.py
(needs `pip install nrlmsise00==0.1.2`)."""
import datetime as dt
import json
import os

from nrlmsise00._nrlmsise00 import gtd7d

HERE = os.path.dirname(os.path.abspath(__file__))
recs = json.load(open(os.path.join(HERE, "density.json")))
flags = [0] + [1] * 23  # switch 0 = 0: cgs output; all others 1 (switch 9 = 1: daily Ap)
worst = 0.0
for r in recs:
    t = dt.datetime.strptime(r["utc"], "%Y-%m-%dT%H:%M:%SZ")
    doy = t.timetuple().tm_yday
    sec = t.hour * 3600.0 + t.minute * 60.0 + t.second
    lst = sec / 3600.0 + r["lon_deg"] / 15.0
    d, _ = gtd7d(t.year, doy, sec, r["alt_m"] / 1000.0, r["lat_deg"], r["lon_deg"], lst,
                 r["f107a"], r["f107"], r["ap"], flags=flags)
    rho_c = d[5] * 1000.0  # g/cm^3 -> kg/m^3
    rel = rho_c / r["density_kg_m3"] - 1.0
    worst = max(worst, abs(rel))
    print(f'{r["utc"]} alt={r["alt_m"]/1000:8.3f} km  pymsis={r["density_kg_m3"]:.9e}  C={rho_c:.9e}  rel={rel:+.2e}')
print(f"max |rel diff| pymsis(v0, float32 Fortran) vs C gtd7d (double): {worst:.3e}")
