//! What every CSV export shares: a header block of `#` lines saying which
//! rotmod made it, from what, and in which units — the input as rotmod
//! read it, one JSON line, SI (m, s, rad) — and a unit for every number
//! (in each column's name, or a `unit` column where a column holds many
//! quantities). Readers that skip `#` lines (pandas' `comment="#"`,
//! numpy's `loadtxt`, gnuplot) read the table below unchanged.

use serde::Serialize;

/// The header block: what the export is and the input that made it.
pub fn header(what: &str, input: &impl Serialize) -> String {
    let json = serde_json::to_string(input).unwrap_or_default();
    format!(
        "# rotmod {}: {what}\n# units: SI (m, s, rad) unless a column says otherwise\n# input: {json}\n",
        env!("CARGO_PKG_VERSION")
    )
}

/// A number as a CSV cell holds it: −0 as 0 (a sign on zero is rounding's,
/// not a value's; IEEE −0 + 0 is +0).
pub fn cell(v: f64) -> f64 {
    v + 0.0
}

/// The header block of an export with no input (the paper's table).
pub fn header_alone(what: &str) -> String {
    format!("# rotmod {}: {what}\n", env!("CARGO_PKG_VERSION"))
}

/// The SI unit of a number of `rotmod predict`'s output, by its key
/// (`rotating.position.z`, `ins.fixed.attitude.down`, `improvement.peak`):
/// "" for ratios' "1" is written "1"; text and yes/no values have none.
pub fn unit_of(key: &str) -> &'static str {
    let parts: Vec<&str> = key.split('.').collect();
    if parts.iter().any(|p| *p == "improvement" || *p == "shares") {
        return if key.ends_with("dominant") { "" } else { "1" };
    }
    // The quantity is the last part that is not an axis or an index.
    let axis = |p: &&str| {
        matches!(*p, "x" | "y" | "z" | "north" | "east" | "down") || p.parse::<usize>().is_ok()
    };
    match parts.iter().rev().find(|p| !axis(p)).copied().unwrap_or("") {
        "velocity" | "mean_velocity" => "m/s",
        "position" | "horizontal" => "m",
        "attitude" => "rad",
        "residual_bias" => "m/s²",
        "period" | "schuler_period" => "s",
        _ => "",
    }
}

/// One run's curves as `quantity,axis,t (s),value,unit` rows, a header
/// line first: curve i, its times and values, is named `names[i]`
/// (quantity, axis, unit); each curve has its own times.
pub fn curve_rows<'a>(
    names: &[(&str, &str, &str)],
    curves: impl IntoIterator<Item = (&'a [f64], &'a [f64])>,
) -> String {
    use std::fmt::Write;
    let mut text = String::from("quantity,axis,t (s),value,unit\n");
    for ((q, a, unit), (t, v)) in names.iter().zip(curves) {
        for (t, v) in t.iter().zip(v) {
            let _ = writeln!(text, "{q},{a},{t},{},{unit}", cell(*v));
        }
    }
    text
}

/// [`statistics_table`] of components named (quantity, axis, unit): the
/// columns' prefix is "quantity axis".
pub fn named_statistics_table(
    names: &[(&str, &str, &str)],
    t: &[f64],
    value: &dyn Fn(usize, usize, usize) -> f64,
) -> String {
    let names: Vec<(String, &str)> = names
        .iter()
        .map(|(q, a, unit)| (format!("{q} {a}"), *unit))
        .collect();
    statistics_table(&names, t, value)
}

/// The statistics' names in a Monte Carlo table, in column order.
pub const STATISTICS: [&str; 5] = ["mean", "std", "p05", "p95", "envelope"];

/// A Monte Carlo table: one row per time of `t`, and for each component
/// (`names`: its column prefix and unit) a column per statistic of
/// [`STATISTICS`]; `value(c, k, j)` is component c's statistic k at time j.
pub fn statistics_table(
    names: &[(String, &str)],
    t: &[f64],
    value: &dyn Fn(usize, usize, usize) -> f64,
) -> String {
    use std::fmt::Write;
    let mut text = String::from("t (s)");
    for (name, unit) in names {
        for stat in STATISTICS {
            let _ = write!(text, ",{name} {stat} ({unit})");
        }
    }
    text.push('\n');
    for (j, t) in t.iter().enumerate() {
        let _ = write!(text, "{t}");
        for c in 0..names.len() {
            for k in 0..STATISTICS.len() {
                let _ = write!(text, ",{}", cell(value(c, k, j)));
            }
        }
        text.push('\n');
    }
    text
}

/// `table` (a header line, then one line per grid time) with the exact
/// horizontal accuracy at each time appended: CEP50, R95 and 2DRMS (m).
pub fn with_accuracy(table: String, a: &crate::sim::accuracy::Accuracy) -> String {
    use std::fmt::Write;
    let mut out = String::with_capacity(table.len() + 64 * a.cep50.len());
    for (i, line) in table.lines().enumerate() {
        out.push_str(line);
        if i == 0 {
            out.push_str(",horizontal position cep50 (m),horizontal position r95 (m),horizontal position 2drms (m)");
        } else {
            let j = i - 1;
            let _ = write!(out, ",{},{},{}", a.cep50[j], a.r95[j], a.two_drms[j]);
        }
        out.push('\n');
    }
    out
}

/// A comparison row's accuracy columns: the header's, and the row's
/// (exact CEP50 and R95 at T, then the runs' when there are runs).
pub fn accuracy_header(runs: bool) -> &'static str {
    if runs {
        ",cep50 (m),r95 (m),runs cep50 (m),runs r95 (m)"
    } else {
        ",cep50 (m),r95 (m)"
    }
}

pub fn accuracy_cells(a: &crate::sim::compare::RowAccuracy, runs: bool) -> String {
    match (runs, a.runs) {
        (true, Some(r)) => format!(",{},{},{},{}", a.exact.cep50, a.exact.r95, r.cep50, r.r95),
        _ => format!(",{},{}", a.exact.cep50, a.exact.r95),
    }
}
