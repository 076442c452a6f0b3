//! The platforms every FMU ships binaries for: one table, read by the packager (what to
//! build, where to put it) and by the documentation page (what a user can run it on).

/// How the packager builds a platform's binaries.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Toolchain {
    /// cargo-zigbuild against this glibc (Linux): zig's linker and libc stubs, so that the
    /// binary needs no newer glibc than the baseline.
    Zig { glibc: &'static str },
    /// MinGW-w64's gcc through `link-win64.sh`, which cuts the DLL's export list to the FMI
    /// functions (Windows).
    MinGw,
    /// cargo-zigbuild compiling, rust-lld (ld64 flavour) linking through `link-macos.sh`
    /// against libSystem only, for this minimum macOS (MACOSX_DEPLOYMENT_TARGET).
    MacOs { min_os: &'static str },
}

/// One platform: its folder under `binaries/` in each FMI version, and how it is built.
#[derive(Debug, Clone, Copy)]
pub struct Platform {
    /// The FMI 2.0 folder name (FMI 2.0 section 2.3), or None where FMI 2.0 names none
    /// that importers load from (64-bit ARM Linux: fmpy and the FMI Library look in
    /// `linux64` on any 64-bit Linux). Platforms that share a folder (`darwin64`: Intel and
    /// Apple silicon) ship one universal file of their binaries there.
    pub fmi_name: Option<&'static str>,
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
    pub toolchain: Toolchain,
    /// The machine this repository's tests run its binaries on: the build machine
    /// (x86_64 Linux), wine, qemu-user; for the documentation.
    pub tested_by: &'static str,
}

impl Platform {
    /// The folder of this platform's binary in FMI 3.0's layout (`fmi3`) or FMI 2.0's;
    /// None where that version has no folder for it.
    pub fn folder(&self, fmi3: bool) -> Option<&'static str> {
        if fmi3 {
            Some(self.fmi3_name)
        } else {
            self.fmi_name
        }
    }
}

/// The oldest glibc the linux64 binaries need (the manylinux2014 baseline).
pub const GLIBC_BASELINE: &str = "2.17";

pub const PLATFORMS: &[Platform] = &[
    Platform {
        fmi_name: Some("linux64"),
        fmi3_name: "x86_64-linux",
        rust_target: "x86_64-unknown-linux-gnu",
        lib_prefix: "lib",
        lib_ext: "so",
        runs_on: "x86-64 Linux with glibc 2.17 or newer (RHEL/CentOS 7 and later, Ubuntu 14.04 \
                  and later); links only glibc and libgcc_s",
        toolchain: Toolchain::Zig {
            glibc: GLIBC_BASELINE,
        },
        tested_by: "the build machine",
    },
    Platform {
        fmi_name: Some("win64"),
        fmi3_name: "x86_64-windows",
        rust_target: "x86_64-pc-windows-gnu",
        lib_prefix: "",
        lib_ext: "dll",
        runs_on: "64-bit Windows 10 or newer (MinGW-w64 build; imports only Windows system DLLs)",
        toolchain: Toolchain::MinGw,
        tested_by: "wine",
    },
    Platform {
        fmi_name: None,
        fmi3_name: "aarch64-linux",
        rust_target: "aarch64-unknown-linux-gnu",
        lib_prefix: "lib",
        lib_ext: "so",
        runs_on: "64-bit ARM Linux with glibc 2.17 or newer (Raspberry Pi OS 64-bit, Jetson, \
                  Graviton); links only glibc and libgcc_s",
        toolchain: Toolchain::Zig {
            glibc: GLIBC_BASELINE,
        },
        tested_by: "qemu-user",
    },
    Platform {
        fmi_name: Some("darwin64"),
        fmi3_name: "x86_64-darwin",
        rust_target: "x86_64-apple-darwin",
        lib_prefix: "lib",
        lib_ext: "dylib",
        runs_on: "macOS 10.13 or newer on Intel; links only libSystem",
        toolchain: Toolchain::MacOs { min_os: "10.13" },
        tested_by: "its structure only (no Mac here)",
    },
    Platform {
        fmi_name: Some("darwin64"),
        fmi3_name: "aarch64-darwin",
        rust_target: "aarch64-apple-darwin",
        lib_prefix: "lib",
        lib_ext: "dylib",
        runs_on: "macOS 11 or newer on Apple silicon (ad-hoc signed); links only libSystem",
        toolchain: Toolchain::MacOs { min_os: "11.0" },
        tested_by: "its structure only (no Mac here)",
    },
];
