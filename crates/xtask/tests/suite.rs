//! How `cargo xtask test` splits the JS test files between its `node` step
//! (kept by `--skip-browser`) and its `browser` step.

use std::path::PathBuf;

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
        "i18n.test.mjs",
        "js-api.test.mjs",
        "program-api.test.mjs",
        "program-script.test.mjs",
        "quickstart.test.mjs",
        "url.test.mjs",
        "workspace-api.test.mjs",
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
