//! The `rotmod` binary: exit codes, messages and output shape.
#![cfg(not(target_arch = "wasm32"))]
#![allow(clippy::disallowed_methods)] // references with std's functions, apart from the library's
use assert_cmd::Command;
use predicates::prelude::*;
use serde_json::Value;

fn rotmod() -> Command {
    Command::cargo_bin("rotmod").unwrap()
}

const TABLE2: &str = r#"{"bias": [0.023, 0, 0.013], "omega": 0.63, "duration": 5400,
                         "specific_force": [0, 9.80665, 0]}"#;

/// What `rotmod ARGS` prints for `input` on stdin (it must succeed).
fn stdout_of(args: &[&str], input: &str) -> Vec<u8> {
    rotmod()
        .args(args)
        .write_stdin(input)
        .assert()
        .success()
        .get_output()
        .stdout
        .clone()
}

/// What `rotmod predict` prints for the Table 2 scenario.
fn predict_table2() -> Vec<u8> {
    stdout_of(&["predict"], TABLE2)
}

#[test]
fn predict_prints_the_documented_json_shape() {
    let out = predict_table2();
    let v: Value = serde_json::from_slice(&out).unwrap();
    let lib = rotmod::predict(&rotmod::input::parse_scenario(TABLE2).unwrap());
    assert_eq!(
        v["rotating"]["position"][2].as_f64().unwrap(),
        lib.rotating.position.z
    );
    assert_eq!(
        v["fixed"]["velocity"][0].as_f64().unwrap(),
        lib.fixed.velocity.x
    );
    assert_eq!(
        v["paper"]["rotating"]["velocity"][2].as_f64().unwrap(),
        lib.paper.rotating.unwrap().velocity.z
    );
    assert_eq!(
        v["max_abs"]["velocity"][0].as_f64().unwrap(),
        lib.max_abs.velocity.x
    );
    assert_eq!(
        v["mean_velocity"][0].as_f64().unwrap(),
        lib.mean_velocity.unwrap().x
    );
    assert_eq!(v["residual_bias"].as_array().unwrap().len(), 3);
    assert_eq!(
        v["by_source"]["rotating"]["bias"]["position"][0]
            .as_f64()
            .unwrap(),
        lib.rotating.position.x
    );
    for key in ["velocity", "position"] {
        assert!(v["improvement"][key].as_f64().unwrap() > 1.0);
    }
    assert!((v["rotating"]["velocity"][0].as_f64().unwrap() + 0.0277).abs() < 5e-5);
}

#[test]
fn predict_reads_a_file_argument() {
    let dir = std::env::temp_dir().join(format!("rotmod-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("s.json");
    std::fs::write(&file, TABLE2).unwrap();
    rotmod()
        .arg("predict")
        .arg(&file)
        .assert()
        .success()
        .stdout(predicate::str::contains("\"rotating\""));
}

#[test]
fn invalid_input_exits_2_with_one_line_naming_the_field() {
    let cases = [
        (
            r#"{"duration": -1}"#,
            "rotmod: duration: -1 is out of range; allowed: 1e-6 ≤ value ≤ 1e8 s\n",
        ),
        (
            r#"{"duration": 1, "bias": [0, 1e9, 0]}"#,
            "rotmod: bias[1]: 1e9 is out of range; allowed: |value| ≤ 1e3 m/s²\n",
        ),
        (
            r#"{"omega": 1}"#,
            "rotmod: duration: is required; allowed: 1e-6 ≤ value ≤ 1e8 s\n",
        ),
        (
            "{\"duration\": 1,\n \"omega\": }",
            "rotmod: line 2, column 11: malformed JSON in omega: expected value\n",
        ),
    ];
    for (input, message) in cases {
        rotmod()
            .arg("predict")
            .write_stdin(input)
            .assert()
            .code(2)
            .stdout("")
            .stderr(message);
    }
    rotmod()
        .arg("predict")
        .write_stdin(r#"{"duration": 1, "omega": "fast"}"#)
        .assert()
        .code(2)
        .stderr(predicate::str::starts_with(
            "rotmod: omega: not a number (the text \"fast\")",
        ));
}

#[test]
fn unreadable_file_and_bad_usage_exit_2() {
    rotmod()
        .args(["predict", "/nonexistent/scenario.json"])
        .assert()
        .code(2)
        .stderr(predicate::str::starts_with(
            "rotmod: /nonexistent/scenario.json: cannot read:",
        ));
    rotmod().arg("frobnicate").assert().code(2);
    rotmod()
        .args(["table2", "--format", "xml"])
        .assert()
        .code(2);
}

#[test]
fn table2_prints_paper_and_exact_values() {
    rotmod().arg("table2").assert().success().stdout(
        predicate::str::contains("124.2000")
            .and(predicate::str::contains("-0.0277"))
            .and(predicate::str::contains("0.1972")),
    );
    let out = stdout_of(&["table2", "--format", "json"], "");
    let rows: Value = serde_json::from_slice(&out).unwrap();
    assert_eq!(rows.as_array().unwrap().len(), 4);
    assert_eq!(rows[3]["quantity"], "S_z");
    assert_eq!(rows[3]["experiment_rotating"].as_f64(), Some(0.6));
    assert!((rows[1]["max_rotating"].as_f64().unwrap() - 0.0784).abs() < 5e-5);
}

/// A golden file's JSON and the output's. With `UPDATE_GOLDEN` set the
/// file is rewritten and the test fails, so that a run which rewrites
/// never counts as a pass: review the diff, then run again without it.
fn golden_and_now(path: &str, out: &[u8]) -> (Value, Value) {
    if std::env::var_os("UPDATE_GOLDEN").is_some() {
        std::fs::write(path, out).unwrap();
        panic!("rewrote {path}: review the change, then run again without UPDATE_GOLDEN");
    }
    let golden: Value = serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    (golden, serde_json::from_slice(out).unwrap())
}

/// The WASM test compares the facade with this file; it must be what the
/// native build prints. `UPDATE_GOLDEN=1 cargo test` rewrites it.
#[test]
fn native_golden_for_the_wasm_test_is_current() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../tests/wasm/table2_prediction.json"
    );
    let out = predict_table2();
    let (golden, now) = golden_and_now(path, &out);
    assert_eq!(golden, now, "run UPDATE_GOLDEN=1 cargo test --test cli");
}

const SIM: &str = r#"{"bias": [0.023, 0, 0.013], "duration": 600, "specific_force": [0, 9.80665, 0],
  "simulation": {"sample_rate": 20, "rotation": {"kind": "continuous", "rate": 0.63}, "points": 40}}"#;

