//! What a researcher found behind the claims' numbers, kept in a Markdown file beside the
//! runs (`sgim report --findings FILE`) and put under each claim of the report: the
//! report computes verdicts; why a claim does not hold (a defect, or a real difference
//! of this world from the paper's) is analysis, which a regenerated report must not lose.

use std::collections::BTreeMap;
use std::path::Path;

use crate::report::findings_error::FindingsError;
use crate::report::report_error::ReportError;

/// The findings, by claim number.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Findings {
    /// Claim number -> text (Markdown).
    pub by_claim: BTreeMap<usize, String>,
}

impl Findings {
    /// Reads `path`: sections headed `## Claim N` (N from 1 to 5); text before the first
    /// heading is ignored (a title, say), any other `## ` heading is refused.
    pub fn read(path: &Path) -> Result<Self, ReportError> {
        let text = crate::input_file::read_text(path, crate::input_file::MAX_TEXT_BYTES)
            .map_err(|source| ReportError::io(path, source))?;
        Self::parse(&text).map_err(|error| ReportError::Invalid {
            path: path.to_path_buf(),
            message: error.to_string(),
        })
    }

    /// Parses findings text; the error says the line.
    pub fn parse(text: &str) -> Result<Self, FindingsError> {
        let mut by_claim: BTreeMap<usize, String> = BTreeMap::new();
        let mut current: Option<usize> = None;
        for (line_number, line) in text.lines().enumerate() {
            if let Some(heading) = line.strip_prefix("## ") {
                let number = heading
                    .trim()
                    .strip_prefix("Claim ")
                    .and_then(|n| n.trim().parse::<usize>().ok())
                    .filter(|n| (1..=5).contains(n))
                    .ok_or_else(|| FindingsError::Heading {
                        line: line_number + 1,
                        heading: line.trim().to_string(),
                    })?;
                if by_claim.contains_key(&number) {
                    return Err(FindingsError::Repeated {
                        line: line_number + 1,
                        claim: number,
                    });
                }
                by_claim.insert(number, String::new());
                current = Some(number);
            } else if let Some(number) = current
                && let Some(section) = by_claim.get_mut(&number)
            {
                section.push_str(line);
                section.push('\n');
            }
        }
        for section in by_claim.values_mut() {
            *section = section.trim().to_string();
        }
        by_claim.retain(|_, text| !text.is_empty());
        Ok(Self { by_claim })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sections_go_to_their_claims() {
        let findings = Findings::parse(
            "# Findings\nintro\n## Claim 3\nA real difference.\n\nMore.\n## Claim 1\nnone\n",
        )
        .unwrap();
        assert_eq!(findings.by_claim[&3], "A real difference.\n\nMore.");
        assert_eq!(findings.by_claim[&1], "none");
        assert_eq!(findings.by_claim.len(), 2);
    }

    #[test]
    fn a_wrong_heading_names_its_line() {
        let error = Findings::parse("## Claim 3\nx\n## Claim 9\n")
            .unwrap_err()
            .to_string();
        assert_eq!(
            error,
            "line 3: heading `## Claim 9`: expected `## Claim 1` to `## Claim 5`"
        );
        let error = Findings::parse("## Clam 1\n").unwrap_err().to_string();
        assert!(error.starts_with("line 1:"), "{error}");
        let error = Findings::parse("## Claim 1\nx\n## Claim 1\ny\n")
            .unwrap_err()
            .to_string();
        assert_eq!(error, "line 3: claim 1 has a second section");
    }
}
