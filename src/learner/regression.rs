//! Locally weighted linear regression, from outcomes to procedures (SPEC 2.3, local
//! procedure exploration), on nalgebra.

use nalgebra::{DMatrix, DVector};

use crate::math::Real;

/// Width of the gaussian weights, in normalised distance.
pub const SIGMA: Real = 0.1;
/// Ridge term keeping the normal equations solvable when neighbours are degenerate.
const RIDGE: Real = 1e-6;

/// Fits `targets` (one row per sample) on `inputs` (one row per sample) with weights
/// `exp(-d^2 / (2 sigma^2))` of each sample's distance `distances[i]` to `query`, with an
/// intercept, and evaluates the fit at `query`. `None` if there is no sample.
pub fn locally_weighted(
    inputs: &[Vec<Real>],
    targets: &[Vec<Real>],
    distances: &[Real],
    query: &[Real],
) -> Option<Vec<Real>> {
    let samples = inputs.len();
    let (dims, outputs) = (query.len(), targets.first()?.len());
    let design = DMatrix::from_fn(samples, dims + 1, |i, j| {
        if j == 0 { 1.0 } else { inputs[i][j - 1] }
    });
    let weights = DVector::from_iterator(
        samples,
        distances
            .iter()
            .map(|d| (-d * d / (2.0 * SIGMA * SIGMA)).exp()),
    );
    let response = DMatrix::from_fn(samples, outputs, |i, j| targets[i][j]);
    let weighted = DMatrix::from_fn(samples, dims + 1, |i, j| design[(i, j)] * weights[i]);
    let normal = weighted.transpose() * &design + DMatrix::identity(dims + 1, dims + 1) * RIDGE;
    let right = weighted.transpose() * response;
    let coefficients = normal.lu().solve(&right)?;
    let point = DVector::from_iterator(dims + 1, std::iter::once(1.0).chain(query.iter().copied()));
    Some((coefficients.transpose() * point).iter().copied().collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_exact_linear_relation_is_recovered() {
        // target = (2x + 1, -y)
        let inputs: Vec<Vec<Real>> = (0..12)
            .map(|i| vec![(i % 4) as Real / 4.0, (i / 4) as Real / 3.0])
            .collect();
        let targets: Vec<Vec<Real>> = inputs
            .iter()
            .map(|p| vec![2.0 * p[0] + 1.0, -p[1]])
            .collect();
        let distances = vec![0.05; 12];
        let fit = locally_weighted(&inputs, &targets, &distances, &[0.3, 0.4]).unwrap();
        assert!(
            (fit[0] - 1.6).abs() < 1e-4 && (fit[1] + 0.4).abs() < 1e-4,
            "{fit:?}"
        );
    }

    #[test]
    fn no_sample_gives_nothing() {
        assert_eq!(locally_weighted(&[], &[], &[], &[0.5]), None);
    }
}
