//! Idempotent installers for the tools the commands need: the wasm32 rustup
//! target, `wasm-bindgen-cli` at the lockfile's version, the npm packages and
//! Chromium. Each checks first and only installs what is missing.

use std::path::{Path, PathBuf};
use std::time::SystemTime;

use crate::say;
use crate::util::{announce, capture, cargo, command, repo_root, run, show_path, Context, Result};

/// The Rust target the page's WebAssembly is built for.
pub const WASM_TARGET: &str = "wasm32-unknown-unknown";

/// Where Debian's `chromium` package puts the browser.
const DEFAULT_CHROMIUM: &str = "/usr/bin/chromium";

/// Adds the wasm32 target through rustup unless it is already installed.
pub fn ensure_wasm_target() -> Result<()> {
    announce(format_args!("checking the {WASM_TARGET} target"));
    let installed = match capture(command("rustup").args(["target", "list", "--installed"])) {
        Ok(list) => list,
        Err(e) => {
            say!("    note: cannot ask rustup ({e}); assuming the target is provided otherwise");
            return Ok(());
        }
    };
    if installed.lines().any(|l| l.trim() == WASM_TARGET) {
        say!("    already installed");
        return Ok(());
    }
    run(command("rustup").args(["target", "add", WASM_TARGET]))
}

/// The installed `wasm-bindgen-cli` binaries, at the lockfile's version.
#[derive(Debug, Clone)]
pub struct WasmBindgen {
    /// The `bin/` folder holding `wasm-bindgen` and `wasm-bindgen-test-runner`.
    pub bin_dir: PathBuf,
}

impl WasmBindgen {
    /// The `wasm-bindgen` executable.
    pub fn cli(&self) -> PathBuf {
        self.bin_dir.join("wasm-bindgen")
    }

    /// The `wasm-bindgen-test-runner` executable (a cargo runner for wasm32 tests).
    pub fn test_runner(&self) -> PathBuf {
        self.bin_dir.join("wasm-bindgen-test-runner")
    }
}

/// Makes sure `wasm-bindgen-cli` at exactly the version in `Cargo.lock` is in
/// the per-user cache, installing it with `cargo install` (a few minutes, once)
/// when it is missing or reports another version.
pub fn ensure_wasm_bindgen() -> Result<WasmBindgen> {
    let version = locked_wasm_bindgen_version()?;
    let root = cache_dir()?.join(format!("wasm-bindgen-cli-{version}"));
    let tools = WasmBindgen {
        bin_dir: root.join("bin"),
    };
    announce(format_args!(
        "checking wasm-bindgen-cli {version} in {}",
        root.display()
    ));
    if reports_version(&tools, &version) {
        say!("    already installed");
        return Ok(tools);
    }
    say!("    not installed yet: building it from crates.io (takes a few minutes, once)");
    run(cargo()
        .args(["install", "wasm-bindgen-cli", "--version"])
        .arg(format!("={version}"))
        .arg("--root")
        .arg(&root))?;
    if !reports_version(&tools, &version) {
        return Err(format!(
            "wasm-bindgen-cli {version} was installed into {} but does not run",
            root.display()
        )
        .into());
    }
    Ok(tools)
}

/// True when both binaries exist and `wasm-bindgen --version` names `version`.
fn reports_version(tools: &WasmBindgen, version: &str) -> bool {
    if !tools.cli().is_file() || !tools.test_runner().is_file() {
        return false;
    }
    match capture(std::process::Command::new(tools.cli()).arg("--version")) {
        Ok(out) => out.split_whitespace().any(|word| word == version),
        Err(_) => false,
    }
}

/// The version of the `wasm-bindgen` crate pinned in `Cargo.lock`.
pub fn locked_wasm_bindgen_version() -> Result<String> {
    let path = repo_root().join("Cargo.lock");
    let text = std::fs::read_to_string(&path).context(|| format!("reading {}", path.display()))?;
    let versions = locked_versions(&text, "wasm-bindgen")?;
    match versions.as_slice() {
        [one] => Ok(one.clone()),
        [] => Err("Cargo.lock has no `wasm-bindgen` package: build the workspace once".into()),
        many => Err(format!("Cargo.lock pins several wasm-bindgen versions: {many:?}").into()),
    }
}

/// The `[[package]]` entries of a `Cargo.lock`, as far as xtask reads them.
#[derive(serde::Deserialize)]
struct Lockfile {
    #[serde(default)]
    package: Vec<LockedPackage>,
}

#[derive(serde::Deserialize)]
struct LockedPackage {
    name: String,
    version: String,
}

