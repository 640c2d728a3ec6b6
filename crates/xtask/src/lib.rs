//! Developer commands for the PUMA560 teach pendant, run as `cargo xtask …`
//! (the alias lives in `.cargo/config.toml`).
//!
//! - `serve`: build the page and serve `web/` on <http://127.0.0.1:8080/>
//! - `build`: install missing tools, compile `puma-wasm`, generate `web/pkg/`
//! - `dist`: the page as a self-contained static folder
//! - `test`: fmt, clippy, native tests, wasm tests, build, Node-only JS tests, browser tests
//! - `bench`: criterion, the peer comparison, the build, the wasm module in Node, the page in Chromium
//!
//! Arguments are parsed by clap, `Cargo.lock` is read with the toml crate,
//! the server is hyper + tower-http on tokio; every install step checks
//! before it installs. A library so that `tests/` can drive the pieces.

pub mod bench;
pub mod browser;
pub mod cli;
pub mod dist;
pub mod page;
pub mod report;
pub mod server;
pub mod setup;
pub mod suite;
pub mod util;

use std::process::ExitCode;

use clap::CommandFactory;

use cli::{Cli, ServeOptions, Task};
use server::{Log, Mount, Server};
use util::{announce, show_path, Result};

/// Runs a parsed command line.
pub fn execute(cli: Cli) -> Result<ExitCode> {
    let Some(task) = cli.task else {
        Cli::command().print_help()?;
        return Ok(ExitCode::SUCCESS);
    };
    match task {
        Task::Serve(opts) => serve(&opts).map(|()| ExitCode::SUCCESS),
        Task::Build => page::build().map(|()| ExitCode::SUCCESS),
        Task::Dist { out } => dist::dist(out.as_deref()).map(|()| ExitCode::SUCCESS),
        Task::Test(opts) => Ok(finish(&suite::test(&opts))),
        Task::Bench(opts) => Ok(finish(&bench::bench(&opts))),
    }
}

/// Prints a report and turns it into the exit code.
fn finish(report: &report::Report) -> ExitCode {
    report.print();
    if report.failures() == 0 {
        ExitCode::SUCCESS
    } else {
        ExitCode::FAILURE
    }
}

/// `serve`: builds unless told not to, prints the URL, then serves until
/// interrupted. Tests read the port from the `serving … at <url>` line.
fn serve(opts: &ServeOptions) -> Result<()> {
    let (what, mounts) = match &opts.dir {
        Some(dir) => (show_path(dir), vec![Mount::new("/", dir)?]),
        None => {
            if !opts.no_build {
                page::build()?;
            }
            ("web/".to_string(), page::dev_mounts()?)
        }
    };
    let server = Server::bind((opts.host.as_str(), opts.port), mounts, Log::All)?;
    say!();
    announce(format_args!(
        "serving {what} at {}  (Ctrl-C to stop)",
        server.url()?
    ));
    let ip = server.local_addr()?.ip();
    if !ip.is_loopback() {
        say!("    note: bound to {ip}, so other machines on the network can reach this server");
    }
    server.run()
}
