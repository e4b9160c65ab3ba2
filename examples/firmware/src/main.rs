//! The `robot!` kinematics on a Cortex-M4F: PUMA 560 and the 2R arm in f32, every generated
//! method called at a few fixed configurations, every result printed over semihosting and
//! checked on the chip against closed forms and identities. Exits through semihosting with a
//! failure status if a check fails, so QEMU's exit code is the verdict; the host then
//! compares every printed value with its own f64 result (`examples/firmware_compare.rs`).
//!
//! Panic-free, checked at link time: in release builds the panic handler calls a function
//! that does not exist, so the link fails if any panicking path (a bounds check, an
//! `unwrap`, an overflow check) survived optimisation anywhere in the firmware, the
//! generated methods included. The inputs reach the methods through `black_box`, so the
//! optimiser cannot fold the calls away and remove their panics with them.

#![no_std]
#![no_main]

#[cfg(feature = "report")]
mod checks;
#[cfg(feature = "kinematics")]
mod methods;
mod report;
#[cfg(feature = "kinematics")]
mod robots;
#[cfg(feature = "report")]
mod timing;

use cortex_m_rt::{entry, exception, ExceptionFrame};
use cortex_m_semihosting::debug::{self, EXIT_FAILURE, EXIT_SUCCESS};
use cortex_m_semihosting::hio::HostStream;
use jacobian::nalgebra::SMatrix;
use report::Line;

#[entry]
fn main() -> ! {
    let mut report = Report { out: report::stdout(), values: 0, checks: 0, failures: 0 };
    #[cfg(target_abi = "eabihf")]
    report.comment("jacobian firmware: thumbv7em-none-eabihf (Cortex-M4F), f32, robot! kinematics");
    #[cfg(not(target_abi = "eabihf"))]
    report.comment("jacobian firmware: thumbv7m-none-eabi (Cortex-M3, no FPU: f32 in software), f32, robot! kinematics");
    #[cfg(feature = "report")]
    {
        checks::run(&mut report);
        timing::run(&mut report);
    }
    #[cfg(not(feature = "report"))]
    {
        // The size builds keep the number printing, so that their difference is the
        // kinematics alone (README, Firmware).
        report.comment("size build: nothing printed but this line and the next");
        report.scalar("size", None, "value", core::hint::black_box(1.0));
        #[cfg(feature = "kinematics")]
        methods::call_all();
    }
    #[cfg(feature = "lu-path")]
    methods::lu_path();
    #[cfg(feature = "panic-canary")]
    {
        let digits = [1u32, 2, 3];
        report.values += digits[core::hint::black_box(3usize)];
    }
    let mut line = Line::new();
    line.str("# done: ").uint(report.values).str(" values, ").uint(report.checks).str(" checks, ");
    line.uint(report.failures).str(" failed");
    line.send(&mut report.out);
    let verdict = if report.failures == 0 { "PASS" } else { "FAIL" };
    Line::new().str(verdict).send(&mut report.out);
    debug::exit(if report.failures == 0 { EXIT_SUCCESS } else { EXIT_FAILURE });
    #[allow(clippy::empty_loop)]
    loop {}
}

/// A fault (bad memory access, undefined instruction) ends the run with a failure instead
/// of the default handler's endless loop, which would only show up as QEMU's timeout.
#[exception]
unsafe fn HardFault(_frame: &ExceptionFrame) -> ! {
    let mut out = report::stdout();
    Line::new().str("FAIL: hard fault").send(&mut out);
    debug::exit(EXIT_FAILURE);
    #[allow(clippy::empty_loop)]
    loop {}
}

/// The panic-never check (release): no call to this handler may survive optimisation. If
/// one does, the link fails with an undefined symbol whose name is this message; build with
/// `--features panic-locate` to link anyway and find the callers (README.md here).
#[cfg(all(not(debug_assertions), not(feature = "panic-locate")))]
#[panic_handler]
fn panic(_: &core::panic::PanicInfo) -> ! {
    extern "Rust" {
        #[link_name = "\n\nerror: the firmware has a panicking path (see examples/firmware/README.md, Panic-free)\n"]
        fn panicking_path_survived_optimisation() -> !;
    }
    unsafe { panicking_path_survived_optimisation() }
}

