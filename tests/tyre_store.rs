//! The tandem cam's w is shared: a second road on the same parameters reads the first one's w from the process's
//! store, and gets the bits it would have made itself (the store emptied and turned off).
use vehicle_ride::ride::road::{
    clear_shared_envelopes, set_shared_envelope_limit, shared_envelopes, Generator, Road, RoadParams, DEFAULT_LIMIT_MIB,
};
use vehicle_ride::ride::VehicleParams;

fn belgian_block() -> RoadParams {
    let mut p = RoadParams { generator: Generator::OpenCrg, ..RoadParams::default() };
    p.crg.border = crg::BorderMode::Repeat;
    p.crg
        .load(std::path::Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/resources/opencrg/belgian_block.crg")))
        .unwrap();
    p
}

/// Effective heights along 30 m, read every 13.7 mm, as bits.
fn drive(params: &RoadParams) -> Vec<[u64; 2]> {
    let vehicle = VehicleParams::default();
    let mut road = Road::new(params, vehicle.wheelbase()).unwrap();
    road.set_envelope(Some(vehicle.tandem_cam()));
    (0..2190).map(|i| road.heights(i as f64 * 0.0137, 0.0).map(f64::to_bits)).collect()
}

// One test: the store and its counts are the process's.
#[test]
fn a_second_road_reads_the_first_one_s_w_and_it_is_the_w_it_would_make() {
    for (store, params) in [(0, RoadParams::default()), (1, belgian_block())] {
        clear_shared_envelopes();
        let first = drive(&params);
        let made = shared_envelopes()[store];
        assert!(made.misses > 0 && made.entries > 0, "{made:?}");
        let second = drive(&params);
        let served = shared_envelopes()[store];
        assert_eq!(served.misses, made.misses, "the second road made nothing");
        assert!(served.hits > made.hits);
        assert!(first == second, "store {store}: the served w differs");
        set_shared_envelope_limit(0);
        clear_shared_envelopes();
        let alone = drive(&params);
        assert_eq!(shared_envelopes()[store].entries, 0);
        assert!(first == alone, "store {store}: w made alone differs");
        set_shared_envelope_limit(DEFAULT_LIMIT_MIB << 20);
    }
}
