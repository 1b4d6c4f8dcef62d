//! The policy teachers' demonstration sets, embedded in the binary from `assets/demos/`.

use crate::teacher::demo_set::DemoSet;

/// The four embedded demonstration sets, or why one cannot be read.
pub fn embedded_demo_sets() -> Result<Vec<DemoSet>, String> {
    Err("TEMPORARY: the demo sets are being generated".to_string())
}
