//! Road profiles in distance (ISO 8608), seeded, so one seed gives one road at every speed.
//!
//! Both wheels run on one profile `q(x)` in distance; the rear wheel is one wheelbase behind the front
//! (`q_r = q(x_front − L)`), which stays right at varying speed. Four generators ([`Generator`]):
//! * **Spectral** (default): random-phase cosine sum by inverse FFT on independent, seeded segments blended with
//!   power-complementary sine windows; random access in x, no seam, no repeat, ≤ 2.6 MiB per sub-band
//!   (grid 0.1/max_frequency, Catmull-Rom interpolation: 0.38 % PSD loss at max_frequency). Details below.
//! * **Harmonic**: one sine per 1/3-octave band (third source paper).
//! * **Wiener**: white slope on a 0.01 m grid, pure (drifting) or with the cut-off `road.cutoffFrequency`.
//! * **External**: the front height comes from outside and is replayed one wheelbase later.
//!
//! Units: distance m, height m, spatial frequency cycle/m, PSD m³ (m²/(cycle/m)), one-sided.
//!
//! # Spectral generator
//! Segments of `N` samples (power of two ≥ 16·(max/min)/0.1, ≤ 65536; defaults: N = 65536, dx = 35.3 mm,
//! 2316 m = 25.5 lowest wavelengths, 6528 lines) overlap by half and are windowed by `sin(π t/N)`, so
//! `w₁² + w₂² = 1` and the variance is exactly stationary. Between grid samples: Catmull-Rom cubic, power gain
//! 0.99624 at max_frequency (0.38 % PSD loss), image power 1e-5. A band wider than 409.6:1 is split into
//! independent geometric sub-bands. See [`SegmentLayout`] and [`Road::segment_layout`].
//!
//! # Seeding (stability contract)
//! ChaCha8 keyed by bytes 0..4 = seed (u32 LE), 4..8 = generator id (u32 LE), 8..32 = `b"vehicle-ride road key v1"`;
//! blocks on streams (Spectral: `(sub-band << 56) | (segment mod 2^56)`; Harmonic: 0; Wiener: 0 forward,
//! 1 backward, 2 initial value). Uniforms `(next_u64 >> 11) · 2^-53`; normals by Box–Muller
//! `√(−2 ln(1−u1)) (cos, sin)(2π u2)`. [`seed_uniforms`] exposes the uniforms; a test pins them.
mod envelope_store;
mod enveloped;
mod external;
mod harmonic;
mod opencrg;
mod params;
mod rng;
mod segment_store;
mod smooth_block;
mod spectral;
#[cfg(test)]
mod test_tracks;
mod track_effective;
mod track_envelope;
mod w_block;
mod wiener;

use serde::{Deserialize, Serialize};

use crate::ride::tyre::EnvelopeParams;
use crate::ride::InvalidParameter;

pub(crate) use envelope_store::release_shared_envelopes;
pub use envelope_store::{clear_shared_envelopes, set_shared_envelope_limit, shared_envelopes};
pub use enveloped::{BLOCK as ENVELOPE_BLOCK, SAMPLE_TOLERANCE};
pub use external::MERGE_DISTANCE;
pub use harmonic::HarmonicComponent;
pub use opencrg::{border_from_i32, border_to_i32, CrgParams, DEFAULT_CRG_FILE, DEFAULT_FIRST_U};
pub use params::{Generator, RoadClass, RoadParams, MAX_FREQUENCY_LIMIT, MAX_WAVINESS, MIN_FREQUENCY_LIMIT, N0};
pub use rng::seed_uniforms;
pub(crate) use segment_store::release_shared_segments;
pub use segment_store::{
    clear_shared_segments, set_shared_segment_limit, shared_segments, DEFAULT_LIMIT_MIB, LIMIT_VARIABLE,
};
pub use spectral::{SegmentLayout, CACHE_HALVES, MAX_SEGMENT, MIN_WAVES, PENDING_HALVES, SAMPLE_FRACTION};
pub use wiener::WIENER_DX;

#[derive(Clone, Debug, Serialize, Deserialize)]
enum Source {
    Spectral(spectral::Spectral),
    Harmonic(harmonic::Harmonic),
    Wiener(Box<wiener::Wiener>),
    External(external::External),
    OpenCrg(opencrg::OpenCrg),
}

