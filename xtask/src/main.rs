//! `cargo xtask <setup|build|serve|test|bench|fuzz|corpus>`: the project's own
//! set-up, build and test; `corpus` writes the CLI corpus's expected outcomes.
//!
//! Set-up is idempotent and downloads nothing but packages from the registries:
//! the wasm32 target (rustup), the pinned wasm-bindgen-cli and wasm-pack
//! (crates.io), Chromium, ChromeDriver and Firefox ESR (Debian), geckodriver
//! (crates.io), playwright-core and eslint (npm, from
//! tests/e2e/package-lock.json). wasm-pack always runs with `--mode
//! no-install` and wasm-opt disabled, so it never fetches a binary.

use std::env;
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};

mod site;

#[path = "../../crate/tests/corpus/entry.rs"]
mod entry;

type Result<T = ()> = std::result::Result<T, String>;

const WASM_TARGET: &str = "wasm32-unknown-unknown";
const CHROMEDRIVER: &str = "/usr/bin/chromedriver";
const CHROMIUM: &str = "/usr/bin/chromium";
const FIREFOX: &str = "/usr/bin/firefox-esr";

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("xtask lives in the workspace")
        .to_path_buf()
}

/// Where `cargo install` puts binaries; put first on PATH for every child.
fn cargo_bin() -> PathBuf {
    env::var_os("CARGO_HOME")
        .map(PathBuf::from)
        .or_else(|| env::var_os("HOME").map(|h| PathBuf::from(h).join(".cargo")))
        .unwrap_or_else(|| PathBuf::from("/root/.cargo"))
        .join("bin")
}

fn path_env() -> std::ffi::OsString {
    let mut paths: Vec<PathBuf> = env::var_os("PATH")
        .map(|p| env::split_paths(&p).collect())
        .unwrap_or_default();
    let bin = cargo_bin();
    if !paths.contains(&bin) {
        paths.insert(0, bin);
    }
    env::join_paths(paths).expect("PATH entries are valid")
}

fn cmd(program: &str, args: &[&str]) -> Command {
    let mut c = Command::new(program);
    c.args(args).current_dir(root()).env("PATH", path_env());
    c
}

fn run(mut c: Command) -> Result {
    eprintln!("xtask: running {c:?}");
    let status = c
        .status()
        .map_err(|e| format!("cannot start {:?}: {e}", c.get_program()))?;
    if status.success() {
        Ok(())
    } else {
        Err(format!("{:?} failed with {status}", c.get_program()))
    }
}

fn output(program: &str, args: &[&str]) -> Option<String> {
    let out = cmd(program, args).output().ok()?;
    out.status
        .success()
        .then(|| String::from_utf8_lossy(&out.stdout).into_owned())
}

/// The `=x.y.z` pin of wasm-bindgen in crate/Cargo.toml: the CLI must match it exactly.
fn pinned_wasm_bindgen() -> Result<String> {
    let manifest =
        std::fs::read_to_string(root().join("crate/Cargo.toml")).map_err(|e| e.to_string())?;
    manifest
        .lines()
        .find_map(|l| {
            l.trim()
                .strip_prefix("wasm-bindgen = \"=")?
                .strip_suffix('"')
                .map(str::to_string)
        })
        .ok_or_else(|| "crate/Cargo.toml must pin wasm-bindgen as \"=x.y.z\"".to_string())
}

/// `cargo install --locked`, and without the lock if the registry lacks a
/// locked dependency's version (seen with wasm-bindgen-cli 0.2.130's lock).
fn cargo_install(krate: &str, version: Option<&str>) -> Result {
    let mut args = vec!["install", krate];
    if let Some(v) = version {
        args.extend(["--version", v]);
    }
    let mut locked = args.clone();
    locked.push("--locked");
    run(cmd("cargo", &locked)).or_else(|e| {
        eprintln!("xtask: {e}; retrying without --locked");
        run(cmd("cargo", &args))
    })
}

fn setup_wasm() -> Result {
    let targets = output("rustup", &["target", "list", "--installed"]).unwrap_or_default();
    if !targets.lines().any(|l| l.trim() == WASM_TARGET) {
        run(cmd("rustup", &["target", "add", WASM_TARGET]))?;
    }
    let want = pinned_wasm_bindgen()?;
    let have = output("wasm-bindgen", &["--version"]).unwrap_or_default();
    if have.split_whitespace().nth(1) != Some(want.as_str()) {
        cargo_install("wasm-bindgen-cli", Some(&want))?;
    }
    if output("wasm-pack", &["--version"]).is_none() {
        cargo_install("wasm-pack", None)?;
    }
    Ok(())
}