#[test]
fn simulate_prints_curves_and_final_values_close_to_the_closed_form() {
    let out = stdout_of(&["simulate"], SIM);
    let v: Value = serde_json::from_slice(&out).unwrap();
    let scenario = rotmod::Scenario {
        omega: 0.63,
        ..rotmod::input::parse_scenario(
            r#"{"bias": [0.023, 0, 0.013], "duration": 600, "specific_force": [0, 9.80665, 0]}"#,
        )
        .unwrap()
    };
    let exact = rotmod::models::open_loop::closed_form::at(&scenario, 600.0);
    let got = v["final"]["position"][2].as_f64().unwrap();
    assert!(
        (got - exact.position.z).abs() <= 1e-3 * exact.position.z.abs(),
        "{got} vs {}",
        exact.position.z
    );
    assert!(v["curves"]["velocity"][0]["t"].as_array().unwrap().len() <= 40);
    let csv = stdout_of(&["simulate", "--format", "csv"], SIM);
    let csv = String::from_utf8(csv).unwrap();
    assert!(
        table(&csv).starts_with("quantity,axis,t (s),value,unit\nvelocity,x,0,0,m/s\n"),
        "{}",
        &csv[..60]
    );
}

#[test]
fn simulate_monte_carlo_prints_mean_and_std() {
    let input = SIM.replace(
        r#""points": 40"#,
        r#""points": 10, "runs": 20, "noise": {"vrw": [0.001, 0.001, 0.001]}"#,
    );
    let out = stdout_of(&["simulate"], &input);
    let v: Value = serde_json::from_slice(&out).unwrap();
    assert!(v["final"]["std"]["velocity"][0].as_f64().unwrap() > 0.0);
    assert_eq!(v["distribution"].as_array().unwrap().len(), 20);
    assert_eq!(v["t"].as_array().unwrap().len(), 10);
}

#[test]
fn simulate_rejects_bad_settings_with_exit_2() {
    for (input, message) in [
        (r#"{"duration": 1}"#, "rotmod: simulation: is required"),
        (
            r#"{"duration": 1, "simulation": {"sample_rate": 0.5, "rotation": {"kind": "fixed"}}}"#,
            "rotmod: simulation.sample_rate: 0.5 is out of range",
        ),
        (
            r#"{"duration": 1, "simulation": {"sample_rate": 10, "rotation": {"kind": "spin"}}}"#,
            "rotmod: simulation.rotation.kind: spin is not one of: ",
        ),
        (
            r#"{"duration": 1, "simulation": {"sample_rate": 10, "rotation": {"kind": "fixed"}, "noise": {"vrw": [1, -1, 0]}}}"#,
            "rotmod: simulation.noise.vrw[1]: -1 is out of range",
        ),
        (
            r#"{"duration": -1, "simulation": {"sample_rate": 10, "rotation": {"kind": "fixed"}}}"#,
            "rotmod: duration: -1 is out of range",
        ),
        (
            "[1, 2]",
            "rotmod: (root): must be an object ({\"duration\": …}), not a list",
        ),
    ] {
        rotmod()
            .arg("simulate")
            .write_stdin(input)
            .assert()
            .code(2)
            .stdout("")
            .stderr(predicate::str::starts_with(message));
    }
}

/// The WASM test runs this simulation and must match the native numbers.
/// `UPDATE_GOLDEN=1 cargo test` rewrites the golden file.
#[test]
fn native_simulation_golden_for_the_wasm_test_is_current() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../tests/wasm/");
    let input = std::fs::read_to_string(format!("{dir}sim_input.json")).unwrap();
    let out = stdout_of(&["simulate"], &input);
    let path = format!("{dir}sim_native.json");
    let (golden, now) = golden_and_now(&path, &out);
    assert_eq!(golden, now, "run UPDATE_GOLDEN=1 cargo test --test cli");
    assert_eq!(now["distribution"].as_array().unwrap().len(), 3);
    assert_eq!(now["method"], "grid");
    // The same sample by sample.
    let samples = input.replace("\"runs\": 3", "\"runs\": 3, \"method\": \"samples\"");
    let out = stdout_of(&["simulate"], &samples);
    let (golden, now) = golden_and_now(&format!("{dir}sim_native_samples.json"), &out);
    assert_eq!(golden, now, "run UPDATE_GOLDEN=1 cargo test --test cli");
    assert_eq!(now["method"], "samples");
}

const SIZE: &str = r#"{"bias": [0.0073549875, 0.0073549875, 0.0073549875],
    "scale_factor": [3e-4, 3e-4, 3e-4], "omega": 0.63, "duration": 7200,
    "misalignment": {"xy": 1e-3, "xz": 1e-3, "yx": 1e-3, "yz": 1e-3, "zx": 1e-3, "zy": 1e-3},
    "requirement": {"position": 500}}"#;

/// `size` answers fed back into `predict` hit the budget.
#[test]
fn size_answers_fed_back_into_predict_hit_the_budget() {
    let v: Value = serde_json::from_slice(&stdout_of(&["size"], SIZE)).unwrap();
    let mut doc: Value = serde_json::from_str(SIZE).unwrap();
    doc.as_object_mut().unwrap().remove("requirement");
    let position_at = |doc: &Value| {
        let p: Value = serde_json::from_slice(&stdout_of(&["predict"], &doc.to_string())).unwrap();
        let s = &p["rotating"]["position"];
        s[0].as_f64().unwrap().hypot(s[2].as_f64().unwrap())
    };
    let omega = v["rate"]["omega"].as_f64().unwrap();
    let mut at_rate = doc.clone();
    at_rate["omega"] = omega.into();
    assert!((position_at(&at_rate) / 500.0 - 1.0).abs() < 1e-6);
    let mut with_bias = doc.clone();
    with_bias["bias"] = v["bias"]["rotating"]["bias"].clone();
    assert!((position_at(&with_bias) / 500.0 - 1.0).abs() < 1e-6);
    let mut longest = doc.clone();
    longest["duration"] = v["duration"]["rotating"]["duration"].clone();
    assert!((position_at(&longest) / 500.0 - 1.0).abs() < 1e-6);
    assert_eq!(v["rate"]["limited_by"], "position");
}

