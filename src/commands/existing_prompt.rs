//! The console's question when a new session would write where a run already is (a save
//! with episodes, a run folder with episodes or an operator's journal): resume it, start a
//! new one beside it, or overwrite it, which asks again. Asked on the terminal before the
//! console takes it over; nothing is touched until the person answers.

use std::io::{BufRead, Write};
use std::path::PathBuf;

use sgim::run::existing_run::ExistingRun;

/// What the person chose.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum ExistingChoice {
    /// Resume the saved run.
    Resume,
    /// A new run beside it (the numbered save and folder).
    Beside,
    /// Replace it (confirmed a second time).
    Overwrite,
    /// Change nothing and leave.
    Quit,
}

/// Asks what to do about `existing`; `beside` is where a new run would go. The end of the
/// input (or `q`) changes nothing.
pub(crate) fn ask_about(
    existing: &ExistingRun,
    beside: &(PathBuf, PathBuf),
    input: &mut impl BufRead,
    output: &mut impl Write,
) -> std::io::Result<ExistingChoice> {
    let resumable = existing.save.is_some();
    writeln!(output, "{existing}.")?;
    loop {
        if resumable {
            writeln!(output, "  r  resume it")?;
        }
        writeln!(
            output,
            "  n  start a new one beside it: {} and {}",
            beside.0.display(),
            beside.1.display()
        )?;
        writeln!(output, "  o  overwrite it (asks again)")?;
        writeln!(output, "  q  quit, nothing changed")?;
        write!(output, "> ")?;
        output.flush()?;
        let Some(answer) = read_answer(input)? else {
            return Ok(ExistingChoice::Quit);
        };
        match answer.as_str() {
            "r" if resumable => return Ok(ExistingChoice::Resume),
            "n" => return Ok(ExistingChoice::Beside),
            "q" => return Ok(ExistingChoice::Quit),
            "o" => {
                write!(
                    output,
                    "replace it? what is there is lost (an operator's journal is kept beside); type yes: "
                )?;
                output.flush()?;
                match read_answer(input)?.as_deref() {
                    Some("yes") => return Ok(ExistingChoice::Overwrite),
                    None => return Ok(ExistingChoice::Quit),
                    Some(_) => writeln!(output, "not replaced.")?,
                }
            }
            other => writeln!(output, "{other:?}: answer one of the letters")?,
        }
    }
}

/// The next line, trimmed; `None` at the end of the input.
fn read_answer(input: &mut impl BufRead) -> std::io::Result<Option<String>> {
    let mut line = String::new();
    if input.read_line(&mut line)? == 0 {
        return Ok(None);
    }
    Ok(Some(line.trim().to_string()))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn existing(save: bool) -> ExistingRun {
        ExistingRun {
            save: save.then(|| (PathBuf::from("saves/op-0.save"), 4_672)),
            folder: Some(PathBuf::from("runs/op-0")),
            journal: true,
        }
    }

    fn ask(existing: &ExistingRun, typed: &str) -> (ExistingChoice, String) {
        let beside = (
            PathBuf::from("saves/op-0.2.save"),
            PathBuf::from("runs/op-0.2"),
        );
        let mut said = Vec::new();
        let choice = ask_about(existing, &beside, &mut typed.as_bytes(), &mut said).unwrap();
        (choice, String::from_utf8(said).unwrap())
    }

    #[test]
    fn each_letter_chooses_and_overwrite_asks_again() {
        let run = existing(true);
        assert_eq!(ask(&run, "r\n").0, ExistingChoice::Resume);
        let (choice, said) = ask(&run, "n\n");
        assert_eq!(choice, ExistingChoice::Beside);
        assert!(said.contains("saves/op-0.2.save and runs/op-0.2"), "{said}");
        assert!(said.contains("saves/op-0.save holds a saved run"), "{said}");
        assert_eq!(ask(&run, "o\nyes\n").0, ExistingChoice::Overwrite);
        assert_eq!(ask(&run, "q\n").0, ExistingChoice::Quit);
    }

    #[test]
    fn an_unconfirmed_overwrite_or_the_end_of_input_changes_nothing() {
        let run = existing(true);
        let (choice, said) = ask(&run, "o\ny\nn\n");
        assert_eq!(choice, ExistingChoice::Beside);
        assert!(said.contains("not replaced."), "{said}");
        assert_eq!(ask(&run, "").0, ExistingChoice::Quit);
        assert_eq!(ask(&run, "o\n").0, ExistingChoice::Quit);
        assert_eq!(ask(&run, "x\nq\n").0, ExistingChoice::Quit);
    }

    #[test]
    fn without_a_save_there_is_nothing_to_resume() {
        let run = existing(false);
        let (choice, said) = ask(&run, "r\nq\n");
        assert_eq!(choice, ExistingChoice::Quit);
        assert!(!said.contains("resume it"), "{said}");
    }
}
