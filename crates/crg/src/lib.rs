//! ASAM OpenCRG road surfaces: a reader for the four data representations (LRFI, LDFI, KRBI, KDBI) and the
//! evaluation of the height z(u, v) that a wheel sees.
//!
//! Units: u (along the reference line) and v (across it, left +) in m, heights in m, slopes and banking in m/m.
//!
//! The file is streamed: only the long sections the caller asks for are kept ([`Keep`]), so a wheel track costs
//! memory in proportion to the road's length, not its width. The height is
//! `z(u, v) = grid(u, v) + z_ref(u) + banking(u) · v`: bilinear in the grid of long sections, plus the reference
//! line's height (integrated from its slope, trapezoidal, from `reference_line_start_z`) and its banking, both
//! linear in u between cross sections. `$ROAD_CRG_MODS` scale and offset modifiers are applied; the
//! reference-point modifier's constant z offset is not (see docs/opencrg.md).
mod data;
mod error;
mod header;
mod write;

use std::io::BufRead;
use std::path::Path;

pub use error::{excerpt, CrgError, Refusal, EXCERPT_CHARS};
pub use header::{Channel, Format, Header, Mods, NanMode, MAX_CHANNELS, MAX_ROWS};
pub use write::{write_crg, Grid};

/// Which long sections a read keeps.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Keep {
    /// The two that bracket a wheel track at this v (m): memory ∝ length. A v outside the data is refused.
    Track(f64),
    /// Every long section (for showing the whole surface), at most [`MAX_KEPT_VALUES`] grid values.
    All,
}

/// Most grid values [`Keep::All`] holds (400 MB of f64).
pub const MAX_KEPT_VALUES: usize = 50_000_000;

#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
/// Beyond the data in u. The standard's `border_mode_u` codes: 1 = Zero, 2 = Keep, 3 = Repeat, 4 = Reflect.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BorderMode {
    /// The height at the nearest end (the standard's default).
    Keep,
    /// The data repeated end to end with period `u_end − u_start`.
    Repeat,
    /// The data mirrored at its ends (period twice the length).
    Reflect,
    /// Height 0 beyond the ends.
    Zero,
}

impl BorderMode {
    /// From the standard's `border_mode_u` code; `None` for 0 (no border: an error) and unknown codes.
    pub fn from_standard_code(code: i64) -> Option<BorderMode> {
        match code {
            1 => Some(BorderMode::Zero),
            2 => Some(BorderMode::Keep),
            3 => Some(BorderMode::Repeat),
            4 => Some(BorderMode::Reflect),
            _ => None,
        }
    }
}

/// A read CRG surface: the header and the kept long sections.
#[derive(Clone, Debug)]
pub struct Surface {
    pub header: Header,
    rows: usize,
    /// Index in the file of the first kept long section.
    first_kept: usize,
    /// Grid heights per kept long section, per cross section, m (NaN filled, `scale_z_grid` applied).
    z: Vec<Vec<f64>>,
    /// Reference-line height per cross section, m; empty: `ref_z_const` everywhere.
    ref_z: Vec<f64>,
    ref_z_const: f64,
    /// Banking per cross section, m/m; empty: none.
    banking: Vec<f64>,
}

/// Reads the CRG file at `path` (streamed, once). The error names the file as `path` displays.
pub fn read_path(path: &Path, keep: Keep) -> Result<Surface, CrgError> {
    let name = path.display().to_string();
    let fail = |message: String| CrgError { file: name.clone(), message, refusal: Refusal::File };
    let file = std::fs::File::open(path).map_err(|e| {
        fail(match e.kind() {
            std::io::ErrorKind::NotFound => "does not exist".to_string(),
            std::io::ErrorKind::PermissionDenied => "cannot be read: permission denied".to_string(),
            _ => format!("cannot be opened: {e}"),
        })
    })?;
    if file.metadata().is_ok_and(|m| m.is_dir()) {
        return Err(fail("is a directory, not a file".into()));
    }
    read(&mut std::io::BufReader::with_capacity(1 << 16, file), &name, keep)
}

