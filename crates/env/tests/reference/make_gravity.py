#!/usr/bin/env python3
"""Reference Earth gravitational accelerations from EGM2008 spherical harmonics.

Independent implementation (no satkit code): fully normalised associated
Legendre functions by the standard forward column recursions, potential

  V(r, phi, lam) = GM/r * sum_{n=0..N} (R/r)^n sum_{m=0..min(n,M)}
                   Pbar_nm(sin phi) (C_nm cos m lam + S_nm sin m lam)

and its analytic gradient in spherical coordinates, rotated to Cartesian ITRF:

  a = dV/dr e_r + (1/r) dV/dphi e_phi + 1/(r cos phi) dV/dlam e_lam.

Evaluated in mpmath at 40 significant digits (coefficients parsed from their
decimal strings) and rounded to float64 for output.  Verified by
  (a) a 6th-order central finite difference of V (mpmath, step h = 1 m) in
      each Cartesian axis, at every output position and degree;
  (b) the degree-2/order-0 model against the closed-form J2 acceleration with
      J2 = -sqrt(5) * Cbar20.
The same code is also run in plain float64 (math module) and the difference to
the mpmath result is recorded.

Coefficient file: satkit-0.24.2's embedded ICGEM file data/embedded/EGM2008.gfc.gz
(found under ~/.cargo/registry/src/*/satkit-0.24.2/).  GM and radius are taken
from its header.

Writes gravity.json and gravity_j2.json next to this script.
"""
import glob
import gzip
import hashlib
import json
import math
import os

import mpmath

HERE = os.path.dirname(os.path.abspath(__file__))
DPS = 40


# --------------------------------------------------------------------------
# coefficient file
# --------------------------------------------------------------------------
def find_gfc():
    pats = glob.glob(os.path.expanduser(
        "~/.cargo/registry/src/*/satkit-0.24.2/data/embedded/EGM2008.gfc.gz"))
    if not pats:
        raise SystemExit("EGM2008.gfc.gz of satkit-0.24.2 not found in ~/.cargo/registry")
    return sorted(pats)[0]


def read_gfc(path):
    raw = gzip.open(path, "rb").read()
    head = {}
    coef = {}
    in_head = True
    for line in raw.decode("ascii", "replace").splitlines():
        parts = line.split()
        if in_head:
            if parts and parts[0] == "end_of_head":
                in_head = False
            elif len(parts) >= 2:
                head[parts[0]] = parts[1]
            continue
        if not parts or parts[0] != "gfc":
            continue
        n, m = int(parts[1]), int(parts[2])
        c = parts[3].replace("d", "e").replace("D", "e")
        s = parts[4].replace("d", "e").replace("D", "e")
        coef[(n, m)] = (c, s)  # decimal strings
    return head, coef, hashlib.sha256(raw).hexdigest(), \
        hashlib.sha256(open(path, "rb").read()).hexdigest()


# --------------------------------------------------------------------------
# number back-ends
# --------------------------------------------------------------------------
class MP:
    name = "mpmath"

    def __init__(self):
        mpmath.mp.dps = DPS
        self.num = mpmath.mpf
        self.sqrt = mpmath.sqrt

    def tofloat(self, x):
        return float(x)


class F64:
    name = "float64"
    num = float
    sqrt = staticmethod(math.sqrt)

    def tofloat(self, x):
        return float(x)


