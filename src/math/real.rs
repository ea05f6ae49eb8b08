//! The scalar type: a sealed trait implemented for `f32` and `f64` only.
//!
//! Every transcendental function delegates to `libm`, whose functions are the
//! same portable Rust code on every target, so the host and a flight processor
//! compute the same bits. No method here panics; functions with a restricted
//! domain (`acos`, `asin`) clamp their argument first, because `libm` returns
//! NaN just outside `[-1, 1]` and rounding puts dot products of unit vectors there.

use core::fmt::{Debug, Display};
use core::ops::{Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Sub, SubAssign};

mod sealed {
    pub trait Sealed {}
    impl Sealed for f32 {}
    impl Sealed for f64 {}
}

/// A floating-point scalar: `f32` or `f64`.
///
/// The trait is sealed: the planner's tolerances and series cut-offs are chosen
/// for these two formats only.
pub trait Real:
    sealed::Sealed
    + Copy
    + PartialOrd
    + PartialEq
    + Default
    + Debug
    + Display
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
    + AddAssign
    + SubAssign
    + MulAssign
    + DivAssign
    + Send
    + Sync
    + 'static
{
    /// 0.
    const ZERO: Self;
    /// 1.
    const ONE: Self;
    /// 2.
    const TWO: Self;
    /// 0.5.
    const HALF: Self;
    /// pi.
    const PI: Self;
    /// pi / 2.
    const FRAC_PI_2: Self;
    /// 2 pi.
    const TAU: Self;
    /// Machine epsilon.
    const EPSILON: Self;
    /// Positive infinity.
    const INFINITY: Self;
    /// Largest finite value.
    const MAX: Self;
    /// Smallest positive normal value (below it, relative rounding bounds
    /// no longer hold).
    const MIN_POSITIVE: Self;
    /// Below this half angle (radians) the screw functions switch from their
    /// closed forms, which cancel catastrophically near 0 (error about
    /// `eps / h^2`), to Taylor series (error about `h^8`); the value balances
    /// the two for the format.
    const SERIES_ANGLE: Self;
    /// Bytes in the format (4 or 8).
    const BYTES: usize;

    /// Converts from `f64` (rounding to nearest for `f32`).
    fn from_f64(x: f64) -> Self;
    /// Converts to `f64` (exact).
    fn to_f64(self) -> f64;
    /// Converts from `u32` (rounding to nearest for `f32` above 2^24).
    fn from_u32(x: u32) -> Self;
    /// A uniform number in `[0, 1)` from 64 random bits: the top 24 (`f32`) or
    /// 53 (`f64`) bits scaled by a power of two, so it is exact and the same on
    /// every target.
    fn unit_from_bits(bits: u64) -> Self;
    /// The raw bits, widened to 64 (for hashing and bit-identity tests).
    fn to_bits_u64(self) -> u64;

    /// Square root (`libm`; NaN for negative input).
    fn sqrt(self) -> Self;
    /// Sine.
    fn sin(self) -> Self;
    /// Cosine.
    fn cos(self) -> Self;
    /// `acos` with its argument clamped to `[-1, 1]` first.
    fn acos_clamped(self) -> Self;
    /// `asin` with its argument clamped to `[-1, 1]` first.
    fn asin_clamped(self) -> Self;
    /// Four-quadrant arctangent of `self / x`.
    fn atan2(self, x: Self) -> Self;
    /// Natural logarithm.
    fn ln(self) -> Self;
    /// `e^self`.
    fn exp(self) -> Self;
    /// `self^e`.
    fn powf(self, e: Self) -> Self;
    /// Largest integer not above `self`.
    fn floor(self) -> Self;
    /// Smallest integer not below `self`.
    fn ceil(self) -> Self;
    /// Absolute value.
    fn abs(self) -> Self;
    /// `true` when neither NaN nor infinite.
    fn is_finite(self) -> bool;
    /// `true` for NaN.
    fn is_nan(self) -> bool;
    /// Truncating conversion to `u32`, saturating (NaN gives 0), as Rust's `as`.
    fn to_u32_saturating(self) -> u32;

    /// The smaller of two numbers (the first one when they compare equal or
    /// either is NaN).
    #[inline]
    fn min(self, other: Self) -> Self {
        if other < self { other } else { self }
    }
    /// The larger of two numbers (the first one when they compare equal or
    /// either is NaN).
    #[inline]
    fn max(self, other: Self) -> Self {
        if other > self { other } else { self }
    }
    /// Clamps into `[lo, hi]`; NaN becomes `lo`.
    #[inline]
    fn clamp_to(self, lo: Self, hi: Self) -> Self {
        if self >= lo {
            if self > hi { hi } else { self }
        } else {
            lo
        }
    }
    /// Square.
    #[inline]
    fn sq(self) -> Self {
        self * self
    }

    /// `(sin, cos)` for drawing random rotations only: micromath's
    /// approximation (error up to 0.002) in `f32`, libm in `f64`. Sampling
    /// is the one place where an approximation cannot make a path invalid
    /// or a cost wrong: it only bends the sampling distribution slightly.
    /// Measured not worth it (docs/embedded.md), so the feature is off by
    /// default.
    #[cfg(feature = "micromath")]
    #[inline]
    fn sampling_sin_cos(self) -> (Self, Self) {
        if Self::BYTES == 4 {
            // f32 -> f64 -> f32 round trips are exact
            let (s, c) = micromath::F32Ext::sin_cos(self.to_f64() as f32);
            (Self::from_f64(f64::from(s)), Self::from_f64(f64::from(c)))
        } else {
            (self.sin(), self.cos())
        }
    }
}