/// Reads a CRG file from `r`; `name` is the file's name in error messages.
pub fn read(r: &mut impl BufRead, name: &str, keep: Keep) -> Result<Surface, CrgError> {
    let fail = |message: String| CrgError { file: name.to_string(), message, refusal: Refusal::File };
    let header = header::read_header(r).map_err(fail)?;
    let sections: Vec<usize> =
        (0..header.channels.len()).filter(|&c| matches!(header.channels[c], Channel::Section(_))).collect();
    let vs = &header.section_v;
    let n = vs.len();
    let (first_kept, kept) = match keep {
        Keep::All => (0, n),
        Keep::Track(v) => {
            if !(v >= vs[0] && v <= vs[n - 1]) {
                let (v_min, v_max) = (vs[0], vs[n - 1]);
                return Err(CrgError {
                    refusal: Refusal::TrackOutside { v, v_min, v_max },
                    ..fail(format!("the track at v = {v} m lies outside the data in v ({v_min} … {v_max} m)"))
                });
            }
            let i = vs.partition_point(|&x| x <= v).saturating_sub(1).min(n.saturating_sub(2));
            (i, n.min(2))
        }
    };
    if let (Keep::All, Some(rows)) = (keep, header.rows) {
        if rows.saturating_mul(n) > MAX_KEPT_VALUES {
            return Err(fail(format!("has {rows} × {n} grid values, more than the {MAX_KEPT_VALUES} kept whole")));
        }
    }
    let channel = |kind: Channel| header.channels.iter().position(|&c| c == kind);
    let (ref_z_col, slope_col, bank_col) = (channel(Channel::RefZ), channel(Channel::Slope), channel(Channel::Banking));
    let capacity = header.rows.unwrap_or(1024).min(1 << 20);
    let mut z: Vec<Vec<f64>> = (0..kept).map(|_| Vec::with_capacity(capacity)).collect();
    let mut ref_line: Vec<f64> = Vec::new();
    let mut banking: Vec<f64> = Vec::new();
    let mut cross = vec![0.0; n];
    let mods = header.mods.clone();
    let du = header.increment;
    let u0 = header.start_u;
    // Without a $ROAD_CRG_MODS block the standard's default modifiers apply: z at the reference point (first u,
    // v = 0 or the nearest v inside the data) becomes 0.
    let default_refpoint = !header.mods_block;
    let refpoint_v = 0.0f64.clamp(vs[0], vs[n - 1]);
    let mut refpoint_grid = 0.0;
    let rows = data::read_rows(r, &header, |row, values| {
        let u = u0 + du * row as f64;
        for (x, &c) in cross.iter_mut().zip(&sections) {
            *x = values[c];
        }
        fill_nan(&mut cross, &mods).map_err(|m| format!("cross section {} (u = {u} m) {m}", row + 1))?;
        for (k, col) in z.iter_mut().enumerate() {
            let x = cross[first_kept + k];
            if x.is_nan() {
                return Err(format!(
                    "cross section {} (u = {u} m) has NaN at v = {} m and grid_nan_mode = 0 keeps it",
                    row + 1,
                    vs[first_kept + k]
                ));
            }
            col.push(x * mods.scale_z_grid);
        }
        if keep == Keep::All && (row + 1).saturating_mul(n) > MAX_KEPT_VALUES {
            return Err(format!("has more than the {MAX_KEPT_VALUES} grid values kept whole"));
        }
        for (col, out, what) in
            [(ref_z_col.or(slope_col), &mut ref_line, "reference line"), (bank_col, &mut banking, "banking")]
        {
            if let Some(c) = col {
                let x = values[c];
                // a slope belongs to the segment before its cross section: the first one is unused
                let unused = row == 0 && ref_z_col.is_none() && what == "reference line";
                if x.is_nan() && !unused {
                    return Err(format!("cross section {} (u = {u} m): the {what} channel is NaN", row + 1));
                }
                out.push(x);
            }
        }
        if row == 0 && default_refpoint {
            refpoint_grid = bilinear_v(&cross, vs, refpoint_v) * mods.scale_z_grid;
        }
        Ok(())
    })
    .map_err(fail)?;
    if rows == 0 {
        return Err(fail("has no cross sections".into()));
    }
    let length = du * (rows - 1) as f64;
    let z0 = header.start_z + mods.refline_offset_z;
    let along = |start: Option<f64>, end: Option<f64>, k: usize| {
        let (a, b) = (start.unwrap_or(0.0), end.or(start).unwrap_or(0.0));
        if rows == 1 {
            a
        } else {
            a + (b - a) * (k as f64 / (rows - 1) as f64)
        }
    };
    let (ref_z, ref_z_const) = if ref_z_col.is_some() {
        (ref_line.iter().map(|&x| x + mods.refline_offset_z).collect(), 0.0)
    } else {
        let slope: Vec<f64> = if slope_col.is_some() {
            ref_line.iter().map(|&s| s * mods.scale_slope).collect()
        } else if header.start_slope.is_some() || header.end_slope.is_some() {
            (0..rows).map(|k| along(header.start_slope, header.end_slope, k) * mods.scale_slope).collect()
        } else if let (Some(end_z), true) = (header.end_z, length > 0.0) {
            vec![(end_z - header.start_z) / length * mods.scale_slope; rows]
        } else {
            Vec::new()
        };
        if slope.is_empty() || slope.iter().all(|&s| s == 0.0) {
            (Vec::new(), z0)
        } else {
            let mut zr = Vec::with_capacity(rows);
            let mut h = z0;
            zr.push(h);
            for k in 1..rows {
                // a channel gives each segment's slope at its end; start/end values are integrated exactly
                h += if slope_col.is_some() { slope[k] * du } else { 0.5 * (slope[k - 1] + slope[k]) * du };
                zr.push(h);
            }
            (zr, 0.0)
        }
    };
    let banking: Vec<f64> = if bank_col.is_some() {
        banking.iter().map(|&b| b * mods.scale_banking).collect()
    } else if header.start_banking.is_some() || header.end_banking.is_some() {
        (0..rows).map(|k| along(header.start_banking, header.end_banking, k) * mods.scale_banking).collect()
    } else {
        Vec::new()
    };
    let banking = if banking.iter().all(|&b| b == 0.0) { Vec::new() } else { banking };
    let (mut ref_z, mut ref_z_const) = (ref_z, ref_z_const);
    if default_refpoint {
        let at_ref = refpoint_grid
            + ref_z.first().copied().unwrap_or(ref_z_const)
            + banking.first().map_or(0.0, |b| b * refpoint_v);
        ref_z.iter_mut().for_each(|z| *z -= at_ref);
        ref_z_const -= at_ref;
    }
    Ok(Surface { header, rows, first_kept, z, ref_z, ref_z_const, banking })
}

