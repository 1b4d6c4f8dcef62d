//! An open operator request with why the learner asks: how it chose, the interest region
//! the goal lies in (its bounds, interest and rank among the regions the draws follow), how
//! far the goal is from anything reached, and what the procedural teacher would answer.

use crate::learner::interest::ChoiceMode;
use crate::learner::{FiledRequest, Learner, OperatorRequest, Strategy};
use crate::math::Real;
use crate::session::operator_action::ScriptAnswer;
use crate::session::suggestion_preview::{SuggestionPreview, suggestion_previews, touch_points};
use crate::space::OutcomeSpace;
use crate::teacher::ProceduralTeacher;
use crate::teacher::decomposed_suggestion::decomposed_suggestion;
use crate::world::table::TablePoint;
use crate::world::touch_script::TouchScript;
use crate::world::{AnyWorld, World};

/// An interest region, in the space's own units.
#[derive(Clone, Debug, PartialEq)]
pub struct RegionView {
    /// Lower corner.
    pub lower: Vec<Real>,
    /// Upper corner.
    pub upper: Vec<Real>,
    /// Its interest (progress over the strategy's cost).
    pub interest: Real,
    /// Its rank among the regions of positive interest over all (space, strategy) pairs,
    /// 1 the most interesting; `None` outside the top 10 the draws follow.
    pub rank: Option<usize>,
}

/// An open request, explained.
#[derive(Clone, Debug, PartialEq)]
pub struct RequestView {
    pub request: OperatorRequest,
    /// Episodes in the memory when it opened.
    pub episode: usize,
    /// The goal space's name.
    pub space_name: String,
    /// The strategy's display name.
    pub strategy_name: String,
    /// How the learner chose (space, strategy, goal).
    pub mode: ChoiceMode,
    /// The region of the (space, strategy) tree holding the goal, if the learner keeps one.
    pub region: Option<RegionView>,
    /// The normalised distance from the goal to the nearest outcome reached in its space
    /// (`None` while the space holds none).
    pub nearest_distance: Option<Real>,
    /// What the procedural teacher of the goal's space would answer (the touch points of
    /// its procedure, as a pointing, for a pointing request); `None` where none applies.
    pub suggestion: Option<ScriptAnswer>,
    /// For a sound goal, where ProceduralTeacher4's rule would put the two disks (table
    /// coordinates), so the map can show it.
    pub sound_placement: Option<[TablePoint; 2]>,
    /// Whether the teacher's answer can be built now, in either kind.
    pub answerable: bool,
    /// The teacher's answer as a procedure and as a pointing, previewed; made only by
    /// [`RequestView::previewed`].
    pub previews: Option<(SuggestionPreview, SuggestionPreview)>,
    /// The request as the inbox holds it (number, age, rank); `None` in the waiting
    /// protocol.
    pub filed: Option<FiledRequest>,
}

impl RequestView {
    /// Explains `request`, opened when the learner's memory held `episode` episodes.
    pub fn of(request: &OperatorRequest, learner: &Learner, world: &AnyWorld) -> Self {
        let answerable = answerable(request, learner, world);
        Self::explained(request, learner, world, answerable, None)
    }

    /// The same, with the teacher's answer previewed in both kinds (each executed once in
    /// the world: made when the request opens, not at every look); whether it can be
    /// answered is read from the previews instead of being worked out again.
    pub fn previewed(request: &OperatorRequest, learner: &Learner, world: &AnyWorld) -> Self {
        let previews = suggestion_previews(request, learner, world);
        let answerable = previews
            .as_ref()
            .is_some_and(|(procedure, pointing)| procedure.buildable() || pointing.buildable());
        Self::explained(request, learner, world, answerable, previews)
    }

