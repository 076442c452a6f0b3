//! The per-step path (set inputs, fmi2DoStep, get outputs) through the layer's exported
//! functions never allocates nor frees, counted by a global allocator over 10^4 steps.

use tora_ctrl::CtrlFmu;

/// The value references, as the table hands them out.
static V: std::sync::LazyLock<tora_ctrl::Refs> =
    std::sync::LazyLock::new(<CtrlFmu as fmi2_export::Model>::refs);

#[global_allocator]
static COUNTING: fmi2_testkit::alloc::Counting = fmi2_testkit::alloc::Counting;

#[test]
fn ten_thousand_steps_allocate_nothing() {
    let guid = fmi2_export::xml::guid(&fmu_core::described_model::<CtrlFmu>()).unwrap();
    let input = |t: f64, x: &mut [f64]| {
        x.copy_from_slice(&[
            0.01 * t.sin(),
            0.01 * t.cos(),
            0.5 * (1.0 - (-t).exp()),
            0.5 * (-t).exp(),
            0.5,
        ]);
    };
    let counts = fmi2_testkit::alloc::per_step_allocations(
        &fmi2_testkit::linked_exports!(),
        &guid,
        &[V.x[0], V.x[1], V.x[2], V.x[3], V.reference],
        input,
        &[V.u, V.f_d_hat, V.e_p, V.v_p, V.v_s],
        0.01,
        10_000,
    );
    assert_eq!(
        counts,
        (0, 0),
        "the per-step path allocated (allocations, frees)"
    );
}