fn is_root() -> bool {
    output("id", &["-u"]).is_some_and(|u| u.trim() == "0")
}

/// Debian's Chromium, ChromeDriver and Firefox ESR, the ones missing only.
fn setup_browser() -> Result {
    let missing: Vec<&str> = [
        (CHROMIUM, "chromium"),
        (CHROMEDRIVER, "chromium-driver"),
        (FIREFOX, "firefox-esr"),
    ]
    .into_iter()
    .filter(|(path, _)| !Path::new(path).exists())
    .map(|(_, package)| package)
    .collect();
    if missing.is_empty() {
        return Ok(());
    }
    let (prog, pre): (&str, &[&str]) = if is_root() {
        ("apt-get", &[])
    } else {
        ("sudo", &["apt-get"])
    };
    let with = |args: &[&str]| {
        let all: Vec<&str> = pre.iter().chain(args).copied().collect();
        let mut c = cmd(prog, &all);
        c.env("DEBIAN_FRONTEND", "noninteractive");
        c
    };
    run(with(&["update"]))?;
    let mut install = vec!["install", "-y", "--no-install-recommends"];
    install.extend(&missing);
    run(with(&install))
}

/// geckodriver (crates.io; Debian has none), for Firefox through WebDriver.
fn setup_geckodriver() -> Result<PathBuf> {
    if output("geckodriver", &["--version"]).is_none() {
        cargo_install("geckodriver", None)?;
    }
    Ok(cargo_bin().join("geckodriver"))
}

/// The wasm module that wasm-pack compiled (reused for the single-file build).
fn release_wasm() -> PathBuf {
    root().join("target/wasm32-unknown-unknown/release/rotmod.wasm")
}

/// `dist/`: the static site (web/ plus the wasm-bindgen package in pkg/) and
/// `dist/rotmod-standalone.html`, one file that works from file://.
fn build() -> Result {
    setup_wasm()?;
    run(cmd(
        "cargo",
        &[
            "build",
            "--release",
            "--package",
            "rotmod",
            "--bin",
            "rotmod",
        ],
    ))?;
    let dist = root().join("dist");
    if dist.exists() {
        std::fs::remove_dir_all(&dist)
            .map_err(|e| format!("cannot clear {}: {e}", dist.display()))?;
    }
    let pkg = dist.join("pkg");
    let pkg_arg = pkg.to_str().ok_or("the checkout path is not UTF-8")?;
    run(cmd(
        "wasm-pack",
        &[
            "build",
            "crate",
            "--target",
            "web",
            "--release",
            "--mode",
            "no-install",
            "--out-dir",
            pkg_arg,
        ],
    ))?;
    // wasm-pack writes npm packaging the site does not need.
    for extra in [".gitignore", "package.json", "README.md"] {
        let _ = std::fs::remove_file(pkg.join(extra));
    }
    site::copy_dir(&root().join("web"), &dist)?;
    // The documentation the page links to, beside it, so a hosted or
    // offline copy keeps its links: docs/ and the README.
    site::copy_dir(&root().join("docs"), &dist.join("docs"))?;
    std::fs::copy(root().join("README.md"), dist.join("README.md"))
        .map_err(|e| format!("cannot copy README.md: {e}"))?;
    let nomod = root().join("target/standalone");
    let nomod_arg = nomod.to_str().ok_or("path")?;
    let wasm_arg = release_wasm();
    run(cmd(
        "wasm-bindgen",
        &[
            "--target",
            "no-modules",
            "--no-typescript",
            "--out-dir",
            nomod_arg,
            wasm_arg.to_str().ok_or("path")?,
        ],
    ))?;
    let html = site::standalone(
        &root().join("web"),
        &nomod.join("rotmod.js"),
        &nomod.join("rotmod_bg.wasm"),
    )?;
    std::fs::write(dist.join("rotmod-standalone.html"), html).map_err(|e| e.to_string())?;
    eprintln!(
        "xtask: static site in {}, single file {}",
        dist.display(),
        dist.join("rotmod-standalone.html").display()
    );
    Ok(())
}

