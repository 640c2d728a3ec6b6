//! `cargo xtask test`: every check the project has, in order, with one
//! summary at the end. This is what `.ci/run` calls.

use std::path::PathBuf;

use crate::browser::BrowserSession;
use crate::cli::TestOptions;
use crate::page;
use crate::report::Report;
use crate::setup::{self, WASM_TARGET};
use crate::util::{cargo, repo_root, run, Context, Result};

/// The crates whose tests also run as wasm32 in Node.
const WASM_TEST_PACKAGES: [&str; 2] = ["puma-kinematics", "puma-wasm"];

/// A per-test timeout for the browser tests, so a hung page cannot hang CI.
const BROWSER_TEST_TIMEOUT_MS: u32 = 120_000;

/// The steps, in the order they run.
pub const STEPS: [&str; 6] = ["fmt", "clippy", "test", "wasm-test", "build", "browser"];

/// Runs the selected steps and returns the report (the caller prints it).
pub fn test(opts: &TestOptions) -> Report {
    let blocked = |step: &str, report: &Report| match step {
        "browser" if opts.skip_browser => Some("--skip-browser"),
        "browser" if report.build_failed(&opts.only) => Some("the build failed"),
        _ => None,
    };
    Report::steps(&opts.only, &STEPS, blocked, run_step)
}

/// Runs one named step.
fn run_step(step: &str) -> Result<()> {
    match step {
        "fmt" => run(cargo().args(["fmt", "--all", "--check"])),
        "clippy" => run(cargo().args([
            "clippy",
            "--workspace",
            "--all-targets",
            "--",
            "-D",
            "warnings",
        ])),
        "test" => run(cargo().args(["test", "--workspace"])),
        "wasm-test" => wasm_tests(),
        "build" => page::build(),
        "browser" => browser_tests(),
        other => Err(format!("no step `{other}`").into()),
    }
}

/// The wasm32 unit and integration tests of the core and the adapter, run in
/// Node by wasm-bindgen-test-runner. `--tests` leaves out doctests, which are
/// covered natively and do not run under the wasm runner.
fn wasm_tests() -> Result<()> {
    setup::ensure_wasm_target()?;
    let tools = setup::ensure_wasm_bindgen()?;
    let mut cmd = cargo();
    cmd.args(["test", "--target", WASM_TARGET, "--tests"]);
    for package in WASM_TEST_PACKAGES {
        cmd.args(["-p", package]);
    }
    cmd.env(
        "CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_RUNNER",
        tools.test_runner(),
    );
    run(&mut cmd)
}

/// `node --test` over `tests/*.test.mjs` against the page served in-process.
fn browser_tests() -> Result<()> {
    let files = browser_test_files()?;
    let session = BrowserSession::start()?;
    run(session
        .node()
        .arg("--test")
        .arg("--test-reporter=spec")
        .arg(format!("--test-timeout={BROWSER_TEST_TIMEOUT_MS}"))
        .args(&files))
}

/// The browser test files, `tests/*.test.mjs`, sorted.
fn browser_test_files() -> Result<Vec<PathBuf>> {
    let dir = repo_root().join("tests");
    let entries = std::fs::read_dir(&dir).context(|| format!("reading {}", dir.display()))?;
    let mut files: Vec<PathBuf> = entries
        .filter_map(|entry| Some(entry.ok()?.path()))
        .filter(|path| path.is_file() && path.to_string_lossy().ends_with(".test.mjs"))
        .collect();
    files.sort();
    if files.is_empty() {
        return Err(format!("no *.test.mjs files in {}", dir.display()).into());
    }
    Ok(files)
}
