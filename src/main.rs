fn main() -> anyhow::Result<()> {
    let res = if std::env::args().any(|a| a == "--full") { pdlab::validation::Resolution::Full } else { pdlab::validation::Resolution::Quick };
    let t = std::time::Instant::now();
    let c = pdlab::validation::run_all(res)?;
    print!("{}", pdlab::validation::table(&c));
    println!("{:?}", t.elapsed());
    Ok(())
}
