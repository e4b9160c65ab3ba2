//! The macro never panics: [`crate::expand`] is fed generated inputs (random token soups,
//! soups shaped like entries, and mutations of the gallery's valid tables) and must return
//! `Ok` or a `syn::Error` every time. A panic is a bug ("proc macro panicked" is all the user
//! would see), so the test fails and prints the inputs that panicked.
//!
//! `FUZZ_CASES` and `FUZZ_SEED` override the number of cases and the seed, e.g.
//! `FUZZ_CASES=2000000 cargo test -p jacobian-macros --release fuzz -- --nocapture`, and
//! `FUZZ_HISTOGRAM=1` prints how often each error message came up (which rules the inputs
//! reach). About one case in eleven expands to a robot; the rest are errors.

use proc_macro2::{Delimiter, Group, Ident, Literal, Punct, Spacing, Span, TokenStream, TokenTree};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::time::{Duration, Instant};

/// xorshift64*: reproducible without a dependency.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }

    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }

    fn chance(&mut self, percent: u64) -> bool {
        self.next() % 100 < percent
    }

    fn pick<T: Copy>(&mut self, items: &[T]) -> T {
        items[self.below(items.len())]
    }
}

const IDENTS: &[&str] = &[
    "struct", "pub", "crate", "self", "Self", "fn", "in", "type", "convention", "params", "links", "tool", "base",
    "task", "generate", "modified", "standard", "craig", "alpha", "a", "d", "theta", "th", "vx", "vy", "vz", "wx",
    "wy", "wz", "det", "inverse", "joint_rates", "singularity", "pi", "deg", "rad", "q", "q1", "q2", "q3", "q4",
    "q5", "q6", "q7", "q13", "l1", "l2", "l3", "a2", "a3", "d3", "d4", "d33", "x", "T", "_", "TwoLink", "θ",
    "snap", "limits", "urdf", "tip", "xyz", "rpy", "roll", "pitch", "yaw", "phi", "psi", "hessian", "manipulability_gradient",
    "joints", "forward", "transform", "prismatic", "revolute", "sin", "cos", "tan", "sqrt", "atan2",
];

const LITERALS: &[&str] = &[
    "0", "1", "2", "-1", "0.4318", "0.15005", "1e-3", "2.5E2", "90deg", "-90deg", "180deg", "45deg", "12.5deg",
    "360deg", "1e400", "1e-400", "90dg", "90rad", "1u8", "1f64", "0x10", "1_000", "0.0", "1.", "3.14159",
    "340282366920938463463374607431768211455", "170141183460469231731687303715884105727deg",
    "99999999999999999999999999999999999999", "0.000000000000000000000000000000000000001", "1e38", "1e-38",
    "18446744073709551616", "9223372036854775808", "4294967296", "\"text\"", "'c'", "b\"bytes\"", "true", "1e9deg", "7.5e-1",
];

const PUNCTS: &[char] = &[',', ';', ':', '+', '-', '*', '/', '#', '!', '<', '>', '=', '&', '.', '?', '@', '%', '^', '|'];

fn literal(text: &str) -> TokenTree {
    match text.parse::<TokenStream>().ok().and_then(|t| t.into_iter().next()) {
        Some(t) => t,
        None => TokenTree::Literal(Literal::u8_unsuffixed(0)),
    }
}

fn ident(text: &str) -> TokenTree {
    match text.parse::<TokenStream>().ok().and_then(|t| t.into_iter().next()) {
        Some(TokenTree::Ident(i)) => TokenTree::Ident(i),
        _ => TokenTree::Ident(Ident::new("x", Span::call_site())),
    }
}

fn random_leaf(rng: &mut Rng) -> TokenTree {
    match rng.below(10) {
        0..=4 => ident(rng.pick(IDENTS)),
        5..=7 => literal(rng.pick(LITERALS)),
        _ => {
            let spacing = if rng.chance(20) { Spacing::Joint } else { Spacing::Alone };
            TokenTree::Punct(Punct::new(rng.pick(PUNCTS), spacing))
        }
    }
}

fn random_group(rng: &mut Rng, depth: usize) -> TokenTree {
    let delimiter = rng.pick(&[Delimiter::Parenthesis, Delimiter::Bracket, Delimiter::Brace, Delimiter::None]);
    TokenTree::Group(Group::new(delimiter, soup(rng, depth + 1, 8)))
}

