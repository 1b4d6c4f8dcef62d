//! The interest map: the region leaves of one space (one strategy's trees, or the best
//! over strategies) on two chosen dimensions, painted by interest in half blocks (two
//! pixels per cell), the top 10 outlined, recent goals marked.

use ratatui::Frame;
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::{Color, Style};
use ratatui::text::Line;
use ratatui::widgets::{Paragraph, Widget};

use crate::console::model::Model;
use crate::console::panels::palette::{GOAL, heat};
use crate::math::Real;
use crate::session::interest_view::{InterestView, StrategyFilter};

/// Draws the interest map into `area`.
pub fn draw(frame: &mut Frame, area: Rect, model: &Model, focused: bool) {
    let s = &model.snapshot;
    let space = s
        .spaces
        .get(model.view.space)
        .map_or("?", |s| s.name.as_str());
    let strategy = match model.view.filter {
        StrategyFilter::Best => "best".to_string(),
        StrategyFilter::Only(strategy) => s.strategy_name(strategy),
    };
    let dims = s.interest.as_ref().map_or(model.view.dims, |v| v.dims);
    let title = format!("Interest {space} · {strategy}");
    // The axes: each drawn dimension's name and range.
    let axes = s.interest.as_ref().map_or_else(String::new, |view| {
        let (lower, upper) = view.bounds;
        let name = |k: usize| dimension_name(space, dims[k]);
        format!(
            " → {} {:.2}..{:.2}  ↑ {} {:.2}..{:.2} ",
            name(0),
            lower[0],
            upper[0],
            name(1),
            lower[1],
            upper[1]
        )
    });
    let max = s.interest.as_ref().map_or(0.0, |v| v.max_interest);
    let legend = if area.width >= 60 {
        format!(" by rank · max {max:.4} ")
    } else {
        " by rank ".to_string()
    };
    let block = super::titled(&title, focused)
        .title_bottom(Line::from(axes))
        .title_bottom(Line::from(legend).right_aligned());
    let inner = block.inner(area);
    frame.render_widget(block, area);
    match &s.interest {
        Some(view)
            if view.leaves.iter().any(|l| l.interest > 0.0) || !s.recent_goals.is_empty() =>
        {
            frame.render_widget(
                HeatMap {
                    view,
                    goals: &s.recent_goals,
                },
                inner,
            );
        }
        _ => frame.render_widget(
            Paragraph::new("no interest measured yet in this space"),
            inner,
        ),
    }
}

/// The half-block heat map itself.
pub struct HeatMap<'a> {
    /// The leaves.
    pub view: &'a InterestView,
    /// Recent goals (own units, full dimension).
    pub goals: &'a [Vec<Real>],
}

impl Widget for HeatMap<'_> {
    fn render(self, area: Rect, buf: &mut Buffer) {
        if area.width == 0 || area.height == 0 {
            return;
        }
        let (lower, upper) = self.view.bounds;
        let width = usize::from(area.width);
        let height = usize::from(area.height) * 2;
        let span = [
            (upper[0] - lower[0]).max(1e-12),
            (upper[1] - lower[1]).max(1e-12),
        ];
        // Each pixel's colour: the highest interest among the leaves covering it; white on
        // the edge of a top-10 leaf; a goal mark over everything.
        let to_pixel = |x: Real, y: Real| -> (usize, usize) {
            let px = ((x - lower[0]) / span[0] * width as Real).floor();
            let py = ((upper[1] - y) / span[1] * height as Real).floor();
            (
                (px.max(0.0) as usize).min(width - 1),
                (py.max(0.0) as usize).min(height - 1),
            )
        };
        // Coloured by rank, not by value: interests span decades, and on a linear scale
        // the few top regions wash the rest out.
        let ranks = interest_ranks(self.view);
        let mut pixels = vec![heat(0.0); width * height];
        let mut levels = vec![Real::NEG_INFINITY; width * height];
        for (leaf, rank) in self.view.leaves.iter().zip(&ranks) {
            let (x0, y1) = to_pixel(leaf.lower[0], leaf.lower[1]);
            let (x1, y0) = to_pixel(leaf.upper[0], leaf.upper[1]);
            let colour = heat(*rank);
            for y in y0..=y1 {
                for x in x0..=x1 {
                    let i = y * width + x;
                    if leaf.interest > levels[i] {
                        levels[i] = leaf.interest;
                        pixels[i] = colour;
                    }
                }
            }
        }
        for leaf in self.view.leaves.iter().filter(|l| l.rank.is_some()) {
            let (x0, y1) = to_pixel(leaf.lower[0], leaf.lower[1]);
            let (x1, y0) = to_pixel(leaf.upper[0], leaf.upper[1]);
            for x in x0..=x1 {
                pixels[y0 * width + x] = Color::White;
                pixels[y1 * width + x] = Color::White;
            }
            for y in y0..=y1 {
                pixels[y * width + x0] = Color::White;
                pixels[y * width + x1] = Color::White;
            }
        }
        let [a, b] = self.view.dims;
        for goal in self.goals {
            if let (Some(x), Some(y)) = (goal.get(a), goal.get(b)) {
                let (px, py) = to_pixel(*x, *y);
                pixels[py * width + px] = GOAL;
            }
        }
        for row in 0..usize::from(area.height) {
            for column in 0..width {
                let top = pixels[2 * row * width + column];
                let bottom = pixels[(2 * row + 1) * width + column];
                let position = (area.x + column as u16, area.y + row as u16);
                if let Some(cell) = buf.cell_mut(position) {
                    cell.set_symbol("▀")
                        .set_style(Style::default().fg(top).bg(bottom));
                }
            }
        }
    }
}

/// Each leaf's place in the ranking by interest, as a heat in [0, 1]: the most interesting
/// leaf 1, the least of those with positive interest near 0, the others 0.
fn interest_ranks(view: &InterestView) -> Vec<Real> {
    let mut order: Vec<usize> = (0..view.leaves.len())
        .filter(|&i| view.leaves[i].interest > 0.0)
        .collect();
    order.sort_by(|&a, &b| view.leaves[b].interest.total_cmp(&view.leaves[a].interest));
    let mut ranks = vec![0.0; view.leaves.len()];
    #[allow(clippy::cast_precision_loss)] // region counts
    let count = order.len() as Real;
    for (place, leaf) in order.into_iter().enumerate() {
        #[allow(clippy::cast_precision_loss)]
        let place = place as Real;
        ranks[leaf] = 1.0 - place / count.max(1.0);
    }
    ranks
}

/// The name of dimension `dim` of the space `space` (the YuMi world's, else its number).
fn dimension_name(space: &str, dim: usize) -> String {
    let names: &[&str] = match space {
        "omega0" | "omega1" | "omega2" => &["x", "y"],
        "omega3" => &["x1", "y1", "x2", "y2"],
        "omega4" => &["f", "l", "b"],
        _ => &[],
    };
    names
        .get(dim)
        .map_or_else(|| format!("dim {dim}"), |n| (*n).to_string())
}
