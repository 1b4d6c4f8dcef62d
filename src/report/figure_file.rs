//! A figure the report wrote, and what the figure files share: the seeds' values turned
//! into bands and bars, a drawing error turned into the report's.

use crate::figures::{BandPoint, BarValue, FigureError};
use crate::report::report_error::ReportError;
use crate::report::statistics::Spread;

/// A figure written, for the report's text.
#[derive(Clone, Debug, PartialEq)]
pub struct FigureFile {
    /// Its file name, in the report's folder.
    pub file: String,
    /// What it shows.
    pub caption: String,
}

/// A drawing error, as the report's.
pub(crate) fn drawn(result: Result<(), FigureError>) -> Result<(), ReportError> {
    result.map_err(|e| ReportError::Figure(e.to_string()))
}

/// Mean +- standard deviation (the band) of some seeds' values.
pub(crate) fn band_point(x: f64, values: &[f64]) -> Option<BandPoint> {
    let s = Spread::of(values)?;
    Some(BandPoint {
        x,
        mean: s.mean,
        low: s.mean - s.std,
        high: s.mean + s.std,
    })
}

/// Min..max (the whisker) of some seeds' values around their mean.
pub(crate) fn bar(values: &[f64]) -> BarValue {
    Spread::of(values).map_or(BarValue::single(0.0), |s| BarValue {
        mean: s.mean,
        low: s.min,
        high: s.max,
    })
}
