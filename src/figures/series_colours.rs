//! The colours and legend of band series: one entry per distinct label, so that a series
//! keeps its colour across the panels of a figure.

use plotters::prelude::*;

use super::band::{Band, BandStyle, YAxis, place_points};
use super::band_chart::{DrawnBand, band_mark};
use super::common::{Mark, colour};

/// One legend entry per distinct series label, in first-seen order: a reference is black,
/// the others take the palette colours in turn.
pub(super) struct SeriesColours {
    /// Label, colour and whether the first series of that label is a reference.
    entries: Vec<(String, RGBColor, bool)>,
}

impl SeriesColours {
    /// The entries of every series in `series`.
    pub(super) fn of<'a>(series: impl IntoIterator<Item = &'a Band>) -> Self {
        let mut entries: Vec<(String, RGBColor, bool)> = Vec::new();
        let mut normal = 0;
        for band in series {
            if entries.iter().any(|(label, _, _)| *label == band.label) {
                continue;
            }
            let reference = band.style == BandStyle::Reference;
            let c = if reference {
                BLACK
            } else {
                normal += 1;
                colour(normal - 1)
            };
            entries.push((band.label.clone(), c, reference));
        }
        Self { entries }
    }

    /// The labels, in legend order.
    pub(super) fn labels(&self) -> Vec<String> {
        self.entries.iter().map(|(l, _, _)| l.clone()).collect()
    }

    /// The legend entries.
    pub(super) fn legend(&self) -> Vec<(String, Mark)> {
        self.entries
            .iter()
            .map(|(label, c, reference)| (label.clone(), band_mark(*c, *reference)))
            .collect()
    }

    /// `series` ready to draw on `axis`, each in its label's colour.
    pub(super) fn drawn(&self, series: &[Band], axis: YAxis) -> Vec<DrawnBand> {
        series
            .iter()
            .map(|band| DrawnBand {
                colour: self
                    .entries
                    .iter()
                    .find(|(label, _, _)| *label == band.label)
                    .map_or(BLACK, |(_, c, _)| *c),
                reference: band.style == BandStyle::Reference,
                points: place_points(&band.points, axis),
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn figures_series_keep_their_colour_across_panels() {
        let a = vec![
            Band::new("SGIM-PB", vec![]),
            Band::reference("teachers", vec![]),
        ];
        let b = vec![Band::new("SGIM-ACTS", vec![]), Band::new("SGIM-PB", vec![])];
        let colours = SeriesColours::of(a.iter().chain(&b));
        assert_eq!(colours.labels(), ["SGIM-PB", "teachers", "SGIM-ACTS"]);
        let first = colours.drawn(&a, YAxis::Share);
        let second = colours.drawn(&b, YAxis::Share);
        assert_eq!(first[0].colour, second[1].colour);
        assert_eq!(first[0].colour, colour(0));
        assert_eq!(first[1].colour, BLACK);
        assert_eq!(second[0].colour, colour(1));
    }
}
