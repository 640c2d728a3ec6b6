//! The command line, `cargo xtask <command> [options]`, declared for clap.

use std::path::PathBuf;

use clap::builder::PossibleValuesParser;
use clap::{Args, Parser, Subcommand};

/// The default port of `serve`.
pub const DEFAULT_PORT: u16 = 8080;

/// The default host of `serve`: loopback only.
pub const DEFAULT_HOST: &str = "127.0.0.1";

/// Developer commands for the PUMA560 teach pendant.
#[derive(Debug, Parser)]
#[command(bin_name = "cargo xtask")]
pub struct Cli {
    /// The command to run; without one, this help is printed.
    #[command(subcommand)]
    pub task: Option<Task>,
}

/// A command.
#[derive(Debug, PartialEq, Subcommand)]
pub enum Task {
    /// Build the page (unless --dir or --no-build) and serve it, by default
    /// on http://127.0.0.1:8080/, reachable from this machine only.
    Serve(ServeOptions),
    /// Install what is missing, compile puma-wasm and generate web/pkg/.
    Build,
    /// Build, then copy web/ and uPlot's files into a self-contained static
    /// folder.
    Dist {
        /// The folder to write [default: dist/ at the repository root].
        #[arg(long, value_name = "PATH")]
        out: Option<PathBuf>,
    },
    /// Every check: fmt, clippy, test, wasm-test, build, node, browser; one
    /// summary at the end.
    Test(TestOptions),
    /// Benchmarks: cargo (criterion), peer (rs-opw-kinematics), build, wasm (Node), page (Chromium).
    Bench(BenchOptions),
}

/// Options of `serve`.
#[derive(Debug, PartialEq, Args)]
pub struct ServeOptions {
    /// The port; 0 picks a free one (the URL printed names it).
    #[arg(long, default_value_t = DEFAULT_PORT)]
    pub port: u16,
    /// The address to listen on; a non-loopback one lets other machines in.
    #[arg(long, default_value = DEFAULT_HOST)]
    pub host: String,
    /// Serve this folder exactly as it is (e.g. dist/): no build, no other
    /// mounts.
    #[arg(long, value_name = "PATH")]
    pub dir: Option<PathBuf>,
    /// Serve web/ as it is, without building it first.
    #[arg(long)]
    pub no_build: bool,
}

/// Options of `test`.
#[derive(Debug, PartialEq, Args)]
pub struct TestOptions {
    /// Run just these steps (comma-separated; default: all).
    #[arg(long, value_name = "STEP", value_delimiter = ',',
          value_parser = PossibleValuesParser::new(crate::suite::STEPS))]
    pub only: Vec<String>,
    /// Leave out the browser tests (the JS files that launch Chromium; the
    /// Node-only ones still run).
    #[arg(long)]
    pub skip_browser: bool,
}

/// Options of `bench`.
#[derive(Debug, PartialEq, Args)]
pub struct BenchOptions {
    /// Run just these steps (comma-separated; default: all).
    #[arg(long, value_name = "STEP", value_delimiter = ',',
          value_parser = PossibleValuesParser::new(crate::bench::STEPS))]
    pub only: Vec<String>,
}