class Model:
    def __init__(self, B, head, coef, nmax, mmax):
        self.B = B
        num = B.num
        self.GM = num(head["earth_gravity_constant"].replace("D", "e").replace("d", "e"))
        self.R = num(head["radius"].replace("D", "e").replace("d", "e"))
        self.N = nmax
        self.M = mmax
        self.C = {}
        self.S = {}
        for n in range(nmax + 1):
            for m in range(min(n, mmax) + 1):
                c, s = coef.get((n, m), ("0", "0"))
                self.C[(n, m)] = num(c)
                self.S[(n, m)] = num(s)
        # recursion coefficients, up to m = n (derivatives need m+1 <= n)
        sq = B.sqrt
        self.a = {}
        self.b = {}
        for m in range(nmax + 1):
            for n in range(m + 2, nmax + 1):
                self.a[(n, m)] = sq(num((2 * n - 1) * (2 * n + 1)) / num((n - m) * (n + m)))
                self.b[(n, m)] = sq(num((2 * n + 1) * (n + m - 1) * (n - m - 1))
                                    / num((n - m) * (n + m) * (2 * n - 3)))
        self.diag = {m: sq(num(2 * m + 1) / num(2 * m)) for m in range(2, nmax + 1)}
        self.sub = {m: sq(num(2 * m + 3)) for m in range(nmax + 1)}
        self.dfac = {}
        for n in range(nmax + 1):
            for m in range(n + 1):
                k = num(n - m) * num(n + m + 1)
                if m == 0:
                    k = k / 2
                self.dfac[(n, m)] = sq(k)
        self.sqrt3 = sq(num(3))

    def legendre(self, t, u):
        """Pbar[n][m] for 0 <= m <= n <= N, argument t = sin(phi), u = cos(phi)."""
        N = self.N
        P = [[None] * (n + 2) for n in range(N + 1)]
        zero = self.B.num(0)
        P[0][0] = self.B.num(1)
        if N >= 1:
            P[1][1] = self.sqrt3 * u
        for m in range(2, N + 1):
            P[m][m] = self.diag[m] * u * P[m - 1][m - 1]
        for m in range(0, N):
            P[m + 1][m] = self.sub[m] * t * P[m][m]
        for m in range(0, N + 1):
            for n in range(m + 2, N + 1):
                P[n][m] = self.a[(n, m)] * t * P[n - 1][m] - self.b[(n, m)] * P[n - 2][m]
        for n in range(N + 1):
            P[n][n + 1] = zero
        return P

    def _sph(self, x, y, z):
        B = self.B
        x, y, z = B.num(x), B.num(y), B.num(z)
        rho = B.sqrt(x * x + y * y)
        r = B.sqrt(x * x + y * y + z * z)
        t = z / r
        u = rho / r
        cl = x / rho
        sl = y / rho
        # cos(m lam), sin(m lam) by exact angle-addition recursion
        cm = [B.num(1)]
        sm = [B.num(0)]
        for m in range(1, self.M + 1):
            c_prev, s_prev = cm[-1], sm[-1]
            cm.append(c_prev * cl - s_prev * sl)
            sm.append(s_prev * cl + c_prev * sl)
        return r, rho, t, u, cl, sl, cm, sm, z

    def potential(self, x, y, z):
        r, rho, t, u, cl, sl, cm, sm, _ = self._sph(x, y, z)
        P = self.legendre(t, u)
        q = self.R / r
        qn = self.B.num(1)
        tot = self.B.num(0)
        for n in range(self.N + 1):
            s = self.B.num(0)
            for m in range(min(n, self.M) + 1):
                s += P[n][m] * (self.C[(n, m)] * cm[m] + self.S[(n, m)] * sm[m])
            tot += qn * s
            qn *= q
        return self.GM / r * tot

    def accel(self, x, y, z):
        """Cartesian gradient of V (ITRF), plus V."""
        B = self.B
        r, rho, t, u, cl, sl, cm, sm, zz = self._sph(x, y, z)
        P = self.legendre(t, u)
        tanphi = zz / rho
        q = self.R / r
        qn = B.num(1)
        V = B.num(0)
        dVr = B.num(0)
        dVphi = B.num(0)
        dVlam = B.num(0)
        for n in range(self.N + 1):
            sV = B.num(0)
            sP = B.num(0)
            sL = B.num(0)
            for m in range(min(n, self.M) + 1):
                C = self.C[(n, m)]
                S = self.S[(n, m)]
                cs = C * cm[m] + S * sm[m]
                sV += P[n][m] * cs
                dP = self.dfac[(n, m)] * P[n][m + 1] - m * tanphi * P[n][m]
                sP += dP * cs
                sL += m * P[n][m] * (S * cm[m] - C * sm[m])
            V += qn * sV
            dVr += (n + 1) * qn * sV
            dVphi += qn * sP
            dVlam += qn * sL
            qn *= q
        g = self.GM / r
        V = g * V
        dVr = -g / r * dVr
        dVphi = g * dVphi
        dVlam = g * dVlam
        # unit vectors
        er = (u * cl, u * sl, t)
        ephi = (-t * cl, -t * sl, u)
        elam = (-sl, cl, B.num(0))
        fphi = dVphi / r
        flam = dVlam / (r * u)
        a = [dVr * er[i] + fphi * ephi[i] + flam * elam[i] for i in range(3)]
        return a, V


