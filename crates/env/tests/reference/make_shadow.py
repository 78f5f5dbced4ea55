#!/usr/bin/env python3
"""Reference visible fraction of the solar disk (Earth and Moon eclipses) by
numerical integration over the apparent solar disk.

Model: the Sun is a sphere of radius RS, the Earth a sphere of radius RE centred
at the origin, the Moon a sphere of radius RM; uniform brightness per unit solid
angle (no limb darkening).  The apparent solar disk seen from the satellite is
the spherical cap of half-angle alpha = asin(RS / |r_sun - r_sat|) around the
Sun direction.  It is sampled by N deterministic Vogel-spiral rays of equal
solid angle: ray i = 0..N-1 at 1 - cos(theta_i) = (1 - cos alpha)(i + 0.5)/N and
azimuth psi_i = 2 pi frac(i (3 - sqrt 5)/2) (golden angle); N = 16e6.  (A
concentric ring grid was tried first and rejected: it aliases when an occulting
limb is concentric with the rings, e.g. a centred annular Moon eclipse.)  A ray
from the satellite along d is blocked by a body (centre c, radius R) if it meets
that sphere at a distance t > 0 before it meets the Sun sphere.  fraction_earth / fraction_moon = share of
rays not blocked by the Earth / the Moon; fraction = share blocked by neither.

Checks (recorded in the JSON 'meta'):
  * sample-count change: N = 16e6 (reported values) vs N = 4e6 and 8e6;
  * exact solid-angle fraction from the closed-form area of intersection of two
    spherical caps (evaluated in mpmath, 50 digits);
  * the usual flat-disk circle-overlap formula (Montenbruck & Gill 3.4.2) with
    angular radii asin(R/d) and the angular separation -- informative only.

Writes shadow.json next to this script.
"""
import json
import math
import os

import mpmath
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "shadow.json")

RS = 6.96e8
RE = 6378137.0
RM = 1737400.0
AU = 149597870700.0
RSAT = 7078137.0  # geocentric LEO radius (m) = RE + 700 km
N_MAIN = 16_000_000
N_CHECK = (4_000_000, 8_000_000)


def unit(v):
    v = np.asarray(v, dtype=float)
    return v / np.linalg.norm(v)


