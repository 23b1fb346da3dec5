//! The machine a timing was measured on: the CPU (model name, family and
//! model numbers, logical CPUs) and the SIMD level the binary was compiled
//! for. Timings are only comparable on one machine, so every record that
//! carries one says where it was taken: `pdlab bench` prints it, and the cache's
//! metadata records store it beside the wall time. Never hashed or published:
//! results do not depend on it (the build uses no target-cpu flags, and the
//! engine's arithmetic is IEEE-exact Rust, without fused or reassociated
//! operations).

/// The fields of the first processor in a `/proc/cpuinfo` text, and the
/// number of processors: "AMD EPYC (family 25, model 17), 2 CPUs".
/// `None` when the text names no processor.
pub fn cpu_from_cpuinfo(text: &str) -> Option<String> {
    let field = |name: &str| {
        text.lines()
            .find(|l| l.split(':').next().map(str::trim) == Some(name))
            .and_then(|l| l.split_once(':'))
            .map(|(_, v)| v.trim().to_string())
    };
    let cpus = text.lines().filter(|l| l.split(':').next().map(str::trim) == Some("processor")).count();
    let name = field("model name")?;
    let ids = match (field("cpu family"), field("model")) {
        (Some(f), Some(m)) => format!(" (family {f}, model {m})"),
        _ => String::new(),
    };
    Some(format!("{name}{ids}, {cpus} CPUs"))
}

/// This machine's CPU, from `/proc/cpuinfo` (Linux), else the architecture
/// and the logical CPUs the standard library sees.
pub fn cpu() -> String {
    std::fs::read_to_string("/proc/cpuinfo").ok().and_then(|t| cpu_from_cpuinfo(&t)).unwrap_or_else(|| {
        let n = std::thread::available_parallelism().map(|n| n.get()).unwrap_or(1);
        format!("{} (model unknown), {n} CPUs", std::env::consts::ARCH)
    })
}

/// The widest SIMD extension the binary was compiled for (not what the CPU
/// offers: a plain `cargo build` targets the baseline, SSE2 on x86_64).
pub fn build_simd() -> &'static str {
    if cfg!(target_feature = "avx512f") {
        "avx512f"
    } else if cfg!(target_feature = "avx2") {
        "avx2"
    } else if cfg!(target_feature = "avx") {
        "avx"
    } else if cfg!(target_feature = "sse4.2") {
        "sse4.2"
    } else if cfg!(target_feature = "sse2") {
        "sse2"
    } else if cfg!(target_feature = "neon") {
        "neon"
    } else {
        "scalar"
    }
}

/// One line for a timing record: the CPU and the build. Read once per
/// process (every cache write records it).
pub fn describe() -> String {
    static LINE: std::sync::OnceLock<String> = std::sync::OnceLock::new();
    LINE.get_or_init(|| format!("{}; {} build for {}", cpu(), build_simd(), std::env::consts::ARCH)).clone()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_the_first_processor_and_counts_them() {
        let t = "processor\t: 0\nvendor_id\t: AuthenticAMD\ncpu family\t: 25\nmodel\t\t: 17\nmodel name\t: AMD EPYC\n\n\
                 processor\t: 1\ncpu family\t: 25\nmodel\t\t: 17\nmodel name\t: AMD EPYC\n";
        assert_eq!(cpu_from_cpuinfo(t).as_deref(), Some("AMD EPYC (family 25, model 17), 2 CPUs"));
        // "model" must not match "model name", and a text without a name is None
        assert_eq!(cpu_from_cpuinfo("processor : 0\nmodel : 3\n"), None);
        let arm = "processor : 0\nmodel name : ARMv8 Processor rev 1 (v8l)\n";
        assert_eq!(cpu_from_cpuinfo(arm).as_deref(), Some("ARMv8 Processor rev 1 (v8l), 1 CPUs"));
        assert!(!describe().is_empty());
    }
}
