//! The committed modelDescription/fmi2_testmodel.xml is exactly what the variable table generates.

#[test]
fn generated_model_description_matches_the_committed_copy() {
    fmi2_export::build_support::check_committed_description::<fmi2_testmodel::Oscillator>()
        .unwrap();
}