macro_rules! impl_real {
    ($t:ty, $bits:ty, $mant:expr, $series:expr,
     sqrt=$sqrt:path, sin=$sin:path, cos=$cos:path, acos=$acos:path, asin=$asin:path,
     atan2=$atan2:path, ln=$ln:path, exp=$exp:path, pow=$pow:path, floor=$floor:path,
     ceil=$ceil:path, fabs=$fabs:path) => {
        impl Real for $t {
            const ZERO: Self = 0.0;
            const ONE: Self = 1.0;
            const TWO: Self = 2.0;
            const HALF: Self = 0.5;
            const PI: Self = core::f64::consts::PI as $t;
            const FRAC_PI_2: Self = core::f64::consts::FRAC_PI_2 as $t;
            const TAU: Self = core::f64::consts::TAU as $t;
            const EPSILON: Self = <$t>::EPSILON;
            const INFINITY: Self = <$t>::INFINITY;
            const MAX: Self = <$t>::MAX;
            const MIN_POSITIVE: Self = <$t>::MIN_POSITIVE;
            const SERIES_ANGLE: Self = $series;
            const BYTES: usize = core::mem::size_of::<$t>();

            #[inline]
            fn from_f64(x: f64) -> Self {
                x as $t
            }
            #[inline]
            fn to_f64(self) -> f64 {
                self as f64
            }
            #[inline]
            fn from_u32(x: u32) -> Self {
                x as $t
            }
            #[inline]
            fn unit_from_bits(bits: u64) -> Self {
                let top = bits >> (64 - $mant);
                (top as $t) * (1.0 / ((1u64 << $mant) as $t))
            }
            #[inline]
            fn to_bits_u64(self) -> u64 {
                self.to_bits() as u64
            }
            #[inline]
            fn sqrt(self) -> Self {
                $sqrt(self)
            }
            #[inline]
            fn sin(self) -> Self {
                $sin(self)
            }
            #[inline]
            fn cos(self) -> Self {
                $cos(self)
            }
            #[inline]
            fn acos_clamped(self) -> Self {
                $acos(self.clamp_to(-1.0, 1.0))
            }
            #[inline]
            fn asin_clamped(self) -> Self {
                $asin(self.clamp_to(-1.0, 1.0))
            }
            #[inline]
            fn atan2(self, x: Self) -> Self {
                $atan2(self, x)
            }
            #[inline]
            fn ln(self) -> Self {
                $ln(self)
            }
            #[inline]
            fn exp(self) -> Self {
                $exp(self)
            }
            #[inline]
            fn powf(self, e: Self) -> Self {
                $pow(self, e)
            }
            #[inline]
            fn floor(self) -> Self {
                $floor(self)
            }
            #[inline]
            fn ceil(self) -> Self {
                $ceil(self)
            }
            #[inline]
            fn abs(self) -> Self {
                $fabs(self)
            }
            #[inline]
            fn is_finite(self) -> bool {
                <$t>::is_finite(self)
            }
            #[inline]
            fn is_nan(self) -> bool {
                <$t>::is_nan(self)
            }
            #[inline]
            fn to_u32_saturating(self) -> u32 {
                self as u32
            }
        }
    };
}

impl_real!(
    f32,
    u32,
    24,
    0.2,
    sqrt = sqrt_f32,
    sin = libm::sinf,
    cos = libm::cosf,
    acos = libm::acosf,
    asin = libm::asinf,
    atan2 = libm::atan2f,
    ln = libm::logf,
    exp = libm::expf,
    pow = libm::powf,
    floor = libm::floorf,
    ceil = libm::ceilf,
    fabs = libm::fabsf
);
impl_real!(
    f64,
    u64,
    53,
    0.02,
    sqrt = sqrt_f64,
    sin = libm::sin,
    cos = libm::cos,
    acos = libm::acos,
    asin = libm::asin,
    atan2 = libm::atan2,
    ln = libm::log,
    exp = libm::exp,
    pow = libm::pow,
    floor = libm::floor,
    ceil = libm::ceil,
    fabs = libm::fabs
);

