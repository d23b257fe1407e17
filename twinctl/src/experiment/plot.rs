//! PNG plots of the experiments (plotters, text drawn with a system TrueType font).

use std::path::Path;

use anyhow::{bail, Context};
use plotters::prelude::*;

/// Where the font is looked for (Debian's `fonts-dejavu-core`, installed by `.ci/run`).
const FONTS: [&str; 3] = [
    "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/TTF/DejaVuSans.ttf",
];

fn register_font() -> anyhow::Result<()> {
    static ONCE: std::sync::OnceLock<Result<(), String>> = std::sync::OnceLock::new();
    ONCE.get_or_init(|| {
        let path = FONTS
            .iter()
            .find(|p| Path::new(p).exists())
            .ok_or_else(|| format!("no TrueType font for the plots; looked for {FONTS:?} (Debian: apt-get install fonts-dejavu-core)"))?;
        let bytes = std::fs::read(path).map_err(|e| format!("{path}: {e}"))?;
        let bytes: &'static [u8] = Box::leak(bytes.into_boxed_slice());
        plotters::style::register_font("sans-serif", FontStyle::Normal, bytes)
            .map_err(|_| format!("{path} is not a usable TrueType font"))
    })
    .clone()
    .map_err(anyhow::Error::msg)
}

/// A histogram of `values` (as densities) per labelled series, side by side in one PNG.
pub fn histograms(
    out: &Path,
    title: &str,
    x_label: &str,
    series: &[(&str, &[f64])],
    bins: usize,
) -> anyhow::Result<()> {
    register_font()?;
    let max = series
        .iter()
        .flat_map(|(_, v)| v.iter().copied())
        .fold(0.0_f64, f64::max)
        .max(1e-9);
    let width = max / bins as f64;
    let root = BitMapBackend::new(out, (1000, 420)).into_drawing_area();
    root.fill(&WHITE)?;
    let (title_area, body) = root.split_vertically(40);
    title_area.titled(title, ("sans-serif", 22))?;
    let panels = body.split_evenly((1, series.len().max(1)));
    for ((label, values), panel) in series.iter().zip(panels.iter()) {
        let mut counts = vec![0usize; bins];
        for v in *values {
            let b = ((v / width) as usize).min(bins - 1);
            counts[b] += 1;
        }
        let n = values.len().max(1) as f64;
        let dens: Vec<f64> = counts.iter().map(|c| *c as f64 / n).collect();
        let top = dens.iter().copied().fold(0.0, f64::max).max(1e-9) * 1.1;
        let mut chart = ChartBuilder::on(panel)
            .caption(
                format!("{label} (n = {})", values.len()),
                ("sans-serif", 18),
            )
            .margin(10)
            .x_label_area_size(35)
            .y_label_area_size(50)
            .build_cartesian_2d(0.0..max, 0.0..top)?;
        chart
            .configure_mesh()
            .x_desc(x_label)
            .y_desc("fraction of samples")
            .label_style(("sans-serif", 13))
            .draw()?;
        chart.draw_series(dens.iter().enumerate().map(|(i, d)| {
            let x0 = i as f64 * width;
            Rectangle::new([(x0, 0.0), (x0 + width, *d)], BLUE.mix(0.6).filled())
        }))?;
    }
    root.present()
        .with_context(|| format!("writing {}", out.display()))?;
    Ok(())
}

/// Time series `(t, y)` per labelled series in one chart.
pub fn lines(
    out: &Path,
    title: &str,
    y_label: &str,
    series: &[(&str, &[(f64, f64)])],
) -> anyhow::Result<()> {
    register_font()?;
    let (mut t1, mut y1) = (1e-9_f64, 1e-9_f64);
    for (_, s) in series {
        for (t, y) in *s {
            t1 = t1.max(*t);
            y1 = y1.max(*y);
        }
    }
    if series.iter().all(|(_, s)| s.is_empty()) {
        bail!("nothing to plot in {}", out.display());
    }
    let root = BitMapBackend::new(out, (1000, 420)).into_drawing_area();
    root.fill(&WHITE)?;
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 22))
        .margin(10)
        .x_label_area_size(35)
        .y_label_area_size(60)
        .build_cartesian_2d(0.0..t1, 0.0..y1 * 1.1)?;
    chart
        .configure_mesh()
        .x_desc("time, s")
        .y_desc(y_label)
        .label_style(("sans-serif", 13))
        .draw()?;
    let colors = [BLUE, RED, GREEN, MAGENTA];
    for (i, (label, s)) in series.iter().enumerate() {
        let c = colors[i % colors.len()];
        chart
            .draw_series(LineSeries::new(s.iter().copied(), c))?
            .label(*label)
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], c));
    }
    chart
        .configure_series_labels()
        .label_font(("sans-serif", 14))
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .draw()?;
    root.present()
        .with_context(|| format!("writing {}", out.display()))?;
    Ok(())
}
