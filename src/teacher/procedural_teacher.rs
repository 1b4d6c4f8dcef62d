//! Procedural teachers (SPEC 2.4, the paper's section III-C): each knows the task hierarchy
//! and builds a size-2 procedure for a goal by a fixed rule, after mapping the goal into
//! its own space.

use std::f64::consts::PI;

use crate::goal::Goal;
use crate::math::Real;
use crate::procedure::Procedure;
use crate::teacher::procedural_teacher_id::ProceduralTeacherId;
use crate::world::table::{Table, TablePoint};

/// The four rules.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ProceduralRule {
    /// ProceduralTeacher1 (omega1): touch object 1's start, then its goal (both omega0).
    MoveObjectOne,
    /// ProceduralTeacher2 (omega2): the same for object 2.
    MoveObjectTwo,
    /// ProceduralTeacher3 (omega3): object 1's goal (omega1), then object 2's (omega2).
    PlaceBoth,
    /// ProceduralTeacher4 (omega4): the placement that makes the sound, as in teacher 3.
    MakeSound,
}

/// Space indices of the YuMi world.
const OMEGA0: usize = 0;
const OMEGA1: usize = 1;
const OMEGA2: usize = 2;
const OMEGA3: usize = 3;
const OMEGA4: usize = 4;

/// A procedural teacher of the YuMi table.
#[derive(Clone, Debug, PartialEq)]
pub struct ProceduralTeacher {
    /// Which of the four it is (its name: `ProceduralTeacher1` ...).
    pub id: ProceduralTeacherId,
    /// Its name, e.g. `ProceduralTeacher1`.
    pub name: String,
    pub rule: ProceduralRule,
    table: Table,
}

impl ProceduralTeacher {
    /// The four teachers of the paper, in order.
    pub fn all(table: &Table) -> Vec<Self> {
        [
            ProceduralRule::MoveObjectOne,
            ProceduralRule::MoveObjectTwo,
            ProceduralRule::PlaceBoth,
            ProceduralRule::MakeSound,
        ]
        .into_iter()
        .zip(ProceduralTeacherId::all())
        .map(|(rule, id)| Self {
            id,
            name: id.to_string(),
            rule,
            table: table.clone(),
        })
        .collect()
    }

    /// The procedure for `goal` (any of the five spaces).
    pub fn procedure(&self, goal: &Goal) -> Procedure {
        let [start1, start2] = self.table.object_starts;
        match self.rule {
            ProceduralRule::MoveObjectOne => {
                let (target, _) = self.placement(goal);
                Procedure::pair((OMEGA0, start1.to_vec()), (OMEGA0, target.to_vec()))
            }
            ProceduralRule::MoveObjectTwo => {
                let (_, target) = self.placement(goal);
                Procedure::pair((OMEGA0, start2.to_vec()), (OMEGA0, target.to_vec()))
            }
            ProceduralRule::PlaceBoth => {
                let (first, second) = self.placement(goal);
                Procedure::pair((OMEGA1, first.to_vec()), (OMEGA2, second.to_vec()))
            }
            ProceduralRule::MakeSound => {
                let sound = match goal.space {
                    OMEGA4 => [goal.point[0], goal.point[1], goal.point[2]],
                    _ => {
                        let (first, second) = self.placement(goal);
                        self.table.sound(first, second)
                    }
                };
                let (first, second) = self.placement_for_sound(sound);
                Procedure::pair((OMEGA1, first.to_vec()), (OMEGA2, second.to_vec()))
            }
        }
    }

    /// The goal as a placement of both objects: a sound becomes teacher 4's placement, a
    /// placement is itself, one object's goal leaves the other at its start, and a touch
    /// is the target of the teacher's object (object 2 for teacher 2, else object 1).
    pub fn placement(&self, goal: &Goal) -> (TablePoint, TablePoint) {
        let [start1, start2] = self.table.object_starts;
        let p = &goal.point;
        match goal.space {
            OMEGA4 => self.placement_for_sound([p[0], p[1], p[2]]),
            OMEGA3 => ([p[0], p[1]], [p[2], p[3]]),
            OMEGA2 => (start1, [p[0], p[1]]),
            OMEGA1 => ([p[0], p[1]], start2),
            _ if self.rule == ProceduralRule::MoveObjectTwo => (start1, [p[0], p[1]]),
            _ => ([p[0], p[1]], start2),
        }
    }