/// The road under both wheels. Both wheels run on one profile q(x) in distance; the rear wheel is `wheelbase`
/// behind.
///
/// `Clone` and serde round trips continue bit-identically (the spectral segment cache is not serialized; it
/// regenerates bit-identically on demand).
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Road {
    params: RoadParams,
    wheelbase: f64,
    source: Source,
    /// The tandem cam the tyres see the road through (none: point contact).
    envelope: Option<Box<enveloped::Envelope>>,
}

impl Road {
    /// A road for `params` (validated) under a vehicle with `wheelbase` m (finite, ≥ 0; named
    /// `"geometry.wheelbase"` in the error, which the caller may rename).
    pub fn new(params: &RoadParams, wheelbase: f64) -> Result<Road, InvalidParameter> {
        params.validate()?;
        if !wheelbase.is_finite() || wheelbase < 0.0 {
            return Err(InvalidParameter::new("geometry.wheelbase", wheelbase, "must be finite and at least 0"));
        }
        let source = match params.generator {
            Generator::Spectral => Source::Spectral(spectral::Spectral::new(params)),
            Generator::Harmonic => Source::Harmonic(harmonic::Harmonic::new(params)),
            Generator::Wiener => Source::Wiener(Box::new(wiener::Wiener::new(params))),
            Generator::External => Source::External(external::External::default()),
            Generator::OpenCrg => Source::OpenCrg(opencrg::OpenCrg::new(&params.crg)?),
        };
        Ok(Road { params: params.clone(), wheelbase, source, envelope: None })
    }

    /// The parameters this road was built from.
    pub fn params(&self) -> &RoadParams {
        &self.params
    }

    /// Wheelbase, m.
    pub fn wheelbase(&self) -> f64 {
        self.wheelbase
    }

    /// Heights [front, rear] (m) with the front wheel at distance `x_front` (m, from the start; the rear wheel is at
    /// `x_front − wheelbase`, which may be negative).
    ///
    /// Called once per internal time-grid point with non-decreasing `x_front`. `external_front` is the front height
    /// for [`Generator::External`] (ignored otherwise): it is recorded in a distance-indexed buffer and the rear
    /// wheel replays it one wheelbase later (linear interpolation in distance); before the first record reaches the
    /// rear wheel the rear sees the first recorded height (flat road behind the start).
    ///
    /// With a tandem cam ([`Road::set_envelope`]) the heights are those the tyres see, `q_eff` at each wheel;
    /// the road's own heights there are then [`Road::own_heights`].
    #[inline(never)]
    pub fn heights(&mut self, x_front: f64, external_front: f64) -> [f64; 2] {
        if self.envelope.is_some() {
            return self.enveloped_heights(x_front);
        }
        self.road_heights(x_front, external_front)
    }

    #[inline(never)]
    fn enveloped_heights(&mut self, x_front: f64) -> [f64; 2] {
        let x_rear = x_front - self.wheelbase;
        // The road's own heights are read only when wanted ([`Road::own_heights`]): the Wiener road's buffer is
        // released here, as there, so that it holds no more than a wheelbase behind.
        if let Source::Wiener(w) = &mut self.source {
            w.release_before(x_rear);
        }
        let envelope = self.envelope.as_mut().expect("checked by the caller");
        envelope.heights(&mut self.source, &self.params, [x_front, x_rear])
    }

    /// The tyres see the road through the tandem cam `params` from now on (`None`: point contact). External
    /// roads are not filtered (their input is the height the tyre sees): there it has no effect.
    pub fn set_envelope(&mut self, params: Option<EnvelopeParams>) {
        match (params, &mut self.envelope) {
            (None, _) => self.envelope = None,
            (Some(_), _) if self.params.generator == Generator::External => self.envelope = None,
            (Some(p), Some(e)) => e.set_params(p),
            (Some(p), None) => self.envelope = Some(Box::new(enveloped::Envelope::new(p))),
        }
    }

    /// Whether the tyres see the road through a tandem cam.
    pub fn envelops(&self) -> bool {
        self.envelope.is_some()
    }

    /// The road's own heights [front, rear] (m) with the front wheel at `x_front`, where [`Road::heights`] gives
    /// the effective ones: a function of distance alone, read when wanted (outputs only, not the tyres' input).
    /// Never External: that road takes no cam.
    pub fn own_heights(&mut self, x_front: f64) -> [f64; 2] {
        debug_assert!(self.envelope.is_some(), "a road without a cam returns its own heights from `heights`");
        self.road_heights(x_front, f64::NAN)
    }

