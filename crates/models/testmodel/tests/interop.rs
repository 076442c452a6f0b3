//! What real importers do that the layer must tolerate: edited
//! modelDescription.xml files, odd resource locations, solvers that retry, debug-logging
//! category lists, and panics that must stay off the host's stderr.

mod common;

use fmi2_host::{DISCARD, ERROR, Kind, OK};

/// The value references, as the table hands them out.
static R: std::sync::LazyLock<testmodel::Refs> =
    std::sync::LazyLock::new(<testmodel::Oscillator as fmi2_export::Model>::refs);

/// The GUID is the consistency check; tools edit the XML and must still load it.
#[test]
fn an_edited_model_description_with_the_same_guid_is_accepted() {
    type Edit = fn(&str) -> String;
    let edits: [(&str, Edit); 4] = [
        ("crlf", |x| x.replace('\n', "\r\n")),
        ("description", |x| {
            x.replace("angular frequency", "edited by a tool")
        }),
        ("start", |x| x.replace("start=\"0.5\"", "start=\"0.25\"")),
        ("renamed", |x| x.replace("name=\"omega\"", "name=\"w0\"")),
    ];
    for (tag, edit) in edits {
        let fmu = common::load(&format!("edited-{tag}"));
        let path = fmu.dir.join("modelDescription.xml");
        let xml = std::fs::read_to_string(&path).unwrap();
        let edited = edit(&xml);
        assert_ne!(edited, xml, "{tag}: the edit changed nothing");
        std::fs::write(&path, edited).unwrap();
        let i = fmu
            .instantiate("a", Kind::CoSimulation, false)
            .unwrap_or_else(|(e, _)| panic!("{tag}: {e}"));
        assert_eq!(i.init(None, None), OK, "{tag}");
        assert_eq!(i.do_step(0.0, 0.1), OK, "{tag}");
    }
}

/// NULL, "", a plain path, a Windows path or another scheme: the test model needs
/// no resources, so every one of them gives a working instance.
#[test]
fn any_resource_location_is_accepted_by_a_model_that_needs_no_resources() {
    let fmu = common::load("resloc");
    let plain = fmu.dir.join("resources").display().to_string();
    let odd = [
        None,
        Some(""),
        Some(plain.as_str()),
        Some("C:\\fmus\\osc\\resources"),
        Some("http://example.com/resources/"),
        Some("file://remotehost/share/resources"),
        Some("file:relative/resources"),
    ];
    for loc in odd {
        let i = fmu
            .instantiate_with("a", Kind::CoSimulation, &fmu.desc.guid, loc, false)
            .unwrap_or_else(|(e, _)| panic!("{loc:?}: {e}"));
        assert_eq!(i.init(None, None), OK, "{loc:?}");
        assert_eq!(i.do_step(0.0, 0.1), OK, "{loc:?}");
    }
}

/// A non-finite derivative in Model Exchange is fmi2Discard, and the instance
/// stays in Continuous-Time Mode so that the solver can retry with a smaller step.
#[test]
fn a_non_finite_derivative_is_discarded_and_the_solver_may_retry() {
    let fmu = common::load("me-nan");
    let i = fmu.instantiate("osc", Kind::ModelExchange, false).unwrap();
    assert_eq!(i.set_real(&[R.omega], &[1e3]), OK);
    assert_eq!(i.init(None, None), OK);
    let l = &fmu.lib;
    let mut dx = [0.0; 2];
    // SAFETY: valid handle and arrays of the FMU's length (2 states).
    unsafe {
        assert_eq!(l.fmi2EnterContinuousTimeMode(i.c), OK);
        // v' = -omega^2 x + u overflows to -inf at x = 1e308.
        assert_eq!(l.fmi2SetContinuousStates(i.c, [1e308, 0.0].as_ptr(), 2), OK);
        assert_eq!(l.fmi2GetDerivatives(i.c, dx.as_mut_ptr(), 2), DISCARD);
        let m = i.log.take();
        assert!(
            m.iter()
                .any(|m| m.status == DISCARD && m.text.contains("derivative of v")),
            "{m:?}"
        );
        // Retry from a sane state: still in Continuous-Time Mode, everything works.
        assert_eq!(l.fmi2SetTime(i.c, 0.5), OK);
        assert_eq!(l.fmi2SetContinuousStates(i.c, [1.0, 0.0].as_ptr(), 2), OK);
        assert_eq!(l.fmi2GetDerivatives(i.c, dx.as_mut_ptr(), 2), OK);
        assert_eq!(dx, [0.0, -1e6]);
    }
}

