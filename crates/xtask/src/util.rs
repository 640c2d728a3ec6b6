//! Small shared helpers: the error type, running child processes, and the
//! paths every command needs.

use std::fmt::Display;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

/// The error type of every xtask function: a boxed error carrying a message
/// that says what was being done when it failed.
pub type Result<T> = std::result::Result<T, Box<dyn std::error::Error>>;

/// Adds a description of what was being attempted to an error.
pub trait Context<T> {
    /// Wraps the error as `"<what>: <original error>"`; `what` is only
    /// evaluated on failure.
    fn context<S: Display>(self, what: impl FnOnce() -> S) -> Result<T>;
}

impl<T, E: Display> Context<T> for std::result::Result<T, E> {
    fn context<S: Display>(self, what: impl FnOnce() -> S) -> Result<T> {
        self.map_err(|e| format!("{}: {e}", what()).into())
    }
}

/// The repository root (two levels above this crate's manifest).
pub fn repo_root() -> PathBuf {
    let manifest = Path::new(env!("CARGO_MANIFEST_DIR"));
    manifest
        .ancestors()
        .nth(2)
        .unwrap_or(manifest)
        .to_path_buf()
}

/// Cargo's target directory: `$CARGO_TARGET_DIR` if set, else `<root>/target`.
pub fn target_dir() -> PathBuf {
    match std::env::var_os("CARGO_TARGET_DIR") {
        Some(dir) => repo_root().join(dir),
        None => repo_root().join("target"),
    }
}

/// A `cargo` command using the same cargo that runs xtask, rooted at the repo.
pub fn cargo() -> Command {
    let program = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    let mut cmd = Command::new(program);
    cmd.current_dir(repo_root());
    cmd
}

/// A command for `program`, run from the repository root.
pub fn command(program: impl AsRef<std::ffi::OsStr>) -> Command {
    let mut cmd = Command::new(program);
    cmd.current_dir(repo_root());
    cmd
}

/// `println!` that ignores a failed write: a reader that went away
/// (`cargo xtask serve | head`) must not stop the work. `println!` panics on
/// a closed pipe instead (Rust ignores SIGPIPE), which in the server dropped
/// the connection being logged, and every later one, with an empty reply.
#[macro_export]
macro_rules! say {
    ($($arg:tt)*) => {{
        use ::std::io::Write as _;
        let _ = ::std::writeln!(::std::io::stdout().lock(), $($arg)*);
    }};
}

/// Prints a step header, the way every xtask announces what it is doing.
pub fn announce(what: impl Display) {
    crate::say!("==> {what}");
}

/// Renders a command line for display: `cargo` by name, paths inside the
/// repository relative to it, everything else as given.
pub fn describe(cmd: &Command) -> String {
    let program = Path::new(cmd.get_program());
    let mut parts = vec![if program.file_name() == Some("cargo".as_ref()) {
        "cargo".to_string()
    } else {
        show_path(program)
    }];
    parts.extend(cmd.get_args().map(|a| show_path(Path::new(a))));
    parts.join(" ")
}

/// Runs `cmd` with inherited stdio, printing it first; fails unless it exits 0.
pub fn run(cmd: &mut Command) -> Result<()> {
    let line = describe(cmd);
    announce(format_args!("$ {line}"));
    let status = cmd
        .status()
        .context(|| format!("could not start `{line}`"))?;
    if status.success() {
        Ok(())
    } else {
        Err(format!("`{line}` failed ({status})").into())
    }
}

/// Runs `cmd` quietly and returns its trimmed stdout; fails unless it exits 0.
pub fn capture(cmd: &mut Command) -> Result<String> {
    let line = describe(cmd);
    let out = cmd
        .stdin(Stdio::null())
        .stderr(Stdio::inherit())
        .output()
        .context(|| format!("could not start `{line}`"))?;
    if !out.status.success() {
        return Err(format!("`{line}` failed ({})", out.status).into());
    }
    Ok(String::from_utf8_lossy(&out.stdout).trim().to_string())
}

/// Formats a byte count for humans (B, KiB, MiB).
pub fn human_bytes(n: u64) -> String {
    const KIB: f64 = 1024.0;
    let f = n as f64;
    if f >= KIB * KIB {
        format!("{:.2} MiB", f / (KIB * KIB))
    } else if f >= KIB {
        format!("{:.1} KiB", f / KIB)
    } else {
        format!("{n} B")
    }
}

/// Returns `path` relative to the repository root when it lies inside it,
/// for shorter messages.
pub fn show_path(path: &Path) -> String {
    path.strip_prefix(repo_root())
        .unwrap_or(path)
        .display()
        .to_string()
}
