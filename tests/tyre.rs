//! The tandem cam against independent answers: the definition evaluated by brute force, a step, a cleat, a long
//! sine, and the contact length from the tyre's load and pressure.
use vehicle_ride::ride::road::{Generator, Road, RoadClass, RoadParams};
use vehicle_ride::ride::tyre::envelope::{interpolate, interpolate_near};
use vehicle_ride::ride::tyre::{cam_envelope, unloaded_radius, Cam, EnvelopeParams, Vertex, CHORD_TOLERANCE};
use vehicle_ride::ride::VehicleParams;

/// The default cam of a 195/65R15: a = b = r0 = 0.31725 m, c = 1.8.
fn cam() -> Cam {
    let r0 = 0.381 / 2.0 + 0.65 * 0.195;
    Cam { a: r0, b: r0, c: 1.8 }
}

/// The contour written out independently: b (1 − (1 − (|ξ|/a)^c)^(1/c)).
fn rise(cam: &Cam, xi: f64) -> f64 {
    cam.b * (1.0 - (1.0 - (xi.abs() / cam.a).powf(cam.c)).powf(1.0 / cam.c))
}

/// The profile through `v` at x (flat beyond its ends).
fn profile(v: &[Vertex], x: f64) -> f64 {
    if x <= v[0].0 {
        return v[0].1;
    }
    let k = v.partition_point(|p| p.0 <= x);
    if k >= v.len() {
        return v[v.len() - 1].1;
    }
    let ((x0, q0), (x1, q1)) = (v[k - 1], v[k]);
    q0 + (q1 - q0) * (x - x0) / (x1 - x0)
}

/// The definition, max over |ξ| ≤ a of q(Y + ξ) − e(ξ), by brute force on a 0.02 mm grid of ξ and at every
/// vertex (where the maximum sits when it is not at a tangency): a lower bound within 0.02 mm × the slope.
fn brute_force(v: &[Vertex], cam: &Cam, y: f64) -> f64 {
    let n = (cam.a / 2e-5) as i64;
    let grid = (-n..=n).map(|i| i as f64 * 2e-5);
    let vertices = v.iter().map(|p| p.0 - y).filter(|xi| xi.abs() < cam.a);
    grid.chain(vertices).map(|xi| profile(v, y + xi) - rise(cam, xi)).fold(f64::NEG_INFINITY, f64::max)
}

fn envelope(v: &[Vertex], cam: &Cam) -> Vec<Vertex> {
    cam_envelope(v, -1.0, 1.0, cam)
}

/// ½[w(X − l_s/2) + w(X + l_s/2)].
fn effective(w: &[Vertex], ls: f64, x: f64) -> f64 {
    0.5 * (interpolate(w, x - ls / 2.0) + interpolate(w, x + ls / 2.0))
}

/// A step of `h` at 0 (rising over 1 µm before it), on [−2, 2] m.
fn step(h: f64) -> Vec<Vertex> {
    vec![(-2.0, 0.0), (-1e-6, 0.0), (0.0, h), (2.0, h)]
}

/// Breakpoints on a 1 cm grid of a pavé-like profile: 1 cm level changes every 10 cm, a joint 5 mm deep.
fn pave() -> Vec<Vertex> {
    (-200i64..=200)
        .map(|i| {
            let x = i as f64 * 0.01;
            let stone = ((i.div_euclid(10) * 7919).rem_euclid(11)) as f64 * 1e-3;
            let joint = if i.rem_euclid(10) == 0 { -5e-3 } else { 0.0 };
            (x, stone + joint)
        })
        .collect()
}

#[test]
fn the_envelope_is_the_definition_on_a_1_mm_grid() {
    let cam = cam();
    for (name, v) in [("step", step(0.01)), ("pave", pave()), ("cleat", cleat())] {
        let w = envelope(&v, &cam);
        let mut worst: f64 = 0.0;
        for i in -900..=900 {
            let y = i as f64 * 1e-3;
            worst = worst.max((interpolate(&w, y) - brute_force(&v, &cam, y)).abs());
        }
        println!("{name}: largest |w − definition| = {worst:.2e} m over 1801 points");
        assert!(worst <= CHORD_TOLERANCE + 1e-6, "{name}: {worst}");
    }
}

