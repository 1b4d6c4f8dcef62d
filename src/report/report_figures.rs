use crate::report::report_error::ReportError;
use crate::report::run_collection::RunCollection;
use std::path::Path;
#[derive(Clone, Debug, PartialEq)]
pub struct FigureFile {
    pub file: String,
    pub caption: String,
}
pub fn draw_figures(_: &RunCollection, _: &Path) -> Result<Vec<FigureFile>, ReportError> {
    Ok(Vec::new())
}
