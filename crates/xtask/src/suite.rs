//! `cargo xtask test`: every check the project has, in order, with one
//! summary at the end. This is what `.ci/run` calls.
//!
//! The JS test files, `tests/*.test.mjs`, run in two steps: `node`, the ones
//! that need only Node and the built package (the JS-API fuzz, i18n, …),
//! and `browser`, the ones that launch Chromium, which `--skip-browser`
//! leaves out. A file launches Chromium through `launchBrowser` or
//! `launchWithOracle` of `tests/support/` (the only way the tests start
//! one), so a file that calls either is a browser test: see [`test_files`].
//! Both steps record each file's time, which the summary lists.

use std::cell::RefCell;
use std::path::{Path, PathBuf};
use std::process::Command;

use crate::browser::BrowserSession;
use crate::cli::TestOptions;
use crate::page;
use crate::report::{FileTime, Report};
use crate::setup::{self, WASM_TARGET};
use crate::util::{cargo, command, repo_root, run, target_dir, Context, Result};

/// The crates whose tests also run as wasm32 in Node.
const WASM_TEST_PACKAGES: [&str; 2] = ["puma-kinematics", "puma-wasm"];

/// A per-test timeout for the JS tests, so a hung page cannot hang CI.
const JS_TEST_TIMEOUT_MS: u32 = 120_000;

/// The node:test reporter that writes each file's time (run from the root).
const FILE_TIMES_REPORTER: &str = "./tests/support/file-times.mjs";

/// What a test file calls to start Chromium (`tests/support/`).
const LAUNCHES_CHROMIUM: [&str; 2] = ["launchBrowser(", "launchWithOracle("];

/// The steps, in the order they run.
pub const STEPS: [&str; 7] = [
    "fmt",
    "clippy",
    "test",
    "wasm-test",
    "build",
    "node",
    "browser",
];

/// Runs the selected steps and returns the report (the caller prints it).
pub fn test(opts: &TestOptions) -> Report {
    let blocked = |step: &str, report: &Report| match step {
        "browser" if opts.skip_browser => Some("--skip-browser"),
        "node" | "browser" if report.build_failed(&opts.only) => Some("the build failed"),
        _ => None,
    };
    let times = RefCell::new(Vec::new());
    let mut report = Report::steps(&opts.only, &STEPS, blocked, |step| run_step(step, &times));
    report.add_file_times(times.into_inner());
    report
}

/// Runs one named step; the JS steps add their files' times to `times`.
fn run_step(step: &str, times: &RefCell<Vec<FileTime>>) -> Result<()> {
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
        "node" => node_tests(times),
        "browser" => browser_tests(times),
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

/// `node --test` over the test files that need only Node and the package.
fn node_tests(times: &RefCell<Vec<FileTime>>) -> Result<()> {
    let files = test_files()?.node;
    setup::ensure_node_modules()?;
    page::require_built_package()?;
    run_js_tests("node", command("node"), &files, times)
}

/// `node --test` over the test files that launch Chromium, against the page
/// served in-process.
fn browser_tests(times: &RefCell<Vec<FileTime>>) -> Result<()> {
    let files = test_files()?.browser;
    let session = BrowserSession::start()?;
    run_js_tests("browser", session.node(), &files, times)
}

/// Runs `files` under node:test with the spec reporter on stdout and
/// [`FILE_TIMES_REPORTER`] into `target/xtask/<step>-file-times.tsv`, whose
/// lines are added to `times` whether or not the run passed.
fn run_js_tests(
    step: &str,
    mut node: Command,
    files: &[PathBuf],
    times: &RefCell<Vec<FileTime>>,
) -> Result<()> {
    let out = target_dir()
        .join("xtask")
        .join(format!("{step}-file-times.tsv"));
    if let Some(dir) = out.parent() {
        std::fs::create_dir_all(dir).context(|| format!("creating {}", dir.display()))?;
    }
    let _ = std::fs::remove_file(&out);
    let result = run(node
        .arg("--test")
        .arg("--test-reporter=spec")
        .arg("--test-reporter-destination=stdout")
        .arg(format!("--test-reporter={FILE_TIMES_REPORTER}"))
        .arg(format!("--test-reporter-destination={}", out.display()))
        .arg(format!("--test-timeout={JS_TEST_TIMEOUT_MS}"))
        .args(files));
    if let Ok(text) = std::fs::read_to_string(&out) {
        times.borrow_mut().extend(FileTime::parse(step, &text));
    }
    result
}

/// The JS test files, `tests/*.test.mjs`, sorted, by the step that runs them.
#[derive(Debug, Default)]
pub struct TestFiles {
    /// Those that need only Node and the built package.
    pub node: Vec<PathBuf>,
    /// Those that launch Chromium (they call `launchBrowser` or
    /// `launchWithOracle`), which `--skip-browser` leaves out.
    pub browser: Vec<PathBuf>,
}

/// Lists `tests/*.test.mjs` and sorts each into [`TestFiles`] by its text.
pub fn test_files() -> Result<TestFiles> {
    let dir = repo_root().join("tests");
    let entries = std::fs::read_dir(&dir).context(|| format!("reading {}", dir.display()))?;
    let mut paths: Vec<PathBuf> = entries
        .filter_map(|entry| Some(entry.ok()?.path()))
        .filter(|path| path.is_file() && path.to_string_lossy().ends_with(".test.mjs"))
        .collect();
    paths.sort();
    if paths.is_empty() {
        return Err(format!("no *.test.mjs files in {}", dir.display()).into());
    }
    let mut files = TestFiles::default();
    for path in paths {
        if launches_chromium(&path)? {
            files.browser.push(path);
        } else {
            files.node.push(path);
        }
    }
    Ok(files)
}

/// Whether the test file at `path` starts Chromium.
fn launches_chromium(path: &Path) -> Result<bool> {
    let text = std::fs::read_to_string(path).context(|| format!("reading {}", path.display()))?;
    Ok(LAUNCHES_CHROMIUM.iter().any(|call| text.contains(call)))
}
