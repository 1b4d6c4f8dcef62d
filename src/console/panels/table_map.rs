//! The table map, seen from above (braille canvas): the table, both disks where the last
//! episode left them, its touches, the tip's path, the arm's links, the goal, the form's
//! points and crosshair, and the pointer's table coordinates. The map's inner area is kept
//! by the view so that a mouse cell can be turned into table metres.

use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::style::{Color, Style};
use ratatui::symbols::Marker;
use ratatui::text::Line as TextLine;
use ratatui::widgets::Paragraph;
use ratatui::widgets::canvas::{Canvas, Circle, Context, Line, Rectangle};

use crate::console::form::Form;
use crate::console::mode::Mode;
use crate::console::model::Model;
use crate::console::panels::label_placer::LabelPlacer;
use crate::console::panels::palette::{ARM, DISK_ONE, DISK_TWO, GOAL, TIP_PATH, TOUCH};
use crate::console::snapshot::MapGeometry;
use crate::math::Real;
use crate::session::RequestView;
use crate::session::episode_view::EpisodeView;
use crate::world::table::TablePoint;

/// Draws the map into `area`; returns its inner area (where the table is drawn), for the
/// model to turn mouse cells into table metres.
pub fn draw(frame: &mut Frame, area: Rect, model: &Model, focused: bool) -> Option<Rect> {
    let block = map_block(area, model, focused);
    let Some(map) = model.snapshot.map.clone() else {
        frame.render_widget(Paragraph::new("this world has no table").block(block), area);
        return None;
    };
    let inner = block.inner(area);
    let drawn = (inner.width > 0 && inner.height > 0).then_some(inner);
    let (lower, upper) = map.bounds();
    let marker = if model.ascii {
        Marker::Dot
    } else {
        Marker::Braille
    };
    let canvas = Canvas::default()
        .block(block)
        .marker(marker)
        .x_bounds([lower[0], upper[0]])
        .y_bounds([lower[1], upper[1]])
        .paint(move |ctx| {
            let mut labels = LabelPlacer::new(lower, upper, inner.width, inner.height);
            let labels = &mut labels;
            paint_table(ctx, &map, labels);
            let starts = map.table.object_starts;
            let disks = match (&model.replay, &model.snapshot.episode) {
                (Some(replay), _) => {
                    let steps = replay.steps();
                    if replay.complete() {
                        paint_episode(ctx, &replay.view, labels);
                    } else {
                        let shown = replay.view.tip_path.get(..steps).unwrap_or_default();
                        polyline(ctx, shown, TIP_PATH);
                    }
                    replay.view.disks_at(steps, starts)
                }
                (None, Some(episode)) => {
                    paint_episode(ctx, episode, labels);
                    episode.disks
                }
                (None, None) => starts,
            };
            ctx.layer();
            // Every episode starts from the reset table: the starts in grey, the disks
            // where the last episode (or the replay) has them in their colours.
            for start in &starts {
                ctx.draw(&Circle {
                    x: start[0],
                    y: start[1],
                    radius: map.table.object_radius,
                    color: Color::DarkGray,
                });
            }
            for (disk, color) in disks.iter().zip([DISK_ONE, DISK_TWO]) {
                ctx.draw(&Circle {
                    x: disk[0],
                    y: disk[1],
                    radius: map.table.object_radius,
                    color,
                });
            }
            if let Some(request) = model.chosen_request() {
                paint_request(ctx, request, labels);
            }
            if let Mode::Form(form) = &model.mode {
                paint_form(ctx, form, labels);
            }
        });
    frame.render_widget(canvas, area);
    drawn
}

