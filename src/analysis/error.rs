//! Errors of the analysis: each names the input at fault, the value and the
//! fix. Produced by [`super::steady`] on a time series and by [`super::fit`] and
//! [`super::optimum`] on FRF data.

use thiserror::Error;

#[derive(Debug, Error, Clone, PartialEq)]
pub enum AnalysisError {
    #[error("invalid analysis option `{field}` = {value}: {fix}")]
    InvalidOption { field: String, value: String, fix: String },

    #[error("{what}: {} given, at least {min} needed; {fix}", points(*n))]
    TooFewPoints { what: String, n: usize, min: usize, fix: String },

    #[error("{what}[{index}] = {value} is not a finite number; remove the point or rerun it")]
    NonFinite { what: String, index: usize, value: f64 },

    #[error("frequency f[{index}] = {value} Hz must be > 0; remove it from the frequency list")]
    NonPositiveFrequency { index: usize, value: f64 },

    #[error("frequency {value} Hz appears twice (f[{first}] and f[{second}]); keep one point per frequency")]
    DuplicateFrequency { value: f64, first: usize, second: usize },

    #[error("bad FRF data: {what} = {value}: {fix}")]
    BadData { what: String, value: String, fix: String },

    #[error("all amplitudes are zero: the response carries no information to fit; check that the drive is on (drive.u or drive.a > 0)")]
    AllZero,

    #[error(
        "the time series covers [{t_start}, {t_end}] s but the steady window needs [{w_start}, {w_end}] s; \
         record the window (output.window) or run longer"
    )]
    WindowNotCovered { t_start: f64, t_end: f64, w_start: f64, w_end: f64 },

    #[error("the time series is not uniformly sampled near t = {t} s (step {dt} s, expected {expected} s); record it at one sample rate")]
    NonUniformSampling { t: f64, dt: f64, expected: f64 },

    #[error("{what}: fewer than {min} samples per drive period ({per_period:.1}); raise output.sample_rate to at least {suggested} Hz")]
    Undersampled { what: String, per_period: f64, min: f64, suggested: f64 },

    #[error("the response has no first harmonic at {f} Hz (amplitude {x}); the added mass is undefined there")]
    NoResponse { f: f64, x: f64 },

    #[error("the fit failed: {reason}")]
    FitFailed { reason: String },
}

impl AnalysisError {
    pub fn option(field: &str, value: impl std::fmt::Display, fix: &str) -> Self {
        AnalysisError::InvalidOption { field: field.into(), value: value.to_string(), fix: fix.into() }
    }
}

/// "1 point", "2 points".
fn points(n: usize) -> String {
    if n == 1 { "1 point".into() } else { format!("{n} points") }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_count_of_points_reads_as_english() {
        let e = |n| AnalysisError::TooFewPoints { what: "FRF curve".into(), n, min: 3, fix: "add frequencies".into() }.to_string();
        assert_eq!(e(1), "FRF curve: 1 point given, at least 3 needed; add frequencies");
        assert_eq!(e(2), "FRF curve: 2 points given, at least 3 needed; add frequencies");
    }
}
