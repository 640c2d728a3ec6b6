//! One error of every kind and code: the error schema as data ([`KinematicsError::examples`]).

use super::*;

impl KinematicsError {
    /// One error of every kind, and of every `problem`, `reason` and `singularity` code: the
    /// error schema as data, for tests that tie what reads errors (the wasm adapter, a page's
    /// message catalogues) to the one definition here. Not for messages a user sees.
    #[doc(hidden)]
    pub fn examples() -> Vec<KinematicsError> {
        use KinematicsError as E;
        let jumps = vec![Jump { joint: 4, by: 3.1 }, Jump { joint: 6, by: -3.1 }];
        let mut all = vec![
            E::WrongLength {
                what: "joint vector q",
                expected: 6,
                length: 5,
            },
            E::NotFinite {
                what: "joint vector q",
                index: 3,
                value: f64::NAN,
            },
            E::OutOfRange {
                what: "start joint vector q0",
                index: 1,
                value: 1e300,
                limit: 1e6,
            },
            E::OutOfLimits {
                joint: 3,
                value: 1.0,
                min: -1.0,
                max: 0.5,
                current: None,
            },
            E::OutOfLimits {
                joint: 3,
                value: 1.0,
                min: -1.0,
                max: 0.5,
                current: Some(0.4),
            },
            E::NoSuchConfiguration {
                config: "lun".into(),
            },
            E::BadConfiguration { given: "x".into() },
            E::BadRpyOrder {
                given: "yxz".into(),
            },
            E::UnknownPose {
                name: "qX".into(),
                known: vec!["qA".into()],
            },
            E::UnknownModel {
                name: "ur6".into(),
                known: vec!["ur5".into()],
            },
            E::NotSolved { seeds: 101 },
            E::Json {
                message: "EOF".into(),
            },
            E::BadJointIndex { index: 7, dof: 6 },
            E::BadJogFrame {
                given: "base".into(),
            },
            E::ConfigChange {
                from: "lun".into(),
                to: "ldn".into(),
                joint: 3,
                jumps: jumps.clone(),
            },
            E::ConfigChange {
                from: "lun".into(),
                to: "ldn".into(),
                joint: 3,
                jumps: Vec::new(),
            },
            E::TooFast {
                joint: 2,
                value: 0.66,
                limit: 0.5,
                min_duration: 2.64,
            },
            E::Collision {
                a: Body::Pedestal,
                b: Body::Link(5),
                distance: -0.0021,
            },
        ];
        all.extend(
            UnreachableReason::ALL
                .iter()
                .map(|&reason| E::Unreachable { reason, by: 0.01 }),
        );
        for &singularity in Singularity::ALL {
            all.push(E::Singular {
                singularity,
                joint: 5,
                jumps: jumps.clone(),
            });
            all.push(E::Singular {
                singularity,
                joint: 5,
                jumps: Vec::new(),
            });
        }
        all.extend(ModelProblem::ALL.iter().map(|&problem| E::InvalidModel {
            field: "links[3].d".into(),
            problem,
            value: 1e3,
            limit: 100.0,
        }));
        all.extend(
            GeometryProblem::ALL
                .iter()
                .map(|&problem| E::UnsupportedGeometry {
                    parameter: "links[4].d".into(),
                    problem,
                    value: 0.05,
                    required: 0.0,
                }),
        );
        all.extend(TimeProblem::ALL.iter().map(|&problem| E::InvalidTime {
            problem,
            index: 2,
            value: 0.5,
            limit: 1.0,
        }));
        all.extend(
            TransformProblem::ALL
                .iter()
                .map(|&problem| E::NotATransform {
                    problem,
                    index: 5,
                    value: 2.0,
                    limit: 1e-6,
                }),
        );
        all.extend(
            ProgramProblem::ALL
                .iter()
                .map(|&problem| E::InvalidProgram {
                    path: "moves[2].to".into(),
                    problem,
                    detail: "P9".into(),
                    value: 101.0,
                    limit: 100.0,
                }),
        );
        all
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_examples_have_every_kind_and_finished_messages() {
        let all = KinematicsError::examples();
        let mut kinds: Vec<&str> = all.iter().map(KinematicsError::kind).collect();
        kinds.sort_unstable();
        kinds.dedup();
        assert_eq!(
            kinds.len(),
            KinematicsError::KINDS,
            "one of each kind: {kinds:?}"
        );
        for e in &all {
            let text = e.to_string();
            assert!(
                !text.contains('{') && !text.contains('}'),
                "{}: {text}",
                e.kind()
            );
        }
    }
}
