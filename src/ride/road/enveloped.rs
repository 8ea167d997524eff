//! The effective road under each wheel with the tandem cam (docs/model/tyre.md): the cam's rest height `w` is
//! computed once along the road, shared by every instance on the road ([`super::envelope_store`]), and each wheel
//! reads `q_eff(X) = ½[w(X − l_s/2) + w(X + l_s/2)]` from it by linear interpolation.
//!
//! Smooth generated roads (Spectral of one sub-band, Harmonic), where a block bends less than half the cam's least
//! curvature: w on a uniform grid by the tangent map (smooth_block.rs, [`crate::ride::tyre::smooth`]). Elsewhere
//! w is exact breakpoints ([`cam_envelope`]) on a piecewise-linear profile: the road itself where it is (OpenCRG
//! tracks between cross sections, the Wiener road between its samples), else the road sampled in each block at a
//! spacing `d` such that `max|q''|·d²/8 ≤` [`SAMPLE_TOLERANCE`], with `max|q''|` bounded per block from the
//! interpolating cubics (Spectral) or the sines (Harmonic). The cam's height moves by no more than the profile
//! does, so w is within SAMPLE_TOLERANCE + [`CHORD_TOLERANCE`](crate::ride::tyre::CHORD_TOLERANCE) of the
//! definition on the road itself.
//!
//! Generated roads: w comes in blocks of [`BLOCK`] m, a fixed partition of distance, each computed from the road
//! alone, so a block from the store or computed again (a restored FMU state starts without them) has the same
//! bits. An instance holds the blocks from the rear wheel's rear cam to the front wheel's front cam: its memory
//! grows with the wheelbase, not with the distance driven. OpenCRG: w of the whole track, once per track and cam
//! (track_envelope.rs), and from it each axle's q_eff, once per track, cam and spacing (track_effective.rs), which
//! each instance on it holds and reads with one lookup per wheel: memory grows with the track's length. A long track
//! (w over [`TRACK_LISTS_LIMIT`] bytes) keeps w alone, read twice per wheel: the two axles' q_eff would hold four
//! times its memory.
use std::collections::VecDeque;
use std::sync::Arc;

use serde::{Deserialize, Serialize};

use super::envelope_store::{cam_bits, BlockKey, TrackId, TrackKey, BLOCKS, TRACKS};
use super::opencrg::{border_to_i32, OpenCrg};
use super::smooth_block::smooth_block;
use super::track_effective::TrackProfile;
use super::track_envelope::track_envelope;
use super::w_block::{Grid, WBlock};
use super::{RoadParams, Source};
use crate::ride::tyre::{cam_envelope, interpolate_near, Cam, EnvelopeParams, LinearPiece, TangentTable, Vertex};

/// Length of a block of w and of the sampled profile, m.
pub const BLOCK: f64 = 8.0;
/// Largest distance (m) of a sampled smooth road's chords from the road.
pub const SAMPLE_TOLERANCE: f64 = 2e-5;
/// Largest w (bytes) of an OpenCRG track for which each axle's q_eff is made (about 280 m of a 1 cm pavé track).
pub const TRACK_LISTS_LIMIT: usize = 2 << 20;
/// Most samples per block of a smooth road (a spacing of 0.1 mm).
const MAX_SAMPLES: usize = 10_000 * BLOCK as usize;

/// The tandem cam on a road, with the w it reads and where each cam read it last.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub(super) struct Envelope {
    pub params: EnvelopeParams,
    #[serde(skip)]
    held: Held,
}

/// What an instance holds of w: it only saves work (from the shared store or made again, w has the same bits).
#[derive(Clone, Debug, Default)]
struct Held {
    blocks: Blocks,
    /// An OpenCRG track's q_eff per axle, or its w, whole.
    track: Option<HeldTrack>,
    /// Each cam's block and piece of w on a generated road (a read from them is a read from its block).
    readers: [BlockReader; 4],
    /// The cam's tangent points for smooth roads, once looked up (`Some(None)`: the cam has no table).
    tangents: Option<Option<Arc<TangentTable>>>,
}

