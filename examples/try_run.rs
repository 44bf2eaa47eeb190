use protection_valve::model::state::q;
use protection_valve::simulation::{run, scenario::Scenario, Grid};
fn main() {
    let args: Vec<String> = std::env::args().collect();
    let name = &args[1];
    let rtol: f64 = args[2].parse().unwrap_or(1e-6);
    let scn = Scenario::load(std::path::Path::new(&format!("scenarios/{name}.json"))).unwrap();
    let r = run(&scn, rtol, Grid::Multiply(1e-3), Some((q::XPV, 1e-5))).unwrap();
    println!("{:?} wall {:.3} s", r.stats, r.wall_seconds);
    println!("crossings {:?}", &r.crossings[..r.crossings.len().min(6)]);
    for t in [0.083, 0.166, 0.249, 0.5, 1.0, 2.0, 5.0, 10.0, 20.0] {
        if t <= scn.stop_time {
            println!(
                "t={t}: p1 {:.6} p2 {:.6} p3 {:.6} bar",
                r.value_at("p1", t).unwrap() / 1e5,
                r.value_at("p2", t).unwrap() / 1e5,
                r.value_at("p3", t).unwrap() / 1e5
            );
        }
    }
    let t2 = r.column("T2").unwrap();
    let tt = r.column("time").unwrap();
    let (imax, _) = t2.iter().enumerate().fold(
        (0, f64::MIN),
        |a, (i, v)| if *v > a.1 { (i, *v) } else { a },
    );
    let (imin, _) = t2.iter().enumerate().fold(
        (0, f64::MAX),
        |a, (i, v)| if *v < a.1 { (i, *v) } else { a },
    );
    println!(
        "T2 max {:.2} at {}  min {:.2} at {}",
        t2[imax], tt[imax], t2[imin], tt[imin]
    );
}
