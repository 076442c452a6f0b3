//! The committed C header of the exports is exactly what build.rs generates with cbindgen.

#[test]
fn generated_header_matches_the_committed_copy() {
    let generated = std::fs::read_to_string(env!("FMI2_EXPORTS_HEADER")).unwrap();
    fmu_build::check_committed("include/fmi2_exports.h", &generated).unwrap();
    // Every function of both interfaces (FMI 2.0 sections 2.1, 3.2, 4.2) is declared.
    const ALL: [&str; 44] = [
        "GetTypesPlatform",
        "GetVersion",
        "SetDebugLogging",
        "Instantiate",
        "FreeInstance",
        "SetupExperiment",
        "EnterInitializationMode",
        "ExitInitializationMode",
        "Terminate",
        "Reset",
        "GetReal",
        "GetInteger",
        "GetBoolean",
        "GetString",
        "SetReal",
        "SetInteger",
        "SetBoolean",
        "SetString",
        "GetFMUstate",
        "SetFMUstate",
        "FreeFMUstate",
        "SerializedFMUstateSize",
        "SerializeFMUstate",
        "DeSerializeFMUstate",
        "GetDirectionalDerivative",
        "EnterEventMode",
        "NewDiscreteStates",
        "EnterContinuousTimeMode",
        "CompletedIntegratorStep",
        "SetTime",
        "SetContinuousStates",
        "GetDerivatives",
        "GetEventIndicators",
        "GetContinuousStates",
        "GetNominalsOfContinuousStates",
        "SetRealInputDerivatives",
        "GetRealOutputDerivatives",
        "DoStep",
        "CancelStep",
        "GetStatus",
        "GetRealStatus",
        "GetIntegerStatus",
        "GetBooleanStatus",
        "GetStringStatus",
    ];
    for f in ALL {
        assert!(
            generated.contains(&format!(" fmi2{f}(")) || generated.contains(&format!("*fmi2{f}(")),
            "fmi2{f} missing"
        );
    }
}
