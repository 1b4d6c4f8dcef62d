//! The page every figure is drawn on: its size, the palette, the title, the legend beside
//! the plot, and the "no data" page.

use std::path::Path;

use plotters::coord::Shift;
use plotters::element::DashedPathElement;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::figure_error::{FigureError, draw_err, write_err};

/// Width of every figure, in pixels.
pub const FIGURE_WIDTH: u32 = 960;
/// Height of every figure, in pixels.
pub const FIGURE_HEIGHT: u32 = 600;

/// The note drawn on a figure that has nothing to show.
pub const NO_DATA: &str = "no data";

/// The drawing area of an SVG page (or of a part of one).
pub(super) type Area<'a> = DrawingArea<SVGBackend<'a>, Shift>;

/// The fixed palette (Tableau 10), used in order and then again.
const PALETTE: [RGBColor; 10] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
    RGBColor(188, 189, 34),
    RGBColor(23, 190, 207),
];

/// The palette colour of series `i`.
pub(super) fn colour(i: usize) -> RGBColor {
    PALETTE[i % PALETTE.len()]
}

/// The colour of item `i` of `n` that must all differ (the categories of one chart): the
/// palette while it lasts, else hues spread evenly round the wheel (the palette repeats
/// after ten, and a policy size of 11 would read as 1).
pub(super) fn distinct_colour(i: usize, n: usize) -> RGBColor {
    if n <= PALETTE.len() {
        return colour(i);
    }
    #[allow(clippy::cast_precision_loss)] // a few dozen categories
    let hue = i as f64 / n as f64;
    let (r, g, b) = HSLColor(hue, 0.7, 0.45).rgb();
    RGBColor(r, g, b)
}

/// The name of item `i`, or a stand-in (`{stand_in}{i}`) when `names` is too short.
pub(super) fn name_of(names: &[String], i: usize, stand_in: &str) -> String {
    names
        .get(i)
        .cloned()
        .unwrap_or_else(|| format!("{stand_in}{i}"))
}

/// How a legend entry is marked.
#[derive(Clone, Copy)]
pub(super) enum Mark {
    /// A line of this colour and width, as in a line chart.
    Line(RGBColor, u32),
    /// A filled square, as in a bar chart.
    Bar(RGBColor),
    /// A line over a translucent box of the same colour, as in a band chart.
    Band {
        /// The line's and the box's colour.
        colour: RGBColor,
        /// The line's width.
        width: u32,
        /// Whether the line is dashed (a reference series).
        dashed: bool,
    },
}

/// Opacity of the box behind a [`Mark::Band`], as the band it stands for.
const LEGEND_BAND_OPACITY: f64 = 0.2;

/// Height of one legend row, in pixels.
const LEGEND_ROW: i32 = 20;

/// The width of a legend panel that holds `entries`.
fn legend_width(entries: &[(String, Mark)]) -> u32 {
    let longest = entries
        .iter()
        .map(|(l, _)| l.chars().count())
        .max()
        .unwrap_or(0);
    let longest = u32::try_from(longest).unwrap_or(u32::MAX);
    longest.saturating_mul(7).saturating_add(70).clamp(120, 360)
}

/// Splits `body` into the plot (returned) and, right of it, a boxed legend of `entries`
/// (no room is taken when there are none).
pub(super) fn split_legend<'a>(
    path: &Path,
    body: &Area<'a>,
    entries: &[(String, Mark)],
) -> Result<Area<'a>, FigureError> {
    let (w, _) = body.dim_in_pixel();
    if entries.is_empty() {
        return Ok(body.clone());
    }
    let legend_w = legend_width(entries).min(w / 2);
    let (plot, legend) = body.split_horizontally(w - legend_w);
    let top: i32 = 20;
    let rows = i32::try_from(entries.len()).unwrap_or(i32::MAX / LEGEND_ROW);
    let right = i32::try_from(legend_w).unwrap_or(i32::MAX) - 20;
    legend
        .draw(&Rectangle::new(
            [
                (0, top),
                (
                    right,
                    top.saturating_add(rows.saturating_mul(LEGEND_ROW)) + 10,
                ),
            ],
            BLACK.stroke_width(1),
        ))
        .map_err(draw_err(path))?;
    let font = ("sans-serif", 13)
        .into_font()
        .color(&BLACK)
        .pos(Pos::new(HPos::Left, VPos::Center));
    for (i, (label, mark)) in entries.iter().enumerate() {
        let row = i32::try_from(i).unwrap_or(i32::MAX / LEGEND_ROW);
        let y = top + 5 + LEGEND_ROW / 2 + row.saturating_mul(LEGEND_ROW);
        match *mark {
            Mark::Line(c, width) => legend.draw(&PathElement::new(
                vec![(8, y), (32, y)],
                c.stroke_width(width),
            )),
            Mark::Bar(c) => legend.draw(&Rectangle::new([(13, y - 6), (27, y + 6)], c.filled())),
            Mark::Band {
                colour,
                width,
                dashed,
            } => {
                let fill = colour.mix(LEGEND_BAND_OPACITY).filled();
                legend
                    .draw(&Rectangle::new([(8, y - 6), (32, y + 6)], fill))
                    .map_err(draw_err(path))?;
                let stroke = colour.stroke_width(width);
                if dashed {
                    legend.draw(&DashedPathElement::new(vec![(8, y), (32, y)], 7, 4, stroke))
                } else {
                    legend.draw(&PathElement::new(vec![(8, y), (32, y)], stroke))
                }
            }
        }
        .map_err(draw_err(path))?;
        legend
            .draw(&Text::new(label.clone(), (40, y), font.clone()))
            .map_err(draw_err(path))?;
    }
    Ok(plot)
}

