//! One file a session's world, teachers or benchmark were read from, with what it held
//! when the session was built. A format-6 save's head lists them (`sources`); a resume
//! compares each with the file as it is now ([`crate::session::save::SourceChange`]).

use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use crate::session::save::file_digest::FileDigest;

/// A source file and its digest.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SourceDigest {
    /// The file, absolute.
    pub path: PathBuf,
    /// Its length in bytes.
    pub bytes: u64,
    /// The CRC-32 of its bytes.
    pub crc32: u32,
}

impl SourceDigest {
    /// The digest of the file at `path` as it is now (the path made absolute, so that it
    /// names the same file from any working folder).
    pub fn of(path: &Path) -> std::io::Result<Self> {
        let digest = FileDigest::of(path)?;
        Ok(Self {
            path: std::path::absolute(path).unwrap_or_else(|_| path.to_path_buf()),
            bytes: digest.bytes,
            crc32: digest.crc32,
        })
    }

    /// The length and checksum.
    pub fn digest(&self) -> FileDigest {
        FileDigest {
            bytes: self.bytes,
            crc32: self.crc32,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::session::{Scenario, Session, WorldSettings};
    use crate::teacher::demo_generation::write_demo_sets;
    use crate::teacher::{DemoFolder, embedded_demo_sets};

    #[test]
    fn the_embedded_world_demonstrations_and_benchmark_are_no_files() {
        let session = Session::new(Scenario::embedded_default()).unwrap();
        assert!(session.sources().is_empty());
    }

    #[test]
    fn a_benchmark_and_a_demonstration_folder_are_recorded_in_the_order_read() {
        let dir = tempfile::tempdir().unwrap();
        let demos = dir.path().join("demos");
        write_demo_sets(&embedded_demo_sets().unwrap(), &demos).unwrap();
        let benchmark = dir.path().join("benchmark.csv");
        std::fs::write(&benchmark, "space,x0,x1\nomega0,0.1,-0.05\n").unwrap();
        let mut scenario = Scenario::embedded_default();
        let WorldSettings::Arm(settings) = &mut scenario.world else {
            panic!("the default scenario is the YuMi's");
        };
        settings.demos = Some(demos.clone());
        scenario.evaluation.benchmark = Some(benchmark.clone());
        let session = Session::new(scenario).unwrap();
        let mut expected = vec![benchmark];
        expected.extend(DemoFolder::new(&demos).files());
        let recorded: Vec<SourceDigest> = session.sources().to_vec();
        let now: Vec<SourceDigest> = expected
            .iter()
            .map(|path| SourceDigest::of(path).unwrap())
            .collect();
        assert_eq!(recorded, now);
        assert_eq!(recorded.len(), 5);
    }
}
