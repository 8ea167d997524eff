//! The tangent map that gives the cam's rest height on smooth roads, against independent answers: the contour's
//! curvature by finite differences, the closed-form tangent point, and the definition by brute force on sines.
use vehicle_ride::ride::tyre::{
    contact_spacing, grid_spacing, tangent_map, Cam, TangentTable, CONTACT_TOLERANCE, GRID_TOLERANCE, TABLE_TOLERANCE,
};

/// The default cam of a 195/65R15: a = b = r0 = 0.31725 m, c = 1.8.
fn cam() -> Cam {
    let r0 = 0.381 / 2.0 + 0.65 * 0.195;
    Cam { a: r0, b: r0, c: 1.8 }
}

/// The contour written out independently: b (1 − (1 − (|ξ|/a)^c)^(1/c)).
fn rise(cam: &Cam, xi: f64) -> f64 {
    cam.b * (1.0 - (1.0 - (xi.abs() / cam.a).powf(cam.c)).powf(1.0 / cam.c))
}

#[test]
fn the_least_curvature_is_the_contour_s_smallest_second_derivative() {
    for c in [1.2, 1.5, 1.8, 2.0, 2.5] {
        let cam = Cam { c, ..cam() };
        let h = 1e-4;
        let numeric = (1..3000)
            .map(|i| i as f64 * cam.a / 3000.0)
            .filter(|xi| xi + h < cam.a)
            .map(|xi| (rise(&cam, xi + h) - 2.0 * rise(&cam, xi) + rise(&cam, xi - h)) / (h * h))
            .fold(f64::INFINITY, f64::min);
        let closed = cam.min_curvature();
        println!("c = {c}: least e'' {closed:.6} 1/m, finite differences {numeric:.6}");
        if c > 2.0 {
            // e'' ~ |ξ|^(c−2) → 0 at the lowest point: the least is 0, approached as ξ → 0.
            let e2 = |xi: f64| (rise(&cam, xi + h) - 2.0 * rise(&cam, xi) + rise(&cam, xi - h)) / (h * h);
            assert!(closed == 0.0 && e2(0.001) < 0.15 * e2(0.1), "c = {c}: {closed}");
            continue;
        }
        // The grid of ξ steps 0.1 mm: its minimum lies within a little of the true one (and above it).
        assert!(
            numeric >= closed - 1e-6 && numeric - closed < 2e-3 * closed.max(1.0),
            "c = {c}: {closed} vs {numeric}"
        );
    }
}

#[test]
fn the_table_moves_a_point_of_w_by_at_most_its_tolerance() {
    for cam in [cam(), Cam { c: 1.3, ..cam() }, Cam { a: 0.2, b: 0.35, c: 2.0 }] {
        let table = TangentTable::new(&cam).expect("a table for a passenger-car cam");
        let kappa = cam.min_curvature();
        let mut worst: f64 = 0.0;
        // Slopes inside the table, on its edge and beyond it (where it takes the closed form), either sign.
        for i in 0..20_011 {
            let s = (i as f64 * 0.618_034).fract() * 2.4 - 1.2;
            let (xi, lift) = cam.tangent_point(s);
            let (xi_t, lift_t) = table.at(s);
            assert_eq!(xi_t.signum(), xi.signum(), "{s}");
            let d = (xi_t - xi).abs();
            // How far the table's point (x − ξ̂, q − ê) lies from w (tangent_table.rs).
            worst = worst.max((lift_t - lift).abs() + s.abs() * d + kappa * d * d);
        }
        println!("{cam:?}: largest error {worst:.2e} m");
        assert!(worst <= TABLE_TOLERANCE, "{cam:?}: {worst}");
    }
}

/// The rest height of `cam` on `q` at Y by brute force: ξ on a 0.01 mm grid (a lower bound within
/// 0.005 mm × the slope, below 1e-7 m here).
fn definition(cam: &Cam, q: impl Fn(f64) -> f64, y: f64) -> f64 {
    let n = (cam.a / 1e-5) as i64;
    (-n..n).map(|i| i as f64 * 1e-5).map(|xi| q(y + xi) - rise(cam, xi)).fold(f64::NEG_INFINITY, f64::max)
}

#[test]
fn the_tangent_map_on_a_sine_is_the_definition_within_its_bound() {
    let cam = cam();
    let table = TangentTable::new(&cam).unwrap();
    let kappa = cam.min_curvature();
    // Sines up to the steepest the map takes (|q''| = κ/2), and a short one beyond it, which it refuses.
    for (amplitude, wavelength) in [(0.005, 1.0), (0.01, 2.0), (0.002, 0.35), (0.0095, 0.63), (0.02, 0.6)] {
        let k = std::f64::consts::TAU / wavelength;
        let q = |x: f64| amplitude * (k * x + 0.3).sin();
        let curvature = amplitude * k * k;
        let Some(spacing) = contact_spacing(curvature, &cam) else {
            assert!(curvature > 0.5 * kappa, "refused a sine of |q''| {curvature} below κ/2 = {}", 0.5 * kappa);
            println!("λ = {wavelength}: |q''| = {curvature:.2} above κ/2, refused");
            continue;
        };
        let (y0, y1) = (0.0, 1.0);
        let n = ((y1 - y0) / grid_spacing(curvature, &cam).unwrap()).ceil() as usize;
        let contacts = (-200..2000).map(|j| {
            let x = -0.2 + j as f64 * spacing;
            (x, q(x), amplitude * k * (k * x + 0.3).cos())
        });
        let nodes = tangent_map(contacts, y0, y1, n, &table).expect("the map covers the span");
        let h = (y1 - y0) / n as f64;
        let mut worst: f64 = 0.0;
        for i in 0..=500 {
            let y = y0 + (y1 - y0) * (i as f64 / 500.0);
            let j = ((y / h) as usize).min(n - 1);
            let got = nodes[j] + (y / h - j as f64) * (nodes[j + 1] - nodes[j]);
            worst = worst.max((got - definition(&cam, q, y)).abs());
        }
        println!("λ = {wavelength}, |q''| = {curvature:.2}: {n} intervals, largest |w − definition| {worst:.1e} m");
        assert!(worst <= CONTACT_TOLERANCE + GRID_TOLERANCE + TABLE_TOLERANCE + 1e-7, "λ = {wavelength}: {worst}");
    }
}

#[test]
fn a_profile_bending_more_than_the_cam_gives_no_map() {
    let cam = cam();
    let table = TangentTable::new(&cam).unwrap();
    // q = 5 x²: q'' = 10 1/m, above the cam's least curvature, so the images Y = x − ξ*(q') fold back.
    let contacts = (-400..400).map(|j| {
        let x = j as f64 * 1e-3;
        (x, 5.0 * x * x, 10.0 * x)
    });
    assert!(tangent_map(contacts, -0.1, 0.1, 100, &table).is_none());
    assert!(contact_spacing(10.0, &cam).is_none() && grid_spacing(10.0, &cam).is_none());
    // A cam of exponent above 2 is flat at its lowest point (e''(0) = 0): no profile bends less.
    assert!(contact_spacing(1e-6, &Cam { c: 2.5, ..cam }).is_none());
}