#[test]
fn a_step_rises_monotonically_from_0_to_its_height_between_the_cams_reach() {
    let (cam, h, ls) = (cam(), 0.01, 0.09);
    let w = envelope(&step(h), &cam);
    let mut last = f64::NEG_INFINITY;
    for i in -600..=600 {
        let x = i as f64 * 1e-3;
        let q = effective(&w, ls, x);
        assert!(q >= last - 1e-12, "not monotone at {x}: {q} < {last}");
        last = q;
        if x < -(ls / 2.0 + cam.a) - 2e-6 {
            assert_eq!(q, 0.0, "{x}");
        }
        if x >= ls / 2.0 {
            assert!((q - h).abs() < 1e-15, "{x}: {q}");
        }
    }
    // Between, it is strictly inside: the front cam has climbed, the rear not yet.
    assert!(effective(&w, ls, 0.0) > 0.0 && effective(&w, ls, 0.0) < h);
}

/// A cleat 10 mm high and 50 mm long at [0, 0.05] m (sides 1 µm wide).
fn cleat() -> Vec<Vertex> {
    vec![(-2.0, 0.0), (-1e-6, 0.0), (0.0, 0.01), (0.05, 0.01), (0.05 + 1e-6, 0.0), (2.0, 0.0)]
}

#[test]
fn a_cleat_gives_a_smooth_bump_lower_and_wider_than_the_cleat() {
    let (cam, ls) = (cam(), 0.09);
    let w = envelope(&cleat(), &cam);
    let samples: Vec<(f64, f64)> =
        (-500..=550).map(|i| i as f64 * 1e-4 * 10.0).map(|x| (x, effective(&w, ls, x))).collect();
    let peak = samples.iter().map(|s| s.1).fold(0.0, f64::max);
    let mut above = samples.iter().filter(|s| s.1 > 1e-6);
    let (first, last) = (above.clone().next().unwrap().0, above.next_back().unwrap().0);
    println!("cleat: peak {:.3} mm, wider than 1 µm over {:.1} mm", peak * 1e3, (last - first) * 1e3);
    assert!(peak < 0.01, "l_s = {ls} m exceeds the cleat's 50 mm, so the two cams never both stand on it");
    assert!(last - first > 0.05);
    // Smooth: no jump between samples 1 mm apart larger than the steepest cam slope on a 10 mm rise allows.
    let slope = cam.slope(cam.reach(0.01));
    for pair in samples.windows(2) {
        assert!((pair[1].1 - pair[0].1).abs() <= slope * 1e-3 + 1e-9, "{pair:?}");
    }
}

#[test]
fn a_long_sine_passes_with_its_amplitude_times_cos_pi_ls_over_lambda() {
    let (cam, amplitude, lambda) = (cam(), 0.005, 10.0);
    let v: Vec<Vertex> = (-20_000..=20_000)
        .map(|i| i as f64 * 5e-4)
        .map(|x| (x, amplitude * (std::f64::consts::TAU * x / lambda).sin()))
        .collect();
    let w = cam_envelope(&v, -9.0, 9.0, &cam);
    for ls in [0.05, 0.09, 0.2] {
        let q: Vec<f64> = (-5000..5000).map(|i| effective(&w, ls, i as f64 * 1e-3)).collect();
        let (hi, lo) = (q.iter().copied().fold(f64::MIN, f64::max), q.iter().copied().fold(f64::MAX, f64::min));
        let expected = amplitude * (std::f64::consts::PI * ls / lambda).cos();
        let error = ((hi - lo) / 2.0 - expected).abs() / expected;
        println!(
            "l_s = {ls}: amplitude {:.6} mm, expected {:.6} mm, relative error {error:.1e}",
            (hi - lo) / 2e-3,
            expected * 1e3
        );
        assert!(error < 1e-3);
    }
}

#[test]
fn the_contact_length_follows_load_and_stiffness_and_grows_as_pressure_drops() {
    let mut v = VehicleParams::default();
    let r0 = unloaded_radius(0.381, 0.65, 0.195);
    assert!((r0 - 0.31725).abs() < 1e-12);
    let lengths = |v: &VehicleParams| {
        let loads = v.static_axle_loads().map(|f| f / 2.0);
        EnvelopeParams::new(r0, [1.0, 1.0, 1.8, 0.8], loads, v.tire.stiffness()).contact_length
    };
    let [front, rear] = lengths(&v);
    // By hand: front tyre 800.5 kg / 2 · g = 3925 N on 220.9 kN/m, ρ = 17.77 mm; a = r0 (ρ/r0 + 0.5 √(ρ/r0)).
    let rho = 800.5 / 2.0 * 9.80665 / 220_900.0;
    let a = r0 * (rho / r0 + 0.5 * (rho / r0).sqrt());
    assert!((front - 2.0 * a).abs() < 2e-4 * front, "{front} vs {}", 2.0 * a);
    assert!(rear < front);
    v.tire.pressure = 200_000.0;
    let [soft, _] = lengths(&v);
    assert!(soft > front);
}

