//! The platforms every FMU ships binaries for: one table, read by the packager (what to
//! build, where to put it) and by the documentation page (what a user can run it on).

/// One platform: its folder under `binaries/` in each FMI version.
#[derive(Debug, Clone, Copy)]
pub struct Platform {
    /// The FMI 2.0 folder name (FMI 2.0 section 2.3).
    pub fmi_name: &'static str,
    /// The FMI 3.0 platform tuple (FMI 3.0 section 2.5.1.1).
    pub fmi3_name: &'static str,
    /// The Rust target the binary is built for.
    pub rust_target: &'static str,
    /// How the file is named from the model identifier: prefix and extension of rustc's
    /// cdylib output, and the extension in the FMU.
    pub lib_prefix: &'static str,
    pub lib_ext: &'static str,
    /// What it runs on, for the documentation.
    pub runs_on: &'static str,
}

/// The oldest glibc the linux64 binaries need (the manylinux2014 baseline).
pub const GLIBC_BASELINE: &str = "2.17";

pub const PLATFORMS: &[Platform] = &[
    Platform {
        fmi_name: "linux64",
        fmi3_name: "x86_64-linux",
        rust_target: "x86_64-unknown-linux-gnu",
        lib_prefix: "lib",
        lib_ext: "so",
        runs_on: "x86-64 Linux with glibc 2.17 or newer (RHEL/CentOS 7 and later, Ubuntu 14.04 \
                  and later); links only glibc and libgcc_s",
    },
    Platform {
        fmi_name: "win64",
        fmi3_name: "x86_64-windows",
        rust_target: "x86_64-pc-windows-gnu",
        lib_prefix: "",
        lib_ext: "dll",
        runs_on: "64-bit Windows 10 or newer (MinGW-w64 build; imports only Windows system DLLs)",
    },
];
