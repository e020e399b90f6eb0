//! One-sided power spectrum of a sampled signal and its peaks.
//!
//! Scaling: a sinusoid of amplitude A that falls on a bin shows power A^2/2
//! there. With the rectangular window the powers sum to the signal's mean
//! square (Parseval); the Hann window is amplitude-corrected (a bin-centred
//! sinusoid still shows A^2/2) and leaks less, which peak finding prefers.

use realfft::RealFftPlanner;

use crate::model::error::ModelError;

/// Window applied before the transform.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Window {
    /// No window: exact Parseval.
    Rectangular,
    /// Hann window, amplitude-corrected.
    Hann,
}

/// A one-sided power spectrum.
#[derive(Clone, Debug, PartialEq)]
pub struct Spectrum {
    /// Bin spacing [Hz].
    pub resolution: f64,
    /// Power per bin, bins 0 ..= n/2 [signal unit^2].
    pub power: Vec<f64>,
    /// The window used.
    pub window: Window,
    /// The windowed samples, kept to refine peaks between bins.
    windowed: Vec<f64>,
    /// Power scale: one-sided factor excluded, 1 / (sum of weights)^2.
    scale: f64,
}

/// A spectral peak located between bins.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct Peak {
    /// Interpolated frequency [Hz].
    pub frequency: f64,
    /// Power of the peak bin [signal unit^2].
    pub power: f64,
}

impl Spectrum {
    /// Frequency of bin `k` [Hz].
    pub fn frequency(&self, k: usize) -> f64 {
        k as f64 * self.resolution
    }

    /// Local maxima with power at least `min_relative` times the largest,
    /// strongest first. Each is located between bins by maximising the
    /// windowed signal's continuous Fourier transform over the neighbouring
    /// bins (golden-section search): unbiased for a tone, and for a decaying
    /// tone, whose envelope's transform peaks at zero offset.
    pub fn peaks(&self, min_relative: f64) -> Vec<Peak> {
        let p = &self.power;
        let largest = p.iter().copied().fold(0.0, f64::max);
        if largest <= 0.0 || p.len() < 3 {
            return Vec::new();
        }
        let mut peaks: Vec<Peak> = (1..p.len() - 1)
            .filter(|&k| p[k] > p[k - 1] && p[k] >= p[k + 1] && p[k] >= min_relative * largest)
            .map(|k| self.refine(k as f64))
            .collect();
        peaks.sort_by(|x, y| y.power.total_cmp(&x.power));
        peaks
    }
}

impl Spectrum {
    /// One-sided power at a fractional bin `bin` from the windowed samples.
    fn power_at(&self, bin: f64) -> f64 {
        let n = self.windowed.len() as f64;
        let step = num_complex::Complex64::from_polar(1.0, -std::f64::consts::TAU * bin / n);
        let mut phasor = num_complex::Complex64::new(1.0, 0.0);
        let mut sum = num_complex::Complex64::new(0.0, 0.0);
        for (i, x) in self.windowed.iter().enumerate() {
            sum += phasor * *x;
            phasor *= step;
            if i % 64 == 63 {
                // Renormalise: the recurrence drifts by rounding.
                phasor /= phasor.norm();
            }
        }
        2.0 * sum.norm_sqr() * self.scale
    }

    /// The peak near bin `k`, refined by golden-section search over [k-1, k+1].
    fn refine(&self, k: f64) -> Peak {
        let ratio = 0.5 * (5f64.sqrt() - 1.0);
        let (mut lo, mut hi) = (k - 1.0, k + 1.0);
        let mut x1 = hi - ratio * (hi - lo);
        let mut x2 = lo + ratio * (hi - lo);
        let (mut p1, mut p2) = (self.power_at(x1), self.power_at(x2));
        for _ in 0..48 {
            if p1 > p2 {
                hi = x2;
                x2 = x1;
                p2 = p1;
                x1 = hi - ratio * (hi - lo);
                p1 = self.power_at(x1);
            } else {
                lo = x1;
                x1 = x2;
                p1 = p2;
                x2 = lo + ratio * (hi - lo);
                p2 = self.power_at(x2);
            }
        }
        let bin = 0.5 * (lo + hi);
        Peak {
            frequency: bin * self.resolution,
            power: p1.max(p2),
        }
    }
}

