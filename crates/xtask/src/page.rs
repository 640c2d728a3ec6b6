//! The page's files — where they live and which URLs serve them — and the
//! build that turns the `puma-wasm` crate into `web/pkg/puma560.js` +
//! `web/pkg/puma560_bg.wasm`.

use std::path::{Path, PathBuf};

use crate::say;
use crate::server::Mount;
use crate::setup::{self, WasmBindgen, WASM_TARGET};
use crate::util::{
    announce, cargo, command, human_bytes, repo_root, run, show_path, target_dir, Context, Result,
};

/// The cargo package compiled to WebAssembly.
const WASM_PACKAGE: &str = "puma-wasm";

/// The cargo profile for the shipped wasm (defined in the root Cargo.toml).
const WASM_PROFILE: &str = "wasm-release";

/// The name of the generated JS module (`puma560.js`, `puma560_bg.wasm`).
pub const OUT_NAME: &str = "puma560";

/// The URL folder the page loads uPlot from.
pub const UPLOT_URL: &str = "/vendor/uplot/";

/// The uPlot files the page uses, served in development and copied by `dist`.
pub const UPLOT_FILES: [&str; 2] = ["uPlot.iife.min.js", "uPlot.min.css"];

/// The wasm-opt optimisation level: `-Oz`, for the smallest download.
const WASM_OPT_LEVEL: &str = "-Oz";

/// More wasm-opt options, each safe for rustc's wasm32 output:
/// - `--low-memory-unused` lets `load(p + C)` (C < 1 KiB) become
///   `load offset=C (p)`, which differs only when `p + C` wraps past 4 GiB
///   into the first KiB; Rust pointers never wrap, and that KiB is the far
///   end of the 1 MiB stack (rustc puts the stack first, data from 1 MiB).
///   About 2 KB smaller, and fewer instructions.
/// - `--strip-producers` and `--strip-target-features` drop two custom
///   sections nothing reads after wasm-bindgen (which needs the target
///   features, see [`KEEP_TARGET_FEATURES`]) and that browsers ignore.
const WASM_OPT_FLAGS: [&str; 3] = [
    "--low-memory-unused",
    "--strip-producers",
    "--strip-target-features",
];

/// The WebAssembly features rustc emits for wasm32-unknown-unknown by
/// default, which wasm-opt must be told it may keep.
const WASM_FEATURES: [&str; 6] = [
    "--enable-bulk-memory",
    "--enable-nontrapping-float-to-int",
    "--enable-sign-ext",
    "--enable-mutable-globals",
    "--enable-reference-types",
    "--enable-multivalue",
];

/// The page's source folder, `web/`.
pub fn web_dir() -> PathBuf {
    repo_root().join("web")
}

/// The generated package folder, `web/pkg/` (git-ignored).
pub fn pkg_dir() -> PathBuf {
    web_dir().join("pkg")
}

/// The generated JS module the page imports.
pub fn pkg_js() -> PathBuf {
    pkg_dir().join(format!("{OUT_NAME}.js"))
}

/// The generated wasm binary next to it.
pub fn pkg_wasm() -> PathBuf {
    pkg_dir().join(format!("{OUT_NAME}_bg.wasm"))
}

/// Where npm puts uPlot's distributable files.
pub fn uplot_dir() -> PathBuf {
    repo_root().join("node_modules/uplot/dist")
}

/// The development site: `web/` at `/` and uPlot's two files at
/// [`UPLOT_URL`] — exactly the files `dist` copies, so both behave alike.
pub fn dev_mounts() -> Result<Vec<Mount>> {
    Ok(vec![
        Mount::new("/", &web_dir())?,
        Mount::new(UPLOT_URL, &uplot_dir())
            .context(|| "uPlot is missing: run `npm ci` (cargo xtask build does)")?
            .only(&UPLOT_FILES),
    ])
}

/// Fails with a hint when the wasm package has not been built yet.
pub fn require_built_package() -> Result<()> {
    if pkg_js().is_file() && pkg_wasm().is_file() {
        Ok(())
    } else {
        Err(format!(
            "{} is missing: run `cargo xtask build` first",
            show_path(&pkg_js())
        )
        .into())
    }
}

/// Installs what is missing, compiles the wasm crate, generates the JS
/// bindings into `web/pkg/` and optimises the binary.
pub fn build() -> Result<()> {
    setup::ensure_wasm_target()?;
    let tools = setup::ensure_wasm_bindgen()?;
    setup::ensure_node_modules()?;
    compile_wasm()?;
    generate_bindings(&tools)?;
    optimize_wasm(&pkg_wasm());
    print_package_sizes()
}

