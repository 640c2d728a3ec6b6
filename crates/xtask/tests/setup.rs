//! Reading wasm-bindgen's version out of `Cargo.lock`.

use xtask::setup::{locked_versions, locked_wasm_bindgen_version};

const LOCK: &str = r#"
version = 4

[[package]]
name = "wasm-bindgen"
version = "0.2.130"
source = "registry+https://github.com/rust-lang/crates.io-index"

[[package]]
name = "wasm-bindgen-backend"
version = "0.2.99"

[[package]]
name = "other"
dependencies = [
 "wasm-bindgen",
]
version = "1.0.0"
"#;

#[test]
fn finds_the_locked_version_only_for_the_exact_name() {
    assert_eq!(locked_versions(LOCK, "wasm-bindgen").unwrap(), ["0.2.130"]);
    assert_eq!(
        locked_versions(LOCK, "wasm-bindgen-backend").unwrap(),
        ["0.2.99"]
    );
    assert!(locked_versions(LOCK, "missing").unwrap().is_empty());
    assert!(locked_versions("version = 4\n", "x").unwrap().is_empty());
    assert!(
        locked_versions("[[package]\nname =", "x").is_err(),
        "not TOML"
    );
}

#[test]
fn the_real_lockfile_pins_one_wasm_bindgen() {
    let v = locked_wasm_bindgen_version().expect("Cargo.lock names wasm-bindgen");
    assert!(v.starts_with("0.2."), "{v}");
}
