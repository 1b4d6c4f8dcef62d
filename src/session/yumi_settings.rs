//! The YuMi world's settings as a scenario writes them; every field has its default in
//! code, and a scenario patches only what it names.

use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use crate::math::{Real, Vector3};
use crate::session::ScenarioError;
use crate::world::YumiWorld;
use crate::world::collision::{BoxObstacle, CollisionSettings};
use crate::world::dmp::DmpConstants;
use crate::world::table::Table;
use crate::world::urdf::{
    EMBEDDED_YUMI_SOURCE, EMBEDDED_YUMI_URDF, UrdfOptions, arm_from_file_with, arm_from_str,
};

/// The work surface of the YuMi: the plane of its feet, 0.10 m below `yumi_body`.
pub const DEFAULT_SURFACE_Z: Real = -0.10;

/// Settings of the YuMi world (SPEC 1): the arm, its start, the table, the DMPs, obstacles.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct YumiSettings {
    /// A URDF file (relative to the scenario's folder); `None` uses the embedded YuMi arm.
    pub urdf: Option<PathBuf>,
    /// Folders holding ROS packages, for the URDF's `package://` mesh names (relative to
    /// the scenario's folder), searched after the environment's `ROS_PACKAGE_PATH`; at
    /// most [`crate::range::MAX_PACKAGE_PATHS`].
    #[serde(deserialize_with = "crate::range::package_path_list")]
    pub package_paths: Vec<PathBuf>,
    /// The range, degrees, given to the URDF's `continuous` joints (they have no limits).
    #[serde(deserialize_with = "crate::range::all_finite")]
    pub continuous_range_deg: [Real; 2],
    /// The policy teachers' demonstration folder (relative to the scenario's folder), made
    /// for this arm by `sgim demos --scenario FILE --out DIR`; `None` uses the embedded
    /// sets, which were made for the embedded YuMi and its default table.
    pub demos: Option<PathBuf>,
    /// The link carrying the tool.
    pub tip_link: String,
    /// The tool tip in the tip link's frame, metres.
    #[serde(deserialize_with = "crate::range::all_finite")]
    pub tip_offset: [Real; 3],
    /// The start posture, degrees, chain order (for the YuMi: j1 j2 j7 j3 j4 j5 j6).
    #[serde(deserialize_with = "crate::range::all_finite")]
    pub start_posture_deg: Vec<Real>,
    /// Table placement, size and objects.
    pub table: Table,
    /// DMP constants.
    pub dmp: DmpConstants,
    /// Extra box obstacles, axis-aligned in the base frame, at most
    /// [`crate::range::MAX_OBSTACLES`].
    #[serde(deserialize_with = "crate::range::obstacle_list")]
    pub obstacles: Vec<BoxObstacle>,
    /// Height of the work surface in the base frame, metres. When omitted: the embedded
    /// YuMi's feet, 0.10 m below `yumi_body`; for an arm of the scenario's own URDF, its
    /// base frame (the base stands on the surface). See [`YumiSettings::surface_height`].
    #[serde(
        deserialize_with = "crate::range::some_finite",
        serialize_with = "crate::range::bare_some",
        skip_serializing_if = "Option::is_none"
    )]
    pub surface_z: Option<Real>,
    /// Whether the arm's mirror image at the start posture stands beside it as an
    /// obstacle (the YuMi's left arm). When omitted: on for the embedded YuMi only, off
    /// for an arm of the scenario's own URDF (issue 21: the YuMi's left arm refused a
    /// UR5's start posture). See [`YumiSettings::mirrored_arm`].
    #[serde(
        deserialize_with = "crate::range::some_bool",
        serialize_with = "crate::range::bare_some",
        skip_serializing_if = "Option::is_none"
    )]
    pub left_arm: Option<bool>,
}

impl Default for YumiSettings {
    fn default() -> Self {
        Self {
            urdf: None,
            package_paths: Vec::new(),
            continuous_range_deg: [-180.0, 180.0],
            demos: None,
            tip_link: "yumi_link_7_r".to_string(),
            tip_offset: [0.0, 0.0, 0.143],
            start_posture_deg: vec![0.0, -130.0, -135.0, 30.0, 0.0, 40.0, 0.0],
            table: Table::default(),
            dmp: DmpConstants::default(),
            obstacles: Vec::new(),
            surface_z: None,
            left_arm: None,
        }
    }
}

impl YumiSettings {
    /// The work surface's height: the scenario's, else the embedded YuMi's feet, or the
    /// base frame of an arm of the scenario's own URDF.
    pub fn surface_height(&self) -> Real {
        self.surface_z.unwrap_or(if self.urdf.is_none() {
            DEFAULT_SURFACE_Z
        } else {
            0.0
        })
    }

    /// Whether the mirrored left arm is an obstacle: the scenario's choice, else on for
    /// the embedded YuMi only.
    pub fn mirrored_arm(&self) -> bool {
        self.left_arm.unwrap_or(self.urdf.is_none())
    }
}

/// Why the settings cannot make a world: a message and the field it concerns.
pub struct SettingsProblem {
    /// Dotted path of the field, e.g. `world.table.object_starts`.
    pub field: String,
    /// What is wrong, quoting the value.
    pub message: String,
}

impl YumiSettings {
    /// Checks what serde cannot check field by field (values that depend on each other).
    pub fn problem(&self) -> Option<SettingsProblem> {
        if let Some(message) = self.table.object_start_problem() {
            return Some(SettingsProblem {
                field: "world.table.object_starts".to_string(),
                message,
            });
        }
        let [low, high] = self.continuous_range_deg;
        if !(low.is_finite() && high.is_finite() && low < high) {
            return Some(SettingsProblem {
                field: "world.continuous_range_deg".to_string(),
                message: format!(
                    "{:?} must be two finite numbers, the lower first",
                    self.continuous_range_deg
                ),
            });
        }
        None
    }

    /// Resolves the relative URDF and demonstration paths against the scenario's folder.
    pub fn resolve_paths(&mut self, base: &Path) {
        for path in [self.urdf.as_mut(), self.demos.as_mut()]
            .into_iter()
            .flatten()
        {
            if path.is_relative() {
                *path = base.join(&*path);
            }
        }
        for path in &mut self.package_paths {
            if path.is_relative() {
                *path = base.join(&*path);
            }
        }
    }

    /// Loads the arm and builds the world; `file` (the scenario) is named in errors.
    pub fn build(&self, file: &str) -> Result<YumiWorld, ScenarioError> {
        let offset = Vector3::from(self.tip_offset);
        let arm = match &self.urdf {
            None => arm_from_str(
                EMBEDDED_YUMI_URDF,
                EMBEDDED_YUMI_SOURCE,
                &self.tip_link,
                offset,
            ),
            Some(path) => arm_from_file_with(
                path,
                &UrdfOptions {
                    package_paths: self.package_paths.clone(),
                    continuous_range: self.continuous_range_deg.map(Real::to_radians),
                    ..UrdfOptions::new(&self.tip_link, offset)
                },
            ),
        }
        .map_err(|source| ScenarioError::Urdf {
            file: file.to_string(),
            source: Box::new(source),
        })?;
        let posture = self
            .start_posture_deg
            .iter()
            .map(|d| d.to_radians())
            .collect();
        let collision = CollisionSettings {
            surface_z: self.surface_height(),
            left_arm: self.mirrored_arm(),
        };
        YumiWorld::new(
            arm,
            posture,
            self.table.clone(),
            self.dmp,
            collision,
            &self.obstacles,
        )
        .map_err(|source| ScenarioError::World {
            file: file.to_string(),
            source,
        })
    }
}
