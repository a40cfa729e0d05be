// xtask links both FMU crates as rlibs to read their ModelInfo. Each of them
// carries the same exported fmi2* entry points (exports.rs), which the linker
// would reject as duplicate definitions in xtask's binaries. xtask never calls
// them, so letting the first definition win is harmless here, and only here:
// the FMU shared libraries themselves are linked without this flag.
fn main() {
    println!("cargo:rustc-link-arg=-Wl,--allow-multiple-definition");
}
