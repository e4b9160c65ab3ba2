//! Random DH tables against an independent numeric chain.
//!
//! A table is generated as data (convention, header order, 1 to 7 revolute or prismatic
//! joints written `q` or `-q` plus offsets, constants that are decimals, exact multiples of
//! 90 degrees, other angles and parameters, optional tool and base rows and task), written out
//! as macro input, and taken through `parse` and `check` like any user's table. The exact
//! pose, Jacobians and task determinant are evaluated at a random configuration and compared
//! with the reference: 4x4 link transforms in f64 with nalgebra, multiplied out, and the
//! geometric Jacobian by central differences of that forward kinematics. The reference reads
//! the generator's own numbers, never the macro's model.
//!
//! `random_long_tables_emit_what_the_numeric_chain_computes` takes 2 to 16 joints with any
//! twists and numbers as programs print them through the whole derivation, and compares the
//! staged chain the code generator emits (and the closed forms, where the model has them)
//! with the same reference.
//!
//! `DH_TRACE=1 cargo test -p jacobian-macros dh_proptests -- --nocapture` prints every table
//! with the time its derivation took.

use crate::symbolic::budget::Budget;
use crate::derive::kinematics::Derived;
use crate::symbolic::frame::Frame;
use crate::check::model::{Offset};
use crate::lower::model::{AngleSource, Robot};
use crate::symbolic::matrix::Matrix;
use crate::symbolic::poly::{Atom, Poly, TrigFn};
use crate::derive::task::TaskAnalysis;
use nalgebra::{DMatrix, Matrix3, Matrix4, Vector3};
use proptest::prelude::*;
use std::f64::consts::PI;

const MAX_JOINTS: usize = 7;

/// A constant cell: its text in the table and its value, `constant + coef * params[i]`.
#[derive(Clone, Debug)]
struct Cell {
    text: String,
    constant: f64,
    param: Option<(usize, f64)>,
}

impl Cell {
    fn new(text: impl Into<String>, constant: f64) -> Cell {
        Cell { text: text.into(), constant, param: None }
    }

    fn value(&self, params: &[f64; 3]) -> f64 {
        self.constant + self.param.map(|(i, k)| k * params[i]).unwrap_or(0.0)
    }
}

/// A decimal such as 0.4318 or -12.5: its shortest f64 text parses back to the same number.
fn decimal() -> impl Strategy<Value = Cell> {
    (-2000i32..=2000, 0u32..=4).prop_map(|(n, k)| {
        let v = f64::from(n) / 10f64.powi(k as i32);
        Cell::new(format!("{v}"), v)
    })
}

fn param_cell(angle: bool) -> impl Strategy<Value = Cell> {
    // Lengths use l1, l2; l3 is an angle parameter (radians).
    let index = if angle { Just(2usize).boxed() } else { (0usize..2).boxed() };
    (index, prop::sample::select(vec![1.0f64, 2.0, -1.0]), prop::sample::select(vec![0.0f64, 0.05, -0.3])).prop_map(
        |(i, k, c)| {
            let name = format!("l{}", i + 1);
            let term = if k == 1.0 { name } else { format!("{k}*{name}") };
            let text = if c == 0.0 { term } else { format!("{term} + {c}") };
            Cell { text, constant: c, param: Some((i, k)) }
        },
    )
}

/// An angle: exact quarter turns (in degrees or as multiples of pi) most of the time, and
/// sometimes other degrees, fractions of pi, radians or a parameter.
fn angle_cell() -> impl Strategy<Value = Cell> {
    prop_oneof![
        6 => (-4i32..=5, any::<bool>()).prop_map(|(k, deg)| {
            let text = if deg { format!("{}deg", 90 * k) } else { format!("{k}*pi/2") };
            Cell::new(text, f64::from(k) * PI / 2.0)
        }),
        1 => (-179i32..=179).prop_map(|d| Cell::new(format!("{d}deg"), f64::from(d) * PI / 180.0)),
        1 => prop::sample::select(vec![(1, 3), (-1, 6), (2, 5), (3, 4)])
            .prop_map(|(n, m)| Cell::new(format!("{n}*pi/{m}"), f64::from(n) * PI / f64::from(m))),
        1 => (-30i32..=30).prop_map(|n| Cell::new(format!("{}", f64::from(n) / 10.0), f64::from(n) / 10.0)),
        1 => param_cell(true),
    ]
}

fn length_cell() -> impl Strategy<Value = Cell> {
    prop_oneof![3 => Just(Cell::new("0", 0.0)), 3 => decimal(), 2 => param_cell(false)]
}

#[derive(Clone, Debug)]
struct RowSpec {
    alpha: Cell,
    a: Cell,
    /// `d` of a revolute joint, `theta` of a prismatic one.
    fixed: Cell,
    revolute: bool,
    sign: f64,
    /// The constant added to the joint variable (an angle or a length).
    offset: Cell,
}

