//! `sgim report`: the comparison of the runs found in some folders, as `report.md` and the
//! paper's figures 4 to 7 (SVG), written into one folder. The same runs give the same
//! report byte for byte, however they were gathered: nothing in it depends on the
//! folders' paths or the order they were given in.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use crate::report::claim_check::{ClaimCheck, Verdict};
use crate::report::claims::{check_claims, thresholds};
use crate::report::figure_file::FigureFile;
use crate::report::findings::Findings;
use crate::report::report_error::ReportError;
use crate::report::report_figures::draw_figures;
use crate::report::run_collection::RunCollection;
use crate::report::statistics::Spread;
use crate::report::variant_table::{Variant, variant_tables, variants};

/// The report's Markdown file.
pub const REPORT_FILE: &str = "report.md";

/// A report: the runs and the claims checked on them.
#[derive(Clone, Debug, PartialEq)]
pub struct ExperimentReport {
    /// The runs, by arm.
    pub runs: RunCollection,
    /// The five claims (of a plain comparison: empty when the runs are variants).
    pub claims: Vec<ClaimCheck>,
    /// The scenarios of a comparison made in several variants, each with its claims.
    pub variants: Vec<Variant>,
}

impl ExperimentReport {
    /// Gathers the runs in `folders` and checks the claims: on all of them, or on each
    /// variant when the same algorithms ran on several scenarios.
    pub fn build(folders: &[PathBuf]) -> Result<Self, ReportError> {
        let runs = RunCollection::gather(folders)?;
        let variants = variants(&runs);
        let claims = if variants.is_empty() {
            check_claims(&runs)
        } else {
            Vec::new()
        };
        Ok(Self {
            runs,
            claims,
            variants,
        })
    }

    /// Writes `report.md` and the figures into `out` (made if missing); returns the files.
    pub fn write(&self, out: &Path, findings: &Findings) -> Result<Vec<PathBuf>, ReportError> {
        std::fs::create_dir_all(out).map_err(|source| ReportError::io(out, source))?;
        let figures = draw_figures(&self.runs, out)?;
        let path = out.join(REPORT_FILE);
        std::fs::write(&path, self.markdown(&figures, findings))
            .map_err(|source| ReportError::io(&path, source))?;
        let mut files = vec![path];
        files.extend(figures.iter().map(|f| out.join(&f.file)));
        Ok(files)
    }

    /// The report's text.
    pub fn markdown(&self, figures: &[FigureFile], findings: &Findings) -> String {
        let mut text = String::new();
        let runs: usize = self.runs.arms.iter().map(|a| a.runs.len()).sum();
        let _ = writeln!(text, "# Experiment report\n");
        let _ = writeln!(
            text,
            "{runs} runs in {} arms (an algorithm in one evaluation mode, over seeds), made by \
             `sgim report` {}.\n",
            self.runs.arms.len(),
            env!("CARGO_PKG_VERSION")
        );
        if !self.runs.unfinished.is_empty() {
            let _ = writeln!(
                text,
                "{} unfinished run folders (CSVs but no `summary.json`: in progress, or killed) \
                 are left out.\n",
                self.runs.unfinished.len()
            );
        }
        self.errors_table(&mut text);
        if let Some(teaching) = crate::report::teaching_table::teaching_table(&self.runs) {
            text.push_str(&teaching);
        }
        let _ = writeln!(text, "## Figures\n");
        for figure in figures {
            let _ = writeln!(text, "![{}]({})\n", figure.caption, figure.file);
        }
        self.timing(&mut text);
        let _ = writeln!(text, "## The paper's claims\n\n{}\n", thresholds());
        if self.variants.is_empty() {
            write_claims(&mut text, &self.claims, findings, "###");
        } else {
            text.push_str(&variant_tables(&self.variants));
            for variant in &self.variants {
                let _ = writeln!(text, "### Variant {}\n", variant.scenario);
                write_claims(&mut text, &variant.claims, findings, "####");
            }
        }
        text
    }

