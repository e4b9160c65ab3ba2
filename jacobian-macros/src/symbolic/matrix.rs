//! Determinants, factored determinants and adjugates of small polynomial matrices.
//!
//! The factored determinant uses the zero pattern: when some k rows have all their non-zero
//! entries in k columns, det M = +-det(M[S,C]) * det(M[S',C']). Each block that does not
//! split further is expanded by cofactors and its monomial content (constants, link lengths,
//! single sines) pulled out, which is how the textbook forms appear: l1*l2*s2 for the 2R arm,
//! and a2 * s5 * (elbow factor) * (shoulder factor) for the PUMA 560.

use super::poly::Poly;
#[cfg(test)]
use super::poly::Atom;
use super::number::Number;
use super::trig::recombine;
use crate::symbolic::budget::{Budget, Spent};

pub type Matrix = Vec<Vec<Poly>>;

/// det M = constant * product of factors^exponent. Factors are recombined into textbook form
/// and have no monomial content left; single atoms (l1, s2) are factors of their own.
#[derive(Clone, Debug, PartialEq)]
pub struct Factored {
    pub constant: Number,
    pub factors: Vec<(Poly, u32)>,
}

impl Factored {
    fn one() -> Factored {
        Factored { constant: Number::ONE, factors: Vec::new() }
    }

    fn mul(mut self, other: Factored) -> Factored {
        self.constant = self.constant * other.constant;
        for (f, e) in other.factors {
            self.push(f, e);
        }
        self
    }

    fn push(&mut self, f: Poly, e: u32) {
        match self.factors.iter_mut().find(|(g, _)| *g == f) {
            Some(slot) => slot.1 += e,
            None => self.factors.push((f, e)),
        }
    }

    /// Splits a polynomial into constant * monomial atoms * the rest.
    pub fn of_poly(p: &Poly) -> Factored {
        if p.is_zero() {
            return Factored { constant: Number::ZERO, factors: Vec::new() };
        }
        let (mut c, mut m) = p.content();
        let Some(divided) = p.divide_monomial(c, &m) else {
            // A content that may be zero (an approximate coefficient within its error of
            // zero) is not pulled out: the polynomial is one factor.
            return Factored { constant: Number::ONE, factors: vec![(recombine(p), 1)] };
        };
        let mut rest = recombine(&divided);
        // Recombination can expose content the expanded form hid: over running sums of
        // parallel axes (`lower.rs`) s3 is s23*c2 - c23*s2 until it is recombined.
        let (c2, m2) = rest.content();
        if let (false, Some(divided)) = (m2.is_empty(), rest.divide_monomial(c2, &m2)) {
            rest = divided;
            c = c * c2;
            m.extend(m2);
        }
        if !c.is_integer() && rest.as_constant().is_none() {
            // A table of decimals (0.4318): the gcd leaves integers such as 4318; shift them
            // back to the table's scale so that the factor reads 0.4318*c2 + ...
            let shift = decimal_shift(&rest);
            if let Some(inverse) = shift.recip() {
                rest = rest.scale(inverse);
                c = c * shift;
            }
        }
        let mut out = Factored { constant: c, factors: Vec::new() };
        for (atom, e) in m {
            out.push(Poly::atom(atom), e);
        }
        if let Some(k) = rest.as_constant() {
            // An approximate remainder such as 1.0 (from f64 coefficients) is a constant.
            out.constant = out.constant * k;
        } else {
            // Recombination may expose a sign: keep the printed leading term positive.
            if rest.leading_is_negative() {
                out.constant = -out.constant;
                out.push(-&rest, 1);
            } else {
                out.push(rest, 1);
            }
        }
        out.sort();
        out
    }

    fn sort(&mut self) {
        // Monomial atoms (l1, s2) first, then the longer factors; deterministic order.
        self.factors.sort_by(|(a, _), (b, _)| (a.len(), a).cmp(&(b.len(), b)));
    }

    pub fn is_zero(&self) -> bool {
        self.constant.is_zero()
    }

    /// The product, expanded in normal form.
    pub fn expand(&self) -> Poly {
        let mut out = Poly::constant(self.constant);
        for (f, e) in &self.factors {
            out = &out * &f.to_normal().pow(*e);
        }
        out
    }

    /// Factors that depend on the configuration (not only on parameters) and can vanish: a
    /// reciprocal `1/u` never does (where u vanishes the expressions themselves are undefined,
    /// which the caller lists on its own).
    pub fn configuration_factors(&self) -> impl Iterator<Item = &Poly> {
        self.factors
            .iter()
            .map(|(f, _)| f)
            .filter(|f| f.atoms().iter().any(|a| super::func::moves(*a)))
            .filter(|f| !super::func::is_reciprocal(f))
    }
}

/// The power of ten just above the largest coefficient magnitude (1 if all are below 1).
fn decimal_shift(p: &Poly) -> Number {
    let max = p.terms().map(|(_, c)| c.abs()).max().unwrap_or(Number::ONE);
    let mut shift = Number::ONE;
    let ten = Number::int(10);
    while max >= shift && shift < Number::int(1_000_000_000_000) {
        shift = shift * ten;
    }
    shift
}

