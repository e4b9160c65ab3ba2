//! Where each joint may go: its limits, wrapping of continuous joints, and the pseudo-random
//! restart configurations drawn within the limits.
//!
//! Joint positions are in \[rad\] (revolute) or \[m\] (prismatic).

use crate::chain::Joint;
use crate::Real;

/// The positions one joint may take.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Range<T> {
    /// Within `[lo, hi]`, bounds included. A revolute joint's position may also move by whole
    /// turns to get inside (the same physical pose).
    Limited {
        /// Lower limit.
        lo: T,
        /// Upper limit.
        hi: T,
        /// Whether a whole turn leaves the pose as it is.
        revolute: bool,
    },
    /// A revolute joint without limits: kept in (-pi, pi].
    Continuous,
    /// A prismatic joint without limits: anywhere.
    Free,
}

/// How far from the seed a restart puts a prismatic joint without limits \[m\]: such a joint
/// has no range to draw from, and a metre is the size of the arms this is for.
const FREE_SPREAD: f64 = 1.0;

impl<T: Real> Range<T> {
    /// The range of a joint of kind `joint` with optional `(lower, upper)` limits; `None` if
    /// the limits are not finite or lower exceeds upper.
    pub(crate) fn new(joint: Joint, limits: Option<(f64, f64)>) -> Option<Self> {
        match (limits, joint) {
            (Some((lo, hi)), _) if lo.is_finite() && hi.is_finite() && lo <= hi => {
                Some(Range::Limited {
                    lo: T::lit(lo),
                    hi: T::lit(hi),
                    revolute: joint == Joint::Revolute,
                })
            }
            (Some(_), _) => None,
            (None, Joint::Revolute) => Some(Range::Continuous),
            (None, Joint::Prismatic) => Some(Range::Free),
        }
    }

    /// The position nearest to `q` that the joint may take: `q` itself when allowed; a
    /// revolute joint's `q` moved by whole turns when that lands within its limits, else
    /// clamped; a continuous joint's wrapped to (-pi, pi].
    pub(crate) fn project(&self, q: T) -> T {
        match self.admit(q) {
            Ok(x) | Err(x) => x,
        }
    }

    /// The limit that stops a joint on its way to `q`, if no whole turn brings `q` inside.
    pub(crate) fn blocking(&self, q: T) -> Option<T> {
        self.admit(q).err()
    }

    /// Both at once: `Ok` with the position the joint takes for `q` when `q` is allowed (as
    /// [`Range::project`] gives it), `Err` with the limit that stops it otherwise.
    pub(crate) fn admit(&self, q: T) -> Result<T, T> {
        match *self {
            Range::Limited { lo, hi, .. } => self.inside(q).ok_or_else(|| q.clamp(lo, hi)),
            Range::Continuous => Ok(wrap(q)),
            Range::Free => Ok(q),
        }
    }

    /// `q`, or for a revolute joint `q` moved by whole turns towards the middle, when that is
    /// within the limits.
    fn inside(&self, q: T) -> Option<T> {
        let Range::Limited { lo, hi, revolute } = *self else {
            return Some(q);
        };
        let turned = if revolute && !(lo <= q && q <= hi) {
            let mid = (lo + hi) * T::lit(0.5);
            q - T::two_pi() * ((q - mid) / T::two_pi()).round()
        } else {
            q
        };
        (lo <= turned && turned <= hi).then_some(turned)
    }

    /// `to - from`, the shorter way round for a continuous joint.
    pub(crate) fn difference(&self, to: T, from: T) -> T {
        match self {
            Range::Continuous => wrap(to - from),
            _ => to - from,
        }
    }

    /// A position for `unit` uniform in \[0, 1): across the limits, across (-pi, pi] for a
    /// continuous joint, and within [`FREE_SPREAD`] of `seed` for a free one.
    pub(crate) fn sample(&self, unit: T, seed: T) -> T {
        let spread = T::lit(FREE_SPREAD);
        let drawn = match *self {
            Range::Limited { lo, hi, .. } => lo + (hi - lo) * unit,
            Range::Continuous => -T::pi() + T::two_pi() * unit,
            Range::Free => seed - spread + (spread + spread) * unit,
        };
        // Rounding can put lo + (hi - lo) * unit a hair beyond hi.
        self.project(drawn)
    }
}

/// `q` in (-pi, pi] \[rad\], by whole turns.
pub(crate) fn wrap<T: Real>(q: T) -> T {
    // Most positions already are: without SSE4.1 `round` is a call into libm, which for the
    // continuous joints of a Kinova Gen3 was 3% of a tracked pose.
    if -T::pi() < q && q <= T::pi() {
        return q;
    }
    let w = q - T::two_pi() * (q / T::two_pi()).round();
    // Rounding to even at exactly +-pi, and the subtraction's own rounding, can leave w a hair
    // outside the half-open range.
    if w <= -T::pi() {
        w + T::two_pi()
    } else if w > T::pi() {
        w - T::two_pi()
    } else {
        w
    }
}

