//! Writes this FMU's modelDescription.xml and documentation/index.html (used by `cargo
//! xtask dist`): FMI 2.0, or FMI 3.0 with `--fmi3`.
fn main() {
    fmi2_export::build_support::describe_main::<testmodel::Oscillator>(&[(
        "--fmi3",
        fmi3_export::build_support::describe_into::<testmodel::Oscillator>,
    )]);
}