/// Random tokens, with nested groups up to a small depth.
fn soup(rng: &mut Rng, depth: usize, max_len: usize) -> TokenStream {
    let len = rng.below(max_len + 1);
    (0..len)
        .map(|_| if depth < 3 && rng.chance(15) { random_group(rng, depth) } else { random_leaf(rng) })
        .collect()
}

/// `struct Name;` followed by entries whose values are soups, so that more inputs get past
/// the first token.
fn shaped_soup(rng: &mut Rng) -> TokenStream {
    let mut out: TokenStream = "pub struct Fuzz;".parse().unwrap_or_default();
    for _ in 0..rng.below(6) {
        let key = rng.pick(&["convention", "params", "links", "tool", "base", "task", "generate", "parms"]);
        out.extend([ident(key), TokenTree::Punct(Punct::new(':', Spacing::Alone))]);
        let value = match key {
            "links" => TokenTree::Group(Group::new(Delimiter::Bracket, rows_soup(rng))),
            "tool" | "base" => TokenTree::Group(Group::new(Delimiter::Parenthesis, soup(rng, 1, 6))),
            _ => random_group(rng, 1),
        };
        if rng.chance(80) {
            out.extend([value]);
        } else {
            out.extend(soup(rng, 1, 5));
        }
        if rng.chance(90) {
            out.extend([TokenTree::Punct(Punct::new(';', Spacing::Alone))]);
        }
    }
    out
}

fn rows_soup(rng: &mut Rng) -> TokenStream {
    let mut out = TokenStream::new();
    let header: TokenStream = "(alpha, a, d, theta),".parse().unwrap_or_default();
    if rng.chance(70) {
        out.extend(header);
    }
    for _ in 0..rng.below(5) {
        let cells: TokenStream = (0..rng.below(6))
            .flat_map(|_| {
                let mut cell = vec![random_leaf(rng)];
                if rng.chance(30) {
                    cell.push(TokenTree::Punct(Punct::new(rng.pick(&['+', '-', '*', '/']), Spacing::Alone)));
                    cell.push(random_leaf(rng));
                }
                cell.push(TokenTree::Punct(Punct::new(',', Spacing::Alone)));
                cell
            })
            .collect();
        out.extend([TokenTree::Group(Group::new(Delimiter::Parenthesis, cells)), TokenTree::Punct(Punct::new(',', Spacing::Alone))]);
    }
    out
}

/// A token tree as an editable tree.
#[derive(Clone)]
enum Node {
    Leaf(TokenTree),
    Group(Delimiter, Vec<Node>),
}

fn to_nodes(tokens: TokenStream) -> Vec<Node> {
    tokens
        .into_iter()
        .map(|t| match t {
            TokenTree::Group(g) => Node::Group(g.delimiter(), to_nodes(g.stream())),
            other => Node::Leaf(other),
        })
        .collect()
}

fn to_tokens(nodes: &[Node]) -> TokenStream {
    nodes
        .iter()
        .map(|n| match n {
            Node::Leaf(t) => t.clone(),
            Node::Group(d, inner) => TokenTree::Group(Group::new(*d, to_tokens(inner))),
        })
        .collect()
}

/// Every list in the tree (the top level and each group's contents), by path.
fn lists(nodes: &[Node], path: &mut Vec<usize>, out: &mut Vec<Vec<usize>>) {
    out.push(path.clone());
    for (i, n) in nodes.iter().enumerate() {
        if let Node::Group(_, inner) = n {
            path.push(i);
            lists(inner, path, out);
            path.pop();
        }
    }
}

fn list_at<'a>(nodes: &'a mut Vec<Node>, path: &[usize]) -> &'a mut Vec<Node> {
    match path.split_first() {
        None => nodes,
        Some((&i, rest)) => match &mut nodes[i] {
            Node::Group(_, inner) => list_at(inner, rest),
            Node::Leaf(_) => unreachable!("paths only lead through groups"),
        },
    }
}