#[test]
fn the_cam_touches_a_line_where_its_slope_is_the_line_s() {
    let cam = cam();
    for s in [-2.0, -0.3, -1e-3, 1e-3, 0.05, 0.7, 3.0] {
        let xi = cam.tangency(s);
        let h = 1e-7;
        let numeric = (rise(&cam, xi + h) - rise(&cam, xi - h)) / (2.0 * h);
        assert!((numeric - s).abs() < 1e-5 * (1.0 + s.abs()), "{s}: {numeric}");
    }
}

/// The tangent point in three powers is the tangency and the contour written out there.
#[test]
fn the_tangent_point_is_where_the_cam_touches_and_its_rise_there() {
    let cam = cam();
    for s in [-40.0, -2.0, -0.3, -1e-3, -1e-9, 0.0, 1e-9, 1e-3, 0.05, 0.7, 3.0, 40.0, 1e300] {
        let (xi, lift) = cam.tangent_point(s);
        let want = cam.tangency(s);
        assert!((xi - want).abs() <= 1e-14 * cam.a, "{s}: {xi} vs {want}");
        assert!((lift - rise(&cam, want)).abs() <= 1e-14 * cam.b, "{s}: {lift} vs {}", rise(&cam, want));
    }
}

/// The road's effective heights are the definition on the road itself, on every generator that the cam filters.
#[test]
fn every_road_agrees_with_the_definition_within_1e_4_m() {
    let cam = cam();
    let ep = EnvelopeParams { cam, radius: cam.a, contact_length: [0.11, 0.1], spacing: [0.088, 0.08] };
    let mut cases = Vec::new();
    for generator in [Generator::Spectral, Generator::Harmonic, Generator::Wiener] {
        for class in [RoadClass::A, RoadClass::C, RoadClass::E, RoadClass::H] {
            cases.push((generator, class, 2.83));
        }
    }
    cases.push((Generator::Spectral, RoadClass::C, 10.0));
    for (generator, class, max_frequency) in cases {
        let p = RoadParams { generator, class, max_frequency, ..RoadParams::default() };
        let mut road = Road::new(&p, 2.6).unwrap();
        let mut reference = Road::new(&p, 2.6).unwrap();
        road.set_envelope(Some(ep));
        let mut worst: f64 = 0.0;
        for i in 0..300 {
            let x = 50.0 + i as f64 * 0.0137;
            let got = road.heights(x, 0.0);
            for (k, xw) in [x, x - 2.6].into_iter().enumerate() {
                let w = |y: f64, r: &mut Road| {
                    let n = (cam.a / 2e-4) as i64;
                    // ξ on a 0.2 mm grid and at the Wiener road's vertices (every 10 mm), where its maximum may sit
                    let vertices = (((y - cam.a) / 0.01).ceil() as i64..=((y + cam.a) / 0.01).floor() as i64)
                        .map(|m| m as f64 * 0.01 - y)
                        .filter(|xi| xi.abs() < cam.a);
                    let grid = (-n..=n).map(|j| j as f64 * 2e-4);
                    grid.chain(vertices).map(|xi| r.profile(y + xi) - rise(&cam, xi)).fold(f64::MIN, f64::max)
                };
                let ls = ep.spacing[k];
                let want = 0.5 * (w(xw - ls / 2.0, &mut reference) + w(xw + ls / 2.0, &mut reference));
                worst = worst.max(got[k] - want);
                // The brute force is a lower bound: 0.2 mm steps of ξ miss at most slope × 0.1 mm.
                assert!(got[k] - want > -1e-4 && got[k] - want < 1e-4, "{generator:?} {class:?}: {} vs {want}", got[k]);
            }
        }
        println!("{generator:?} {class:?} {max_frequency}: largest q_eff − definition {worst:.1e} m");
    }
}

