//! The committed modelDescription/ copies (FMI 2.0, and FMI 3.0 under fmi3/) are exactly what the variable table generates.

#[test]
fn generated_model_description_matches_the_committed_copy() {
    fmi2_export::build_support::check_committed_description::<testmodel::Oscillator>().unwrap();
}

#[test]
fn generated_fmi3_model_description_matches_the_committed_copy() {
    let (path, xml) = fmi3_export::build_support::description::<testmodel::Oscillator>().unwrap();
    fmi2_export::build_support::check_committed(&path, &xml).unwrap();
}
