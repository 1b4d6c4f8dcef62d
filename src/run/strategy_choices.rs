//! Which strategy each goal space's episodes used, split by how the draw was made
//! (uniform, or interest-driven: a region drawn by interest), for `strategy_choices.csv`,
//! `summary.json`'s `interest_shares` and the strategies figure.

use std::collections::BTreeMap;
use std::path::Path;

use crate::learner::{Learner, Strategy};
use crate::math::Real;
use crate::run::run_outputs::{OutputError, csv_file, io_error};

/// Episodes with a goal, counted per goal space and strategy.
#[derive(Clone, Debug, PartialEq)]
pub struct StrategyChoices {
    /// Space names, in space order.
    pub spaces: Vec<String>,
    /// Strategy names: the learner's strategies, then any other that had a goal.
    pub strategies: Vec<String>,
    /// Per space, per strategy: (uniform draws, interest-driven draws).
    pub counts: Vec<Vec<(usize, usize)>>,
}

impl StrategyChoices {
    /// Counts a learner's episodes that had a goal.
    pub fn of(learner: &Learner) -> Self {
        let memory = learner.memory();
        let mut strategies: Vec<Strategy> = learner.strategies().to_vec();
        let mut counts = vec![vec![(0, 0); strategies.len()]; memory.spaces().len()];
        for episode in memory.episodes() {
            let Some(goal) = &episode.goal else {
                continue;
            };
            let column = match strategies.iter().position(|s| *s == episode.strategy) {
                Some(column) => column,
                None => {
                    strategies.push(episode.strategy);
                    counts.iter_mut().for_each(|row| row.push((0, 0)));
                    strategies.len() - 1
                }
            };
            let cell = &mut counts[goal.goal.space][column];
            if goal.choice.is_interest_driven() {
                cell.1 += 1;
            } else {
                cell.0 += 1;
            }
        }
        Self {
            spaces: memory.spaces().iter().map(|s| s.name.clone()).collect(),
            strategies: strategies
                .iter()
                .map(|s| learner.strategy_name(*s))
                .collect(),
            counts,
        }
    }

    /// Per space, per strategy: all draws (the strategies figure).
    pub fn totals(&self) -> Vec<Vec<usize>> {
        self.counts
            .iter()
            .map(|row| row.iter().map(|(u, i)| u + i).collect())
            .collect()
    }

    /// Per space, per strategy: the share of the space's interest-driven draws that went
    /// to the strategy. A space with no interest-driven draw has no shares.
    pub fn interest_shares(&self) -> BTreeMap<String, BTreeMap<String, Real>> {
        self.spaces
            .iter()
            .zip(&self.counts)
            .map(|(space, row)| {
                let total: usize = row.iter().map(|(_, i)| i).sum();
                let shares = if total == 0 {
                    BTreeMap::new()
                } else {
                    self.strategies
                        .iter()
                        .zip(row)
                        .map(|(strategy, (_, i))| (strategy.clone(), *i as Real / total as Real))
                        .collect()
                };
                (space.clone(), shares)
            })
            .collect()
    }

    /// Writes `strategy_choices.csv`: `space,strategy,uniform,interest`, one row per
    /// space and strategy, zeros included.
    pub fn write_csv(&self, folder: &Path) -> Result<(), OutputError> {
        let path = folder.join("strategy_choices.csv");
        let header = ["space", "strategy", "uniform", "interest"].map(String::from);
        let mut writer = csv_file(&path, &header, false)?;
        for (space, row) in self.spaces.iter().zip(&self.counts) {
            for (strategy, (uniform, interest)) in self.strategies.iter().zip(row) {
                writer
                    .write_record([
                        space.clone(),
                        strategy.clone(),
                        uniform.to_string(),
                        interest.to_string(),
                    ])
                    .map_err(|source| OutputError::Csv {
                        path: path.display().to_string(),
                        source,
                    })?;
            }
        }
        writer.flush().map_err(|source| io_error(&path, source))
    }
}