fn row() -> impl Strategy<Value = RowSpec> {
    (any::<bool>(), 0..4u8, angle_cell(), length_cell(), prop::sample::select(vec![1.0f64, -1.0])).prop_flat_map(
        |(revolute_coin, kind, alpha, a, sign)| {
            let revolute = revolute_coin || kind > 0; // mostly revolute
            let fixed = if revolute { length_cell().boxed() } else { angle_cell().boxed() };
            let offset = if revolute {
                prop_oneof![2 => Just(Cell::new("0", 0.0)), 1 => angle_cell()].boxed()
            } else {
                prop_oneof![2 => Just(Cell::new("0", 0.0)), 1 => length_cell()].boxed()
            };
            (Just(alpha), Just(a), fixed, Just(revolute), Just(sign), offset)
                .prop_map(|(alpha, a, fixed, revolute, sign, offset)| RowSpec { alpha, a, fixed, revolute, sign, offset })
        },
    )
}

#[derive(Clone, Debug)]
struct TableSpec {
    standard: bool,
    /// The header: a permutation of alpha, a, d, theta.
    order: Vec<usize>,
    rows: Vec<RowSpec>,
    tool: Option<[Cell; 4]>,
    base: Option<[Cell; 4]>,
    /// Task rows (indices into vx..wz) and whether the task is in the tool frame.
    task: Option<(Vec<usize>, bool)>,
    params: [f64; 3],
    q: Vec<f64>,
}

fn frame_row() -> impl Strategy<Value = Option<[Cell; 4]>> {
    prop::option::weighted(0.3, (angle_cell(), length_cell(), length_cell(), angle_cell()).prop_map(|(a, b, c, d)| [a, b, c, d]))
}

fn task(n: usize) -> impl Strategy<Value = Option<(Vec<usize>, bool)>> {
    // Square tasks half the time (when the robot has at most six joints), so that
    // determinants are tested too.
    let size = if n <= 6 { prop_oneof![Just(n), 1..=6usize].boxed() } else { (1..=6usize).boxed() };
    let rows = size.prop_flat_map(|k| prop::sample::subsequence(vec![0usize, 1, 2, 3, 4, 5], k));
    prop::option::weighted(0.7, (rows, any::<bool>()))
}

fn table() -> impl Strategy<Value = TableSpec> {
    prop::collection::vec(row(), 1..=MAX_JOINTS).prop_flat_map(|rows| {
        let n = rows.len();
        (
            any::<bool>(),
            Just(vec![0usize, 1, 2, 3]).prop_shuffle(),
            Just(rows),
            frame_row(),
            frame_row(),
            task(n),
            prop::array::uniform3(0.2..1.5f64),
            prop::collection::vec(-3.1..3.1f64, n),
        )
            .prop_map(|(standard, order, rows, tool, base, task, params, q)| {
                let mut t = TableSpec { standard, order, rows, tool, base, task, params, q };
                t.limit_constant_angles();
                t
            })
    })
}

/// Whether a constant angle cell is an exact multiple of 90 degrees (so adds no sine and
/// cosine of its own to the algebra).
fn is_quarter(c: &Cell) -> bool {
    c.param.is_none() && ((c.constant / (PI / 2.0)).round() * (PI / 2.0) - c.constant).abs() < 1e-12
}

impl TableSpec {
    /// Each constant angle that is not a multiple of 90 degrees brings its own sine and
    /// cosine into every product, and the exact expressions grow fast: a 7-joint table
    /// with five of them takes minutes to derive. Keep a few (more on short chains), and
    /// turn the others into quarter turns.
    fn limit_constant_angles(&mut self) {
        let mut budget = match self.rows.len() {
            1..=3 => 3,
            4..=5 => 2,
            _ => 1,
        };
        let mut keep = |c: &mut Cell| {
            if !is_quarter(c) {
                if budget > 0 {
                    budget -= 1;
                } else {
                    *c = Cell::new("-90deg", -PI / 2.0);
                }
            }
        };
        for r in &mut self.rows {
            keep(&mut r.alpha);
            if !r.revolute {
                keep(&mut r.fixed);
            }
        }
        for cells in [&mut self.tool, &mut self.base].into_iter().flatten() {
            keep(&mut cells[0]);
            keep(&mut cells[3]);
        }
    }
}

const COLUMNS: [&str; 4] = ["alpha", "a", "d", "theta"];
const TASK_ROWS: [&str; 6] = ["vx", "vy", "vz", "wx", "wy", "wz"];