    fn errors_table(&self, text: &mut String) {
        let spaces: Vec<String> = self
            .runs
            .arms
            .iter()
            .flat_map(|a| a.runs.first())
            .map(|r| r.spaces.clone())
            .max_by_key(Vec::len)
            .unwrap_or_default();
        let _ = writeln!(
            text,
            "## Final errors (mean +- standard deviation over seeds)\n\n\
             nn: the normalised distance from each benchmark point to the nearest reached \
             outcome (5 where a space was never reached), the global figure weighting each \
             space by its points. exec: L(point) re-executed for a sample of points per space, \
             its global figure the mean of the spaces; the two globals are not comparable.\n"
        );
        let mut header = "| algorithm | mode | seeds | global |".to_string();
        let mut rule = "|---|---|---|---|".to_string();
        for space in &spaces {
            let _ = write!(header, " {space} |");
            rule.push_str("---|");
        }
        let _ = writeln!(text, "{header}\n{rule}");
        for arm in &self.runs.arms {
            let mut row = format!("| {} | {} | {} |", arm.label, arm.mode, arm.runs.len());
            for space in std::iter::once("global").chain(spaces.iter().map(String::as_str)) {
                let cell =
                    Spread::of(&arm.final_errors(space)).map_or("".to_string(), |s| s.text(4));
                let _ = write!(row, " {cell} |");
            }
            let _ = writeln!(text, "{row}");
        }
        text.push('\n');
    }

    fn timing(&self, text: &mut String) {
        let _ = writeln!(
            text,
            "## Timing\n\nEach run's own figures (`summary.json`): wall-clock seconds, \
             evaluations and saves included, and episodes per second of learning.\n"
        );
        let _ = writeln!(
            text,
            "| algorithm | mode | runs | seconds per run | episodes per second |\n|---|---|---|---|---|"
        );
        let mut total = 0.0;
        for arm in &self.runs.arms {
            let seconds: Vec<f64> = arm.runs.iter().map(|r| r.summary.seconds).collect();
            let pace: Vec<f64> = arm
                .runs
                .iter()
                .map(|r| r.summary.episodes_per_second)
                .collect();
            total += seconds.iter().sum::<f64>();
            let cell = |v: &[f64], digits| Spread::of(v).map_or(String::new(), |s| s.text(digits));
            let _ = writeln!(
                text,
                "| {} | {} | {} | {} | {} |",
                arm.label,
                arm.mode,
                arm.runs.len(),
                cell(&seconds, 2),
                cell(&pace, 0)
            );
        }
        let _ = writeln!(text, "\nAll runs: {total:.1} s.\n");
        if !self.runs.records.is_empty() {
            let _ = writeln!(
                text,
                "The experiments' records (`experiment*.json`):\n\n\
                 | shard | jobs | ran | already complete | failed | wall seconds | seconds of runs |\n\
                 |---|---|---|---|---|---|---|"
            );
            for record in &self.runs.records {
                let tally = record.tally();
                let _ = writeln!(
                    text,
                    "| {} | {} | {} | {} | {} | {:.1} | {:.1} |",
                    record.shard.as_deref().unwrap_or("whole"),
                    record.jobs,
                    tally.ran,
                    tally.skipped,
                    tally.failed,
                    record.wall_seconds,
                    record.run_seconds()
                );
            }
            text.push('\n');
        }
    }
}

/// The claims, each with its parts, notes and finding, under headings of `level`.
fn write_claims(text: &mut String, claims: &[ClaimCheck], findings: &Findings, level: &str) {
    let verdicts: Vec<String> = claims
        .iter()
        .map(|c| format!("{} {}", c.number, c.verdict))
        .collect();
    let _ = writeln!(text, "In short: {}.\n", verdicts.join("; "));
    for claim in claims {
        let _ = writeln!(
            text,
            "{level} {}. {}: **{}**\n",
            claim.number, claim.claim, claim.verdict
        );
        for part in &claim.parts {
            let mark = if part.holds { "holds" } else { "does not hold" };
            let _ = writeln!(text, "- \"{}\": {}: {mark}.", part.words, part.text);
        }
        if !claim.parts.is_empty() {
            text.push('\n');
        }
        for note in &claim.notes {
            let label = if claim.verdict == Verdict::CannotCheck {
                "Why"
            } else {
                "Diagnostic"
            };
            let _ = writeln!(text, "{label}: {note}.\n");
        }
        if let Some(finding) = findings.by_claim.get(&claim.number) {
            let _ = writeln!(text, "**Finding.** {finding}\n");
        }
    }
}