// Square roots. On 32-bit ARM hard-float targets libm's `sqrtf`/`sqrt` have
// no fast path (a bit-by-bit integer algorithm), while the FPU has `vsqrt`:
// what that saves is in docs/embedded.md, "Hardware square root on ARM".
// The bits cannot differ:
// IEEE 754 requires a correctly rounded square root and libm's is correctly
// rounded too, so every input that is not NaN gives the same result (a NaN
// result may differ in its payload only; the planner never looks at NaN
// bits). This holds with the FPU's reset settings (round to nearest, no
// flush to zero), which every other operation needs as well for host/target
// identity. These two functions are the crate's only `unsafe` code.

/// `f32` square root: `vsqrt.f32` on ARM `eabihf`, `libm::sqrtf` elsewhere.
#[inline(always)]
fn sqrt_f32(x: f32) -> f32 {
    #[cfg(all(target_arch = "arm", target_abi = "eabihf"))]
    {
        vsqrt_f32(x)
    }
    #[cfg(not(all(target_arch = "arm", target_abi = "eabihf")))]
    {
        libm::sqrtf(x)
    }
}

/// `f64` square root: `vsqrt.f64` on ARM `eabihf` with a double-precision
/// FPU (Rust's `vfp2` feature: Cortex-R5F, not the M4F), `libm::sqrt`
/// elsewhere (on the M4F f64 is soft-float anyway).
#[inline(always)]
fn sqrt_f64(x: f64) -> f64 {
    #[cfg(all(target_arch = "arm", target_abi = "eabihf", target_feature = "vfp2"))]
    {
        vsqrt_f64(x)
    }
    #[cfg(not(all(target_arch = "arm", target_abi = "eabihf", target_feature = "vfp2")))]
    {
        libm::sqrt(x)
    }
}

/// `vsqrt.f32` through core registers (an `sreg` operand would need Rust's
/// `vfp2`, i.e. double-precision, feature, which the Cortex-M4F lacks).
#[cfg(all(target_arch = "arm", target_abi = "eabihf"))]
#[allow(unsafe_code)]
#[inline(always)]
fn vsqrt_f32(x: f32) -> f32 {
    let r: u32;
    // SAFETY: register-only instructions: move `x` into s0, take its square
    // root, move the result out; s0 is declared clobbered. No memory, stack
    // or condition flags are touched (vsqrt sets only FPSCR's cumulative
    // exception bits, which nothing here reads). Every `eabihf` target has a
    // VFP unit (the ABI passes floats in its registers) and every VFP version
    // has vsqrt.f32.
    unsafe {
        core::arch::asm!(
            "vmov s0, {x}",
            "vsqrt.f32 s0, s0",
            "vmov {r}, s0",
            x = in(reg) x.to_bits(),
            r = lateout(reg) r,
            out("s0") _,
            options(pure, nomem, nostack, preserves_flags)
        );
    }
    f32::from_bits(r)
}

/// `vsqrt.f64` on a double-precision VFP (the `vfp2` feature guarantees it).
#[cfg(all(target_arch = "arm", target_abi = "eabihf", target_feature = "vfp2"))]
#[allow(unsafe_code)]
#[inline(always)]
fn vsqrt_f64(x: f64) -> f64 {
    let r: f64;
    // SAFETY: one register-only instruction on d0..d15 (`dreg_low16`, which
    // `vfp2` provides); no memory, stack or condition flags touched (see
    // vsqrt_f32).
    unsafe {
        core::arch::asm!(
            "vsqrt.f64 {r}, {x}",
            x = in(dreg_low16) x,
            r = lateout(dreg_low16) r,
            options(pure, nomem, nostack, preserves_flags)
        );
    }
    r
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn acos_is_clamped() {
        assert_eq!(<f64 as Real>::acos_clamped(1.0 + 1e-12), 0.0);
        assert!((<f32 as Real>::acos_clamped(-1.5) - core::f32::consts::PI).abs() < 1e-6);
        assert!(!<f64 as Real>::asin_clamped(2.0).is_nan());
    }

    #[test]
    fn unit_from_bits_is_in_half_open_range() {
        assert_eq!(<f32 as Real>::unit_from_bits(0), 0.0);
        assert!(<f32 as Real>::unit_from_bits(u64::MAX) < 1.0);
        assert!(<f64 as Real>::unit_from_bits(u64::MAX) < 1.0);
        assert_eq!(<f64 as Real>::unit_from_bits(1 << 63), 0.5);
    }

    #[test]
    fn min_max_clamp_handle_nan() {
        assert_eq!(<f64 as Real>::clamp_to(f64::NAN, 0.0, 1.0), 0.0);
        assert_eq!(<f64 as Real>::min(1.0, 2.0), 1.0);
        assert_eq!(<f64 as Real>::max(1.0, 2.0), 2.0);
    }
}