impl TableSpec {
    fn joint_text(row: &RowSpec, i: usize) -> String {
        let q = if row.sign < 0.0 { format!("-q{}", i + 1) } else { format!("q{}", i + 1) };
        if row.offset.text == "0" {
            q
        } else {
            format!("{q} + {}", row.offset.text)
        }
    }

    /// One row's cells in alpha, a, d, theta order.
    fn cells(&self, i: usize) -> [String; 4] {
        let r = &self.rows[i];
        let joint = TableSpec::joint_text(r, i);
        let (d, theta) = if r.revolute { (r.fixed.text.clone(), joint) } else { (joint, r.fixed.text.clone()) };
        [r.alpha.text.clone(), r.a.text.clone(), d, theta]
    }

    fn ordered(&self, cells: [String; 4]) -> String {
        self.order.iter().map(|&c| cells[c].clone()).collect::<Vec<_>>().join(", ")
    }

    /// The table as the macro's input.
    fn source(&self) -> String {
        let convention = if self.standard { "standard" } else { "modified" };
        let header = self.ordered(COLUMNS.map(String::from));
        let rows: Vec<String> = (0..self.rows.len()).map(|i| format!("({}),", self.ordered(self.cells(i)))).collect();
        let mut out = format!("struct Random; convention: {convention}; params: l1, l2, l3; links: [({header}), {}];", rows.join(" "));
        for (key, row) in [("tool", &self.tool), ("base", &self.base)] {
            if let Some(cells) = row {
                out.push_str(&format!(" {key}: ({});", self.ordered(cells.clone().map(|c| c.text))));
            }
        }
        if let Some((rows, tool)) = &self.task {
            let names: Vec<&str> = rows.iter().map(|&r| TASK_ROWS[r]).collect();
            out.push_str(&format!(" task: [{}] in {};", names.join(", "), if *tool { "tool" } else { "base" }));
        }
        out
    }

    /// The reference: T(alpha, a, d, theta) in the table's convention, in f64.
    fn transform(&self, alpha: f64, a: f64, d: f64, theta: f64) -> Matrix4<f64> {
        let rx = Matrix4::new_rotation(Vector3::x() * alpha);
        let rz = Matrix4::new_rotation(Vector3::z() * theta);
        let tx = Matrix4::new_translation(&Vector3::new(a, 0.0, 0.0));
        let tz = Matrix4::new_translation(&Vector3::new(0.0, 0.0, d));
        if self.standard {
            rz * tz * tx * rx
        } else {
            rx * tx * rz * tz
        }
    }

    fn constant_frame(&self, cells: &Option<[Cell; 4]>) -> Matrix4<f64> {
        match cells {
            None => Matrix4::identity(),
            Some(c) => {
                let v = c.clone().map(|c| c.value(&self.params));
                self.transform(v[0], v[1], v[2], v[3])
            }
        }
    }

    /// The sum of every |a| and |d| of the chain at `q` (tool and base rows included): the
    /// size of the positions the finite differences subtract, so of their rounding error
    /// (about epsilon times this over the step), which the Jacobian's own entries need not
    /// show (two 1.5 km links folded back on each other).
    fn reach(&self) -> f64 {
        let p = &self.params;
        let row = |(r, &qi): (&RowSpec, &f64)| {
            let d = if r.revolute { r.fixed.value(p) } else { r.sign * qi + r.offset.value(p) };
            r.a.value(p).abs() + d.abs()
        };
        let rows: f64 = self.rows.iter().zip(&self.q).map(row).sum();
        let frames: f64 = [&self.tool, &self.base].into_iter().flatten().map(|c| c[1].value(p).abs() + c[2].value(p).abs()).sum();
        rows + frames
    }

    fn forward(&self, q: &[f64]) -> Matrix4<f64> {
        let p = &self.params;
        let mut t = self.constant_frame(&self.base);
        for (r, &qi) in self.rows.iter().zip(q) {
            let moved = r.sign * qi + r.offset.value(p);
            let (d, theta) = if r.revolute { (r.fixed.value(p), moved) } else { (moved, r.fixed.value(p)) };
            t *= self.transform(r.alpha.value(p), r.a.value(p), d, theta);
        }
        t * self.constant_frame(&self.tool)
    }

    /// The geometric Jacobian in {B} by central differences: dp/dq, and w from dR/dq R^T.
    fn jacobian_fd(&self) -> DMatrix<f64> {
        let n = self.rows.len();
        let q = &self.q[..n];
        let r: Matrix3<f64> = self.forward(q).fixed_view::<3, 3>(0, 0).into();
        let h = 1e-6;
        let mut j = DMatrix::zeros(6, n);
        for i in 0..n {
            let (mut plus, mut minus) = (q.to_vec(), q.to_vec());
            plus[i] += h;
            minus[i] -= h;
            let (tp, tm) = (self.forward(&plus), self.forward(&minus));
            let dt = (tp - tm) / (2.0 * h);
            let s: Matrix3<f64> = Matrix3::from(dt.fixed_view::<3, 3>(0, 0)) * r.transpose();
            let w = Vector3::new(s[(2, 1)] - s[(1, 2)], s[(0, 2)] - s[(2, 0)], s[(1, 0)] - s[(0, 1)]) * 0.5;
            for k in 0..3 {
                j[(k, i)] = dt[(k, 3)];
                j[(k + 3, i)] = w[k];
            }
        }
        j
    }
}

