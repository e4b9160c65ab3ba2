//! The host side of the firmware test (`examples/firmware/ci.sh`): reads what the firmware
//! printed under QEMU, recomputes every value in f64 with the gallery's robots at the same
//! inputs (the f32 parameters, joint positions and rates the firmware printed, widened
//! exactly), and checks each against its f32 counterpart.
//!
//! ```sh
//! cargo run --example firmware_compare -- examples/firmware/target/qemu-output.txt
//! ```
//!
//! The tolerance is normwise per output: for an output x (a matrix, a vector or a scalar),
//! `max_i |x32_i - x64_i| <= tol * max_i |x64_i|` (absolute if x64 is all zero), with `tol`
//! from [`tolerance`]. Text values (`None`, a singular factor's name, its index) must match
//! exactly, and every value the host computes must have been printed.

use jacobian::nalgebra::SVector;
use jacobian_suite::{Puma560, TwoLink};
use std::collections::BTreeMap;
use std::process::ExitCode;

/// The f32 tolerance of an output, relative to its own magnitude. f32's machine epsilon is
/// 1.2e-7; the closed forms are short sums of products of sines and cosines, so their error
/// is a few epsilon (measured: at most 1.1e-7, README "Firmware"). `inverse` and
/// `joint_rates` solve a 6x6 system (LU for the PUMA), whose error grows with the condition
/// number of J (measured: at most 4.6e-7 at the firmware's configurations).
fn tolerance(output: &str) -> f64 {
    match output {
        "inverse" | "joint_rates" => 5e-6,
        _ => 1e-6,
    }
}

#[derive(Clone, Debug, PartialEq)]
enum Value {
    /// An f32 from the firmware (exact: parsed from its bits) or an f64 from the host.
    Num(f64),
    /// `None`, a factor's name, an index.
    Text(String),
}

/// `<robot> <case> <key> = <value>` lines, by (robot, case), then key.
type Printed = BTreeMap<(String, String), BTreeMap<String, Value>>;

fn parse(text: &str) -> Result<(Printed, bool), String> {
    let mut printed = Printed::new();
    let mut passed = false;
    for (n, line) in text.lines().enumerate() {
        let line = line.trim();
        if line.is_empty() || line.starts_with('#') || line.starts_with("check ") {
            continue;
        }
        if line == "PASS" {
            passed = true;
            continue;
        }
        // The firmware's own verdict, or its report of a panic or a fault.
        if line == "FAIL" || line.starts_with("FAIL:") {
            continue;
        }
        let tokens: Vec<&str> = line.split_whitespace().collect();
        let [robot, case, key, "=", rest @ ..] = tokens.as_slice() else {
            return Err(format!("line {}: not `<robot> <case> <key> = <value>`: {line}", n + 1));
        };
        let value = match rest {
            [_decimal, hex] if hex.starts_with("0x") => {
                let bits = u32::from_str_radix(&hex[2..], 16).map_err(|e| format!("line {}: {e}", n + 1))?;
                Value::Num(f64::from(f32::from_bits(bits)))
            }
            _ => Value::Text(rest.join(" ")),
        };
        let entries = printed.entry((robot.to_string(), case.to_string())).or_default();
        if entries.insert(key.to_string(), value).is_some() {
            return Err(format!("line {}: {robot} {case} {key} printed twice", n + 1));
        }
    }
    Ok((printed, passed))
}

/// The values of one configuration, keyed as the firmware prints them.
#[derive(Default)]
struct Outputs(BTreeMap<String, Value>);

impl Outputs {
    fn num(&mut self, key: &str, x: f64) {
        self.0.insert(key.to_string(), Value::Num(x));
    }
    fn text(&mut self, key: &str, t: &str) {
        self.0.insert(key.to_string(), Value::Text(t.to_string()));
    }
    fn array(&mut self, key: &str, xs: &[f64]) {
        for (i, &x) in xs.iter().enumerate() {
            self.num(&format!("{key}[{i}]"), x);
        }
    }
    fn matrix<const R: usize, const C: usize>(&mut self, key: &str, m: &jacobian::nalgebra::SMatrix<f64, R, C>) {
        for r in 0..R {
            for c in 0..C {
                self.num(&format!("{key}[{r},{c}]"), m[(r, c)]);
            }
        }
    }
}