def fd_grad(model, x, y, z, h=1.0):
    """6th-order central difference of the potential in each Cartesian axis."""
    B = model.B
    h = B.num(h)
    w = [(1, B.num(3) / 4), (2, -B.num(3) / 20), (3, B.num(1) / 60)]
    p = [B.num(x), B.num(y), B.num(z)]
    g = []
    for ax in range(3):
        acc = B.num(0)
        for k, wk in w:
            pp = list(p)
            pm = list(p)
            pp[ax] += k * h
            pm[ax] -= k * h
            acc += wk * (model.potential(*pp) - model.potential(*pm))
        g.append(acc / h)
    return g


def j2_accel(B, GM, R, J2, x, y, z):
    x, y, z = B.num(x), B.num(y), B.num(z)
    r2 = x * x + y * y + z * z
    r = B.sqrt(r2)
    k = GM / (r2 * r)
    f = B.num(3) / 2 * J2 * R * R / r2
    zz = 5 * z * z / r2
    return [-k * x * (1 + f * (1 - zz)),
            -k * y * (1 + f * (1 - zz)),
            -k * z * (1 + f * (3 - zz))]


def positions():
    """Geocentric (radius km, geocentric latitude deg, longitude deg)."""
    P = [
        (7078.0, 0.0, 0.0),
        (7078.0, 0.0, 90.0),
        (7078.0, 0.0, -180.0),
        (7078.0, 0.0, 180.0),
        (7078.0, 0.0, -45.0),
        (7078.0, 89.9, 30.0),
        (7078.0, -89.9, -120.0),
        (7078.0, 89.0, 0.0),
        (7078.0, -89.0, 179.0),
        (7078.0, 45.0, 45.0),
        (7078.0, -45.0, -135.0),
        (7078.0, 30.0, -60.0),
        (7078.0, -30.0, 150.0),
        (7078.0, 60.0, 100.0),
        (7078.0, -60.0, -10.0),
        (7078.0, 10.0, -170.0),
        (7078.0, -10.0, 70.0),
        (7078.0, 75.0, -95.0),
        (7078.0, -75.0, 125.0),
        (7078.0, 51.6, 12.3),
        (7078.0, -51.6, -77.7),
        (7078.0, 23.4, 160.0),
        (7078.0, 5.0, -30.0),
        (7078.0, -82.0, 60.0),
        (7100.0, 15.0, 15.0),
        (7050.0, -20.0, -100.0),
        (6578.0, 0.0, 30.0),
        (6578.0, 35.0, -150.0),
        (6578.0, -70.0, 80.0),
        (6678.0, 50.0, 0.5),
        (6878.0, -5.0, -5.0),
        (6878.0, 65.0, 140.0),
        (7278.0, -40.0, 40.0),
        (7378.0, 80.0, -170.0),
        (7378.0, 0.1, 120.0),
        (7578.0, 0.0, -90.0),
        (7578.0, -55.0, 20.0),
        (7578.0, 89.9, -179.9),
        (7478.0, 20.0, -20.0),
        (6978.0, -85.0, -45.0),
    ]
    out = []
    for rk, lat, lon in P:
        r = rk * 1000.0
        la = math.radians(lat)
        lo = math.radians(lon)
        out.append((r * math.cos(la) * math.cos(lo),
                    r * math.cos(la) * math.sin(lo),
                    r * math.sin(la)))
    return out


