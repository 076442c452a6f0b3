//! Loads the test model's cdylib as an importer would, from a directory laid out like an
//! unpacked FMU (modelDescription.xml generated from the same table).
#![allow(dead_code, clippy::unwrap_used, clippy::expect_used)]

use fmi2_host::Fmu;

pub fn xml() -> String {
    fmi2_export::xml::model_description(&fmu_core::described_model::<testmodel::Oscillator>())
        .unwrap()
}

pub fn load(name: &str) -> Fmu {
    fmi2_testkit::load::<testmodel::Oscillator>(name).unwrap()
}
