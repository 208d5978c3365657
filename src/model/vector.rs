//! Hot paths compiled twice: for the baseline x86-64 every wheel runs, and
//! for CPUs with AVX2, chosen at run time.
//!
//! Rust never contracts `a * b + c` into a fused multiply-add, and the
//! AVX2 build is not given FMA, so both builds run the same IEEE
//! operations in the same order and give the same numbers bit for bit
//! (tested in [`super::dynamics`]). The AVX2 build is faster only in how it
//! moves and packs those operations (three-operand VEX encodings, wider
//! registers): docs/speed.md, "Code generated for newer CPUs".

/// The tests' switch: cleared by [`use_avx2`]`(false)`, the baseline
/// build runs on this CPU too.
#[cfg(all(test, target_arch = "x86_64"))]
static AVX2_WANTED: std::sync::atomic::AtomicBool = std::sync::atomic::AtomicBool::new(true);

/// Whether [`fastest`] may take the AVX2 build (tests only: they run both
/// builds on the same CPU).
#[cfg(all(test, target_arch = "x86_64"))]
pub fn use_avx2(wanted: bool) {
    AVX2_WANTED.store(wanted, std::sync::atomic::Ordering::Relaxed);
}

#[cfg(all(test, target_arch = "x86_64"))]
fn wanted() -> bool {
    AVX2_WANTED.load(std::sync::atomic::Ordering::Relaxed)
}

#[cfg(all(not(test), target_arch = "x86_64"))]
#[inline(always)]
fn wanted() -> bool {
    true
}

/// Runs `f` compiled for AVX2 when this CPU has it, else as compiled.
/// `f` should inline what it calls (`#[inline(always)]`): a function it
/// calls but does not inline runs in the baseline build.
#[inline(always)]
pub fn fastest<R>(f: impl FnOnce() -> R) -> R {
    #[cfg(target_arch = "x86_64")]
    if has_avx2() && wanted() {
        // SAFETY: the CPU has the features `avx2` is compiled for.
        return unsafe { avx2(f) };
    }
    f()
}

/// `f()`, compiled for AVX2 (and BMI1/2).
///
/// # Safety
/// The CPU must have them ([`has_avx2`]).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx,avx2,bmi1,bmi2")]
unsafe fn avx2<R>(f: impl FnOnce() -> R) -> R {
    f()
}

/// Whether this CPU has AVX2, BMI1 and BMI2 (std caches the answer after
/// the first call).
#[cfg(target_arch = "x86_64")]
#[inline]
pub fn has_avx2() -> bool {
    std::arch::is_x86_feature_detected!("avx2")
        && std::arch::is_x86_feature_detected!("bmi1")
        && std::arch::is_x86_feature_detected!("bmi2")
}
