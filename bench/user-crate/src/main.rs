//! What a user's crate gets: the gallery's PUMA 560 (Craig's numbers) and Panda tables
//! expanded by `robot!` here, in the binary that times them, beside SymForce 0.12's generated
//! Jacobians of the same robots (`bench/symforce/`) and the platform's per-joint `sin_cos`.
//!
//! Every figure is ns per call: the median over rounds of a pass over the configurations, one
//! call per configuration, inputs and outputs through `black_box`; a row's timings are
//! interleaved round by round, and its ratios are the medians of the rounds' ratios. Two sets of
//! configurations: 256 uniform in [-pi, pi) per joint, and one fixed configuration repeated.
//! The harness floor is a function that only copies its input into a matrix of the same
//! shape: what the loop, `black_box` and returning the matrix cost by themselves.
//! `run.sh` builds it four ways (with and without fat LTO, baseline x86-64 and x86-64-v3) and
//! prints one table.

use jacobian::nalgebra::SMatrix;
use std::hint::black_box;
use std::time::Instant;

#[path = "../../symforce/puma560_jacobian.rs"]
#[allow(unused_variables, clippy::all)] // SymForce's code as generated; the last joint does not move the tool origin
mod puma_sf;
#[path = "../../symforce/panda_jacobian.rs"]
#[allow(unused_variables, clippy::all)]
mod panda_sf;

jacobian::robot! {
    /// The PUMA 560 with Craig's numbers (the gallery's `Puma560Numeric`).
    pub struct Puma;
    convention: modified;
    links: [
        (alpha,  a,      d,       theta),
        (0,      0,      0,       q1),
        (-90deg, 0,      0,       q2),
        (0,      0.4318, 0.15005, q3),
        (-90deg, 0.0203, 0.4318,  q4),
        (90deg,  0,      0,       q5),
        (-90deg, 0,      0,       q6),
    ];
    generate: ;
}

jacobian::robot! {
    /// The Franka Emika Panda to its flange (the gallery's `Panda`).
    pub struct Panda;
    convention: modified;
    links: [
        (a,       d,     alpha,  theta),
        (0,       0.333, 0,      q1),
        (0,       0,     -90deg, q2),
        (0,       0.316, 90deg,  q3),
        (0.0825,  0,     90deg,  q4),
        (-0.0825, 0.384, -90deg, q5),
        (0,       0,     90deg,  q6),
        (0.088,   0,     90deg,  q7),
    ];
    tool: (0, 0.107, 0, 0);
    generate: ;
}

/// The angles and their sines and cosines, as `jacobian_sin_cos` takes them.
type Given<const N: usize> = ([f64; N], [(f64, f64); N]);

const ROUNDS: usize = 41;
const CONFIGS: usize = 256;

/// ns per call of `f` over `inputs` in one round: a pass over them, repeated.
fn round<I: Copy, O>(inputs: &[I], f: &mut impl FnMut(I) -> O) -> f64 {
    let reps = (200_000 / inputs.len()).max(1);
    let start = Instant::now();
    for _ in 0..reps {
        for &x in inputs {
            black_box(f(black_box(x)));
        }
    }
    start.elapsed().as_secs_f64() * 1e9 / (reps * inputs.len()) as f64
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// Several timings interleaved: each round times every one of them once, so that a burst of
/// another job's load on this shared machine falls on all of them alike. Each figure is the
/// median over rounds, and each ratio the median of the rounds' own ratios.
struct Interleaved<'a> {
    timers: Vec<Box<dyn FnMut() -> f64 + 'a>>,
    rounds: Vec<Vec<f64>>,
}

impl<'a> Interleaved<'a> {
    fn new() -> Self {
        Interleaved { timers: Vec::new(), rounds: Vec::new() }
    }

