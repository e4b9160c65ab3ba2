//! The README's Speed tables, printed at the end of `cargo bench -p jacobian-bench` from the
//! medians criterion estimated in this run, with the ratios and the targets of issue #6.

use std::fmt::Write;
use std::path::{Path, PathBuf};
use std::time::SystemTime;

use jacobian::Symbolic;
use jacobian_suite::{Panda, Puma560Numeric};

/// Where criterion keeps its estimates: `$CRITERION_HOME`, else `criterion/` in the target
/// directory this bench binary was built into (`target/release/deps/kinematics-*`).
pub fn criterion_dir() -> PathBuf {
    if let Some(home) = std::env::var_os("CRITERION_HOME") {
        return home.into();
    }
    let exe = std::env::current_exe().expect("the bench binary knows its path");
    let target = exe.ancestors().nth(3).expect("the bench binary lives in target/<profile>/deps");
    target.join("criterion")
}

/// Estimates of one run of the benchmarks.
struct Run<'a> {
    dir: &'a Path,
    started: SystemTime,
}

impl Run<'_> {
    /// The median \[ns\] of `group/function`, if it was measured in this run (criterion
    /// leaves older estimates in place when a filter skips a benchmark).
    fn median(&self, group: &str, function: &str) -> Option<f64> {
        let path = self.dir.join(group.replace('/', "_")).join(function).join("new/estimates.json");
        let modified = std::fs::metadata(&path).ok()?.modified().ok()?;
        if modified < self.started {
            return None;
        }
        let json: serde_json::Value = serde_json::from_slice(&std::fs::read(&path).ok()?).ok()?;
        json["median"]["point_estimate"].as_f64()
    }
}

fn ns(t: Option<f64>) -> String {
    match t {
        Some(t) if t < 100.0 => format!("{t:.1} ns"),
        Some(t) => format!("{t:.0} ns"),
        None => "-".into(),
    }
}

fn ratio(num: Option<f64>, den: Option<f64>) -> Option<f64> {
    Some(num? / den?)
}

fn x(r: Option<f64>) -> String {
    r.map_or("-".into(), |r| format!("{r:.2}x"))
}

/// "met" or "missed", and by how much relative to the target.
fn verdict(value: Option<f64>, target: f64, at_least: bool) -> String {
    let Some(v) = value else { return "not measured".into() };
    let met = if at_least { v >= target } else { v <= target };
    if met {
        "met".into()
    } else {
        let off = if at_least { target / v } else { v / target };
        format!("missed by {:.0}%", (off - 1.0) * 100.0)
    }
}

struct Spec {
    group: &'static str,
    title: &'static str,
    symbolic: Symbolic,
    methods: &'static [&'static str],
    sin_cos: usize,
    combined: &'static str,
    ops_target: usize,
    symforce_ops: usize,
}

const SPECS: [Spec; 2] = [
    Spec {
        group: "puma560",
        title: "PUMA 560 (Craig's numbers, 6 joints, `Puma560Numeric`)",
        symbolic: Puma560Numeric::SYMBOLIC,
        methods: &["forward", "jacobian", "det", "joint_rates"],
        sin_cos: 5,
        combined: "forward_jacobian_det",
        ops_target: 80,
        symforce_ops: 88,
    },
    Spec {
        group: "panda",
        title: "Panda (Franka's Craig table to the flange, 7 joints, `Panda`)",
        symbolic: Panda::SYMBOLIC,
        methods: &["forward", "jacobian"],
        sin_cos: 6,
        combined: "forward_and_jacobian",
        ops_target: 160,
        symforce_ops: 172,
    },
];

fn robot_report(out: &mut String, run: &Run, spec: &Spec) -> std::fmt::Result {
    let g = |method: &str, function: &str| run.median(&format!("{}/{method}", spec.group), function);
    writeln!(out, "#### {}\n", spec.title)?;
    writeln!(out, "| method | generated | `DhChain` | `k` | chain / generated | k / generated |")?;
    writeln!(out, "|---|---:|---:|---:|---:|---:|")?;
    for method in spec.methods {
        let (gen, chain, k) = (g(method, "generated"), g(method, "chain"), g(method, "k"));
        writeln!(
            out,
            "| `{method}` | {} | {} | {} | {} | {} |",
            ns(gen),
            ns(chain),
            ns(k),
            x(ratio(chain, gen)),
            x(ratio(k, gen))
        )?;
    }
    let jac = g("jacobian", "generated");
    let floor = g("jacobian", "sin_cos_floor");
    let given = g("jacobian", "jacobian_sin_cos");
    let combined = g(spec.combined, "generated");
    writeln!(out, "\n| against the generated `jacobian` | median | ratio |")?;
    writeln!(out, "|---|---:|---:|")?;
    writeln!(
        out,
        "| sin/cos floor ({} `sin_cos`) | {} | jacobian / floor = {} |",
        spec.sin_cos,
        ns(floor),
        x(ratio(jac, floor))
    )?;
    writeln!(out, "| `jacobian_sin_cos` (trig given) | {} | / jacobian = {} |", ns(given), x(ratio(given, jac)))?;
    writeln!(out, "| `{}` | {} | / jacobian = {} |", spec.combined, ns(combined), x(ratio(combined, jac)))?;

    let ops = |m: &str| spec.symbolic.cost(m).map_or("-".into(), |c| c.total().to_string());
    let jac_ops = spec.symbolic.cost("jacobian").map(|c| c.total());
    writeln!(
        out,
        "\nOps (SymForce's count, sin and cos one each): `jacobian` {} (SymForce: {}), `forward` {}, `{}` {}, `jacobian_sin_cos` {}.\n",
        ops("jacobian"),
        spec.symforce_ops,
        ops("forward"),
        spec.combined,
        ops(spec.combined),
        ops("jacobian_sin_cos")
    )?;
    let (vs_chain, vs_k) = (ratio(g("jacobian", "chain"), jac), ratio(g("jacobian", "k"), jac));
    let vs_floor = ratio(jac, floor);
    let vs_jac = ratio(combined, jac);
    let row = |name: String, value: String, v: String| format!("| {name} | {value} | {v} |\n");
    writeln!(out, "| target | measured | |\n|---|---:|---|")?;
    out.push_str(&row(
        format!("`jacobian` <= {} ops", spec.ops_target),
        jac_ops.map_or("-".into(), |o| o.to_string()),
        verdict(jac_ops.map(|o| o as f64), spec.ops_target as f64, false),
    ));
    out.push_str(&row(">= 2.5x faster than the chain".into(), x(vs_chain), verdict(vs_chain, 2.5, true)));
    out.push_str(&row(">= 20x faster than k".into(), x(vs_k), verdict(vs_k, 20.0, true)));
    out.push_str(&row("within 1.3x of the sin/cos floor".into(), x(vs_floor), verdict(vs_floor, 1.3, false)));
    out.push_str(&row(format!("`{}` <= 1.15x `jacobian`", spec.combined), x(vs_jac), verdict(vs_jac, 1.15, false)));
    writeln!(out)
}

/// The Markdown tables of this run.
pub fn report(dir: &Path, started: SystemTime) -> String {
    let run = Run { dir, started };
    let mut out = String::from("\n### Speed: medians of this run\n\n");
    for spec in &SPECS {
        robot_report(&mut out, &run, spec).expect("writing to a String cannot fail");
    }
    out
}