/// The value of an atom of the robot's algebra at the table's configuration: what the
/// emitted code's prologue computes from `q` and the parameters.
/// The value of base angle `b` of the algebra (a sum of named angles).
fn base_value(robot: &Robot, t: &TableSpec, b: usize) -> f64 {
    let offset = |o: &Offset| o.radians.to_f64() + o.pi.to_f64() * PI + o.params.iter().map(|&(i, k)| k.to_f64() * t.params.get(i).copied().unwrap_or(0.55)).sum::<f64>();
    let named = |a: usize| match robot.angles.get(a).map(|a| &a.source) {
        Some(AngleSource::Joint { joint, sign, offset: o }) => f64::from(*sign) * t.q[*joint] + offset(o),
        Some(AngleSource::Constant(o)) => offset(o),
        None => f64::NAN,
    };
    match robot.bases.get(b) {
        Some(sum) => sum.terms.iter().map(|&(a, k)| f64::from(k) * named(a)).sum(),
        None => f64::NAN,
    }
}

fn atom_value(robot: &Robot, t: &TableSpec, a: Atom) -> f64 {
    let base = |b: usize| base_value(robot, t, b);
    match a {
        // The gallery has robots with more parameters than the random tables' three.
        Atom::Param(i) => t.params.get(i as usize).copied().unwrap_or(0.55),
        Atom::Slide(j) => t.q[j as usize],
        // `Poly::eval` evaluates function atoms itself.
        Atom::Func(_) => f64::NAN,
        Atom::Trig(angle, f) => {
            let x: f64 = angle.terms().map(|(b, k)| f64::from(k) * base(b)).sum();
            if f == TrigFn::Sin {
                x.sin()
            } else {
                x.cos()
            }
        }
    }
}

fn eval_matrix(m: &Matrix, robot: &Robot, t: &TableSpec) -> DMatrix<f64> {
    let cols = m.first().map(Vec::len).unwrap_or(0);
    DMatrix::from_fn(m.len(), cols, |r, c| m[r][c].eval(&|a| atom_value(robot, t, a)))
}

fn eval_frame(f: &Frame, robot: &Robot, t: &TableSpec) -> Matrix4<f64> {
    let e = |p: &Poly| p.eval(&|a| atom_value(robot, t, a));
    let mut m = Matrix4::identity();
    for i in 0..3 {
        for j in 0..3 {
            m[(i, j)] = e(&f.r[i][j]);
        }
        m[(i, 3)] = e(&f.p[i]);
    }
    m
}

fn robot_of(t: &TableSpec) -> Result<Robot, String> {
    let tokens: proc_macro2::TokenStream = t.source().parse().map_err(|e| format!("{e:?}"))?;
    let input: crate::parse::ast::RobotInput = syn::parse2(tokens).map_err(|e| e.to_string())?;
    crate::check::check(&input).map(crate::lower::lower).map_err(|e| e.into_iter().map(|e| e.to_string()).collect::<Vec<_>>().join("; "))
}

fn assert_close(what: &str, symbolic: &DMatrix<f64>, reference: &DMatrix<f64>, tol: f64) -> Result<(), TestCaseError> {
    assert_close_on_scale(what, symbolic, reference, tol, 1.0 + reference.amax())
}

