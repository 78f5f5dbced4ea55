//! Links the `sail` binary as a position-dependent executable on Linux: a position-
//! independent one spends 1.5–3 ms of every process (`sail --version` 3.0 against 1.4 ms)
//! applying some 77,000 relocations and copying the pages they write (issue 10, `cargo
//! bench --bench process`). Only the final link changes; every library is compiled as
//! before.
fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    let os = std::env::var("CARGO_CFG_TARGET_OS").unwrap_or_default();
    let env = std::env::var("CARGO_CFG_TARGET_ENV").unwrap_or_default();
    if os == "linux" && env == "gnu" {
        println!("cargo:rustc-link-arg-bins=-no-pie");
    }
}
