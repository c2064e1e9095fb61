//! `rotmod`: the command line over the library. SI units in and out.
//!
//! Exit status: 0 on success (also when the reader of the output closes the
//! pipe early), 2 for input that cannot be used (one line on stderr naming
//! the field, the value and what is allowed), 1 if the output cannot be
//! written.

// The CLI is native (threads, a terminal, signals); the WASM build is the
// page's library, so for wasm32 this binary is empty.
#![cfg_attr(target_arch = "wasm32", no_main)]
#![cfg(not(target_arch = "wasm32"))]

use std::io::{Read, Write};
use std::process::ExitCode;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;

use clap::{Parser, Subcommand, ValueEnum};
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use rotmod::models::open_loop::table2;
use rotmod::navigation::sweep::{self, SweepAxis};
use rotmod::sim::Control;

#[derive(Parser)]
#[command(
    name = "rotmod",
    version,
    about = "Rotation modulation of accelerometer errors in an INS"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Predict V(T), S(T) from a scenario JSON (SI units), fixed and rotating.
    Predict {
        /// Scenario file, or - for standard input.
        #[arg(default_value = "-", value_name = "FILE|-")]
        file: String,
        #[arg(long, value_enum, default_value_t = PredictFormat::Json)]
        format: PredictFormat,
    },
    /// Simulate at sensor rate: a scenario plus its "simulation" object (SI).
    Simulate {
        /// Scenario file, or - for standard input.
        #[arg(default_value = "-", value_name = "FILE|-")]
        file: String,
        #[arg(long, value_enum, default_value_t = SimulateFormat::Json)]
        format: SimulateFormat,
        /// Threads the Monte Carlo runs (or compared schemes) are shared
        /// over; the numbers are the same whatever the count. Default: every core.
        #[arg(long, value_name = "N", value_parser = clap::value_parser!(u16).range(1..=1024))]
        threads: Option<u16>,
    },
    /// Size it: the largest bias, the smallest rotation rate and the longest
    /// mission time meeting a budget (a scenario plus its "requirement"; on
    /// the INS model, for the scheme of "simulation": {"rotation": …}).
    Size {
        /// Scenario file, or - for standard input.
        #[arg(default_value = "-", value_name = "FILE|-")]
        file: String,
        /// Instead, every preset scheme against the budget (INS model): its
        /// peaks, whether it meets it, its longest mission, its band of rates.
        #[arg(long)]
        schemes: bool,
    },
    /// Horizontal errors at T over a grid of rotation rates and mission times.
    Sweep {
        /// Scenario file, or - for standard input.
        #[arg(default_value = "-", value_name = "FILE|-")]
        file: String,
        /// Rates (rad/s): start:end:count, log-spaced (append :lin for linear).
        #[arg(long, value_name = "A:B:N", allow_hyphen_values = true)]
        omega: String,
        /// Mission times (s): start:end:count, linear (append :log for log).
        #[arg(long, value_name = "A:B:N", allow_hyphen_values = true)]
        duration: String,
        #[arg(long, value_enum, default_value_t = SweepFormat::Csv)]
        format: SweepFormat,
        /// Threads the INS model's rates are shared over (the numbers the
        /// same whatever the count). Default: every core.
        #[arg(long, value_name = "N", value_parser = clap::value_parser!(u16).range(1..=1024))]
        threads: Option<u16>,
    },
    /// The preset rotation schemes as JSON: each as "simulation.rotation"
    /// takes it (or name one: {"preset": "<id>"}), with its source and what
    /// its cycle cancels.
    Schemes {
        /// The rate (rad/s) of the continuous and reversing presets.
        #[arg(
            long,
            value_name = "RAD/S",
            default_value_t = 0.63,
            allow_hyphen_values = true
        )]
        rate: f64,
    },
    /// The paper's Table 2 beside the exact values.
    Table2 {
        #[arg(long, value_enum, default_value_t = Table2Format::Text)]
        format: Table2Format,
    },
}

#[derive(Clone, Copy, PartialEq, ValueEnum)]
enum PredictFormat {
    Json,
    Csv,
}