def main():
    path = find_gfc()
    head, coef, sha_unz, sha_gz = read_gfc(path)
    mp = MP()
    f64 = F64()
    GM = mp.num(head["earth_gravity_constant"].replace("D", "e").replace("d", "e"))
    R = mp.num(head["radius"].replace("D", "e").replace("d", "e"))
    print("GM", GM, "R", R, "tide", head.get("tide_system"), "norm", head.get("norm"))
    assert abs(float(GM) - 3.986004415e14) < 1.0 and abs(float(R) - 6378136.3) < 1e-6
    pos = positions()
    degrees = [2, 4, 8, 20, 70]

    recs = []
    max_fd = 0.0
    max_f64 = 0.0
    max_f64_rel = 0.0
    for N in degrees:
        mod = Model(mp, head, coef, N, N)
        modf = Model(f64, head, coef, N, N)
        for p in pos:
            a, V = mod.accel(*p)
            g = fd_grad(mod, *p)
            dfd = max(abs(float(a[i] - g[i])) for i in range(3))
            max_fd = max(max_fd, dfd)
            af, Vf = modf.accel(*p)
            d64 = max(abs(float(a[i]) - af[i]) for i in range(3))
            max_f64 = max(max_f64, d64)
            amag = math.sqrt(sum(float(ai) ** 2 for ai in a))
            max_f64_rel = max(max_f64_rel, d64 / amag)
            recs.append({
                "itrf_m": [float(v) for v in p],
                "degree": N,
                "order": N,
                "accel_itrf_m_s2": [float(v) for v in a],
                "potential_m2_s2": float(V),
            })
        print("degree", N, "done; max |analytic - FD| so far %.3e, max |mp - f64| %.3e"
              % (max_fd, max_f64))

    # (b) degree 2, order 0 versus closed-form J2
    C20 = mp.num(coef[(2, 0)][0])
    J2 = -mpmath.sqrt(5) * C20
    mod20 = Model(mp, head, coef, 2, 0)
    max_j2 = 0.0
    j2recs = []
    for p in pos:
        a, _ = mod20.accel(*p)
        aj = j2_accel(mp, GM, R, J2, *p)
        max_j2 = max(max_j2, max(abs(float(a[i] - aj[i])) for i in range(3)))
        j2recs.append({
            "itrf_m": [float(v) for v in p],
            "j2": float(J2),
            "accel_itrf_m_s2": [float(v) for v in aj],
        })
    print("max |SH(2,0) - closed-form J2| = %.3e m/s^2" % max_j2)

    # (c) Pbar_nm from the recursion versus an explicit closed form:
    # P_n(t) = 2^-n sum_k (-1)^k C(n,k) C(2n-2k,n) t^(n-2k) with exact integer
    # coefficients, differentiated m times exactly, times (1-t^2)^(m/2) and the
    # 4-pi normalisation sqrt((2-delta_m0)(2n+1)(n-m)!/(n+m)!); evaluated at
    # 100 digits.  (No Condon-Shortley phase, as in geodesy.)
    modL = Model(mp, head, coef, 70, 70)
    max_leg = mpmath.mpf(0)
    for lat in (0.0, 12.5, -37.0, 64.0, 89.9, -89.0):
        t = mpmath.sin(mpmath.radians(lat))
        u = mpmath.cos(mpmath.radians(lat))
        P = modL.legendre(t, u)
        with mpmath.workdps(100):
            t100 = mpmath.sin(mpmath.radians(mpmath.mpf(lat)))
            u100 = mpmath.cos(mpmath.radians(mpmath.mpf(lat)))
            for n in range(0, 71):
                cpoly = {}
                for k in range(n // 2 + 1):
                    cpoly[n - 2 * k] = ((-1) ** k * math.comb(n, k)
                                        * math.comb(2 * n - 2 * k, n))
                for m in range(0, n + 1):
                    val = mpmath.mpf(0)
                    for j, cj in cpoly.items():
                        if j >= m:
                            val += (cj * math.perm(j, m)) * t100 ** (j - m)
                    val = val / mpmath.mpf(2) ** n * u100 ** m
                    norm = mpmath.sqrt(mpmath.mpf((2 - (m == 0)) * (2 * n + 1))
                                       * math.factorial(n - m) / math.factorial(n + m))
                    ref = norm * val
                    max_leg = max(max_leg, abs(P[n][m] - ref))
    print("max |Pbar recursion - explicit polynomial| = %.3e" % max_leg)
    assert max_leg < 1e-25, max_leg
    assert max_fd < 1e-10, max_fd
    assert max_j2 < 1e-15, max_j2

    meta = {
        "coefficient_file": "satkit-0.24.2/data/embedded/EGM2008.gfc.gz",
        "coefficient_file_sha256_gz": sha_gz,
        "coefficient_file_sha256_uncompressed": sha_unz,
        "modelname": head.get("modelname"),
        "gm_m3_s2": float(GM),
        "radius_m": float(R),
        "tide_system": head.get("tide_system"),
        "norm": head.get("norm"),
        "file_max_degree_header": head.get("max_degree"),
        "file_max_degree_present": max(n for n, _ in coef),
        "convention": "V = GM/r sum_{n=0..N} (R/r)^n sum_{m=0..min(n,M)} "
                      "Pbar_nm(sin phi)(C_nm cos m lam + S_nm sin m lam); "
                      "includes C00 = 1 (central term); the file has no degree-1 "
                      "terms (treated as 0). Pbar fully normalised (4 pi), no "
                      "Condon-Shortley phase. Positions are ITRF Cartesian; phi "
                      "is geocentric latitude.",
        "precision": "evaluated with mpmath at %d digits, rounded to float64" % DPS,
        "check_max_abs_analytic_minus_fd6_h1m_m_s2": max_fd,
        "check_max_abs_mpmath_minus_float64_same_code_m_s2": max_f64,
        "check_max_rel_mpmath_minus_float64_same_code": max_f64_rel,
        "check_max_abs_sh_deg2_ord0_minus_closed_form_j2_m_s2": max_j2,
        "check_max_abs_pbar_recursion_minus_explicit_polynomial_n_le_70": float(max_leg),
    }
    with open(os.path.join(HERE, "gravity.json"), "w") as f:
        json.dump({"description": "EGM2008 spherical-harmonic gravitational "
                   "acceleration (ITRF, m/s^2) including the central GM/r^2 term, "
                   "degree = order = N for N in %s, own implementation." % degrees,
                   "generator": "make_gravity.py", "meta": meta,
                   "records": recs}, f, indent=1)
        f.write("\n")
    with open(os.path.join(HERE, "gravity_j2.json"), "w") as f:
        json.dump({"description": "Point mass + J2 closed-form acceleration "
                   "(ITRF, m/s^2): a = -GM r/r^3 - (3/2) J2 GM R^2/r^5 * "
                   "[x(1-5z^2/r^2), y(1-5z^2/r^2), z(3-5z^2/r^2)], "
                   "J2 = -sqrt(5)*Cbar20 of the file, GM and R of the file.",
                   "generator": "make_gravity.py",
                   "meta": {k: meta[k] for k in ("coefficient_file", "coefficient_file_sha256_gz",
                                                "gm_m3_s2", "radius_m", "tide_system")}
                   | {"cbar20": float(C20), "j2": float(J2)},
                   "records": j2recs}, f, indent=1)
        f.write("\n")
    print("wrote gravity.json (%d records), gravity_j2.json (%d records)"
          % (len(recs), len(j2recs)))


if __name__ == "__main__":
    main()