/// The grid of one cross section at `v` (inside `vs`), linear between long sections.
fn bilinear_v(cross: &[f64], vs: &[f64], v: f64) -> f64 {
    if vs.len() == 1 {
        return cross[0];
    }
    let k = vs.partition_point(|&x| x <= v).saturating_sub(1).min(vs.len() - 2);
    let s = (v - vs[k]) / (vs[k + 1] - vs[k]);
    cross[k] + s * (cross[k + 1] - cross[k])
}

/// NaN grid values of one cross section, as `grid_nan_mode` says; an all-NaN cross section is an error.
fn fill_nan(cross: &mut [f64], mods: &Mods) -> Result<(), String> {
    if !cross.iter().any(|x| x.is_nan()) {
        return Ok(());
    }
    if cross.iter().all(|x| x.is_nan()) {
        return Err("has no valid height (all NaN)".into());
    }
    match mods.nan_mode {
        NanMode::Keep => {}
        NanMode::Zero => cross.iter_mut().filter(|x| x.is_nan()).for_each(|x| *x = mods.nan_offset),
        NanMode::Nearest => {
            let valid: Vec<usize> = (0..cross.len()).filter(|&j| !cross[j].is_nan()).collect();
            for j in 0..cross.len() {
                if cross[j].is_nan() {
                    // the nearest valid index; at equal distance the one to the right (lower v)
                    let p = valid.partition_point(|&i| i < j);
                    let right = p.checked_sub(1).map(|p| valid[p]);
                    let left = valid.get(p).copied();
                    let src = match (right, left) {
                        (Some(r), Some(l)) => {
                            if j - r <= l - j {
                                r
                            } else {
                                l
                            }
                        }
                        (Some(r), None) => r,
                        (None, Some(l)) => l,
                        (None, None) => unreachable!("a valid value exists"),
                    };
                    cross[j] = cross[src] + mods.nan_offset;
                }
            }
        }
    }
    Ok(())
}

impl Surface {
    /// Cross sections (rows) in the data.
    pub fn rows(&self) -> usize {
        self.rows
    }

    /// First and last u of the data, m.
    pub fn u_range(&self) -> (f64, f64) {
        let h = &self.header;
        (h.start_u, h.start_u + h.increment * (self.rows - 1) as f64)
    }

    /// v of the kept long sections, m, ascending.
    pub fn kept_v(&self) -> &[f64] {
        &self.header.section_v[self.first_kept..self.first_kept + self.z.len()]
    }

