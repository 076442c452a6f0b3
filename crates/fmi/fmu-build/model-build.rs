//! The build script of every model crate (its Cargo.toml: `build =
//! "../../fmi/fmu-build/model-build.rs"`): the cdylib exports the FMI functions only, and the
//! crate's other targets (the shared describe tool) learn which model the crate binds.
fn main() {
    fmu_build::model_crate_build();
}
