//! Where a URDF's mesh file is: `package://NAME/rest` through the ROS convention
//! (`ROS_PACKAGE_PATH`, then the scenario's `package_paths`), `file://` paths, and paths
//! relative to the URDF's own folder.

use std::path::{Path, PathBuf};

/// Where mesh file names are looked up.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct MeshSearch {
    /// The URDF's folder, for relative names (`None` for the embedded URDF).
    pub urdf_folder: Option<PathBuf>,
    /// Folders that hold ROS packages (each package a folder named after it), in order.
    pub package_paths: Vec<PathBuf>,
}

/// A mesh file that could not be found: every place tried, and how to fix it.
#[derive(Clone, Debug, PartialEq)]
pub struct MeshNotFound {
    /// The paths tried, in order.
    pub tried: Vec<PathBuf>,
    /// What to do about it.
    pub hint: String,
}

/// Most folders of `ROS_PACKAGE_PATH` a search takes (issue 21, class 6): each
/// `package://` mesh is looked up in every one (with a URDF's 64 shapes and the scenario's
/// 64 folders, at most about 68,000 lookups), and the variable can list tens of thousands
/// of folders in its 128 KiB. ROS workspaces list a few.
pub const MAX_ROS_PACKAGE_PATHS: usize = 1_000;

/// `ROS_PACKAGE_PATH` lists more folders than a search takes.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct TooManyRosPackagePaths {
    /// The folders it lists.
    pub count: usize,
}

impl MeshSearch {
    /// The search of a URDF at `urdf` (a file), with the scenario's `package_paths` and the
    /// environment's `ROS_PACKAGE_PATH` (its folders first, as ROS tools search them, at
    /// most [`MAX_ROS_PACKAGE_PATHS`], counted before any mesh is looked up).
    pub fn for_urdf(
        urdf: Option<&Path>,
        package_paths: &[PathBuf],
    ) -> Result<Self, TooManyRosPackagePaths> {
        let mut paths: Vec<PathBuf> = std::env::var_os("ROS_PACKAGE_PATH")
            .map(|value| std::env::split_paths(&value).collect())
            .unwrap_or_default();
        if paths.len() > MAX_ROS_PACKAGE_PATHS {
            return Err(TooManyRosPackagePaths { count: paths.len() });
        }
        paths.extend(package_paths.iter().cloned());
        Ok(Self {
            urdf_folder: urdf.map(|u| u.parent().unwrap_or(Path::new(".")).to_path_buf()),
            package_paths: paths,
        })
    }

    /// The file a URDF `filename` names, if something is there: a FIFO or a device is
    /// found too, so that the reader says what it is instead of "not found" (issue 21).
    pub fn resolve(&self, filename: &str) -> Result<PathBuf, MeshNotFound> {
        let candidates: Vec<PathBuf>;
        let hint: String;
        if let Some(rest) = filename.strip_prefix("package://") {
            let (package, inside) = rest.split_once('/').unwrap_or((rest, ""));
            candidates = self
                .package_paths
                .iter()
                .map(|folder| folder.join(package).join(inside))
                .collect();
            hint = if self.package_paths.is_empty() {
                format!(
                    "no package folders are set: add the folder that holds `{package}` to the scenario's `world.package_paths` or to ROS_PACKAGE_PATH"
                )
            } else {
                format!(
                    "add the folder that holds the package `{package}` to the scenario's `world.package_paths` or to ROS_PACKAGE_PATH"
                )
            };
        } else if let Some(path) = filename.strip_prefix("file://") {
            candidates = vec![PathBuf::from(path)];
            hint = "a file:// path is used as it is; check that the file exists".to_string();
        } else {
            let path = Path::new(filename);
            candidates = vec![match &self.urdf_folder {
                Some(folder) if path.is_relative() => folder.join(path),
                _ => path.to_path_buf(),
            }];
            hint = "a relative mesh path is read from the URDF's folder".to_string();
        }
        candidates
            .iter()
            .find(|path| path.exists())
            .cloned()
            .ok_or(MeshNotFound {
                tried: candidates,
                hint,
            })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn search(folder: &Path, packages: Vec<PathBuf>) -> MeshSearch {
        MeshSearch {
            urdf_folder: Some(folder.to_path_buf()),
            package_paths: packages,
        }
    }

    #[test]
    fn package_names_are_found_in_the_package_folders_in_order() {
        let dir = tempfile::tempdir().unwrap();
        let (first, second) = (dir.path().join("a"), dir.path().join("b"));
        std::fs::create_dir_all(second.join("arm/meshes")).unwrap();
        std::fs::write(second.join("arm/meshes/link.stl"), b"x").unwrap();
        let found = search(dir.path(), vec![first.clone(), second.clone()])
            .resolve("package://arm/meshes/link.stl")
            .unwrap();
        assert_eq!(found, second.join("arm/meshes/link.stl"));
        let missing = search(dir.path(), vec![first.clone()])
            .resolve("package://arm/meshes/link.stl")
            .unwrap_err();
        assert_eq!(missing.tried, vec![first.join("arm/meshes/link.stl")]);
        assert!(missing.hint.contains("package_paths"), "{}", missing.hint);
    }

    #[test]
    fn relative_names_are_read_from_the_urdf_folder_and_file_urls_as_they_are() {
        let dir = tempfile::tempdir().unwrap();
        std::fs::create_dir_all(dir.path().join("meshes")).unwrap();
        let file = dir.path().join("meshes/hand.obj");
        std::fs::write(&file, b"x").unwrap();
        let search = search(dir.path(), Vec::new());
        assert_eq!(search.resolve("meshes/hand.obj").unwrap(), file);
        let url = format!("file://{}", file.display());
        assert_eq!(search.resolve(&url).unwrap(), file);
        let no_packages = search.resolve("package://arm/hand.obj").unwrap_err();
        assert!(no_packages.tried.is_empty());
        assert!(
            no_packages.hint.contains("no package folders"),
            "{}",
            no_packages.hint
        );
    }
}
