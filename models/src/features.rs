//! Feature vectors of a window of one signal (a motor's current, voltage or speed): time-domain
//! statistics and the spectrum's band energies (FFT by `rustfft`), the inputs of the fault
//! classifiers; [`drive_window_features`] is the whole vector of a window of drive telemetry,
//! computed the same way by the data-set collector and by the twin's online diagnosis.

use protocol::messages::telemetry::{DriveState, MotorState};
use rustfft::num_complex::Complex;
use rustfft::FftPlanner;

/// Drive samples per diagnosis window (1.28 s at 50 Hz).
pub const DRIVE_WINDOW_SAMPLES: usize = 64;

/// The names of [`drive_window_features`]' outputs: per motor (`m0`..`m3`) and signal
/// (`current`, `voltage`, `speed`), the [`feature_names`].
#[must_use]
pub fn drive_feature_names() -> Vec<String> {
    let mut c = Vec::new();
    for m in 0..4 {
        for s in ["current", "voltage", "speed"] {
            c.extend(feature_names(&format!("m{m}_{s}")));
        }
    }
    c
}

/// Signals per motor in a raw drive window: current (A), voltage (V), wheel speed (rad/s).
pub const DRIVE_SIGNALS: usize = 3;

/// Motors in a raw drive window.
pub const DRIVE_MOTORS: usize = 4;

/// The raw window of drive telemetry as the data sets keep it: `f32` values, motor by motor
/// (`front_left`, `rear_left`, `front_right`, `rear_right`), per motor its current, voltage
/// and wheel speed series (`DRIVE_MOTORS x DRIVE_SIGNALS x samples`; a missing motor reads
/// zero).
#[must_use]
pub fn drive_raw_window<'a, I>(window: &I) -> Vec<f32>
where
    I: Iterator<Item = &'a DriveState> + Clone,
{
    let mut out = Vec::new();
    for m in 0..DRIVE_MOTORS {
        let signals: [fn(&MotorState) -> f64; DRIVE_SIGNALS] =
            [|s| s.current_a, |s| s.voltage_v, |s| s.wheel_speed_rad_s];
        for f in signals {
            out.extend(
                window
                    .clone()
                    .map(|s| s.motors.get(m).map_or(0.0, f) as f32),
            );
        }
    }
    out
}

/// The features of a raw drive window ([`drive_raw_window`]'s layout, `samples` per series):
/// [`window_features`] of every motor's current, voltage and wheel speed.
#[must_use]
pub fn drive_raw_features(raw: &[f32], samples: usize) -> Vec<f64> {
    let mut out = Vec::with_capacity(DRIVE_MOTORS * DRIVE_SIGNALS * 15);
    for series in raw
        .chunks(samples.max(1))
        .take(DRIVE_MOTORS * DRIVE_SIGNALS)
    {
        let x: Vec<f64> = series.iter().map(|v| f64::from(*v)).collect();
        out.extend(window_features(&x));
    }
    out
}

/// The features of a window of drive telemetry: [`window_features`] of every motor's current,
/// voltage and wheel speed (a missing motor reads zero), computed from the window as the data
/// sets keep it ([`drive_raw_window`]), so the twin and the data sets compute the same.
#[must_use]
pub fn drive_window_features<'a, I>(window: &I) -> Vec<f64>
where
    I: Iterator<Item = &'a DriveState> + Clone,
{
    let samples = window.clone().count();
    drive_raw_features(&drive_raw_window(window), samples)
}

/// Frequency bands of the spectrum features, as fractions of the Nyquist frequency.
pub const BANDS: [(f64, f64); 6] = [
    (0.0, 0.05),
    (0.05, 0.15),
    (0.15, 0.3),
    (0.3, 0.5),
    (0.5, 0.75),
    (0.75, 1.0),
];

