//! The per-step path (set inputs, fmi2DoStep, get outputs) through the layer's exported
//! functions never allocates nor frees, counted by a global allocator over 10^4 steps.

use tora_plant::PlantFmu;

/// The value references, as the table hands them out.
static R: std::sync::LazyLock<tora_plant::Refs> =
    std::sync::LazyLock::new(<PlantFmu as fmi2_export::Model>::refs);

#[global_allocator]
static COUNTING: fmi2_testkit::alloc::Counting = fmi2_testkit::alloc::Counting;

#[test]
fn ten_thousand_steps_allocate_nothing() {
    let guid = fmi2_export::xml::guid(&fmu_core::described_model::<PlantFmu>()).unwrap();
    let input = |t: f64, u: &mut [f64]| {
        u[0] = 0.1 * (0.7 * t).sin();
        u[1] = 0.0;
    };
    let outs = [R.x[0], R.x[1], R.x[2], R.x[3], R.y, R.f_d];
    let counts = fmi2_testkit::alloc::per_step_allocations(
        &fmi2_testkit::linked_exports!(),
        &guid,
        &[R.u, R.f_ext],
        input,
        &outs,
        0.01,
        10_000,
    );
    assert_eq!(
        counts,
        (0, 0),
        "the per-step path allocated (allocations, frees)"
    );
}
