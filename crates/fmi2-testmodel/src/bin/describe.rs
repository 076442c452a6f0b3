//! Writes this FMU's modelDescription.xml and documentation/index.html (used by `cargo xtask dist`).
fn main() {
    fmi2_export::build_support::describe_main::<fmi2_testmodel::Oscillator>();
}