/// The names of [`window_features`]' outputs, in order.
#[must_use]
pub fn feature_names(signal: &str) -> Vec<String> {
    let mut v: Vec<String> = [
        "mean",
        "std",
        "rms",
        "peak",
        "crest",
        "skewness",
        "kurtosis",
        "zero_frac",
    ]
    .iter()
    .map(|f| format!("{signal}_{f}"))
    .collect();
    for (i, _) in BANDS.iter().enumerate() {
        v.push(format!("{signal}_band{i}"));
    }
    v.push(format!("{signal}_peak_freq"));
    v
}

/// Time and frequency features of one window of samples: mean, standard deviation, RMS,
/// peak, crest factor, skewness, kurtosis, the fraction of exact zeros (a dead sensor), the
/// relative energy of the mean-removed spectrum in each of [`BANDS`], and the strongest
/// frequency (fraction of Nyquist).
#[must_use]
pub fn window_features(x: &[f64]) -> Vec<f64> {
    let n = x.len().max(1) as f64;
    let mean = x.iter().sum::<f64>() / n;
    let var = x.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / n;
    let std = var.sqrt();
    let rms = (x.iter().map(|v| v * v).sum::<f64>() / n).sqrt();
    let peak = x.iter().map(|v| v.abs()).fold(0.0, f64::max);
    let crest = if rms > 0.0 { peak / rms } else { 0.0 };
    let (skew, kurt) = if std > 1e-12 {
        (
            x.iter().map(|v| ((v - mean) / std).powi(3)).sum::<f64>() / n,
            x.iter().map(|v| ((v - mean) / std).powi(4)).sum::<f64>() / n,
        )
    } else {
        (0.0, 0.0)
    };
    let zeros = x.iter().filter(|v| **v == 0.0).count() as f64 / n;
    let mut out = vec![mean, std, rms, peak, crest, skew, kurt, zeros];
    // Spectrum of the mean-removed window (Hann window against leakage).
    let len = x.len();
    let mut buf: Vec<Complex<f64>> = x
        .iter()
        .enumerate()
        .map(|(i, v)| {
            let w = 0.5 - 0.5 * (std::f64::consts::TAU * i as f64 / len.max(2) as f64).cos();
            Complex::new((v - mean) * w, 0.0)
        })
        .collect();
    if len >= 4 {
        FftPlanner::new().plan_fft_forward(len).process(&mut buf);
    }
    let half = len / 2;
    let power: Vec<f64> = buf
        .iter()
        .take(half.max(1))
        .map(Complex::norm_sqr)
        .collect();
    let total: f64 = power.iter().skip(1).sum::<f64>().max(1e-300);
    for (lo, hi) in BANDS {
        let e: f64 = power
            .iter()
            .enumerate()
            .skip(1)
            .filter(|(k, _)| {
                let f = *k as f64 / half.max(1) as f64;
                f >= lo && f < hi
            })
            .map(|(_, p)| p)
            .sum();
        out.push(if len >= 4 { e / total } else { 0.0 });
    }
    let peak_bin = power
        .iter()
        .enumerate()
        .skip(1)
        .max_by(|a, b| a.1.total_cmp(b.1))
        .map_or(0, |(k, _)| k);
    out.push(peak_bin as f64 / half.max(1) as f64);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_sine_has_its_energy_in_its_band_and_names_match() {
        // 64 samples, a sine at 0.25 of Nyquist.
        let x: Vec<f64> = (0..64)
            .map(|i| 1.0 + (std::f64::consts::PI * 0.25 * f64::from(i)).sin())
            .collect();
        let f = window_features(&x);
        assert_eq!(f.len(), feature_names("i").len());
        assert!((f[0] - 1.0).abs() < 0.05, "mean {}", f[0]);
        assert!(
            (f[1] - std::f64::consts::FRAC_1_SQRT_2).abs() < 0.05,
            "std {}",
            f[1]
        );
        assert!(f[8 + 2] > 0.9, "band 2 (0.15-0.3): {:?}", &f[8..14]);
        assert!((f[14] - 0.25).abs() < 0.04, "peak freq {}", f[14]);
        let dead = window_features(&[0.0; 32]);
        assert!((dead[7] - 1.0).abs() < 1e-12);
    }
}