    /// Adds a timing; its index is the order of the calls.
    fn add<I: Copy + 'a, O>(&mut self, inputs: &'a [I], mut f: impl FnMut(I) -> O + 'a) {
        self.timers.push(Box::new(move || round(inputs, &mut f)));
    }

    fn run(&mut self) {
        self.rounds = (0..ROUNDS).map(|_| self.timers.iter_mut().map(|t| t()).collect()).collect();
    }

    fn ns(&self, i: usize) -> f64 {
        median(self.rounds.iter().map(|r| r[i]).collect())
    }

    /// The median over rounds of `f` of a round's timings.
    fn ratio(&self, f: impl Fn(&[f64]) -> f64) -> f64 {
        median(self.rounds.iter().map(|r| f(r)).collect())
    }
}

/// xorshift64*, uniform in [-pi, pi).
fn configs<const N: usize>(seed: u64) -> Vec<[f64; N]> {
    let mut s = seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1;
    let mut next = move || {
        s ^= s >> 12;
        s ^= s << 25;
        s ^= s >> 27;
        let x = s.wrapping_mul(0x2545_F491_4F6C_DD1D);
        ((x >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0) * std::f64::consts::PI
    };
    (0..CONFIGS).map(|_| std::array::from_fn(|_| next())).collect()
}

/// Ours behind a call the optimiser may not inline (diagnostic: the cost of inlining the
/// method into the timing loop).
#[inline(never)]
fn puma_called(r: &Puma<f64>, q: [f64; 6]) -> SMatrix<f64, 6, 6> {
    r.jacobian(&q)
}

/// `jacobian_sin_cos` behind a call the optimiser may not inline (its assembly is easy to find).
#[inline(never)]
fn puma_given(r: &Puma<f64>, q: &[f64; 6], s: &[(f64, f64); 6]) -> SMatrix<f64, 6, 6> {
    r.jacobian_sin_cos(q, s)
}

#[inline(never)]
fn panda_called(r: &Panda<f64>, q: [f64; 7]) -> SMatrix<f64, 6, 7> {
    r.jacobian(&q)
}

fn puma_sf(q: [f64; 6]) -> SMatrix<f64, 6, 6> {
    let mut j = SMatrix::zeros();
    puma_sf::sym::puma560_jacobian(q[0], q[1], q[2], q[3], q[4], q[5], Some(&mut j));
    j
}

fn panda_sf(q: [f64; 7]) -> SMatrix<f64, 6, 7> {
    let mut j = SMatrix::zeros();
    panda_sf::sym::panda_jacobian(q[0], q[1], q[2], q[3], q[4], q[5], q[6], Some(&mut j));
    j
}

/// One robot's row: ours, SymForce's, the trig floors and `jacobian_sin_cos`, f32.
fn row<const N: usize>(name: &str, inputs: &[[f64; N]], ours: impl Fn([f64; N]) -> SMatrix<f64, 6, N>, peer: impl Fn([f64; N]) -> SMatrix<f64, 6, N>, with_sin_cos: impl Fn(&[f64; N], &[(f64, f64); N]) -> SMatrix<f64, 6, N>, ours_f32: impl Fn([f32; N]) -> SMatrix<f32, 6, N>) {
    for (q, p) in inputs.iter().take(16).map(|&q| (ours(q), peer(q))) {
        assert!((q - p).amax() < 1e-12, "{name}: ours and SymForce's differ");
    }
    // By reference: the 16 N + 8 N bytes of a copy through black_box would be copied by a
    // memcpy call, which costs more than the method (the copy's wide loads of the previous
    // copy's overlapping stores are not forwarded).
    let sc: Vec<Given<N>> = inputs.iter().map(|&q| (q, jacobian::trig::sin_cos_f64(q))).collect();
    let sc: Vec<&Given<N>> = sc.iter().collect();
    let inputs32: Vec<[f32; N]> = inputs.iter().map(|q| q.map(|x| x as f32)).collect();
    let mut t = Interleaved::new();
    t.add(inputs, |q: [f64; N]| SMatrix::<f64, 6, N>::from_fn(|r, c| if r == 0 { q[c] } else { 0.0 }));
    t.add(inputs, &ours);
    t.add(inputs, &peer);
    t.add(inputs, |q: [f64; N]| q.map(f64::sin_cos));
    t.add(inputs, jacobian::trig::sin_cos_f64::<N>);
    t.add(&sc, |(q, s)| with_sin_cos(q, s));
    t.add(&inputs32, &ours_f32);
    t.add(&inputs32, jacobian::trig::sin_cos_f32s::<N>);
    t.run();
    let [floor, ours_ns, peer_ns, glibc, lanes, given, ours32, floor32] = std::array::from_fn(|i| t.ns(i));
    println!(
        "| {name} | {floor:.1} | {ours_ns:.1} | {peer_ns:.1} | {:.2}x | {glibc:.1} | {lanes:.1} | {given:.1} | {:.2}x | {ours32:.1} | {floor32:.1} | {:.2}x |",
        t.ratio(|r| r[2] / r[1]),
        t.ratio(|r| r[1] / (r[4] + r[5])),
        t.ratio(|r| r[6] / r[7])
    );
}

fn main() {
    let label = std::env::args().nth(1).unwrap_or_else(|| "this build".into());
    let (puma, panda) = (Puma::<f64>::new(), Panda::<f64>::new());
    let (puma32, panda32) = (Puma::<f32>::new(), Panda::<f32>::new());
    println!("## {label}");
    println!("| robot, configurations | harness floor [ns] | ours [ns] | SymForce [ns] | SymForce / ours | glibc sin_cos | lanes sin_cos_f64 | jacobian_sin_cos | ours / (lanes + sin_cos) | f32 ours | f32 sin_cos floor | f32 ours / floor |");
    println!("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|");
    let fixed6 = vec![[0.3, -0.7, 0.4, 1.1, -0.9, 0.6]; CONFIGS];
    let fixed7 = vec![[0.3, -0.7, 0.4, -1.9, -0.9, 1.6, 0.6]; CONFIGS];
    for (what, inputs) in [("256 random", configs::<6>(1)), ("fixed", fixed6.clone())] {
        row(&format!("PUMA 560, {what}"), &inputs, |q| puma.jacobian(&q), puma_sf, |q, s| puma.jacobian_sin_cos(q, s), |q| puma32.jacobian(&q));
    }
    for (what, inputs) in [("256 random", configs::<7>(2)), ("fixed", fixed7.clone())] {
        row(&format!("Panda, {what}"), &inputs, |q| panda.jacobian(&q), panda_sf, |q, s| panda.jacobian_sin_cos(q, s), |q| panda32.jacobian(&q));
    }
    // The methods inlined (as above) and behind a call that may not be inlined, interleaved.
    let (p6, p7) = (configs::<6>(1), configs::<7>(2));
    let s6: Vec<Given<6>> = p6.iter().map(|&q| (q, jacobian::trig::sin_cos_f64(q))).collect();
    let s6: Vec<&Given<6>> = s6.iter().collect();
    let mut t = Interleaved::new();
    t.add(&s6, |(q, s)| puma.jacobian_sin_cos(q, s));
    t.add(&s6, |(q, s)| puma_given(&puma, q, s));
    t.add(&p6, |q| puma.jacobian(&q));
    t.add(&p6, |q| puma_called(&puma, q));
    t.add(&p7, |q| panda.jacobian(&q));
    t.add(&p7, |q| panda_called(&panda, q));
    t.run();
    let [a, b, c, d, e, f] = std::array::from_fn(|i| t.ns(i));
    println!("inlined / behind a non-inlined call, 256 random: PUMA jacobian_sin_cos {a:.1} / {b:.1} ns, PUMA jacobian {c:.1} / {d:.1} ns, Panda jacobian {e:.1} / {f:.1} ns");
}
