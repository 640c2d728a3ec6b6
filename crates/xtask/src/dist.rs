//! `cargo xtask dist`: the page as a self-contained static folder, ready to
//! copy to any web server or open through `cargo xtask serve --dir`.

use std::path::{Component, Path, PathBuf};

use crate::page::{self, file_size, UPLOT_FILES, UPLOT_URL};
use crate::say;
use crate::util::{announce, human_bytes, repo_root, show_path, Context, Result};

/// Builds the page and writes it to `out` (default `<root>/dist`).
pub fn dist(out: Option<&Path>) -> Result<()> {
    let out = match out {
        Some(path) => normalize(&std::env::current_dir()?.join(path)),
        None => repo_root().join("dist"),
    };
    check_destination(&out)?;
    page::build()?;
    announce(format_args!("writing {}", show_path(&out)));
    if out.exists() {
        std::fs::remove_dir_all(&out).context(|| format!("removing the old {}", out.display()))?;
    }
    copy_tree(&page::web_dir(), &out)?;
    copy_vendor_files(&out)?;
    print_sizes(&out)
}

/// Refuses destinations that would clobber the sources or something that is
/// not an earlier dist.
fn check_destination(out: &Path) -> Result<()> {
    let root = repo_root();
    let web = page::web_dir();
    if root.starts_with(out) || web.starts_with(out) || out.starts_with(&web) {
        return Err(format!(
            "refusing to write dist to {}: it overlaps the sources",
            out.display()
        )
        .into());
    }
    let is_nonempty_dir = std::fs::read_dir(out).is_ok_and(|mut d| d.next().is_some());
    if is_nonempty_dir && !out.join("index.html").is_file() {
        return Err(format!(
            "refusing to replace {}: it is not empty and has no index.html (not an earlier dist)",
            out.display()
        )
        .into());
    }
    Ok(())
}

/// Copies `from` into `to` recursively, leaving out hidden files (such as the
/// `.gitignore` wasm-bindgen writes into pkg/).
fn copy_tree(from: &Path, to: &Path) -> Result<()> {
    std::fs::create_dir_all(to).context(|| format!("creating {}", to.display()))?;
    let entries = std::fs::read_dir(from).context(|| format!("reading {}", from.display()))?;
    for entry in entries {
        let entry = entry.context(|| format!("reading {}", from.display()))?;
        if entry.file_name().to_string_lossy().starts_with('.') {
            continue;
        }
        let (src, dst) = (entry.path(), to.join(entry.file_name()));
        if src.is_dir() {
            copy_tree(&src, &dst)?;
        } else {
            std::fs::copy(&src, &dst)
                .context(|| format!("copying {} to {}", src.display(), dst.display()))?;
        }
    }
    Ok(())
}

/// Copies uPlot's files to the folder the page loads them from.
fn copy_vendor_files(out: &Path) -> Result<()> {
    let dest = out.join(UPLOT_URL.trim_matches('/'));
    std::fs::create_dir_all(&dest).context(|| format!("creating {}", dest.display()))?;
    for name in UPLOT_FILES {
        let src = page::uplot_dir().join(name);
        std::fs::copy(&src, dest.join(name))
            .context(|| format!("copying {} (is node_modules installed?)", src.display()))?;
    }
    Ok(())
}

/// Prints every file with its size, and the total.
fn print_sizes(out: &Path) -> Result<()> {
    let mut files = Vec::new();
    list_files(out, &mut files)?;
    files.sort();
    let mut total = 0;
    for file in &files {
        let size = file_size(file);
        total += size;
        let rel = file.strip_prefix(out).unwrap_or(file);
        say!("    {:>10}  {}", human_bytes(size), rel.display());
    }
    say!(
        "    {:>10}  total, {} files in {}",
        human_bytes(total),
        files.len(),
        show_path(out)
    );
    say!("    (compressed transfer sizes: `cargo xtask bench --only build,page`)");
    // What the web server must add (README "Putting it in a course page").
    say!(
        "    serve .wasm as application/wasm, and every file with `Access-Control-Allow-Origin: *`"
    );
    say!("    if course pages on other sites import embed.js or pkg/puma560.js from it");
    Ok(())
}

/// Collects every file below `dir`.
fn list_files(dir: &Path, files: &mut Vec<PathBuf>) -> Result<()> {
    for entry in std::fs::read_dir(dir).context(|| format!("reading {}", dir.display()))? {
        let path = entry
            .context(|| format!("reading {}", dir.display()))?
            .path();
        if path.is_dir() {
            list_files(&path, files)?;
        } else {
            files.push(path);
        }
    }
    Ok(())
}

/// Removes `.` and `..` components lexically (the path may not exist yet).
fn normalize(path: &Path) -> PathBuf {
    let mut out = PathBuf::new();
    for component in path.components() {
        match component {
            Component::CurDir => {}
            Component::ParentDir => {
                out.pop();
            }
            other => out.push(other),
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn normalize_drops_dots() {
        assert_eq!(
            normalize(Path::new("/a/b/../c/./d")),
            PathBuf::from("/a/c/d")
        );
    }

    #[test]
    fn refuses_to_overwrite_the_sources() {
        let root = repo_root();
        assert!(check_destination(&root).is_err());
        assert!(check_destination(root.parent().unwrap()).is_err());
        assert!(check_destination(&root.join("web")).is_err());
        assert!(check_destination(&root.join("web/dist")).is_err());
        assert!(
            check_destination(&root.join("crates")).is_err(),
            "non-empty, no index.html"
        );
        assert!(check_destination(&root.join("no-such-dist-folder")).is_ok());
    }
}
