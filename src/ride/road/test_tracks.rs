//! Tracks the road's unit tests drive on.
use crg::BorderMode;

use super::opencrg::OpenCrg;
use super::{Generator, RoadParams};

/// The shipped Belgian block's track (v = 0) with border mode `border`.
pub(super) fn belgian_block(border: BorderMode) -> OpenCrg {
    let mut p = RoadParams { generator: Generator::OpenCrg, ..RoadParams::default() };
    p.crg.border = border;
    p.crg
        .load(std::path::Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/resources/opencrg/belgian_block.crg")))
        .unwrap();
    OpenCrg::new(&p.crg).unwrap()
}
