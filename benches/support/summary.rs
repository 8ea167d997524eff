//! The closing summary: the targets against the medians measured above, printed, never asserted.

use super::capi::real_output_vrs;
use super::{median, H, RUN, SAMPLES};

/// The quartiles of the samples of `id` (at least four of them).
fn quartiles(id: &str) -> Option<[f64; 3]> {
    let mut v = SAMPLES.lock().unwrap().get(id)?.clone();
    v.sort_by(f64::total_cmp);
    (v.len() >= 4).then(|| [v[v.len() / 4], v[v.len() / 2], v[3 * v.len() / 4]])
}

fn verdict(ok: bool) -> &'static str {
    if ok {
        "met"
    } else {
        "MISSED"
    }
}

pub(super) fn summary(test_mode: bool) {
    let m = |id: &str| median(id).unwrap_or(f64::NAN);
    let step = m("step/capi_10ms");
    let sim = m("step/simulation_10ms");
    let road = m("step/road_heights");
    let floor = m("floor/nalgebra");
    let hand = m("floor/hand_loop");
    let init60m = m("init/exit_60m") / 1e6;
    let init = m("init/exit_60km") / 1e6;
    let whole = m("init/whole_60km") / 1e6;
    let set = m("param/set_stiffness") / 1e3;
    let set_step = m("param/set_stiffness_and_step_1ms") / 1e3;
    let step1 = m("param/step_1ms");
    let get = m("io/get_all_outputs");
    let n_out = real_output_vrs().len();
    let hour = step * 3.6e6 / 1e9;
    let sim_crg = m("step/simulation_10ms_opencrg");
    let road_crg = m("step/road_heights_opencrg");
    println!();
    println!(
        "OpenCRG road (Belgian block, Repeat) per internal step: {sim_crg:.1} ns vs {sim:.1} ns Spectral ({:+.1} %); \
         road heights alone {road_crg:.1} ns vs {road:.1} ns",
        100.0 * (sim_crg / sim - 1.0)
    );
    let (lin, lin_crg) = (m("step/simulation_10ms_linear"), m("step/simulation_10ms_opencrg_linear"));
    println!(
        "   contact and stops off (no events on either road): OpenCRG {lin_crg:.1} ns vs Spectral {lin:.1} ns, \
         ratio {:.3} (target: within 10 %: {})",
        lin_crg / lin,
        verdict(lin_crg <= 1.1 * lin)
    );
    let (cam, cam_crg) = (m("step/simulation_10ms_linear_cam"), m("step/simulation_10ms_opencrg_linear_cam"));
    println!(
        "   tandem-cam tyre, contact and stops off: Spectral {cam:.1} ns = {:.2} × PointContact, Belgian block \
         {cam_crg:.1} ns = {:.2} × (target ≤ 1.10 on both: {}, {})",
        cam / lin,
        cam_crg / lin_crg,
        verdict(cam <= 1.1 * lin),
        verdict(cam_crg <= 1.1 * lin_crg)
    );
    let quartiles =
        |id: &str| quartiles(id).map_or("-".into(), |[a, b, c]| format!("{b:.2} × (quartiles {a:.2}–{c:.2})"));
    println!(
        "   the same from pairs of 10 s runs in turn, median of the ratios: Spectral {}, Belgian block {}",
        quartiles("pairs/cam_spectral"),
        quartiles("pairs/cam_opencrg")
    );
    println!(
        "   the same for a second instance on the Spectral road, reading w from the store: {}",
        quartiles("pairs/cam_spectral_store")
    );
    println!(
        "   the cam's w made by a first instance, per metre driven: Spectral {:.0} ns/m, Belgian block {:.0} ns/m",
        m("step/envelope_generation_spectral"),
        m("step/envelope_generation_opencrg")
    );
    println!(
        "   held by one instance for the cam (sampled profile and w, 8 bytes a value): Spectral {:.0} KiB, Belgian \
         block {:.0} KiB",
        m("memory/spectral") / 1024.0,
        m("memory/opencrg") / 1024.0
    );
    println!("== targets, medians of the samples above; printed, never asserted ==");
    if test_mode {
        println!(
            "   (criterion test mode: each benchmark ran once, nothing was measured; run `cargo bench --bench fmu`)"
        );
        return;
    }
    println!("per internal step through the C API (10 ms comm steps): {step:8.1} ns  (class C, contact and stops on)");
    println!("   same, linear model (contact and stops off, as before):  {:8.1} ns", m("step/capi_10ms_linear"));
    println!(
        "   class A, no events: contact and stops on {:8.1} ns, linear {:8.1} ns",
        m("step/calm_contact"),
        m("step/calm_linear")
    );
    println!("   Simulation::advance_to, no FMI layer:                   {sim:8.1} ns");
    println!(
        "   Road::heights alone:                                    {road:8.1} ns  (stencils advanced along the grid)"
    );
    println!("   same heights looked up afresh (before the road cache):  {:8.1} ns", m("step/road_fresh_lookup"));
    println!("   floor, nalgebra x = Φx + Γu u + Γw w:                    {floor:8.1} ns");
    println!("   floor, hand-written 26×30 loop:                         {hand:8.1} ns");
    let floor12 = m("floor/hand_loop_12");
    println!("   floor, the vehicle's own 12 states, 12×16 loop:         {floor12:8.1} ns");
    let dense = m("floor/discrete_step_dense");
    println!("   Discrete::step_dense (the dense-matrix step):           {dense:8.1} ns");
    let by_ref = m("floor/nalgebra_by_ref");
    let dstep = m("floor/discrete_step");
    println!("   Discrete::step (blocked kernel) behind an opaque ref.:  {dstep:8.1} ns");
    println!("   proposed Discrete::step through references:             {by_ref:8.1} ns");
    let ratio = step / floor;
    println!("   ratio C API / nalgebra floor = {ratio:.2} (target ≤ 2): {}", verdict(ratio <= 2.0));
    println!("   ratio C API / hand-loop floor = {:.2}", step / hand);
    let r12 = m("step/capi_10ms_linear") / floor12;
    println!("   ratio C API (linear) / 12-state floor = {r12:.2} (target ≤ 3): {}", verdict(r12 <= 3.0));
    // What the per-step targets leave for everything but the exact step's own products (road, screen, statistics,
    // FMI calls, reads): the kernel alone, which every exact step of the 26 states must run.
    println!(
        "   the exact kernel alone (Discrete::step) = {:.2} × the 12-state floor; an hour of it alone {:.3} s \
         (the hour target < 0.36 s allows {:.0} ns per step in all)",
        dstep / floor12,
        dstep * 3.6e6 / 1e9,
        0.36e9 / 3.6e6
    );
    // The C-host hour (benches/c/hour_host.c) per internal step: the step, and every 10 steps a first read of all
    // Real outputs after fmi2DoStep; against the kernel that every exact step of the 26 states runs.
    let first_read = m("io/set_inputs_then_get_all_outputs") - m("io/set_inputs");
    let hour_step = step + first_read / 10.0;
    println!(
        "   per internal step of the C-host hour (fmi2DoStep, all {n_out} Real outputs read every 10 ms) = {hour_step:.1} \
         ns = {:.2} × the exact kernel alone (target ≤ 2, printed only): {}",
        hour_step / dstep,
        verdict(hour_step / dstep <= 2.0)
    );
    println!(
        "one simulated hour at 1 ms, extrapolated: {hour:.3} s (target < 0.5 s): {}  [measure: examples/hour_drive.rs]",
        verdict(hour < 0.5)
    );
    println!("fmi2ExitInitializationMode, 60 km drive: {init:.3} ms (60 m: {init60m:.3} ms; whole lifecycle {whole:.3} ms) (target < 50 ms): {}", verdict(init < 50.0));
    let ms = |id: &str| m(id) / 1e6;
    let (first_exit, repeated_exit) = (ms("setup/first_exit"), ms("setup/repeated_exit"));
    println!(
        "instantiate → fmi2ExitInitializationMode: first instance {first_exit:.3} ms, repeated {repeated_exit:.3} ms \
         (target ≤ 2 ms): {}",
        verdict(repeated_exit <= 2.0)
    );
    let (first_run, run) = (ms("setup/first_run_40s"), ms("setup/repeated_run_40s"));
    let (first_step, step40) = (ms("setup/first_step_40s"), ms("setup/repeated_step_40s"));
    let floor40 = m("step/capi_10ms") * RUN / H / 1e6;
    println!(
        "a {RUN:.0} s run (instantiate → one fmi2DoStep → before free): first {first_run:.2} ms (its step \
         {first_step:.2} ms), repeated {run:.2} ms (its step {step40:.2} ms) = {:.2} × the repeated step alone, \
         {:.2} × {:.0} steady internal steps ({floor40:.2} ms) (target ≤ 1.2): {}",
        run / step40,
        run / floor40,
        RUN / H,
        verdict(run <= 1.2 * step40)
    );
    println!("parameter change (fmi2SetReal stiffness → rebuild): {set:.2} µs; with one 1 ms step {set_step:.2} µs (step alone {step1:.0} ns)");
    let first = m("io/set_inputs_then_get_all_outputs") - m("io/set_inputs");
    println!(
        "fmi2GetReal of all {n_out} Real outputs after another call (every value evaluated): {first:.0} ns \
         ({:.1} ns per value); again, from the stored values: {get:.0} ns",
        first / n_out as f64
    );
}
