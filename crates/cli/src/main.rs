//! The `poisson-lab` binary: a thin shell over [`poisson_lab::main`].

fn main() -> std::process::ExitCode {
    poisson_lab::main()
}
