//! Instructions per call of each generated method, counted by QEMU: run with `-icount
//! shift=0` (ci.sh does), virtual time advances by one tick of the instruction counter per
//! instruction, and SysTick counts virtual time. A block of exactly 1000 `nop`s calibrates
//! instructions per SysTick tick, so the figures do not depend on the board's clock. Without
//! `-icount` the numbers are host time in disguise and mean nothing.
//!
//! Instructions are not cycles: on a Cortex-M4F most take one cycle, loads two, `vdiv.f32`
//! and `vsqrt.f32` fourteen, and libm's `sincosf` calls soft-float f64 routines.

use crate::methods::{puma, two_link, PUMA_CASES, PUMA_PARAMS, PUMA_V, SINGULAR_TOL, TWO_LINK_CASES, TWO_LINK_PARAMS, TWO_LINK_V};
use crate::report::Line;
use crate::robots::{Puma560, TwoLink};
use crate::Report;
use core::hint::black_box;
use core::ptr::{read_volatile, write_volatile};
use jacobian::nalgebra::SVector;

const SYST_CSR: *mut u32 = 0xE000_E010 as *mut u32;
const SYST_RVR: *mut u32 = 0xE000_E014 as *mut u32;
const SYST_CVR: *mut u32 = 0xE000_E018 as *mut u32;
const RELOAD: u32 = 0x00ff_ffff;

/// Calls per measurement: the figure is their mean. Loops run to `black_box(CALLS)`, so that
/// the optimiser does not unroll them into 64 copies of the method.
const CALLS: u32 = 64;

fn start_systick() {
    // SAFETY: the SysTick registers exist on every Cortex-M and nothing else uses them here.
    unsafe {
        write_volatile(SYST_RVR, RELOAD);
        write_volatile(SYST_CVR, 0);
        // Enabled, processor clock, no interrupt.
        write_volatile(SYST_CSR, 0b101);
    }
}

fn now() -> u32 {
    // SAFETY: as above; reading the current value has no side effect.
    unsafe { read_volatile(SYST_CVR) }
}

/// SysTick ticks taken by `f` (the counter counts down and wraps at 24 bits).
fn ticks(mut f: impl FnMut()) -> u32 {
    let start = now();
    f();
    start.wrapping_sub(now()) & RELOAD
}

/// 1000 instructions (and the call's two), for the calibration.
#[inline(never)]
fn thousand_nops() {
    // SAFETY: `nop`s only.
    unsafe { core::arch::asm!(".rept 1000", "nop", ".endr", options(nomem, nostack, preserves_flags)) }
}

pub fn run(report: &mut Report) {
    start_systick();
    let calibration = ticks(|| {
        for _ in 0..black_box(CALLS) {
            thousand_nops();
        }
    });
    report.comment("instructions per call, counted by QEMU (-icount shift=0; SysTick calibrated on 1000 nops):");
    if calibration == 0 {
        report.comment("  SysTick does not count here: no figures");
        return;
    }
    let mut show = |robot: &str, method: &str, t: u32| {
        // Instructions per call = t / calibration * 1000 (both over CALLS repetitions).
        let per_call = (u64::from(t) * 1000).checked_div(u64::from(calibration)).unwrap_or(0);
        let mut line = Line::new();
        line.str("#   ").str(robot).str(" ").str(method).str(": ").uint(per_call as u32);
        report.comment_line(&mut line);
    };
    // What every generated method starts with: one (sin, cos) per joint angle, in f32 only
    // (`jacobian::trig`), and beside it libm's sincosf, which reduces and evaluates in f64
    // (soft-float on the M4F) and was what the generated code called before.
    for x in [0.5f32, 1.1, 2.8] {
        show("generated", "sin_cos", ticks(|| {
            for _ in 0..black_box(CALLS) {
                black_box(jacobian::__private::sin_cos::<f32>(black_box(x)));
            }
        }));
        show("libm", "sincosf", ticks(|| {
            for _ in 0..black_box(CALLS) {
                black_box(jacobian::nalgebra::ComplexField::sin_cos(black_box(x)));
            }
        }));
    }
    let [l1, l2] = TWO_LINK_PARAMS;
    let (arm, (q, _)) = (TwoLink::new(l1, l2), TWO_LINK_CASES[0]);
    let v = SVector::from(TWO_LINK_V);
    macro_rules! time {
        ($robot:literal, $module:ident, $method:ident ( $($arg:expr),* )) => {
            show($robot, stringify!($method), ticks(|| {
                for _ in 0..black_box(CALLS) {
                    let _ = black_box($module::$method($(black_box($arg)),*));
                }
            }))
        };
    }
    time!("TwoLink", two_link, forward(&arm, &q));
    time!("TwoLink", two_link, jacobian(&arm, &q));
    time!("TwoLink", two_link, det(&arm, &q));
    time!("TwoLink", two_link, inverse(&arm, &q));
    time!("TwoLink", two_link, joint_rates(&arm, &q, &v));
    let [a2, a3, d3, d4] = PUMA_PARAMS;
    let (arm, (q, _)) = (Puma560::new(a2, a3, d3, d4), PUMA_CASES[1]);
    let v = SVector::from(PUMA_V);
    time!("Puma560", puma, forward(&arm, &q));
    time!("Puma560", puma, jacobian(&arm, &q));
    time!("Puma560", puma, jacobian_tool(&arm, &q));
    time!("Puma560", puma, det(&arm, &q));
    time!("Puma560", puma, inverse(&arm, &q));
    time!("Puma560", puma, joint_rates(&arm, &q, &v));
    time!("Puma560", puma, singularity(&arm, &q, SINGULAR_TOL));
    let (target, seed) = (puma::forward(&arm, &q), q.map(|x| x + 0.2));
    time!("Puma560", puma, inverse_kinematics(&arm, &target, &seed));
    use crate::methods::solo;
    let (solo_robot, (q, b)) = (crate::robots::Solo::<f32>::new(), solo::CASES[1]);
    let (base, g) = (solo::base::<f32>(b), SVector::<f32, 3>::new(0.0, 0.0, -9.81));
    time!("Solo", solo, frame_jacobians(&solo_robot, &base, &q));
    time!("Solo", solo, gravity_torques(&solo_robot, &base, &q, &g));
}