/// A cursor changes nothing: forward in small steps, forward in leaps, back, and onto repeated breakpoints, the
/// piece found from the last one gives the bits of a fresh search.
#[test]
fn the_cursor_finds_the_bits_of_a_fresh_search() {
    let mut points: Vec<Vertex> = (0..400).map(|i| (i as f64 * 0.01, (i as f64 * 0.37).sin())).collect();
    points.insert(200, points[200]);
    let mut hint = 0;
    let mut y = -0.05;
    let mut n = 0;
    while y < 4.1 {
        for y in [y, y + 1.0, y - 0.5, y] {
            let (fresh, near) = (interpolate(&points, y), interpolate_near(&points, y, &mut hint));
            assert_eq!(fresh.to_bits(), near.to_bits(), "y = {y}");
        }
        y += [0.0031, 0.01, 0.2][n % 3];
        n += 1;
    }
}

/// The whole track's w beyond the data: flat (Keep, Zero) or mirrored (Reflect), each the definition on the road
/// itself, from before the track's start to past its end.
#[test]
fn a_track_s_cam_agrees_with_the_definition_beyond_its_data_in_every_border_mode() {
    let cam = cam();
    let ep = EnvelopeParams { cam, radius: cam.a, contact_length: [0.11, 0.1], spacing: [0.088, 0.08] };
    let file = concat!(env!("CARGO_MANIFEST_DIR"), "/resources/opencrg/belgian_block.crg");
    for border in [crg::BorderMode::Keep, crg::BorderMode::Reflect, crg::BorderMode::Zero] {
        let mut p = RoadParams { generator: Generator::OpenCrg, ..RoadParams::default() };
        p.crg.border = border;
        p.crg.load(std::path::Path::new(file)).unwrap();
        let mut road = Road::new(&p, 2.6).unwrap();
        let mut reference = Road::new(&p, 2.6).unwrap();
        road.set_envelope(Some(ep));
        // ξ on a 0.2 mm grid and at the cross sections (every 10 mm from distance 0), where the maximum may sit
        let mut w = |y: f64| {
            let n = (cam.a / 2e-4) as i64;
            let sections = ((y - cam.a) / 0.01).ceil() as i64..=((y + cam.a) / 0.01).floor() as i64;
            let vertices = sections.map(|m| m as f64 * 0.01 - y).filter(|xi| xi.abs() < cam.a);
            let grid = (-n..=n).map(|j| j as f64 * 2e-4);
            grid.chain(vertices).map(|xi| reference.profile(y + xi) - rise(&cam, xi)).fold(f64::MIN, f64::max)
        };
        let mut worst: f64 = 0.0;
        // The front wheel from 1 m before the data (distance 0) to 3 m past its end (10 m), the rear 2.6 m behind.
        for i in 0..200 {
            let x = -1.0 + i as f64 * 0.0703;
            let got = road.heights(x, 0.0);
            for (k, xw) in [x, x - 2.6].into_iter().enumerate() {
                let ls = ep.spacing[k];
                let want = 0.5 * (w(xw - ls / 2.0) + w(xw + ls / 2.0));
                worst = worst.max((got[k] - want).abs());
                assert!((got[k] - want).abs() < 1e-4, "{border:?} at {xw}: {} vs {want}", got[k]);
            }
        }
        println!("Belgian block, {border:?}: largest |q_eff − definition| {worst:.1e} m");
    }
}

/// On an OpenCRG track a new spacing (a new load) mid-drive is read as such: from then on the heights are those of
/// a road that had the new spacing from the start, bit for bit, and not the old spacing's.
#[test]
fn a_track_read_with_a_new_spacing_gives_the_new_spacing_s_heights() {
    let mut p = RoadParams { generator: Generator::OpenCrg, ..RoadParams::default() };
    p.crg.border = crg::BorderMode::Repeat;
    p.crg
        .load(std::path::Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/resources/opencrg/belgian_block.crg")))
        .unwrap();
    let vehicle = VehicleParams::default();
    let old = vehicle.tandem_cam();
    let new = EnvelopeParams { spacing: old.spacing.map(|l| 1.3 * l), ..old };
    let [mut changed, mut fresh, mut kept] = [old, new, old].map(|ep| {
        let mut road = Road::new(&p, vehicle.wheelbase()).unwrap();
        road.set_envelope(Some(ep));
        road
    });
    let mut differs = 0;
    for i in 0..3000 {
        let x = i as f64 * 0.0167;
        if i == 1000 {
            changed.set_envelope(Some(new));
        }
        let (a, b, c) = (changed.heights(x, 0.0), fresh.heights(x, 0.0), kept.heights(x, 0.0));
        if i >= 1000 {
            assert_eq!(a.map(f64::to_bits), b.map(f64::to_bits), "x = {x}");
            differs += usize::from(a != c);
        }
    }
    // The premise: the two spacings give different heights on the pavé.
    assert!(differs > 1000, "{differs}");
}