/// One random edit: delete, duplicate, swap, replace or insert a token (or a whole group),
/// or replace a literal or identifier by another of its kind.
fn mutate(rng: &mut Rng, nodes: &mut Vec<Node>) {
    let mut all = Vec::new();
    lists(nodes, &mut Vec::new(), &mut all);
    let path = all[rng.below(all.len())].clone();
    let list = list_at(nodes, &path);
    if list.is_empty() {
        list.push(Node::Leaf(random_leaf(rng)));
        return;
    }
    let i = rng.below(list.len());
    match rng.below(8) {
        0 => {
            list.remove(i);
        }
        1 => {
            let copy = list[i].clone();
            let times = if rng.chance(5) { 20 } else { 1 };
            for _ in 0..times {
                list.insert(i, copy.clone());
            }
        }
        2 => {
            let j = rng.below(list.len());
            list.swap(i, j);
        }
        3 => list[i] = Node::Leaf(random_leaf(rng)),
        4 => list.insert(i, Node::Leaf(random_leaf(rng))),
        5 => {
            // Same kind: a number for a number, a name for a name.
            list[i] = match &list[i] {
                Node::Leaf(TokenTree::Literal(_)) => Node::Leaf(literal(rng.pick(LITERALS))),
                Node::Leaf(TokenTree::Ident(_)) => Node::Leaf(ident(rng.pick(IDENTS))),
                Node::Group(d, inner) => Node::Group(rng.pick(&[*d, Delimiter::Parenthesis, Delimiter::Bracket, Delimiter::None]), inner.clone()),
                other => other.clone(),
            };
        }
        6 => {
            list.truncate(i);
        }
        _ => {
            let group = to_nodes(TokenStream::from(random_group(rng, 2)));
            list.splice(i..i, group);
        }
    }
}

/// Cells that are valid, or nearly: mutating a table with these keeps many of them valid,
/// so that the checks, the algebra and the code generation are exercised too.
const CELLS: &[&str] = &[
    "0", "0", "l1", "-l2", "2*l1", "l1 + 0.5", "q1", "-q2", "q3 - 90deg", "q4 + 0.1", "q5 + pi/2", "q6", "90deg",
    "-90deg", "180deg", "270deg", "pi/2", "-pi", "2*pi", "12.5deg", "pi/3", "0.4318", "-0.0825", "1e-3", "0.1 + 0.2",
    "l1 - l1", "q1 - q1", "2*q2", "q2 + q3", "a2", "d3 + q3", "(q1)", "-(-q2)", "45deg + 45deg", "1/3",
];

fn cell_tokens(text: &str) -> Vec<Node> {
    to_nodes(text.parse().unwrap_or_default())
}

/// Replaces one cell of one parenthesised row (table, tool or base) by a cell from [`CELLS`],
/// or the task's rows, the convention or the generate entry by other valid choices.
fn mutate_cell(rng: &mut Rng, nodes: &mut Vec<Node>) {
    let mut rows: Vec<Vec<usize>> = Vec::new();
    collect_rows(nodes, &mut Vec::new(), &mut rows);
    if rows.is_empty() || rng.chance(15) {
        mutate_entry(rng, nodes);
        return;
    }
    let path = rows[rng.below(rows.len())].clone();
    let (last, parent) = path.split_last().map(|(l, p)| (*l, p.to_vec())).unwrap_or((0, Vec::new()));
    let list = list_at(nodes, &parent);
    let Some(Node::Group(_, cells)) = list.get_mut(last) else { return };
    let mut split: Vec<Vec<Node>> = vec![Vec::new()];
    for n in cells.drain(..) {
        match &n {
            Node::Leaf(TokenTree::Punct(p)) if p.as_char() == ',' => split.push(Vec::new()),
            _ => split.last_mut().map(|c| c.push(n)).unwrap_or(()),
        }
    }
    let k = rng.below(split.len());
    split[k] = cell_tokens(rng.pick(CELLS));
    for (i, cell) in split.into_iter().enumerate() {
        if i > 0 {
            cells.push(Node::Leaf(TokenTree::Punct(Punct::new(',', Spacing::Alone))));
        }
        cells.extend(cell);
    }
}

/// Paths of the parenthesised groups that hold cells (skipping attributes and header rows).
fn collect_rows(nodes: &[Node], path: &mut Vec<usize>, out: &mut Vec<Vec<usize>>) {
    for (i, n) in nodes.iter().enumerate() {
        if let Node::Group(d, inner) = n {
            path.push(i);
            let header = inner.iter().any(|n| matches!(n, Node::Leaf(TokenTree::Ident(id)) if id == "alpha"));
            if *d == Delimiter::Parenthesis && !header {
                out.push(path.clone());
            } else if *d == Delimiter::Bracket {
                collect_rows(inner, path, out);
            }
            path.pop();
        }
    }
}

