//! The answer and injection form: points clicked on the table map (or placed with the
//! keyboard crosshair), each tagged with its space; a pointing is touch points in order.
//! Omega3 steps take two points (where each disk should go).

use crate::math::Real;
use crate::session::ScriptAnswer;
use crate::space::OutcomeSpace;
use crate::world::table::TablePoint;

/// What the form sends.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FormPurpose {
    /// The answer to a request: the inbox's request of this number, or (the waiting
    /// protocol) the open one.
    Answer(Option<usize>),
    /// An injection, run as the next episode.
    Inject,
}

/// What the form builds.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FormKind {
    /// A procedure of tagged steps.
    Procedure,
    /// A pointing: table points touched in order.
    Pointing,
}

/// The form's state.
#[derive(Clone, Debug, PartialEq)]
pub struct Form {
    /// What it sends.
    pub purpose: FormPurpose,
    /// What it builds.
    pub kind: FormKind,
    /// The space of the next point (0 to 3: the table-point spaces).
    pub tag: usize,
    /// The steps: (space, point in the space's units).
    pub steps: Vec<(usize, Vec<Real>)>,
    /// The first disk's point of an Omega3 step waiting for the second.
    pub half: Option<TablePoint>,
    /// The keyboard crosshair, table coordinates.
    pub crosshair: TablePoint,
    /// The last check's message, shown beside the entry.
    pub error: Option<String>,
    /// The preview of the current steps; Enter again sends them.
    pub preview: Option<String>,
}

/// The crosshair's step, metres.
pub const CROSSHAIR_STEP: Real = 0.01;

impl Form {
    /// An empty form.
    pub fn new(purpose: FormPurpose, kind: FormKind) -> Self {
        Self {
            purpose,
            kind,
            tag: 0,
            steps: Vec::new(),
            half: None,
            crosshair: [0.0, 0.0],
            error: None,
            preview: None,
        }
    }

    /// A form holding `answer` (the teacher's suggestion).
    pub fn filled(purpose: FormPurpose, answer: &ScriptAnswer, spaces: &[OutcomeSpace]) -> Self {
        match answer {
            ScriptAnswer::Pointing(points) => {
                let mut form = Self::new(purpose, FormKind::Pointing);
                form.steps = points.iter().map(|p| (0, p.to_vec())).collect();
                form
            }
            ScriptAnswer::Procedure(steps) => {
                let mut form = Self::new(purpose, FormKind::Procedure);
                form.steps = steps
                    .iter()
                    .filter_map(|(name, point)| {
                        Some((spaces.iter().position(|s| s.name == *name)?, point.clone()))
                    })
                    .collect();
                form
            }
            ScriptAnswer::Decline => Self::new(purpose, FormKind::Procedure),
        }
    }

    /// Adds a table point with the current tag (an Omega3 step on its second point).
    pub fn add_point(&mut self, point: TablePoint) {
        self.preview = None;
        self.error = None;
        if self.kind == FormKind::Pointing {
            self.steps.push((0, point.to_vec()));
            return;
        }
        if self.tag == 3 {
            match self.half.take() {
                None => self.half = Some(point),
                Some(first) => self
                    .steps
                    .push((3, vec![first[0], first[1], point[0], point[1]])),
            }
            return;
        }
        self.steps.push((self.tag, point.to_vec()));
    }

    /// Removes the last point (the half of an Omega3 step first).
    pub fn remove_last(&mut self) {
        self.preview = None;
        self.error = None;
        if self.half.take().is_none() {
            self.steps.pop();
        }
    }

    /// Sets the tag of the next point.
    pub fn set_tag(&mut self, tag: usize) {
        if tag <= 3 {
            self.tag = tag;
            self.half = None;
        }
    }

    /// Switches between a procedure and a pointing (the points are kept as touch points).
    pub fn toggle_kind(&mut self) {
        self.preview = None;
        self.half = None;
        self.kind = match self.kind {
            FormKind::Procedure => FormKind::Pointing,
            FormKind::Pointing => FormKind::Procedure,
        };
        if self.kind == FormKind::Pointing {
            self.steps = self
                .steps
                .iter()
                .flat_map(|(_, p)| {
                    p.chunks(2)
                        .filter(|c| c.len() == 2)
                        .map(|c| (0, c.to_vec()))
                        .collect::<Vec<_>>()
                })
                .collect();
        }
    }

    /// Moves the crosshair by whole steps.
    pub fn move_crosshair(&mut self, dx: i32, dy: i32) {
        self.crosshair[0] += Real::from(dx) * CROSSHAIR_STEP;
        self.crosshair[1] += Real::from(dy) * CROSSHAIR_STEP;
    }

    /// The answer the form holds, in the script vocabulary.
    pub fn answer(&self, spaces: &[OutcomeSpace]) -> ScriptAnswer {
        match self.kind {
            FormKind::Pointing => ScriptAnswer::Pointing(
                self.steps
                    .iter()
                    .filter_map(|(_, p)| match p.as_slice() {
                        [x, y] => Some([*x, *y]),
                        _ => None,
                    })
                    .collect(),
            ),
            FormKind::Procedure => ScriptAnswer::Procedure(
                self.steps
                    .iter()
                    .map(|(space, point)| {
                        let name = spaces
                            .get(*space)
                            .map_or_else(|| space.to_string(), |s| s.name.clone());
                        (name, point.clone())
                    })
                    .collect(),
            ),
        }
    }
}