/// Cofactor expansion along the row with the fewest non-zero entries, in normal form.
pub fn det(m: &Matrix, budget: &Budget) -> Result<Poly, Spent> {
    let n = m.len();
    match n {
        0 => return Ok(Poly::int(1)),
        1 => return Ok(m[0][0].clone()),
        _ => {}
    }
    let row = (0..n).min_by_key(|&r| m[r].iter().filter(|e| !e.is_zero()).count()).unwrap_or(0);
    let mut out = Poly::zero();
    for col in 0..n {
        if m[row][col].is_zero() {
            continue;
        }
        let minor = det(&minor(m, row, col), budget)?;
        let term = budget.product(&m[row][col], &minor)?;
        out = if (row + col) % 2 == 0 { &out + &term } else { &out - &term };
    }
    Ok(out)
}

pub fn minor(m: &Matrix, row: usize, col: usize) -> Matrix {
    m.iter()
        .enumerate()
        .filter(|&(r, _)| r != row)
        .map(|(_, line)| line.iter().enumerate().filter(|&(c, _)| c != col).map(|(_, e)| e.clone()).collect())
        .collect()
}

/// The submatrix of the given rows and columns.
pub fn submatrix(m: &Matrix, rows: &[usize], cols: &[usize]) -> Matrix {
    rows.iter().map(|&r| cols.iter().map(|&c| m[r][c].clone()).collect()).collect()
}

/// A split of the matrix: rows S whose non-zeros lie in columns C, |S| = |C|.
fn find_split(m: &Matrix) -> Option<(Vec<usize>, Vec<usize>)> {
    let n = m.len();
    if n > 16 {
        return None;
    }
    let mut masks: Vec<u32> = (1..(1u32 << n) - 1).collect();
    masks.sort_by_key(|mask| mask.count_ones());
    for mask in masks {
        let cols: Vec<usize> = (0..n).filter(|c| mask & (1 << c) != 0).collect();
        let rows: Vec<usize> = (0..n)
            .filter(|&r| (0..n).all(|c| mask & (1 << c) != 0 || m[r][c].is_zero()))
            .collect();
        if rows.len() == cols.len() {
            return Some((rows, cols));
        }
    }
    None
}

/// The diagonal blocks of M's block-triangular form by its zero pattern, as (rows, columns),
/// in the order a triangular solve visits them: each block's rows have non-zeros only in its
/// own columns and those of the blocks before it, so M x = b is solved block by block with
/// each block's own adjugate, and det M is the product of the blocks' (up to sign). One
/// block of everything when M does not split.
pub fn triangular_blocks(m: &Matrix) -> Vec<(Vec<usize>, Vec<usize>)> {
    fn visit(m: &Matrix, rows: Vec<usize>, cols: Vec<usize>, out: &mut Vec<(Vec<usize>, Vec<usize>)>) {
        let Some((r, c)) = find_split(&submatrix(m, &rows, &cols)) else {
            out.push((rows, cols));
            return;
        };
        let first_rows: Vec<usize> = r.iter().map(|&i| rows[i]).collect();
        let first_cols: Vec<usize> = c.iter().map(|&i| cols[i]).collect();
        let rest_rows = rows.iter().copied().filter(|i| !first_rows.contains(i)).collect();
        let rest_cols = cols.iter().copied().filter(|i| !first_cols.contains(i)).collect();
        visit(m, first_rows, first_cols, out);
        visit(m, rest_rows, rest_cols, out);
    }
    let mut out = Vec::new();
    visit(m, (0..m.len()).collect(), (0..m.len()).collect(), &mut out);
    out
}

/// The determinant as a product of factors, splitting along the zero pattern first.
pub fn det_factored(m: &Matrix, budget: &Budget) -> Result<Factored, Spent> {
    let n = m.len();
    if n == 0 {
        return Ok(Factored::one());
    }
    // A row or column of zeros: the determinant is exactly zero.
    if m.iter().any(|row| row.iter().all(Poly::is_zero)) || (0..n).any(|c| m.iter().all(|row| row[c].is_zero())) {
        return Ok(Factored::of_poly(&Poly::zero()));
    }
    let Some((rows, cols)) = find_split(m) else {
        return Ok(Factored::of_poly(&det(m, budget)?));
    };
    let other_rows: Vec<usize> = (0..n).filter(|r| !rows.contains(r)).collect();
    let other_cols: Vec<usize> = (0..n).filter(|c| !cols.contains(c)).collect();
    let parity = rows.iter().sum::<usize>() + cols.iter().sum::<usize>();
    let sign = if parity % 2 == 0 { Number::ONE } else { -Number::ONE };
    let a = det_factored(&submatrix(m, &rows, &cols), budget)?;
    let b = det_factored(&submatrix(m, &other_rows, &other_cols), budget)?;
    let mut out = a.mul(b);
    out.constant = out.constant * sign;
    out.sort();
    Ok(out)
}

