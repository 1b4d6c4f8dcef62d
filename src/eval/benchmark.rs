//! The benchmark the learner is evaluated on (SPEC 2.7): fixed points of the outcome spaces,
//! so that errors of different runs, algorithms and episodes compare. The YuMi benchmark is
//! a set of regular grids of cell centres; the planar arm has its own grid; a researcher may
//! bring any other set of points as a CSV file (see [`Benchmark::from_csv`]).

use crate::eval::benchmark_error::BenchmarkError;
use crate::math::Real;
use crate::space::OutcomeSpace;

/// Grid shapes of the YuMi benchmark, per space `omega0` ... `omega4`: 40 x 40 over the
/// table for each single-object space, 10^4 for both objects, 20 x 20 x 10 for the sound.
const YUMI_SHAPES: [&[usize]; 5] = [
    &[40, 40],
    &[40, 40],
    &[40, 40],
    &[10, 10, 10, 10],
    &[20, 20, 10],
];
/// Grid shape of the planar arm's benchmark over its single `hand` space.
const PLANAR_SHAPE: [usize; 2] = [40, 40];

/// One point of a benchmark.
#[derive(Clone, Debug, PartialEq)]
pub struct BenchmarkPoint {
    /// Index of the outcome space the point belongs to.
    pub space: usize,
    /// The point, in the space's own units (table metres, sound f l b).
    pub point: Vec<Real>,
}

impl BenchmarkPoint {
    /// Whether the point belongs to one of `spaces`: its space exists and it has that
    /// space's number of dimensions. Points that do not fit are left out of evaluations.
    pub fn fits(&self, spaces: &[OutcomeSpace]) -> bool {
        spaces
            .get(self.space)
            .is_some_and(|space| space.dims() == self.point.len())
    }
}

/// A set of points to evaluate the learner on, possibly in several spaces.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Benchmark {
    /// The points, grouped by space in the order they were built or read.
    pub points: Vec<BenchmarkPoint>,
}

impl Benchmark {
    /// Regular grids of cell centres: `shapes[i]` gives the number of cells per dimension
    /// of space `i` (empty for no point in that space). Cell `j` of `n` along a dimension
    /// `[lower, upper]` has centre `lower + (j + 0.5) * (upper - lower) / n`, so no point
    /// lies on a border. Points come space by space, the first dimension varying slowest.
    pub fn grids(spaces: &[OutcomeSpace], shapes: &[Vec<usize>]) -> Result<Self, BenchmarkError> {
        if spaces.len() != shapes.len() {
            return Err(BenchmarkError::ShapeCount {
                spaces: spaces.len(),
                shapes: shapes.len(),
            });
        }
        let mut points = Vec::new();
        for (index, (space, shape)) in spaces.iter().zip(shapes).enumerate() {
            if shape.is_empty() {
                continue;
            }
            if shape.len() != space.dims() {
                return Err(BenchmarkError::ShapeDims {
                    space: space.name.clone(),
                    dims: space.dims(),
                    found: shape.len(),
                });
            }
            points.extend(grid_centres(space, shape).map(|point| BenchmarkPoint {
                space: index,
                point,
            }));
        }
        Ok(Self { points })
    }

    /// The 18,800-point benchmark of SPEC 2.7 over the five YuMi spaces `omega0` ...
    /// `omega4` (in that order): 40 x 40, 40 x 40, 40 x 40, 10^4 and 20 x 20 x 10.
    pub fn yumi(spaces: &[OutcomeSpace]) -> Result<Self, BenchmarkError> {
        let shapes: Vec<Vec<usize>> = YUMI_SHAPES.iter().map(|shape| shape.to_vec()).collect();
        Self::grids(spaces, &shapes)
    }

    /// The planar arm's benchmark: 40 x 40 over its single `hand` space.
    pub fn planar(spaces: &[OutcomeSpace]) -> Result<Self, BenchmarkError> {
        Self::grids(spaces, &[PLANAR_SHAPE.to_vec()])
    }

    /// Number of points per space, for spaces `0..n_spaces` (points of other spaces are
    /// not counted).
    pub fn counts_per_space(&self, n_spaces: usize) -> Vec<usize> {
        let mut counts = vec![0; n_spaces];
        for point in &self.points {
            if let Some(count) = counts.get_mut(point.space) {
                *count += 1;
            }
        }
        counts
    }

