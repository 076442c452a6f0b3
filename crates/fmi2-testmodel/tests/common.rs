//! Loads the test model's cdylib as an importer would, from a directory laid out like an
//! unpacked FMU (modelDescription.xml generated from the same table).
#![allow(dead_code, clippy::unwrap_used, clippy::expect_used)]

use fmi2_export::Model;
use fmi2_host::{Description, Fmu};
use std::path::PathBuf;

pub fn so_path() -> PathBuf {
    // `cargo test` builds the cdylib next to the test binary, in target/<profile>/deps
    // (only `cargo build` copies it up to target/<profile>).
    let exe = std::env::current_exe().unwrap();
    exe.parent().unwrap().join("libfmi2_testmodel.so")
}

pub fn xml() -> String {
    fmi2_export::xml::model_description(&fmi2_testmodel::Oscillator::info()).unwrap()
}

/// A fresh unpacked-FMU directory; `name` makes it unique per test.
pub fn fmu_dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("fmi2-testmodel-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(d.join("resources")).unwrap();
    std::fs::write(d.join("modelDescription.xml"), xml()).unwrap();
    d
}

pub fn load(name: &str) -> Fmu {
    let dir = fmu_dir(name);
    let desc = Description::parse(&xml()).unwrap();
    Fmu::load(&so_path(), desc, &dir).unwrap()
}
