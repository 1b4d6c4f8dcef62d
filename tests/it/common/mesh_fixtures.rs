//! Collision meshes the tests write themselves: boxes as binary STL, ASCII STL and OBJ, and
//! the shipped UR5 example's boxes.

use std::path::Path;

use sgim::math::{Point3, Real, Vector3};
use sgim::world::stl_mesh::write_binary_stl;

/// The twelve triangles of a box of half extents `half` centred on the origin, faces
/// wound outwards.
pub fn box_triangles(half: Vector3) -> Vec<[Point3; 3]> {
    let corner = |i: usize| {
        Point3::new(
            if i & 1 == 0 { -half.x } else { half.x },
            if i & 2 == 0 { -half.y } else { half.y },
            if i & 4 == 0 { -half.z } else { half.z },
        )
    };
    // Each face as four corners in order around it, outward by the right-hand rule.
    let faces = [
        [0, 2, 3, 1],
        [4, 5, 7, 6],
        [0, 1, 5, 4],
        [2, 6, 7, 3],
        [0, 4, 6, 2],
        [1, 3, 7, 5],
    ];
    faces
        .iter()
        .flat_map(|f| {
            [
                [corner(f[0]), corner(f[1]), corner(f[2])],
                [corner(f[0]), corner(f[2]), corner(f[3])],
            ]
        })
        .collect()
}

/// The triangles of a right prism of `sides` sides around the z axis (a cylinder's
/// polygon), radius `radius` to its corners, from `-half_height` to `half_height`.
pub fn prism_triangles(radius: Real, half_height: Real, sides: usize) -> Vec<[Point3; 3]> {
    let corner = |k: usize, z: Real| {
        let angle = std::f64::consts::TAU * k as Real / sides as Real;
        Point3::new(radius * angle.cos(), radius * angle.sin(), z)
    };
    let (bottom, top) = (
        Point3::new(0.0, 0.0, -half_height),
        Point3::new(0.0, 0.0, half_height),
    );
    (0..sides)
        .flat_map(|k| {
            let next = (k + 1) % sides;
            let (a, b) = (corner(k, -half_height), corner(next, -half_height));
            let (c, d) = (corner(k, half_height), corner(next, half_height));
            [[bottom, b, a], [top, c, d], [a, b, d], [a, d, c]]
        })
        .collect()
}

/// A box as a binary STL.
pub fn write_box_stl(path: &Path, half: Vector3) {
    write_binary_stl(path, &box_triangles(half)).expect("the STL is written");
}

/// A box as an ASCII STL.
pub fn write_box_ascii_stl(path: &Path, half: Vector3) {
    let mut text = String::from("solid box\n");
    for [a, b, c] in box_triangles(half) {
        text.push_str("  facet normal 0 0 0\n    outer loop\n");
        for p in [a, b, c] {
            text.push_str(&format!("      vertex {} {} {}\n", p.x, p.y, p.z));
        }
        text.push_str("    endloop\n  endfacet\n");
    }
    text.push_str("endsolid box\n");
    std::fs::write(path, text).expect("the ASCII STL is written");
}

/// A box as a Wavefront OBJ (eight vertices, six quads).
pub fn write_box_obj(path: &Path, half: Vector3) {
    let mut text = String::from("o box\n");
    for i in 0..8 {
        let pick = |bit: usize, h: Real| if i & bit == 0 { -h } else { h };
        text.push_str(&format!(
            "v {} {} {}\n",
            pick(1, half.x),
            pick(2, half.y),
            pick(4, half.z)
        ));
    }
    for face in [
        "1 3 4 2", "5 6 8 7", "1 2 6 5", "3 7 8 4", "1 5 7 3", "2 4 8 6",
    ] {
        text.push_str(&format!("f {face}\n"));
    }
    std::fs::write(path, text).expect("the OBJ is written");
}

/// The UR5 example's base: a 16-sided prism of radius 0.075 m, 0.086 m high (the real
/// base is a cylinder of that size; a box's corners would reach the upper arm's housing,
/// 0.076 m from the pan axis, as the shoulder turns).
pub const UR5_BASE: (&str, Real, Real, usize) = ("base.stl", 0.075, 0.043, 16);

/// The UR5 example's other collision shapes, boxes: mesh file and half extents (metres);
/// the URDF places each in its link (`assets/ur5_example/ur5.urdf`).
pub const UR5_BOXES: [(&str, [Real; 3]); 6] = [
    ("shoulder.stl", [0.06, 0.08, 0.06]),
    ("upper_arm.stl", [0.06, 0.06, 0.26]),
    ("forearm.stl", [0.05, 0.05, 0.235]),
    ("wrist_1.stl", [0.045, 0.07, 0.045]),
    ("wrist_2.stl", [0.045, 0.045, 0.07]),
    ("wrist_3.stl", [0.04, 0.03, 0.04]),
];

/// Writes the UR5 example's meshes into `folder`.
pub fn write_ur5_meshes(folder: &Path) {
    std::fs::create_dir_all(folder).expect("the mesh folder is made");
    let (file, radius, half_height, sides) = UR5_BASE;
    write_binary_stl(
        &folder.join(file),
        &prism_triangles(radius, half_height, sides),
    )
    .expect("the STL is written");
    for (file, half) in UR5_BOXES {
        write_box_stl(&folder.join(file), Vector3::from(half));
    }
}
