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
