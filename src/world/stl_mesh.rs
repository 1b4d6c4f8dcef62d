//! The only user of stl_io: the vertices of an STL file, binary or ASCII.

use std::path::Path;

use crate::math::{Point3, Real};
use crate::world::mesh_error::MeshError;

/// Every vertex of the STL file at `path`, in the file's units.
pub fn stl_vertices(path: &Path) -> Result<Vec<Point3>, MeshError> {
    let mut file = crate::input_file::open_regular(path, crate::input_file::MAX_MESH_BYTES)?;
    let mesh = stl_io::read_stl(&mut file).map_err(MeshError::NotStl)?;
    Ok(mesh
        .vertices
        .iter()
        .map(|v| Point3::new(Real::from(v[0]), Real::from(v[1]), Real::from(v[2])))
        .collect())
}

/// Writes `triangles` as a binary STL (for tests and the shipped example's meshes).
pub fn write_binary_stl(path: &Path, triangles: &[[Point3; 3]]) -> std::io::Result<()> {
    let as_f32 = |p: &Point3| stl_io::Vector::new([p.x as f32, p.y as f32, p.z as f32]);
    let mesh: Vec<stl_io::Triangle> = triangles
        .iter()
        .map(|[a, b, c]| {
            let normal = (b - a).cross(&(c - a));
            let normal = normal.try_normalize(0.0).unwrap_or_default();
            stl_io::Triangle {
                normal: stl_io::Vector::new([normal.x as f32, normal.y as f32, normal.z as f32]),
                vertices: [as_f32(a), as_f32(b), as_f32(c)],
            }
        })
        .collect();
    let mut file = std::io::BufWriter::new(std::fs::File::create(path)?);
    stl_io::write_stl(&mut file, mesh.iter())
}