fn serve() -> Result {
    build()?;
    let port = env::var("ROTMOD_PORT")
        .ok()
        .and_then(|p| p.parse().ok())
        .unwrap_or(8080);
    let server = site::Server::bind(&root().join("dist"), port)?;
    println!(
        "rotmod: serving the page at http://{}/ (Ctrl-C to stop)",
        server.addr()
    );
    server.run_forever();
    Ok(())
}

fn test() -> Result {
    setup_wasm()?;
    setup_browser()?;
    let geckodriver = setup_geckodriver()?;
    setup_node()?;
    run(cmd("cargo", &["fmt", "--all", "--", "--check"]))?;
    run(cmd(
        "cargo",
        &[
            "clippy",
            "--workspace",
            "--all-targets",
            "--",
            "-D",
            "warnings",
        ],
    ))?;
    run(cmd(
        "cargo",
        &[
            "clippy",
            "--package",
            "rotmod",
            "--target",
            WASM_TARGET,
            "--lib",
            "--tests",
            "--",
            "-D",
            "warnings",
        ],
    ))?;
    // The documentation builds without a broken link or a bad doc comment,
    // natively and for the WASM facade.
    for target in [None, Some(WASM_TARGET)] {
        let mut args = vec!["doc", "--package", "rotmod", "--lib", "--no-deps"];
        if let Some(t) = target {
            args.extend(["--target", t]);
        }
        let mut doc = cmd("cargo", &args);
        doc.env("RUSTDOCFLAGS", "-D warnings");
        run(doc)?;
    }
    run(eslint())?;
    run(cmd("cargo", &["test", "--workspace"]))?;
    run(wasm_tests(Browser::Chrome))?;
    run(wasm_tests(Browser::Firefox(&geckodriver)))?;
    build()?;
    // The page's modules typed against the package's rotmod.d.ts (JSDoc,
    // tsc --checkJs over dist/js, where they sit beside dist/pkg).
    run(cmd(
        "node",
        &[
            "tests/e2e/node_modules/typescript/bin/tsc",
            "-p",
            "tests/e2e/tsconfig.json",
        ],
    ))?;
    let mut units = cmd(
        "node",
        &["--experimental-detect-module", "--test", "tests/web/"],
    );
    units.env("NODE_NO_WARNINGS", "1");
    run(units)?;
    let server = site::Server::bind(&root().join("dist"), 0)?;
    let addr = server.addr();
    std::thread::spawn(move || server.run_forever());
    let mut e2e = cmd("node", &["--test", "--test-concurrency=1", "tests/e2e/"]);
    e2e.env("ROTMOD_URL", format!("http://{addr}/"))
        .env("ROTMOD_DIST", root().join("dist"))
        .env("ROTMOD_ARTIFACTS", root().join("target/e2e"))
        .env("CHROMIUM", CHROMIUM)
        .env("FIREFOX", FIREFOX)
        .env("GECKODRIVER", &geckodriver);
    run(e2e)
}

/// Which headless browser the wasm-bindgen tests run in.
enum Browser<'a> {
    Chrome,
    /// Firefox ESR through this geckodriver.
    Firefox(&'a Path),
}

fn wasm_tests(browser: Browser) -> Command {
    let driver = match &browser {
        Browser::Chrome => vec!["--chrome", "--chromedriver", CHROMEDRIVER],
        Browser::Firefox(gecko) => vec![
            "--firefox",
            "--geckodriver",
            gecko.to_str().unwrap_or("geckodriver"),
        ],
    };
    let mut args = vec!["test", "--headless"];
    args.extend(driver);
    args.extend([
        "--mode",
        "no-install",
        "crate",
        "--test",
        "browser",
        "--test",
        "browser_charts",
        "--test",
        "browser_sim",
    ]);
    let mut wasm = cmd("wasm-pack", &args);
    match browser {
        Browser::Chrome => {
            wasm.env("CHROMEDRIVER", CHROMEDRIVER);
        }
        // geckodriver starts the `firefox` on PATH: firefox-esr's own
        // /usr/bin/firefox.
        Browser::Firefox(gecko) => {
            wasm.env("GECKODRIVER", gecko);
        }
    }
    wasm
}