    /// The grid value (NaN filled, scaled) of cross section `row` in kept long section `k`, m.
    pub fn grid(&self, row: usize, k: usize) -> f64 {
        self.z[k][row]
    }

    /// f64 values held for the grid and the reference line: the memory the surface keeps, ÷ 8 bytes.
    pub fn kept_values(&self) -> usize {
        self.z.iter().map(Vec::len).sum::<usize>() + self.ref_z.len() + self.banking.len()
    }

    /// Height at grid row `row` and lateral position `v` (inside the kept long sections), m.
    fn row_height(&self, row: usize, k: usize, s: f64, v: f64) -> f64 {
        let z =
            if self.z.len() == 1 { self.z[0][row] } else { self.z[k][row] + s * (self.z[k + 1][row] - self.z[k][row]) };
        let r = if self.ref_z.is_empty() { self.ref_z_const } else { self.ref_z[row] };
        let b = if self.banking.is_empty() { 0.0 } else { self.banking[row] * v };
        z + r + b
    }

    /// Where `v` lies among the kept long sections: (section index, fraction), or `None` outside them.
    fn locate_v(&self, v: f64) -> Option<(usize, f64)> {
        let vs = self.kept_v();
        if !(v >= vs[0] && v <= vs[vs.len() - 1]) {
            return None;
        }
        if vs.len() == 1 {
            return Some((0, 0.0));
        }
        let k = vs.partition_point(|&x| x <= v).saturating_sub(1).min(vs.len() - 2);
        Some((k, (v - vs[k]) / (vs[k + 1] - vs[k])))
    }

    /// z(u, v), m, with `border` beyond the data in u; `None` when v lies outside the kept long sections.
    pub fn height(&self, u: f64, v: f64, border: BorderMode) -> Option<f64> {
        let (k, s) = self.locate_v(v)?;
        let (u0, du) = (self.header.start_u, self.header.increment);
        let Some(u) = map_u(u, u0, self.u_range().1, border, &mut Cursor::default()) else { return Some(0.0) };
        Some(interpolate_rows(u, u0, du, self.rows, |row| self.row_height(row, k, s, v)))
    }

    /// The heights along the track at `v`, precomputed per cross section: what a wheel driving at constant v
    /// needs, 8 bytes a cross section. `None` when v lies outside the kept long sections.
    pub fn track(&self, v: f64) -> Option<Track> {
        let (k, s) = self.locate_v(v)?;
        let heights = (0..self.rows).map(|row| self.row_height(row, k, s, v)).collect();
        Some(Track { u0: self.header.start_u, du: self.header.increment, heights })
    }
}

/// The heights along one wheel track: linear in u between cross sections (equal to [`Surface::height`] bit for
/// bit).
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Track {
    u0: f64,
    du: f64,
    heights: Vec<f64>,
}

impl Track {
    /// First and last u, m.
    #[inline]
    pub fn u_range(&self) -> (f64, f64) {
        (self.u0, self.u0 + self.du * whole(self.heights.len() - 1))
    }

    /// The u increment, m.
    pub fn increment(&self) -> f64 {
        self.du
    }

    /// The height at each cross section, m.
    pub fn heights(&self) -> &[f64] {
        &self.heights
    }

    /// z(u), m, with `border` beyond the data.
    #[inline]
    pub fn height(&self, u: f64, border: BorderMode) -> f64 {
        self.height_near(u, border, &mut Cursor::default())
    }

    /// z(u), m, as [`Track::height`] bit for bit, for a wheel that `cursor` follows: a lookup in the border period
    /// of the one before skips the remainder's division and exact product.
    #[inline]
    pub fn height_near(&self, u: f64, border: BorderMode, cursor: &mut Cursor) -> f64 {
        match map_u(u, self.u0, self.u_range().1, border, cursor) {
            Some(u) => interpolate_u(u, self.u0, self.du, &self.heights),
            None => 0.0,
        }
    }
}

/// Where a wheel was beyond the data at its last lookup: n · period = hi + lo exactly, for the period (Repeat:
/// the data's length, Reflect: twice it) whose n-th repetition held it. Any cursor, even a stale one, gives the
/// same heights; a good one only saves work. The default holds nothing.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Cursor {
    period: f64,
    hi: f64,
    lo: f64,
}

impl Default for Cursor {
    fn default() -> Self {
        Cursor { period: f64::NAN, hi: f64::NAN, lo: f64::NAN }
    }
}

