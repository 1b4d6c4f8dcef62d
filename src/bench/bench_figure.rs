//! One figure of a benchmark as `sgim bench` tabulates it: which benchmark, which figure
//! (its `--json` key), its value and its unit.

use crate::math::Real;

/// A line of the table of `sgim bench`.
#[derive(Clone, Debug, PartialEq)]
pub struct BenchFigure {
    /// The benchmark (`world`, `learner`, `save`, `console`).
    pub benchmark: &'static str,
    /// The figure, named as its `--json` key.
    pub name: String,
    /// Its value, as the JSON has it.
    pub value: Real,
    /// Its unit (`1/s`, `ns`, `s`, `B`, `share`, `count`...).
    pub unit: &'static str,
}

impl BenchFigure {
    /// The figure `name` of `benchmark`.
    pub fn new(benchmark: &'static str, name: &str, value: Real, unit: &'static str) -> Self {
        Self {
            benchmark,
            name: name.to_string(),
            value,
            unit,
        }
    }

    /// The value as the table writes it: a whole number as one, else with four significant
    /// digits (at least one decimal), so that a share of 0.00045 keeps its digits.
    pub fn value_text(&self) -> String {
        let value = self.value;
        if !value.is_finite() {
            return value.to_string();
        }
        if value.fract() == 0.0 && value.abs() < 1e15 {
            return format!("{value:.0}");
        }
        let magnitude = value.abs().log10().floor() as i32;
        let decimals = (3 - magnitude).clamp(1, 12) as usize;
        format!("{value:.decimals$}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn values_keep_four_significant_digits_and_whole_numbers_stay_whole() {
        let text = |value| BenchFigure::new("world", "x", value, "count").value_text();
        assert_eq!(text(20_000.0), "20000");
        assert_eq!(text(19_668.31), "19668.3");
        assert_eq!(text(1_011.84), "1011.8");
        assert_eq!(text(3.8765), "3.877");
        assert_eq!(text(0.00045), "0.0004500");
        assert_eq!(text(f64::NAN), "NaN");
    }
}
