use protection_valve::simulation::{run, scenario::Scenario, Grid};
fn main() {
    for name in ["fill-up", "circuit-defect", "pressure-limiting"] {
        let scn = Scenario::load(std::path::Path::new(&format!("scenarios/{name}.json"))).unwrap();
        for g in [Grid::Multiply(1e-3), Grid::SwitchesOnly] {
            let mut best = 1e9f64;
            for _ in 0..5 {
                let r = run(&scn, 1e-4, g, None).unwrap();
                best = best.min(r.wall_seconds);
            }
            println!("{name} {g:?}: {:.2} ms", best * 1e3);
        }
    }
}