#[derive(Clone, Copy, PartialEq, ValueEnum)]
enum SimulateFormat {
    Json,
    Csv,
}

#[derive(Clone, Copy, PartialEq, ValueEnum)]
enum SweepFormat {
    Csv,
    Json,
}

#[derive(Clone, Copy, PartialEq, ValueEnum)]
enum Table2Format {
    Text,
    Json,
    Csv,
}

/// Why the command failed, and so its exit status.
enum Failure {
    Input(String),
    Output(std::io::Error),
    Interrupted,
}

/// A long command's progress bar on stderr (drawn only when stderr is a
/// terminal), and Ctrl-C's way in: the work is told to stop at its next
/// report, and the command ends without output.
struct Progress<'a> {
    bar: ProgressBar,
    stop: &'a AtomicBool,
}

impl<'a> Progress<'a> {
    fn new(what: &str, stop: &'a AtomicBool) -> Progress<'a> {
        let bar = ProgressBar::with_draw_target(Some(1000), ProgressDrawTarget::stderr());
        bar.set_style(
            ProgressStyle::with_template("{msg} {wide_bar} {percent:>3}% {elapsed} (ETA {eta})")
                .expect("a valid template"),
        );
        bar.set_message(what.to_string());
        Progress { bar, stop }
    }

    /// (samples or steps done, in all) from the library.
    fn report(&self, done: f64, total: f64) -> Control {
        if total.is_finite() && total > 0.0 {
            self.bar
                .set_position((1000.0 * done / total).clamp(0.0, 1000.0) as u64);
        }
        if self.stop.load(Ordering::Relaxed) {
            Control::Cancel
        } else {
            Control::Continue
        }
    }
}

impl Drop for Progress<'_> {
    fn drop(&mut self) {
        self.bar.finish_and_clear();
    }
}

/// How long `steps` integration steps take on `threads` threads, in words,
/// at this CLI's measured speed on a slow two-core machine (docs/performance.md):
/// before a run, so that a 1.5-hour job says so; the bar's
/// own ETA takes over once it runs.
fn estimate(steps: u64, ins: bool, threads: usize) -> String {
    let per_thread = if ins { 5e6 } else { 1.5e7 };
    words(steps as f64 / (per_thread * threads.max(1) as f64))
}

/// Seconds an exact-path sample of the INS sizing's rate scan takes, as
/// `estimate`'s speeds were measured (the scan's work is
/// `models::ins::sizing::scan_samples`).
const SIZING_SAMPLE_SECONDS: f64 = 1.6e-7;

/// A duration `t` (s) in words, as the estimates say it.
fn words(t: f64) -> String {
    match t {
        t if t < 1.0 => "a second".to_string(),
        t if t < 90.0 => format!("{t:.0} s"),
        t if t < 5400.0 => format!("{:.1} min", t / 60.0),
        t => format!("{:.1} h", t / 3600.0),
    }
}

/// The library's error as the command's: a cancellation is Ctrl-C's.
fn input(e: rotmod::Error) -> Failure {
    match e {
        rotmod::Error::Cancelled => Failure::Interrupted,
        e => Failure::Input(e.to_string()),
    }
}

/// The input text, read up to one byte past the parser's cap (which then
/// refuses it by its size, without holding a huge file).
fn read_input(file: &str) -> Result<String, Failure> {
    let cap = rotmod::input::MAX_INPUT_BYTES as u64 + 1;
    let mut bytes = Vec::new();
    let read = if file == "-" {
        std::io::stdin().take(cap).read_to_end(&mut bytes)
    } else {
        std::fs::File::open(file).and_then(|f| f.take(cap).read_to_end(&mut bytes))
    };
    let cannot = |e: String| {
        Failure::Input(format!(
            "{}: cannot read: {e}",
            rotmod::error::printable(file, 120)
        ))
    };
    read.map_err(|e| cannot(e.to_string()))?;
    if bytes.len() as u64 == cap {
        return Err(Failure::Input(format!(
            "(root): the input is over {} bytes; allowed: at most {} bytes",
            cap - 1,
            cap - 1
        )));
    }
    String::from_utf8(bytes).map_err(|e| {
        cannot(format!(
            "not UTF-8 text (at byte {})",
            e.utf8_error().valid_up_to()
        ))
    })
}