    fn explained(
        request: &OperatorRequest,
        learner: &Learner,
        world: &AnyWorld,
        answerable: bool,
        previews: Option<(SuggestionPreview, SuggestionPreview)>,
    ) -> Self {
        let spaces = world.spaces();
        let space = request.goal.space;
        let memory = learner.memory();
        Self {
            request: request.clone(),
            episode: memory.len(),
            space_name: spaces
                .get(space)
                .map_or_else(|| space.to_string(), |s| s.name.clone()),
            strategy_name: learner.strategy_name(request.strategy),
            mode: request.choice,
            region: region(
                learner,
                spaces,
                space,
                request.strategy,
                &request.goal.point,
            ),
            nearest_distance: memory.nearest_distance(space, &request.goal.point),
            suggestion: suggestion(request, learner, world),
            sound_placement: sound_placement(request, world),
            answerable,
            previews,
            filed: None,
        }
    }

    /// The view of an inbox request.
    pub fn in_inbox(mut self, filed: &FiledRequest) -> Self {
        self.filed = Some(filed.clone());
        self
    }

    /// The inbox number, if the request is in the inbox.
    pub fn id(&self) -> Option<usize> {
        self.filed.as_ref().map(|f| f.id)
    }
}

/// Whether the teacher's answer can be built now in either kind (any request takes
/// either, SPEC 3): a procedure decomposed down to spaces reached and adapted to the known
/// outcomes (tried first: it executes nothing), or a pointing whose touch points the arm
/// reaches.
fn answerable(request: &OperatorRequest, learner: &Learner, world: &AnyWorld) -> bool {
    let Some(yumi) = world.yumi() else {
        return false;
    };
    let teachers = ProceduralTeacher::all(yumi.table());
    let goal = &request.goal;
    let memory = learner.memory();
    decomposed_suggestion(&teachers, goal, |space| memory.reached(space))
        .and_then(|procedure| memory.adapt(&procedure))
        .is_some()
        || TouchScript::through(yumi, &touch_points(&teachers, goal)).is_some()
}

fn region(
    learner: &Learner,
    spaces: &[OutcomeSpace],
    space: usize,
    strategy: Strategy,
    point: &[Real],
) -> Option<RegionView> {
    let interest = &learner.state.interest;
    let spec = spaces.get(space)?;
    let tree_index = interest
        .pairs()
        .iter()
        .position(|pair| *pair == (space, strategy))?;
    let tree = &interest.trees()[tree_index];
    let id = tree.leaf_at(&spec.normalise(point));
    let leaf = tree.region(id);
    let rank = interest
        .top_regions()
        .iter()
        .position(|(t, r, _)| (*t, *r) == (tree_index, id))
        .map(|i| i + 1);
    Some(RegionView {
        lower: spec.denormalise(&leaf.lower).into_vec(),
        upper: spec.denormalise(&leaf.upper).into_vec(),
        interest: leaf.interest(),
        rank,
    })
}

/// The procedural teacher's answer for the goal in the kind the request prefers, cheap
/// (nothing executed): the procedure decomposed down to the spaces reached when it can be
/// built (the whole teacher's procedure otherwise, which the preview then refuses); for a
/// pointing request, the touch points.
fn suggestion(
    request: &OperatorRequest,
    learner: &Learner,
    world: &AnyWorld,
) -> Option<ScriptAnswer> {
    let yumi = world.yumi()?;
    let teachers = ProceduralTeacher::all(yumi.table());
    let spaces = world.spaces();
    let goal = &request.goal;
    if request.strategy == Strategy::OperatorPolicy {
        return Some(ScriptAnswer::Pointing(touch_points(&teachers, goal)));
    }
    let memory = learner.memory();
    let procedure = decomposed_suggestion(&teachers, goal, |space| memory.reached(space))
        .or_else(|| decomposed_suggestion(&teachers, goal, |_| true))?;
    Some(ScriptAnswer::Procedure(
        procedure
            .0
            .into_iter()
            .filter_map(|step| Some((spaces.get(step.space)?.name.clone(), step.point)))
            .collect(),
    ))
}

fn sound_placement(request: &OperatorRequest, world: &AnyWorld) -> Option<[TablePoint; 2]> {
    let yumi = world.yumi()?;
    let [f, l, b] = request.goal.point.as_slice() else {
        return None;
    };
    if request.goal.space != 4 {
        return None;
    }
    let teacher = ProceduralTeacher::all(yumi.table()).into_iter().nth(3)?;
    let (one, two) = teacher.placement_for_sound([*f, *l, *b]);
    Some([one, two])
}
