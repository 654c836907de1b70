//! Builds the C shim for the variadic FMI 2.0 logger callback (`src/fmi/logger.c`).
fn main() {
    println!("cargo:rerun-if-changed=src/fmi/logger.c");
    cc::Build::new().file("src/fmi/logger.c").warnings(true).extra_warnings(true).compile("harness_fmi2_logger");
}
