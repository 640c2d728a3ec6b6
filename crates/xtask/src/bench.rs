//! `cargo xtask bench`: the criterion benchmarks of the core and the 3D scene, the core
//! against its peer (rs-opw-kinematics, interleaved), then the wasm module timed in Node,
//! then the page timed in Chromium.

use crate::browser::BrowserSession;
use crate::cli::BenchOptions;
use crate::page;
use crate::report::Report;
use crate::util::{cargo, command, run, Result};

/// The steps, in the order they run.
pub const STEPS: [&str; 5] = ["cargo", "peer", "build", "wasm", "page"];

/// Runs the selected benchmark steps and returns the report.
pub fn bench(opts: &BenchOptions) -> Report {
    let blocked = |step: &str, report: &Report| {
        let needs_build = step == "wasm" || step == "page";
        (needs_build && report.build_failed(&opts.only)).then_some("the build failed")
    };
    Report::steps(&opts.only, &STEPS, blocked, run_step)
}

/// Runs one named step.
fn run_step(step: &str) -> Result<()> {
    match step {
        "cargo" => run(cargo().args([
            "bench",
            "-p",
            "puma-kinematics",
            "-p",
            "puma-view",
            "--",
            "--noplot",
        ])),
        "peer" => run(cargo().args(["run", "--release", "-p", "puma-peer-bench"])),
        "build" => page::build(),
        "wasm" => {
            page::require_built_package()?;
            run(command("node").arg("tests/bench-wasm.mjs"))
        }
        "page" => run(BrowserSession::start()?.node().arg("tests/bench-page.mjs")),
        other => Err(format!("no step `{other}`").into()),
    }
}