fn json<T: serde::Serialize>(value: &T) -> String {
    // Our types hold only finite numbers, strings and options: this cannot fail.
    serde_json::to_string_pretty(value).expect("serialisable")
}

fn run(cli: Cli, stop: &Arc<AtomicBool>) -> Result<String, Failure> {
    match cli.command {
        Command::Predict { file, format } => {
            let text = read_input(&file)?;
            let c = rotmod::input::parse_calculation(&text).map_err(input)?;
            let p = rotmod::navigation::predict::predict(&c);
            Ok(match format {
                PredictFormat::Json => json(&p) + "\n",
                PredictFormat::Csv => rotmod::navigation::predict::csv(&p, &c),
            })
        }
        Command::Simulate {
            file,
            format,
            threads,
        } => {
            let text = read_input(&file)?;
            let (scenario, sim, ins) = rotmod::input::parse_simulate(&text).map_err(input)?;
            let threads = threads.map_or_else(rotmod::sim::parallel::available, usize::from);
            let on = rotmod::navigation::simulation::On::of(ins.as_ref());
            let plan = rotmod::navigation::simulation::plan(&scenario, on, &sim).map_err(input)?;
            let work = sim.work_of(&plan, on.is_ins());
            let steps = work.run.saturating_add(if sim.compare.is_empty() {
                0
            } else {
                work.compare
            });
            let bar = Progress::new(
                &format!(
                    "simulate (estimated {})",
                    estimate(steps, on.is_ins(), threads)
                ),
                stop,
            );
            let mut progress = |done, total| bar.report(done, total);
            let out = rotmod::navigation::simulation::simulate(
                &scenario,
                on,
                &sim,
                threads,
                &mut progress,
            )
            .map_err(input)?;
            Ok(match format {
                SimulateFormat::Csv => out.csv(&scenario, on, &sim).map_err(input)?,
                SimulateFormat::Json => json(&out) + "\n",
            })
        }
        Command::Size { file, schemes } => {
            let text = read_input(&file)?;
            let rotmod::input::Sizing {
                scenario,
                requirement: req,
                ins,
                scheme,
                noise,
            } = rotmod::input::parse_size(&text).map_err(input)?;
            Ok(match ins {
                Some(i) if schemes => {
                    let bar = Progress::new("schemes", stop);
                    let mut progress = |done, total| bar.report(done, total);
                    json(
                        &rotmod::models::ins::sizing::verdicts(&scenario, &i, &req, &mut progress)
                            .map_err(input)?,
                    )
                }
                None if schemes => {
                    return Err(Failure::Input(
                        "ins: --schemes compares the schemes on the INS model; add an `ins` object"
                            .into(),
                    ))
                }
                Some(i) => {
                    let samples = rotmod::models::ins::sizing::scan_samples(
                        &scenario,
                        &i,
                        &req,
                        scheme.as_ref(),
                    )
                    .map_err(input)?;
                    let label = if samples * SIZING_SAMPLE_SECONDS >= 5.0 {
                        format!(
                            "size (estimated {})",
                            words(samples * SIZING_SAMPLE_SECONDS)
                        )
                    } else {
                        "size".to_string()
                    };
                    let bar = Progress::new(&label, stop);
                    let mut progress = |done, total| bar.report(done, total);
                    json(
                        &rotmod::models::ins::sizing::size_noisy(
                            &scenario,
                            &i,
                            &req,
                            scheme.as_ref(),
                            noise.as_ref(),
                            rotmod::models::ins::sizing::Rates::Scanned,
                            &mut progress,
                        )
                        .map_err(input)?,
                    )
                }
                None => json(&rotmod::models::open_loop::sizing::size(&scenario, &req)),
            } + "\n")
        }
        Command::Sweep {
            file,
            omega,
            duration,
            format,
            threads,
        } => {
            let omega = SweepAxis::omega("--omega", &omega).map_err(input)?;
            let duration = SweepAxis::duration("--duration", &duration).map_err(input)?;
            let text = read_input(&file)?;
            let (scenario, ins) = rotmod::input::parse_predict(&text).map_err(input)?;
            let threads = threads.map_or_else(rotmod::sim::parallel::available, usize::from);
            let bar = Progress::new("sweep", stop);
            let sw = match &ins {
                Some(i) => sweep::sweep_ins_on(
                    &scenario,
                    i,
                    &omega,
                    &duration,
                    threads,
                    &mut |done, total| bar.report(done, total),
                ),
                None => sweep::sweep(&scenario, &omega, &duration),
            }
            .map_err(input)?;
            drop(bar);
            Ok(match format {
                SweepFormat::Json => json(&sw) + "\n",
                SweepFormat::Csv => match &ins {
                    Some(i) => sweep::csv_ins(&sw, &scenario, i),
                    None => sweep::csv(&sw, &scenario),
                },
            })
        }
        Command::Schemes { rate } => {
            let ok = rate.is_finite()
                && (rate == 0.0
                    || (rotmod::scheme::MIN_RATE..=rotmod::scheme::MAX_RATE).contains(&rate.abs()));
            if !ok {
                return Err(Failure::Input(format!(
                    "--rate: {rate} is out of range; allowed: 0, or 1e-6 ≤ |value| ≤ 1e4 rad/s"
                )));
            }
            let list = rotmod::scheme::listing(rate).map_err(input)?;
            Ok(json(&list) + "\n")
        }
        Command::Table2 { format } => {
            let rows = table2::rows();
            Ok(match format {
                Table2Format::Json => json(&rows) + "\n",
                Table2Format::Csv => table2::csv(&rows),
                Table2Format::Text => table2::render(&rows),
            })
        }
    }
}