/// Replaces (or adds) the `convention`, `task` or `generate` entry by another valid one.
fn mutate_entry(rng: &mut Rng, nodes: &mut Vec<Node>) {
    let (key, text) = match rng.below(3) {
        0 => ("convention", rng.pick(&["convention: modified;", "convention: standard;"]).to_string()),
        1 => {
            let rows: Vec<&str> = ["vx", "vy", "vz", "wx", "wy", "wz"].into_iter().filter(|_| rng.chance(50)).collect();
            ("task", format!("task: [{}] in {};", rows.join(", "), rng.pick(&["base", "tool"])))
        }
        _ => {
            let items: Vec<&str> = ["det", "inverse", "joint_rates", "singularity"].into_iter().filter(|_| rng.chance(50)).collect();
            ("generate", format!("generate: {};", items.join(", ")))
        }
    };
    let is_semicolon = |n: &Node| matches!(n, Node::Leaf(TokenTree::Punct(p)) if p.as_char() == ';');
    let start = nodes.iter().position(|n| matches!(n, Node::Leaf(TokenTree::Ident(id)) if id == key));
    let range = start.and_then(|at| Some(at..at + nodes[at..].iter().position(is_semicolon)? + 1));
    let range = range.unwrap_or(nodes.len()..nodes.len());
    nodes.splice(range, cell_tokens(&text));
}

/// The bodies of the gallery's `robot! { ... }` invocations, plus a few small tables that
/// reach the rest of the grammar (prismatic joints, base and tool rows, `generate`).
fn seeds() -> (Vec<TokenStream>, Vec<TokenStream>) {
    let gallery: TokenStream = include_str!("../../../src/lib.rs").parse().unwrap_or_default();
    let trees: Vec<TokenTree> = gallery.into_iter().collect();
    let mut bodies: Vec<TokenStream> = trees
        .windows(2)
        .filter_map(|w| match w {
            [TokenTree::Punct(p), TokenTree::Group(g)] if p.as_char() == '!' && g.delimiter() == Delimiter::Brace => {
                Some(g.stream())
            }
            _ => None,
        })
        .collect();
    for small in SMALL_SEEDS {
        bodies.extend(small.parse::<TokenStream>().ok());
    }
    // Big robots (6 or 7 joints) cost much more to expand: they get their own, smaller share.
    let (big, small): (Vec<TokenStream>, Vec<TokenStream>) = bodies.into_iter().partition(|b| {
        let text = b.to_string();
        text.contains("q6")
    });
    (small, big)
}

const SMALL_SEEDS: &[&str] = &[
    "struct Slider; convention: standard; params: l1; links: [(theta, d, a, alpha), (q1, 0, l1, -90deg), (0, q2 + 0.1, 0, 0)]; base: (0, 0.5, 0, 0); tool: (pi/2, 0, 0, 0); task: [vx, vz] in tool;",
    "pub(crate) struct One; convention: modified; links: [(a, alpha, theta, d), (0, 0, -q1 + 12.5deg, 0)]; task: [wz]; generate: det, singularity;",
    "struct Cyl; convention: modified; params: h; links: [(alpha, a, d, theta), (0, 0, h, q1), (0, 0, q2, 0), (-90deg, 0, q3, 0)]; task: [vx, vy, vz] in base; generate: inverse, joint_rates;",
    "struct Polar; convention: standard; params: d1; links: [(theta, d, a, alpha), (q1, d1, 0, 90deg), (q2, 0, 0, -90deg), (0, -q3, 0, 0)]; task: [vx, vy, vz]; generate: ;",
    "struct Planar; params: l1, l2; joints: [th1, th2]; forward: [px = l1*cos(th1) + l2*cos(th1 + th2), py = l1*sin(th1) + l2*sin(th1 + th2)];",
    "struct Funcs; params: l; joints: [th, x: prismatic]; forward: [r = sqrt((l*cos(th) + x)^2 + 1), psi = atan2(l*sin(th), x) + tan(0.5*th) / (2 + x^2) - x^-2];",
    "struct Rpr; params: l3; joints: [th1, d2: prismatic, th3]; transform: [[cos(th1)*cos(th3), -cos(th1)*sin(th3), sin(th1), (d2 + l3)*sin(th1)], [sin(th1)*cos(th3), -sin(th1)*sin(th3), -cos(th1), -(d2 + l3)*cos(th1)], [sin(th3), cos(th3), 0, 0], [0, 0, 0, 1]]; task: [vx, phi, psi] in base;",
    "struct Snapped; convention: modified; links: [(alpha, a, d, theta), (0, 0, 0, q1), (1.5707963267949, 0.3, 0, q2), (1.5708, 0.2, 0.1, q3)]; tool: xyz(0, 0.1, 0) rpy(0, 1.5707963267949, 0); snap: 1e-5; limits: [(-170deg, 170deg), (-2, 2), (-3, 3)]; task: [vx, vy] in base; generate: manipulability_gradient;",
];