/// Reading an output during initialization with an invalid parameter is
/// fmi2Discard and leaves the instance usable; the corrected value is then accepted.
#[test]
fn an_invalid_parameter_read_during_initialization_is_not_fatal() {
    let fmu = common::load("init-get");
    let i = fmu.instantiate("osc", Kind::CoSimulation, false).unwrap();
    assert_eq!(i.setup(None, 0.0, None), OK);
    assert_eq!(i.enter_init(), OK);
    // omega = 0 passes min/max but the model's build refuses it.
    assert_eq!(i.set_real(&[R.omega], &[0.0]), OK);
    let mut y = [0.0];
    assert_eq!(i.get_real(&[R.y], &mut y), DISCARD);
    let m = i.log.take();
    assert!(
        m.iter()
            .any(|m| m.status == DISCARD && m.text.contains("omega = 0 is not allowed")),
        "{m:?}"
    );
    assert_eq!(i.set_real(&[R.omega], &[2.0]), OK);
    assert_eq!(i.get_real(&[R.y], &mut y), OK);
    assert_eq!(i.exit_init(), OK);
    assert_eq!(i.do_step(0.0, 0.1), OK);
    // Left uncorrected, fmi2ExitInitializationMode refuses it with fmi2Error.
    let j = fmu.instantiate("osc2", Kind::CoSimulation, false).unwrap();
    assert_eq!(j.set_real(&[R.omega], &[0.0]), OK);
    assert_eq!(j.init(None, None), ERROR);
}

fn set_logging(i: &fmi2_host::Instance<'_>, on: bool, cats: &[&core::ffi::CStr]) -> u32 {
    let ptrs: Vec<_> = cats.iter().map(|c| c.as_ptr()).collect();
    // SAFETY: valid handle and an array of NUL-terminated strings.
    unsafe {
        i.fmu
            .lib
            .fmi2SetDebugLogging(i.c, i32::from(on), ptrs.len(), ptrs.as_ptr())
    }
}

/// Fmi2SetDebugLogging(true, n > 0, list) logs exactly the listed categories.
#[test]
fn a_category_list_restricts_logging_to_the_listed_categories() {
    let fmu = common::load("logrestrict");
    let i = fmu.instantiate("osc", Kind::CoSimulation, true).unwrap();
    assert_eq!(set_logging(&i, true, &[c"logEvents"]), OK);
    assert_eq!(i.init(None, None), OK);
    let m = i.log.take();
    assert!(
        !m.is_empty() && m.iter().all(|m| m.category == "logEvents"),
        "{m:?}"
    );
    // A discard is not in the list: silent.
    assert_eq!(i.set_real(&[R.u], &[f64::NAN]), DISCARD);
    assert!(i.log.take().is_empty());
    // Now only discards.
    assert_eq!(set_logging(&i, true, &[c"logStatusDiscard"]), OK);
    assert_eq!(i.set_real(&[R.u], &[f64::NAN]), DISCARD);
    assert_eq!(i.terminate(), OK);
    let m = i.log.take();
    assert!(m.len() == 1 && m[0].category == "logStatusDiscard", "{m:?}");
    // (false, list) switches the listed ones off and leaves the others.
    assert_eq!(
        set_logging(&i, true, &[c"logStatusDiscard", c"logEvents"]),
        OK
    );
    assert_eq!(set_logging(&i, false, &[c"logStatusDiscard"]), OK);
    assert_eq!(i.reset(), OK);
    assert_eq!(i.set_real(&[R.u], &[f64::NAN]), DISCARD);
    let m = i.log.take();
    assert!(m.len() == 1 && m[0].category == "logEvents", "{m:?}");
}

