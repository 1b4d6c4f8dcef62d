//! `sgim check --mimicry`: how often repeating each policy teacher's demonstrations under
//! mimicry's noise still reaches the teacher's spaces (SPEC 2.4), at the scenario's noise
//! and at each of [`CHECKED_NOISES`], so that anyone can reproduce the table the choice of
//! the default noise rests on.

use std::collections::BTreeMap;
use std::fmt;

use serde::Serialize;

use crate::math::Real;
use crate::session::{Scenario, SessionError, demo_sets};
use crate::teacher::mimicry_measure::{
    CHECKED_NOISES, MIMICRY_FLOOR, MIMICRY_REPETITIONS, measure_mimicry,
};

/// The generator seed of the noise draws: fixed, so that the figures are reproducible.
const MIMICRY_CHECK_SEED: u64 = 0;

/// One teacher's figures.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct TeacherShares {
    /// Its share at the scenario's noise.
    pub share: Real,
    /// The lowest share of one of its demonstrations at the scenario's noise.
    pub weakest: Real,
    /// Whether `share` reaches the floor.
    pub enough: bool,
    /// Its demonstrations.
    pub demos: usize,
    /// Its share at each checked noise, keyed by the noise as written (`"0.005"`).
    pub by_noise: BTreeMap<String, Real>,
}

/// What `sgim check --mimicry` found.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct MimicryCheck {
    pub scenario: String,
    pub source: String,
    /// The scenario's `learner.mimicry_noise`.
    pub noise: Real,
    /// Noisy repetitions of every demonstration at each noise (1 at noise 0).
    pub repetitions: usize,
    /// The share every teacher must reach.
    pub floor: Real,
    /// By teacher name.
    pub teachers: BTreeMap<String, TeacherShares>,
    /// Wall seconds the measurement took.
    pub seconds: Real,
}

impl MimicryCheck {
    /// Whether every teacher reaches the floor at the scenario's noise.
    pub fn enough(&self) -> bool {
        self.teachers.values().all(|t| t.enough)
    }
}

/// Measures the scenario's demonstration sets (its `world.demos`, else the embedded ones)
/// on its world, with the work shared among `threads` threads.
pub fn check_mimicry(scenario: &Scenario, threads: usize) -> Result<MimicryCheck, SessionError> {
    let started = std::time::Instant::now();
    let world = scenario
        .build_yumi_world()
        .map_err(SessionError::Scenario)?;
    let sets = demo_sets(scenario, &world)?;
    let noise = scenario.learner.mimicry_noise;
    let at = |sigma: Real| {
        measure_mimicry(
            &world,
            &sets,
            sigma,
            MIMICRY_REPETITIONS,
            (MIMICRY_CHECK_SEED, threads),
        )
    };
    let own = at(noise);
    let mut teachers: BTreeMap<String, TeacherShares> = own
        .iter()
        .map(|t| {
            let shares = TeacherShares {
                share: t.share,
                weakest: t.weakest,
                enough: t.enough(),
                demos: t.demos,
                by_noise: BTreeMap::new(),
            };
            (t.teacher.clone(), shares)
        })
        .collect();
    for sigma in CHECKED_NOISES {
        let measured = if sigma == noise {
            own.clone()
        } else {
            at(sigma)
        };
        for t in measured {
            if let Some(entry) = teachers.get_mut(&t.teacher) {
                entry.by_noise.insert(sigma.to_string(), t.share);
            }
        }
    }
    Ok(MimicryCheck {
        scenario: scenario.name.clone(),
        source: scenario.source.clone(),
        noise,
        repetitions: MIMICRY_REPETITIONS,
        floor: MIMICRY_FLOOR,
        teachers,
        seconds: started.elapsed().as_secs_f64(),
    })
}

impl fmt::Display for MimicryCheck {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(
            f,
            "scenario {} ({}): mimicry's noise {} (normalised sigma); share of {} noisy repetitions of every demonstration that reach all the teacher's spaces (at least {:.0}% wanted)",
            self.scenario,
            self.source,
            self.noise,
            self.repetitions,
            self.floor * 100.0
        )?;
        let noises: Vec<String> = CHECKED_NOISES.iter().map(|n| n.to_string()).collect();
        write!(
            f,
            "{:<16} {:>5} {:>9} {:>8}",
            "teacher", "demos", "share", "weakest"
        )?;
        for noise in &noises {
            write!(f, " {:>7}", format!("@{noise}"))?;
        }
        writeln!(f)?;
        for (name, t) in &self.teachers {
            write!(
                f,
                "{name:<16} {:>5} {:>8.1}% {:>7.1}%",
                t.demos,
                t.share * 100.0,
                t.weakest * 100.0
            )?;
            for noise in &noises {
                let share = t.by_noise.get(noise).copied().unwrap_or(Real::NAN);
                write!(f, " {:>6.1}%", share * 100.0)?;
            }
            writeln!(f, "{}", if t.enough { "" } else { "  below the floor" })?;
        }
        write!(
            f,
            "at noise 0 a repetition is the demonstration itself, executed once; {:.1} s",
            self.seconds
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::teacher::DemoSet;
    use crate::teacher::embedded_demo_sets;
    use crate::teacher::mimicry_measure::TeacherMimicry;

    fn small_sets() -> Vec<DemoSet> {
        embedded_demo_sets()
            .unwrap()
            .into_iter()
            .map(|mut set| {
                set.demos.truncate(2);
                set
            })
            .collect()
    }

    #[test]
    fn without_noise_every_demonstration_reaches_its_spaces_in_one_execution() {
        let world = Scenario::default().build_yumi_world().unwrap();
        let measured = measure_mimicry(&world, &small_sets(), 0.0, 400, (0, 2));
        assert_eq!(measured.len(), 4);
        for teacher in &measured {
            assert_eq!(
                (teacher.share, teacher.repetitions),
                (1.0, 1),
                "{teacher:?}"
            );
        }
    }

    #[test]
    fn the_figure_does_not_depend_on_the_threads_and_falls_with_the_noise() {
        let world = Scenario::default().build_yumi_world().unwrap();
        let sets = small_sets();
        let one = measure_mimicry(&world, &sets, 0.02, 20, (7, 1));
        let two = measure_mimicry(&world, &sets, 0.02, 20, (7, 2));
        assert_eq!(one, two);
        let loud = measure_mimicry(&world, &sets, 0.2, 20, (7, 2));
        let total = |m: &[TeacherMimicry]| m.iter().map(|t| t.share).sum::<Real>();
        assert!(total(&loud) < total(&one), "{loud:?} against {one:?}");
    }
}