/// Power spectrum of `samples` taken every `dt` seconds.
pub fn power_spectrum(samples: &[f64], dt: f64, window: Window) -> Result<Spectrum, ModelError> {
    let n = samples.len();
    if n < 2 {
        return Err(ModelError::InvalidRequest(format!(
            "a spectrum needs at least 2 samples, got {n}"
        )));
    }
    if !(dt > 0.0 && dt.is_finite()) {
        return Err(ModelError::InvalidRequest(format!(
            "sample interval dt = {dt} s must be positive and finite"
        )));
    }
    let weights: Vec<f64> = match window {
        Window::Rectangular => vec![1.0; n],
        Window::Hann => (0..n)
            .map(|i| 0.5 - 0.5 * (std::f64::consts::TAU * i as f64 / n as f64).cos())
            .collect(),
    };
    let gain: f64 = weights.iter().sum();
    let windowed: Vec<f64> = samples.iter().zip(&weights).map(|(x, w)| x * w).collect();
    let mut input = windowed.clone();
    let fft = RealFftPlanner::<f64>::new().plan_fft_forward(n);
    let mut output = fft.make_output_vec();
    fft.process(&mut input, &mut output)
        .map_err(|e| ModelError::InvalidRequest(format!("FFT failed: {e}")))?;
    let scale = 1.0 / (gain * gain);
    let power = output
        .iter()
        .enumerate()
        .map(|(k, c)| {
            // Bins 0 and (for even n) n/2 have no mirror image.
            let one_sided = if k == 0 || (n % 2 == 0 && k == n / 2) {
                1.0
            } else {
                2.0
            };
            one_sided * c.norm_sqr() * scale
        })
        .collect();
    Ok(Spectrum {
        resolution: 1.0 / (n as f64 * dt),
        power,
        window,
        windowed,
        scale,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tone(n: usize, dt: f64, amplitude: f64, frequency: f64) -> Vec<f64> {
        (0..n)
            .map(|i| amplitude * (std::f64::consts::TAU * frequency * i as f64 * dt + 0.3).sin())
            .collect()
    }

    #[test]
    fn bin_centred_sinusoid_shows_half_amplitude_squared() {
        for window in [Window::Rectangular, Window::Hann] {
            let s = power_spectrum(&tone(1000, 1e-3, 3.0, 50.0), 1e-3, window).unwrap();
            let k = (50.0 / s.resolution).round() as usize;
            assert!((s.power[k] - 4.5).abs() < 1e-9, "{window:?} {}", s.power[k]);
        }
    }

    #[test]
    fn parseval_holds_for_the_rectangular_window() {
        let samples: Vec<f64> = (0..999)
            .map(|i| ((i * 7919) % 1013) as f64 / 1013.0 - 0.4)
            .collect();
        let mean_square = samples.iter().map(|x| x * x).sum::<f64>() / samples.len() as f64;
        let s = power_spectrum(&samples, 1e-3, Window::Rectangular).unwrap();
        let total: f64 = s.power.iter().sum();
        assert!(
            (total - mean_square).abs() < 1e-12 * mean_square,
            "{total} {mean_square}"
        );
    }

    #[test]
    fn peak_interpolation_finds_an_off_bin_tone() {
        // 10 s at 1 kHz: 0.1 Hz bins; 4.301 Hz lies 0.01 Hz off a bin.
        let samples = tone(10_000, 1e-3, 1.0, 4.301);
        let s = power_spectrum(&samples, 1e-3, Window::Hann).unwrap();
        let peak = s.peaks(0.5)[0];
        assert!((peak.frequency - 4.301).abs() < 1e-4, "{}", peak.frequency);
        // The refined power is the tone's A^2/2 even between bins.
        assert!((peak.power - 0.5).abs() < 1e-3, "{}", peak.power);
    }
}
