//! A block of w on a smooth generated road by the tangent map ([`tangent_map`]): the Spectral road of one
//! sub-band (contact points at k per cell of its Catmull-Rom cubics) and the Harmonic road (contact points on a
//! grid of its own spacing). Where the road bends more than the map allows ([`contact_spacing`]), or the cam's
//! shape gives no table, there is no such block and the caller samples the profile for the general envelope.
use super::harmonic::Harmonic;
use super::spectral::Spectral;
use super::w_block::Grid;
use super::Source;
use crate::ride::tyre::smooth::{contact_spacing_below, grid_spacing, TangentMap};
use crate::ride::tyre::{contact_spacing, tangent_map, Cam, TangentTable};

/// Most contact points per cell of the Spectral road (beyond, the general envelope is cheaper).
const MAX_PER_CELL: f64 = 64.0;

/// Block `[y0, y1]` of w by the tangent map, if it holds there.
pub(super) fn smooth_block(source: &mut Source, cam: &Cam, table: &TangentTable, y0: f64, y1: f64) -> Option<Grid> {
    match source {
        Source::Spectral(s) => spectral_block(s, cam, table, y0, y1),
        Source::Harmonic(h) => harmonic_block(h, cam, table, y0, y1),
        _ => None,
    }
}

fn spectral_block(road: &mut Spectral, cam: &Cam, table: &TangentTable, y0: f64, y1: f64) -> Option<Grid> {
    // The cells under the cam's window at every point of the block and at the points just outside it (ΔY ≤ 1.5 dx).
    let dx = road.single_band_dx()?;
    let cells = road.cells(y0 - cam.a - 2.0 * dx, y1 + cam.a + 2.0 * dx)?;
    // The map holds where the block bends less than κ/2; each cell takes the points its own bend needs.
    let bend = cells.curvature_bound();
    let spacing = contact_spacing(bend, cam)?;
    if dx / spacing > MAX_PER_CELL {
        return None;
    }
    let n = nodes(y0, y1, bend, cam)?;
    let kappa = cam.min_curvature();
    // ⌈dx/spacing⌉ as `as usize + 1` (no libm ceil on the baseline target): at most one more point.
    let per_cell = |m: f64| contact_spacing_below(m, kappa).map_or(1, |s| (dx / s) as usize + 1);
    // Contact points whose images Y = x − ξ* reach past both ends of the block (|ξ*| ≤ xi_max).
    let xi_max = table.at(cells.slope_bound()).0.abs();
    let (lo, hi) = (y0 - xi_max - dx, y1 + xi_max + dx);
    if xi_max + dx >= cam.a {
        return None;
    }
    let mut map = TangentMap::new(table, y0, y1, n);
    cells.feed(lo, hi, per_cell, |x, q, s| map.push(x, q, s));
    Some(Grid::new(y0, y1, map.finish()?))
}

fn harmonic_block(road: &Harmonic, cam: &Cam, table: &TangentTable, y0: f64, y1: f64) -> Option<Grid> {
    let (slope, curvature) = road.slope_and_curvature_bounds();
    let spacing = contact_spacing(curvature, cam)?.min(0.25 * (y1 - y0));
    let n = nodes(y0, y1, curvature, cam)?;
    let xi_max = table.at(slope).0.abs();
    let j0 = ((y0 - xi_max) / spacing).floor() as i64 - 1;
    let j1 = ((y1 + xi_max) / spacing).ceil() as i64 + 1;
    let contacts = (j0..=j1).map(|j| {
        let x = j as f64 * spacing;
        let (q, s) = road.value_and_slope(x);
        (x, q, s)
    });
    Some(Grid::new(y0, y1, tangent_map(contacts, y0, y1, n, table)?))
}

/// Intervals of the grid over `[y0, y1]` for a profile of |q''| ≤ `curvature`: at least 4, at most 1 per 0.1 mm.
fn nodes(y0: f64, y1: f64, curvature: f64, cam: &Cam) -> Option<usize> {
    let n = ((y1 - y0) / grid_spacing(curvature, cam)?).min((y1 - y0) / 1e-4) as usize + 1;
    Some(n.max(4))
}