#[test]
fn sweep_prints_csv_and_json_grids() {
    let args = ["sweep", "--omega", "0.01:10:5", "--duration", "600:7200:3"];
    let csv = String::from_utf8(stdout_of(&args, TABLE2)).unwrap();
    let body = table(&csv);
    let lines: Vec<&str> = body.lines().collect();
    assert_eq!(
        lines[0],
        "omega (rad/s),duration (s),velocity (m/s),position (m),fixed velocity (m/s),fixed position (m)"
    );
    assert_eq!(lines.len(), 1 + 15);
    let json_args = [&args[..], &["--format", "json"]].concat();
    let v: Value = serde_json::from_slice(&stdout_of(&json_args, TABLE2)).unwrap();
    assert_eq!(v["omega"].as_array().unwrap().len(), 5);
    assert_eq!(v["position"].as_array().unwrap().len(), 3);
    // The last row's last cell is the Table 2 scenario at (10 rad/s, 7200 s).
    let mut s = rotmod::input::parse_scenario(TABLE2).unwrap();
    s.omega = 10.0;
    s.duration = 7200.0;
    let p = rotmod::predict(&s).rotating.position;
    assert_eq!(v["position"][2][4].as_f64().unwrap(), p.x.hypot(p.z));
    let last: Vec<f64> = lines[15].split(',').map(|x| x.parse().unwrap()).collect();
    assert_eq!(last[3], p.x.hypot(p.z));
}

#[test]
fn size_and_sweep_refuse_bad_input_naming_the_field() {
    for (args, input, want) in [
        (vec!["size"], TABLE2, "rotmod: requirement: is required"),
        (
            vec!["size"],
            r#"{"duration": 1, "requirement": {"velocity": 0}}"#,
            "rotmod: requirement.velocity: 0 is out of range",
        ),
        (
            vec!["sweep", "--omega", "0:1:5:log", "--duration", "1:2:2"],
            TABLE2,
            "rotmod: --omega: 0:1 is out of range",
        ),
        (
            vec![
                "sweep",
                "--omega",
                "0.1:1:5",
                "--duration",
                "1:2:2",
                "--format",
                "text",
            ],
            TABLE2,
            // Each subcommand has its own formats: clap refuses the others.
            "rotmod: invalid value 'text' for '--format",
        ),
        (
            vec!["sweep", "--omega", "0.1:1:2000", "--duration", "1:2:1000"],
            TABLE2,
            "rotmod: sweep: 2000000 cells is out of range",
        ),
    ] {
        rotmod()
            .args(&args)
            .write_stdin(input)
            .assert()
            .code(2)
            .stderr(predicate::str::starts_with(want));
    }
}

/// `predict --format csv` is the JSON's numbers, one `key,value,unit` a
/// line under its header block, whose input line alone reproduces it;
/// `table2 --format csv` is CSV, not the text table.
#[test]
fn csv_formats_carry_the_json_numbers() {
    let json: Value = serde_json::from_slice(&stdout_of(&["predict"], TABLE2)).unwrap();
    let csv = String::from_utf8(stdout_of(&["predict", "--format", "csv"], TABLE2)).unwrap();
    assert!(csv.starts_with("# rotmod "), "{csv}");
    assert!(table(&csv).starts_with("key,value,unit\n"));
    let get = |key: &str| -> (String, String) {
        let rest = csv
            .lines()
            .find_map(|l| l.strip_prefix(&format!("{key},")))
            .unwrap_or_else(|| panic!("no {key} in\n{csv}"));
        let (v, u) = rest.split_once(',').unwrap();
        (v.to_string(), u.to_string())
    };
    for (key, want, unit) in [
        ("rotating.position.z", &json["rotating"]["position"][2], "m"),
        ("fixed.velocity.x", &json["fixed"]["velocity"][0], "m/s"),
        ("max_abs.velocity.x", &json["max_abs"]["velocity"][0], "m/s"),
        (
            "improvement.position",
            &json["improvement"]["position"],
            "1",
        ),
        ("residual_bias.x", &json["residual_bias"][0], "m/s²"),
        ("period", &json["period"], "s"),
    ] {
        let (v, u) = get(key);
        assert_eq!(v.parse::<f64>().unwrap(), want.as_f64().unwrap(), "{key}");
        assert_eq!(u, unit, "{key}");
    }
    assert_eq!(get("shares.dominant").0, "bias");
    // Every number has a unit; only text and yes/no values have none.
    for line in table(&csv).lines().skip(1) {
        let cells: Vec<&str> = line.split(',').collect();
        if cells[1].parse::<f64>().is_ok() {
            assert!(!cells[2].is_empty(), "{line} has no unit");
        }
    }
    // The input line is what predict needs to say it all again.
    let input = csv
        .lines()
        .find_map(|l| l.strip_prefix("# input: "))
        .expect("an input line");
    let again = String::from_utf8(stdout_of(&["predict", "--format", "csv"], input)).unwrap();
    assert_eq!(again, csv);
    let t2 = String::from_utf8(stdout_of(&["table2", "--format", "csv"], "")).unwrap();
    assert!(table(&t2).starts_with("quantity,unit,paper_fixed,"), "{t2}");
    assert_eq!(table(&t2).lines().count(), 5);
}

/// A CSV export without its `#` header block.
fn table(csv: &str) -> String {
    csv.lines()
        .filter(|l| !l.starts_with('#'))
        .map(|l| format!("{l}\n"))
        .collect()
}