/// Draws the title, then splits the rest into the plot (returned) and, right of it, a
/// boxed legend of `entries`.
pub(super) fn frame<'a>(
    path: &Path,
    root: &Area<'a>,
    title: &str,
    entries: &[(String, Mark)],
) -> Result<Area<'a>, FigureError> {
    let body = root
        .titled(title, ("sans-serif", 28))
        .map_err(draw_err(path))?;
    split_legend(path, &body, entries)
}

/// Opens a [`FIGURE_WIDTH`] x [`FIGURE_HEIGHT`] SVG file, draws `body` on a white page and
/// writes the file.
pub(super) fn render<F>(path: &Path, body: F) -> Result<(), FigureError>
where
    F: FnOnce(&Area<'_>) -> Result<(), FigureError>,
{
    render_sized(path, (FIGURE_WIDTH, FIGURE_HEIGHT), body)
}

/// Opens an SVG file of `size` pixels, draws `body` on a white page and writes the file.
pub(super) fn render_sized<F>(path: &Path, size: (u32, u32), body: F) -> Result<(), FigureError>
where
    F: FnOnce(&Area<'_>) -> Result<(), FigureError>,
{
    let root = SVGBackend::new(path, size).into_drawing_area();
    root.fill(&WHITE).map_err(draw_err(path))?;
    body(&root)?;
    root.present().map_err(write_err(path))
}

/// Writes `note` in the middle of `area`.
pub(super) fn draw_note(path: &Path, area: &Area<'_>, note: &str) -> Result<(), FigureError> {
    let (w, h) = area.dim_in_pixel();
    let font = ("sans-serif", 18)
        .into_font()
        .color(&BLACK)
        .pos(Pos::new(HPos::Center, VPos::Center));
    area.draw(&Text::new(
        note.to_string(),
        (w as i32 / 2, h as i32 / 2),
        font,
    ))
    .map_err(draw_err(path))
}

/// Draws a figure with nothing to show: the title, the "no data" note and, when there are
/// any, the `names` it would have shown, introduced by `what` (`spaces: a, b`).
pub(super) fn draw_no_data(
    path: &Path,
    root: &Area<'_>,
    title: &str,
    what: &str,
    names: &[String],
) -> Result<(), FigureError> {
    let (w, h) = root.dim_in_pixel();
    let (cx, cy) = (w as i32 / 2, h as i32 / 2);
    let centred = |size: u32| {
        ("sans-serif", size)
            .into_font()
            .color(&BLACK)
            .pos(Pos::new(HPos::Center, VPos::Center))
    };
    root.draw(&Text::new(title.to_string(), (cx, 40), centred(28)))
        .map_err(draw_err(path))?;
    root.draw(&Text::new(NO_DATA, (cx, cy), centred(24)))
        .map_err(draw_err(path))?;
    if !names.is_empty() {
        let line = format!("{what}: {}", names.join(", "));
        root.draw(&Text::new(line, (cx, cy + 40), centred(16)))
            .map_err(draw_err(path))?;
    }
    Ok(())
}

#[cfg(test)]
mod distinct_colour_tests {
    use super::*;

    #[test]
    fn more_categories_than_the_palette_still_get_distinct_colours() {
        assert_eq!(distinct_colour(3, 10), colour(3));
        let colours: Vec<RGBColor> = (0..14).map(|i| distinct_colour(i, 14)).collect();
        for (i, a) in colours.iter().enumerate() {
            for b in &colours[i + 1..] {
                assert_ne!(a, b);
            }
        }
    }
}