/// eslint over the page's modules and the JS tests (tests/e2e/eslint.config.js).
fn eslint() -> Command {
    cmd(
        "node",
        &[
            "tests/e2e/node_modules/eslint/bin/eslint.js",
            "--config",
            "tests/e2e/eslint.config.js",
            "--max-warnings",
            "0",
            "web/js",
            "tests/web",
            "tests/bench",
            "tests/e2e/page.test.js",
            "tests/e2e/firefox.test.js",
            "tests/e2e/bench.mjs",
            "tests/e2e/eslint.config.js",
        ],
    )
}

/// The JS tooling from tests/e2e's lock file: playwright-core for the
/// end-to-end test (it drives Debian's Chromium and never downloads a
/// browser) and eslint. Installed again when any of package.json's
/// devDependencies is missing.
fn setup_node() -> Result {
    let e2e = root().join("tests/e2e");
    let manifest: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(e2e.join("package.json")).map_err(|e| e.to_string())?,
    )
    .map_err(|e| format!("tests/e2e/package.json: {e}"))?;
    let wanted = manifest["devDependencies"]
        .as_object()
        .ok_or("tests/e2e/package.json has no devDependencies")?;
    if wanted.keys().all(|name| {
        e2e.join("node_modules")
            .join(name)
            .join("package.json")
            .exists()
    }) {
        return Ok(());
    }
    let mut c = cmd(
        "npm",
        &["ci", "--no-audit", "--no-fund", "--ignore-scripts"],
    );
    c.current_dir(&e2e)
        .env("PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD", "1");
    run(c)
}

/// The CLI's whole-process workloads: (label, input, runs × samples, the
/// times each is taken, the thread counts to take it at).
fn cli_workloads() -> Vec<(&'static str, serde_json::Value, f64, usize, Vec<usize>)> {
    let table2 = serde_json::json!({"bias": [0.023, 0, 0.013], "omega": 0.63, "duration": 5400,
                                    "specific_force": [0, 9.80665, 0]});
    // The STIM300 preset's accelerometer noise as the page converts it:
    // VRW 0.07 m/s/√h, the 0.05 mg floor at 100 s as a Gauss–Markov bias.
    let stim300 = serde_json::json!({"vrw": [1.167e-3, 1.167e-3, 1.167e-3],
        "bias_instability": [7.94e-4, 7.94e-4, 7.94e-4], "correlation_time": [52.84, 52.84, 52.84]});
    let with = |extra: serde_json::Value| {
        let mut doc = table2.clone();
        doc["simulation"] = extra;
        doc
    };
    let mc = with(
        serde_json::json!({"sample_rate": 100, "rotation": {"kind": "continuous", "rate": 0.63},
                                     "runs": 1000, "points": 500, "seed": 1, "noise": stim300}),
    );
    let mut ins = mc.clone();
    ins["ins"] =
        serde_json::json!({"latitude": 0.8727, "gyro": {"bias": [2.4e-5, 2.4e-5, 2.4e-5]}});
    ins["simulation"]["noise"]["gyro"] = serde_json::json!({"arw": [4.36e-5, 4.36e-5, 4.36e-5],
        "bias_instability": [3.93e-6, 3.93e-6, 3.93e-6], "correlation_time": [52.84, 52.84, 52.84]});
    let mut ins10k = ins.clone();
    ins10k["simulation"]["runs"] = 10000.into();
    let mut ins_samples = ins.clone();
    ins_samples["simulation"]["method"] = "samples".into();
    let every = rotmod_threads();
    vec![
        (
            "noiseless Table 2 at 2 kHz, one run",
            with(
                serde_json::json!({"sample_rate": 2000, "rotation": {"kind": "continuous", "rate": 0.63}}),
            ),
            10.8e6,
            3,
            vec![1, every],
        ),
        ("1000 MC runs, 90 min, 100 Hz", mc, 5.4e8, 3, vec![1, every]),
        (
            "1000 INS MC runs, 90 min, 100 Hz",
            ins.clone(),
            5.4e8,
            3,
            vec![1, every],
        ),
        (
            "10 000 INS MC runs, 90 min, 100 Hz",
            ins10k,
            5.4e9,
            3,
            vec![every],
        ),
        (
            "the 1000 INS runs, by sample",
            ins_samples,
            5.4e8,
            1,
            vec![every],
        ),
    ]
}