#[derive(Default, Debug)]
struct Stats {
    cases: usize,
    ok: usize,
    errors: usize,
    panics: Vec<String>,
    slowest: Duration,
    messages: std::collections::BTreeMap<String, usize>,
}

fn run_one(tokens: TokenStream, stats: &mut Stats) {
    let text = tokens.to_string();
    let start = Instant::now();
    let result = catch_unwind(AssertUnwindSafe(|| crate::expand(tokens)));
    stats.slowest = stats.slowest.max(start.elapsed());
    stats.cases += 1;
    match result {
        Ok(Ok(_)) => stats.ok += 1,
        Ok(Err(e)) => {
            stats.errors += 1;
            if std::env::var("FUZZ_HISTOGRAM").is_ok() {
                for e in e {
                    let m = e.to_string();
                    let key: String = m.chars().take(34).collect();
                    *stats.messages.entry(key).or_insert(0) += 1;
                }
            }
        }
        Err(_) => stats.panics.push(text),
    }
}

fn env_or(name: &str, default: u64) -> u64 {
    std::env::var(name).ok().and_then(|v| v.parse().ok()).unwrap_or(default)
}

#[test]
fn expand_never_panics() {
    let cases = env_or("FUZZ_CASES", 100_000) as usize;
    let mut rng = Rng(env_or("FUZZ_SEED", 0x5EED_1234_ABCD_0001) | 1);
    let (small, big) = seeds();
    assert!(small.len() >= 4 && !big.is_empty(), "the gallery was not found");
    let big_cases = (cases / 400).max(1);
    let start = Instant::now();
    let mut stats = Stats::default();
    for case in 0..cases {
        let tokens = match case % 10 {
            _ if case < big_cases => {
                let mut nodes = to_nodes(big[rng.below(big.len())].clone());
                if rng.chance(50) {
                    mutate_cell(&mut rng, &mut nodes);
                } else {
                    mutate(&mut rng, &mut nodes);
                }
                to_tokens(&nodes)
            }
            0 => soup(&mut rng, 0, 40),
            1..=3 => shaped_soup(&mut rng),
            _ => {
                let mut nodes = to_nodes(small[rng.below(small.len())].clone());
                for _ in 0..1 + rng.below(3) {
                    if rng.chance(50) {
                        mutate_cell(&mut rng, &mut nodes);
                    } else {
                        mutate(&mut rng, &mut nodes);
                    }
                }
                to_tokens(&nodes)
            }
        };
        run_one(tokens, &mut stats);
    }
    eprintln!(
        "fuzz: {} cases in {:.1?} ({} Ok, {} errors, {} panics; slowest case {:.1?})",
        stats.cases,
        start.elapsed(),
        stats.ok,
        stats.errors,
        stats.panics.len(),
        stats.slowest
    );
    for (m, n) in &stats.messages {
        eprintln!("{n:>7} {m}");
    }
    assert!(stats.panics.is_empty(), "expand panicked on {} inputs, e.g.:\n{}", stats.panics.len(), stats.panics.iter().take(5).cloned().collect::<Vec<_>>().join("\n"));
}

/// Found by hand while writing the fuzz: a cell whose value is exactly `i128::MIN` made
/// `symbolic::rational`'s gcd overflow (`i128::abs`). Such a value is now the f64 it
/// denotes (see `symbolic::number`), and the table expands.
#[test]
fn cell_equal_to_i128_min_expands_as_its_f64() {
    let body = "struct X; convention: modified; links: [(alpha, a, d, theta), (0, -18446744073709551616 * 9223372036854775808, 0, q1)];";
    let result = catch_unwind(AssertUnwindSafe(|| crate::expand(body.parse().unwrap_or_default())));
    assert!(matches!(result, Ok(Ok(_))));
}
