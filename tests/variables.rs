//! The variable table agrees with the physics' own rules: the limits the description advertises are the
//! limits the model enforces.

use vehicle_ride::fmi2::{Kind, Model};
use vehicle_ride::fmu::RideModel;
use vehicle_ride::ride::{Rule, VehicleParams};

#[test]
fn advertised_minimum_is_the_physics_rule_for_every_vehicle_parameter() {
    let mut checked = 0;
    for v in RideModel::variables() {
        if let (Some(rule), Kind::Real { min, max, .. }) = (VehicleParams::rule_of(v.name), &v.kind) {
            assert_eq!(*min, rule.min(), "{}: description min vs rule {:?}", v.name, rule);
            assert_eq!(*max, rule.max(), "{}: description max vs rule {:?}", v.name, rule);
            checked += 1;
        }
    }
    assert_eq!(checked, VehicleParams::default().rules().len());
}

#[test]
fn every_rule_is_enforced_by_the_setter() {
    // A value just past each rule's bound is refused by the table's setter with the variable's name.
    let mut model = RideModel::default();
    for v in RideModel::variables() {
        let (Some(rule), Kind::Real { set: Some(set), .. }) = (VehicleParams::rule_of(v.name), &v.kind) else {
            continue;
        };
        // a Positive rule states no min (FMI 2.0's is inclusive): its setter refuses 0 itself
        let edge = if rule == Rule::Positive { 0.0 } else { f64::NEG_INFINITY };
        for bad in [f64::NAN, f64::INFINITY, rule.min().map_or(edge, |m| m - 1.0)] {
            let err = set(&mut model, bad).expect_err(v.name);
            assert!(err.message.starts_with(v.name), "{}: {}", v.name, err.message);
        }
    }
    assert_eq!(model.vehicle, VehicleParams::default(), "refused values must not be stored");
}

#[test]
fn variables_page_is_current() {
    use vehicle_ride::description::{markdown, variables_markdown};
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/docs/variables.md");
    let text = std::fs::read_to_string(path).expect("docs/variables.md");
    let spliced =
        markdown::splice(&text, &variables_markdown::<RideModel>()).expect("docs/variables.md has the table marks");
    assert!(
        spliced == text,
        "docs/variables.md's variable table is stale: run `cargo run --bin model-description -- --readme docs/variables.md`"
    );
}

/// Each Integer twin of an enumeration (for importers that ignore Enumerations, e.g. libcosim) reads what the
/// enumeration reads and sets what it sets, either way round, and refuses a bad value in its own name.
#[test]
fn integer_twins_mirror_their_enumerations() {
    let table = RideModel::variables();
    let integer = |name: &str| match table.iter().find(|v| v.name == name).map(|v| &v.kind) {
        Some(Kind::Integer { get, set, .. }) | Some(Kind::Enumeration { get, set, .. }) => (*get, *set),
        _ => panic!("{name} is not an Integer or Enumeration variable"),
    };
    for (enumeration, twin, values) in [
        ("road.class", "road.classCode", 1..=9),
        ("road.generator", "road.generatorCode", 1..=5),
        ("road.crg.borderMode", "road.crg.borderModeCode", 1..=4),
        ("tire.enveloping", "tire.envelopingCode", 1..=2),
    ] {
        let (get_e, set_e) = integer(enumeration);
        let (get_t, set_t) = integer(twin);
        let (set_e, set_t) = (set_e.unwrap(), set_t.unwrap());
        for v in values.clone() {
            let mut m = RideModel::default();
            set_t(&mut m, v).unwrap();
            assert_eq!((get_e(&m), get_t(&m)), (v, v), "{twin} = {v}");
            let mut m = RideModel::default();
            set_e(&mut m, v).unwrap();
            assert_eq!((get_e(&m), get_t(&m)), (v, v), "{enumeration} = {v}");
        }
        let mut m = RideModel::default();
        let err = set_t(&mut m, values.end() + 1).expect_err(twin);
        assert!(err.message.starts_with(twin), "{}", err.message);
    }
    let (get_e, _) = integer("comfort.reaction");
    let (get_t, _) = integer("comfort.reactionCode");
    let m = RideModel::default();
    assert_eq!(get_e(&m), get_t(&m));
}