/// As [`assert_close`], relative to `scale`: finite differences are compared on the scale
/// of the positions they subtract (see `TableSpec::reach`), not on that of the entries,
/// which may all vanish (a 1R arm's tool-frame vx) or be small.
fn assert_close_on_scale(what: &str, symbolic: &DMatrix<f64>, reference: &DMatrix<f64>, tol: f64, scale: f64) -> Result<(), TestCaseError> {
    let err = (symbolic - reference).amax();
    prop_assert!(err <= tol * scale, "{what}: off by {err:e}\nsymbolic {symbolic}\nreference {reference}");
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(160))]

    #[test]
    fn random_tables_match_the_numeric_chain(t in table()) {
        let robot = robot_of(&t).map_err(|e| TestCaseError::fail(format!("{e}\n{}", t.source())))?;
        let trace = std::env::var("DH_TRACE").is_ok();
        if trace { eprintln!("{}", t.source()); }
        let start = std::time::Instant::now();
        // Closed forms too long to keep (CLOSED_FORM_TERMS) are not derived: the emitted code
        // composes the chain instead, which `random_long_tables_emit_...` checks.
        let Ok(derived) = Derived::new(&robot, &crate::derive::kinematics::Chain::new(&robot), &Budget::unlimited()) else { return Ok(()) };
        if trace { eprintln!("  derived in {:?}", start.elapsed()); }
        let n = t.rows.len();
        let q = &t.q[..n];

        let pose = eval_frame(&derived.pose, &robot, &t);
        let reference = t.forward(q);
        let reach = 1.0 + t.reach();
        let pose_ref = DMatrix::from_column_slice(4, 4, reference.as_slice());
        assert_close_on_scale("pose", &DMatrix::from_column_slice(4, 4, pose.as_slice()), &pose_ref, 1e-12, reach.max(1.0 + pose_ref.amax()))?;

        let j = eval_matrix(&derived.jacobian, &robot, &t);
        let fd = t.jacobian_fd();
        // Finite differences lose about epsilon * reach / h; the base and tool Jacobians and
        // the task rows are compared on that scale.
        let fd_scale = reach.max(1.0 + fd.amax());
        assert_close_on_scale("jacobian (base frame)", &j, &fd, 1e-7, fd_scale)?;

        // The tool-frame Jacobian is blockdiag(R^T, R^T) J.
        let r: Matrix3<f64> = reference.fixed_view::<3, 3>(0, 0).into();
        let mut fd_tool = fd.clone();
        for c in 0..n {
            for block in [0, 3] {
                let v = Vector3::new(fd[(block, c)], fd[(block + 1, c)], fd[(block + 2, c)]);
                let w = r.transpose() * v;
                for k in 0..3 {
                    fd_tool[(block + k, c)] = w[k];
                }
            }
        }
        assert_close_on_scale("jacobian_tool", &eval_matrix(&derived.jacobian_tool, &robot, &t), &fd_tool, 1e-7, fd_scale)?;

        // A square task: the factored determinant (computed in whichever frame and about
        // whichever point is sparsest) is the determinant of the task rows.
        let start = std::time::Instant::now();
        let analysis = TaskAnalysis::new(&robot, &derived, &Budget::unlimited());
        if trace { eprintln!("  task in {:?}", start.elapsed()); }
        if let Some(analysis) = analysis {
            let (rows, tool) = t.task.clone().unwrap_or_default();
            let source = if tool { &fd_tool } else { &fd };
            let task = DMatrix::from_fn(rows.len(), n, |r, c| source[(rows[r], c)]);
            assert_close_on_scale("task_jacobian", &eval_matrix(&analysis.jacobian, &robot, &t), &task, 1e-7, fd_scale)?;
            if let Some(square) = &analysis.square {
                let det = square.det.expand().eval(&|a| atom_value(&robot, &t, a));
                let reference = task.determinant();
                let scale: f64 = task.column_iter().map(|c| 1.0 + c.norm()).product();
                prop_assert!((det - reference).abs() <= 1e-6 * scale, "det {det} but the chain's is {reference}\n{}", t.source());
            }
        }
    }
}

/// A length as programs print them: short decimals, f64s printed in full (up to 17 digits),
/// exponents from 1e-12 to 1e2, and 1e-300.
fn wild_length() -> impl Strategy<Value = Cell> {
    prop_oneof![
        3 => length_cell(),
        1 => (-2.0..2.0f64).prop_map(|v| Cell::new(format!("{v}"), v)),
        1 => (-3.0..3.0f64, -12i32..=0).prop_map(|(m, e)| {
            let text = format!("{m:.4}e{e}");
            let v = text.parse().unwrap_or(0.0);
            Cell::new(text, v)
        }),
        1 => Just(Cell::new("1e-300", 1e-300)),
    ]
}

/// A row of a long chain: any twist (quarter turns, odd degrees, odd radians), any length.
fn long_row() -> impl Strategy<Value = RowSpec> {
    (0..5u8, angle_cell(), wild_length(), wild_length(), prop::sample::select(vec![1.0f64, -1.0]), angle_cell()).prop_map(
        |(kind, alpha, a, length, sign, angle)| {
            let revolute = kind > 0;
            let (fixed, offset) = if revolute { (length, Cell::new("0", 0.0)) } else { (angle, Cell::new("0", 0.0)) };
            RowSpec { alpha, a, fixed, revolute, sign, offset }
        },
    )
}

/// Tables of 2 to 16 joints without the limit on odd angles of [`table`]: long ones are
/// emitted link by link.
fn long_table() -> impl Strategy<Value = TableSpec> {
    prop::collection::vec(long_row(), 2..=16).prop_flat_map(|rows| {
        let n = rows.len();
        (any::<bool>(), Just(rows), frame_row(), prop::array::uniform3(0.2..1.5f64), prop::collection::vec(-3.1..3.1f64, n)).prop_map(
            |(standard, rows, tool, params, q)| TableSpec { standard, order: vec![0, 1, 2, 3], rows, tool, base: None, task: None, params, q },
        )
    })
}

