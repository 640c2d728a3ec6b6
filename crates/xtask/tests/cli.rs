//! The command line: every command and option, their defaults, and what is
//! refused; plus the `--only` selection the multi-step commands share.

use std::path::PathBuf;

use clap::{CommandFactory, Parser};
use xtask::cli::{BenchOptions, Cli, ServeOptions, Task, TestOptions};
use xtask::report::{selected, Report};

fn parse(line: &str) -> Result<Option<Task>, clap::Error> {
    Cli::try_parse_from(std::iter::once("xtask").chain(line.split_whitespace())).map(|c| c.task)
}

#[test]
fn the_help_is_well_formed() {
    Cli::command().debug_assert();
    let help = Cli::command().render_long_help().to_string();
    for word in ["serve", "build", "dist", "test", "bench"] {
        assert!(help.contains(word), "{help}");
    }
    let serve = Cli::command()
        .find_subcommand_mut("serve")
        .unwrap()
        .render_help();
    assert!(
        serve.to_string().contains("[default: 127.0.0.1]"),
        "{serve}"
    );
}

#[test]
fn serve_defaults_to_loopback_8080() {
    let expected = ServeOptions {
        port: 8080,
        host: "127.0.0.1".into(),
        dir: None,
        no_build: false,
    };
    assert_eq!(parse("serve").unwrap(), Some(Task::Serve(expected)));
}

#[test]
fn serve_takes_both_option_spellings() {
    let Some(Task::Serve(opts)) =
        parse("serve --port=0 --host 0.0.0.0 --dir dist --no-build").unwrap()
    else {
        panic!("not serve");
    };
    assert_eq!(opts.port, 0);
    assert_eq!(opts.host, "0.0.0.0");
    assert_eq!(opts.dir, Some(PathBuf::from("dist")));
    assert!(opts.no_build);
}

#[test]
fn test_and_bench_take_their_own_steps() {
    let expected = TestOptions {
        only: vec!["fmt".into(), "clippy".into()],
        skip_browser: true,
    };
    let got = parse("test --only fmt,clippy --skip-browser").unwrap();
    assert_eq!(got, Some(Task::Test(expected)));
    let got = parse("bench --only cargo,page").unwrap();
    let only = vec!["cargo".into(), "page".into()];
    assert_eq!(got, Some(Task::Bench(BenchOptions { only })));
    assert!(parse("test --only page").is_err(), "a bench step");
    assert!(parse("bench --only clippy").is_err(), "a test step");
    assert!(parse("test --only fmt,nope").is_err());
}

#[test]
fn rejects_what_it_does_not_know() {
    for line in [
        "frobnicate",
        "serve --port",
        "serve --port nine",
        "serve --port 70000",
        "build --fast",
        "bench --skip-browser",
        "dist extra",
    ] {
        assert!(parse(line).is_err(), "{line}");
    }
    assert_eq!(parse("").unwrap(), None, "no command: the help");
    assert_eq!(parse("build").unwrap(), Some(Task::Build));
    let out = Some(PathBuf::from("/tmp/x"));
    assert_eq!(
        parse("dist --out /tmp/x").unwrap(),
        Some(Task::Dist { out })
    );
    assert_eq!(parse("dist").unwrap(), Some(Task::Dist { out: None }));
}

#[test]
fn only_selects_steps_and_a_failed_build_blocks_its_users() {
    let only = vec!["fmt".to_string(), "build".to_string()];
    assert!(selected(&only, "fmt") && !selected(&only, "clippy"));
    assert!(selected(&[], "anything"));
    let report = Report::steps(
        &only,
        &["fmt", "clippy", "build", "browser"],
        |step, report| (step == "browser" && report.build_failed(&only)).then_some("no build"),
        |step| {
            if step == "build" {
                Err("broken".into())
            } else {
                Ok(())
            }
        },
    );
    assert!(report.passed("fmt") && !report.passed("clippy"));
    assert!(report.build_failed(&only) && !report.build_failed(&["fmt".to_string()]));
    assert_eq!(report.failures(), 1);
    assert_eq!(
        report.render().lines().last(),
        Some("1 passed, 1 failed, 2 skipped")
    );
}