/// What an instance reads on an OpenCRG track (its own copies of the store's, sharing their breakpoints), the
/// spacings it is for (bits), and where each read its period last.
#[derive(Clone, Debug)]
struct HeldTrack {
    reads: TrackReads,
    spacing: [u64; 2],
    /// [front, rear] for q_eff; [front's rear cam, front's front cam, rear's rear cam, rear's front cam] for w.
    periods: [crg::Cursor; 4],
}

#[derive(Clone, Debug)]
enum TrackReads {
    /// Each axle's q_eff [front, rear]: one read per wheel.
    Effective([TrackProfile; 2]),
    /// w (a long track): two reads per wheel.
    Rest(TrackProfile),
}

#[derive(Clone, Debug, Default)]
struct Blocks {
    /// Consecutive blocks of w's breakpoints, the first one's index.
    first: i64,
    w: VecDeque<Arc<WBlock>>,
    /// Consecutive blocks of profile vertices, the first one's index.
    first_vertices: i64,
    vertices: VecDeque<Vec<Vertex>>,
}

impl Envelope {
    pub fn new(params: EnvelopeParams) -> Envelope {
        Envelope { params, held: Held::default() }
    }

    /// Takes new parameters; what is held stays if the cam is the same (only the spacing moved).
    pub fn set_params(&mut self, params: EnvelopeParams) {
        if params.cam != self.params.cam {
            self.held = Held::default();
        }
        self.params = params;
    }

    /// Effective heights [front, rear] for the wheels at `x` = [front, rear] on `source`, a road made from `road`.
    #[inline]
    pub fn heights(&mut self, source: &mut Source, road: &RoadParams, x: [f64; 2]) -> [f64; 2] {
        if let Source::OpenCrg(c) = source {
            return self.track_heights(c, x);
        }
        let half = self.params.spacing.map(|l| 0.5 * l);
        let y = [x[0] - half[0], x[0] + half[0], x[1] - half[1], x[1] + half[1]];
        let w = self.block_w(source, road, y);
        [0.5 * (w[0] + w[1]), 0.5 * (w[2] + w[3])]
    }

    /// Effective heights at the wheels' distances `x` on an OpenCRG track, from each axle's q_eff along the whole
    /// track (made or found at the first call, and again if the spacing moved).
    #[inline]
    fn track_heights(&mut self, road: &OpenCrg, x: [f64; 2]) -> [f64; 2] {
        let spacing = self.params.spacing.map(f64::to_bits);
        if self.held.track.as_ref().is_none_or(|t| t.spacing != spacing) {
            self.held.track = Some(self.track_effective(road, spacing));
        }
        let u_start = road.track().2;
        let held = self.held.track.as_mut().expect("set above");
        let p = &mut held.periods;
        match &held.reads {
            TrackReads::Effective([front, rear]) => {
                let [pf, pr, ..] = p;
                [front.at(u_start + x[0], pf), rear.at(u_start + x[1], pr)]
            }
            TrackReads::Rest(w) => {
                let half = self.params.spacing.map(|l| 0.5 * l);
                let [a, b, c, d] = p;
                let (u_front, u_rear) = (u_start + x[0], u_start + x[1]);
                [
                    0.5 * (w.at(u_front - half[0], a) + w.at(u_front + half[0], b)),
                    0.5 * (w.at(u_rear - half[1], c) + w.at(u_rear + half[1], d)),
                ]
            }
        }
    }

    /// Each axle's q_eff on the track of `road` for the cams' `spacing` (bits), from the shared store (made there
    /// from the track's w, itself made or found there); or w alone, if it is over [`TRACK_LISTS_LIMIT`] bytes.
    #[cold]
    fn track_effective(&self, road: &OpenCrg, spacing: [u64; 2]) -> HeldTrack {
        let (track, border, _) = road.track();
        let cam = self.params.cam;
        let key = |spacing: f64| TrackKey {
            track: TrackId(track.clone()),
            border: border_to_i32(border),
            cam: cam_bits(&cam),
            spacing: spacing.to_bits(),
        };
        let w = TRACKS.get_or_insert_with(key(0.0), || track_envelope(road, &cam), TrackProfile::bytes);
        let reads = if w.bytes() > TRACK_LISTS_LIMIT {
            TrackReads::Rest(TrackProfile::clone(&w))
        } else {
            TrackReads::Effective(spacing.map(|bits| {
                let make = || w.effective(f64::from_bits(bits));
                TrackProfile::clone(&TRACKS.get_or_insert_with(key(f64::from_bits(bits)), make, TrackProfile::bytes))
            }))
        };
        HeldTrack { reads, spacing, periods: [crg::Cursor::default(); 4] }
    }

