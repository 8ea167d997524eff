//! The Oscillator FMU against its closed form, through the fmi-cs layer's safe `Instance`, and its
//! committed description against its table.

use fmi_cs::description::cli;
use fmi_cs::fmi2::instance::InstantiateArgs;
use fmi_cs::fmi2::types::fmi2Type;
use fmi_cs::fmi2::{Instance, Model, Status};
use oscillator::Oscillator;

/// x(t) for constant force `f` from t = 0 (see the crate docs).
fn closed_form(m: f64, k: f64, c: f64, x0: f64, v0: f64, f: f64, t: f64) -> f64 {
    let sigma = c / (2.0 * m);
    let wd = (k / m - sigma * sigma).sqrt();
    let a = x0 - f / k;
    let b = (v0 + sigma * a) / wd;
    f / k + (-sigma * t).exp() * (a * (wd * t).cos() + b * (wd * t).sin())
}

fn instance() -> Box<Instance<Oscillator>> {
    Instance::instantiate(InstantiateArgs {
        instance_name: Ok("osc"),
        fmu_type: fmi2Type::fmi2CoSimulation,
        guid: Ok(Oscillator::guid()),
        resource_location: None,
        callbacks: None,
        visible: false,
        logging_on: false,
    })
    .expect("instantiates")
}

fn set(i: &mut Instance<Oscillator>, vr: u32, v: f64) -> Status {
    i.set_real(Ok(&[vr]), Ok(&[v]))
}

fn get(i: &mut Instance<Oscillator>, vr: u32) -> f64 {
    let mut out = [f64::NAN];
    assert_eq!(i.get_real(Ok(&[vr]), Ok(&mut out)), Status::Ok);
    out[0]
}

#[test]
fn uneven_steps_follow_the_closed_form() {
    let (m, k, c, x0, v0, f) = (2.0, 300.0, 3.0, 0.05, -0.4, 12.0);
    let mut i = instance();
    assert_eq!(i.setup_experiment(None, 0.0, None), Status::Ok);
    assert_eq!(i.enter_initialization_mode(), Status::Ok);
    for (vr, v) in [(0, m), (1, k), (2, c), (3, x0), (4, v0), (5, f)] {
        assert_eq!(set(&mut i, vr, v), Status::Ok);
    }
    assert_eq!(i.exit_initialization_mode(), Status::Ok);
    let (mut t, mut worst) = (0.0_f64, 0.0_f64);
    for n in 0..3000 {
        let h = [0.001, 0.0037, 0.01, 0.0004][n % 4];
        assert_eq!(i.do_step(t, h, true), Status::Ok);
        t += h;
        worst = worst.max((get(&mut i, 6) - closed_form(m, k, c, x0, v0, f, t)).abs());
    }
    // Amplitude ~0.05 m: each exact step adds rounding of ~1e-17 m, 3000 steps stay below 1e-13 m.
    assert!(worst < 1e-13, "largest deviation {worst:e} m over {t} s");
    // Newton's law at the end, through the outputs.
    let a = (f - c * get(&mut i, 7) - k * get(&mut i, 6)) / m;
    assert_eq!(get(&mut i, 8), a);
}

#[test]
fn overdamped_parameters_are_refused_with_the_rule() {
    let mut i = instance();
    assert_eq!(i.setup_experiment(None, 0.0, None), Status::Ok);
    assert_eq!(i.enter_initialization_mode(), Status::Ok);
    assert_eq!(set(&mut i, 2, 30.0), Status::Ok);
    assert_eq!(i.exit_initialization_mode(), Status::Error);
    assert_eq!(set(&mut i, 0, -1.0), Status::Error);
    assert_eq!(set(&mut i, 3, f64::NAN), Status::Error);
}

#[test]
fn committed_model_description_is_current() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(cli::DEFAULT_DESCRIPTION_PATH);
    if let Err(e) = cli::check_file::<Oscillator>(&path) {
        panic!("{e}\n(run `cargo run -p oscillator-fmu --bin oscillator-description` in fmus/oscillator)");
    }
}

#[test]
fn committed_fmi3_model_description_is_current() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(cli::DEFAULT_FMI3_DESCRIPTION_PATH);
    if let Err(e) = cli::check_file_for::<Oscillator>(cli::Standard::Fmi3, &path) {
        panic!("{e}\n(run `cargo run -p oscillator-fmu --bin oscillator-description -- --fmi3` in fmus/oscillator)");
    }
}