def basis(s):
    """Orthonormal e1, e2 perpendicular to unit s."""
    a = np.array([1.0, 0.0, 0.0]) if abs(s[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    e1 = unit(np.cross(s, a))
    e2 = np.cross(s, e1)
    return e1, e2


def hit_distance(d, w, R):
    """Nearest positive intersection distance of rays (origin 0, unit dirs d
    (n,3)) with sphere centre w radius R; +inf where missed."""
    b = d @ w
    c2 = w @ w - R * R
    disc = b * b - c2
    t = np.full(b.shape, np.inf)
    ok = (disc >= 0.0) & (b > 0.0)
    if c2 > 0.0:
        t[ok] = b[ok] - np.sqrt(disc[ok])
    else:  # origin inside the sphere (not used here)
        t = b + np.sqrt(np.maximum(disc, 0.0))
    return t


def integrate(r_sat, r_sun, r_moon, N):
    """Ray counting over N Vogel-spiral (golden-angle) equal-solid-angle
    samples of the solar cap."""
    r_sat = np.asarray(r_sat, float)
    ws = np.asarray(r_sun, float) - r_sat
    we = -r_sat
    wm = np.asarray(r_moon, float) - r_sat
    D = np.linalg.norm(ws)
    s = ws / D
    e1, e2 = basis(s)
    alpha = math.asin(RS / D)
    omc = 2.0 * math.sin(alpha / 2.0) ** 2  # 1 - cos(alpha), no cancellation
    c_turn = (3.0 - math.sqrt(5.0)) / 2.0   # golden angle / (2 pi)
    n_e = 0
    n_m = 0
    n_any = 0
    CH = 2_000_000
    for i0 in range(0, N, CH):
        i = np.arange(i0, min(N, i0 + CH), dtype=np.float64)
        u = omc * (i + 0.5) / N                  # 1 - cos(theta), equal area
        cth = 1.0 - u
        sth = np.sqrt(u * (2.0 - u))
        psi = 2.0 * math.pi * np.mod(i * c_turn, 1.0)
        d = (cth[:, None] * s[None, :]
             + (sth * np.cos(psi))[:, None] * e1[None, :]
             + (sth * np.sin(psi))[:, None] * e2[None, :])
        ts = hit_distance(d, ws, RS)
        be = hit_distance(d, we, RE) < ts
        bm = hit_distance(d, wm, RM) < ts
        n_e += int(be.sum())
        n_m += int(bm.sum())
        n_any += int((be | bm).sum())
    return 1.0 - n_e / N, 1.0 - n_m / N, 1.0 - n_any / N


def cap_fraction_exact(r_sat, r_sun, c_body, R_body):
    """Exact visible solid-angle fraction of the solar cap occulted by one
    body, from the closed-form area of intersection of two spherical caps."""
    with mpmath.workdps(50):
        rs = [mpmath.mpf(float(x)) for x in r_sat]
        su = [mpmath.mpf(float(x)) for x in r_sun]
        cb = [mpmath.mpf(float(x)) for x in c_body]
        vs = [su[i] - rs[i] for i in range(3)]
        vb = [cb[i] - rs[i] for i in range(3)]
        ds = mpmath.sqrt(sum(x * x for x in vs))
        db = mpmath.sqrt(sum(x * x for x in vb))
        a = mpmath.asin(mpmath.mpf(RS) / ds)
        b = mpmath.asin(mpmath.mpf(R_body) / db)
        cosg = sum(vs[i] * vb[i] for i in range(3)) / (ds * db)
        # separation angle robustly via atan2(|cross|, dot)
        cr = [vs[1] * vb[2] - vs[2] * vb[1], vs[2] * vb[0] - vs[0] * vb[2],
              vs[0] * vb[1] - vs[1] * vb[0]]
        g = mpmath.atan2(mpmath.sqrt(sum(x * x for x in cr)) / (ds * db), cosg)
        cap_a = 2 * mpmath.pi * (1 - mpmath.cos(a))
        if g >= a + b:
            return 1.0
        if g <= b - a:
            return 0.0
        if g <= a - b:
            return float(1 - (1 - mpmath.cos(b)) / (1 - mpmath.cos(a)))
        ca, cbb, cg = mpmath.cos(a), mpmath.cos(b), mpmath.cos(g)
        sa, sb, sg = mpmath.sin(a), mpmath.sin(b), mpmath.sin(g)
        omega = 2 * (mpmath.pi
                     - mpmath.acos((cg - ca * cbb) / (sa * sb))
                     - ca * mpmath.acos((cbb - cg * ca) / (sg * sa))
                     - cbb * mpmath.acos((ca - cg * cbb) / (sg * sb)))
        return float(1 - omega / cap_a)


def flat_fraction(r_sat, r_sun, c_body, R_body):
    """Flat circle-overlap (Montenbruck & Gill) with angular radii/separation."""
    vs = np.asarray(r_sun, float) - np.asarray(r_sat, float)
    vb = np.asarray(c_body, float) - np.asarray(r_sat, float)
    a = math.asin(RS / np.linalg.norm(vs))
    b = math.asin(R_body / np.linalg.norm(vb))
    c = math.atan2(np.linalg.norm(np.cross(vs, vb)), vs @ vb)
    if c >= a + b:
        return 1.0
    if c <= b - a:
        return 0.0
    if c <= a - b:
        return 1.0 - (b * b) / (a * a)
    x = (c * c + a * a - b * b) / (2 * c)
    y = math.sqrt(max(a * a - x * x, 0.0))
    A = a * a * math.acos(x / a) + b * b * math.acos((c - x) / b) - c * y
    return 1.0 - A / (math.pi * a * a)


# --------------------------------------------------------------------------
# case geometry
# --------------------------------------------------------------------------
def sun_dirs(n, seed_off=0):
    out = []
    for k in range(n):
        lon = 2 * math.pi * ((0.137 + 0.618034 * (k + seed_off)) % 1.0)
        lat = math.radians(23.44) * math.sin(2 * math.pi * ((0.29 + 0.381966 * (k + seed_off)) % 1.0))
        out.append(np.array([math.cos(lat) * math.cos(lon),
                             math.cos(lat) * math.sin(lon), math.sin(lat)]))
    return out


def sun_dist(k):
    return AU * (1.0 + 0.0167 * math.cos(0.7 * k + 0.3))


def sat_at(s, p, gamma, r=RSAT):
    """Satellite at angle gamma from the anti-Sun axis in the plane (s, p)."""
    return r * (-math.cos(gamma) * s + math.sin(gamma) * p)


def depth(r_sat, r_sun):
    """(theta - rho_e) / alpha_s: -1 = 2nd contact (umbra edge) ... +1 = 1st
    contact (full sun edge), for the Earth seen from the satellite."""
    ws = r_sun - r_sat
    theta = math.atan2(np.linalg.norm(np.cross(ws, -r_sat)), ws @ -r_sat)
    rho_e = math.asin(RE / np.linalg.norm(r_sat))
    alpha = math.asin(RS / np.linalg.norm(ws))
    return (theta - rho_e) / alpha


def far_moon(r_sun):
    """Moon placed at a realistic distance, well away from the Sun direction."""
    s = unit(r_sun)
    e1, _ = basis(s)
    return 384400e3 * unit(-0.6 * s + 0.8 * e1)


def cases():
    out = []
    # 10 in full Sun (gamma = angle from anti-Sun axis)
    sd = sun_dirs(10, 0)
    gam = [180.0, 150.0, 120.0, 100.0, 90.0, 80.0, 72.0, 68.0, 135.0, 110.0]
    for k in range(10):
        s = sd[k] * sun_dist(k)
        su = unit(s)
        e1, e2 = basis(su)
        tilt = math.radians(17.0 * k)
        p = math.cos(tilt) * e1 + math.sin(tilt) * e2
        r = sat_at(su, p, math.radians(gam[k]))
        out.append(("sunlit", r, s, far_moon(s)))
    # 10 in Earth's umbra
    sd = sun_dirs(10, 10)
    gam = [0.0, 5.0, 15.0, 25.0, 35.0, 45.0, 50.0, 55.0, 58.0, 60.0]
    for k in range(10):
        s = sd[k] * sun_dist(k + 10)
        su = unit(s)
        e1, e2 = basis(su)
        tilt = math.radians(29.0 * k)
        p = math.cos(tilt) * e1 + math.sin(tilt) * e2
        r = sat_at(su, p, math.radians(gam[k]))
        out.append(("umbra", r, s, far_moon(s)))
    # 24 across the penumbra: solve gamma for a target depth by bisection
    targets = np.linspace(-0.97, 0.97, 24)
    sd = sun_dirs(24, 20)
    for k, x in enumerate(targets):
        s = sd[k] * sun_dist(k + 20)
        su = unit(s)
        e1, e2 = basis(su)
        tilt = math.radians(41.0 * k)
        p = math.cos(tilt) * e1 + math.sin(tilt) * e2
        lo, hi = math.radians(55.0), math.radians(75.0)
        f = lambda g: depth(sat_at(su, p, g), s) - x
        assert f(lo) < 0 < f(hi)
        for _ in range(200):
            mid = 0.5 * (lo + hi)
            if f(mid) < 0:
                lo = mid
            else:
                hi = mid
        r = sat_at(su, p, 0.5 * (lo + hi))
        out.append(("penumbra", r, s, far_moon(s)))
    # 12 Moon occultations (satellite in full Sun w.r.t. the Earth)
    sd = sun_dirs(12, 50)
    mcfg = [  # (distance sat->Moon centre km, offset in units of (alpha_s + alpha_m))
        (356500.0, 0.0), (356500.0, 0.02), (356500.0, 0.35), (356500.0, 0.7),
        (384400.0, 0.0), (384400.0, 0.5), (384400.0, 0.9),
        (405500.0, 0.0), (405500.0, 0.03), (405500.0, 0.3), (405500.0, 0.8),
        (370000.0, 1.05),
    ]
    for k, (Dkm, frac_off) in enumerate(mcfg):
        s = sd[k] * sun_dist(k + 50)
        su = unit(s)
        e1, e2 = basis(su)
        tilt = math.radians(53.0 * k)
        p = math.cos(tilt) * e1 + math.sin(tilt) * e2
        r = sat_at(su, p, math.radians(150.0 - 5.0 * k))
        u = unit(s - r)
        v1, v2 = basis(u)
        alpha_s = math.asin(RS / np.linalg.norm(s - r))
        Dm = Dkm * 1e3
        alpha_m = math.asin(RM / Dm)
        beta = frac_off * (alpha_s + alpha_m)
        ph = 0.9 * k
        v = math.cos(ph) * v1 + math.sin(ph) * v2
        rm = r + Dm * (math.cos(beta) * u + math.sin(beta) * v)
        out.append(("moon", r, s, rm))
    return out


def main():
    recs = []
    max_ref = 0.0
    max_prod = 0.0
    max_exact = 0.0
    max_flat = 0.0
    for kind, r, s, m in cases():
        fe, fm, f = integrate(r, s, m, N_MAIN)
        dref = 0.0
        for Nc in N_CHECK:
            fe2, fm2, f2 = integrate(r, s, m, Nc)
            dref = max(dref, abs(fe - fe2), abs(fm - fm2), abs(f - f2))
        ee = cap_fraction_exact(r, s, np.zeros(3), RE)
        em = cap_fraction_exact(r, s, m, RM)
        fle = flat_fraction(r, s, np.zeros(3), RE)
        flm = flat_fraction(r, s, m, RM)
        max_ref = max(max_ref, dref)
        max_prod = max(max_prod, abs(f - fe * fm))
        max_exact = max(max_exact, abs(fe - ee), abs(fm - em))
        max_flat = max(max_flat, abs(ee - fle), abs(em - flm))
        recs.append({
            "case_type": kind,
            "r_sat_m": [float(x) for x in r],
            "r_sun_m": [float(x) for x in s],
            "r_moon_m": [float(x) for x in m],
            "fraction_earth": fe,
            "fraction_moon": fm,
            "fraction": f,
            "fraction_earth_exact_spherical_cap": ee,
            "fraction_moon_exact_spherical_cap": em,
            "fraction_earth_flat_disk_formula": fle,
            "fraction_moon_flat_disk_formula": flm,
        })
        print("%-8s fe=%.7f fm=%.7f f=%.7f | exact %.7f %.7f | flat %.7f %.7f | dK %.1e"
              % (kind, fe, fm, f, ee, em, fle, flm, dref))
    meta = {
        "sun_radius_m": RS, "earth_radius_m": RE, "moon_radius_m": RM,
        "satellite_radius_m_earth_cases": RSAT,
        "samples_main": N_MAIN,
        "grid": "Vogel (golden-angle) spiral, equal solid angle: sample i = "
                "0..N-1 at 1-cos(theta) = (1-cos alpha)(i+0.5)/N, "
                "psi = 2 pi frac(i (3-sqrt 5)/2)",
        "weighting": "uniform per unit solid angle (no limb darkening, no cos "
                     "factor; the cos factor changes results by < 2e-5 relative)",
        "max_abs_diff_vs_N_%s" % "_".join(str(k) for k in N_CHECK): max_ref,
        "max_abs_fraction_minus_product": max_prod,
        "max_abs_numerical_minus_exact_spherical_cap": max_exact,
        "max_abs_exact_spherical_cap_minus_flat_disk_formula": max_flat,
    }
    with open(OUT, "w") as fo:
        json.dump({"description": "Visible fraction of the solar disk from a "
                   "satellite, Earth and Moon spheres as occulters, by numerical "
                   "ray integration over the apparent solar disk.",
                   "generator": "make_shadow.py", "meta": meta, "records": recs},
                  fo, indent=1)
        fo.write("\n")
    print(json.dumps(meta, indent=1))


if __name__ == "__main__":
    main()
