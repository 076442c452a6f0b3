//! fmi2DoStep (h = 0.01, default tolerance) through the C ABI of the built shared library
//! against stepping the same model directly in Rust; prints the ratio of this run.

fn main() -> Result<(), String> {
    fmi2_testkit::bench::do_step_vs_direct::<tora_ctrl::CtrlFmu>("ctrl", 0.01)
}