/// What the firmware fed a configuration: parameters, q, v and the singularity tolerance.
struct Inputs<'a> {
    params: &'a BTreeMap<String, Value>,
    case: &'a BTreeMap<String, Value>,
}

impl Inputs<'_> {
    fn num(map: &BTreeMap<String, Value>, key: &str) -> Result<f64, String> {
        match map.get(key) {
            Some(Value::Num(x)) => Ok(*x),
            _ => Err(format!("input {key} missing")),
        }
    }
    fn param(&self, key: &str) -> Result<f64, String> {
        Inputs::num(self.params, key)
    }
    fn array<const N: usize>(&self, key: &str) -> Result<[f64; N], String> {
        let mut out = [0.0; N];
        for (i, x) in out.iter_mut().enumerate() {
            *x = Inputs::num(self.case, &format!("{key}[{i}]"))?;
        }
        Ok(out)
    }
    fn tol(&self) -> Result<f64, String> {
        Inputs::num(self.case, "tol")
    }
}

/// Every generated method at the firmware's inputs, in f64, printed as the firmware prints.
macro_rules! expected {
    ($robot:expr, $n:literal, $inputs:expr) => {{
        let (r, inputs) = ($robot, $inputs);
        let q: [f64; $n] = inputs.array("q")?;
        let v = SVector::<f64, $n>::from(inputs.array::<$n>("v")?);
        let mut out = Outputs::default();
        let pose = r.forward(&q);
        out.array("forward.translation", pose.translation.vector.as_slice());
        out.matrix("forward.rotation", pose.rotation.matrix());
        out.matrix("jacobian", &r.jacobian(&q));
        out.matrix("jacobian_tool", &r.jacobian_tool(&q));
        out.matrix("task_jacobian", &r.task_jacobian(&q));
        out.num("det", r.det(&q));
        match r.inverse(&q) {
            Some(inv) => out.matrix("inverse", &inv),
            None => out.text("inverse", "None"),
        }
        match r.joint_rates(&q, &v) {
            Some(rates) => out.array("joint_rates", rates.as_slice()),
            None => out.text("joint_rates", "None"),
        }
        match r.singularity(&q, inputs.tol()?) {
            Some(s) => {
                out.text("singularity.index", &s.index.to_string());
                out.text("singularity.factor", s.factor);
                out.num("singularity.relative_value", s.relative_value);
            }
            None => out.text("singularity", "None"),
        }
        out.array("singular_factors", &r.singular_factors(&q));
        out
    }};
}

fn expected(robot: &str, inputs: &Inputs) -> Result<Outputs, String> {
    Ok(match robot {
        "TwoLink" => expected!(TwoLink::new(inputs.param("l1")?, inputs.param("l2")?), 2, inputs),
        "Puma560" => {
            let p = |k| inputs.param(k);
            expected!(Puma560::new(p("a2")?, p("a3")?, p("d3")?, p("d4")?), 6, inputs)
        }
        _ => return Err(format!("unknown robot {robot}")),
    })
}

/// `jacobian[2,3]` -> `jacobian`: the output a value belongs to.
fn output_of(key: &str) -> &str {
    key.split('[').next().unwrap_or(key)
}

/// Worst normwise error of each output over all cases, and the failures.
#[derive(Default)]
struct Tally {
    worst: BTreeMap<String, (f64, usize)>,
    failures: Vec<String>,
    values: usize,
}

