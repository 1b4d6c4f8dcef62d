//! Teachers: policy teachers with fixed demonstration sets, procedural teachers with the
//! paper's rules, and the operator's requests.
//!
//! May import: `world`, `procedure`, `goal`, `space` and the leaves. Never `learner` or
//! above: teachers answer the learner without knowing it.

pub mod composition;
pub mod decomposed_suggestion;
pub mod demo_folder;
pub mod demo_folder_error;
pub mod demo_generation;
pub mod demo_set;
pub mod demo_targets;
pub mod embedded_demo_error;
pub mod embedded_demos;
pub mod generation_budget;
pub mod generation_report;
pub mod mimicry_measure;
pub mod policy_teacher;
pub mod procedural_teacher;
pub mod procedural_teacher_id;
pub mod robust_touch;
pub mod touch_search;
pub mod unknown_teacher_error;

pub use demo_folder::DemoFolder;
pub use demo_folder_error::DemoFolderError;
pub use demo_set::{Demo, DemoSet};
pub use embedded_demos::embedded_demo_sets;
pub use policy_teacher::PolicyTeacher;
pub use procedural_teacher::{ProceduralRule, ProceduralTeacher};
pub use procedural_teacher_id::ProceduralTeacherId;
pub use unknown_teacher_error::UnknownTeacherError;