/// A reader that stops early (`rotmod sweep … | head -1`) is no failure:
/// exit 0, nothing on stderr.
#[test]
fn a_closed_pipe_ends_the_command_quietly() {
    use std::io::{BufRead, BufReader, Write};
    use std::process::{Command as Std, Stdio};
    let mut child = Std::new(env!("CARGO_BIN_EXE_rotmod"))
        .args([
            "sweep",
            "-",
            "--omega",
            "0.01:10:400",
            "--duration",
            "60:7200:400",
        ])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    child
        .stdin
        .take()
        .unwrap()
        .write_all(TABLE2.as_bytes())
        .unwrap();
    let mut first = String::new();
    BufReader::new(child.stdout.take().unwrap())
        .read_line(&mut first)
        .unwrap();
    assert!(first.starts_with("# rotmod "), "{first}");
    // The reader is dropped here: the rest of the 160 000 rows meets a closed pipe.
    let out = child.wait_with_output().unwrap();
    assert!(out.status.success(), "{:?}", out.status);
    assert_eq!(String::from_utf8_lossy(&out.stderr), "");
}

/// `predict` with `ins`: the INS section beside the open-loop numbers, the
/// golden the WASM test compares with; bad `ins` input exits 2 naming the field.
#[test]
fn predict_with_ins_adds_the_ins_section() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../tests/wasm/");
    let input = std::fs::read_to_string(format!("{dir}ins_input.json")).unwrap();
    let out = stdout_of(&["predict"], &input);
    let path = format!("{dir}ins_prediction.json");
    let (golden, now) = golden_and_now(&path, &out);
    assert_eq!(golden, now, "run UPDATE_GOLDEN=1 cargo test --test cli");
    let ins = &now["ins"];
    for key in [
        "rotating",
        "fixed",
        "by_source",
        "improvement",
        "schuler_period",
        "warnings",
    ] {
        assert!(!ins[key].is_null(), "ins.{key}");
    }
    assert!(
        ins["fixed"]["horizontal"].as_f64().unwrap()
            > 10.0 * ins["rotating"]["horizontal"].as_f64().unwrap()
    );
    assert_eq!(ins["warnings"], serde_json::json!([]));
    // The CSV names the INS entries by axis, with the JSON's numbers.
    let csv = String::from_utf8(stdout_of(&["predict", "--format", "csv"], &input)).unwrap();
    let row = |key: &str| -> f64 {
        let line = csv
            .lines()
            .find(|l| l.starts_with(&format!("{key},")))
            .unwrap_or_else(|| panic!("no {key} in the CSV"));
        line[key.len() + 1..]
            .split(',')
            .next()
            .unwrap()
            .parse()
            .unwrap()
    };
    for (key, json) in [
        (
            "ins.rotating.position.north",
            &ins["rotating"]["position"][0],
        ),
        ("ins.fixed.position.east", &ins["fixed"]["position"][1]),
        ("ins.fixed.attitude.down", &ins["fixed"]["attitude"][2]),
        (
            "ins.max_abs.rotating.velocity.east",
            &ins["max_abs"]["rotating"]["velocity"][1],
        ),
        (
            "ins.by_source.fixed.gyro_bias.position.north",
            &ins["by_source"]["fixed"]["gyro_bias"]["position"][0],
        ),
        ("rotating.position.z", &now["rotating"]["position"][2]),
    ] {
        assert_eq!(row(key), json.as_f64().unwrap(), "{key}");
    }
    assert!(csv.contains("ins.by_source.rotating.dominant,"));
    // The open-loop numbers are as without `ins`.
    let plain: Value = serde_json::from_slice(&stdout_of(&["predict"], TABLE2)).unwrap();
    assert!(plain.get("ins").is_none());
    rotmod()
        .arg("predict")
        .write_stdin(TABLE2.replace("\"duration\"", "\"ins\": {\"latitude\": 9}, \"duration\""))
        .assert()
        .code(2)
        .stderr(predicate::str::starts_with(
            "rotmod: ins.latitude: 9 is out of range; allowed: |value| ≤ 1.5 rad",
        ));
}

