/work/main/target/debug/deps/ode-a62f1b701008794e.d: crates/ode/src/lib.rs

/work/main/target/debug/deps/ode-a62f1b701008794e: crates/ode/src/lib.rs

crates/ode/src/lib.rs:
