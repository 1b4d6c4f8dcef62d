//! Strategy choices: episodes per space and strategy, each strategy's share of the last
//! 1,000 episodes as a bar, and which teacher a strategy asks (its name says it).

use ratatui::Frame;
use ratatui::layout::{Constraint, Rect};
use ratatui::style::{Color, Modifier, Style};
use ratatui::widgets::{Cell, Row, Table};

use crate::console::model::Model;

/// Draws the strategy table into `area`.
pub fn draw(frame: &mut Frame, area: Rect, model: &Model, focused: bool) {
    let s = &model.snapshot;
    let block = super::titled("Strategies · last 1,000 % · Ω all-time", focused);
    let bar_width = 5usize;
    let mut header = vec![Cell::from("strategy"), Cell::from("recent")];
    // Columns: the strategy, its recent share, then episodes per goal space.
    header.extend(
        s.spaces
            .iter()
            .map(|sp| Cell::from(sp.name.replace("omega", "Ω"))),
    );
    let rows = s.strategies.iter().enumerate().map(|(i, name)| {
        let share = s.recent_shares.get(i).copied().unwrap_or(0.0);
        let filled = ((share * bar_width as f64).round() as usize).min(bar_width);
        let mut cells = vec![
            Cell::from(short(name)),
            Cell::from(format!(
                "{}{}{:>4.0}%",
                "█".repeat(filled),
                "·".repeat(bar_width - filled),
                share * 100.0
            )),
        ];
        cells.extend(
            (0..s.spaces.len())
                .map(|space| {
                    s.counts
                        .get(space)
                        .and_then(|row| row.get(i))
                        .copied()
                        .unwrap_or(0)
                })
                .map(|n| Cell::from(compact(n))),
        );
        Row::new(cells)
    });
    let mut widths = vec![Constraint::Length(12), Constraint::Length(11)];
    widths.extend(s.spaces.iter().map(|_| Constraint::Length(4)));
    let table = Table::new(rows, widths)
        .header(
            Row::new(header).style(
                Style::default()
                    .fg(Color::Gray)
                    .add_modifier(Modifier::BOLD),
            ),
        )
        .column_spacing(0)
        .block(block);
    frame.render_widget(table, area);
}

/// An episode count in at most three characters, so that the four-wide columns (no
/// spacing: the panel has no width to spare) always keep a blank between neighbours:
/// `317`, `11k` for 11,016, `.5M`, `12M`. Long runs reach five-digit counts, which written
/// out ran into the next column (`11016466` for 11,016 and 6,466).
fn compact(n: usize) -> String {
    match n {
        0..1_000 => n.to_string(),
        1_000..99_500 => format!("{}k", (n + 500) / 1_000),
        99_500..950_000 => format!(".{}M", (n + 50_000) / 100_000),
        950_000..99_500_000 => format!("{}M", (n + 500_000) / 1_000_000),
        _ => "1e8".to_string(),
    }
}

/// A strategy's name made short enough for the table (`mimic:PolicyTeacher1` as
/// `mimic:PT1`, `imitate:ProceduralTeacher3` as `imitate:ProcT3`).
fn short(name: &str) -> String {
    name.replace("mimic:PolicyTeacher", "mimic PT")
        .replace("imitate:ProceduralTeacher", "imitate T")
        .replace("operator-procedure", "op proc.")
        .replace("operator-policy", "op point.")
        .replace("procedure", "procedures")
        .replace("policy", "policies")
}

#[cfg(test)]
mod tests {
    use super::compact;

    #[test]
    fn counts_fit_three_characters_so_columns_never_touch() {
        assert_eq!(compact(0), "0");
        assert_eq!(compact(317), "317");
        assert_eq!(compact(999), "999");
        assert_eq!(compact(1_000), "1k");
        assert_eq!(compact(11_016), "11k");
        assert_eq!(compact(6_466), "6k");
        assert_eq!(compact(99_499), "99k");
        assert_eq!(compact(99_500), ".1M");
        assert_eq!(compact(500_000), ".5M");
        assert_eq!(compact(949_999), ".9M");
        assert_eq!(compact(950_000), "1M");
        assert_eq!(compact(12_345_678), "12M");
        assert_eq!(compact(100_000_000), "1e8");
        for n in (0..100_000_001).step_by(997) {
            assert!(compact(n).chars().count() <= 3, "{n}: {}", compact(n));
        }
    }
}