/// The cores `rotmod` uses by default.
fn rotmod_threads() -> usize {
    std::thread::available_parallelism().map_or(1, |n| n.get())
}

/// Times the release CLI on `cli_workloads`, best of each one's tries:
/// (label, threads, seconds, M samples/s).
fn bench_cli() -> Result<Vec<(&'static str, usize, f64, f64)>> {
    run(cmd(
        "cargo",
        &[
            "build",
            "--release",
            "--package",
            "rotmod",
            "--bin",
            "rotmod",
        ],
    ))?;
    let dir = root().join("target/bench-cli");
    std::fs::create_dir_all(&dir).map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    let bin = root().join("target/release/rotmod");
    let mut rows = Vec::new();
    for (i, (label, input, samples, tries, threads)) in cli_workloads().into_iter().enumerate() {
        let file = dir.join(format!("workload{i}.json"));
        std::fs::write(&file, input.to_string())
            .map_err(|e| format!("cannot write {}: {e}", file.display()))?;
        for n in threads {
            let mut best = f64::INFINITY;
            for _ in 0..tries {
                let t0 = std::time::Instant::now();
                let out = Command::new(&bin)
                    .args(["simulate", "--threads", &n.to_string()])
                    .arg(&file)
                    .output()
                    .map_err(|e| format!("cannot start rotmod: {e}"))?;
                if !out.status.success() {
                    return Err(format!(
                        "rotmod simulate failed on {label}: {}",
                        String::from_utf8_lossy(&out.stderr)
                    ));
                }
                best = best.min(t0.elapsed().as_secs_f64());
            }
            rows.push((label, n, best, samples / best / 1e6));
        }
    }
    Ok(rows)
}