/// `simulate` with `ins`: the INS model sampled, its final errors as the
/// exact response at T (continuous rotation, no noise); what it cannot do
/// yet is refused by name; its CSV's input line reads back.
#[test]
fn simulate_with_ins_is_the_ins_model_sampled() {
    let doc = serde_json::json!({
        "bias": [0.023, 0, 0.013], "omega": 0.63, "duration": 1800,
        "specific_force": [0, 9.80665, 0],
        "ins": {"latitude": 0.8727, "gyro": {"bias": [1e-6, 0, 2e-6]}, "initial": {"alignment": "static"}},
        "simulation": {"sample_rate": 100, "rotation": {"kind": "continuous", "rate": 0.63}, "points": 50}
    });
    let text = doc.to_string();
    let v: Value = serde_json::from_slice(&stdout_of(&["simulate"], &text)).unwrap();
    let mut scenario = doc.clone();
    scenario.as_object_mut().unwrap().remove("simulation");
    let exact: Value =
        serde_json::from_slice(&stdout_of(&["predict"], &scenario.to_string())).unwrap();
    let want = &exact["ins"]["rotating"];
    for (q, n) in [("attitude", 3), ("velocity", 2), ("position", 2)] {
        for k in 0..n {
            let (got, w) = (
                v["final"][q][k].as_f64().unwrap(),
                want[q][k].as_f64().unwrap(),
            );
            let scale = (0..n)
                .map(|j| want[q][j].as_f64().unwrap().abs())
                .fold(0.0, f64::max);
            assert!((got - w).abs() <= 1e-4 * scale, "{q}[{k}]: {got} vs {w}");
        }
    }
    assert!(v["curves"]["position"][1]["t"].as_array().unwrap().len() <= 50);
    let csv = String::from_utf8(stdout_of(&["simulate", "--format", "csv"], &text)).unwrap();
    assert!(table(&csv).starts_with("quantity,axis,t (s),value,unit\nattitude,north,0,"));
    let input = csv
        .lines()
        .find_map(|l| l.strip_prefix("# input: "))
        .unwrap();
    assert_eq!(
        String::from_utf8(stdout_of(&["simulate", "--format", "csv"], input)).unwrap(),
        csv
    );
    // Gyro noise drives the INS model only.
    let mut open = doc.clone();
    open.as_object_mut().unwrap().remove("ins");
    open["simulation"]["noise"] = serde_json::json!({"gyro": {"arw": [1e-5, 0, 0]}});
    rotmod()
        .arg("simulate")
        .write_stdin(open.to_string())
        .assert()
        .code(2)
        .stderr(predicate::str::starts_with(
            "rotmod: simulation.noise.gyro: gyro noise drives the INS model only",
        ));
    // Monte Carlo: the runs' mean and σ of the same errors, the same for a seed.
    let mut mc = doc.clone();
    mc["simulation"]["runs"] = 20.into();
    mc["simulation"]["sample_rate"] = 10.into();
    mc["simulation"]["noise"] =
        serde_json::json!({"vrw": [1e-3, 1e-3, 1e-3], "gyro": {"arw": [1e-5, 1e-5, 1e-5]}});
    let text = mc.to_string();
    let a: Value = serde_json::from_slice(&stdout_of(&["simulate"], &text)).unwrap();
    assert_eq!(
        stdout_of(&["simulate"], &text),
        stdout_of(&["simulate"], &text)
    );
    for (q, n) in [("attitude", 3), ("velocity", 2), ("position", 2)] {
        for k in 0..n {
            let (m, sd) = (&a["final"]["mean"][q][k], &a["final"]["std"][q][k]);
            assert!(
                m.is_f64() && sd.as_f64().unwrap() > 0.0,
                "{q}[{k}]: {m} ± {sd}"
            );
            let env = a["envelope"][q][k].as_array().unwrap();
            assert!(
                env.last().unwrap().as_f64().unwrap() > 0.0,
                "{q}[{k}] envelope"
            );
        }
    }
    assert_eq!(a["distribution"].as_array().unwrap().len(), 20);
    let csv = String::from_utf8(stdout_of(&["simulate", "--format", "csv"], &text)).unwrap();
    assert!(table(&csv).starts_with("t (s),attitude north mean (rad),attitude north std (rad),"));
    // The scheme comparison on the INS model: position and heading per scheme.
    let mut compare = doc.clone();
    compare["simulation"]["sample_rate"] = 10.into();
    compare["simulation"]["compare"] = serde_json::json!([{"kind": "fixed"}]);
    let text = compare.to_string();
    let v: Value = serde_json::from_slice(&stdout_of(&["simulate"], &text)).unwrap();
    let rows = v["comparison"].as_array().unwrap();
    assert_eq!(rows.len(), 2);
    for r in rows {
        assert!(r["horizontal"]["position"].as_f64().unwrap() > 0.0);
        assert!(r["heading"].is_f64());
    }
    assert_eq!(v["final"], rows[0]["final"], "the scheme's row is its run");
    let csv = String::from_utf8(stdout_of(&["simulate", "--format", "csv"], &text)).unwrap();
    assert!(
        csv.contains("\nscheme,velocity horizontal (m/s),position horizontal (m),heading (rad),cep50 (m),r95 (m)\n")
    );
    let mut tilt = doc.clone();
    tilt["simulation"]["tilt"] = serde_json::json!([1e-3, 0]);
    rotmod()
        .arg("simulate")
        .write_stdin(tilt.to_string())
        .assert()
        .code(2)
        .stderr(predicate::str::starts_with(
            "rotmod: simulation.tilt: an axis tilt is not available with the INS model yet; allowed: none",
        ));
}

/// `size` and `sweep` with `ins` answer on the INS model: the band of
/// rates and the sources that bound it; each sweep cell the exact INS
/// response at (T, ω), on a linear and a log time axis; the CSV's input
/// reads back.
#[test]
fn size_and_sweep_with_ins_answer_on_the_ins_model() {
    let doc = serde_json::json!({
        "bias": [2e-4, 0, 2e-4], "omega": 0.63, "duration": 7200,
        "specific_force": [0, 9.80665, 0],
        "ins": {"latitude": 0.8727, "gyro": {"bias": [2e-8, 0, 2e-8], "scale_factor": [0, 1e-5, 0]}}
    });
    let mut sized = doc.clone();
    sized["requirement"] = serde_json::json!({"position": 1000});
    let v: Value = serde_json::from_slice(&stdout_of(&["size"], &sized.to_string())).unwrap();
    assert_eq!(v["model"], "ins");
    let band = v["rate"]["band"].as_array().unwrap();
    assert!(band[0].as_f64().unwrap() < band[1].as_f64().unwrap());
    assert_eq!(v["rate"]["limited_above"], "gyro_scale_factor");
    assert!(
        v["gyro_bias"]["fixed"]["magnitude"].is_f64()
            || v["gyro_bias"]["fixed"]["unreachable"].is_object()
    );
    let text = doc.to_string();
    let (s, i) = rotmod::input::split_ins(doc.clone()).unwrap();
    let i = i.unwrap();
    for spacing in ["lin", "log"] {
        let axis = format!("600:7200:4:{spacing}");
        let args = [
            "sweep",
            "--omega",
            "0.01:1:3",
            "--duration",
            &axis,
            "--format",
            "json",
        ];
        let v: Value = serde_json::from_slice(&stdout_of(&args, &text)).unwrap();
        for (r, t) in v["duration"].as_array().unwrap().iter().enumerate() {
            for (c, w) in v["omega"].as_array().unwrap().iter().enumerate() {
                let (t, w) = (t.as_f64().unwrap(), w.as_f64().unwrap());
                let m = rotmod::Scenario {
                    omega: w,
                    duration: t,
                    ..s.clone()
                };
                let exact = rotmod::models::ins::at(&m, &i, t)
                    .unwrap()
                    .rotating
                    .horizontal;
                let got = v["position"][r][c].as_f64().unwrap();
                assert!(
                    (got - exact).abs() <= 1e-9 * exact,
                    "{spacing} ({t}, {w}): {got} vs {exact}"
                );
            }
        }
    }
    let args = ["sweep", "--omega", "0.01:1:3", "--duration", "600:7200:4"];
    let csv = String::from_utf8(stdout_of(&args, &text)).unwrap();
    let input = csv
        .lines()
        .find_map(|l| l.strip_prefix("# input: "))
        .unwrap();
    assert_eq!(String::from_utf8(stdout_of(&args, input)).unwrap(), csv);
    assert!(csv.contains("the INS model's horizontal errors"));
}

