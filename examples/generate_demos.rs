use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use sgim::session::Scenario;
use sgim::teacher::touch_search::*;
use sgim::world::ComplexPolicy;
use std::time::Instant;

fn main() {
    let world = Scenario::embedded_default().build_yumi_world().unwrap();
    let base = SearchSettings { good_enough: 0.0025, ..SearchSettings::default() };
    let configs = [
        base,
        SearchSettings { random_seeds: 300, evaluations: 40000, ..base },
        SearchSettings { random_seeds: 1000, evaluations: 40000, ..base },
    ];
    for target in [[-0.225, 0.0], [-0.225, -0.1333], [-0.2, -0.1], [-0.225, 0.1333]] {
    for (c, settings) in configs.iter().enumerate() {
        let t0 = Instant::now();
        let mut ok = 0; let mut evals = 0; let mut errs = vec![];
        for seed in 0..8 {
            let mut rng = ChaCha8Rng::seed_from_u64(seed + 100);
            let t = search_touch(&world, &ComplexPolicy::default(), target, settings, &mut rng);
            if let Some(t) = t { if t.error < 0.01 { ok += 1; } evals += t.evaluations; errs.push(format!("{:.3}", t.error)); }
        }
        println!("{target:?} config {c}: ok {ok}/8 evals {evals} {errs:?} ({:.2}s)", t0.elapsed().as_secs_f64());
    }}
}