/// A splitmix64 generator (Steele, Lea and Flood 2014): tiny, no_std, and the same sequence on
/// every target for a given seed, so a solve can be replayed.
#[derive(Clone, Debug)]
pub(crate) struct SplitMix(u64);

impl SplitMix {
    pub(crate) fn new(seed: u64) -> Self {
        SplitMix(seed)
    }

    fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    /// Uniform in \[0, 1), from the top 53 bits.
    pub(crate) fn unit<T: Real>(&mut self) -> T {
        T::lit((self.next_u64() >> 11) as f64 / (1u64 << 53) as f64)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use core::f64::consts::PI;

    #[test]
    fn wrap_lands_in_the_half_open_turn_and_keeps_the_angle() {
        for &q in &[0.0, PI, -PI, 3.0 * PI, -3.0 * PI, 7.5, -7.5, 1e6, -1e-300] {
            let w = wrap(q);
            assert!(-PI < w && w <= PI, "{q} -> {w}");
            assert!((w.sin() - q.sin()).abs() < 1e-9 && (w.cos() - q.cos()).abs() < 1e-9);
        }
        assert_eq!(wrap(-PI), PI);
    }

    #[test]
    fn a_limited_revolute_joint_turns_inside_before_it_clamps() {
        let ur5 = Range::<f64>::new(Joint::Revolute, Some((-2.0 * PI, 2.0 * PI))).unwrap();
        // Beyond +2 pi, a whole turn back is the same pose inside the limits.
        assert!((ur5.project(7.0) - (7.0 - 2.0 * PI)).abs() < 1e-15);
        let panda = Range::<f64>::new(Joint::Revolute, Some((-2.8973, 2.8973))).unwrap();
        // 3.5 rad is -2.78 rad, inside; 3.0 rad is -3.28 rad, outside either way: clamped.
        assert!((panda.project(3.5) - (3.5 - 2.0 * PI)).abs() < 1e-15);
        assert_eq!(panda.project(3.0), 2.8973);
        assert_eq!(panda.project(-3.0), -2.8973);
        assert_eq!(panda.project(1.0), 1.0);
    }

    #[test]
    fn a_limited_prismatic_joint_clamps_and_a_free_one_goes_anywhere() {
        let slide = Range::<f64>::new(Joint::Prismatic, Some((0.0, 0.25))).unwrap();
        assert_eq!(slide.project(7.0), 0.25);
        assert_eq!(slide.project(-7.0), 0.0);
        let free = Range::<f64>::new(Joint::Prismatic, None).unwrap();
        assert_eq!(free.project(7.0), 7.0);
        assert_eq!(
            Range::<f64>::new(Joint::Revolute, None),
            Some(Range::Continuous)
        );
    }

    #[test]
    fn limits_that_are_not_an_interval_are_refused() {
        assert_eq!(Range::<f64>::new(Joint::Revolute, Some((1.0, -1.0))), None);
        assert_eq!(
            Range::<f64>::new(Joint::Revolute, Some((f64::NAN, 1.0))),
            None
        );
        assert_eq!(
            Range::<f64>::new(Joint::Prismatic, Some((0.0, f64::INFINITY))),
            None
        );
        assert!(Range::<f64>::new(Joint::Revolute, Some((0.5, 0.5))).is_some());
    }

    #[test]
    fn continuous_differences_go_the_short_way_round() {
        let c = Range::<f64>::Continuous;
        assert!((c.difference(3.0, -3.0) - (6.0 - 2.0 * PI)).abs() < 1e-15);
        let l = Range::Limited {
            lo: -4.0,
            hi: 4.0,
            revolute: true,
        };
        assert_eq!(l.difference(3.0, -3.0), 6.0);
    }

    #[test]
    fn samples_cover_the_range_and_stay_inside_it() {
        let mut rng = SplitMix::new(7);
        let range = Range::<f64>::new(Joint::Revolute, Some((-0.5, 2.0))).unwrap();
        let (mut low, mut high) = (f64::INFINITY, f64::NEG_INFINITY);
        for _ in 0..2000 {
            let q = range.sample(rng.unit(), 0.0);
            assert!((-0.5..=2.0).contains(&q));
            low = low.min(q);
            high = high.max(q);
        }
        assert!(low < -0.49 && high > 1.99);
        let free = Range::<f64>::Free;
        let q = free.sample(rng.unit(), 10.0);
        assert!((9.0..11.0).contains(&q));
    }

    #[test]
    fn the_generator_replays_for_a_seed() {
        let (mut a, mut b, mut c) = (SplitMix::new(3), SplitMix::new(3), SplitMix::new(4));
        let xs: [f64; 4] = core::array::from_fn(|_| a.unit());
        let ys: [f64; 4] = core::array::from_fn(|_| b.unit());
        let zs: [f64; 4] = core::array::from_fn(|_| c.unit());
        assert_eq!(xs, ys);
        assert_ne!(xs, zs);
        assert!(xs.iter().all(|x| (0.0..1.0).contains(x)));
    }
}
