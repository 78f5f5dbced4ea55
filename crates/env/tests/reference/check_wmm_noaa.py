#!/usr/bin/env python3
"""Optional cross-check of wmm.json against NOAA/CIRES' own Python WMM code
(PyPI `wmm-calculator`, which uses `geomaglib`), fed the same .COF files that
pygeomag ships. Does not modify wmm.json. Re-run: python3 check_wmm_noaa.py
(needs `pip install wmm-calculator==1.4.4 pygeomag==1.1.0`)."""
import json
import os

import numpy as np
import pygeomag
from wmm import wmm_calc

HERE = os.path.dirname(os.path.abspath(__file__))
COF = {
    "WMM2020": os.path.join(os.path.dirname(pygeomag.__file__), "wmm", "WMM_2020.COF"),
    "WMM2025": os.path.join(os.path.dirname(pygeomag.__file__), "wmm", "WMM_2025.COF"),
}
recs = json.load(open(os.path.join(HERE, "wmm.json")))
worst = 0.0
for r in recs:
    m = wmm_calc()
    m.coef_file = COF[r["model"]]  # absolute path: os.path.join keeps it as is
    m.setup_time(dyear=r["decimal_year"])
    m.setup_env(r["lat_deg"], r["lon_deg"], r["alt_m"] / 1000.0, unit="km", msl=False)
    b = np.array([m.get_Bx()[0], m.get_By()[0], m.get_Bz()[0]])
    d = np.max(np.abs(b - np.array(r["b_ned_nt"])))
    worst = max(worst, d)
    print(f'{r["utc"]} {r["model"]} lat={r["lat_deg"]:+10.5f} alt={r["alt_m"]/1e3:7.2f} km  max|dB|={d:.2e} nT')
print(f"max |pygeomag - wmm-calculator| over all components: {worst:.3e} nT")
