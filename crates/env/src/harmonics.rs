//! EGM2008's field as satkit's `Gravity::accel` computes it (Montenbruck & Gill Eqs.
//! 3.29–3.33: the recursion of V and W, then the sums of Eq. 3.33), bit for bit, from
//! tables of only the degree in use.
//!
//! satkit builds, at start-up, two 74 × 74 divisor matrices on the stack and the whole
//! coefficient matrix, some 130 KB that a process then touches page by page (about 0.3 ms
//! of a one-hour run, most of it page faults). Here a degree's coefficients are read
//! straight from the stored bytes and its divisors computed as satkit's parser computes
//! them, a few hundred numbers for the presets' degree 8. The arithmetic is satkit's,
//! operation for operation, fused multiply-adds where it fuses them (on a CPU without FMA
//! they are computed, correctly rounded, by `f64::mul_add`: the same numbers), and
//! `tests/embedded_tables.rs` checks the result against satkit's bit for bit at every
//! degree 2–70, at orders 0, 1, half the degree and the degree, on points at three radii.

use crate::gravity::MAX_GRAVITY_DEGREE;
use nalgebra::Vector3;
use std::sync::OnceLock;

/// satkit's parse of its `EGM2008.gfc`, laid out as [`crate::gravity::StoredGravity`]
/// describes.
const STORED: &[u8] = include_bytes!("../data/egm2008-satkit.bin");

/// Position of (n, m), m ≤ n, in a triangle stored row by row.
const fn at(n: usize, m: usize) -> usize {
    n * (n + 1) / 2 + m
}

/// The presets' degree and order, compiled with its loops unrolled.
const PRESET_DEGREE: usize = crate::gravity::DEFAULT_GRAVITY_DEGREE;
/// Triangles of V and W to n = 15 (fields of degree up to 14).
const SHORT: usize = at(16, 0);
/// Triangles for every degree.
const LONG: usize = at(MAX_GRAVITY_DEGREE + 2, 0);

/// The numbers Eq. 3.33 needs at one degree N: GM and radius, C and S for n ≤ N (satkit's
/// unnormalised values), and the recursion's divisors for n ≤ N + 1, in triangles.
struct Harmonics {
    gm_m3_s2: f64,
    radius_m: f64,
    cosine: Vec<f64>,
    sine: Vec<f64>,
    /// (2n − 1)/(n − m), and 2m − 1 on the diagonal (0 at (0, 0), never read).
    divisor: Vec<f64>,
    /// (n + m − 1)/(n − m) for n ≥ m + 2, else 0.
    divisor2: Vec<f64>,
}

/// The stored number at `index` (GM, radius, then the 74 × 74 coefficients row by row).
fn stored_number(index: usize) -> f64 {
    let start = 12 + 8 * index;
    f64::from_le_bytes(STORED[start..start + 8].try_into().unwrap())
}

/// satkit's coefficient matrix entry (row, column): C_nm at (n, m), S_nm at (m − 1, n).
fn stored_coefficient(row: usize, column: usize) -> f64 {
    let columns = u32::from_le_bytes(STORED[4..8].try_into().unwrap()) as usize;
    stored_number(2 + row * columns + column)
}

impl Harmonics {
    fn of_degree(degree: usize) -> Self {
        let triangle = |rows: usize, entry: &dyn Fn(usize, usize) -> f64| -> Vec<f64> {
            (0..rows)
                .flat_map(|n| (0..=n).map(move |m| (n, m)))
                .map(|(n, m)| entry(n, m))
                .collect()
        };
        Self {
            gm_m3_s2: stored_number(0),
            radius_m: stored_number(1),
            cosine: triangle(degree + 1, &|n, m| stored_coefficient(n, m)),
            sine: triangle(degree + 1, &|n, m| {
                if m == 0 {
                    0.0
                } else {
                    stored_coefficient(m - 1, n)
                }
            }),
            divisor: triangle(degree + 2, &|n, m| match n - m {
                0 if m == 0 => 0.0,
                0 => (2 * m - 1) as f64,
                k => (2 * n - 1) as f64 / k as f64,
            }),
            divisor2: triangle(degree + 2, &|n, m| {
                if n >= m + 2 {
                    (n + m - 1) as f64 / (n - m) as f64
                } else {
                    0.0
                }
            }),
        }
    }
}

/// The tables of `degree`, built on first use.
fn harmonics(degree: usize) -> &'static Harmonics {
    static TABLES: [OnceLock<Harmonics>; MAX_GRAVITY_DEGREE + 1] =
        [const { OnceLock::new() }; MAX_GRAVITY_DEGREE + 1];
    TABLES[degree].get_or_init(|| Harmonics::of_degree(degree))
}

/// satkit's `Gravity::accel(r, degree, order)`: the acceleration of EGM2008 to `degree`
/// and `order` (≤ degree, 2 ≤ degree ≤ 70) at an ITRF position, m/s², central term
/// included.
pub(crate) fn acceleration_itrf(
    degree: usize,
    order: usize,
    r_itrf_m: &Vector3<f64>,
) -> Vector3<f64> {
    let h = harmonics(degree);
    if degree == PRESET_DEGREE && order == PRESET_DEGREE {
        with_fma_if_any::<PRESET_DEGREE, { at(PRESET_DEGREE + 2, 0) }>(h, degree, order, r_itrf_m)
    } else if at(degree + 2, 0) <= SHORT {
        with_fma_if_any::<0, SHORT>(h, degree, order, r_itrf_m)
    } else {
        with_fma_if_any::<0, LONG>(h, degree, order, r_itrf_m)
    }
}

