//! PNG plots of the experiments (plotters, text drawn with a system TrueType font), shared by
//! `twinctl` (the robot experiments) and `cloud-analytics` (the model experiments).

use std::path::{Path, PathBuf};

use plotters::prelude::*;

/// Why a plot could not be written.
#[derive(Debug, thiserror::Error)]
pub enum PlotError {
    /// No usable font.
    #[error("{0}")]
    Font(String),
    /// Nothing to draw.
    #[error("nothing to plot in {}", .0.display())]
    Empty(PathBuf),
    /// Drawing or writing failed.
    #[error("writing {}: {message}", path.display())]
    Draw {
        /// The PNG.
        path: PathBuf,
        /// What failed.
        message: String,
    },
}

fn draw_err(path: &Path) -> impl Fn(&dyn std::fmt::Display) -> PlotError + '_ {
    move |e| PlotError::Draw {
        path: path.to_owned(),
        message: e.to_string(),
    }
}

/// Where the font is looked for (Debian's `fonts-dejavu-core`, installed by `.ci/run`).
const FONTS: [&str; 3] = [
    "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/TTF/DejaVuSans.ttf",
];

fn register_font() -> Result<(), PlotError> {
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
    .map_err(PlotError::Font)
}

/// A histogram of `values` (as densities) per labelled series, side by side in one PNG.
pub fn histograms(
    out: &Path,
    title: &str,
    x_label: &str,
    series: &[(&str, &[f64])],
    bins: usize,
) -> Result<(), PlotError> {
    register_font()?;
    let e = draw_err(out);
    let max = series
        .iter()
        .flat_map(|(_, v)| v.iter().copied())
        .fold(0.0_f64, f64::max)
        .max(1e-9);
    let width = max / bins as f64;
    let root = BitMapBackend::new(out, (1000, 420)).into_drawing_area();
    root.fill(&WHITE).map_err(|x| e(&x))?;
    let (title_area, body) = root.split_vertically(40);
    title_area
        .titled(title, ("sans-serif", 22))
        .map_err(|x| e(&x))?;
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
            .build_cartesian_2d(0.0..max, 0.0..top)
            .map_err(|x| e(&x))?;
        chart
            .configure_mesh()
            .x_desc(x_label)
            .y_desc("fraction of samples")
            .label_style(("sans-serif", 13))
            .draw()
            .map_err(|x| e(&x))?;
        chart
            .draw_series(dens.iter().enumerate().map(|(i, d)| {
                let x0 = i as f64 * width;
                Rectangle::new([(x0, 0.0), (x0 + width, *d)], BLUE.mix(0.6).filled())
            }))
            .map_err(|x| e(&x))?;
    }
    root.present().map_err(|x| e(&x))?;
    Ok(())
}

/// Curves `(x, y)` per labelled series in one chart (the axes span the data and zero).
pub fn lines(
    out: &Path,
    title: &str,
    x_label: &str,
    y_label: &str,
    series: &[(&str, &[(f64, f64)])],
) -> Result<(), PlotError> {
    register_font()?;
    let e = draw_err(out);
    let (mut t0, mut t1, mut y0, mut y1) = (0.0_f64, 1e-9_f64, 0.0_f64, 1e-9_f64);
    for (_, s) in series {
        for (t, y) in *s {
            t0 = t0.min(*t);
            t1 = t1.max(*t);
            y0 = y0.min(*y);
            y1 = y1.max(*y);
        }
    }
    if series.iter().all(|(_, s)| s.is_empty()) {
        return Err(PlotError::Empty(out.to_owned()));
    }
    let root = BitMapBackend::new(out, (1000, 420)).into_drawing_area();
    root.fill(&WHITE).map_err(|x| e(&x))?;
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 22))
        .margin(10)
        .x_label_area_size(35)
        .y_label_area_size(60)
        .build_cartesian_2d(t0..t1, y0 - 0.05 * (y1 - y0)..y1 + 0.1 * (y1 - y0))
        .map_err(|x| e(&x))?;
    chart
        .configure_mesh()
        .x_desc(x_label)
        .y_desc(y_label)
        .label_style(("sans-serif", 13))
        .draw()
        .map_err(|x| e(&x))?;
    let colors = [BLUE, RED, GREEN, MAGENTA, BLACK, CYAN];
    for (i, (label, s)) in series.iter().enumerate() {
        let c = colors[i % colors.len()];
        chart
            .draw_series(LineSeries::new(s.iter().copied(), c))
            .map_err(|x| e(&x))?
            .label(*label)
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], c));
    }
    chart
        .configure_series_labels()
        .label_font(("sans-serif", 14))
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .draw()
        .map_err(|x| e(&x))?;
    root.present().map_err(|x| e(&x))?;
    Ok(())
}
