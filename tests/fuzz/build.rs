//! Builds the C shim for the variadic FMI 2.0 logger callback (`src/logger.c`).
fn main() {
    println!("cargo:rerun-if-changed=src/logger.c");
    cc::Build::new().file("src/logger.c").warnings(true).extra_warnings(true).compile("cislunar_fmi_fuzz_logger");
}