    /// Number of points.
    pub fn len(&self) -> usize {
        self.points.len()
    }

    /// Whether the benchmark holds no point.
    pub fn is_empty(&self) -> bool {
        self.points.is_empty()
    }
}

/// The cell centres of a grid over `space`, the first dimension varying slowest.
fn grid_centres<'a>(
    space: &'a OutcomeSpace,
    shape: &'a [usize],
) -> impl Iterator<Item = Vec<Real>> + 'a {
    let total: usize = shape.iter().product();
    (0..total).map(move |flat| {
        let mut rest = flat;
        let mut point = vec![0.0; shape.len()];
        for dim in (0..shape.len()).rev() {
            let (cells, cell) = (shape[dim], rest % shape[dim]);
            rest /= shape[dim];
            let (lower, upper) = (space.lower[dim], space.upper[dim]);
            point[dim] = lower + (cell as Real + 0.5) * (upper - lower) / cells as Real;
        }
        point
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::world::table::Table;
    use crate::world::yumi_world::yumi_spaces;

    #[test]
    fn yumi_benchmark_has_18800_points_inside_their_spaces() {
        let spaces = yumi_spaces(&Table::default());
        let benchmark = Benchmark::yumi(&spaces).unwrap();
        assert_eq!(benchmark.len(), 18_800);
        assert_eq!(
            benchmark.counts_per_space(5),
            vec![1_600, 1_600, 1_600, 10_000, 4_000]
        );
        for point in &benchmark.points {
            assert!(point.fits(&spaces));
            assert!(spaces[point.space].contains(&point.point), "{point:?}");
        }
    }

    #[test]
    fn grid_points_are_cell_centres_first_dimension_slowest() {
        let space = OutcomeSpace::new("hand", vec![0.0, -1.0], vec![1.0, 1.0]);
        let benchmark = Benchmark::grids(&[space], &[vec![2, 4]]).unwrap();
        let points: Vec<Vec<Real>> = benchmark.points.iter().map(|p| p.point.clone()).collect();
        assert_eq!(
            points,
            vec![
                vec![0.25, -0.75],
                vec![0.25, -0.25],
                vec![0.25, 0.25],
                vec![0.25, 0.75],
                vec![0.75, -0.75],
                vec![0.75, -0.25],
                vec![0.75, 0.25],
                vec![0.75, 0.75],
            ]
        );
    }

    #[test]
    fn an_empty_shape_gives_no_point_for_that_space() {
        let spaces = yumi_spaces(&Table::default());
        let shapes = vec![vec![], vec![3, 3], vec![], vec![], vec![2, 2, 2]];
        let benchmark = Benchmark::grids(&spaces, &shapes).unwrap();
        assert_eq!(benchmark.counts_per_space(5), vec![0, 9, 0, 0, 8]);
        assert_eq!(benchmark.counts_per_space(2), vec![0, 9]);
    }

    #[test]
    fn shapes_that_do_not_fit_the_spaces_are_refused() {
        let spaces = yumi_spaces(&Table::default());
        let error = Benchmark::grids(&spaces, &[vec![2, 2]]).unwrap_err();
        assert!(matches!(
            error,
            BenchmarkError::ShapeCount {
                spaces: 5,
                shapes: 1
            }
        ));
        let error = Benchmark::planar(&spaces).unwrap_err();
        assert!(matches!(error, BenchmarkError::ShapeCount { .. }));
        let hand = vec![OutcomeSpace::new("hand", vec![0.0; 3], vec![1.0; 3])];
        let error = Benchmark::planar(&hand).unwrap_err();
        assert_eq!(
            error.to_string(),
            "the grid for space hand has 2 counts, but hand has 3 dimensions; \
             give one count per dimension, or none for no point"
        );
    }

    #[test]
    fn planar_benchmark_is_40_by_40_over_the_hand() {
        let hand = vec![OutcomeSpace::new("hand", vec![-1.0, -1.0], vec![1.0, 1.0])];
        let benchmark = Benchmark::planar(&hand).unwrap();
        assert_eq!(benchmark.counts_per_space(1), vec![1_600]);
        assert_eq!(
            benchmark.points[0].point,
            vec![-1.0 + 1.0 / 40.0, -1.0 + 1.0 / 40.0]
        );
    }
}