/// The map's frame: its title (the replay's, when one runs), the pointer's and the
/// crosshair's coordinates, and what the disks' colours mean where it fits.
fn map_block(area: Rect, model: &Model, focused: bool) -> ratatui::widgets::Block<'static> {
    let mut pointer = model
        .pointer
        .map(|[x, y]| format!(" pointer ({x:+.3}, {y:+.3}) m "))
        .unwrap_or_default();
    if let Mode::Form(form) = &model.mode {
        let [x, y] = form.crosshair;
        pointer.push_str(&format!(" crosshair + ({x:+.3}, {y:+.3}) m "));
    }
    let title = match &model.replay {
        // Short enough for the 80-column layout's map.
        Some(replay) => format!("Replay: episode {} (any key skips)", replay.view.number),
        None => "Table".to_string(),
    };
    let mut block =
        super::titled(&title, focused).title_bottom(TextLine::from(pointer).right_aligned());
    // Where it fits beside the coordinates: what the grey and coloured disks are.
    if area.width >= 90 {
        let end = if model.replay.is_some() {
            "the replay's disks"
        } else {
            "where the last episode left them"
        };
        block = block.title_bottom(TextLine::from(format!(
            " disks: grey at the start, coloured {end} "
        )));
    }
    block
}

/// The table's outline and the robot's base.
fn paint_table(ctx: &mut Context<'_>, map: &MapGeometry, labels: &mut LabelPlacer) {
    let [hx, hy] = map.table.half_extents();
    ctx.draw(&Rectangle {
        x: -hx,
        y: -hy,
        width: 2.0 * hx,
        height: 2.0 * hy,
        color: Color::DarkGray,
    });
    label(ctx, labels, map.base, "◼ base", ARM);
}

/// The last episode: the tip's path, the arm seen from above, its touches.
fn paint_episode(ctx: &mut Context<'_>, episode: &EpisodeView, labels: &mut LabelPlacer) {
    polyline(ctx, &episode.tip_path, TIP_PATH);
    ctx.layer();
    polyline(ctx, &episode.arm, ARM);
    for touch in &episode.touches {
        label(ctx, labels, *touch, "x", TOUCH);
    }
}

/// The open request's goal on the table (and where the teacher would put the disks for a
/// sound).
fn paint_request(ctx: &mut Context<'_>, request: &RequestView, labels: &mut LabelPlacer) {
    if let Some(placement) = &request.sound_placement {
        for (i, point) in placement.iter().enumerate() {
            label(ctx, labels, *point, &format!("♪{}", i + 1), GOAL);
        }
    }
    let goal = &request.request.goal;
    for (i, pair) in goal.point.chunks(2).enumerate() {
        if let ([x, y], true) = (pair, goal.space < 4) {
            let label = if goal.point.len() > 2 {
                format!("◎{}", i + 1)
            } else {
                "◎ goal".to_string()
            };
            self::label(ctx, labels, [*x, *y], &label, GOAL);
        }
    }
}

/// The form's points, numbered, the first disk of an unfinished pair and the crosshair.
fn paint_form(ctx: &mut Context<'_>, form: &Form, labels: &mut LabelPlacer) {
    for (i, (_, point)) in form.steps.iter().enumerate() {
        for pair in point.chunks(2) {
            if let [x, y] = pair {
                label(ctx, labels, [*x, *y], &format!("{}", i + 1), GOAL);
            }
        }
    }
    if let Some(half) = form.half {
        label(ctx, labels, half, "½", GOAL);
    }
    let [cx, cy] = form.crosshair;
    ctx.print(
        cx,
        cy,
        TextLine::styled("+", Style::default().fg(Color::White)),
    );
}

/// A label at `at`, moved off the cells other labels took.
fn label(
    ctx: &mut Context<'_>,
    labels: &mut LabelPlacer,
    at: TablePoint,
    text: &str,
    color: Color,
) {
    let (x, y) = labels.place(at[0], at[1], text.chars().count());
    ctx.print(
        x,
        y,
        TextLine::styled(text.to_string(), Style::default().fg(color)),
    );
}

/// Lines through `points` in order.
fn polyline(ctx: &mut Context<'_>, points: &[[Real; 2]], color: Color) {
    for pair in points.windows(2) {
        ctx.draw(&Line {
            x1: pair[0][0],
            y1: pair[0][1],
            x2: pair[1][0],
            y2: pair[1][1],
            color,
        });
    }
}