/// clap's error as one line (what it says before its usage, without
/// "error: "), and where help is; help and the version print as they are.
fn arguments() -> Result<Cli, ExitCode> {
    use clap::error::ErrorKind;
    Cli::try_parse().map_err(|e| {
        if matches!(
            e.kind(),
            ErrorKind::DisplayHelp
                | ErrorKind::DisplayVersion
                | ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand
        ) {
            let _ = e.print();
            return ExitCode::from(
                if e.kind() == ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand {
                    2
                } else {
                    0
                },
            );
        }
        let text = e.render().to_string();
        let said: Vec<&str> = text
            .lines()
            .map(str::trim)
            .take_while(|l| !l.starts_with("Usage:") && !l.starts_with("For more information"))
            .filter(|l| !l.is_empty())
            .collect();
        let said = said.join(" ");
        let said = said.strip_prefix("error: ").unwrap_or(&said);
        eprintln!(
            "rotmod: {} (rotmod --help lists the arguments)",
            rotmod::error::printable(said, 200)
        );
        ExitCode::from(2)
    })
}

fn main() -> ExitCode {
    let cli = match arguments() {
        Ok(cli) => cli,
        Err(code) => return code,
    };
    let stop = Arc::new(AtomicBool::new(false));
    let flag = stop.clone();
    // The first Ctrl-C asks the work to stop; a second one ends at once.
    let _ = ctrlc::set_handler(move || {
        if flag.swap(true, Ordering::Relaxed) {
            std::process::exit(130);
        }
    });
    let out = run(cli, &stop).and_then(|text| {
        std::io::stdout()
            .write_all(text.as_bytes())
            .map_err(Failure::Output)
    });
    match out {
        Ok(()) => ExitCode::SUCCESS,
        // A reader that has what it wants (`rotmod sweep … | head`) is not
        // a failure of ours.
        Err(Failure::Output(e)) if e.kind() == std::io::ErrorKind::BrokenPipe => ExitCode::SUCCESS,
        Err(Failure::Interrupted) => {
            eprintln!("rotmod: interrupted");
            ExitCode::from(130)
        }
        Err(Failure::Input(msg)) => {
            eprintln!("rotmod: {msg}");
            ExitCode::from(2)
        }
        Err(Failure::Output(e)) => {
            eprintln!("rotmod: cannot write the output: {e}");
            ExitCode::from(1)
        }
    }
}
