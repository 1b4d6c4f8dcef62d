//! The worlds saves were checked against, kept for the next save of the same scenario:
//! building a world (its URDF, collision model, teachers and benchmark) costs tens of
//! milliseconds, far more than checking a small save, so a tool that reads many saves of
//! one scenario (the fuzzing tests, a folder of runs) builds it once.

use crate::session::save::save_world::SaveWorld;
use crate::session::scenario::Scenario;
use crate::session::session::Session;
use crate::session::session_error::SessionError;

/// Scenarios kept at most; the oldest is dropped first.
const KEPT: usize = 4;

/// A few scenarios' worlds.
#[derive(Default)]
pub struct SaveWorlds {
    known: Vec<(Scenario, SaveWorld)>,
}

impl SaveWorlds {
    /// The world of `scenario`, built unless kept.
    pub fn of(&mut self, scenario: &Scenario) -> Result<SaveWorld, SessionError> {
        if let Some((_, world)) = self.known.iter().find(|(s, _)| s == scenario) {
            return Ok(world.clone());
        }
        let world = SaveWorld::of(&Session::new(scenario.clone())?);
        if self.known.len() == KEPT {
            self.known.remove(0);
        }
        self.known.push((scenario.clone(), world.clone()));
        Ok(world)
    }
}