/// u moved into [u0, u1] by the border mode; `None`: height 0 (Zero beyond the data).
#[inline]
fn map_u(u: f64, u0: f64, u1: f64, border: BorderMode, cursor: &mut Cursor) -> Option<f64> {
    if u >= u0 && u <= u1 {
        return Some(u);
    }
    let length = u1 - u0;
    match border {
        BorderMode::Keep => Some(u.clamp(u0, u1)),
        BorderMode::Zero => None,
        _ if length <= 0.0 || !u.is_finite() => Some(u.clamp(u0, u1)),
        BorderMode::Repeat => Some(u0 + remainder_near(u - u0, length, cursor)),
        BorderMode::Reflect => {
            let x = remainder_near(u - u0, 2.0 * length, cursor);
            Some(u0 + if x > length { 2.0 * length - x } else { x })
        }
    }
}

/// `x.rem_euclid(length)` (`length` > 0) bit for bit, for x ≥ 0 without the slow exact-remainder loop: the
/// remainder x − n·length is representable, so computing it from n·length split exactly (Dekker) is exact.
#[inline]
pub fn remainder(x: f64, length: f64) -> f64 {
    remainder_near(x, length, &mut Cursor::default())
}

/// [`remainder`] (so `x.rem_euclid(period)`) bit for bit, first tried with the cursor's n: x − hi − lo in
/// [0, period) proves that n is x's and the result exact (x − hi is then exact by Sterbenz; out of Sterbenz's range
/// the result falls outside [0, period)). Otherwise computed anew, and the cursor keeps the new n.
#[inline]
pub fn remainder_near(x: f64, period: f64, cursor: &mut Cursor) -> f64 {
    if cursor.period == period {
        let r = (x - cursor.hi) - cursor.lo;
        if r >= 0.0 && r < period {
            return r;
        }
    }
    remainder_anew(x, period, cursor)
}

/// [`remainder`] from the rounded quotient; leaves in `cursor` the n it used (or nothing, for `rem_euclid`'s cases).
#[inline(never)]
fn remainder_anew(x: f64, length: f64, cursor: &mut Cursor) -> f64 {
    let q = x / length;
    if !(x >= 0.0 && q < (1u64 << 52) as f64) {
        *cursor = Cursor::default();
        return x.rem_euclid(length);
    }
    // q.floor() for 0 ≤ q < 2^52 (−0 becomes +0, which leaves x − 0 = x, as rem_euclid does), without libm's call
    let n = q as i64 as f64;
    let (hi, lo) = two_product(n, length);
    *cursor = Cursor { period: length, hi, lo };
    // x − hi is exact (Sterbenz), and so is the true remainder; n may be one off from the rounded quotient
    let r = (x - hi) - lo;
    if r < 0.0 {
        r + length
    } else if r >= length {
        r - length
    } else {
        r
    }
}

/// a·b = hi + lo exactly (Dekker's product with Veltkamp's split; no overflow for the magnitudes of a road).
#[inline]
fn two_product(a: f64, b: f64) -> (f64, f64) {
    let split = |x: f64| {
        let c = 134_217_729.0 * x; // 2^27 + 1
        let high = c - (c - x);
        (high, x - high)
    };
    let hi = a * b;
    let ((ah, al), (bh, bl)) = (split(a), split(b));
    (hi, ((ah * bh - hi) + ah * bl + al * bh) + al * bl)
}

/// Linear interpolation in u between the heights at the rows around `u` (inside the data).
#[inline]
fn interpolate_u(u: f64, u0: f64, du: f64, heights: &[f64]) -> f64 {
    interpolate_rows(u, u0, du, heights.len(), |row| heights[row])
}

/// Linear interpolation in u between the rows around `u` (inside the data), each row's value from `at`.
#[inline]
fn interpolate_rows(u: f64, u0: f64, du: f64, rows: usize, at: impl Fn(usize) -> f64) -> f64 {
    if rows == 1 {
        return at(0);
    }
    let t = ((u - u0) / du).max(0.0);
    // min(floor(t), rows − 2) without libm's floor: t ≥ 0 (max maps NaN to 0) and rows − 2 is whole
    let k = t.min(whole(rows - 2)) as i64;
    let f = t - k as f64;
    let k = k as usize;
    let (a, b) = (at(k), at(k + 1));
    a + f * (b - a)
}

/// A row count as f64, exactly (rows ≤ [`MAX_ROWS`]), by the signed conversion: one instruction on x86-64.
#[inline]
fn whole(rows: usize) -> f64 {
    rows as i64 as f64
}
