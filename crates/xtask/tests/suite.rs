//! How `cargo xtask test` splits the JS test files between its `node` step
//! (kept by `--skip-browser`) and its `browser` step.

use std::path::PathBuf;

use xtask::report::FileTime;
use xtask::suite::test_files;

fn names(paths: &[PathBuf]) -> Vec<String> {
    paths
        .iter()
        .map(|p| p.file_name().unwrap().to_string_lossy().into_owned())
        .collect()
}

#[test]
fn the_node_step_has_the_files_that_never_launch_chromium() {
    let files = test_files().unwrap();
    let (node, browser) = (names(&files.node), names(&files.browser));
    for name in [
        "error-schema.test.mjs",
        "i18n.test.mjs",
        "js-api.test.mjs",
        "model-script.test.mjs",
        "program-api.test.mjs",
        "program-script.test.mjs",
        "quickstart.test.mjs",
        "types.test.mjs",
        "url.test.mjs",
        "workspace-api.test.mjs",
        "zoo-api.test.mjs",
    ] {
        assert!(node.iter().any(|n| n == name), "{name} in {node:?}");
    }
    for name in ["smoke.test.mjs", "jog.test.mjs", "link.test.mjs"] {
        assert!(browser.iter().any(|n| n == name), "{name} in {browser:?}");
    }
    assert!(node.iter().all(|n| !browser.contains(n)));
    assert!(node.windows(2).all(|w| w[0] < w[1]), "sorted: {node:?}");
    // Nor do they open the served page, which the node step does not start.
    for path in &files.node {
        let text = std::fs::read_to_string(path).unwrap();
        for call in ["openPage(", "pendantUrl(", "PENDANT_URL", "chromium."] {
            assert!(!text.contains(call), "{} uses {call}", path.display());
        }
    }
}

/// The reporter `cargo xtask test` adds, run by real node:test on two
/// throwaway test files, one passing and one failing.
#[test]
fn the_file_times_reporter_gives_each_files_time_and_result() {
    let dir = std::env::temp_dir().join(format!("xtask-file-times-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let test = "import { test } from 'node:test';\nimport assert from 'node:assert/strict';\n";
    let pass = dir.join("pass.test.mjs");
    std::fs::write(
        &pass,
        format!("{test}test('one', () => assert.ok(true));\n"),
    )
    .unwrap();
    let fail = dir.join("fail.test.mjs");
    std::fs::write(
        &fail,
        format!("{test}test('two', () => assert.ok(false));\n"),
    )
    .unwrap();
    let out = dir.join("times.tsv");
    let reporter = xtask::util::repo_root().join("tests/support/file-times.mjs");
    let status = std::process::Command::new("node")
        .arg("--test")
        .arg(format!("--test-reporter={}", reporter.display()))
        .arg(format!("--test-reporter-destination={}", out.display()))
        .args([&pass, &fail])
        .status()
        .unwrap();
    assert!(!status.success(), "one file fails");
    let times = FileTime::parse("node", &std::fs::read_to_string(&out).unwrap());
    let _ = std::fs::remove_dir_all(&dir);
    assert_eq!(times.len(), 2, "{times:?}");
    for (path, passed) in [(&pass, true), (&fail, false)] {
        let file = path.display().to_string();
        let time = times
            .iter()
            .find(|t| t.file == file)
            .expect("a line per file");
        assert_eq!((time.step.as_str(), time.passed), ("node", passed));
        assert!(time.seconds > 0.0 && time.seconds < 60.0, "{time:?}");
    }
}