/// A Monte Carlo of both models with every noise term, and a comparison.
fn noisy_runs(ins: bool, runs: usize) -> String {
    let mut doc = serde_json::json!({
        "bias": [0.023, 0, 0.013], "omega": 0.63, "duration": 600,
        "specific_force": [0, 9.80665, 0],
        "simulation": {"sample_rate": 50, "rotation": {"kind": "continuous", "rate": 0.63},
                       "points": 20, "runs": runs, "seed": 7,
                       "noise": {"vrw": [1e-3, 1e-3, 1e-3], "bias_instability": [1e-4, 1e-4, 1e-4],
                                 "correlation_time": [300, 300, 300]},
                       "compare": [{"kind": "fixed"}]}
    });
    if ins {
        doc["ins"] = serde_json::json!({"latitude": 0.8727, "gyro": {"bias": [1e-6, 0, 2e-6]}});
        doc["simulation"]["noise"]["gyro"] = serde_json::json!({"arw": [1e-5, 1e-5, 1e-5]});
    }
    doc.to_string()
}

/// `--threads`: the runs (and the compared schemes, and a long noiseless
/// run's two halves) shared over 1, 2, 3 or 8 threads print the very same
/// bytes; a thread count out of range is refused.
#[test]
fn simulate_prints_the_same_numbers_whatever_the_thread_count() {
    for ins in [false, true] {
        // 13 runs: shares of whole lockstep groups and a remainder.
        let text = noisy_runs(ins, 13);
        let one = stdout_of(&["simulate", "--threads", "1"], &text);
        let v: Value = serde_json::from_slice(&one).unwrap();
        assert_eq!(v["distribution"].as_array().unwrap().len(), 13);
        assert!(
            v["comparison"][1]["spread"]["std"]["position"]
                .as_f64()
                .unwrap()
                > 0.0
        );
        for n in ["2", "3", "8"] {
            assert!(
                stdout_of(&["simulate", "--threads", n], &text) == one,
                "ins {ins}, {n} threads"
            );
        }
        // The default (every core) too.
        assert!(stdout_of(&["simulate"], &text) == one);
        // One run a scheme: the comparison's schemes are what is shared.
        let single = noisy_runs(ins, 1);
        assert!(
            stdout_of(&["simulate", "--threads", "2"], &single)
                == stdout_of(&["simulate", "--threads", "1"], &single)
        );
    }
    // A long noiseless run (1.2 M samples) goes on two threads from 2 on.
    let long = serde_json::json!({"bias": [0.023, 0, 0.013], "scale_factor": [3e-4, 0, 1e-4],
        "omega": 0.63, "duration": 600, "specific_force": [0, 9.80665, 0],
        "simulation": {"sample_rate": 2000, "points": 2000,
                       "rotation": {"kind": "reversing", "rate": 0.63, "turns": 1.5, "acceleration": 2.0}}})
    .to_string();
    let one = stdout_of(&["simulate", "--threads", "1"], &long);
    for n in ["2", "3"] {
        assert!(
            stdout_of(&["simulate", "--threads", n], &long) == one,
            "{n} threads, one long run"
        );
    }
    rotmod()
        .args(["simulate", "--threads", "0"])
        .write_stdin(noisy_runs(false, 2))
        .assert()
        .code(2)
        .stderr(predicate::str::contains("--threads"));
}

/// Ctrl-C (SIGINT) stops a long simulation at its next progress report:
/// exit 130, one line on stderr, nothing on stdout.
#[test]
fn an_interrupt_stops_a_long_simulation_cleanly() {
    use std::io::Read;
    use std::process::Stdio;
    // 100 runs × 10⁶ samples each, sample by sample: far longer than the
    // test waits.
    let text = noisy_runs(true, 100)
        .replace("\"duration\":600", "\"duration\":20000")
        .replace("\"runs\":100", "\"runs\":100,\"method\":\"samples\"");
    let mut child = std::process::Command::new(assert_cmd::cargo::cargo_bin("rotmod"))
        .args(["simulate", "--threads", "2"])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    use std::io::Write;
    child
        .stdin
        .take()
        .unwrap()
        .write_all(text.as_bytes())
        .unwrap();
    std::thread::sleep(std::time::Duration::from_millis(500));
    let killed = std::process::Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(killed.success());
    let start = std::time::Instant::now();
    let status = child.wait().unwrap();
    let (mut out, mut err) = (String::new(), String::new());
    child.stdout.unwrap().read_to_string(&mut out).unwrap();
    child.stderr.unwrap().read_to_string(&mut err).unwrap();
    assert_eq!(status.code(), Some(130), "{err}");
    assert_eq!(err.trim(), "rotmod: interrupted");
    assert!(out.is_empty());
    // Generous for a stalling machine; the whole run would take minutes.
    assert!(start.elapsed().as_secs() < 20);
}

