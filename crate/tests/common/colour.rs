//! Whether a chart's series stay apart for colour-blind readers: each
//! legend colour as a reader with protanopia or deuteranopia sees it
//! (Machado, Oliveira & Fernandes, "A physiologically-based model for
//! simulation of color vision deficiency", IEEE TVCG 2009: their matrices
//! at severity 1, applied to linear sRGB), compared by CIEDE2000 (the
//! `palette` crate's, itself checked against Sharma, Wu & Dalal's test
//! data here). Two series of one chart that share a line style must
//! differ by at least `MIN_DIFFERENCE` for every reader.

use palette::color_difference::Ciede2000;
use palette::white_point::D65;
use palette::{FromColor, Lab, LinSrgb, Srgb};
use rotmod::chart::legend::{Entry, Stroke};

/// The least CIEDE2000 difference between two series of one style.
pub const MIN_DIFFERENCE: f64 = 10.0;

/// How a reader sees: normal vision, protanopia, deuteranopia.
pub const READERS: [(&str, [[f64; 3]; 3]); 3] = [
    (
        "normal vision",
        [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
    ),
    (
        "protanopia",
        [
            [0.152286, 1.052583, -0.204868],
            [0.114503, 0.786281, 0.099216],
            [-0.003882, -0.048116, 1.051998],
        ],
    ),
    (
        "deuteranopia",
        [
            [0.367322, 0.860646, -0.227968],
            [0.280085, 0.672501, 0.047413],
            [-0.011820, 0.042940, 0.968881],
        ],
    ),
];

/// CIE L*a*b* (D65) of an sRGB colour as `reader` sees it.
pub fn seen(c: (u8, u8, u8), reader: &[[f64; 3]; 3]) -> Lab<D65, f64> {
    let lin: LinSrgb<f64> = Srgb::new(c.0, c.1, c.2).into_format::<f64>().into_linear();
    let v = [lin.red, lin.green, lin.blue];
    let m = |i: usize| {
        (0..3)
            .map(|j| reader[i][j] * v[j])
            .sum::<f64>()
            .clamp(0.0, 1.0)
    };
    Lab::from_color(LinSrgb::new(m(0), m(1), m(2)))
}

/// CIEDE2000 between two Lab colours.
pub fn difference(a: Lab<D65, f64>, b: Lab<D65, f64>) -> f64 {
    a.difference(b)
}

/// The closest two series of one style in `legend`, for the reader who
/// sees them closest: (difference, reader, label, label); None with
/// fewer than two of any style.
pub fn closest(legend: &[Entry]) -> Option<(f64, &'static str, String, String)> {
    let mut worst: Option<(f64, &'static str, String, String)> = None;
    for (i, a) in legend.iter().enumerate() {
        for b in &legend[i + 1..] {
            if a.stroke != b.stroke {
                continue;
            }
            for (name, reader) in &READERS {
                let rgb = |e: &Entry| (e.color.0, e.color.1, e.color.2);
                let d = difference(seen(rgb(a), reader), seen(rgb(b), reader));
                if worst.as_ref().is_none_or(|w| d < w.0) {
                    worst = Some((d, name, a.label.clone(), b.label.clone()));
                }
            }
        }
    }
    worst
}

/// Fails naming the chart and the pair when two series of one style in
/// `legend` are closer than `MIN_DIFFERENCE` for any reader.
pub fn assert_distinct(chart: &str, legend: &[Entry]) {
    if let Some((d, reader, a, b)) = closest(legend) {
        assert!(
            d >= MIN_DIFFERENCE,
            "{chart}: \"{a}\" and \"{b}\" differ by {d:.2} (CIEDE2000) for {reader}; at least {MIN_DIFFERENCE} wanted"
        );
    }
}

/// The styles a legend uses, for a test that wants several.
pub fn strokes(legend: &[Entry]) -> Vec<Stroke> {
    let mut out: Vec<Stroke> = Vec::new();
    for e in legend {
        if !out.contains(&e.stroke) {
            out.push(e.stroke);
        }
    }
    out
}
