//! The collision shapes of a URDF's links as ours (a child of `urdf.rs`, the only user of
//! urdf-rs): boxes, cylinders, capsules and spheres as they are, meshes as their hulls.

use urdf_rs::Geometry;

use super::{Attachment, MAX_ARM_SHAPES, pose_of};
use crate::math::{Isometry3, Point3, Vector3};
use crate::world::arm::{LinkShape, ShapeGeometry};
use crate::world::collision::convex_hull;
use crate::world::mesh_error::MeshError;
use crate::world::mesh_path::MeshSearch;
use crate::world::obj_mesh::obj_vertices;
use crate::world::stl_mesh::stl_vertices;
use crate::world::urdf_error::UrdfError;

/// The collision shapes of every simulated link: those that move (frame 1 on) and those of
/// the base (frame 0); each mesh file read is added to `files`, once.
pub(super) fn collision_shapes(
    robot: &urdf_rs::Robot,
    attachment: &Attachment<'_>,
    file: &str,
    search: &MeshSearch,
    files: &mut Vec<std::path::PathBuf>,
) -> Result<(Vec<LinkShape>, Vec<LinkShape>), UrdfError> {
    let count: usize = robot
        .links
        .iter()
        .filter(|link| attachment.contains_key(link.name.as_str()))
        .map(|link| link.collision.len())
        .sum();
    if count > MAX_ARM_SHAPES {
        return Err(UrdfError::TooManyShapes {
            file: file.to_string(),
            count,
            limit: MAX_ARM_SHAPES,
        });
    }
    let mut link_shapes = Vec::new();
    let mut base_shapes = Vec::new();
    for link in &robot.links {
        let Some(&(frame, offset)) = attachment.get(link.name.as_str()) else {
            continue;
        };
        for collision in &link.collision {
            let pose = offset * pose_of(&collision.origin);
            let shape = LinkShape {
                link: link.name.clone(),
                frame,
                geometry: shape_geometry(
                    &collision.geometry,
                    &pose,
                    file,
                    &link.name,
                    search,
                    files,
                )?,
            };
            if frame == 0 {
                base_shapes.push(shape);
            } else {
                link_shapes.push(shape);
            }
        }
    }
    Ok((link_shapes, base_shapes))
}

/// One collision element's geometry, placed at `pose` in its frame; a mesh is looked up
/// with `search` and its file added to `files`.
pub(super) fn shape_geometry(
    geometry: &Geometry,
    pose: &Isometry3,
    file: &str,
    link: &str,
    search: &MeshSearch,
    files: &mut Vec<std::path::PathBuf>,
) -> Result<ShapeGeometry, UrdfError> {
    Ok(match geometry {
        Geometry::Capsule { radius, length } | Geometry::Cylinder { radius, length } => {
            ShapeGeometry::Capsule {
                a: pose * Point3::new(0.0, 0.0, -length / 2.0),
                b: pose * Point3::new(0.0, 0.0, length / 2.0),
                radius: *radius,
            }
        }
        Geometry::Box { size } => ShapeGeometry::Cuboid {
            pose: *pose,
            half_extents: Vector3::from(size.0) / 2.0,
        },
        Geometry::Sphere { radius } => ShapeGeometry::Ball {
            centre: pose * Point3::origin(),
            radius: *radius,
        },
        Geometry::Mesh { filename, scale } => {
            let (geometry, path) =
                mesh_geometry(file, link, filename, scale.as_ref(), pose, search)?;
            if !files.contains(&path) {
                files.push(path);
            }
            geometry
        }
    })
}

/// The hull of a mesh collision shape, scaled and placed by `pose` in its link's frame, and
/// the file it was read from.
pub(super) fn mesh_geometry(
    file: &str,
    link: &str,
    filename: &str,
    scale: Option<&urdf_rs::Vec3>,
    pose: &Isometry3,
    search: &MeshSearch,
) -> Result<(ShapeGeometry, std::path::PathBuf), UrdfError> {
    let scale = scale.map_or([1.0; 3], |s| s.0);
    if !scale.iter().all(|v| v.is_finite() && *v != 0.0) {
        return Err(UrdfError::MeshScale {
            file: file.to_string(),
            link: link.to_string(),
            scale,
        });
    }
    let extension = std::path::Path::new(filename)
        .extension()
        .map(|e| e.to_string_lossy().to_ascii_lowercase())
        .unwrap_or_default();
    let read: fn(&std::path::Path) -> Result<Vec<Point3>, MeshError> = match extension.as_str() {
        "stl" => stl_vertices,
        "obj" => obj_vertices,
        other => {
            let advice = if other == "dae" {
                " (convert it, for instance with Blender or meshlabserver, and point the URDF at the STL)"
            } else {
                ""
            };
            return Err(UrdfError::MeshFormat {
                file: file.to_string(),
                link: link.to_string(),
                mesh: filename.to_string(),
                format: if other.is_empty() {
                    "without an extension".to_string()
                } else {
                    format!("a .{other} file")
                },
                advice: advice.to_string(),
            });
        }
    };
    let path = search
        .resolve(filename)
        .map_err(|missing| UrdfError::MeshNotFound {
            file: file.to_string(),
            link: link.to_string(),
            mesh: filename.to_string(),
            tried: if missing.tried.is_empty() {
                "nothing".to_string()
            } else {
                missing
                    .tried
                    .iter()
                    .map(|p| p.display().to_string())
                    .collect::<Vec<_>>()
                    .join(", ")
            },
            hint: missing.hint,
        })?;
    let unusable = |reason: String| UrdfError::MeshUnusable {
        file: file.to_string(),
        link: link.to_string(),
        mesh: path.display().to_string(),
        reason,
    };
    let vertices = read(&path).map_err(|error| unusable(error.to_string()))?;
    if let Some(bad) = vertices
        .iter()
        .find(|v| !v.coords.iter().all(|c| c.is_finite()))
    {
        return Err(unusable(format!("a vertex is not finite ({bad:?})")));
    }
    let placed: Vec<Point3> = vertices
        .iter()
        .map(|v| pose * Point3::new(v.x * scale[0], v.y * scale[1], v.z * scale[2]))
        .collect();
    let points = convex_hull(&placed).ok_or_else(|| {
        unusable(format!(
            "its {} vertices enclose no volume (a flat or empty mesh)",
            vertices.len()
        ))
    })?;
    Ok((ShapeGeometry::Hull { points }, path))
}