    /// Teacher 4's rule: object 1 on the semi-diagonal from the bottom-right corner to the
    /// centre at d_min = D (1 - f) / 4; object 2 at r = r_min (D / r_min)^((1 - l) / 2) and
    /// |phi| = pi (b - 0.05) / 0.95 around it, the sign of phi keeping it on the table (or,
    /// if neither does, the side nearer the table, clamped onto it).
    pub fn placement_for_sound(&self, sound: [Real; 3]) -> (TablePoint, TablePoint) {
        let [f, l, b] = [
            sound[0].clamp(-1.0, 1.0),
            sound[1].clamp(-1.0, 1.0),
            sound[2].clamp(0.05, 1.0),
        ];
        let table = &self.table;
        let diagonal = table.diagonal();
        let [hx, hy] = table.half_extents();
        let corner = [hx, -hy];
        let d_min = diagonal * (1.0 - f) / 4.0;
        let along = d_min / (diagonal / 2.0);
        let first = [corner[0] * (1.0 - along), corner[1] * (1.0 - along)];
        let r_min = 2.0 * table.object_radius;
        let r = r_min * (diagonal / r_min).powf((1.0 - l) / 2.0);
        let phi = PI * (b - 0.05) / 0.95;
        let at = |angle: Real| [first[0] + r * angle.cos(), first[1] + r * angle.sin()];
        let (up, down) = (at(phi), at(-phi));
        let second = if table.contains(up) {
            up
        } else if table.contains(down) {
            down
        } else {
            let outside = |p: TablePoint| (p[0].abs() - hx).max(0.0) + (p[1].abs() - hy).max(0.0);
            let nearer = if outside(up) <= outside(down) {
                up
            } else {
                down
            };
            [nearer[0].clamp(-hx, hx), nearer[1].clamp(-hy, hy)]
        };
        (first, second)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn teachers() -> Vec<ProceduralTeacher> {
        ProceduralTeacher::all(&Table::default())
    }

    fn goal(space: usize, point: &[Real]) -> Goal {
        Goal {
            space,
            point: point.to_vec(),
        }
    }

    #[test]
    fn teacher_one_touches_object_one_then_the_goal() {
        let procedure = teachers()[0].procedure(&goal(1, &[0.2, 0.1]));
        assert_eq!(procedure.spaces(), [0, 0]);
        assert_eq!(procedure.0[0].point, vec![-0.12, 0.0]);
        assert_eq!(procedure.0[1].point, vec![0.2, 0.1]);
    }

    #[test]
    fn teacher_two_maps_a_touch_goal_to_object_two_and_a_placement_to_its_part() {
        let from_touch = teachers()[1].procedure(&goal(0, &[-0.2, 0.1]));
        assert_eq!(from_touch.0[0].point, vec![0.12, 0.0]);
        assert_eq!(from_touch.0[1].point, vec![-0.2, 0.1]);
        let from_placement = teachers()[1].procedure(&goal(3, &[0.1, 0.1, -0.1, -0.1]));
        assert_eq!(from_placement.0[1].point, vec![-0.1, -0.1]);
    }

    #[test]
    fn teacher_three_leaves_the_other_object_at_its_start() {
        let procedure = teachers()[2].procedure(&goal(2, &[0.0, 0.15]));
        assert_eq!(procedure.spaces(), [1, 2]);
        assert_eq!(procedure.0[0].point, vec![-0.12, 0.0]);
        assert_eq!(procedure.0[1].point, vec![0.0, 0.15]);
    }

    #[test]
    fn teacher_four_inverts_the_sound_formula() {
        let table = Table::default();
        let teacher = &teachers()[3];
        for sound in [
            [0.5, 0.6, 0.6],
            [-0.6, 0.8, 0.9],
            [0.0, 0.3, 1.0],
            [0.9, -0.3, 0.7],
        ] {
            let (first, second) = teacher.placement_for_sound(sound);
            assert!(
                table.contains(first) && table.contains(second),
                "{first:?} {second:?}"
            );
            let made = table.sound(first, second);
            for (asked, got) in sound.iter().zip(made) {
                assert!((asked - got).abs() < 1e-9, "{sound:?} -> {made:?}");
            }
        }
    }

    #[test]
    fn teacher_four_keeps_object_two_on_the_table_by_the_sign_of_phi() {
        let table = Table::default();
        // f = 1 puts object 1 at the bottom-right corner: only phi > 0 (upwards) stays on.
        let (first, second) = teachers()[3].placement_for_sound([1.0, 0.3, 0.5]);
        assert_eq!(first, [0.30, -0.20]);
        assert!(table.contains(second) && second[1] > first[1], "{second:?}");
    }
}
