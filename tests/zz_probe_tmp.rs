use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use sgim::session::Scenario;
use sgim::world::{ComplexPolicy, Primitive, World};
fn d(a: &[f64], b: [f64; 2]) -> f64 { (a[0]-b[0]).hypot(a[1]-b[1]) }
#[test]
fn probe() {
    let world = Scenario::embedded_default().build_world().unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    let mut prim = |rng: &mut ChaCha8Rng| Primitive((0..14).map(|_| (rng.random_range(-100i32..=100) as f64) / 100.0).collect());
    let (o1, o2) = ([-0.12, 0.0], [0.12, 0.0]);
    let mut policy: Vec<Primitive> = vec![];
    let mut tries = 0;
    for stage in 0..4 {
        loop {
            tries += 1;
            let p = prim(&mut rng);
            let mut cand = policy.clone(); cand.push(p);
            let o = world.execute(&ComplexPolicy(cand.clone()));
            if o.cancelled.is_some() { continue; }
            let ok = match stage {
                0 => o.points[0].as_ref().is_some_and(|t| d(t, o1) < 0.025 && d(t, o2) > 0.1),
                1 => o.points[1].as_ref().is_some_and(|t| d(t, o2) > 0.12 && d(t, o1) > 0.06),
                2 => { let p1 = o.points[1].clone().unwrap(); o.points[0].as_ref().is_some_and(|t| d(t, o2) < 0.025 && d(t, [p1[0],p1[1]]) > 0.1) }
                _ => o.points[3].is_some(),
            };
            if ok { println!("stage {stage} after {tries}: {:?}", o.points); policy = cand; break; }
            if tries > 2_000_000 { panic!("gave up at stage {stage}"); }
        }
    }
    for p in &policy { println!("{:?}", p.0); }
}
