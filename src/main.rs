//! The `hypercast` binary: everything lives in the library; this only hands over the process.

fn main() -> std::process::ExitCode {
    hypercast::cli::main()
}