/// The emitted arithmetic of the staged chain (what a chain without closed forms runs, and
/// one of the two forms the code generator chooses between otherwise), evaluated in f64.
fn eval_staged(robot: &Robot, t: &TableSpec, model: &crate::derive::Model) -> (Matrix4<f64>, DMatrix<f64>, DMatrix<f64>) {
    use crate::formulas::dag::{Dag, Node};
    use crate::formulas::staged;
    let n = robot.dof();
    let mut dag = Dag::default();
    let pose = staged::pose(&mut dag, &model.chain, model.derived.as_ref());
    let jacobian = staged::jacobian(&mut dag, robot, &model.chain, model.derived.as_ref());
    let tool = staged::jacobian_tool(&mut dag, robot, &model.chain, model.derived.as_ref());
    let leaf = |node: &Node| match *node {
        Node::Param(i) => t.params.get(i as usize).copied().unwrap_or(0.55),
        Node::Joint(j) => t.q[j as usize],
        Node::Trig(b, TrigFn::Sin) => base_value(robot, t, b as usize).sin(),
        Node::Trig(b, _) => base_value(robot, t, b as usize).cos(),
        _ => f64::NAN,
    };
    let v = |id| dag.eval(id, &leaf);
    let mut m = Matrix4::identity();
    for i in 0..3 {
        m[(i, 3)] = v(pose[i]);
        for j in 0..3 {
            m[(i, j)] = v(pose[3 + 3 * i + j]);
        }
    }
    let matrix = |ids: &[crate::formulas::dag::Id]| DMatrix::from_fn(6, n, |r, c| v(ids[r * n + c]));
    (m, matrix(&jacobian), matrix(&tool))
}

fn tool_frame(fd: &DMatrix<f64>, pose: &Matrix4<f64>) -> DMatrix<f64> {
    let r: Matrix3<f64> = pose.fixed_view::<3, 3>(0, 0).into();
    let mut out = fd.clone();
    for c in 0..fd.ncols() {
        for block in [0, 3] {
            let w = r.transpose() * Vector3::new(fd[(block, c)], fd[(block + 1, c)], fd[(block + 2, c)]);
            for k in 0..3 {
                out[(block + k, c)] = w[k];
            }
        }
    }
    out
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// Long tables: 2 to 16 joints, any twists, numbers as programs print them. The
    /// emitted staged chain equals the reference, and where the model has closed forms they
    /// equal the staged chain (the two forms the generator picks from agree).
    #[test]
    fn random_long_tables_emit_what_the_numeric_chain_computes(t in long_table()) {
        let robot = robot_of(&t).map_err(|e| TestCaseError::fail(format!("{e}\n{}", t.source())))?;
        let budget = Budget::new(crate::derive::ALGEBRA_WORK, crate::derive::ALGEBRA_TIME);
        let model = crate::derive::derive(&robot, &budget).map_err(|e| TestCaseError::fail(format!("{e}\n{}", t.source())))?;
        let n = t.rows.len();
        let reference = t.forward(&t.q[..n]);
        let fd = t.jacobian_fd();
        let (pose, jacobian, tool) = eval_staged(&robot, &t, &model);
        let flat = |m: &Matrix4<f64>| DMatrix::from_column_slice(4, 4, m.as_slice());
        // Rounding in either form is relative to the positions summed (see `reach`).
        let on = |m: &DMatrix<f64>| (1.0 + t.reach()).max(1.0 + m.amax());
        let (pose_ref, tool_ref) = (flat(&reference), tool_frame(&fd, &reference));
        assert_close_on_scale("staged pose", &flat(&pose), &pose_ref, 1e-12, on(&pose_ref))?;
        assert_close_on_scale("staged jacobian", &jacobian, &fd, 1e-6, on(&fd))?;
        assert_close_on_scale("staged jacobian_tool", &tool, &tool_ref, 1e-6, on(&tool_ref))?;
        if let Some(derived) = &model.derived {
            assert_close_on_scale("closed-form pose = staged", &flat(&eval_frame(&derived.pose, &robot, &t)), &flat(&pose), 1e-12, on(&pose_ref))?;
            assert_close_on_scale("closed-form jacobian = staged", &eval_matrix(&derived.jacobian, &robot, &t), &jacobian, 1e-12, on(&fd))?;
            assert_close_on_scale("closed-form jacobian_tool = staged", &eval_matrix(&derived.jacobian_tool, &robot, &t), &tool, 1e-12, on(&tool_ref))?;
        }
    }
}