/// The progress bar is drawn on a terminal (here `script`'s pseudo-terminal)
/// and not at all into a pipe.
#[test]
fn progress_shows_on_a_terminal_only() {
    let text = noisy_runs(true, 8);
    let piped = rotmod()
        .arg("simulate")
        .write_stdin(text.clone())
        .assert()
        .success()
        .get_output()
        .stderr
        .clone();
    assert!(piped.is_empty());
    let dir = std::env::temp_dir().join(format!("rotmod-progress-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let input = dir.join("in.json");
    std::fs::write(&input, text).unwrap();
    let bin = assert_cmd::cargo::cargo_bin("rotmod");
    let shown = std::process::Command::new("script")
        .args(["-qec"])
        .arg(format!(
            "{} simulate {} > {}",
            bin.display(),
            input.display(),
            dir.join("out.json").display()
        ))
        .arg("/dev/null")
        .output()
        .unwrap();
    assert!(shown.status.success());
    let terminal = String::from_utf8_lossy(&shown.stdout);
    assert!(
        terminal.contains("simulate") && terminal.contains('%'),
        "{terminal}"
    );
    let out: Value = serde_json::from_slice(&std::fs::read(dir.join("out.json")).unwrap()).unwrap();
    assert_eq!(out["distribution"].as_array().unwrap().len(), 8);
    // The INS model's sizing and sweep, the long ones of their commands.
    let doc: Value = serde_json::from_str(&noisy_runs(true, 1)).unwrap();
    let mut scenario = doc.clone();
    scenario.as_object_mut().unwrap().remove("simulation");
    std::fs::write(dir.join("sweep.json"), scenario.to_string()).unwrap();
    scenario["requirement"] = serde_json::json!({"position": 500});
    std::fs::write(dir.join("size.json"), scenario.to_string()).unwrap();
    for (what, args) in [
        ("size", format!("size {}", dir.join("size.json").display())),
        (
            "sweep",
            format!(
                "sweep --omega 0.01:10:300 --duration 60:7200:300 {}",
                dir.join("sweep.json").display()
            ),
        ),
    ] {
        let shown = std::process::Command::new("script")
            .args(["-qec"])
            .arg(format!("{} {args} > /dev/null", bin.display()))
            .arg("/dev/null")
            .output()
            .unwrap();
        assert!(shown.status.success());
        let terminal = String::from_utf8_lossy(&shown.stdout);
        assert!(
            terminal.contains(what) && terminal.contains('%'),
            "{what}: {terminal}"
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// `sweep --threads`: the INS model's columns shared over threads give the
/// same bytes.
#[test]
fn sweep_prints_the_same_numbers_whatever_the_thread_count() {
    let mut doc: Value = serde_json::from_str(&noisy_runs(true, 1)).unwrap();
    doc.as_object_mut().unwrap().remove("simulation");
    let text = doc.to_string();
    let args = |n: &'static str| {
        [
            "sweep",
            "--omega",
            "0.01:10:37",
            "--duration",
            "60:7200:11",
            "--threads",
            n,
        ]
    };
    let one = stdout_of(&args("1"), &text);
    assert!(String::from_utf8_lossy(&one).lines().count() > 11);
    for n in ["2", "3", "64"] {
        assert!(stdout_of(&args(n), &text) == one, "{n} threads");
    }
}

/// One strict parser for every command: an object at the root, nothing
/// after it, no key twice; a wrong value names its field; every message
/// is one printable line.
#[test]
fn every_command_parses_strictly_with_one_line_messages() {
    let sim = r#""simulation": {"sample_rate": 1, "rotation": {"kind": "fixed"}}"#;
    let req = r#""requirement": {"position": 1000}"#;
    let commands: [(&[&str], String); 4] = [
        (&["predict"], String::new()),
        (
            &["sweep", "--omega", "0.1:1:3", "--duration", "10:20:2"],
            String::new(),
        ),
        (&["simulate"], format!(", {sim}")),
        (&["size"], format!(", {req}")),
    ];
    for (args, member) in &commands {
        let cases = [
            (
                format!(r#"{{"duration": 10{member}}} x"#),
                "rotmod: line 1, column ",
            ),
            (
                format!(r#"{{"duration": 10{member}}}{{}}"#),
                "rotmod: line 1, column ",
            ),
            (
                "[[0.1,0,0],[0,0,0],{},0,0.63,5400]".to_string(),
                "rotmod: (root): must be an object ({\"duration\": …}), not a list",
            ),
            (
                format!(r#"{{"duration": 10, "duration": 20{member}}}"#),
                "rotmod: duration: appears twice; allowed: each field once",
            ),
            (
                format!(r#"{{"duration": 10, "misalignment": {{"xy": 0, "xy": 1}}{member}}}"#),
                "rotmod: misalignment.xy: appears twice",
            ),
            (
                format!(r#"{{"duration": 10, "model": 1{member}}}"#),
                "rotmod: model: must be text, not the number 1",
            ),
            (
                format!(r#"{{"duration": 10, "bias": [0, 0, 0, 0]{member}}}"#),
                "rotmod: bias: has more values than it takes",
            ),
            (
                format!(r#"{{"duration": 10, "omega": 1e400{member}}}"#),
                "rotmod: omega: the number is out of range",
            ),
            (
                format!(r#"{{"duration": 10, "a\nb\u001b\u0000": 1{member}}}"#),
                "rotmod: a\\u{a}b\\u{1b}\\u{0}: not a known field here",
            ),
        ];
        for (input, start) in cases {
            let out = rotmod()
                .args(*args)
                .write_stdin(input.clone())
                .output()
                .unwrap();
            let err = String::from_utf8(out.stderr).unwrap();
            assert_eq!(out.status.code(), Some(2), "{args:?} {input}: {err}");
            assert!(err.starts_with(start), "{args:?} {input}: {err}");
            assert_eq!(err.lines().count(), 1, "{args:?} {input}: {err}");
            assert!(!err.trim_end().chars().any(char::is_control), "{err:?}");
        }
        // A 50 kB key is cut; a 2 MB input is refused by its size.
        let long = format!(r#"{{"duration": 10, "{}": 1{member}}}"#, "k".repeat(50_000));
        let out = rotmod().args(*args).write_stdin(long).output().unwrap();
        let err = String::from_utf8(out.stderr).unwrap();
        assert!(
            err.len() < 700 && err.contains("…: not a known field"),
            "{err}"
        );
        let huge = format!(
            r#"{{"duration": 10, "bias": [{}0]}}"#,
            "0, ".repeat(700_000)
        );
        rotmod()
            .args(*args)
            .write_stdin(huge)
            .assert()
            .code(2)
            .stderr(
                "rotmod: (root): the input is over 1000000 bytes; allowed: at most 1000000 bytes\n",
            );
    }
    // A member another command takes is refused by name: `predict` reads
    // the scheme alone from `simulation`.
    rotmod()
        .arg("predict")
        .write_stdin(format!(r#"{{"duration": 10, {sim}}}"#))
        .assert()
        .code(2)
        .stderr(
            "rotmod: simulation.sample_rate: not a known field here; known: rotation (the rest of `simulation` belongs to `rotmod simulate`)\n",
        );
    // Arguments: a negative axis is the axis's own error, clap's on one line.
    for (args, start) in [
        (
            vec!["sweep", "--omega", "-1:1:3", "--duration", "1:2:2"],
            "rotmod: --omega: -1:1 is out of range",
        ),
        (
            vec!["sweep"],
            "rotmod: the following required arguments were not provided: --omega",
        ),
        (
            vec!["simulate", "--threads", "0"],
            "rotmod: invalid value '0' for '--threads <N>'",
        ),
    ] {
        let out = rotmod().args(&args).write_stdin("{}").output().unwrap();
        let err = String::from_utf8(out.stderr).unwrap();
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.starts_with(start), "{args:?}: {err}");
        assert_eq!(err.lines().count(), 1, "{args:?}: {err}");
    }
}

/// `rotmod schemes`: every preset as `simulation.rotation` takes it, with
/// its source and its cycle's facts; a scenario naming a preset
/// (`{"preset": id}`) runs exactly the scheme listed at the scenario's ω.
#[test]
fn schemes_lists_the_presets_and_a_scenario_may_name_one() {
    let out = stdout_of(&["schemes", "--rate", "0.5"], "");
    let list: Value = serde_json::from_slice(&out).unwrap();
    let list = list.as_array().unwrap();
    let ids: Vec<&str> = list.iter().map(|p| p["id"].as_str().unwrap()).collect();
    for id in [
        "continuous",
        "reversing",
        "dual8",
        "dual16",
        "dual16i",
        "fixed",
    ] {
        assert!(ids.contains(&id), "{id}: {ids:?}");
    }
    for p in list {
        assert!(!p["source"].as_str().unwrap().is_empty());
        let run = |rotation: &Value| {
            let doc = serde_json::json!({
                "bias": [0.023, 0, 0.013], "omega": 0.5, "duration": 200, "specific_force": [0, 9.80665, 0],
                "simulation": {"sample_rate": 10, "points": 8, "rotation": rotation}
            });
            stdout_of(&["simulate"], &doc.to_string())
        };
        let named = run(&serde_json::json!({"preset": p["id"]}));
        assert_eq!(named, run(&p["rotation"]), "{}", p["id"]);
        if p["id"].as_str().unwrap().starts_with("dual") {
            let c = &p["cycle"];
            assert_eq!(c["cancels_biases"], true);
            assert_eq!(c["cancels_turn_errors"], true);
        }
    }
    assert_eq!(list[0]["rotation"]["rate"], 0.5);
    rotmod()
        .args(["schemes", "--rate", "1e9"])
        .assert()
        .code(2)
        .stderr(predicate::str::starts_with("rotmod: --rate: "));
    rotmod()
        .arg("simulate")
        .write_stdin(r#"{"duration": 1, "simulation": {"sample_rate": 10, "rotation": {"preset": "spiral"}}}"#)
        .assert()
        .code(2)
        .stderr(predicate::str::starts_with(
            "rotmod: simulation.rotation.preset: \"spiral\" is not a preset; allowed: continuous,",
        ));
}

/// `requirement.signs`: "worst" is the INS sizing's; the open-loop sizing
/// takes the signs as entered and says so when asked for the worst case.
#[test]
fn the_open_loop_sizing_refuses_the_worst_signs_naming_the_field() {
    rotmod()
        .arg("size")
        .write_stdin(r#"{"bias": [1e-3, 0, 0], "omega": 0.63, "duration": 600, "specific_force": [0, 9.80665, 0], "requirement": {"position": 100, "signs": "worst"}}"#)
        .assert()
        .code(2)
        .stderr(predicate::str::starts_with("rotmod: requirement.signs: \"worst\" is judged on the INS model only"));
    rotmod()
        .arg("size")
        .write_stdin(r#"{"bias": [1e-3, 0, 0], "omega": 0.63, "duration": 600, "specific_force": [0, 9.80665, 0], "requirement": {"position": 100, "signs": "as_entered"}}"#)
        .assert()
        .success();
    rotmod()
        .arg("size")
        .write_stdin(r#"{"bias": [1e-3, 0, 0], "duration": 600, "specific_force": [0, 9.80665, 0], "requirement": {"position": 100, "signs": "best"}}"#)
        .assert()
        .code(2)
        .stderr(predicate::str::starts_with("rotmod: requirement.signs: best is not one of: worst, as_entered"));
}

/// A CSV's `# input:` line is the input as rotmod read it, its random
/// constants as given (`{"sigma": σ}`, not the 0 the fixed errors take):
/// read back, it gives the same CSV, byte for byte.
#[test]
fn a_csv_with_random_constants_reads_back_to_itself() {
    let input = r#"{"duration": 600, "specific_force": [0, 9.80665, 0], "bias": [{"sigma": 0.01}, 0, 0.001],
        "misalignment": {"yz": {"sigma": 2e-4}},
        "ins": {"latitude": 0.8, "gyro": {"bias": [0, {"sigma": 5e-7}, 0]}},
        "simulation": {"sample_rate": 10, "points": 5, "runs": 100, "rotation": {"kind": "fixed"}}}"#;
    let csv = String::from_utf8(stdout_of(&["simulate", "--format", "csv"], input)).unwrap();
    let echo = csv
        .lines()
        .find_map(|l| l.strip_prefix("# input: "))
        .unwrap();
    let v: Value = serde_json::from_str(echo).unwrap();
    assert_eq!(v["bias"][0]["sigma"], 0.01);
    assert_eq!(v["misalignment"]["yz"]["sigma"], 2e-4);
    assert_eq!(v["ins"]["gyro"]["bias"][1]["sigma"], 5e-7);
    let again = String::from_utf8(stdout_of(&["simulate", "--format", "csv"], echo)).unwrap();
    assert_eq!(again, csv);
}