/// Criterion natively, then the same workloads in WASM in headless
/// Chromium, in one run; prints both and their ratio.
fn bench() -> Result {
    run(cmd("cargo", &["bench", "--package", "rotmod"]))?;
    let cli = bench_cli()?;
    build()?;
    setup_browser()?;
    setup_node()?;
    site::copy_dir(&root().join("tests/bench"), &root().join("dist/bench"))?;
    let server = site::Server::bind(&root().join("dist"), 0)?;
    let addr = server.addr();
    std::thread::spawn(move || server.run_forever());
    let mut node = cmd("node", &["tests/e2e/bench.mjs"]);
    node.env("ROTMOD_URL", format!("http://{addr}/bench/"))
        .env("ROTMOD_PAGE", format!("http://{addr}/"))
        .env("CHROMIUM", CHROMIUM);
    let out = node
        .output()
        .map_err(|e| format!("cannot start node: {e}"))?;
    if !out.status.success() {
        return Err(format!(
            "the WASM benchmark failed: {}",
            String::from_utf8_lossy(&out.stderr)
        ));
    }
    let wasm: serde_json::Value = serde_json::from_slice(&out.stdout)
        .map_err(|e| format!("the WASM benchmark printed no JSON: {e}"))?;
    // (best, worst) of a WASM figure over the page loads.
    let web = |key: &str| -> Option<(f64, f64)> {
        Some((wasm[key].as_f64()?, wasm["worst"][key].as_f64()?))
    };
    // (best, worst) time per iteration of a criterion bench, in ns, from
    // its samples: the same statistic as the WASM side's.
    let native = |path: &str| -> Option<(f64, f64)> {
        let text = std::fs::read_to_string(
            root()
                .join("target/criterion")
                .join(path)
                .join("new/sample.json"),
        )
        .ok()?;
        let v: serde_json::Value = serde_json::from_str(&text).ok()?;
        let (iters, times) = (v["iters"].as_array()?, v["times"].as_array()?);
        let per: Vec<f64> = iters
            .iter()
            .zip(times)
            .filter_map(|(i, t)| Some(t.as_f64()? / i.as_f64()?))
            .collect();
        let best = per.iter().copied().fold(f64::INFINITY, f64::min);
        let worst = per.iter().copied().fold(0.0, f64::max);
        (!per.is_empty()).then_some((best, worst))
    };
    println!(
        "\nBest (worst) of criterion's samples and of {} page loads:",
        wasm["rounds"].as_f64().unwrap_or(0.0)
    );
    println!(
        "{:<32} {:>20} {:>20} {:>6}",
        "benchmark", "native", "WASM (Chromium)", "ratio"
    );
    for (label, key, path, samples) in [
        (
            "one run, noiseless",
            "noiseless",
            "simulate_1M_samples/noiseless",
            1e6,
        ),
        (
            "one run, all noise",
            "all_noise",
            "simulate_1M_samples/all_noise",
            1e6,
        ),
        (
            "10 Monte Carlo runs, all noise",
            "monte_carlo",
            "monte_carlo_10_runs_of_1M/all_noise",
            1e7,
        ),
        (
            "10 INS Monte Carlo runs, all noise",
            "ins_monte_carlo",
            "ins_10_runs_of_1M/all_noise",
            1e7,
        ),
    ] {
        if let (Some((nb, nw)), Some((wb, ww))) = (native(path), web(key)) {
            let (nb, nw) = (samples / (nb * 1e-9), samples / (nw * 1e-9));
            println!(
                "{label:<32} {:>20} {:>20} {:>6.2}",
                format!("{:.1} ({:.1}) MS/s", nb / 1e6, nw / 1e6),
                format!("{:.1} ({:.1}) MS/s", wb / 1e6, ww / 1e6),
                wb / nb
            );
        }
    }
    for (label, key, path) in [
        ("predict (Table 2)", "predict_table2", "predict_table2"),
        ("predict (every source)", "predict_full", "predict_full"),
        ("size (STIM300, 500 m, 2 h)", "size", "size_stim300"),
        ("sweep 200 × 200", "sweep_200", "sweep_200x200"),
    ] {
        if let (Some((nb, nw)), Some((wb, ww))) = (native(path), web(key)) {
            println!(
                "{label:<32} {:>20} {:>20} {:>6.2}",
                format!("{:.1} ({:.1}) µs", nb / 1e3, nw / 1e3),
                format!("{:.1} ({:.1}) µs", wb * 1e6, ww * 1e6),
                (nb * 1e-9) / wb
            );
        }
    }
    for (label, key, path) in [
        (
            "grid MC, 1000 open-loop runs",
            "grid_open_loop_1000",
            "grid_1000_runs_90_min/open_loop",
        ),
        (
            "grid MC, 1000 INS runs",
            "grid_ins_1000",
            "grid_1000_runs_90_min/ins",
        ),
    ] {
        if let (Some((nb, nw)), Some((wb, ww))) = (native(path), web(key)) {
            println!(
                "{label:<32} {:>20} {:>20} {:>6.2}",
                format!("{:.3} ({:.3}) s", nb * 1e-9, nw * 1e-9),
                format!("{wb:.3} ({ww:.3}) s"),
                (nb * 1e-9) / wb
            );
        }
    }
    if let (Some((mb, mw)), Some((eb, ew))) = (
        native("maps_time_varying/interval_maps"),
        native("maps_time_varying/envelope"),
    ) {
        println!(
            "{:<32} {:>20} {:>20}",
            "interval maps, x ≠ z, rotating",
            format!("{:.3} ({:.3}) s", mb * 1e-9, mw * 1e-9),
            format!(
                "÷ envelope {:.3} ({:.3}) s: {:.2}",
                eb * 1e-9,
                ew * 1e-9,
                mb / eb
            )
        );
    }
    if let Some((b, w)) = web("grid_ins_10000") {
        println!(
            "{:<32} {:>20} {:>20}",
            "grid MC, 10 000 INS runs",
            "",
            format!("{b:.2} ({w:.2}) s")
        );
    }
    if let Some((b, w)) = web("heatmap_200") {
        println!(
            "{:<32} {:>20} {:>20}",
            "heat map 200 × 200, drawn",
            "",
            format!("{:.1} ({:.1}) ms", b * 1e3, w * 1e3)
        );
    }
    if let Some((b, w)) = web("page_mc_1000") {
        println!(
            "{:<32} {:>20} {:>20}",
            "page: 1000 MC runs, 90 min, 100 Hz",
            "",
            format!("{b:.1} ({w:.1}) s")
        );
    }
    if let Some((b, _)) = web("page_mc_1000_one_worker") {
        println!(
            "{:<32} {:>20} {:>20}",
            "page: the same on one worker",
            "",
            format!("{b:.1} s")
        );
    }
    for (label, key) in [
        ("page: 1000 INS MC runs, 90 min", "page_ins_mc_1000"),
        ("page: 10 000 INS MC runs", "page_ins_mc_10000"),
        ("page: 1000 INS runs, by sample", "page_ins_mc_1000_samples"),
        ("page: every scheme, 1000 INS runs", "page_compare_ins_1000"),
        (
            "page: reversing, four-position",
            "page_compare_ins_1000_two",
        ),
        ("page: INS sizing, 1 km at 2 h", "page_size_ins"),
        ("page: … and every preset scheme", "page_size_ins_schemes"),
        ("page: INS sizing on CEP50", "page_size_ins_cep50"),
    ] {
        if let Some((b, w)) = web(key) {
            println!(
                "{label:<32} {:>20} {:>20}",
                "",
                format!("{b:.2} ({w:.2}) s")
            );
        }
    }
    println!("(ratio: WASM speed ÷ native speed, best against best)");
    println!(
        "\nThe release CLI, whole process ({} cores):",
        rotmod_threads()
    );
    for (label, threads, secs, rate) in cli {
        println!("{label:<40} {threads:>2} threads {secs:>8.2} s {rate:>8.1} M samples/s");
    }
    Ok(())
}