/// Found by `random_tables_match_the_numeric_chain`: with a slide written `-q3`, the Jacobian
/// was right but the six-row determinant (computed about another point, from the joint axes)
/// took the slide's axis with the wrong sign, because `Robot::joint_sign` was 1 for every
/// prismatic joint.
#[test]
fn negated_slide_flips_the_six_row_determinant() {
    let source = "struct Stanford; convention: standard; params: d1, d2, d6; links: [(theta, d, a, alpha), \
        (q1, d1, 0, -90deg), (q2, d2, 0, 90deg), (0, -q3, 0, 0), (q4, 0, 0, -90deg), (q5, 0, 0, 90deg), (q6, d6, 0, 0)]; \
        task: [vx, vy, vz, wx, wy, wz] in base;";
    let input: crate::parse::ast::RobotInput = syn::parse2(source.parse().unwrap_or_default()).expect("parses");
    let robot = crate::lower::lower(crate::check::check(&input).map_err(|e| e.to_string()).expect("checks"));
    let derived = Derived::new(&robot, &crate::derive::kinematics::Chain::new(&robot), &Budget::unlimited()).expect("closed forms");
    let analysis = TaskAnalysis::new(&robot, &derived, &Budget::unlimited()).expect("a task");
    let t = TableSpec { standard: true, order: vec![0, 1, 2, 3], rows: Vec::new(), tool: None, base: None, task: None, params: [0.4, 0.2, 0.1], q: vec![0.3, -0.7, 0.5, 1.1, 0.4, -0.2] };
    let j = eval_matrix(&derived.jacobian, &robot, &t);
    let det = analysis.square.expect("square").det.expand().eval(&|a| atom_value(&robot, &t, a));
    assert!((det - j.determinant()).abs() < 1e-12, "det {det} but the Jacobian's is {}", j.determinant());
}

/// The gallery's robots (`src/lib.rs` of the workspace), read as the macro reads them: both
/// forms the code generator chooses between, the closed forms and the staged chain, come
/// from one derived model and must agree, so a bug on either path fails here whichever one
/// the generator picks for a method.
#[test]
fn closed_forms_and_the_staged_chain_agree_on_the_gallery() {
    let gallery = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../src/lib.rs")).expect("the gallery");
    let mut blocks = 0;
    for block in gallery.split("jacobian::robot! {").skip(1) {
        let body = &block[..block.find("\n}").expect("a robot! block ends with a closing brace")];
        let tokens: proc_macro2::TokenStream = body.parse().expect("tokens");
        let input: crate::parse::ast::RobotInput = syn::parse2(tokens).expect("parses");
        let robot = crate::lower::lower(crate::check::check(&input).expect("checks"));
        let model = crate::derive::derive(&robot, &Budget::new(crate::derive::ALGEBRA_WORK, crate::derive::ALGEBRA_TIME)).expect("derives");
        let derived = model.derived.as_ref().expect("the gallery has closed forms");
        let n = robot.dof();
        for k in 0..5 {
            let t = TableSpec {
                standard: false,
                order: vec![0, 1, 2, 3],
                rows: Vec::new(),
                tool: None,
                base: None,
                task: None,
                params: [0.3 + 0.1 * k as f64, 0.7, 0.45],
                q: (0..n).map(|i| 0.37 * (i + 1) as f64 - 1.1 + 0.5 * k as f64).collect(),
            };
            let (pose, jacobian, tool) = eval_staged(&robot, &t, &model);
            let flat = |m: &Matrix4<f64>| DMatrix::from_column_slice(4, 4, m.as_slice());
            let what = robot.name.to_string();
            assert_close(&format!("{what} pose"), &flat(&eval_frame(&derived.pose, &robot, &t)), &flat(&pose), 1e-12).expect("pose");
            assert_close(&format!("{what} jacobian"), &eval_matrix(&derived.jacobian, &robot, &t), &jacobian, 1e-12).expect("jacobian");
            assert_close(&format!("{what} jacobian_tool"), &eval_matrix(&derived.jacobian_tool, &robot, &t), &tool, 1e-12).expect("jacobian_tool");
        }
        blocks += 1;
    }
    assert!(blocks >= 8, "found {blocks} robots in the gallery");
}