/// Every version of `package` listed in the text of a `Cargo.lock`.
pub fn locked_versions(lock: &str, package: &str) -> Result<Vec<String>> {
    let lock: Lockfile = toml::from_str(lock).context(|| "parsing Cargo.lock")?;
    let named = lock.package.into_iter().filter(|p| p.name == package);
    Ok(named.map(|p| p.version).collect())
}

/// The project's per-user cache: `$XDG_CACHE_HOME/puma-pendant` or
/// `~/.cache/puma-pendant`.
pub fn cache_dir() -> Result<PathBuf> {
    if let Some(dir) = std::env::var_os("XDG_CACHE_HOME").filter(|d| !d.is_empty()) {
        return Ok(PathBuf::from(dir).join("puma-pendant"));
    }
    let home = std::env::var_os("HOME").ok_or("neither XDG_CACHE_HOME nor HOME is set")?;
    Ok(PathBuf::from(home).join(".cache").join("puma-pendant"))
}

/// Runs `npm ci` when `node_modules` is missing or older than `package-lock.json`.
pub fn ensure_node_modules() -> Result<()> {
    let root = repo_root();
    announce("checking node_modules against package-lock.json");
    if !needs_npm_ci(&root)? {
        say!("    up to date");
        return Ok(());
    }
    run(command("npm").args(["ci", "--no-audit", "--no-fund"]))
}

/// Whether the npm packages must be (re)installed: npm writes
/// `node_modules/.package-lock.json` on every install, so it is the marker.
fn needs_npm_ci(root: &Path) -> Result<bool> {
    let lock = root.join("package-lock.json");
    let lock_time = modified(&lock)?.ok_or("package-lock.json is missing at the repo root")?;
    Ok(
        match modified(&root.join("node_modules/.package-lock.json"))? {
            Some(installed) => installed < lock_time,
            None => true,
        },
    )
}

/// The modification time of `path`, or `None` when it does not exist.
fn modified(path: &Path) -> Result<Option<SystemTime>> {
    match std::fs::metadata(path) {
        Ok(meta) => {
            Ok(Some(meta.modified().context(|| {
                format!("reading the mtime of {}", path.display())
            })?))
        }
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(None),
        Err(e) => Err(format!("reading {}: {e}", path.display()).into()),
    }
}

/// The `wasm-opt` of the npm `binaryen` package (present after `npm ci`).
pub fn wasm_opt() -> PathBuf {
    repo_root().join("node_modules/.bin/wasm-opt")
}

/// Finds Chromium for the browser tests: `$CHROMIUM_PATH` if set, else
/// `/usr/bin/chromium`, installing Debian's package when missing and root.
pub fn ensure_chromium() -> Result<PathBuf> {
    announce("checking Chromium");
    if let Some(path) = std::env::var_os("CHROMIUM_PATH").filter(|p| !p.is_empty()) {
        let path = PathBuf::from(path);
        return if path.is_file() {
            say!("    using CHROMIUM_PATH={}", path.display());
            Ok(path)
        } else {
            Err(format!("CHROMIUM_PATH={} does not exist", path.display()).into())
        };
    }
    let path = PathBuf::from(DEFAULT_CHROMIUM);
    if path.is_file() {
        say!("    found {}", show_path(&path));
        return Ok(path);
    }
    if !is_root() {
        return Err(format!(
            "Chromium is not installed at {DEFAULT_CHROMIUM}. Install it \
             (`sudo apt-get install -y chromium` on Debian/Ubuntu) or set CHROMIUM_PATH"
        )
        .into());
    }
    install_chromium_with_apt()?;
    if path.is_file() {
        Ok(path)
    } else {
        Err(format!("apt-get installed chromium but {DEFAULT_CHROMIUM} is still missing").into())
    }
}

/// `apt-get update && apt-get install -y chromium`, non-interactively.
fn install_chromium_with_apt() -> Result<()> {
    say!("    not installed: installing Debian's chromium package");
    run(command("apt-get")
        .arg("update")
        .env("DEBIAN_FRONTEND", "noninteractive"))?;
    run(command("apt-get")
        .args(["install", "-y", "--no-install-recommends", "chromium"])
        .env("DEBIAN_FRONTEND", "noninteractive"))
}

/// Whether this process runs as root (Linux: the real uid in /proc/self/status).
fn is_root() -> bool {
    let Ok(status) = std::fs::read_to_string("/proc/self/status") else {
        return false;
    };
    status
        .lines()
        .find_map(|l| l.strip_prefix("Uid:"))
        .and_then(|ids| ids.split_whitespace().next())
        == Some("0")
}
