use sgim::math::{Point3, Real};
use sgim::session::Scenario;
use sgim::world::inverse_kinematics::{IkSettings, solve_tip};
use sgim::world::trace::ExecutionTrace;
use sgim::world::{ComplexPolicy, YumiWorld, Primitive};
use sgim::world::kinematics::pose_at;

fn travel(world: &YumiWorld, from: &[Real], to: [Real; 2], out: &mut Vec<Primitive>) -> Vec<Real> {
    let start = pose_at(world.arm(), from).tip;
    let [x, y] = world.table().to_robot(to);
    let mut posture = from.to_vec();
    let hop = 0.08;
    let mut waypoints = vec![Point3::new(start.x, start.y, start.z.max(hop))];
    for k in 1..=4 { let t = k as Real / 4.0; waypoints.push(Point3::new(start.x + (x - start.x) * t, start.y + (y - start.y) * t, hop)); }
    waypoints.push(Point3::new(x, y, -0.003));
    for w in waypoints { posture = solve_tip(world, &w, &posture, &IkSettings::default()).unwrap(); out.push(world.primitive_to(&posture)); }
    posture
}
fn main() {
    let world = Scenario::embedded_default().build_world().unwrap();
    for target in [[0.2, 0.15], [-0.12, 0.0], [0.12, 0.0], [-0.25, -0.15], [0.25, -0.15]] {
        let mut prims = vec![];
        let end = travel(&world, world.start_posture(), target, &mut prims);
        let _ = travel(&world, &end, [0.0, 0.1], &mut prims);
        let (o, t) = world.execute_traced(&ComplexPolicy(prims), ExecutionTrace::default());
        println!("{target:?} {o:?} {:?}", t.primitives.iter().map(|p| (p.tip_path.len(), p.touch.as_ref().map(|t| t.on_table))).collect::<Vec<_>>());
    }
}
