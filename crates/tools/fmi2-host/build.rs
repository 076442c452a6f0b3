fn main() {
    // The FMI logger is variadic (printf-style); stable Rust cannot define one, so a few
    // lines of C format the message and hand it to Rust.
    println!("cargo:rerun-if-changed=src/logger.c");
    cc::Build::new()
        .file("src/logger.c")
        .compile("fmi2hostlogger");
}