impl Tally {
    /// Compares one configuration; false if any of its values failed.
    fn compare(&mut self, label: &str, printed: &BTreeMap<String, Value>, expected: &Outputs) -> bool {
        let before = self.failures.len();
        let mut groups: BTreeMap<&str, Vec<(f64, f64)>> = BTreeMap::new();
        for (key, want) in &expected.0 {
            match (printed.get(key), want) {
                (None, _) => self.failures.push(format!("{label} {key}: not printed (host: {want:?})")),
                (Some(Value::Num(got)), Value::Num(want)) => groups.entry(output_of(key)).or_default().push((*got, *want)),
                (Some(got), want) if got == want => {}
                (Some(got), want) => self.failures.push(format!("{label} {key}: firmware {got:?}, host {want:?}")),
            }
            self.values += usize::from(printed.contains_key(key));
        }
        for key in printed.keys().filter(|k| !expected.0.contains_key(*k)) {
            self.failures.push(format!("{label} {key}: printed, but the host has no such value"));
        }
        for (output, pairs) in groups {
            let scale = pairs.iter().fold(0.0f64, |m, p| m.max(p.1.abs()));
            let diff = pairs.iter().fold(0.0f64, |m, p| m.max((p.0 - p.1).abs()));
            let err = if scale > 0.0 { diff / scale } else { diff };
            let tol = tolerance(output);
            // NaN fails too.
            if err.is_nan() || err > tol {
                self.failures.push(format!("{label} {output}: error {err:.2e} > {tol:.0e} (max |f64| {scale:.3e})"));
            }
            let entry = self.worst.entry(output.to_string()).or_insert((0.0, 0));
            entry.0 = entry.0.max(err);
            entry.1 += pairs.len();
        }
        self.failures.len() == before
    }
}

fn run(path: &str) -> Result<bool, String> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("{path}: {e}"))?;
    let (printed, passed) = parse(&text)?;
    let mut tally = Tally::default();
    let (mut cases, mut failed) = (0usize, 0usize);
    let empty = BTreeMap::new();
    for ((robot, case), values) in printed.iter().filter(|((_, case), _)| case != "-") {
        let params = printed.get(&(robot.clone(), "-".to_string())).unwrap_or(&empty);
        let label = format!("{robot} {case}");
        let inputs = Inputs { params, case: values };
        let want = expected(robot, &inputs).map_err(|e| format!("{label}: {e}"))?;
        let outputs: BTreeMap<String, Value> =
            values.iter().filter(|(k, _)| !matches!(output_of(k), "q" | "v" | "tol")).map(|(k, v)| (k.clone(), v.clone())).collect();
        failed += usize::from(!tally.compare(&label, &outputs, &want));
        cases += 1;
    }
    let robots: std::collections::BTreeSet<&String> = printed.keys().map(|(r, _)| r).collect();
    println!("firmware_compare: {} values of {cases} configurations of {} robots, each against the host's f64 result", tally.values, robots.len());
    println!("{:<28} {:>6}  {:>11}  {:>9}", "output", "values", "worst error", "tolerance");
    for (output, (err, n)) in &tally.worst {
        println!("{output:<28} {n:>6}  {err:>11.2e}  {:>9.0e}", tolerance(output));
    }
    if !passed {
        tally.failures.push("the firmware did not print PASS (its own checks failed, or it stopped early)".into());
        failed += 1;
    }
    if cases == 0 {
        tally.failures.push("no configuration found in the output".into());
    }
    for f in &tally.failures {
        println!("FAIL {f}");
    }
    // The configurations (and the firmware's own verdict, as one more), in the plain form
    // CI logs are read for.
    println!("firmware: {} passed, {failed} failed", cases + 1 - failed);
    Ok(tally.failures.is_empty())
}

fn main() -> ExitCode {
    let Some(path) = std::env::args().nth(1) else {
        eprintln!("usage: firmware_compare <file with the firmware's semihosting output>");
        return ExitCode::from(2);
    };
    match run(&path) {
        Ok(true) => ExitCode::SUCCESS,
        Ok(false) => ExitCode::FAILURE,
        Err(e) => {
            eprintln!("firmware_compare: {e}");
            ExitCode::FAILURE
        }
    }
}
