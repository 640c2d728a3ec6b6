//! Running named steps and printing one summary table at the end, with each
//! JS test file's time above it.

use std::path::Path;
use std::time::Instant;

use crate::say;
use crate::util::{announce, show_path, Result};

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

/// How long one JS test file took, as `tests/support/file-times.mjs`
/// reports it: the whole run of its process, hooks and all.
#[derive(Debug, Clone, PartialEq)]
pub struct FileTime {
    /// The step that ran it (`node`, `browser`).
    pub step: String,
    /// The file, relative to the repository root when inside it.
    pub file: String,
    /// Its time in seconds.
    pub seconds: f64,
    /// Whether all of its tests passed.
    pub passed: bool,
}

impl FileTime {
    /// The reporter's lines, `<file>\t<milliseconds>\t<ok|failed>`, as run by
    /// `step`; lines that are not of that form are left out.
    pub fn parse(step: &str, text: &str) -> Vec<FileTime> {
        text.lines()
            .filter_map(|line| {
                let mut fields = line.split('\t');
                let (file, ms, result) = (fields.next()?, fields.next()?, fields.next()?);
                let ms: f64 = ms.parse().ok().filter(|ms: &f64| ms.is_finite())?;
                Some(FileTime {
                    step: step.to_string(),
                    file: show_path(Path::new(file)),
                    seconds: ms / 1000.0,
                    passed: result == "ok",
                })
            })
            .collect()
    }
}

/// The outcomes of a sequence of steps, in order, and the JS files' times.
#[derive(Debug, Default)]
pub struct Report {
    rows: Vec<Row>,
    files: Vec<FileTime>,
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

    /// Adds JS test files' times, listed above the steps.
    pub fn add_file_times(&mut self, files: impl IntoIterator<Item = FileTime>) {
        self.files.extend(files);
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

    /// The files' times (each step's files, slowest first), then the table
    /// of steps and the closing `N passed, N failed` line, as text.
    pub fn render(&self) -> String {
        let mut out = self.render_files();
        let width = self
            .rows
            .iter()
            .map(|r| r.name.len())
            .max()
            .unwrap_or(4)
            .max(4);
        out.push_str(&format!(
            "{:<width$}  {:<7}  {:>8}  note\n",
            "step", "result", "time"
        ));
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

    /// The table of file times with a blank line after it; empty without any.
    fn render_files(&self) -> String {
        if self.files.is_empty() {
            return String::new();
        }
        let mut files: Vec<&FileTime> = self.files.iter().collect();
        let first_run = |step: &str| self.files.iter().position(|f| f.step == step);
        files.sort_by(|a, b| {
            let by_step = first_run(&a.step).cmp(&first_run(&b.step));
            by_step.then(b.seconds.total_cmp(&a.seconds))
        });
        let width = files.iter().map(|f| f.file.len()).max().unwrap_or(4).max(4);
        let mut out = format!(
            "{:<width$}  {:<7}  {:<7}  {:>8}\n",
            "file", "step", "result", "time"
        );
        for f in files {
            let result = if f.passed { "ok" } else { "FAILED" };
            out.push_str(&format!(
                "{:<width$}  {:<7}  {result:<7}  {:>7.1}s\n",
                f.file, f.step, f.seconds
            ));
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