    /// w at the cams' distances `y` on a generated road, from its blocks (made or found as the wheels reach them).
    #[inline]
    fn block_w(&mut self, source: &mut Source, road: &RoadParams, y: [f64; 4]) -> [f64; 4] {
        let r = &mut self.held.readers;
        match [r[0].read(y[0]), r[1].read(y[1]), r[2].read(y[2]), r[3].read(y[3])] {
            [Some(a), Some(b), Some(c), Some(d)] => [a, b, c, d],
            _ => self.block_w_found(source, road, y),
        }
    }

    /// [`Envelope::block_w`] when a cam has left its block (or run far within it): each cam's block and piece,
    /// the blocks the cams need held or made (and those behind dropped).
    #[inline(never)]
    fn block_w_found(&mut self, source: &mut Source, road: &RoadParams, y: [f64; 4]) -> [f64; 4] {
        let lo = block_of(y[0].min(y[2]));
        let hi = block_of(y[1].max(y[3]));
        self.ensure(source, road, lo, hi);
        let held = &mut self.held;
        let b = &held.blocks;
        let mut out = [0.0; 4];
        for (i, y) in y.into_iter().enumerate() {
            let r = &mut held.readers[i];
            out[i] = match r.read(y) {
                Some(w) => w,
                None => r.find(b.first, &b.w, y),
            };
        }
        out
    }

    /// Holds blocks `lo ..= hi` of w, dropping those before `lo`.
    fn ensure(&mut self, source: &mut Source, road: &RoadParams, lo: i64, hi: i64) {
        let (b, tangents) = (&mut self.held.blocks, &mut self.held.tangents);
        if b.w.is_empty() || lo < b.first || lo > b.first + b.w.len() as i64 {
            b.w.clear();
            b.first = lo;
        }
        while b.first < lo {
            b.w.pop_front();
            b.first += 1;
        }
        let cam = self.params.cam;
        while b.first + (b.w.len() as i64) <= hi {
            let k = b.first + b.w.len() as i64;
            let key = BlockKey { road: road_key(road), cam: cam_bits(&cam), block: k };
            let vertices = (&mut b.first_vertices, &mut b.vertices);
            let make = || {
                let table = tangents.get_or_insert_with(|| TangentTable::shared(&cam));
                block(source, vertices, table.as_deref(), &cam, k)
            };
            let block = BLOCKS.get_or_insert_with(key, make, WBlock::bytes);
            b.w.push_back(block);
        }
    }

    /// Samples of w and profile held, as f64 (two per point; an OpenCRG track's q_eff by its bytes).
    pub fn cached_samples(&self) -> usize {
        let b = &self.held.blocks;
        let track = self.held.track.as_ref().map_or(0, |t| match &t.reads {
            TrackReads::Effective(q) => q.iter().map(TrackProfile::bytes).sum::<usize>(),
            TrackReads::Rest(w) => w.bytes(),
        });
        let vertices = 2 * b.vertices.iter().map(Vec::len).sum::<usize>();
        b.w.iter().map(|w| w.samples()).sum::<usize>() + vertices + track / 8
    }
}

/// What a generated road's w depends on (its generator, seed and spectrum: each generator reads some of these).
fn road_key(p: &RoadParams) -> [u64; 8] {
    let bits = [p.effective_roughness(), p.waviness, p.min_frequency, p.max_frequency, p.cutoff_frequency];
    let [r, wv, lo, hi, cut] = bits.map(f64::to_bits);
    [p.generator as u64, u64::from(p.seed), r, wv, lo, hi, cut, 0]
}