    #[inline(always)]
    fn road_heights(&mut self, x_front: f64, external_front: f64) -> [f64; 2] {
        let x_rear = x_front - self.wheelbase;
        // The default generator first, inlined, so that the others' code does not weigh on its path.
        if let Source::Spectral(s) = &mut self.source {
            return s.heights(x_front, x_rear);
        }
        if let Source::OpenCrg(c) = &mut self.source {
            return c.heights(x_front, x_rear);
        }
        self.heights_other(x_front, x_rear, external_front)
    }

    #[inline(never)]
    fn heights_other(&mut self, x_front: f64, x_rear: f64, external_front: f64) -> [f64; 2] {
        match &mut self.source {
            Source::Spectral(s) => s.heights(x_front, x_rear),
            Source::Harmonic(h) => [h.profile(x_front), h.profile(x_rear)],
            Source::Wiener(w) => {
                let r = w.profile(x_rear);
                let f = w.profile(x_front);
                w.release_before(x_rear);
                [f, r]
            }
            Source::External(e) => {
                e.record(x_front, external_front);
                let r = e.height(x_rear);
                e.release_before(x_rear);
                [external_front, r]
            }
            Source::OpenCrg(c) => c.heights(x_front, x_rear),
        }
    }

    /// Height of the profile at distance `x` (m). A pure function of (params, x) for Spectral, Harmonic and Wiener
    /// (Wiener: forward access is O(1) amortised, access behind the buffer regenerates the chain from x = 0, and
    /// samples more than a wheelbase behind `x` are released). External: the recorded front height interpolated at x.
    pub fn profile(&mut self, x: f64) -> f64 {
        let wb = self.wheelbase;
        match &mut self.source {
            Source::Spectral(s) => s.profile(x),
            Source::Harmonic(h) => h.profile(x),
            Source::Wiener(w) => {
                let q = w.profile(x);
                w.release_before(x - wb);
                q
            }
            Source::External(e) => e.height(x),
            Source::OpenCrg(c) => c.height(x),
        }
    }

    /// Number of f64 samples (External: records of two f64) held in caches and buffers: the memory bound.
    /// Spectral ≤ ([`CACHE_HALVES`] + [`PENDING_HALVES`]) half-segments + 1.1 segments (window, amplitudes) per
    /// sub-band; Wiener ≈ wheelbase / [`WIENER_DX`] + 3;
    /// External ≤ wheelbase / [`MERGE_DISTANCE`] + 2, and about wheelbase / step in practice.
    pub fn cached_samples(&self) -> usize {
        let envelope = self.envelope.as_ref().map_or(0, |e| e.cached_samples());
        envelope
            + match &self.source {
                Source::Spectral(s) => s.cached_samples(),
                Source::Harmonic(_) => 0,
                Source::Wiener(w) => w.cached_samples(),
                Source::External(e) => e.cached_samples(),
                Source::OpenCrg(c) => c.cached_samples(),
            }
    }

    /// Spectral sub-band layout (grid, segment length, lines); empty for the other generators.
    pub fn segment_layout(&self) -> Vec<SegmentLayout> {
        match &self.source {
            Source::Spectral(s) => s.layout(),
            _ => Vec::new(),
        }
    }

    /// The sines of the Harmonic road; empty for the other generators.
    pub fn harmonic_components(&self) -> &[HarmonicComponent] {
        match &self.source {
            Source::Harmonic(h) => &h.components,
            _ => &[],
        }
    }

    /// Stationary standard deviation σ (m) of the Wiener road with cut-off; `None` otherwise (and for pure Wiener).
    pub fn wiener_sigma(&self) -> Option<f64> {
        match &self.source {
            Source::Wiener(w) => w.sigma(),
            _ => None,
        }
    }
}

impl Road {
    /// External generator: the front height recorded last (at the front wheel's newest grid point) becomes `h`,
    /// because the input changed before the wheel left that point. No effect for the other generators.
    pub fn amend_external_front(&mut self, h: f64) {
        if let Source::External(e) = &mut self.source {
            e.amend_last(h);
        }
    }
}
