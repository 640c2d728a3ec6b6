//! The bundled arms: the Robotics Toolbox for Python's 24 DH models (`roboticstoolbox.models.DH`),
//! a JSON file each in `models/` (written from the toolbox by `tests/fixtures/dh_zoo.py`, the
//! toolbox's version in each file's `source`): the robot is data.

#[cfg(feature = "json")]
use crate::chain::Chain;
use crate::error::KinematicsError;
#[cfg(feature = "json")]
use crate::error::Result;

/// `(name, JSON text)` of every bundled model, in the toolbox's grouping: the PUMA first, then
/// the industrial arms, the collaborative ones, the small and the planar ones. A `static`, not a
/// `const`: each use of a `const` array got its own copy of the 40 KB of text in the wasm module
/// (measured with twiggy, 2026-12-21).
static BUNDLED: [(&str, &str); 24] = [
    ("puma560", include_str!("../models/puma560.json")),
    ("stanford", include_str!("../models/stanford.json")),
    ("ur3", include_str!("../models/ur3.json")),
    ("ur5", include_str!("../models/ur5.json")),
    ("ur10", include_str!("../models/ur10.json")),
    ("irb140", include_str!("../models/irb140.json")),
    ("kr5", include_str!("../models/kr5.json")),
    ("panda", include_str!("../models/panda.json")),
    ("lwr4", include_str!("../models/lwr4.json")),
    ("sawyer", include_str!("../models/sawyer.json")),
    ("baxter", include_str!("../models/baxter.json")),
    ("jaco", include_str!("../models/jaco.json")),
    ("mico", include_str!("../models/mico.json")),
    ("cobra600", include_str!("../models/cobra600.json")),
    ("al5d", include_str!("../models/al5d.json")),
    ("orion5", include_str!("../models/orion5.json")),
    ("p8", include_str!("../models/p8.json")),
    ("planar2", include_str!("../models/planar2.json")),
    ("planar3", include_str!("../models/planar3.json")),
    ("twolink", include_str!("../models/twolink.json")),
    ("hyper", include_str!("../models/hyper.json")),
    ("hyper3d", include_str!("../models/hyper3d.json")),
    ("coil", include_str!("../models/coil.json")),
    ("ball", include_str!("../models/ball.json")),
];

/// The names of the bundled models (lower case: `"puma560"`, `"ur5"`, …), the PUMA first.
pub fn bundled_models() -> impl Iterator<Item = &'static str> {
    BUNDLED.iter().map(|(name, _)| *name)
}

/// The JSON text (the [`crate::RobotModel`] form) of the bundled model called `name`, for a
/// reader of its own (the wasm module reads it with the browser's `JSON.parse`).
pub fn bundled_model_json(name: &str) -> Option<&'static str> {
    BUNDLED
        .iter()
        .find(|(n, _)| *n == name)
        .map(|(_, text)| *text)
}

/// [`KinematicsError::UnknownModel`] for `name`, listing `extra` names and the bundled ones.
pub fn unknown_model(name: &str, extra: &[&str]) -> KinematicsError {
    let mut known: Vec<String> = extra.iter().map(|s| (*s).to_owned()).collect();
    known.extend(bundled_models().map(str::to_owned));
    KinematicsError::UnknownModel {
        name: name.to_owned(),
        known,
    }
}

#[cfg(feature = "json")]
impl Chain {
    /// The bundled model called `name` (one of [`bundled_models`]).
    ///
    /// # Errors
    /// [`KinematicsError::UnknownModel`] listing the known names.
    pub fn bundled(name: &str) -> Result<Chain> {
        let text = bundled_model_json(name).ok_or_else(|| unknown_model(name, &[]))?;
        Chain::from_json(text)
    }
}