/// Block `k` of w: its breakpoints over `[k B, (k + 1) B]`, by the tangent map on a smooth road where it holds
/// (smooth_block.rs), else from the profile within a cam's length around it, whose vertex blocks
/// `(first, blocks)` holds (made here as needed, those before dropped).
#[inline(never)]
fn block(
    source: &mut Source,
    (first, blocks): (&mut i64, &mut VecDeque<Vec<Vertex>>),
    table: Option<&TangentTable>,
    cam: &Cam,
    k: i64,
) -> WBlock {
    let (y0, y1) = (k as f64 * BLOCK, (k + 1) as f64 * BLOCK);
    if let Some(grid) = table.and_then(|t| smooth_block(source, cam, t, y0, y1)) {
        return WBlock::Grid(grid);
    }
    let a = cam.a;
    let (j0, j1) = (block_of(y0 - a - BLOCK * 1e-6), block_of(y1 + a) + 1);
    if blocks.is_empty() || j0 < *first || j0 > *first + blocks.len() as i64 {
        blocks.clear();
        *first = j0;
    }
    while *first < j0 {
        blocks.pop_front();
        *first += 1;
    }
    while *first + (blocks.len() as i64) <= j1 {
        let j = *first + blocks.len() as i64;
        blocks.push_back(vertex_block(source, j));
    }
    let mut profile: Vec<Vertex> = Vec::new();
    for (n, v) in blocks.iter().enumerate() {
        // All of blocks j0 … j1 − 1 and the first vertex of j1, which closes the last piece.
        if (n as i64) + *first < j1 {
            profile.extend_from_slice(v);
        } else if let Some(first) = v.first() {
            profile.push(*first);
        }
    }
    WBlock::Breakpoints(cam_envelope(&profile, y0, y1, cam))
}

/// One cam's block of w and its piece there: a read on a grid block is an index and a multiply-add; on a
/// breakpoint block, on the piece a multiply-add, a few pieces on a short forward scan; elsewhere
/// [`BlockReader::find`] looks the piece up in its block. Either way the same bits.
#[derive(Clone, Debug, Default)]
struct BlockReader {
    block: i64,
    data: Option<Arc<WBlock>>,
    /// The block's grid, held here so that a read needs no load before its interval's (none on a breakpoint block).
    grid: Grid,
    piece: LinearPiece,
    /// The piece's index in a breakpoint block, as [`LinearPiece::before`] takes it.
    index: usize,
}

impl BlockReader {
    /// w at `y` if it lies in its grid block, or on its piece or within a few pieces ahead in its breakpoint
    /// block.
    #[inline(always)]
    fn read(&mut self, y: f64) -> Option<f64> {
        if self.grid.holds(y) {
            return Some(self.grid.at(y));
        }
        match self.data.as_deref()? {
            WBlock::Grid(_) => None,
            WBlock::Breakpoints(points) => {
                if self.piece.contains(y) {
                    return Some(self.piece.at(y));
                }
                if y < self.piece.hi || y.is_nan() {
                    return None;
                }
                let mut k = self.index;
                for _ in 0..8 {
                    k += 1;
                    if points.get(k)?.0 > y {
                        self.index = k;
                        self.piece = LinearPiece::before(points, k);
                        return Some(self.piece.at(y));
                    }
                }
                None
            }
        }
    }

    /// w at `y` from its block among `blocks` (the first one's index `first`), which must hold it.
    fn find(&mut self, first: i64, blocks: &VecDeque<Arc<WBlock>>, y: f64) -> f64 {
        let k = block_of(y);
        if self.block != k || self.data.is_none() {
            let data = blocks[(k - first) as usize].clone();
            let grid = match &*data {
                WBlock::Grid(g) => g.clone(),
                WBlock::Breakpoints(_) => Grid::default(),
            };
            *self = BlockReader { block: k, data: Some(data), grid, piece: LinearPiece::default(), index: 1 };
        }
        match self.data.as_deref().expect("set above") {
            WBlock::Grid(g) => g.at(y),
            WBlock::Breakpoints(points) => {
                interpolate_near(points, y, &mut self.index);
                self.piece = LinearPiece::before(points, self.index);
                self.piece.at(y)
            }
        }
    }
}