/// The long fuzz run (issue 14): a million random inputs through the
/// commands' parsers and computations natively (crate/tests/fuzz.rs, a
/// quarter million a command), then 20 000 hostile calls on the built
/// WASM package in Node (tests/web/facade.test.js); each prints its counts.
fn fuzz() -> Result {
    setup_wasm()?;
    setup_node()?;
    let mut native = cmd(
        "cargo",
        &[
            "test",
            "--package",
            "rotmod",
            "--release",
            "--test",
            "fuzz",
            "--",
            "--nocapture",
            "--test-threads",
            "4",
        ],
    );
    native.env("ROTMOD_FUZZ_CASES", "250000");
    run(native)?;
    build()?;
    let mut facade = cmd(
        "node",
        &[
            "--experimental-detect-module",
            "--test",
            "tests/web/facade.test.js",
        ],
    );
    facade
        .env("NODE_NO_WARNINGS", "1")
        .env("ROTMOD_FUZZ_CALLS", "20000");
    run(facade)
}

/// Writes the CLI corpus's expected outcomes (`crate/tests/corpus/`) from
/// the release build, and lists the entries whose outcome changed: a
/// change that alters an output commits them with it.
fn corpus() -> Result {
    run(cmd("cargo", &["build", "--release", "--bin", "rotmod"]))?;
    let dir = root().join("crate/tests/corpus");
    let entries = entry::entries(&dir);
    let got = entry::run_all(&root().join("target/release/rotmod"), &dir, &entries);
    let expected = dir.join("expected");
    std::fs::create_dir_all(&expected).map_err(|e| e.to_string())?;
    let (mut changed, mut new) = (Vec::new(), 0);
    for (e, o) in entries.iter().zip(&got) {
        match entry::expected(&dir, &e.name) {
            None => new += 1,
            Some(was) if was != *o => changed.push(e.name.as_str()),
            Some(_) => {}
        }
        for ext in ["out", "refusal"] {
            let _ = std::fs::remove_file(expected.join(format!("{}.{ext}", e.name)));
        }
        let (file, bytes) = entry::file_of(&e.name, o);
        std::fs::write(expected.join(file), bytes).map_err(|e| e.to_string())?;
    }
    println!(
        "xtask: {} entries written, {new} new; changed: {}",
        entries.len(),
        if changed.is_empty() {
            "none".to_string()
        } else {
            changed.join(", ")
        }
    );
    Ok(())
}

fn main() -> ExitCode {
    let task = env::args().nth(1).unwrap_or_default();
    let result = match task.as_str() {
        "setup" => setup_wasm()
            .and_then(|_| setup_browser())
            .and_then(|_| setup_geckodriver().map(|_| ()))
            .and_then(|_| setup_node()),
        "build" => build(),
        "serve" => serve(),
        "test" => test(),
        "bench" => bench(),
        "fuzz" => fuzz(),
        "corpus" => corpus(),
        _ => Err("usage: cargo xtask <setup|build|serve|test|bench|fuzz|corpus>".to_string()),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("xtask: {e}");
            ExitCode::FAILURE
        }
    }
}
