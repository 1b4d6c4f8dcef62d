//! The policy size figure of a run: the share of each policy size that L chose per space.

use std::path::Path;

use plotters::prelude::*;

use super::axes::{GroupAxis, bar_span, group_label};
use super::common::{Mark, colour, draw_no_data, frame, name_of, render};
use super::figure_error::{FigureError, draw_err};

/// Title of [`policy_size_figure`].
pub const POLICY_SIZE_TITLE: &str = "Policy sizes chosen by L per space";

/// Policy sizes chosen by L per space: `(space, size, share)` triples; x = policy size
/// (one group of bars per size), one bar (and legend entry) per space, y = share in
/// [0, 1] (clamped; NaN shares are left out, duplicate triples add up, a space index past
/// `space_names` gets a stand-in name). No triples give the "no data" figure.
pub fn policy_size_figure(
    path: &Path,
    space_names: &[String],
    shares: &[(usize, usize, f64)],
) -> Result<(), FigureError> {
    let shares: Vec<(usize, usize, f64)> = shares
        .iter()
        .copied()
        .filter(|(_, _, v)| !v.is_nan())
        .collect();
    let mut sizes: Vec<usize> = shares.iter().map(|&(_, size, _)| size).collect();
    sizes.sort_unstable();
    sizes.dedup();
    // The named spaces and any other space a triple names, in index order.
    let mut spaces: Vec<usize> = (0..space_names.len())
        .chain(shares.iter().map(|&(s, _, _)| s))
        .collect();
    spaces.sort_unstable();
    spaces.dedup();
    let labels: Vec<String> = sizes.iter().map(usize::to_string).collect();
    let entries: Vec<(String, Mark)> = spaces
        .iter()
        .enumerate()
        .map(|(i, &s)| (name_of(space_names, s, "space"), Mark::Bar(colour(i))))
        .collect();
    let share = |s: usize, size: usize| -> Option<f64> {
        let mut found = None;
        for &(sp, sz, v) in &shares {
            if sp == s && sz == size {
                found = Some(found.unwrap_or(0.0) + v);
            }
        }
        found.map(|v: f64| v.clamp(0.0, 1.0))
    };

    render(path, |root| {
        if sizes.is_empty() {
            return draw_no_data(path, root, POLICY_SIZE_TITLE, "spaces", space_names);
        }
        let plot = frame(path, root, POLICY_SIZE_TITLE, &entries)?;
        let groups = sizes.len();
        let mut chart = ChartBuilder::on(&plot)
            .margin(20)
            .x_label_area_size(50)
            .y_label_area_size(70)
            .build_cartesian_2d(GroupAxis { groups }, 0.0..1.0)
            .map_err(draw_err(path))?;
        chart
            .configure_mesh()
            .disable_x_mesh()
            .x_desc("policy size (primitives)")
            .y_desc("share of the space's episodes")
            .x_label_formatter(&|x| group_label(&labels, *x))
            .y_label_formatter(&|y| format!("{y:.1}"))
            .draw()
            .map_err(draw_err(path))?;
        for (i, &s) in spaces.iter().enumerate() {
            let c = colour(i);
            let bars = sizes.iter().enumerate().filter_map(|(g, &size)| {
                let v = share(s, size)?;
                let (x0, x1) = bar_span(g, i, spaces.len());
                Some(Rectangle::new([(x0, 0.0), (x1, v)], c.filled()))
            });
            chart.draw_series(bars).map_err(draw_err(path))?;
        }
        Ok(())
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::figures::NO_DATA;
    use crate::figures::test_support::{check_svg, missing_folder_error, names};

    #[test]
    fn figures_policy_size_writes_svg() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("policy_sizes.svg");
        let spaces = names("omega", 5);
        let mut shares = Vec::new();
        for s in 0..5 {
            shares.push((s, 1, 0.5));
            shares.push((s, 2 + s % 2, 0.3));
            shares.push((s, 4, 0.2));
        }
        shares.push((0, 7, f64::NAN));
        shares.push((1, 9, 1.5));
        shares.push((usize::MAX, 2, 0.5));
        policy_size_figure(&path, &spaces, &shares).unwrap();
        let text = check_svg(&path, POLICY_SIZE_TITLE, &spaces);
        assert!(text.contains(&format!("space{}", usize::MAX)));
        assert!(!text.contains(NO_DATA));
        assert!(text.contains("\n9\n</text>"), "size 9 label missing");
    }

    #[test]
    fn figures_policy_size_empty() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("policy_sizes.svg");
        let spaces = names("omega", 5);
        policy_size_figure(&path, &spaces, &[]).unwrap();
        let text = check_svg(&path, POLICY_SIZE_TITLE, &spaces);
        assert!(text.contains(NO_DATA));
    }

    #[test]
    fn figures_policy_size_missing_folder() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("absent").join("policy_sizes.svg");
        missing_folder_error(
            policy_size_figure(&path, &names("hand", 1), &[(0, 1, 1.0)]),
            &path,
        );
    }
}
