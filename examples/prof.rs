use pdlab::dem::deposit::Bed;
use pdlab::dem::{Drive, Params};
fn main() -> anyhow::Result<()> {
    let bed: Vec<[f64; 3]> = serde_yaml::from_str(&std::fs::read_to_string("/tmp/bed.json")?)?;
    let bed = Bed { positions: bed, top: 0.0, height: 0.0, settle_time: 0.0, steps: 0, final_speed: 0.0 };
    let which = std::env::args().nth(1).unwrap_or("coupled".into());
    let p = match which.as_str() {
        "rest" => Params::paper(0.1225, 7.6, Drive::Fixed),
        "shaker" => Params::paper(0.1225, 7.6, Drive::Shaker { f: 15.0, a: 0.02 }),
        _ => Params::paper(0.1225, 7.6, Drive::Coupled { f: 15.0, u: 0.0045 }),
    };
    let mut p = p; if let Ok(s) = std::env::var("SKIN") { p.skin = s.parse()?; }
    let warm = if which == "rest" { 0.0 } else { 0.2 };
    let r = pdlab::bench::time_case(&which, p, &bed, warm, 5, 100000)?;
    println!("{:?}", r);
    Ok(())
}