/// adj(M)[j][i] = (-1)^(i+j) det(minor(i, j)), so that M * adj(M) = det(M) * I.
pub fn adjugate(m: &Matrix, budget: &Budget) -> Result<Matrix, Spent> {
    let n = m.len();
    if n == 1 {
        return Ok(vec![vec![Poly::int(1)]]);
    }
    (0..n)
        .map(|j| {
            (0..n)
                .map(|i| {
                    let d = det(&minor(m, i, j), budget)?;
                    Ok(if (i + j) % 2 == 0 { d } else { -&d })
                })
                .collect()
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::symbolic::poly::Angle;

    fn s(i: usize) -> Poly {
        Poly::atom(Atom::sin(Angle::base(i)))
    }
    fn c(i: usize) -> Poly {
        Poly::atom(Atom::cos(Angle::base(i)))
    }
    fn l(i: u16) -> Poly {
        Poly::atom(Atom::Param(i))
    }

    /// Craig's 3J of the 2R arm: [[l1 s2, 0], [l1 c2 + l2, l2]].
    fn two_link_tool() -> Matrix {
        vec![vec![&l(0) * &s(1), Poly::zero()], vec![&(&l(0) * &c(1)) + &l(1), l(1)]]
    }

    /// The UR5's Jacobian in {4} about the origin of {4} has this zero pattern: it splits
    /// into q1 and q6 from rows 1 and 3, then q5 from row 5, q2 and q3 from rows 0 and 2, and
    /// q4 from row 4.
    #[test]
    fn a_sparse_matrix_splits_into_the_blocks_of_its_triangular_solve() {
        let x = || l(0);
        let o = Poly::zero;
        let m: Matrix = vec![
            vec![x(), x(), x(), o(), o(), x()],
            vec![x(), o(), o(), o(), o(), x()],
            vec![x(), x(), x(), o(), o(), o()],
            vec![x(), o(), o(), o(), o(), x()],
            vec![o(), x(), x(), x(), o(), x()],
            vec![x(), o(), o(), o(), x(), o()],
        ];
        let blocks = triangular_blocks(&m);
        assert_eq!(blocks, vec![(vec![1, 3], vec![0, 5]), (vec![5], vec![4]), (vec![0, 2], vec![1, 2]), (vec![4], vec![3])]);
        // Every block's rows are zero in the columns of the blocks after it.
        for (i, (rows, _)) in blocks.iter().enumerate() {
            for (_, later) in &blocks[i + 1..] {
                assert!(rows.iter().all(|&r| later.iter().all(|&c| m[r][c].is_zero())));
            }
        }
        // A full matrix is one block.
        let full: Matrix = vec![vec![x(), x()], vec![x(), x()]];
        assert_eq!(triangular_blocks(&full), vec![(vec![0, 1], vec![0, 1])]);
    }

    #[test]
    fn det_of_2r_tool_jacobian_is_l1_l2_s2_factored() {
        let f = det_factored(&two_link_tool(), &Budget::unlimited()).unwrap();
        assert_eq!(f.constant, Number::ONE);
        let factors: Vec<Poly> = f.factors.iter().map(|(p, _)| p.clone()).collect();
        assert_eq!(factors, vec![l(0), l(1), s(1)]);
        assert_eq!(f.expand(), &(&l(0) * &l(1)) * &s(1));
    }

    #[test]
    fn adjugate_times_matrix_is_det_times_identity() {
        let m = vec![
            vec![c(0), -&s(0), l(0)],
            vec![s(0), c(0), l(1)],
            vec![Poly::zero(), &l(0) * &s(1), Poly::int(1)],
        ];
        let adj = adjugate(&m, &Budget::unlimited()).unwrap();
        let d = det(&m, &Budget::unlimited()).unwrap();
        for i in 0..3 {
            for j in 0..3 {
                let mut e = Poly::zero();
                for k in 0..3 {
                    e = &e + &(&m[i][k] * &adj[k][j]);
                }
                let expected = if i == j { d.clone() } else { Poly::zero() };
                assert_eq!(e, expected, "entry ({i},{j})");
            }
        }
    }

    #[test]
    fn block_split_and_full_expansion_agree() {
        // [[A, 0], [B, C]] with 1x1 and 2x2 blocks, rows permuted.
        let m = vec![
            vec![l(0), &c(0) * &l(1), s(2)],
            vec![&l(1) * &s(1), Poly::zero(), Poly::zero()],
            vec![c(1), s(0), &c(2) * &l(0)],
        ];
        let f = det_factored(&m, &Budget::unlimited()).unwrap();
        assert_eq!(f.expand(), det(&m, &Budget::unlimited()).unwrap());
        assert!(f.factors.len() >= 3, "split into factors: {f:?}");
    }

    #[test]
    fn singular_pattern_gives_zero() {
        let m = vec![vec![l(0), l(1)], vec![Poly::zero(), Poly::zero()]];
        assert!(det_factored(&m, &Budget::unlimited()).unwrap().is_zero());
    }
}
