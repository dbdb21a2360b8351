//! A small dense two-phase simplex (Bland's rule) for the equilibrium that presses every finger most.

/// Pivots and reduced costs smaller than this count as zero.
const PIVOT_TOLERANCE: f64 = 1e-12;
/// A first phase ending with artificial values summing to at most this (relative to
/// the right-hand side's scale) counts as feasible: the equilibria at the required
/// friction hold only up to the equilibrium tolerance.
const FEASIBILITY_TOLERANCE: f64 = 1e-9;

/// Minimises `c . x` subject to `A x = b`, `x >= 0` (`A` by rows, `b >= 0`), by the
/// two-phase simplex method with Bland's rule (which cannot cycle).
///
/// Returns `None` when the problem is infeasible beyond [`FEASIBILITY_TOLERANCE`],
/// unbounded, or not solved within a generous pivot count; the caller then keeps
/// another answer. Meant for a few dozen variables and rows.
pub(super) fn minimize(a: &[Vec<f64>], b: &[f64], c: &[f64]) -> Option<Vec<f64>> {
    let (rows, n) = (a.len(), c.len());
    // Tableau: n structural columns, `rows` artificial ones, then the right-hand side.
    let width = n + rows + 1;
    let mut t: Vec<Vec<f64>> = (0..rows)
        .map(|r| {
            let mut row = vec![0.0; width];
            row[..n].copy_from_slice(&a[r]);
            row[n + r] = 1.0;
            row[width - 1] = b[r];
            row
        })
        .collect();
    let mut basis: Vec<usize> = (n..n + rows).collect();
    // Phase one: minimise the sum of the artificials.
    let mut cost = vec![0.0; width];
    cost[n..n + rows].iter_mut().for_each(|x| *x = 1.0);
    run(&mut t, &mut basis, &cost, n + rows)?;
    let scale = b.iter().fold(1.0f64, |m, x| m.max(x.abs()));
    let infeasibility: f64 = basis
        .iter()
        .zip(&t)
        .filter(|(&j, _)| j >= n)
        .map(|(_, row)| row[width - 1])
        .sum();
    if !(infeasibility <= FEASIBILITY_TOLERANCE * scale) {
        return None;
    }
    // Phase two on the structural columns only (artificials never enter again).
    let mut cost = vec![0.0; width];
    cost[..n].copy_from_slice(c);
    run(&mut t, &mut basis, &cost, n)?;
    let mut x = vec![0.0; n];
    for (row, &j) in t.iter().zip(&basis) {
        if j < n {
            x[j] = row[width - 1].max(0.0);
        }
    }
    Some(x)
}

/// Simplex iterations minimising `cost` with columns `0..enter_limit` allowed to enter;
/// `None` when unbounded or out of pivots.
fn run(t: &mut [Vec<f64>], basis: &mut [usize], cost: &[f64], enter_limit: usize) -> Option<()> {
    let width = cost.len();
    for _ in 0..5000 {
        // Reduced costs: cost_j - cost_B . column_j; Bland: the first negative one.
        let entering = (0..enter_limit).find(|&j| {
            if basis.contains(&j) {
                return false;
            }
            let reduced = cost[j]
                - t.iter()
                    .zip(basis.iter())
                    .map(|(row, &bj)| cost[bj] * row[j])
                    .sum::<f64>();
            reduced < -PIVOT_TOLERANCE
        });
        let Some(j) = entering else {
            return Some(());
        };
        // Ratio test, ties to the lowest basic index (Bland).
        let mut leave: Option<(usize, f64)> = None;
        for (r, row) in t.iter().enumerate() {
            if row[j] > PIVOT_TOLERANCE {
                let ratio = row[width - 1] / row[j];
                let better = match leave {
                    None => true,
                    Some((l, best)) => {
                        ratio < best - 1e-15 || (ratio <= best + 1e-15 && basis[r] < basis[l])
                    }
                };
                if better {
                    leave = Some((r, ratio));
                }
            }
        }
        let (r, _) = leave?;
        let pivot = t[r][j];
        t[r].iter_mut().for_each(|x| *x /= pivot);
        let pivot_row = t[r].clone();
        for (q, row) in t.iter_mut().enumerate() {
            if q != r && row[j] != 0.0 {
                let factor = row[j];
                row.iter_mut()
                    .zip(&pivot_row)
                    .for_each(|(x, p)| *x -= factor * p);
            }
        }
        basis[r] = j;
    }
    None
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn a_textbook_problem_and_an_infeasible_one() {
        // min -x - 2y s.t. x + y + s1 = 4, x + 3y + s2 = 6: optimum x = 3, y = 1.
        let a = vec![vec![1.0, 1.0, 1.0, 0.0], vec![1.0, 3.0, 0.0, 1.0]];
        let x = minimize(&a, &[4.0, 6.0], &[-1.0, -2.0, 0.0, 0.0]).unwrap();
        assert!(
            (x[0] - 3.0).abs() < 1e-12 && (x[1] - 1.0).abs() < 1e-12,
            "{x:?}"
        );
        // x + y = 1 and x + y = 2 together: infeasible.
        let a = vec![vec![1.0, 1.0], vec![1.0, 1.0]];
        assert!(minimize(&a, &[1.0, 2.0], &[0.0, 0.0]).is_none());
        // min -x with x - y = 0: unbounded.
        assert!(minimize(&[vec![1.0, -1.0]], &[0.0], &[-1.0, 0.0]).is_none());
    }
}
