//! The describe tool of every model crate (its Cargo.toml: `[[bin]] path =
//! "../../fmi/fmu-build/describe.rs"`): `describe <dir>` writes the model's FMI 2.0
//! modelDescription.xml and documentation/index.html into `dir`, `describe <dir> --fmi3`
//! the FMI 3.0 ones. The packager runs it; the shipped binaries are never loaded.

mod bound {
    // `pub type Model = <the crate's lib>::<its [package.metadata.fmu] model>;`, written by
    // the build script.
    include!(concat!(env!("OUT_DIR"), "/bound_model.rs"));
}

fn main() {
    fmu_build::describe_main(&[
        (
            "",
            fmi2_export::build_support::describe_into::<bound::Model>,
        ),
        (
            "--fmi3",
            fmi3_export::build_support::describe_into::<bound::Model>,
        ),
    ]);
}
