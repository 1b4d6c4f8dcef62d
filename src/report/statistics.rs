//! The statistics of the report, on statrs (the only file that uses it): mean and
//! spread over seeds, and Student's t tests for the claims' comparisons.

use statrs::distribution::{ContinuousCDF, StudentsT};
use statrs::statistics::Statistics;

/// The significance level of the claims' tests.
pub const ALPHA: f64 = 0.05;

/// Mean and spread of a figure over seeds.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Spread {
    /// Seeds.
    pub n: usize,
    pub mean: f64,
    /// Sample standard deviation (0 for one seed).
    pub std: f64,
    /// Smallest.
    pub min: f64,
    /// Largest.
    pub max: f64,
}

impl Spread {
    /// The spread of `values`; `None` without any.
    pub fn of(values: &[f64]) -> Option<Self> {
        if values.is_empty() {
            return None;
        }
        let std = if values.len() > 1 {
            values.std_dev()
        } else {
            0.0
        };
        Some(Self {
            n: values.len(),
            mean: values.mean(),
            std,
            min: values.min(),
            max: values.max(),
        })
    }

    /// `mean +- std` (just the mean for one seed), with `digits` decimals.
    pub fn text(&self, digits: usize) -> String {
        if self.n > 1 {
            format!("{:.digits$} +- {:.digits$}", self.mean, self.std)
        } else {
            format!("{:.digits$}", self.mean)
        }
    }
}

/// One-sided Welch test: the p-value of "the mean of `a` is below the mean of `b`";
/// `None` when either has fewer than two seeds. Two constant samples give 0 or 1.
pub fn welch_below(a: &[f64], b: &[f64]) -> Option<f64> {
    if a.len() < 2 || b.len() < 2 {
        return None;
    }
    let (va, vb) = (a.variance() / a.len() as f64, b.variance() / b.len() as f64);
    let difference = a.mean() - b.mean();
    let se = (va + vb).sqrt();
    if se == 0.0 {
        return Some(if difference < 0.0 { 0.0 } else { 1.0 });
    }
    let df =
        (va + vb).powi(2) / (va.powi(2) / (a.len() - 1) as f64 + vb.powi(2) / (b.len() - 1) as f64);
    student_cdf(difference / se, df)
}

/// One-sided one-sample test: the p-value of "the mean of `a` is below `reference`";
/// `None` with fewer than two seeds.
pub fn below_reference(a: &[f64], reference: f64) -> Option<f64> {
    if a.len() < 2 {
        return None;
    }
    let difference = a.mean() - reference;
    let se = (a.variance() / a.len() as f64).sqrt();
    if se == 0.0 {
        return Some(if difference < 0.0 { 0.0 } else { 1.0 });
    }
    student_cdf(difference / se, (a.len() - 1) as f64)
}

/// Two-sided Welch test: the p-value of "the means of `a` and `b` differ".
pub fn welch_differ(a: &[f64], b: &[f64]) -> Option<f64> {
    let below = welch_below(a, b)?;
    Some((2.0 * below.min(1.0 - below)).min(1.0))
}

fn student_cdf(t: f64, df: f64) -> Option<f64> {
    StudentsT::new(0.0, 1.0, df).ok().map(|d| d.cdf(t))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spread_of_three_seeds() {
        let s = Spread::of(&[1.0, 2.0, 3.0]).unwrap();
        assert_eq!((s.n, s.mean, s.std, s.min, s.max), (3, 2.0, 1.0, 1.0, 3.0));
        assert_eq!(s.text(2), "2.00 +- 1.00");
        assert_eq!(Spread::of(&[0.5]).unwrap().text(3), "0.500");
        assert_eq!(Spread::of(&[]), None);
    }

    #[test]
    fn welch_against_a_textbook_value() {
        // a = 1..5, b = 3..7: t = -2, df = 8, one-sided p = 0.0403 (t tables).
        let a = [1.0, 2.0, 3.0, 4.0, 5.0];
        let b = [3.0, 4.0, 5.0, 6.0, 7.0];
        let p = welch_below(&a, &b).unwrap();
        assert!((p - 0.04025).abs() < 1e-4, "{p}");
        assert!((welch_below(&b, &a).unwrap() - (1.0 - p)).abs() < 1e-12);
        assert!((welch_differ(&a, &b).unwrap() - 2.0 * p).abs() < 1e-12);
        assert_eq!(welch_below(&[1.0], &b), None);
        assert_eq!(welch_below(&[1.0, 1.0], &[2.0, 2.0]), Some(0.0));
    }

    #[test]
    fn one_sample_against_a_reference() {
        // mean 2, sd 1, n 3: t = -1.732 with 2 df, p = 0.1127.
        let p = below_reference(&[1.0, 2.0, 3.0], 3.0).unwrap();
        assert!((p - 0.1127).abs() < 1e-3, "{p}");
        assert_eq!(below_reference(&[1.0], 3.0), None);
    }
}