/// Debug builds keep their panics (unoptimised code is full of them): report and fail.
/// So does `panic-locate`, whose point is to link despite them.
#[cfg(any(debug_assertions, feature = "panic-locate"))]
#[panic_handler]
fn panic(_: &core::panic::PanicInfo) -> ! {
    let mut out = report::stdout();
    Line::new().str("FAIL: panic").send(&mut out);
    debug::exit(EXIT_FAILURE);
    #[allow(clippy::empty_loop)]
    loop {}
}

/// The lines the host comparison reads, and the tally of the on-chip checks.
///
/// A value line is `<robot> <case> <name> = <decimal> <hex bits>`, e.g.
/// `Puma560 c1 jacobian[0,3] = -1.2345678e-1 0xbdfcd6e9`; `<case>` is `-` for the robot's
/// parameters. A check line starts with `check`, a comment with `#`.
pub struct Report {
    out: Option<HostStream>,
    /// Values printed.
    pub values: u32,
    /// On-chip checks run.
    pub checks: u32,
    /// On-chip checks failed.
    pub failures: u32,
}

impl Report {
    pub fn comment(&mut self, text: &str) {
        Line::new().str("# ").str(text).send(&mut self.out);
    }

    /// A line built by the caller.
    pub fn comment_line(&mut self, line: &mut Line) {
        line.send(&mut self.out);
    }

    fn head<'l>(line: &'l mut Line, robot: &str, case: Option<u32>, name: &str) -> &'l mut Line {
        line.str(robot).str(" ");
        match case {
            Some(c) => line.str("c").uint(c),
            None => line.str("-"),
        };
        line.str(" ").str(name)
    }

    pub fn scalar(&mut self, robot: &str, case: Option<u32>, name: &str, x: f32) {
        let mut line = Line::new();
        Report::head(&mut line, robot, case, name).str(" = ").value(x).send(&mut self.out);
        self.values += 1;
    }

    /// `name[i] = ...` for each element.
    pub fn array(&mut self, robot: &str, case: Option<u32>, name: &str, xs: &[f32]) {
        for (i, &x) in xs.iter().enumerate() {
            let mut line = Line::new();
            Report::head(&mut line, robot, case, name).str("[").uint(i as u32).str("] = ");
            line.value(x).send(&mut self.out);
            self.values += 1;
        }
    }

    /// `name[r,c] = ...` for each entry, row by row.
    pub fn matrix<const R: usize, const C: usize>(&mut self, robot: &str, case: Option<u32>, name: &str, m: &SMatrix<f32, R, C>) {
        for r in 0..R {
            for c in 0..C {
                let x = m.get((r, c)).copied().unwrap_or(f32::NAN);
                let mut line = Line::new();
                Report::head(&mut line, robot, case, name).str("[").uint(r as u32).str(",").uint(c as u32);
                line.str("] = ").value(x).send(&mut self.out);
                self.values += 1;
            }
        }
    }

    /// `name = <text>`, for `None`, `Some` and the names of singular factors.
    pub fn text(&mut self, robot: &str, case: Option<u32>, name: &str, text: &str) {
        let mut line = Line::new();
        Report::head(&mut line, robot, case, name).str(" = ").str(text).send(&mut self.out);
        self.values += 1;
    }

    /// `name = <integer>`.
    pub fn int(&mut self, robot: &str, case: Option<u32>, name: &str, x: u32) {
        let mut line = Line::new();
        Report::head(&mut line, robot, case, name).str(" = ").uint(x).send(&mut self.out);
        self.values += 1;
    }

    /// An on-chip check that a measured error is within its tolerance (false for NaN).
    pub fn within(&mut self, robot: &str, case: u32, what: &str, err: f32, tol: f32) {
        let ok = err <= tol;
        let mut line = Line::new();
        line.str("check ");
        Report::head(&mut line, robot, Some(case), what).str(": ").decimal(err).str(" <= ").decimal(tol);
        line.str(if ok { " ok" } else { " FAIL" }).send(&mut self.out);
        self.tally(ok);
    }

    /// An on-chip check of a condition.
    pub fn holds(&mut self, robot: &str, case: u32, what: &str, ok: bool) {
        let mut line = Line::new();
        line.str("check ");
        Report::head(&mut line, robot, Some(case), what).str(if ok { ": ok" } else { ": FAIL" }).send(&mut self.out);
        self.tally(ok);
    }

    fn tally(&mut self, ok: bool) {
        self.checks += 1;
        if !ok {
            self.failures += 1;
        }
    }
}