/// Keeps the wasm's custom sections through rustc: `strip = true` in the
/// profile also drops `target_features`, without which wasm-bindgen cannot
/// see that reference types are enabled (it warns, and emits larger JS glue
/// with a heap slab instead of externref). Names and debug info are removed
/// later by wasm-opt, so the shipped binary is no larger.
const KEEP_TARGET_FEATURES: &str = "profile.wasm-release.strip=\"debuginfo\"";

/// `cargo build -p puma-wasm --target wasm32-unknown-unknown --profile wasm-release`.
fn compile_wasm() -> Result<()> {
    run(cargo().args([
        "build",
        "-p",
        WASM_PACKAGE,
        "--target",
        WASM_TARGET,
        "--profile",
        WASM_PROFILE,
        "--config",
        KEEP_TARGET_FEATURES,
    ]))
}

/// Runs `wasm-bindgen --target web` into a freshly emptied `web/pkg/`.
fn generate_bindings(tools: &WasmBindgen) -> Result<()> {
    let input = target_dir()
        .join(WASM_TARGET)
        .join(WASM_PROFILE)
        .join(format!("{}.wasm", WASM_PACKAGE.replace('-', "_")));
    let out = pkg_dir();
    if out.exists() {
        std::fs::remove_dir_all(&out).context(|| format!("clearing {}", out.display()))?;
    }
    run(command(tools.cli())
        .args(["--target", "web", "--out-name", OUT_NAME, "--out-dir"])
        .arg(&out)
        .arg(&input))?;
    install_facade(&out)
}

/// Hand-written modules shipped beside the facade as they are (`script.js`
/// and its types: `programToScript`, a program as a Robotics Toolbox script,
/// imported on its own so that the page loads it only when it is used).
const FACADE_MODULES: [&str; 2] = ["script.js", "script.d.ts"];

/// The hand-written entry module and its types (`crates/wasm/js/`), which
/// guard the generated classes (see that file): wasm-bindgen's
/// `puma560.js`/`.d.ts` become `puma560_bindings.*`, and the facade takes
/// their names, so `puma560.js` and `puma560_bg.wasm` are what users load.
/// The [`FACADE_MODULES`] go beside it (and so into `dist`).
fn install_facade(out: &Path) -> Result<()> {
    let js = repo_root().join("crates/wasm/js");
    for ext in ["js", "d.ts"] {
        let generated = out.join(format!("{OUT_NAME}.{ext}"));
        let bindings = out.join(format!("{OUT_NAME}_bindings.{ext}"));
        std::fs::rename(&generated, &bindings)
            .context(|| format!("renaming {}", generated.display()))?;
        std::fs::copy(js.join(format!("{OUT_NAME}.{ext}")), &generated)
            .context(|| format!("copying the facade to {}", generated.display()))?;
    }
    for name in FACADE_MODULES {
        std::fs::copy(js.join(name), out.join(name))
            .context(|| format!("copying {name} to {}", out.display()))?;
    }
    Ok(())
}

/// Optimises `wasm` in place with binaryen's wasm-opt. Never fails the build:
/// if wasm-opt is missing or rejects the module, the unoptimised file stays
/// and a note says so.
fn optimize_wasm(wasm: &Path) {
    let tool = setup::wasm_opt();
    if !tool.is_file() {
        say!(
            "    note: {} not found; skipping wasm-opt",
            show_path(&tool)
        );
        return;
    }
    let before = file_size(wasm);
    let tmp = wasm.with_extension("opt.wasm");
    let optimized = run(command(&tool)
        .arg(WASM_OPT_LEVEL)
        .args(WASM_OPT_FLAGS)
        .args(WASM_FEATURES)
        .arg(wasm)
        .arg("-o")
        .arg(&tmp))
    .and_then(|()| std::fs::rename(&tmp, wasm).context(|| "replacing the wasm with wasm-opt's"));
    match optimized {
        Ok(()) => say!(
            "    wasm-opt {WASM_OPT_LEVEL}: {} -> {}",
            human_bytes(before),
            human_bytes(file_size(wasm))
        ),
        Err(e) => {
            let _ = std::fs::remove_file(&tmp);
            say!("    note: skipping wasm-opt, keeping the unoptimised module ({e})");
        }
    }
}

/// Lists the generated package's main files with their sizes.
fn print_package_sizes() -> Result<()> {
    announce(format_args!("built {}", show_path(&pkg_dir())));
    for path in [pkg_js(), pkg_wasm()] {
        if !path.is_file() {
            return Err(format!("wasm-bindgen did not produce {}", path.display()).into());
        }
        say!(
            "    {:>10}  {}",
            human_bytes(file_size(&path)),
            show_path(&path)
        );
    }
    Ok(())
}

/// The size of a file in bytes, 0 if it cannot be read (only used for display).
pub fn file_size(path: &Path) -> u64 {
    std::fs::metadata(path).map(|m| m.len()).unwrap_or(0)
}