/// A panic inside the FMU is reported through the logger only. The check runs
/// in a child process (this test binary again) whose stderr is read whole.
#[test]
fn a_caught_panic_reaches_the_logger_and_not_the_host_stderr() {
    const NAME: &str = "a_caught_panic_reaches_the_logger_and_not_the_host_stderr";
    if std::env::var_os("FMI2_PANIC_CHILD").is_some() {
        let fmu = common::load("panic-quiet");
        let i = fmu.instantiate("osc", Kind::CoSimulation, false).unwrap();
        assert_eq!(i.init(None, None), OK);
        assert_eq!(i.set_boolean(&[R.panic], &[true]), OK);
        assert_eq!(i.do_step(0.0, 0.1), ERROR);
        let m = i.log.take();
        assert!(
            m.iter().any(|m| m.status == ERROR
                && m.text.contains("injected panic")
                && m.text.contains("src/lib.rs:")),
            "{m:?}"
        );
        // The callbacks pointer NULL: no instance, and nothing printed either.
        // SAFETY: a deliberately NULL callbacks pointer, refused by the FMU.
        let c = unsafe {
            fmu.lib.fmi2Instantiate(
                c"x".as_ptr(),
                1,
                c"{}".as_ptr(),
                std::ptr::null(),
                std::ptr::null(),
                0,
                0,
            )
        };
        assert!(c.is_null());
        return;
    }
    let out = std::process::Command::new(std::env::current_exe().unwrap())
        .args(["--exact", NAME, "--nocapture", "--test-threads=1"])
        .env("FMI2_PANIC_CHILD", "1")
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        out.status.success(),
        "child failed: {}\n{stderr}",
        String::from_utf8_lossy(&out.stdout)
    );
    assert!(
        String::from_utf8_lossy(&out.stdout).contains("1 passed"),
        "the child ran no test"
    );
    assert!(
        stderr.trim().is_empty(),
        "the FMU wrote to stderr: {stderr}"
    );
}

/// The GUID (a SHA-256 of the XML) is computed once per process and kept, not
/// on every fmi2Instantiate.
#[test]
fn the_guid_is_computed_once_and_kept() {
    use fmi2_export::Exported;
    static F: fmi2_export::Export<testmodel::Oscillator> =
        fmi2_export::Export::new(fmi2_export::model::checked_guid);
    let a = F.id().unwrap();
    let b = F.id().unwrap();
    assert_eq!(a.as_ptr(), b.as_ptr(), "the second call built a new string");
    assert_eq!(a, common::load("guid").desc.guid);
}

/// A logger that prints the raw message string (FMI.jl's default) shows the
/// text, not "%s": the message is the format, with every '%' doubled and no argument; a
/// printf-style logger prints it exactly as written, '%' and all.
#[test]
fn loggers_that_print_the_raw_string_see_the_message() {
    let fmu = common::load("raw_logger");
    let bad = c"100%s sure";
    for raw in [true, false] {
        let i = if raw {
            fmu.instantiate_raw_logger("osc", Kind::CoSimulation)
                .unwrap()
        } else {
            fmu.instantiate("osc", Kind::CoSimulation, false).unwrap()
        };
        let cats = [bad.as_ptr()];
        // SAFETY: valid handle and one category name.
        let s = unsafe { fmu.lib.fmi2SetDebugLogging(i.c, 1, 1, cats.as_ptr()) };
        assert_eq!(s, fmi2_host::WARNING);
        let text: Vec<String> = i.log.take().into_iter().map(|m| m.text).collect();
        let want = if raw {
            "unknown log category \"100%%s sure\""
        } else {
            "unknown log category \"100%s sure\""
        };
        assert!(
            text.len() == 1
                && text[0].starts_with("fmi2SetDebugLogging: ")
                && text[0].contains(want),
            "raw = {raw}: {text:?}"
        );
    }
}
