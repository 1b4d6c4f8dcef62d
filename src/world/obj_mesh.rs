//! The only user of tobj: the vertices of a Wavefront OBJ file (materials are not read).

use std::path::Path;

use crate::math::{Point3, Real};
use crate::world::mesh_error::MeshError;

/// Every vertex of every model in the OBJ file at `path`, in the file's units.
pub fn obj_vertices(path: &Path) -> Result<Vec<Point3>, MeshError> {
    let file = crate::input_file::open_regular(path, crate::input_file::MAX_MESH_BYTES)?;
    let mut reader = std::io::BufReader::new(file);
    let options = tobj::LoadOptions {
        triangulate: false,
        single_index: false,
        ..Default::default()
    };
    // Collision needs positions only: a material library is neither read nor required.
    let (models, _) = tobj::load_obj_buf(&mut reader, &options, |_| {
        Err(tobj::LoadError::GenericFailure)
    })
    .map_err(|error| MeshError::NotObj(error.to_string()))?;
    Ok(models
        .iter()
        .flat_map(|model| model.mesh.positions.chunks_exact(3))
        .map(|p| Point3::new(Real::from(p[0]), Real::from(p[1]), Real::from(p[2])))
        .collect())
}
