//! The `orthoglide` binary.

fn main() {
    std::process::exit(orthoglide::cli::main());
}
