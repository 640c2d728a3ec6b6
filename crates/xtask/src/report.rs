//! Running named steps and printing one summary table at the end.

use std::time::Instant;

use crate::say;
use crate::util::{announce, Result};

/// How a step ended.
#[derive(Debug, Clone, PartialEq)]
pub enum Outcome {
    /// It succeeded.
    Passed,
    /// It failed, with the reason.
    Failed(String),
    /// It was not run, with the reason.
    Skipped(String),
}

/// One row of the summary.
#[derive(Debug)]
struct Row {
    name: String,
    outcome: Outcome,
    seconds: f64,
}

/// The outcomes of a sequence of steps, in order.
#[derive(Debug, Default)]
pub struct Report {
    rows: Vec<Row>,
}

/// Whether `--only` (empty: everything) selects `step`.
pub fn selected(only: &[String], step: &str) -> bool {
    only.is_empty() || only.iter().any(|s| s == step)
}

impl Report {
    /// Runs `steps` in order and reports on each: a step `only` leaves out,
    /// or one that `blocked` gives a reason against (given the report so far,
    /// e.g. "the build failed"), is skipped; the others run `run_step`.
    pub fn steps(
        only: &[String],
        steps: &[&str],
        blocked: impl Fn(&str, &Report) -> Option<&'static str>,
        run_step: impl Fn(&str) -> Result<()>,
    ) -> Report {
        let mut report = Report::default();
        for &step in steps {
            if !selected(only, step) {
                report.skip(step, "not selected by --only");
            } else if let Some(why) = blocked(step, &report) {
                report.skip(step, why);
            } else {
                report.run(step, || run_step(step));
            }
        }
        report
    }

    /// Whether the build was selected and did not pass (steps that need it
    /// are then skipped).
    pub fn build_failed(&self, only: &[String]) -> bool {
        selected(only, "build") && !self.passed("build")
    }

    /// Runs `step` under `name`, recording whether it passed and how long it took.
    pub fn run(&mut self, name: &str, step: impl FnOnce() -> Result<()>) -> &Outcome {
        say!();
        announce(format_args!("step `{name}`"));
        let start = Instant::now();
        let outcome = match step() {
            Ok(()) => Outcome::Passed,
            Err(e) => {
                eprintln!("xtask: step `{name}` failed: {e}");
                Outcome::Failed(e.to_string())
            }
        };
        self.push(name, outcome, start.elapsed().as_secs_f64())
    }

    /// Records a step that was not run.
    pub fn skip(&mut self, name: &str, why: &str) {
        self.push(name, Outcome::Skipped(why.to_string()), 0.0);
    }

    fn push(&mut self, name: &str, outcome: Outcome, seconds: f64) -> &Outcome {
        self.rows.push(Row {
            name: name.to_string(),
            outcome,
            seconds,
        });
        &self.rows[self.rows.len() - 1].outcome
    }

    /// Whether the step called `name` ran and passed.
    pub fn passed(&self, name: &str) -> bool {
        self.rows
            .iter()
            .any(|r| r.name == name && r.outcome == Outcome::Passed)
    }

    /// The number of failed steps.
    pub fn failures(&self) -> usize {
        self.count(|o| matches!(o, Outcome::Failed(_)))
    }

    fn count(&self, pred: impl Fn(&Outcome) -> bool) -> usize {
        self.rows.iter().filter(|r| pred(&r.outcome)).count()
    }

    /// The table plus the closing `N passed, N failed` line, as text.
    pub fn render(&self) -> String {
        let width = self
            .rows
            .iter()
            .map(|r| r.name.len())
            .max()
            .unwrap_or(4)
            .max(4);
        let mut out = format!("{:<width$}  {:<7}  {:>8}  note\n", "step", "result", "time");
        for row in &self.rows {
            let (result, note) = match &row.outcome {
                Outcome::Passed => ("ok", ""),
                Outcome::Failed(why) => ("FAILED", why.as_str()),
                Outcome::Skipped(why) => ("skipped", why.as_str()),
            };
            let note = note.lines().next().unwrap_or("");
            out.push_str(&format!(
                "{:<width$}  {result:<7}  {:>7.1}s  {note}\n",
                row.name, row.seconds
            ));
        }
        let passed = self.count(|o| *o == Outcome::Passed);
        let skipped = self.count(|o| matches!(o, Outcome::Skipped(_)));
        out.push_str(&format!("\n{passed} passed, {} failed", self.failures()));
        if skipped > 0 {
            out.push_str(&format!(", {skipped} skipped"));
        }
        out.push('\n');
        out
    }

    /// Prints the summary; the last line is the plain `N passed, N failed`.
    pub fn print(&self) {
        say!();
        announce("summary");
        say!("{}", self.render().trim_end());
    }
}
