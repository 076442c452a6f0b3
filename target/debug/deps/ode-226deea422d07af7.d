/work/main/target/debug/deps/ode-226deea422d07af7.d: crates/ode/src/lib.rs

/work/main/target/debug/deps/libode-226deea422d07af7.rlib: crates/ode/src/lib.rs

/work/main/target/debug/deps/libode-226deea422d07af7.rmeta: crates/ode/src/lib.rs

crates/ode/src/lib.rs:
