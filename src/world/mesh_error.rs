//! Why a mesh file gives no vertices. The URDF loader says which link and file; this says
//! what was wrong with the file itself.

use thiserror::Error;

/// A mesh file that cannot be read as its format.
#[derive(Debug, Error)]
pub enum MeshError {
    /// The file cannot be opened or is not a regular file of a readable size.
    #[error("{0}")]
    Read(#[from] std::io::Error),
    /// The bytes are not an STL.
    #[error("not a readable STL: {0}")]
    NotStl(std::io::Error),
    /// The bytes are not a Wavefront OBJ.
    #[error("not a readable OBJ: {0}")]
    NotObj(String),
}
