//! The groups of coordinates that a system's matrices do not couple: the
//! connected components of their entries off the diagonal that are not
//! zero. The compressor without products of inertia falls into its motions
//! in the x-z plane (X, Z, theta) and out of it (Y, phi, psi): its springs
//! stand symmetric in y, so the sums that would couple them cancel exactly.
//!
//! An elimination without a pivot across groups (a Cholesky or LDL^T
//! factor, an LU with partial pivoting) does on the whole matrix what it does
//! on each group: the multipliers and updates across groups are exact
//! zeros, and a pivot is never taken from another group's rows, which hold
//! zeros in the column. So the steady state and the conditioning checks work
//! group by group, at a fixed size whose loops unroll.

use nalgebra::SMatrix;

/// The coordinates of a system with `N` coordinates, in groups.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Groups<const N: usize> {
    /// The coordinates, group after group, each group in ascending order.
    order: [usize; N],
    /// Where each group ends in `order`.
    ends: [usize; N],
    /// The number of groups.
    count: usize,
}

/// Work on one group of coordinates by a routine of a fixed size `M`: the
/// group's own size for those the models have (1, 2, 3 and 6), whose loops
/// then unroll, else `N`, the group then holding `len < M` coordinates (pad
/// with an identity).
pub(crate) trait GroupWork<const N: usize> {
    /// Does the work for the first `len` of `coordinates`; `false` stops at
    /// this group.
    fn group<const M: usize>(&mut self, coordinates: &[usize; M], len: usize) -> bool;
}

/// The first `M` coordinates of `group` (zeros past its end).
#[inline]
fn fixed<const M: usize>(group: &[usize]) -> [usize; M] {
    let mut coordinates = [0; M];
    for (c, g) in coordinates.iter_mut().zip(group) {
        *c = *g;
    }
    coordinates
}

impl<const N: usize> Groups<N> {
    /// The groups that none of `matrices` couples.
    pub(crate) fn of(matrices: [&SMatrix<f64, N, N>; 3]) -> Groups<N> {
        // Each coordinate's label: the smallest coordinate of its group so far.
        let mut label = [0; N];
        for (i, l) in label.iter_mut().enumerate() {
            *l = i;
        }
        for j in 0..N {
            for i in 0..j {
                // Bits of both entries of all three, but the sign: zero only
                // when each is +0 or -0 (a NaN couples).
                let bits = matrices.iter().fold(0, |bits, m| {
                    bits | m[(i, j)].to_bits() | m[(j, i)].to_bits()
                });
                if bits << 1 != 0 {
                    let (a, b) = (label[i], label[j]);
                    if b == j {
                        // j joins i's group (no coordinate but j has label j).
                        label[j] = a;
                    } else if a != b {
                        // Two groups meet: the larger label becomes the smaller.
                        let (low, high) = (a.min(b), a.max(b));
                        for l in label[..=j].iter_mut() {
                            if *l == high {
                                *l = low;
                            }
                        }
                    }
                }
            }
        }
        let mut groups = Groups {
            order: [0; N],
            ends: [0; N],
            count: 0,
        };
        let mut len = 0;
        for first in 0..N {
            if label[first] == first {
                for (i, l) in label.iter().enumerate().skip(first) {
                    if *l == first {
                        groups.order[len] = i;
                        len += 1;
                    }
                }
                groups.ends[groups.count] = len;
                groups.count += 1;
            }
        }
        groups
    }

    /// The number of groups.
    #[cfg(test)]
    pub(crate) fn count(&self) -> usize {
        self.count
    }

    /// `work` on each group in turn, while it returns `true`.
    #[inline]
    pub(crate) fn all(&self, work: &mut impl GroupWork<N>) -> bool {
        let mut start = 0;
        for &end in &self.ends[..self.count] {
            let group = &self.order[start..end];
            let done = match group.len() {
                1 => work.group(&fixed::<1>(group), 1),
                2 => work.group(&fixed::<2>(group), 2),
                3 => work.group(&fixed::<3>(group), 3),
                6 => work.group(&fixed::<6>(group), 6),
                len => work.group(&fixed::<N>(group), len),
            };
            if !done {
                return false;
            }
            start = end;
        }
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn groups_are_the_connected_components() {
        let mut m = SMatrix::<f64, 6, 6>::identity();
        let zero = SMatrix::<f64, 6, 6>::zeros();
        m[(0, 2)] = 1.0;
        m[(4, 2)] = -0.5;
        m[(5, 3)] = f64::NAN;
        m[(1, 3)] = -0.0;
        let groups = Groups::of([&zero, &m, &zero]);
        // {0, 2, 4}, {1} (a negative zero does not couple), {3, 5} (a NaN does).
        assert_eq!(groups.count(), 3);
        assert_eq!(groups.order, [0, 2, 4, 1, 3, 5]);
        assert_eq!(groups.ends[..3], [3, 4, 6]);
    }
}
