// Compiles the master's callbacks (a real variadic logger, counting memory
// callbacks) into a static library linked into the suite.
fn main() {
    println!("cargo:rerun-if-changed=csrc/callbacks.c");
    cc::Build::new()
        .file("csrc/callbacks.c")
        .std("c11")
        .warnings(true)
        .extra_warnings(true)
        .warnings_into_errors(true)
        .compile("conformance_callbacks");
}