/// A six-joint arm as vendors build them: revolute joints, twists of 0 or +-90 degrees,
/// lengths that are often zero, any tool and base, the full task in {B} or {T}.
fn six_joint_arm() -> impl Strategy<Value = TableSpec> {
    let quarter = prop::sample::select(vec![0i32, 1, -1, 1, -1, 2]).prop_map(|k| Cell::new(format!("{}deg", 90 * k), f64::from(k) * PI / 2.0));
    let arm_row = (quarter, length_cell(), length_cell(), prop::sample::select(vec![1.0f64, -1.0]))
        .prop_map(|(alpha, a, fixed, sign)| RowSpec { alpha, a, fixed, revolute: true, sign, offset: Cell::new("0", 0.0) });
    (
        any::<bool>(),
        prop::collection::vec(arm_row, 6),
        frame_row(),
        frame_row(),
        any::<bool>(),
        prop::array::uniform3(0.2..1.5f64),
        prop::collection::vec(-3.1..3.1f64, 6),
    )
        .prop_map(|(standard, rows, tool, base, in_tool, params, q)| {
            let mut t = TableSpec { standard, order: vec![0, 1, 2, 3], rows, tool, base, task: Some((vec![0, 1, 2, 3, 4, 5], in_tool)), params, q };
            t.limit_constant_angles();
            t
        })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    /// The closed-form inverse and joint rates of a six-joint arm (the triangular solve in the
    /// frame where its Jacobian splits finest), evaluated as emitted:
    /// wherever their guards pass, inverse times the reference Jacobian (central differences
    /// of the numeric chain) is the identity, and J qd reproduces the task velocity.
    #[test]
    fn six_joint_arms_invert_the_numeric_chains_jacobian(t in six_joint_arm()) {
        use crate::formulas::{dag::Node, Solve};
        let robot = robot_of(&t).map_err(|e| TestCaseError::fail(format!("{e}\n{}", t.source())))?;
        let budget = Budget::new(crate::derive::ALGEBRA_WORK, crate::derive::ALGEBRA_TIME);
        let model = match crate::derive::derive(&robot, &budget) {
            Ok(model) => model,
            // Refused as singular everywhere: the numeric chain agrees (rank below 6 here).
            Err(e) if e.to_string().contains("singular everywhere") => {
                let rank = t.jacobian_fd().svd(false, false).singular_values.iter().filter(|&&s| s > 1e-6).count();
                prop_assert!(rank < 6, "refused as singular everywhere, but J has rank 6 here: {e}\n{}", t.source());
                return Ok(());
            }
            Err(e) => return Err(TestCaseError::fail(format!("{e}\n{}", t.source()))),
        };
        let Some(square) = crate::formulas::formulas(&model).square else { return Ok(()) };
        if std::env::var("DH_TRACE").is_ok() {
            let how = match &square.solve { Solve::Triangular { .. } => "triangular", Solve::Adjugate { .. } => "adjugate", Solve::Lu { .. } => "lu" };
            eprintln!("{how}: {}", t.source());
        }
        let (inverse, rates) = match &square.solve {
            Solve::Triangular { inverse, joint_rates } => (inverse, joint_rates),
            Solve::Adjugate { .. } | Solve::Lu { .. } => return Ok(()),
        };
        let reference = t.forward(&t.q[..6]);
        let fd = t.jacobian_fd();
        let task = if t.task.as_ref().is_some_and(|(_, tool)| *tool) { tool_frame(&fd, &reference) } else { fd };
        let v = [0.3, -0.2, 0.5, -0.7, 0.1, 0.4];
        let leaf = |node: &Node| match *node {
            Node::Param(i) => t.params.get(i as usize).copied().unwrap_or(0.55),
            Node::Joint(j) => t.q[j as usize],
            Node::Trig(b, TrigFn::Sin) => base_value(&robot, &t, b as usize).sin(),
            Node::Trig(b, _) => base_value(&robot, &t, b as usize).cos(),
            Node::Input(0, j) => v[j as usize],
            _ => f64::NAN,
        };
        let tol = f64::EPSILON.sqrt();
        // As the emitted code: NaN counts as negligible.
        let singular = inverse.guards.iter().any(|&(value, scale)| {
            let (value, scale) = (inverse.dag.eval(value, &leaf), inverse.dag.eval(scale, &leaf));
            value.is_nan() || value.abs() <= tol * scale
        });
        if singular {
            return Ok(());
        }
        let inv = DMatrix::from_fn(6, 6, |r, c| inverse.dag.eval(inverse.outputs[r * 6 + c], &leaf));
        let size = inv.amax() * task.amax().max(1.0);
        let identity_error = (&inv * &task - DMatrix::<f64>::identity(6, 6)).amax();
        prop_assert!(identity_error <= 1e-6 * size.max(1.0), "inverse * J - I = {identity_error:e} (|inv| |J| = {size:e})\n{}", t.source());
        let qd = nalgebra::DVector::from_fn(6, |r, _| rates.dag.eval(rates.outputs[r], &leaf));
        let residual = (&task * &qd - nalgebra::DVector::from_column_slice(&v)).amax();
        prop_assert!(residual <= 1e-6 * size.max(1.0), "J qd - v = {residual:e}\n{}", t.source());
    }
}
