//! The shared helpers: messages, command lines, sizes, and the summary
//! table every multi-step command ends with.

use std::process::Command;

use xtask::report::{FileTime, Report};
use xtask::util::{describe, human_bytes, repo_root, Context};

#[test]
fn human_bytes_picks_units() {
    assert_eq!(human_bytes(512), "512 B");
    assert_eq!(human_bytes(2048), "2.0 KiB");
    assert_eq!(human_bytes(3 * 1024 * 1024), "3.00 MiB");
}

#[test]
fn context_prefixes_the_message() {
    let r: std::result::Result<(), &str> = Err("boom");
    let e = r.context(|| "doing x").unwrap_err();
    assert_eq!(e.to_string(), "doing x: boom");
}

#[test]
fn describe_shortens_cargo_and_repo_paths() {
    let mut cmd = Command::new("/opt/rust/bin/cargo");
    cmd.arg("test").arg(repo_root().join("tests/a.test.mjs"));
    assert_eq!(describe(&cmd), "cargo test tests/a.test.mjs");
}

#[test]
fn repo_root_holds_the_workspace_manifest() {
    assert!(repo_root().join("Cargo.toml").is_file());
    assert!(repo_root().join("crates/xtask").is_dir());
}

#[test]
fn renders_a_table_and_the_plain_closing_line() {
    let mut report = Report::default();
    report.run("fmt", || Ok(()));
    report.run("clippy", || Err("lint found\nmore".into()));
    let text = report.render();
    assert!(text.contains("fmt "), "{text}");
    assert!(text.contains("FAILED"), "{text}");
    assert!(text.contains("lint found"), "{text}");
    assert!(!text.contains("more"), "{text}");
    assert_eq!(text.lines().last(), Some("1 passed, 1 failed"));
    assert!(report.passed("fmt") && !report.passed("clippy"));
    assert_eq!(report.failures(), 1);
}

#[test]
fn mentions_skips_only_when_there_are_some() {
    let mut report = Report::default();
    report.run("a", || Ok(()));
    report.skip("b", "not asked for");
    assert_eq!(
        report.render().lines().last(),
        Some("1 passed, 0 failed, 1 skipped")
    );
}

#[test]
fn lists_each_test_files_time_above_the_steps() {
    let text = "tests/a.test.mjs\t1500\tok\nnot a line\ntests/b.test.mjs\t32000\tfailed\n";
    let files = FileTime::parse("browser", text);
    assert_eq!(files.len(), 2);
    assert_eq!(files[1].file, "tests/b.test.mjs");
    assert_eq!((files[1].seconds, files[1].passed), (32.0, false));
    let mut report = Report::default();
    report.run("node", || Ok(()));
    report.run("browser", || Err("1 failed".into()));
    report.add_file_times(FileTime::parse("node", "tests/n.test.mjs\t200\tok\n"));
    report.add_file_times(files);
    let text = report.render();
    let lines: Vec<&str> = text.lines().collect();
    assert!(lines[0].starts_with("file "), "{text}");
    // Each step's files in the order the steps ran, slowest first.
    for (line, (file, step, result, time)) in lines[1..4].iter().zip([
        ("tests/n.test.mjs", "node", "ok", "0.2s"),
        ("tests/b.test.mjs", "browser", "FAILED", "32.0s"),
        ("tests/a.test.mjs", "browser", "ok", "1.5s"),
    ]) {
        let words: Vec<&str> = line.split_whitespace().collect();
        assert_eq!(words, [file, step, result, time], "{text}");
    }
    assert_eq!(lines[4], "");
    assert!(lines[5].starts_with("step "), "{text}");
    assert_eq!(text.lines().last(), Some("1 passed, 1 failed"));
}