/// [`field`] compiled for FMA where the CPU has it, as satkit dispatches.
fn with_fma_if_any<const D: usize, const T: usize>(
    h: &Harmonics,
    degree: usize,
    order: usize,
    r: &Vector3<f64>,
) -> Vector3<f64> {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("fma") {
        // SAFETY: `field_with_fma` needs the FMA instructions, which this CPU has.
        return unsafe { field_with_fma::<D, T>(h, degree, order, r) };
    }
    field::<D, T>(h, degree, order, r)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "fma")]
unsafe fn field_with_fma<const D: usize, const T: usize>(
    h: &Harmonics,
    degree: usize,
    order: usize,
    r: &Vector3<f64>,
) -> Vector3<f64> {
    field::<D, T>(h, degree, order, r)
}

/// Eqs. 3.29–3.33 in satkit's order of operations, with V and W in triangles of `T`
/// entries (degrees to `degree` + 1, orders to `order` + 1: all that Eq. 3.33 reads), at
/// degree and order `D` if not 0 (for the compiler to unroll the loops), else `degree` and
/// `order`.
#[inline(always)]
fn field<const D: usize, const T: usize>(
    h: &Harmonics,
    degree: usize,
    order: usize,
    r: &Vector3<f64>,
) -> Vector3<f64> {
    // D ≠ 0 only for the presets' degree and order.
    let (degree, order) = if D == 0 {
        (degree, order.min(degree))
    } else {
        (D, D)
    };
    let rsq = (r.x * r.x + r.y * r.y) + r.z * r.z;
    let scale = h.radius_m / rsq;
    let (x, y, z) = (r.x * scale, r.y * scale, r.z * scale);
    let rho = h.radius_m * scale;
    let (mut v, mut w) = ([0.0; T], [0.0; T]);
    // Eqs. 3.29–3.30: each order's diagonal term from the previous one, then down the
    // order, the last two terms carried along.
    let (mut v_diagonal, mut w_diagonal) = (h.radius_m / rsq.sqrt(), 0.0);
    v[0] = v_diagonal;
    for m in 0..=order + 1 {
        if m > 0 {
            let d = h.divisor[at(m, m)];
            v[at(m, m)] = d * x.mul_add(v_diagonal, -(y * w_diagonal));
            w[at(m, m)] = d * x.mul_add(w_diagonal, y * v_diagonal);
            (v_diagonal, w_diagonal) = (v[at(m, m)], w[at(m, m)]);
        }
        if m > degree {
            continue;
        }
        // Entry (n, m) follows (n − 1, m) by n.
        let mut i = at(m + 1, m);
        let d = h.divisor[i] * z;
        let (mut v1, mut w1) = (d * v_diagonal, d * w_diagonal);
        let (mut v2, mut w2) = (v_diagonal, w_diagonal);
        (v[i], w[i]) = (v1, w1);
        for n in m + 2..=degree + 1 {
            i += n;
            let (d, d2) = (h.divisor[i] * z, h.divisor2[i] * rho);
            let (v0, w0) = (d.mul_add(v1, -(d2 * v2)), d.mul_add(w1, -(d2 * w2)));
            (v[i], w[i]) = (v0, w0);
            (v2, w2, v1, w1) = (v1, w1, v0, w0);
        }
    }
    // Eq. 3.33: the zonal terms, then the others order by order; `nm` is (n, m) and `up`
    // is (n + 1, m).
    let (mut ax, mut ay, mut az) = (0.0, 0.0, 0.0);
    let (mut nm, mut up) = (at(0, 0), at(1, 0));
    for n in 0..=degree {
        let c = h.cosine[nm];
        ax -= c * v[up + 1];
        ay -= c * w[up + 1];
        az -= (n + 1) as f64 * c * v[up];
        (nm, up) = (nm + n + 1, up + n + 2);
    }
    for m in 1..=order {
        let (mut nm, mut up) = (at(m, m), at(m + 1, m));
        for n in m..=degree {
            let (c, s) = (h.cosine[nm], h.sine[nm]);
            let f = (n - m + 2) as f64 * (n - m + 1) as f64;
            let (low, high) = (up - 1, up + 1);
            ax += 0.5
                * f.mul_add(
                    c.mul_add(v[low], s * w[low]),
                    (-c).mul_add(v[high], -(s * w[high])),
                );
            ay += 0.5
                * f.mul_add(
                    (-c).mul_add(w[low], s * v[low]),
                    (-c).mul_add(w[high], s * v[high]),
                );
            az -= (n - m + 1) as f64 * c.mul_add(v[up], s * w[up]);
            (nm, up) = (nm + n + 1, up + n + 2);
        }
    }
    let gm = h.gm_m3_s2;
    Vector3::new(
        ax * gm / h.radius_m / h.radius_m,
        ay * gm / h.radius_m / h.radius_m,
        az * gm / h.radius_m / h.radius_m,
    )
}