/// The block holding distance `y`.
fn block_of(y: f64) -> i64 {
    (y / BLOCK).floor() as i64
}

/// Vertices of the piecewise-linear profile in `[j B, (j + 1) B)`: a pure function of (road, j).
fn vertex_block(source: &mut Source, j: i64) -> Vec<Vertex> {
    let (x0, x1) = (j as f64 * BLOCK, (j + 1) as f64 * BLOCK);
    match source {
        Source::Spectral(s) => {
            let m2 = s.curvature_bound(x0, x1);
            sample_evenly(x0, x1, m2, |x| s.profile(x))
        }
        Source::Harmonic(h) => {
            let m2: f64 =
                h.components.iter().map(|c| c.amplitude * (std::f64::consts::TAU * c.frequency).powi(2)).sum();
            sample_evenly(x0, x1, m2, |x| h.profile(x))
        }
        Source::Wiener(w) => {
            let dx = super::WIENER_DX;
            grid_points(x0, x1, 0.0, dx).map(|x| (x, w.profile(x))).collect()
        }
        // OpenCRG: the whole track at once (track_envelope.rs); External: not filtered.
        Source::OpenCrg(_) | Source::External(_) => Vec::new(),
    }
}

/// `x0 + i (x1 − x0)/n`, i = 0 … n − 1, with n the fewest for which a chord of a profile of curvature ≤ `m2`
/// (1/m) departs from it by at most [`SAMPLE_TOLERANCE`].
fn sample_evenly(x0: f64, x1: f64, m2: f64, mut q: impl FnMut(f64) -> f64) -> Vec<Vertex> {
    let d = (8.0 * SAMPLE_TOLERANCE / m2).sqrt();
    let n = (((x1 - x0) / d).ceil() as usize).clamp(1, MAX_SAMPLES);
    (0..n)
        .map(|i| {
            let x = x0 + (x1 - x0) * (i as f64 / n as f64);
            (x, q(x))
        })
        .collect()
}

/// The points `offset + i·dx` in `[x0, x1)`.
fn grid_points(x0: f64, x1: f64, offset: f64, dx: f64) -> impl Iterator<Item = f64> {
    let i0 = ((x0 - offset) / dx).ceil() as i64;
    (i0..).map(move |i| offset + i as f64 * dx).skip_while(move |x| *x < x0).take_while(move |x| *x < x1)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ride::road::test_tracks::belgian_block;
    use crate::ride::VehicleParams;

    /// A long track's two reads of w per wheel give what each axle's q_eff list gives (the lists are exact to
    /// rounding), on the Belgian block end to end, both axles with their own spacings.
    #[test]
    fn reads_of_w_equal_the_q_eff_lists() {
        let track = &belgian_block(crg::BorderMode::Repeat);
        let vehicle = VehicleParams::default();
        let params = vehicle.envelope().expect("the default tyre envelops");
        assert_ne!(params.spacing[0], params.spacing[1], "the axles' spacings differ, so a swap would show");
        let mut lists = Envelope::new(params);
        let mut rest = Envelope::new(params);
        let spacing = params.spacing.map(f64::to_bits);
        let held = lists.track_effective(track, spacing);
        assert!(matches!(held.reads, TrackReads::Effective(_)), "the Belgian block is short: its lists are made");
        let w = track_envelope(track, &params.cam);
        rest.held.track = Some(HeldTrack { reads: TrackReads::Rest(w), spacing, periods: [crg::Cursor::default(); 4] });
        let mut worst: f64 = 0.0;
        for i in 0..30_000 {
            let x = 0.001 * i as f64 + 0.000_37;
            let x = [x, x - vehicle.wheelbase()];
            let (a, b) = (lists.track_heights(track, x), rest.track_heights(track, x));
            for k in 0..2 {
                worst = worst.max((a[k] - b[k]).abs());
            }
        }
        assert!(worst <= 1e-15, "q_eff from w differs from the lists by {worst:e} m");
    }
}
